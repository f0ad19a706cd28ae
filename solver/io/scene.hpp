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
#include <string_view>
#include <vector>

namespace pendular::io {

/// `text` with control characters and NULs shown as escapes (\n, \t, \r, \xNN), so that a
/// message quoting user input is one printable line; other bytes (UTF-8) are kept.
std::string printable(std::string_view text);

/// Invalid scene input: names the key, the value given and what is allowed. The message is
/// made printable (it quotes what the user wrote).
struct SceneError : std::runtime_error {
  explicit SceneError(const std::string& message) : std::runtime_error(printable(message)) {}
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
    double progress_interval; // s of wall clock between run.log progress lines, 0: none
  } output;

  /// The effective scene as TOML (every key, defaults included): what the run ran.
  std::string text;
};

/// Parses TOML text (with a name for messages) and applies overrides, then validates.
Scene parse_scene(const std::string& toml_text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});
/// Reads the scene file at `path` (a regular file or a pipe of at most kMaxSceneBytes) and
/// parses it as parse_scene does.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// The largest scene file read: a scene is a few kB; this bounds what a wrong path (a
/// device, a log) costs before it is refused.
inline constexpr std::size_t kMaxSceneBytes = 1 << 20;

/// The key reference as a Markdown table (docs/scenes.md).
std::string scene_keys_markdown();
/// The same rows as plain text for a terminal: one block per key, its fields labelled.
std::string scene_keys_text();

} // namespace pendular::io
