#include "physics/menisci_fusion.hpp"
#include <algorithm>
#include <cmath>

namespace pendular::physics {

std::vector<std::uint8_t> detect_fused_menisci(const SphereVectors& x,
                                               const std::vector<MeniscusGeometry>& m) {
  const std::size_t n = x.size();
  // Menisci per grain (CSR), each entry: meniscus index and which end is this grain.
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const auto& b : m) {
    ++offset[b.first + 1];
    ++offset[b.second + 1];
  }
  for (std::size_t g = 0; g < n; ++g) offset[g + 1] += offset[g];
  std::vector<std::uint32_t> entry(offset.back());
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::uint32_t k = 0; k < m.size(); ++k) {
    entry[fill[m[k].first]++] = k << 1;
    entry[fill[m[k].second]++] = (k << 1) | 1u;
  }
  std::vector<std::uint8_t> fused(m.size(), 0);
  for (std::size_t g = 0; g < n; ++g)
    for (std::uint32_t a = offset[g]; a < offset[g + 1]; ++a)
      for (std::uint32_t b = a + 1; b < offset[g + 1]; ++b) {
        const auto& ma = m[entry[a] >> 1];
        const auto& mb = m[entry[b] >> 1];
        const bool a_second = entry[a] & 1u,
                   b_second = entry[b] & 1u; // g is that meniscus' second grain
        const std::uint32_t other_a = a_second ? ma.first : ma.second;
        const std::uint32_t other_b = b_second ? mb.first : mb.second;
        const double delta_a = a_second ? ma.delta_second : ma.delta_first; // on grain g
        const double delta_b = b_second ? mb.delta_second : mb.delta_first;
        const Vec3 u = x[other_a] - x[g], v = x[other_b] - x[g];
        const double c =
            std::clamp(u.dot(v) / std::sqrt(u.squaredNorm() * v.squaredNorm()), -1.0, 1.0);
        if (std::acos(c) < delta_a + delta_b) fused[entry[a] >> 1] = fused[entry[b] >> 1] = 1;
      }
  return fused;
}

} // namespace pendular::physics
