// The DEM's view: dimensional force, volume, filling angles and reach for
// polydisperse pairs, radii 17.5–35 µm (the paper's grading), γ = 0.073 N/m, Δu from 1 kPa
// to 5 MPa; compared with the exact solver in SI units.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bridge/capillary_table.hpp"
#include "bridge/exact_solver.hpp"

namespace pendular::bridge {
namespace {

constexpr double kRmin = 1.75e-5, kRmax = 3.5e-5, kGamma = 0.073;

struct Exact {
  bool exists;
  double F, V, Srup, d1, d2;
};
Exact exact(double Ra, double Rb, double Un, double du, double theta) {
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  const ExactSolver s({R2 / R1, du * R2 / kGamma, theta});
  const Bridge b = s.at_separation(std::max(Un, 0.0) / R2);
  return {b.exists,
          2 * pi * kGamma * R2 * b.force,
          R2 * R2 * R2 * b.volume,
          R2 * s.rupture().separation,
          b.delta1,
          b.delta2};
}

// Random pairs in the radius range, separations up to 1.2× the exact reach: the force
// within 1e-4 relative (the table's accuracy contract), reach within 1e-5, existence agreeing
// except within that reach error of the edge.
TEST(CapillaryTable, PolydispersePairsMatchTheExactSolverInSIUnits) {
  for (double du : {1e3, 1e5, 5e6}) {
    const CapillaryTable t = CapillaryTable::build({du, kGamma, 0.0}, kRmin, kRmax);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> R(kRmin, kRmax), U(0.0, 1.2);
    for (int n = 0; n < 25; ++n) {
      const double Ra = R(gen), Rb = R(gen);
      const double reach = exact(Ra, Rb, 0.0, du, 0.0).Srup;
      const double Un = U(gen) * reach;
      const Exact e = exact(Ra, Rb, Un, du, 0.0);
      const PairBridge p = t.at(Ra, Rb, Un);
      EXPECT_NEAR(t.rupture_separation(Ra, Rb), reach, 1e-5 * reach) << "Δu=" << du;
      if (std::fabs(Un - reach) < 1e-5 * reach) continue;
      ASSERT_EQ(p.exists, e.exists) << "Δu=" << du << " Un/reach=" << Un / reach;
      if (!e.exists) continue;
      EXPECT_NEAR(p.force, e.F, 1e-4 * e.F) << "Δu=" << du;
      EXPECT_NEAR(p.volume, e.V, 1e-4 * e.V) << "Δu=" << du;
      // δ1 is on the smaller sphere: delta_a belongs to Ra
      EXPECT_NEAR(p.delta_a, Ra <= Rb ? e.d1 : e.d2, 1e-4 * e.d1);
      EXPECT_NEAR(p.delta_b, Ra <= Rb ? e.d2 : e.d1, 1e-4 * e.d1);
    }
    EXPECT_EQ(t.fallbacks(), 0u);
  }
}

// Argument order only swaps the filling angles; overlap gives the contact value; the
// maximum reach bounds every pair's reach (the neighbour grid sizes itself with it).
TEST(CapillaryTable, ConventionsOfTheHotLoopInterface) {
  const CapillaryTable t = CapillaryTable::build({2e4, kGamma, 20.0 * deg}, kRmin, kRmax);
  // the documented default resolution for radii within a factor 2 (docs/bridge.md §4.3)
  EXPECT_EQ(t.table().spec().n_r, 9);
  EXPECT_EQ(t.table().spec().n_u, 5);
  EXPECT_EQ(t.table().spec().n_xi, 33);
  const PairBridge ab = t.at(2e-5, 3e-5, 1e-7), ba = t.at(3e-5, 2e-5, 1e-7);
  ASSERT_TRUE(ab.exists);
  EXPECT_EQ(ab.force, ba.force);
  EXPECT_EQ(ab.delta_a, ba.delta_b);
  EXPECT_LT(ab.delta_b, ab.delta_a); // the larger sphere has the smaller filling angle
  const PairBridge c = t.at(2e-5, 3e-5, 0.0), o = t.at(2e-5, 3e-5, -1e-8);
  EXPECT_EQ(c.force, o.force);
  const double reach = t.max_rupture_separation();
  for (double Ra : {kRmin, 2.5e-5, kRmax})
    for (double Rb : {kRmin, 3e-5, kRmax}) EXPECT_LE(t.rupture_separation(Ra, Rb), reach);
  EXPECT_FALSE(t.at(2e-5, 3e-5, 1.01 * t.rupture_separation(2e-5, 3e-5)).exists);
}

// Outside the declared radius range the table does not guess: the exact solver answers
// (counted), so the force is still right.
TEST(CapillaryTable, OutOfRangePairsFallBackToTheExactSolver) {
  const CapillaryTable t = CapillaryTable::build({1e5, kGamma, 0.0}, kRmin, kRmax);
  const double Ra = 1e-5, Rb = 3e-5, Un = 1e-8;
  const PairBridge p = t.at(Ra, Rb, Un);
  const Exact e = exact(Ra, Rb, Un, 1e5, 0.0);
  ASSERT_TRUE(p.exists && e.exists);
  EXPECT_NEAR(p.force, e.F, 1e-9 * e.F);
  EXPECT_EQ(t.fallbacks(), 1u);
}

TEST(CapillaryTable, ZeroSuctionAndInvalidInput) {
  const CapillaryTable t = CapillaryTable::build({0.0, kGamma, 0.0}, kRmin, kRmax);
  const Exact e = exact(2e-5, 3e-5, 1e-6, 0.0, 0.0);
  EXPECT_NEAR(t.at(2e-5, 3e-5, 1e-6).force, e.F, 1e-4 * e.F);
  EXPECT_THROW(CapillaryTable::build({-1.0, kGamma, 0.0}, kRmin, kRmax), std::invalid_argument);
  EXPECT_THROW(CapillaryTable::build({1e3, 0.0, 0.0}, kRmin, kRmax), std::invalid_argument);
  EXPECT_THROW(CapillaryTable::build({1e3, kGamma, 0.0}, kRmax, kRmin), std::invalid_argument);
  EXPECT_THROW(CapillaryTable::build({1e3, kGamma, 0.0}, kRmin, kRmax, {0.0, 0.18, 33, 1e-8}),
               std::invalid_argument);
  EXPECT_THROW(CapillaryTable::build({1e3, kGamma, 0.0}, kRmin, kRmax, {1e-9, 0.18, 33, 1e-8}),
               std::invalid_argument); // too many nodes: refused, not attempted
}

} // namespace
} // namespace pendular::bridge
