// Golden results of the full loading program (generate, compact at 1°, friction 30°,
// triaxial at 10 kPa) on 500 spheres.
//
// DEM is chaotic: a round-off change (compiler, flags, an equivalent rewrite of a formula)
// moves a single sample by about its seed-to-seed scatter, so the reference is the
// population of seeds, not one run. Measured 2026-12-17 over seeds 1–32
// (tests/regression/seed_scatter.py build/solver/pendular-solve 1 32):
//   porosity after compaction               mean 0.42492, σ 0.00270
//   peak deviator (5-row moving average)    mean 18,029 Pa, σ 1,391 Pa
//   friction angle at peak, sin Φ = (σ1−σ3)/(σ1+σ3)   mean 28.23°, σ 1.24°
// The test runs 8 other seeds (101–108) and compares their mean with that reference: the
// difference of an 8-seed mean and a 32-seed mean has σ·√(1/8 + 1/32) = 0.395·σ, and each
// tolerance is 3 times that (porosity ±0.0032, q_peak ±1,650 Pa, Φ ±1.47°): a change of
// the physics that moves the mean friction angle by 1.5° or the mean peak by 9% fails.
// The friction angle also sits near the paper's ≈28° (dry, 10,000 spheres).
#include "app/run_command.hpp"
#include "runfile/run_reader.hpp"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>
#include <numeric>

using namespace pendular;

namespace {
struct Golden {
  double porosity, q_peak, phi_deg;
};

std::vector<double> moving_average(const std::vector<double>& v, std::size_t k) {
  std::vector<double> out;
  for (std::size_t i = 0; i + k <= v.size(); ++i)
    out.push_back(std::accumulate(v.begin() + i, v.begin() + i + k, 0.0) / k);
  return out;
}

Golden run(int seed) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("pendular-regression-" + std::to_string(::getpid()) + "-" + std::to_string(seed));
  std::filesystem::remove_all(dir);
  app::RunOptions o;
  o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/tests/regression/small-triaxial.toml";
  o.out_dir = dir.string();
  o.overrides = {"particles.seed=" + std::to_string(seed)};
  o.quiet = true;
  EXPECT_EQ(app::run_scene(o), 0);
  runfile::RunReader r((dir / "run.h5").string());
  EXPECT_EQ(r.status(), "completed");
  const auto stage = r.series("stage"), porosity = r.series("porosity"), q = r.series("q");
  const auto s1 = r.series("sigma1"), s2 = r.series("sigma2"), s3 = r.series("sigma3");
  Golden g{};
  std::vector<double> qt, s1t, s3t;
  for (std::size_t i = 0; i < stage.size(); ++i) {
    if (stage[i] == 1) g.porosity = porosity[i]; // last row of the compaction stage
    if (stage[i] == 3) {
      qt.push_back(q[i]);
      s1t.push_back(s1[i]);
      s3t.push_back(0.5 * (s2[i] + s3[i]));
    }
  }
  const auto qs = moving_average(qt, 5), s1s = moving_average(s1t, 5), s3s = moving_average(s3t, 5);
  const std::size_t peak = std::max_element(qs.begin(), qs.end()) - qs.begin();
  g.q_peak = qs[peak];
  g.phi_deg = std::asin((s1s[peak] - s3s[peak]) / (s1s[peak] + s3s[peak])) * 180 / std::numbers::pi;
  std::filesystem::remove_all(dir);
  return g;
}
} // namespace

TEST(Regression, SmallDryTriaxialMatchesRecordedValues) {
  constexpr int kFirstSeed = 101, kSeeds = 8;
  constexpr int kReferenceSeeds = 32; // seeds 1–32 of the reference above
  Golden mean{};
  for (int seed = kFirstSeed; seed < kFirstSeed + kSeeds; ++seed) {
    const Golden g = run(seed);
    mean.porosity += g.porosity / kSeeds;
    mean.q_peak += g.q_peak / kSeeds;
    mean.phi_deg += g.phi_deg / kSeeds;
  }
  const double spread = 3.0 * std::sqrt(1.0 / kSeeds + 1.0 / kReferenceSeeds); // in units of σ
  EXPECT_NEAR(mean.porosity, 0.42492, spread * 0.00270);
  EXPECT_NEAR(mean.q_peak, 18029, spread * 1391);
  EXPECT_NEAR(mean.phi_deg, 28.23, spread * 1.24);
}
