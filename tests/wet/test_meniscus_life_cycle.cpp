// Two spheres pulled apart quasi-statically at fixed suction (Scholtès 2009, fig.
// CapillaryLaw): the DEM force equals the Young-Laplace solution at each separation,
// the bridge breaks at the rupture separation, does not re-form until contact, and the
// drying and wetting branches start differently.
#include "support/two_spheres.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

using namespace pendular;

namespace {
using namespace pendular::test_support;
using Pair = TwoSpheres;

// Independent reference: the exact Young-Laplace solver, dimensionless by R2.
bridge::ExactSolver exact() {
  return bridge::ExactSolver(pair_case());
}
} // namespace

TEST(MeniscusLifeCycle, ForceFollowsYoungLaplaceAndBreaksAtRupture) {
  const bridge::ExactSolver ref = exact();
  const double s_rup = ref.rupture().separation * R2;
  ASSERT_GT(s_rup, 0.0);
  Pair pair(0.0);
  pair.wet(physics::HydraulicBranch::wetting);
  // At contact: the Un = 0 force (also for a small overlap, elastic part aside).
  const double f0 = dimensional_force(ref.at_contact().force);
  auto [fc, ec] = pair.at(0.0);
  EXPECT_TRUE(ec);
  // Table interpolation error is below 1e-4 relative (tests/bridge); allow 2e-4.
  EXPECT_NEAR(fc / f0, 1.0, 2e-4);
  // Pulled apart in 40 steps up to just below rupture: force = exact at each separation.
  for (int k = 1; k <= 40; ++k) {
    const double un = s_rup * (k / 40.0) * (1 - 1e-6);
    auto [f, e] = pair.at(un);
    ASSERT_TRUE(e) << "broke early at Un = " << un;
    const double fe = dimensional_force(ref.at_separation(un / R2).force);
    EXPECT_NEAR(f / fe, 1.0, 2e-4) << "Un/U_rup = " << un / s_rup;
  }
  // Just beyond rupture (relative 1e-4, above the table's rupture accuracy of 1e-5): gone.
  auto [fb, eb] = pair.at(s_rup * (1 + 1e-4));
  EXPECT_FALSE(eb);
  EXPECT_EQ(fb, 0.0);
  // Back within reach but not in contact: no re-forming (U_creation = 0).
  for (double frac : {0.9, 0.5, 0.1, 1e-6}) {
    auto [f, e] = pair.at(s_rup * frac);
    EXPECT_FALSE(e) << frac;
    EXPECT_EQ(f, 0.0) << frac;
  }
  // Contact: it forms again.
  auto [fr, er] = pair.at(-1e-9);
  EXPECT_TRUE(er);
  EXPECT_GT(fr, 0.0);
}

TEST(MeniscusLifeCycle, DryingStartFormsStretchedBridgesWettingDoesNot) {
  const double s_rup = exact().rupture().separation * R2;
  for (const auto branch : {physics::HydraulicBranch::drying, physics::HydraulicBranch::wetting}) {
    Pair pair(0.5 * s_rup); // separated grains within rupture distance
    pair.wet(branch);
    auto [f, e] = pair.at(0.5 * s_rup);
    const bool drying = branch == physics::HydraulicBranch::drying;
    EXPECT_EQ(e, drying);
    EXPECT_EQ(f > 0.0, drying);
    // Afterwards the branch no longer matters: a broken bridge only re-forms at contact.
    pair.at(1.01 * s_rup);
    auto [f2, e2] = pair.at(0.5 * s_rup);
    EXPECT_FALSE(e2);
    EXPECT_EQ(f2, 0.0);
  }
}

TEST(MeniscusLifeCycle, StepLookupIsTheTableForceExactly) {
  // The force-only lookup (what the per-meniscus profile reproduces, next test) and the
  // full lookup of series and snapshots must give the same force bit for bit, and agree on
  // where the bridge exists, or Sr/Km/<Fcap> would describe another state than the step's.
  physics::CapillaryParams p;
  p.suction = suction;
  Pair pair(0.0);
  const auto table = loading::build_capillary_table(pair.sim, p, 1.0);
  int checked = 0, beyond = 0;
  for (int k = 0; k < 2000; ++k) {
    const double ra = R1 + (R2 - R1) * ((k * 7919) % 1000) / 999.0;
    const double rb = R1 + (R2 - R1) * ((k * 104729) % 1000) / 999.0;
    const double un = (((k * 31337) % 2001) / 1000.0 - 0.2) * table->rupture_separation(ra, rb);
    const bridge::PairBridge b = table->at(ra, rb, un);
    const double f = table->force(ra, rb, un);
    EXPECT_EQ(b.exists, f >= 0.0) << ra << " " << rb << " " << un;
    if (b.exists) {
      EXPECT_EQ(b.force, f);
      ++checked;
    } else {
      ++beyond;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(beyond, 500);
}

TEST(MeniscusLifeCycle, PerMeniscusProfileAgreesWithTheFullLookup) {
  // The step looks the force up through the pair's profile (bridge::MeniscusProfile): the
  // (r, u*) stencils contracted once per ξ cell. Where the bridge exists must agree exactly
  // (same S*_rup, same test), and the force to round-off: the profile only reassociates the
  // 64-term sum Σ w_r·w_u·w_ξ·ln F* (|terms| < ~10), an error of order 64·ε·10 ≈ 1e-13 in
  // ln F*, so 1e-12 relative in F — seven orders below the table's own interpolation error
  // (|ΔF|/F ≈ 1e-5, docs/accuracy.md), i.e. the two are the same law.
  constexpr double tol = 1e-12;
  physics::CapillaryParams p;
  p.suction = suction;
  Pair pair(0.0);
  const auto table = loading::build_capillary_table(pair.sim, p, 1.0);
  int checked = 0, beyond = 0;
  double worst = 0.0;              // largest relative difference seen, reported as a test property
  for (int k = 0; k < 2000; ++k) { // fresh profile per call
    const double ra = R1 + (R2 - R1) * ((k * 7919) % 1000) / 999.0;
    const double rb = R1 + (R2 - R1) * ((k * 104729) % 1000) / 999.0;
    const double un = (((k * 31337) % 2001) / 1000.0 - 0.2) * table->rupture_separation(ra, rb);
    bridge::MeniscusProfile prof;
    const double f = table->force(ra, rb, un), fp = table->force(ra, rb, un, prof);
    ASSERT_EQ(f >= 0.0, fp >= 0.0) << ra << " " << rb << " " << un;
    if (f >= 0.0) {
      EXPECT_NEAR(fp / f, 1.0, tol) << ra << " " << rb << " " << un;
      worst = std::max(worst, std::fabs(fp / f - 1.0));
      ++checked;
    } else {
      EXPECT_EQ(fp, -1.0);
      ++beyond;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(beyond, 500);
  // One profile reused along a path that crosses every ξ cell, both ways, past rupture and
  // back into contact: the window follows ξ.
  const double ra = 0.8 * R2, rb = R2 * 0.97;
  const double s_rup = table->rupture_separation(ra, rb);
  bridge::MeniscusProfile prof;
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k <= 400; ++k) {
      const double t = (pass == 0 ? k : 400 - k) / 400.0;
      const double un = (1.05 * t - 0.02) * s_rup;
      const double f = table->force(ra, rb, un), fp = table->force(ra, rb, un, prof);
      ASSERT_EQ(f >= 0.0, fp >= 0.0) << un;
      if (f >= 0.0) {
        EXPECT_NEAR(fp / f, 1.0, tol) << un / s_rup;
        worst = std::max(worst, std::fabs(fp / f - 1.0));
      }
    }
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
  RecordProperty("max_relative_difference", worst_text);
  // A pair outside the table's radius range falls back to the exact solver in both forms.
  bridge::MeniscusProfile out;
  EXPECT_EQ(table->force(R1, 1.5 * R2, 0.1 * s_rup), table->force(R1, 1.5 * R2, 0.1 * s_rup, out));
  EXPECT_LT(out.s_rup, 0.0); // marked as answered by the exact solver
}
