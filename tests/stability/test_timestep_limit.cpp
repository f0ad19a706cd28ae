// A time step above the stability limit.
//
// What the code does today:
//  - the scene refuses it: engine.timestep_safety is limited to (0, 1] by io::parse_scene,
//    with a message naming the key, the value and the range;
//  - the engine itself does NOT detect instability. Simulation::timestep can be set to any
//    value (Simulation::prepare() multiplies the safety factor by dt_crit without a check),
//    and an unstable oscillation grows without a diagnostic; only when a value finally
//    overflows to Inf/NaN does NumericalFailure stop the run. An explosion that stays finite
//    (here: a sphere pumped up between two walls) is silent.
// The engine test below states the physics (growth above the limit) and accepts either
// outcome a future detector could produce (a NumericalFailure, or growth); it records which
// one occurred.
#include "engine/simulation.hpp"
#include "engine/timestep.hpp"
#include "io/scene.hpp"
#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;

TEST(TimestepLimit, SceneRefusesSafetyAboveOneNamingKeyValueAndRange) {
  for (const char* value : {"1.5", "0", "-0.1"}) {
    try {
      io::parse_scene(std::string("stages = [\"generate\"]\n[engine]\ntimestep_safety = ") + value +
                          "\n",
                      "stability.toml");
      ADD_FAILURE() << "timestep_safety = " << value << " was accepted";
    } catch (const io::SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("engine.timestep_safety"), std::string::npos) << what;
      EXPECT_NE(what.find(value), std::string::npos) << what;
      EXPECT_NE(what.find("(0, 1]"), std::string::npos) << what;
    }
  }
  // The limit itself is accepted.
  EXPECT_NO_THROW(io::parse_scene("stages = [\"generate\"]\n[engine]\ntimestep_safety = 1\n",
                                  "stability.toml"));
}

namespace {
// tests/unit/test_timestep.cpp: a sphere squeezed between the two z walls oscillates on
// two wall springs, ω2 = √2/dt_crit, so leapfrog is stable for dt < √2·dt_crit; once the
// amplitude exceeds the overlap it touches one wall at a time, ω1 = 1/dt_crit, stable for
// dt < 2·dt_crit. Returns the largest displacement from equilibrium over `steps` steps,
// relative to the initial offset, and how the engine ended.
struct Outcome {
  double growth;
  bool stopped;        // NumericalFailure thrown
  std::int64_t step;   // steps done when it ended
  std::string message; // the NumericalFailure text
};
Outcome squeeze(double dt_over_crit, int steps) {
  Simulation s;
  const double R = 2e-5, overlap = 1e-8, offset = 1e-10;
  s.particles.add(Vec3(0, 0, R - overlap + offset), R, 2600);
  s.walls.lower = {-1, -1, 0};
  s.walls.upper = {1, 1, 2 * (R - overlap)};
  s.engine.damping = 0;
  s.prepare();
  s.timestep = dt_over_crit * critical_timestep(s.particles, s.contact_law.young_modulus);
  double amp = 0;
  try {
    for (int k = 0; k < steps; ++k) {
      s.step();
      amp = std::max(amp, std::abs(s.particles.position[0].z() - (R - overlap)));
    }
  } catch (const NumericalFailure& e) {
    return {amp / offset, true, s.step_count, e.what()};
  }
  return {amp / offset, false, s.step_count, ""};
}
} // namespace

TEST(TimestepLimit, AboveTheLimitTheSqueezedSphereGrowsWithoutAnInstabilityDiagnostic) {
  // The scene's largest safety, 1, is inside the limit: bounded (leapfrog amplitude factor
  // 1/sqrt(1 − (ω2·dt/2)²) = √2 at ω2·dt = √2, so below 2).
  const Outcome safe = squeeze(1.0, 2000);
  EXPECT_FALSE(safe.stopped) << safe.message;
  EXPECT_LT(safe.growth, 2.0);
  // 1.5·dt_crit: above the two-wall limit (|λ| = 2 per step while squeezed), below the
  // one-wall limit. The offset grows to the overlap (100×) in a few steps, then the sphere
  // rattles between the walls with the energy it was pumped to: a finite explosion. Today
  // nothing reports it (documented, not required: a detector may stop the run instead).
  const Outcome mild = squeeze(1.5, 2000);
  // 1.5·√2·dt_crit (1.5× the two-wall limit, ω2·dt = 3, |λ| ≈ 6.9; ω1·dt ≈ 2.1 > 2, so
  // the one-wall bounces are unstable too): the energy grows without bound until the
  // state overflows, and only then NumericalFailure stops the run.
  const Outcome wild = squeeze(1.5 * std::sqrt(2.0), 2000);
  for (const Outcome* o : {&mild, &wild}) {
    if (o->stopped) {
      EXPECT_NE(o->message.find("non-finite"), std::string::npos) << o->message;
    } else {
      EXPECT_GT(o->growth, 50.0);
    }
  }
  RecordProperty("mild_stopped", mild.stopped ? "yes" : "no");
  RecordProperty("wild_stopped", wild.stopped ? "yes" : "no");
  std::printf("safety 1: growth %.3g\n1.5: growth %.3g, %s after %lld steps\n"
              "1.5*sqrt(2): growth %.3g, %s after %lld steps: %s\n",
              safe.growth, mild.growth, mild.stopped ? "NumericalFailure" : "no diagnostic",
              (long long)mild.step, wild.growth,
              wild.stopped ? "NumericalFailure" : "no diagnostic", (long long)wild.step,
              wild.message.c_str());
}
