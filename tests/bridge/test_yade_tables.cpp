// YADE capillary files: the structure YADE's reader (Law2_ScGeom_CapillaryPhys_Capillarity:
// r, number of D blocks, then per block a count line and 8-column rows
// [D*, u*, V*, F*, δ1°, δ2°, nn11, nn33]) and values equal to the exact solver.
#include <gtest/gtest.h>

#include <unistd.h> // getpid: temporary names unique per process

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bridge/exact_solver.hpp"
#include "bridge/yade_tables.hpp"

namespace pendular::bridge {
namespace {

struct Block {
  std::vector<std::vector<double>> rows;
};

std::vector<Block> read(const std::string& path, double& r, int cols) {
  std::ifstream f(path);
  int nD = 0;
  f >> r >> nD;
  std::vector<Block> blocks(nD);
  for (auto& b : blocks) {
    int n = 0;
    f >> n;
    std::string rest;
    std::getline(f, rest); // YADE ignores the rest of the count line
    b.rows.assign(n, std::vector<double>(cols));
    for (auto& row : b.rows)
      for (double& x : row) f >> x;
  }
  std::string extra;
  EXPECT_FALSE(f >> extra) << "trailing data after the last block";
  return blocks;
}

TEST(YadeTables, FileNamesAreYades) {
  EXPECT_EQ(yade_file_name(1.0), "M(r=1)");
  EXPECT_EQ(yade_file_name(1.25), "M(r=1.25)");
  EXPECT_EQ(yade_file_name(10.0), "M(r=10)");
}

TEST(YadeTables, StructureAndValuesForAnyContactAngle) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("pendular_yade_test_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  YadeTableSpec s;
  s.contact_angle = 30.0 * deg;
  s.radius_ratios = {1.0, 2.5};
  s.n_suctions = 12;
  s.n_separations = 9;
  s.max_suction = 500.0;
  const auto reps = write_yade_tables(s, dir);
  ASSERT_EQ(reps.size(), 2u);
  for (const auto& rep : reps) {
    double r = 0.0;
    const auto blocks = read(rep.path, r, 8);
    EXPECT_EQ(r, rep.radius_ratio);
    ASSERT_EQ(blocks.size(), 9u);
    // recompute with the writer's solver settings, so the rupture separations are identical
    const ExactSolver s0({r, 0.0, s.contact_angle}, s.solver);
    long rows = 0;
    double prevD = -1.0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const Block& b = blocks[k];
      ASSERT_GE(b.rows.size(), 1u) << "YADE's reader needs at least one row per block";
      const double D = b.rows[0][0];
      EXPECT_GT(D, prevD);
      prevD = D;
      if (k == 0) {
        EXPECT_EQ(D, 0.0);
      }
      EXPECT_EQ(b.rows[0][1], 0.0) << "every block starts at zero suction";
      double prevU = -1.0;
      for (const auto& row : b.rows) {
        EXPECT_EQ(row[0], D);
        EXPECT_GT(row[1], prevU);
        prevU = row[1];
        const ExactSolver e({r, row[1], s.contact_angle}, s.solver);
        ASSERT_LE(D, e.rupture().separation * (1 + 1e-9)) << "rows exist only below rupture";
        const Bridge x = e.at_separation(D);
        ASSERT_TRUE(x.exists) << "r=" << r << " u*=" << row[1] << " D*=" << D
                              << " S*_rup=" << e.rupture().separation;
        // D*, u* printed exactly (%.17g), values with 12 digits; node tolerance 1e-9
        EXPECT_NEAR(row[2], x.volume, 1e-7 * x.volume);
        EXPECT_NEAR(row[3], x.force, 1e-7 * x.force);
        EXPECT_NEAR(row[4], x.delta1 / deg, 1e-7 * x.delta1 / deg);
        EXPECT_NEAR(row[5], x.delta2 / deg, 1e-7 * x.delta2 / deg);
        EXPECT_NEAR(row[6], x.nn11, 1e-7 * x.nn11);
        EXPECT_NEAR(row[7], x.nn33, 1e-7 * x.nn33);
        ++rows;
      }
      // suctions missing from the block are those whose bridges break before D
      EXPECT_TRUE(
          b.rows.size() == 12u ||
          D > ExactSolver({r, s.max_suction, s.contact_angle}, s.solver).rupture().separation);
    }
    EXPECT_NEAR(prevD, s0.rupture().separation, 1e-12) << "last block at the zero-suction rupture";
    EXPECT_EQ(blocks.back().rows.size(), 1u);
    EXPECT_EQ(rows, rep.rows);
  }
  std::filesystem::remove_all(dir);
}

TEST(YadeTables, LegacySixColumnsAndInvalidSpecs) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("pendular_yade_test6_" + std::to_string(::getpid())))
                              .string();
  YadeTableSpec s;
  s.radius_ratios = {1.5};
  s.n_suctions = 4;
  s.n_separations = 3;
  s.max_suction = 50.0;
  s.nn_columns = false;
  const auto reps = write_yade_tables(s, dir);
  double r = 0.0;
  const auto blocks = read(reps[0].path, r, 6);
  EXPECT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].rows.size(), 4u);
  std::filesystem::remove_all(dir);
  s.radius_ratios = {0.5};
  EXPECT_NE(s.validate().find("radius ratio"), std::string::npos);
  EXPECT_THROW(write_yade_tables(s, dir), std::invalid_argument);
}

// The separation axis runs to the zero-suction rupture; where the exact solver has none
// (θ = 89.9°, r = 1: its limit there is 89.43°, docs/bridge.md §4.5) the writer refuses
// instead of writing blocks that all sit at D* = 0, and leaves no file.
TEST(YadeTables, NoZeroSuctionBridgeIsRefused) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("pendular_yade_test90_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  YadeTableSpec s;
  s.contact_angle = 89.9 * deg;
  s.radius_ratios = {1.0};
  s.n_suctions = 4;
  s.n_separations = 3;
  s.max_suction = 50.0;
  EXPECT_TRUE(s.validate().empty());
  EXPECT_THROW(write_yade_tables(s, dir), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / yade_file_name(1.0)));
  std::filesystem::remove_all(dir);
}

#ifdef _OPENMP
// DESIGN.md: results do not depend on the thread count. The files are byte-identical with one
// and two threads (work is split in fixed blocks of suctions).
TEST(YadeTables, IndependentOfThreadCount) {
  YadeTableSpec s;
  s.radius_ratios = {1.5};
  s.n_suctions = 24;
  s.n_separations = 6;
  s.max_suction = 300.0;
  const auto tmp = std::filesystem::temp_directory_path();
  std::string text[2];
  for (int t : {1, 2}) {
    const std::string dir =
        (tmp / ("pendular_yade_threads" + std::to_string(t) + "_" + std::to_string(::getpid())))
            .string();
    const int old = omp_get_max_threads();
    omp_set_num_threads(t);
    const auto reps = write_yade_tables(s, dir);
    omp_set_num_threads(old);
    std::ifstream f(reps[0].path);
    std::stringstream ss;
    ss << f.rdbuf();
    text[t - 1] = ss.str();
    std::filesystem::remove_all(dir);
  }
  EXPECT_FALSE(text[0].empty());
  EXPECT_EQ(text[0], text[1]);
}
#endif

// The automatic largest suction: mean contact filling angle at it equals the criterion.
TEST(YadeTables, MaxSuctionCriterion) {
  const double u = yade_max_suction(1.0, 0.0, 2.0 * deg, {1e-9, 20000});
  const Bridge b = ExactSolver({1.0, u, 0.0}).at_contact();
  EXPECT_NEAR(0.5 * (b.delta1 + b.delta2), 2.0 * deg, 1e-5 * deg);
}

} // namespace
} // namespace pendular::bridge
