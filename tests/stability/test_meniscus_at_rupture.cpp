// A meniscus held at its rupture distance with round-off noise: two spheres
// (set-up of tests/support/two_spheres.hpp, R1 = 20 µm, R2 = 30 µm, Δu = 30 kPa,
// wetting) at Un = U_rupture·(1 + ξ), ξ uniform in ±1e-12, for 1000 steps. Expectations:
//  - the bridge exists while Un ≤ U_rupture and breaks at the first step with Un > U_rupture
//    (about half the noisy samples), so it breaks within the first few steps;
//  - once broken it never re-forms away from contact (U_creation = 0): no oscillation
//    between existing and broken however often the noise crosses back;
//  - until the break the force is finite and continuous. Rupture is a fold of the bridge
//    family (the largest separation with a solution), so near it the force follows
//    F(U_rup·(1 − ε)) = F_rup·(1 + c·√ε): continuous, with an infinite slope. The test
//    measures c at ε = 1e-5 and requires (a) the same law at ε = 1e-9 within 5% (no jump or
//    kink at the edge of the table: a step of relative size s would show as a change of
//    c by s/√ε = s·3e4), and (b) every pre-break force within 1.5·c·√(1e-12) of F_rup (the
//    fold law at the noise amplitude, with a 50% margin for the law's curvature); and
//    F_rup is the Young-Laplace rupture force to the table's 2e-4 (tests/bridge).
//  - at contact it forms again (the life cycle goes on).
#include "support/two_spheres.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace pendular;

namespace {
using namespace pendular::test_support;

struct Pair : TwoSpheres {
  Pair() { wet(physics::HydraulicBranch::wetting); }
};
} // namespace

TEST(MeniscusAtRupture, HeldAtRuptureWithNoiseBreaksOnceAndStaysBroken) {
  Pair pair;
  const double s_rup = pair.sim.capillary->rupture_separation(R1, R2);
  ASSERT_GT(s_rup, 0.0);
  auto [f_contact, e_contact] = pair.at(0.0); // formed at contact
  ASSERT_TRUE(e_contact);
  auto [f_ref, e_ref] = pair.at(s_rup); // F_rup: the bridge exists at Un = U_rupture
  ASSERT_TRUE(e_ref);
  ASSERT_TRUE(std::isfinite(f_ref));
  ASSERT_GT(f_ref, 0.0);
  const bridge::ExactSolver exact(pair_case());
  const double f_rup_exact = dimensional_force(exact.rupture().bridge.force);
  EXPECT_NEAR(f_ref / f_rup_exact, 1.0, 2e-4);
  const auto fold = [&](double eps) {
    auto [f, e] = pair.at(s_rup * (1 - eps));
    EXPECT_TRUE(e) << eps;
    return (f / f_ref - 1.0) / std::sqrt(eps);
  };
  const double c = fold(1e-5), c_edge = fold(1e-9);
  EXPECT_GT(c, 0.0);
  EXPECT_NEAR(c_edge / c, 1.0, 0.05);
  const double bound = 1.5 * c * std::sqrt(1e-12);

  std::mt19937_64 rng(12345);
  int first_break = -1, reformed = 0, crossings_beyond = 0;
  double max_pre_break_dev = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double xi = 1e-12 * (2.0 * (double(rng() >> 11) * 0x1.0p-53) - 1.0);
    const double un = s_rup * (1 + xi);
    auto [f, e] = pair.at(un);
    if (un > s_rup) ++crossings_beyond;
    ASSERT_TRUE(std::isfinite(f)) << "step " << k;
    if (first_break < 0) {
      if (e) {
        max_pre_break_dev = std::max(max_pre_break_dev, std::abs(f / f_ref - 1.0));
      } else {
        first_break = k;
        EXPECT_GT(un, s_rup) << "broke at Un ≤ U_rupture";
        EXPECT_EQ(f, 0.0);
      }
    } else if (e || f != 0.0) {
      ++reformed;
    }
  }
  RecordProperty("first_break_step", first_break);
  RecordProperty("max_pre_break_deviation", std::to_string(max_pre_break_dev));
  EXPECT_GT(crossings_beyond, 400); // the noise really straddles the threshold
  ASSERT_GE(first_break, 0) << "never broke although Un > U_rupture " << crossings_beyond
                            << " times";
  EXPECT_LT(first_break, 30); // P(no crossing in 30 fair draws) ≈ 1e-9
  EXPECT_EQ(reformed, 0) << "meniscus re-formed away from contact after breaking";
  EXPECT_LT(max_pre_break_dev, bound);
  // Contact: it forms again, with the contact force.
  auto [f_back, e_back] = pair.at(-1e-9);
  EXPECT_TRUE(e_back);
  EXPECT_GT(f_back, 0.0);
  std::printf("U_rup = %.6e m, F(U_rup) = %.6e N (exact %.6e), fold c = %.4f (edge %.4f), "
              "first break at step %d, max pre-break deviation %.2e (bound %.2e)\n",
              s_rup, f_ref, f_rup_exact, c, c_edge, first_break, max_pre_break_dev, bound);
}
