#pragma once
// Peak of a noisy loading curve.
//
// Smoothing: DEM deviator curves fluctuate (force-chain buckling), so the peak is the
// maximum of the centred moving average of `window` consecutive series rows (an odd
// window w = 2h + 1 averages rows i − h … i + h; the average shrinks to the rows that
// exist at the two ends). Every other quantity reported "at peak" is the same average of
// its own column at the same row, so all describe one state.
//
// Robustness (tested in tests/postproc/test_peak.cpp): the moving average and the
// maximum are both 1-Lipschitz in the largest absolute value, so noise bounded by a
// moves the reported peak by at most a, whatever its distribution; for independent
// noise of standard deviation σ the average over w rows has σ/√w, which keeps the
// smoothed peak within σ of the clean one where the raw maximum is biased upwards by
// about σ·√(2 ln k) (k: rows near the top of the curve).
//
// No peak: a curve whose smoothed maximum lies in the last `window` rows is still
// hardening at the end of the test. It is flagged (found = false), never given its last
// value as a peak.
#include <cstddef>
#include <vector>

namespace pendular::post {

struct Peak {
  bool found = false;    // false: monotone hardening up to the end (or an empty curve)
  std::size_t index = 0; // row of the peak (centre of the window)
  double value = 0.0;    // smoothed value at the peak
};

std::vector<double> centred_moving_average(const std::vector<double>& v, std::size_t window);
Peak find_peak(const std::vector<double>& v, std::size_t window);

/// Least-squares slope dy/dx over the rows of the centred window of `window` rows around
/// `index` (at least 3 rows; fewer at the two ends). Returns NaN when the x values of
/// those rows coincide (no slope can be measured).
double local_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t index,
                   std::size_t window);

} // namespace pendular::post
