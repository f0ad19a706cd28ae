// Menisci fusion detection equals a brute-force check over every pair of menisci that
// share a grain, with the filling angle taken on the shared grain.
#include "physics/menisci_fusion.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace pendular;

TEST(MenisciFusion, MatchesBruteForce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  SphereVectors x;
  for (int i = 0; i < 60; ++i) x.emplace_back(u(rng), u(rng), u(rng));
  std::vector<physics::MeniscusGeometry> m;
  for (std::uint32_t i = 0; i < 60; ++i)
    for (std::uint32_t j = i + 1; j < 60; ++j)
      if ((x[i] - x[j]).norm() < 0.35) m.push_back({i, j, 0.6 * u(rng), 0.6 * u(rng)});
  ASSERT_GT(m.size(), 200u);
  const auto fused = physics::detect_fused_menisci(x, m);
  std::vector<std::uint8_t> brute(m.size(), 0);
  auto delta_on = [](const physics::MeniscusGeometry& b, std::uint32_t g) {
    return g == b.first ? b.delta_first : b.delta_second;
  };
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = a + 1; b < m.size(); ++b)
      for (std::uint32_t g : {m[a].first, m[a].second}) {
        if (g != m[b].first && g != m[b].second) continue;
        const std::uint32_t i = g == m[a].first ? m[a].second : m[a].first;
        const std::uint32_t j = g == m[b].first ? m[b].second : m[b].first;
        const Vec3 p = x[i] - x[g], q = x[j] - x[g];
        const double angle = std::acos(std::clamp(p.dot(q) / (p.norm() * q.norm()), -1.0, 1.0));
        if (angle < delta_on(m[a], g) + delta_on(m[b], g)) brute[a] = brute[b] = 1;
      }
  EXPECT_EQ(fused, brute);
  std::size_t n = 0;
  for (auto f : fused) n += f;
  EXPECT_GT(n, 10u);      // the case exercises fusion
  EXPECT_LT(n, m.size()); // and non-fusion
}
