// NaN/Inf anywhere in the state: the engine stops at once with
// pendular::NumericalFailure naming the step, the particle and the quantity; a failing run
// keeps what it recorded as run.failed.h5 with status "failed", writes no run.h5 and
// returns non-zero.
#include "app/run_command.hpp"
#include "engine/simulation.hpp"
#include "loading/generation.hpp"
#include "runfile/run_reader.hpp"
#include "runfile/run_writer.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <unistd.h>

using namespace pendular;

namespace {
// A loose cloud: no particle touches another, so a bad value on one sphere cannot reach a
// neighbour's force in the same step and the diagnosis is unambiguous.
Simulation loose_cloud() {
  Simulation sim;
  loading::generate_cloud(sim, {200, 3, 1.75e-5, 3.5e-5, 2600.0, 0.2});
  sim.prepare();
  for (int k = 0; k < 10; ++k) sim.step();
  EXPECT_EQ(sim.contacts.touching_count(), 0u);
  return sim;
}

std::string failure_of(Simulation& sim) {
  try {
    sim.step();
  } catch (const NumericalFailure& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(NonFinite, NanVelocityStopsTheEngineNamingStepParticleQuantity) {
  Simulation sim = loose_cloud();
  const std::size_t victim = 137;
  sim.particles.velocity[victim].y() = std::numeric_limits<double>::quiet_NaN();
  const std::string what = failure_of(sim);
  ASSERT_FALSE(what.empty()) << "no NumericalFailure thrown";
  EXPECT_NE(what.find("velocity"), std::string::npos) << what;
  EXPECT_NE(what.find("at step 11"), std::string::npos) << what; // the 11th step failed
  EXPECT_NE(what.find("particle 137 "), std::string::npos) << what;
  // Stopped at once: the failing step is not counted, the time not advanced.
  EXPECT_EQ(sim.step_count, 10);
}

TEST(NonFinite, InfAngularVelocityIsNamedAsSuch) {
  Simulation sim = loose_cloud();
  sim.particles.angular_velocity[5].z() = std::numeric_limits<double>::infinity();
  const std::string what = failure_of(sim);
  ASSERT_FALSE(what.empty()) << "no NumericalFailure thrown";
  EXPECT_NE(what.find("non-finite angular_velocity"), std::string::npos) << what;
  EXPECT_NE(what.find("particle 5 "), std::string::npos) << what;
}

TEST(NonFinite, NanForceInputIsCaughtInTheSameStep) {
  // A NaN arriving through the force (a NaN gravity reaches every sphere): the run stops
  // in that step and names the first sphere in index order and the force.
  Simulation sim = loose_cloud();
  sim.engine.gravity = Vec3(0, 0, std::numeric_limits<double>::quiet_NaN());
  const std::string what = failure_of(sim);
  ASSERT_FALSE(what.empty()) << "no NumericalFailure thrown";
  EXPECT_NE(what.find("non-finite force"), std::string::npos) << what;
  EXPECT_NE(what.find("particle 0 "), std::string::npos) << what;
}

// CLI level. No valid scene was found that drives a real run to NaN (the scene parser
// refuses NaN/Inf literals and every out-of-range value, and timestep_safety ≤ 1 keeps
// the scheme stable), so the failing run here fails by a StageFailure (compaction not
// stable within equilibrium.max_steps). It exercises the same path a NumericalFailure
// takes in app::run_scene: the catch-all that closes the run file as "failed".
TEST(NonFinite, FailedRunKeepsRunFailedH5AndReturnsNonZero) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pendular-stability-failed-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  app::RunOptions o;
  o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/tests/regression/small-triaxial.toml";
  o.out_dir = dir.string();
  o.overrides = {"particles.count=100", "equilibrium.max_steps=200",
                 "equilibrium.check_interval=100"};
  o.quiet = true;
  EXPECT_NE(app::run_scene(o), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5.part"));
  const auto failed = runfile::RunWriter::failed_path((dir / "run.h5").string());
  ASSERT_TRUE(std::filesystem::exists(failed)) << failed;
  runfile::RunReader r(failed);
  EXPECT_EQ(r.status(), "failed");
  // The file is valid: what was recorded before the failure reads back.
  EXPECT_FALSE(r.series("porosity").empty());
  std::filesystem::remove_all(dir);
}
