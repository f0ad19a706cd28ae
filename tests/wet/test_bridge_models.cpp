// capillary.model = exact | toroidal in the DEM law: two spheres pulled apart at fixed
// suction, as in test_meniscus_life_cycle.cpp, with the bridge solved at every step instead
// of interpolated in the table.
// Expectations: with `exact` the force on the sphere is the exact Young-Laplace force at
// each separation to the solver's tolerance (1e-10, docs/accuracy.md: F* error ~1e-10) and
// the bridge breaks exactly at the exact rupture separation (exists at S_rup·(1 − 1e-6),
// gone at S_rup·(1 + 1e-6): the table needs a 1e-4 margin there); the table model agrees
// with it to the table's interpolation error (2e-4, tests/bridge). With `toroidal` the
// force and rupture are the toroidal approximation's, which at this pair (r = 1.5,
// u* = 12.3) is a few per cent below the exact force and breaks earlier (docs/accuracy.md:
// median force error 2.7%, rupture too early at 30 of 250 cases).
#include "bridge/exact_solver.hpp"
#include "bridge/toroidal.hpp"
#include "loading/wetting.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace pendular;

namespace {
constexpr double R1 = 2e-5, R2 = 3e-5, gamma_ = 0.073, suction = 30e3;
const bridge::BridgeCase kCase{R2 / R1, suction* R2 / gamma_, 0.0};

double dimensional(double force_star) {
  return 2 * std::numbers::pi * gamma_ * R2 * force_star;
}

struct Pair {
  Simulation sim;
  explicit Pair(bridge::BridgeModel model) {
    sim.particles.add(Vec3(0, 0, 0), R1, 2600);
    sim.particles.add(Vec3(R1 + R2, 0, 0), R2, 2600);
    sim.walls.lower = {-1, -1, -1};
    sim.walls.upper = {1, 1, 1};
    sim.prepare();
    physics::CapillaryParams p;
    p.suction = suction;
    p.surface_tension = gamma_;
    p.model = model;
    sim.set_capillary(loading::build_capillary_table(sim, p, 1.0), p, false);
  }
  /// Sphere 2 at rest at separation un, one step: attractive force on it and existence.
  std::pair<double, bool> at(double un) {
    sim.particles.position[0] = Vec3::Zero();
    sim.particles.position[1] = Vec3(R1 + R2 + un, 0, 0);
    sim.particles.velocity[0] = sim.particles.velocity[1] = Vec3::Zero();
    sim.step();
    return {-sim.particles.force[1].x(),
            !sim.contacts.meniscus.empty() && sim.contacts.meniscus[0]};
  }
};
} // namespace

TEST(BridgeModels, ExactModelIsTheYoungLaplaceSolutionAtEveryStep) {
  const bridge::ExactSolver ref(kCase);
  const double s_rup = ref.rupture().separation * R2;
  Pair exact(bridge::BridgeModel::exact), table(bridge::BridgeModel::table);
  for (int k = 0; k <= 10; ++k) {
    const double un = s_rup * (k / 10.0) * (1 - 1e-6);
    const auto [f, e] = exact.at(un);
    ASSERT_TRUE(e) << "broke early at Un/U_rup = " << un / s_rup;
    EXPECT_NEAR(f / dimensional(ref.at_separation(un / R2).force), 1.0, 1e-9) << un / s_rup;
    EXPECT_NEAR(table.at(un).first / f, 1.0, 2e-4) << un / s_rup;
  }
  const auto [fb, eb] = exact.at(s_rup * (1 + 1e-6));
  EXPECT_FALSE(eb);
  EXPECT_EQ(fb, 0.0);
  EXPECT_FALSE(exact.at(0.5 * s_rup).second) << "re-formed before contact";
}

TEST(BridgeModels, ToroidalModelIsTheToroidalApproximation) {
  const bridge::ToroidalModel ref(kCase);
  const bridge::ExactSolver exact(kCase);
  const double s_rup = ref.rupture().separation * R2;
  ASSERT_GT(s_rup, 0.0);
  EXPECT_LT(s_rup, exact.rupture().separation * R2) << "toroidal rupture should come first";
  Pair toroidal(bridge::BridgeModel::toroidal);
  const auto [f0, e0] = toroidal.at(0.0);
  ASSERT_TRUE(e0);
  EXPECT_NEAR(f0 / dimensional(ref.at_contact().force), 1.0, 1e-9);
  const double vs_exact = f0 / dimensional(exact.at_contact().force);
  EXPECT_LT(vs_exact, 1.0);
  EXPECT_GT(vs_exact, 0.9);
  for (int k = 1; k <= 10; ++k) {
    const double un = s_rup * (k / 10.0) * (1 - 1e-6);
    const auto [f, e] = toroidal.at(un);
    ASSERT_TRUE(e) << un / s_rup;
    EXPECT_NEAR(f / dimensional(ref.at_separation(un / R2).force), 1.0, 1e-9) << un / s_rup;
  }
  EXPECT_FALSE(toroidal.at(s_rup * (1 + 1e-6)).second);
}
