#pragma once
// A scene: everything a run needs, validated before any work starts. Parsed from a TOML
// file (the subset a scene uses, read strictly: errors name the file and line) plus
// command-line overrides "section.key=value".
// Every key is declared once in scene.cpp (key_table) with its type, units, range and default;
// docs/scenes.md is generated from that table (`pendular-solve keys --markdown`).
#include "engine/vec.hpp"
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pendular::io {

/// Invalid scene input: names the key, the value given and what is allowed.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Scene {
  std::vector<std::string> stages;

  struct {
    std::int64_t count;
    std::int64_t seed;
    double radius_min, radius_max, density;
  } particles;

  struct {
    double young_modulus, stiffness_ratio, friction_deg, compaction_friction_deg;
  } material;

  struct {
    double damping, timestep_safety, skin_ratio;
    Vec3 gravity;
    std::int64_t max_steps;
  } engine;

  struct {
    double solid_fraction;
  } generation;

  struct {
    double stress, strain_rate;
  } compaction;

  struct {
    double stress_tolerance, unbalanced_threshold;
    std::int64_t max_steps, check_interval;
  } equilibrium;

  struct {
    double confinement, strain_rate, max_axial_strain, servo_gain, servo_integral_gain,
        servo_speed_factor;
  } loading;

  struct {
    bool enabled = false; // a [capillary] section (or a capillary.* key) makes the scene wet
    double suction, surface_tension, contact_angle_deg, table_refinement;
    std::string branch, model;
    bool detect_fusion;
    std::vector<double> path; // Pa, the suction_path stage's levels in order
  } capillary;

  struct {
    std::int64_t series_interval;
    double snapshot_strain_interval;
    bool vtk;
    std::string state_file;
  } output;

  /// The effective scene as TOML (every key, defaults included): what the run ran.
  std::string text;
};

/// Parses TOML text (with a name for messages) and applies overrides, then validates.
Scene parse_scene(const std::string& toml_text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// The key reference as a Markdown table (docs/scenes.md).
std::string scene_keys_markdown();

} // namespace pendular::io
