// Dimensionless tables: exactness at nodes, the rupture edge, contact, and the interpolation
// error against the exact solver with its convergence.
#include <gtest/gtest.h>

#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bridge/exact_solver.hpp"
#include "bridge/table.hpp"

namespace pendular::bridge {
namespace {

TableSpec small_spec() {
  TableSpec s;
  s.contact_angle = 10.0 * deg;
  s.r_min = 1.0;
  s.r_max = 2.0;
  s.n_r = 9;
  s.u_min = 100.0;
  s.u_max = 200.0;
  s.n_u = 5;
  s.n_xi = 33;
  return s;
}

const BridgeTable& table() {
  static const BridgeTable t = BridgeTable::build(small_spec());
  return t;
}

// Interpolation reproduces node values exactly (Lagrange weights are 1/0 at nodes); the
// nodes hold the exact solver's values (node tolerance 1e-8 → agreement to ~1e-7).
TEST(Table, NodesReproduceTheExactSolver) {
  const BridgeTable& t = table();
  for (int i : {0, 4, 8})
    for (int j : {0, 2, 4}) {
      const double r = std::exp(std::log(2.0) * i / 8.0),
                   u = 100.0 * std::exp(std::log(2.0) * j / 4.0);
      const ExactSolver s({r, u, 10.0 * deg});
      const double Sr = s.rupture().separation;
      EXPECT_NEAR(t.rupture_separation(r, u), Sr, 1e-7 * Sr);
      for (int k : {0, 8, 32}) {
        const double xi = k / 32.0, S = Sr * (1 - xi * xi);
        const Bridge b = s.at_separation(S);
        const TableBridge tb = t.at(r, u, t.rupture_separation(r, u) * (1 - xi * xi));
        ASSERT_TRUE(b.exists && tb.exists);
        EXPECT_NEAR(tb.force, b.force, 1e-7 * b.force);
        EXPECT_NEAR(tb.volume, b.volume, 1e-7 * b.volume);
        EXPECT_NEAR(tb.delta1, b.delta1, 1e-7 * b.delta1);
      }
    }
}

// The edge is exact: a bridge (finite, at its rupture values) at S*_rup, none just beyond;
// approaching the edge the force tends to the rupture force, not to zero.
TEST(Table, RuptureEdgeIsPreservedWithoutBlending) {
  const BridgeTable& t = table();
  for (double r : {1.0, 1.37, 2.0})
    for (double u : {100.0, 141.0, 200.0}) {
      const double Sr = t.rupture_separation(r, u);
      const TableBridge at = t.at(r, u, Sr);
      const TableBridge beyond = t.at(r, u, Sr * (1 + 1e-12));
      ASSERT_TRUE(at.exists);
      EXPECT_FALSE(beyond.exists);
      EXPECT_EQ(beyond.force, 0.0);
      const Bridge e = ExactSolver({r, u, 10.0 * deg}).rupture().bridge;
      EXPECT_NEAR(at.force, e.force, 1e-4 * e.force);
      const TableBridge near = t.at(r, u, Sr * (1 - 1e-9));
      EXPECT_NEAR(near.force, at.force, 1e-3 * at.force);
    }
}

// Un <= 0: the value at contact (DESIGN.md: "For Un <= 0 the force is that at Un = 0").
TEST(Table, OverlapUsesTheContactValue) {
  const BridgeTable& t = table();
  const TableBridge c = t.at(1.5, 150.0, 0.0), o = t.at(1.5, 150.0, -0.01);
  ASSERT_TRUE(c.exists && o.exists);
  EXPECT_EQ(c.force, o.force);
  EXPECT_EQ(c.volume, o.volume);
}

// Accuracy contract of the default resolution (docs/accuracy.md): max |ΔF*|/F* and
// |ΔV*|/V* below 1e-4, S*_rup below 1e-5, measured at 120 random off-grid points against
// the exact solver; and the error falls at least 8× when every spacing halves (cubic
// interpolation: 16× asymptotically).
TEST(Table, InterpolationErrorIsBoundedAndConverges) {
  const TableError e = table().measure_error(120);
  EXPECT_EQ(e.samples + e.edge_mismatches, 120);
  EXPECT_LT(e.force_max, 1e-4);
  EXPECT_LT(e.volume_max, 1e-4);
  EXPECT_LT(e.rupture_max, 1e-5);
  TableSpec coarse = small_spec();
  coarse.n_r = 5;
  coarse.n_u = 3;
  coarse.n_xi = 17;
  const TableError ec = BridgeTable::build(coarse).measure_error(120);
  EXPECT_GT(ec.force_max / e.force_max, 8.0);
  EXPECT_GT(ec.volume_max / e.volume_max, 8.0);
}

// One suction: u* axis with a single node, any u* (the table answers for that one).
TEST(Table, SingleSuctionTable) {
  TableSpec s = small_spec();
  s.u_min = s.u_max = 0.0; // zero pressure, the case YADE's files start with
  s.n_u = 1;
  const BridgeTable t = BridgeTable::build(s);
  const ExactSolver e({1.3, 0.0, 10.0 * deg});
  const Bridge b = e.at_separation(0.1);
  const TableBridge tb = t.at(1.3, 0.0, 0.1);
  ASSERT_TRUE(b.exists && tb.exists);
  EXPECT_NEAR(tb.force, b.force, 1e-4 * b.force);
}

#ifdef _OPENMP
// DESIGN.md: results do not depend on the thread count; table nodes are bit-identical.
TEST(Table, IndependentOfThreadCount) {
  TableSpec s = small_spec();
  s.n_xi = 9;
  const int old = omp_get_max_threads();
  omp_set_num_threads(1);
  const BridgeTable a = BridgeTable::build(s);
  omp_set_num_threads(2);
  const BridgeTable b = BridgeTable::build(s);
  omp_set_num_threads(old);
  EXPECT_EQ(a.node_values(), b.node_values());
  EXPECT_EQ(a.rupture_nodes(), b.rupture_nodes());
}
#endif

TEST(Table, InvalidSpecsAreRefusedWithTheFieldNamed) {
  TableSpec s = small_spec();
  s.n_u = 3;
  s.u_min = 0.0;
  EXPECT_NE(s.validate().find("u_min"), std::string::npos);
  s = small_spec();
  s.r_min = 0.5;
  EXPECT_NE(s.validate().find("radius-ratio"), std::string::npos);
  EXPECT_THROW(BridgeTable::build(s), std::invalid_argument);
}

} // namespace
} // namespace pendular::bridge
