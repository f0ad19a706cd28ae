// Physically impossible states stop the run (docs/physics.md, "Failure detection"). Two
// levels: the checks on hand-made states, each limit just below (accepted) and just above
// (named: quantity, value, limit, step, particle, pair or wall); then whole runs through
// app::run_scene (what `pendular-solve run` executes) with scene values the parser accepts
// but the material cannot carry: each exits 1 with run.failed.h5 and the quantity named,
// where before these checks they ended with exit 0 and negative porosities. A legitimate run
// at a stress a hundred times the scenes' must still complete.
#include "app/run_command.hpp"
#include "io/state_file.hpp"
#include "loading/physical_checks.hpp"
#include "runfile/run_reader.hpp"
#include "runfile/run_writer.hpp"
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <unistd.h>

using namespace pendular;

namespace {
constexpr double kR = 1e-4; // m, the test spheres' radius

// Two spheres of radius kR and kR/2 on the x axis in a 1 mm box, overlapping by
// `overlap` × the smaller radius, and their pair in the neighbour list (what the engine's
// list holds once it was built: the check reads it, it builds none).
Simulation pair_at(double overlap) {
  Simulation sim;
  for (int a = 0; a < 3; ++a) sim.walls.upper[a] = 1e-3;
  const double r2 = 0.5 * kR, distance = kR + r2 - overlap * r2;
  sim.particles.add(Vec3(4e-4, 5e-4, 5e-4), kR, 2600.0);
  sim.particles.add(Vec3(4e-4 + distance, 5e-4, 5e-4), r2, 2600.0);
  sim.contacts.first = {0};
  sim.contacts.second = {1};
  return sim;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path temp_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("pendular-physical-" + name + "-" + std::to_string(::getpid()));
}

struct RunResult {
  int rc;
  std::string log;
  double wall_seconds;
};

// Runs studies/scenes/tiny.toml (200 spheres, fast rates) with `overrides` into a fresh
// folder; on failure checks what every failed run must leave: run.failed.h5 with status
// "failed" and no run.h5.
RunResult run_tiny(const std::string& name, std::vector<std::string> overrides,
                   const std::string& from = "") {
  const auto dir = temp_dir(name);
  std::filesystem::remove_all(dir);
  app::RunOptions o;
  o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/studies/scenes/tiny.toml";
  o.out_dir = dir.string();
  o.from_state = from;
  overrides.push_back("output.vtk=false");
  o.overrides = overrides;
  o.quiet = true;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r{app::run_scene(o), "", 0.0};
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.log = read_text(dir / "run.log");
  if (r.rc == 1) {
    EXPECT_FALSE(std::filesystem::exists(dir / "run.h5")) << name;
    const auto failed = runfile::RunWriter::failed_path((dir / "run.h5").string());
    EXPECT_TRUE(std::filesystem::exists(failed)) << name;
    if (std::filesystem::exists(failed)) {
      EXPECT_EQ(runfile::RunReader(failed).status(), "failed") << name;
    }
  }
  std::filesystem::remove_all(dir);
  return r;
}

// The tiny scene compacted and at its confinement, saved at step 23,900 (generate, compact,
// friction, save_state): the start of the restart cases.
class SavedTinyState : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    const auto dir = temp_dir("state");
    std::filesystem::remove_all(dir);
    app::RunOptions o;
    o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/studies/scenes/tiny.toml";
    o.out_dir = dir.string();
    o.overrides = {"stages=[\"generate\", \"compact\", \"friction\", \"save_state\"]",
                   "output.vtk=false"};
    o.quiet = true;
    ASSERT_EQ(app::run_scene(o), 0);
    state_ = (temp_dir("state") / "state.h5").string();
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(temp_dir("state")); }
  static std::string state_;
};
std::string SavedTinyState::state_;
} // namespace

TEST(PhysicalChecks, PairOverlapAboveHalfTheSmallerRadiusIsNamed) {
  EXPECT_EQ(loading::physical_violation(pair_at(0.49)), "");
  const std::string what = loading::physical_violation(pair_at(0.51));
  EXPECT_TRUE(contains(what, "at step 0: overlap: particles 0 and 1 overlap by 2.55e-05 m, 51% of "
                             "the smaller radius: allowed: overlaps up to 50%"))
      << what;
}

TEST(PhysicalChecks, WallOverlapIsNamedWithItsWall) {
  Simulation sim = pair_at(0.0);
  sim.particles.position[0].z() = 0.4 * kR; // 60% of its radius into the lower z wall
  const std::string what = loading::physical_violation(sim);
  EXPECT_TRUE(contains(what, "particle 0 overlaps the lower z wall by 6e-05 m, 60% of its radius"))
      << what;
}

TEST(PhysicalChecks, CentreOutsideTheBoxIsNamed) {
  Simulation sim = pair_at(0.0);
  sim.particles.position[1].y() = 1.2e-3; // beyond the upper y wall at 1 mm
  const std::string what = loading::physical_violation(sim);
  EXPECT_TRUE(contains(what, "the centre of particle 1 is outside the wall box (y = 0.0012 m, "
                             "walls at 0 and 0.001 m)"))
      << what;
}

TEST(PhysicalChecks, CrossedWallsAreNamed) {
  Simulation sim = pair_at(0.0);
  sim.walls.lower[2] = 2e-3; // above the upper z wall
  EXPECT_TRUE(contains(loading::physical_violation(sim), "the walls crossed on axis z"));
}

TEST(PhysicalChecks, PorosityOutsideZeroOneIsNamedWithItsVolumes) {
  // 60 spheres of radius 0.2 mm (3.35e-11 m³ each) in a 1 mm box (1e-9 m³):
  // porosity 1 − 60·V/1e-9 = −1.01.
  Simulation sim;
  for (int a = 0; a < 3; ++a) sim.walls.upper[a] = 1e-3;
  const double r = 2e-4, volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (int k = 0; k < 60; ++k) sim.particles.add(Vec3(5e-4, 5e-4, 5e-4), r, 2600.0);
  char expected[128];
  std::snprintf(expected, sizeof expected, "porosity %.6g (solid volume %.6g m³ in a box of 1e-09",
                1.0 - 60 * volume / 1e-9, 60 * volume);
  const std::string what = loading::physical_violation(sim);
  EXPECT_TRUE(contains(what, expected)) << what << "\nexpected: " << expected;
  EXPECT_TRUE(contains(what, "porosity -1.01")) << what;
  // One of them in the same box: porosity 0.966, possible.
  sim.particles = Particles{};
  sim.particles.add(Vec3(5e-4, 5e-4, 5e-4), r, 2600.0);
  EXPECT_EQ(loading::physical_violation(sim), "");
}

TEST(PhysicalChecks, WallStressAboveTheYoungModulusIsNamed) {
  // σ = F / face area, limit 1 × E (E = 50 MPa, face 1 mm²: 50 N).
  Simulation sim = pair_at(0.0);
  sim.contact_law.young_modulus = 50e6;
  sim.walls.upper_force[0] = 49.0;
  EXPECT_EQ(loading::physical_violation(sim), "");
  sim.walls.upper_force[0] = 51.0;
  const std::string what = loading::physical_violation(sim);
  EXPECT_TRUE(contains(what, "wall stress: the upper x wall carries 5.1e+07 Pa (51 N on 1e-06 m²): "
                             "allowed: up to 1 × material.young_modulus = 5e+07 Pa"))
      << what;
}

TEST(PhysicalChecks, ViolationThrowsAPhysicalFailure) {
  EXPECT_NO_THROW(loading::check_physical_state(pair_at(0.2)));
  EXPECT_THROW(loading::check_physical_state(pair_at(0.6)), loading::PhysicalFailure);
}

// Compaction at 100 MPa with E = 50 MPa (σ/E = 2): before the checks, porosity −3.97 and
// 75 centres outside the box at exit 0. Now the compaction stops when the first pair
// passes half the smaller radius.
TEST(PhysicalChecks, CompactionFarBeyondTheStiffnessFailsOnTheOverlap) {
  const RunResult r = run_tiny("stress", {"loading.confinement=1e8", "compaction.stress=1e8"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_TRUE(contains(r.log, "FAILED: physically impossible state at step")) << r.log;
  EXPECT_TRUE(contains(r.log, "of the smaller radius: allowed: overlaps up to 50%")) << r.log;
}

// E = 1 kPa (the smallest the scene accepts) under the tiny scene's 10 kPa: before, the
// compaction ran 5,000,000 steps (minutes) and failed as "not stable" with σ = 5.9e13 Pa.
// Now the first periodic check (step 1,000, a fraction of a second) stops it: with a time
// step 220 times the default the walls have crushed the sample by then.
TEST(PhysicalChecks, SoftMaterialFailsAtTheFirstCheck) {
  const RunResult r = run_tiny("soft", {"material.young_modulus=1e3"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_TRUE(contains(r.log, "FAILED: physically impossible state at step 1000: porosity -"))
      << r.log;
  EXPECT_LT(r.wall_seconds, 10.0);
}

// σ/E = 2·10⁻² (1 MPa confinement, E = 50 MPa), a hundred times the scenes': the largest
// overlap reaches 33% (docs/physics.md), the run is legitimate and must complete.
TEST(PhysicalChecks, LegitimateRunAtHighStressCompletes) {
  const RunResult r = run_tiny("high", {"loading.confinement=1e6"});
  EXPECT_EQ(r.rc, 0) << r.log;
}

// A triaxial at ε̇ = 10⁶ s⁻¹ from a saved state: before, 17 steps to ε1 = 0.9 and porosity
// −6.5 at exit 0. The stage's last sample is checked, so even a stage shorter than the
// check interval cannot end on an impossible state.
TEST_F(SavedTinyState, RestartAtAnImpossibleStrainRateFailsOnThePorosity) {
  const RunResult r = run_tiny(
      "rate", {"stages=[\"triaxial\"]", "loading.strain_rate=1e6", "loading.max_axial_strain=0.9"},
      state_);
  EXPECT_EQ(r.rc, 1);
  EXPECT_TRUE(contains(r.log, "FAILED: physically impossible state at step 23917: porosity -"))
      << r.log;
}

// engine.max_steps counts the run's steps: from the state at step 23,900 with
// max_steps = 200 the triaxial takes 200 steps and ends as step_limit (before: 0 steps,
// since the state's step number was already past 200).
TEST_F(SavedTinyState, MaxStepsCountsFromTheStartOfTheRun) {
  const RunResult r = run_tiny("steps", {"stages=[\"triaxial\"]", "engine.max_steps=200"}, state_);
  EXPECT_EQ(r.rc, 0);
  EXPECT_TRUE(contains(r.log, "stage 0 'triaxial' starts at step 23900")) << r.log;
  EXPECT_TRUE(contains(r.log, "stage 0 'triaxial' step_limit: 200 steps")) << r.log;
}
