// Hard cases that must stay finite, bounded and correct: u* from 0.01 to 1e5,
// r up to 20, θ up to 80°, δ1 down to 0.01°, separations within 1e-9 of rupture.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "bridge/exact_solver.hpp"

namespace pendular::bridge {
namespace {

bool finite(const Bridge& b) {
  return std::isfinite(b.separation) && std::isfinite(b.volume) && std::isfinite(b.force) &&
         std::isfinite(b.delta1) && std::isfinite(b.delta2) && std::isfinite(b.neck_radius);
}

// Every corner of the parameter box: a rupture, a contact bridge on the stable branch, both
// finite, F* positive and equal to its first integral from the contact line; never a hang
// (each query bounded; the whole box well under a second per corner).
TEST(HardCases, CornersOfTheParameterBox) {
  for (double r : {1.0, 20.0})
    for (double u : {0.01, 1e5})
      for (double th : {0.0, 80.0}) {
        const auto t0 = std::chrono::steady_clock::now();
        const BridgeCase c{r, u, th * deg};
        const ExactSolver s(c);
        const Rupture& rup = s.rupture();
        ASSERT_TRUE(rup.exists) << "r=" << r << " u*=" << u << " θ=" << th;
        EXPECT_GT(rup.separation, 0.0);
        const Bridge b = s.at_contact();
        ASSERT_TRUE(b.exists) << "r=" << r << " u*=" << u << " θ=" << th;
        EXPECT_TRUE(finite(b));
        EXPECT_GT(b.force, 0.0);
        EXPECT_NEAR(b.force, contact_line_force(c, b.delta1), 1e-8 * b.force);
        EXPECT_LT(b.first_integral_drift, 1e-8);
        EXPECT_GE(b.delta1, rup.delta1);
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  2.0);
      }
}

// δ1 swept from 0.01° to the admissible maximum: each solve is a finite bridge or an
// explicit "no bridge" with zeros, never NaN; existing bridges keep the first integral.
TEST(HardCases, FillingAngleSweepNeverProducesNaN) {
  for (double r : {1.0, 20.0})
    for (double u : {0.01, 1e5})
      for (double th : {0.0, 80.0}) {
        const BridgeCase c{r, u, th * deg};
        for (double d = 0.01; d < 180.0 - 2.0 * th; d *= 1.6) {
          const Bridge b = solve_from_filling_angle(c, d * deg);
          EXPECT_TRUE(finite(b));
          if (!b.exists) {
            EXPECT_EQ(b.force, 0.0);
            continue;
          }
          EXPECT_NEAR(b.force, contact_line_force(c, d * deg), 1e-8 * b.force)
              << "r=" << r << " u*=" << u << " θ=" << th << " δ1=" << d;
        }
      }
}

// δ1 = 0.01° at high suction: a bridge of radius 1e-4 R2/r whose geometry is resolved to
// the same relative accuracy as a large one (tolerances scale with the profile's length).
TEST(HardCases, TinyFillingAngleKeepsRelativeAccuracy) {
  for (double u : {0.01, 1e5}) {
    const BridgeCase c{1.0, u, 0.0};
    const Bridge a = solve_from_filling_angle(c, 0.01 * deg, {1e-10, 100000});
    const Bridge b = solve_from_filling_angle(c, 0.01 * deg, {1e-13, 100000});
    ASSERT_TRUE(a.exists && b.exists);
    EXPECT_NEAR(a.delta2, a.delta1, 1e-8 * a.delta1);
    EXPECT_NEAR(a.separation, b.separation, 1e-7 * std::fabs(b.separation));
    EXPECT_NEAR(a.volume, b.volume, 1e-7 * std::fabs(b.volume));
  }
}

// Random interior of the box (fixed seed; ln r, ln u*, θ uniform): the same guarantees as at
// the corners, plus a bridge at S*_rup/2 and just below rupture. 200 cases, ~0.2 s.
TEST(HardCases, RandomCasesInTheParameterBox) {
  std::mt19937 gen(20261213);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const double r = std::exp(U(gen) * std::log(20.0));
    const double u = std::exp(std::log(0.01) + U(gen) * std::log(1e7));
    const double th = U(gen) * 80.0 * deg;
    const BridgeCase c{r, u, th};
    const ExactSolver s(c);
    const Rupture& rup = s.rupture();
    ASSERT_TRUE(rup.exists) << "r=" << r << " u*=" << u << " θ=" << th / deg;
    for (double S : {0.0, 0.5 * rup.separation, rup.separation * (1 - 1e-9)}) {
      const Bridge b = s.at_separation(S);
      ASSERT_TRUE(b.exists) << "r=" << r << " u*=" << u << " θ=" << th / deg << " S*=" << S;
      EXPECT_TRUE(finite(b));
      EXPECT_GT(b.volume, 0.0);
      EXPECT_GE(b.delta1, rup.delta1);
      EXPECT_NEAR(b.force, contact_line_force(c, b.delta1), 1e-8 * b.force);
    }
  }
}

// Both sides of the rupture separation, 1e-9 away, at the corners.
TEST(HardCases, WithinOneNanoOfRupture) {
  for (double r : {1.0, 20.0})
    for (double u : {0.01, 1e5})
      for (double th : {0.0, 80.0}) {
        const ExactSolver s({r, u, th * deg});
        const double Sr = s.rupture().separation;
        const Bridge in = s.at_separation(Sr - 1e-9), out = s.at_separation(Sr + 1e-9);
        EXPECT_TRUE(in.exists) << "r=" << r << " u*=" << u << " θ=" << th;
        EXPECT_TRUE(finite(in));
        EXPECT_FALSE(out.exists);
        EXPECT_TRUE(finite(out));
      }
}

} // namespace
} // namespace pendular::bridge
