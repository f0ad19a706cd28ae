// The moves between padded rows and lane columns (engine/lane_transpose.hpp), built twice:
// with the project's flags (AVX on the build machines) and, as pendular_lane_fallback_tests,
// with AVX disabled, so that both versions are held to the same placements. Moves copy
// doubles without arithmetic, so every value must arrive bit for bit, the padding as 0;
// the values below are distinct (a mixed-up shuffle misplaces one) and include -0.0, which
// a move through an addition (x + 0) would turn into +0.0, a subnormal and infinities.
#include "engine/lane_transpose.hpp"
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>

#if defined(__AVX__)
#define LANE_SUITE LaneTransposeAvx
#else
#define LANE_SUITE LaneTransposeScalar
#endif

namespace {
using namespace pendular;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Distinct values by row and component.
double value(int row, int component) {
  switch (4 * row + component) {
  case 1:
    return -0.0;
  case 6:
    return std::numeric_limits<double>::denorm_min();
  case 9:
    return std::numeric_limits<double>::infinity();
  case 14:
    return -std::numeric_limits<double>::infinity();
  default:
    return (row + 1) * 1.5 + component * 0.0625 + 1e-17 * (4 * row + component);
  }
}
} // namespace

TEST(LANE_SUITE, RowsToColumnsPlacesEachComponentOfEachRow) {
  // Six rows, four of them read in the order 3, 0, 2, 1 through offsets (as the pair loop
  // reads spheres): rows 0-3 hold the -0.0, the subnormal and the infinities.
  alignas(32) double rows[6][4];
  for (int r = 0; r < 6; ++r) {
    for (int a = 0; a < 3; ++a) rows[r][a] = value(r, a);
    rows[r][3] = 0.0;
  }
  const int order[4] = {3, 0, 2, 1};
  const std::size_t at[4] = {12, 0, 8, 4};
  alignas(32) double x[4], y[4], z[4];
  lanes::rows_to_columns(rows[0], at, x, y, z);
  for (int q = 0; q < 4; ++q) {
    EXPECT_TRUE(same_bits(x[q], value(order[q], 0))) << "lane " << q;
    EXPECT_TRUE(same_bits(y[q], value(order[q], 1))) << "lane " << q;
    EXPECT_TRUE(same_bits(z[q], value(order[q], 2))) << "lane " << q;
  }
}

TEST(LANE_SUITE, ColumnsToRowsWritesEachLaneToItsRowWithZeroPadding) {
  alignas(32) double x[4], y[4], z[4];
  for (int q = 0; q < 4; ++q) x[q] = value(q, 0), y[q] = value(q, 1), z[q] = value(q, 2);
  // Scattered rows (offsets 12, 4, 20, 0), the padding filled with NaN beforehand.
  alignas(32) double rows[6][4];
  for (auto& r : rows)
    for (double& c : r) c = std::numeric_limits<double>::quiet_NaN();
  const std::size_t at[4] = {12, 4, 20, 0};
  lanes::columns_to_rows(x, y, z, rows[0], at);
  const int target[4] = {3, 1, 5, 0};
  for (int q = 0; q < 4; ++q) {
    const double* r = rows[target[q]];
    EXPECT_TRUE(same_bits(r[0], x[q]) && same_bits(r[1], y[q]) && same_bits(r[2], z[q]))
        << "lane " << q;
    EXPECT_TRUE(same_bits(r[3], 0.0)) << "lane " << q;
  }
  // Rows no lane names are untouched.
  EXPECT_TRUE(std::isnan(rows[2][0]) && std::isnan(rows[4][3]));
  // The contiguous form is the same placement at offsets 0, 4, 8, 12.
  alignas(32) double block[4][4];
  lanes::columns_to_rows(x, y, z, block);
  for (int q = 0; q < 4; ++q)
    EXPECT_TRUE(same_bits(block[q][0], x[q]) && same_bits(block[q][1], y[q]) &&
                same_bits(block[q][2], z[q]) && same_bits(block[q][3], 0.0));
}

TEST(LANE_SUITE, RowSumsArePerComponentScalarSums) {
  alignas(32) double sum[4] = {1.0, -2.5, 1e308, 0.0};
  alignas(32) const double row[4] = {0.1, -0.0, 1e308, 0.0};
  lanes::add_row(sum, row);
  EXPECT_TRUE(same_bits(sum[0], 1.0 + 0.1));
  EXPECT_TRUE(same_bits(sum[1], -2.5));
  EXPECT_EQ(sum[2], std::numeric_limits<double>::infinity()); // 2e308 overflows, as a scalar sum
  EXPECT_TRUE(same_bits(sum[3], 0.0));
  lanes::subtract_row(sum, row);
  EXPECT_TRUE(same_bits(sum[0], (1.0 + 0.1) - 0.1));
  EXPECT_TRUE(same_bits(sum[3], 0.0)); // 0 − 0 = +0: the padding stays 0
}
