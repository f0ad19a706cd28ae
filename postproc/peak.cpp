#include "postproc/peak.hpp"
#include <algorithm>
#include <limits>

namespace pendular::post {

std::vector<double> centred_moving_average(const std::vector<double>& v, std::size_t window) {
  const std::size_t n = v.size();
  const std::size_t half = window / 2;
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half ? i - half : 0, hi = std::min(n, i + half + 1);
    double s = 0.0;
    for (std::size_t k = lo; k < hi; ++k) s += v[k];
    out[i] = s / double(hi - lo); // shrinks at the ends
  }
  return out;
}

Peak find_peak(const std::vector<double>& v, std::size_t window) {
  Peak p;
  if (v.empty()) return p;
  const std::vector<double> s = centred_moving_average(v, std::max<std::size_t>(window, 1));
  p.index = std::size_t(std::max_element(s.begin(), s.end()) - s.begin());
  p.value = s[p.index];
  p.found = p.index + std::max<std::size_t>(window, 1) < s.size();
  return p;
}

double local_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t index,
                   std::size_t window) {
  const std::size_t n = std::min(x.size(), y.size());
  const std::size_t half = std::max<std::size_t>(window, 3) / 2;
  if (index >= n) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t lo = index >= half ? index - half : 0, hi = std::min(n, index + half + 1);
  double xbar = 0.0, ybar = 0.0;
  for (std::size_t k = lo; k < hi; ++k) xbar += x[k], ybar += y[k];
  xbar /= double(hi - lo), ybar /= double(hi - lo);
  double sxx = 0.0, sxy = 0.0; // centred sums (two-pass)
  for (std::size_t k = lo; k < hi; ++k) {
    sxx += (x[k] - xbar) * (x[k] - xbar);
    sxy += (x[k] - xbar) * (y[k] - ybar);
  }
  return sxx > 0.0 ? sxy / sxx : std::numeric_limits<double>::quiet_NaN();
}

} // namespace pendular::post
