// Peak detection (postproc/peak.hpp) on synthetic loading curves: clean, with bounded and
// with Gaussian noise, monotone hardening, and the local slope used for the dilatancy rate.
#include "postproc/peak.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace {
using pendular::post::centred_moving_average;
using pendular::post::find_peak;
using pendular::post::local_slope;
using pendular::post::Peak;

// A dense-sand-like deviator curve: q = A·x·e^(1−x), x = ε/εp, peak A at ε = εp, then
// softening. 201 rows over ε ∈ [0, 0.2] (Δε = 1e-3), εp = 0.05.
constexpr double A = 30e3, eps_p = 0.05;
constexpr int rows = 201;
std::vector<double> strain() {
  std::vector<double> e(rows);
  for (int i = 0; i < rows; ++i) e[i] = 1e-3 * i;
  return e;
}
std::vector<double> softening_curve() {
  std::vector<double> q;
  for (double e : strain()) q.push_back(A * (e / eps_p) * std::exp(1 - e / eps_p));
  return q;
}

// Clean curve: the smoothed peak sits at the true peak row, and smoothing lowers it only
// by the curvature term: near the top q ≈ A(1 − (x−1)²/2), so the mean over ±2 rows
// (Δx = 0.02) is lower by A·(Δx²·(4+1+0+1+4)/5)/2 = A·4e-4 = 12 Pa.
TEST(PeakDetection, CleanCurve) {
  const Peak p = find_peak(softening_curve(), 5);
  EXPECT_TRUE(p.found);
  EXPECT_EQ(p.index, 50u);
  EXPECT_NEAR(p.value, A, A * 4.5e-4);
  EXPECT_LT(p.value, A); // an average of values ≤ A
}

// Bounded noise |e_i| ≤ a: the moving average of the noise is bounded by a and the
// maximum is 1-Lipschitz in the largest absolute value, so the peak moves by at most a,
// whatever the seed; and the row found is one where the clean smoothed curve is within 2a
// of its own peak (the peak moves along the curve by no more than the noise allows).
TEST(PeakDetection, BoundedNoiseMovesThePeakByAtMostItsSize) {
  const std::vector<double> clean = softening_curve();
  const Peak ref = find_peak(clean, 5);
  const std::vector<double> smooth_clean = centred_moving_average(clean, 5);
  const double a = 0.05 * A; // 5% fluctuations: larger than DEM curves show at the peak
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> noise(-a, a);
    std::vector<double> q = clean;
    for (double& v : q) v += noise(rng);
    const Peak p = find_peak(q, 5);
    ASSERT_TRUE(p.found) << "seed " << seed;
    ASSERT_LE(std::abs(p.value - ref.value), a) << "seed " << seed;
    ASSERT_GE(smooth_clean[p.index], ref.value - 2 * a) << "seed " << seed;
  }
}

// Gaussian noise σ (2% of the peak, 1000 seeds): the raw maximum (the largest unsmoothed
// value) picks the largest of the ~20 rows within σ of the top and overshoots by ≈
// σ·√(2 ln 20) ≈ 2.4σ; the average over w rows has σ/√w, so the smoothed peak stays near
// the clean one. Measured (seeded, reproducible): within σ of A in 94.7% of seeds for
// w = 5 (worst 1.54σ) and in 100% for w = 9 (worst 0.97σ), the raw maximum in 8.7%: hence
// the default window of 9 rows (postproc/run_summary.hpp).
// Asserted with margin: w = 5 ≥ 90% and worst < 2σ; w = 9 ≥ 99%; raw < 20%.
TEST(PeakDetection, GaussianNoiseSmoothingKeepsThePeakWithinTheNoise) {
  const std::vector<double> clean = softening_curve();
  const double sigma = 0.02 * A;
  const int seeds = 1000;
  int within5 = 0, within9 = 0, raw_within = 0;
  double worst5 = 0, worst9 = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(std::uint64_t(seed) * 7919);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> q = clean;
    for (double& v : q) v += noise(rng);
    const Peak p5 = find_peak(q, 5), p9 = find_peak(q, 9);
    ASSERT_TRUE(p5.found && p9.found) << "seed " << seed;
    within5 += std::abs(p5.value - A) <= sigma;
    within9 += std::abs(p9.value - A) <= sigma;
    raw_within += std::abs(*std::max_element(q.begin(), q.end()) - A) <= sigma;
    worst5 = std::max(worst5, std::abs(p5.value - A) / sigma);
    worst9 = std::max(worst9, std::abs(p9.value - A) / sigma);
  }
  std::printf("within sigma: w=5 %d, w=9 %d, raw %d of %d; worst w=5 %.3f, w=9 %.3f sigma\n",
              within5, within9, raw_within, seeds, worst5, worst9);
  EXPECT_GE(within5, 0.90 * seeds);
  EXPECT_LT(worst5, 2.0);
  EXPECT_GE(within9, 0.99 * seeds);
  EXPECT_LT(raw_within, 0.2 * seeds);
}

// Monotone hardening (q still rising at the end): no peak, flagged, with or without
// noise; a noisy curve rising by more than the noise over the last window keeps its
// smoothed maximum in the last window.
TEST(PeakDetection, MonotoneHardeningIsFlagged) {
  std::vector<double> q;
  for (double e : strain()) q.push_back(A * (1 - std::exp(-e / 0.03)) + 50e3 * e);
  const Peak clean = find_peak(q, 5);
  EXPECT_FALSE(clean.found);
  EXPECT_EQ(clean.index, std::size_t(rows - 1)); // where the maximum is; not a peak
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> noise(-30.0, 30.0); // < rise over 5 rows (~250 Pa)
    std::vector<double> n = q;
    for (double& v : n) v += noise(rng);
    ASSERT_FALSE(find_peak(n, 5).found) << "seed " << seed;
  }
  // A linear ramp: the last row is the maximum.
  std::vector<double> ramp(50);
  for (int i = 0; i < 50; ++i) ramp[i] = i;
  EXPECT_FALSE(find_peak(ramp, 5).found);
  EXPECT_FALSE(find_peak({}, 5).found);
}

// A peak just outside the last window is a peak; one inside it is not.
TEST(PeakDetection, LastWindowBoundary) {
  std::vector<double> q(20, 0.0);
  q[14] = 1; // 14 + 5 < 20: a peak
  EXPECT_TRUE(find_peak(q, 1).found);
  EXPECT_TRUE(find_peak(q, 5).found);
  q[14] = 0, q[16] = 1; // 16 + 5 ≥ 20: in the last window
  EXPECT_FALSE(find_peak(q, 5).found);
  EXPECT_TRUE(find_peak(q, 1).found); // unsmoothed, only the last row is excluded
}

TEST(PeakDetection, MovingAverageShrinksAtTheEnds) {
  const std::vector<double> v = {1, 2, 3, 4, 10};
  const std::vector<double> s = centred_moving_average(v, 3);
  EXPECT_DOUBLE_EQ(s[0], 1.5);
  EXPECT_DOUBLE_EQ(s[1], 2.0);
  EXPECT_DOUBLE_EQ(s[3], 17.0 / 3.0);
  EXPECT_DOUBLE_EQ(s[4], 7.0);
}

// The dilatancy slope: exact on a line, the least-squares slope of the window otherwise.
TEST(LocalSlope, LineAndParabola) {
  std::vector<double> x, line, parab;
  for (int i = 0; i < 11; ++i) {
    x.push_back(0.01 * i);
    line.push_back(0.3 - 0.4 * x.back());
    parab.push_back(x.back() * x.back());
  }
  EXPECT_NEAR(local_slope(x, line, 5, 5), -0.4, 1e-12);
  EXPECT_NEAR(local_slope(x, line, 0, 5), -0.4, 1e-12); // shrunk window at the start
  // The least-squares slope of x² over a symmetric window is exactly 2·x_centre.
  EXPECT_NEAR(local_slope(x, parab, 5, 5), 2 * 0.05, 1e-12);
  EXPECT_NEAR(local_slope(x, parab, 5, 1), 2 * 0.05, 1e-12); // never fewer than 3 rows
  EXPECT_TRUE(std::isnan(local_slope({1, 1, 1}, {1, 2, 3}, 1, 3)));
}

} // namespace
