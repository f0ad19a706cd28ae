// capillary.model = exact | toroidal in the DEM law: two spheres pulled apart at fixed
// suction (tests/support/two_spheres.hpp), with the bridge solved at every step instead
// of interpolated in the table.
// Expectations: with `exact` the force on the sphere is the exact Young-Laplace force at
// each separation to the solver's tolerance (1e-10, docs/accuracy.md: F* error ~1e-10) and
// the bridge breaks exactly at the exact rupture separation (exists at S_rup·(1 − 1e-6),
// gone at S_rup·(1 + 1e-6): the table needs a 1e-4 margin there); the table model agrees
// with it to the table's interpolation error (2e-4, tests/bridge). With `toroidal` the
// force and rupture are the toroidal approximation's, which at this pair (r = 1.5,
// u* = 12.3) is a few per cent below the exact force and breaks earlier (docs/accuracy.md:
// median force error 2.7%, rupture too early at 30 of 250 cases).
#include "bridge/toroidal.hpp"
#include "support/two_spheres.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace pendular;

namespace {
using namespace pendular::test_support;
const bridge::BridgeCase kCase = pair_case();

struct Pair : TwoSpheres {
  explicit Pair(bridge::BridgeModel model) { wet(physics::HydraulicBranch::wetting, model); }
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
    EXPECT_NEAR(f / dimensional_force(ref.at_separation(un / R2).force), 1.0, 1e-9) << un / s_rup;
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
  EXPECT_NEAR(f0 / dimensional_force(ref.at_contact().force), 1.0, 1e-9);
  const double vs_exact = f0 / dimensional_force(exact.at_contact().force);
  EXPECT_LT(vs_exact, 1.0);
  EXPECT_GT(vs_exact, 0.9);
  for (int k = 1; k <= 10; ++k) {
    const double un = s_rup * (k / 10.0) * (1 - 1e-6);
    const auto [f, e] = toroidal.at(un);
    ASSERT_TRUE(e) << un / s_rup;
    EXPECT_NEAR(f / dimensional_force(ref.at_separation(un / R2).force), 1.0, 1e-9) << un / s_rup;
  }
  EXPECT_FALSE(toroidal.at(s_rup * (1 + 1e-6)).second);
}
