// The tables' domain: every node holds a solution of the exact solver, a table is built only
// for θ in [0°, max_table_contact_angle_deg], and a node without a bridge refuses the table
// instead of entering it as a placeholder (the old build left ln F* = ln V* = ln δ = 0 there,
// so a lookup answered F* = V* = 1, δ = 1 rad).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bridge/capillary_table.hpp"
#include "bridge/exact_solver.hpp"
#include "bridge/table.hpp"

namespace pendular::bridge {
namespace {

// The grid a DEM run or the bridge query builds around r = 1.5, u* = 14 (radii within a
// factor 2, u* within a factor √2 either side).
TableSpec spec_at(double theta_deg) {
  TableSpec s;
  s.contact_angle = theta_deg * deg;
  s.r_max = 2.0;
  s.n_r = 9;
  s.u_min = 14.0 / std::sqrt(2.0);
  s.u_max = 14.0 * std::sqrt(2.0);
  s.n_u = 5;
  s.n_xi = 17;
  return s;
}

// At the edge of the range the table answers, and answers the exact solver's bridge: at
// θ = 89° the filling angles are below 1° and F*, V* vary over decades along the grid, so
// this is where interpolation is hardest. Tolerance 1e-4 relative: a hundred times the
// accuracy claimed for the default resolution (docs/accuracy.md, 1e-5), at fewer ξ nodes.
TEST(TableDomain, EdgeOfTheRangeAnswersTheExactBridge) {
  const BridgeTable t = BridgeTable::build(spec_at(max_table_contact_angle_deg));
  const ExactSolver s({1.5, 14.0, max_table_contact_angle_deg * deg}, {1e-10, 20000});
  ASSERT_TRUE(s.rupture().exists);
  EXPECT_NEAR(t.rupture_separation(1.5, 14.0), s.rupture().separation,
              1e-4 * s.rupture().separation);
  for (double frac : {0.0, 0.3, 0.9}) {
    const double S = frac * s.rupture().separation;
    const Bridge b = s.at_separation(S);
    const TableBridge tb = t.at(1.5, 14.0, S);
    ASSERT_TRUE(b.exists && tb.exists) << frac;
    EXPECT_NEAR(tb.force, b.force, 1e-4 * b.force) << frac;
    EXPECT_NEAR(tb.volume, b.volume, 1e-4 * b.volume) << frac;
    // δ1 + δ2 < 180° − 2θ = 2°: the placeholder δ = 1 rad = 57° would break this.
    EXPECT_LT(tb.delta1 + tb.delta2, 2.0 * deg) << frac;
  }
}

// Beyond the range, as near the exact solver's limit (between 89.8° and 89.85° at r = 1.5,
// u* = 14; lower, 89.43°, at r = 1 and u* <= 1, which this grid does not reach), the table
// is refused with the range named, whether or not the query point itself has a bridge.
TEST(TableDomain, ContactAngleBeyondTheRangeIsRefused) {
  EXPECT_TRUE(ExactSolver({1.5, 14.0, 89.8 * deg}).rupture().exists); // the switch
  EXPECT_FALSE(ExactSolver({1.5, 14.0, 89.85 * deg}).rupture().exists);
  for (double theta : {89.0 + 1e-6, 89.5, 89.8, 89.85, 89.9}) {
    const TableSpec s = spec_at(theta);
    EXPECT_NE(s.validate().find("outside the table's range [0°, 89°]"), std::string::npos)
        << theta << ": " << s.validate();
    EXPECT_THROW(BridgeTable::build(s), std::invalid_argument) << theta;
  }
  // The DEM's table (one suction, a radius range) is refused the same way, before any node.
  EXPECT_THROW(CapillaryTable::build({30e3, 0.073, 89.9 * deg}, 1.75e-5, 3.5e-5),
               std::invalid_argument);
}

// Up to the range's end the exact solver has every node over the whole domain the library
// accepts (r up to 1000, u* from 0 to 1e6): the constant is not a guess for one grid.
// Coarse grids, so this takes a fraction of a second.
TEST(TableDomain, EveryNodeOfTheDomainIsSolvedAtTheEdge) {
  struct Range {
    double r_max, u_min, u_max;
    int n_u;
  };
  for (const Range q : {Range{1000.0, 0.0, 0.0, 1}, Range{1000.0, 1e-3, 1.0, 4},
                        Range{1000.0, 1.0, 1e3, 4}, Range{1000.0, 1e3, 1e6, 4}}) {
    TableSpec s;
    s.contact_angle = max_table_contact_angle_deg * deg;
    s.r_max = q.r_max;
    s.n_r = 8;
    s.u_min = q.u_min;
    s.u_max = q.u_max;
    s.n_u = q.n_u;
    s.n_xi = 5;
    EXPECT_NO_THROW(BridgeTable::build(s)) << "u* in [" << q.u_min << ", " << q.u_max << "]";
  }
}

// A node the exact solver cannot solve (here: a profile bound of 10 integration steps, so
// the branch cannot be followed to contact) refuses the table and names the node; the old
// build filled it with placeholders and reported success.
TEST(TableDomain, NodeWithoutABridgeRefusesTheTable) {
  TableSpec s = spec_at(0.0);
  s.solver.max_steps = 10;
  try {
    BridgeTable::build(s);
    ADD_FAILURE() << "a table with unsolved nodes was built";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no bridge at the node r = "), std::string::npos) << m;
    EXPECT_NE(m.find("u* = "), std::string::npos) << m;
  }
}

// A stored table that declares nodes without a bridge (written by the old build) is refused.
TEST(TableDomain, StoredPlaceholderNodesAreRefused) {
  const BridgeTable t = BridgeTable::build(spec_at(10.0));
  EXPECT_NO_THROW(BridgeTable::from_arrays(t.spec(), t.rupture_nodes(), t.node_values(), 0));
  EXPECT_THROW(BridgeTable::from_arrays(t.spec(), t.rupture_nodes(), t.node_values(), 17),
               std::invalid_argument);
}

} // namespace
} // namespace pendular::bridge
