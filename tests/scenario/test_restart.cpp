// A run stopped after save_state and continued from the state file ends bitwise where
// the uninterrupted run ends (same thread count), contact history included: positions,
// spins and time bitwise.
#include "io/state_file.hpp"
#include "loading/equilibrium.hpp"
#include "loading/generation.hpp"
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>

using namespace pendular;

namespace {
void advance(Simulation& s, int steps) {
  loading::StageDriver d(s, nullptr, nullptr, 0, 0);
  d.begin(0, "shear");
  for (int k = 0; k < steps; ++k) {
    // Axial walls closing, lateral walls servoed: walls move, contacts slide and slip.
    s.walls.lower_velocity[2] = 0.02;
    s.walls.upper_velocity[2] = -0.02;
    for (int a = 0; a < 2; ++a) d.servo_axis(a, 10e3, 0.5, 0.0, 0.1);
    s.step();
  }
}
Simulation fresh() {
  Simulation s;
  s.contact_law.friction_deg = 30;
  loading::generate_cloud(s, {600, 3, 1.75e-5, 3.5e-5, 2600, 0.3});
  s.prepare();
  loading::StageDriver d(s, nullptr, nullptr, 3000, 0); // a fast partial compaction: contacts
  d.begin(0, "compact");
  loading::EquilibriumParams p;
  p.max_strain_rate = 2000;
  loading::compact_isotropic(d, p, 30.0);
  return s;
}
} // namespace

TEST(Restart, ContinuedRunEqualsUninterruptedRunBitwise) {
  Simulation whole = fresh();
  advance(whole, 4000);

  Simulation first = fresh();
  advance(first, 2000);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("pendular-restart-" + std::to_string(::getpid()) + ".h5"))
                               .string();
  io::save_state(first, path);
  Simulation second = fresh(); // scene parameters, then the saved state
  io::load_state(second, path);
  second.prepare();
  std::filesystem::remove(path);
  ASSERT_EQ(second.step_count, 5000);
  ASSERT_GT(second.contacts.touching_count(), 100u);
  advance(second, 2000);

  const std::size_t bytes = whole.particles.size() * sizeof(PaddedVec3);
  EXPECT_EQ(std::memcmp(whole.particles.position.data(), second.particles.position.data(), bytes),
            0);
  EXPECT_EQ(std::memcmp(whole.particles.angular_velocity.data(),
                        second.particles.angular_velocity.data(), bytes),
            0);
  EXPECT_EQ(whole.time, second.time);
  // The slip-dissipation tally is summed over blocks of the pair list, whose partition
  // depends on when the list was rebuilt (a restart rebuilds at once): only its rounding
  // may differ, not the state.
  EXPECT_NEAR(whole.energy.slip_dissipation, second.energy.slip_dissipation,
              1e-12 * whole.energy.slip_dissipation);
  EXPECT_GT(whole.energy.slip_dissipation, 0.0);
}

// engine.max_steps limits the steps of the run (of its StageDriver), not the state's step
// number: a driver with a limit of 200 on a state already at step 3,000 advances 200
// times, then refuses (before, it refused at once, the state being past 200).
TEST(Restart, StepLimitCountsTheRunsStepsNotTheStateStepNumber) {
  Simulation s = fresh();
  const std::int64_t start = s.step_count;
  ASSERT_GT(start, 200);
  loading::StageDriver d(s, nullptr, nullptr, 200, 0);
  d.begin(0, "continued");
  int advanced = 0;
  while (d.advance()) ++advanced;
  EXPECT_EQ(advanced + 1, 200); // the 200th advance steps and reports the limit
  EXPECT_EQ(s.step_count, start + 200);
  EXPECT_TRUE(d.step_limit_reached());
  EXPECT_FALSE(d.advance()); // and no step after it
  EXPECT_EQ(s.step_count, start + 200);
}
