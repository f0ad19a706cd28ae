// Results are bitwise identical for any thread count (forces per contact, sums per
// particle in a fixed order, fixed-block reductions). 2,500 spheres span several
// reduction blocks (1,024), so block combination is exercised.
#include "engine/parallel.hpp"
#include "loading/equilibrium.hpp"
#include "loading/generation.hpp"
#include <cstring>
#include <gtest/gtest.h>

using namespace pendular;

namespace {
Simulation run(int threads) {
  parallel::set_threads(threads);
  Simulation s;
  loading::generate_cloud(s, {2500, 5, 1.75e-5, 3.5e-5, 2600, 0.3});
  s.prepare();
  loading::StageDriver d(s, nullptr, nullptr, 3000, 0);
  d.begin(0, "compact");
  loading::EquilibriumParams p;
  p.max_strain_rate = 2000; // fast, to create many contacts and rebuilds in 3000 steps
  loading::compact_isotropic(d, p, 10.0);
  return s;
}
} // namespace

TEST(Threads, OneAndTwoThreadsGiveBitwiseIdenticalState) {
  const Simulation a = run(1), b = run(2);
  parallel::set_threads(1);
  ASSERT_EQ(a.step_count, 3000);
  ASSERT_GT(a.contacts.touching_count(), 1000u); // a real contact network formed
  ASSERT_EQ(a.particles.size(), b.particles.size());
  const std::size_t bytes = a.particles.size() * sizeof(PaddedVec3);
  EXPECT_EQ(std::memcmp(a.particles.position.data(), b.particles.position.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.particles.velocity.data(), b.particles.velocity.data(), bytes), 0);
  EXPECT_EQ(
      std::memcmp(a.particles.angular_velocity.data(), b.particles.angular_velocity.data(), bytes),
      0);
  EXPECT_EQ(std::memcmp(a.walls.upper.data(), b.walls.upper.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(a.energy.slip_dissipation, b.energy.slip_dissipation);
}

// The per-sphere arrays and the shear histories are padded to four doubles, and the step
// does its arithmetic on whole rows, padding included (engine/vec.hpp): the padding is 0
// at construction and 0 ± 0, 0 · x (x finite) keep it 0. A dry step that let anything else
// into it (a contact or wall force with a non-zero fourth component, a non-finite factor)
// would show here after 3,000 steps of compaction with walls, rebuilds and slip.
TEST(Threads, PaddingOfTheSphereAndPairRowsStaysZero) {
  const Simulation s = run(2);
  parallel::set_threads(1);
  ASSERT_EQ(s.step_count, 3000);
  const Particles& p = s.particles;
  std::size_t nonzero = 0;
  for (const SphereVectors* a :
       {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque})
    for (const PaddedVec3& v : *a) nonzero += v.padding != 0.0;
  for (const physics::FrictionHistory& h : s.contacts.friction)
    nonzero += h.shear_force.padding != 0.0;
  EXPECT_EQ(nonzero, 0u);
  // The rows do carry values: a sample in motion with sheared contacts.
  double shear = 0.0;
  for (const physics::FrictionHistory& h : s.contacts.friction) shear += h.shear_force.norm();
  EXPECT_GT(shear, 0.0);
}
