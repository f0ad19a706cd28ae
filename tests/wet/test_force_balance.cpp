// Force balance of a wet packing at equilibrium: on every free particle the
// contact, capillary and wall forces sum to zero. The sums are recomputed here from what
// the run file records (contact normal and shear forces, meniscus forces along the line
// of centres, and the wall forces from the overlaps with the box, Kn = 2·E·R), not from
// the engine's accumulators, so a force that the engine applies but does not record, or
// records but does not apply, shows up as an imbalance.
//
// Expectation: the wet stage ends when the engine's unbalanced-force ratio (mean resultant
// per particle over mean contact force) is below equilibrium.unbalanced_threshold, so the
// same ratio recomputed from the snapshot must be below that threshold too (the snapshot is
// of the same step; positions are the integrated ones, which moves overlaps by v·dt, far
// below the threshold at equilibrium). Leaving the capillary forces out of the sums must
// break the balance by far more than the threshold: the menisci carry a good part of the
// contact forces at 30 kPa on these grains.
#include "app/run_command.hpp"
#include "engine/vec.hpp"
#include "runfile/run_reader.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <unistd.h>

using namespace pendular;
namespace fs = std::filesystem;

namespace {

constexpr double kThreshold = 1e-3; // equilibrium.unbalanced_threshold of the scene below
constexpr double kYoung = 50e6;     // the default material.young_modulus

struct Snapshot {
  std::vector<double> position, radius, box_min, box_max, normal_force, shear_force, meniscus_force;
  std::vector<std::int64_t> contact_pair, meniscus_pair;
  double engine_unbalanced = 0;
};

Snapshot wet_equilibrium(const std::string& branch) {
  const std::string tag = std::to_string(::getpid()) + "-" + branch;
  const fs::path scene = fs::temp_directory_path() / ("pendular-balance-" + tag + ".toml");
  const fs::path dir = fs::temp_directory_path() / ("pendular-balance-" + tag);
  std::ofstream(scene) << "stages = [\"generate\", \"compact\", \"friction\", \"wet\"]\n"
                          "[particles]\ncount = 300\nseed = 5\n[compaction]\nstrain_rate = 400\n"
                          "[equilibrium]\nunbalanced_threshold = 1e-3\n"
                          "[capillary]\nsuction = 30e3\nbranch = \""
                       << branch << "\"\n[output]\nvtk = false\nseries_interval = 100\n";
  fs::remove_all(dir);
  app::RunOptions o;
  o.scene_path = scene.string();
  o.out_dir = dir.string();
  o.quiet = true;
  EXPECT_EQ(app::run_scene(o), 0);
  runfile::RunReader r((dir / "run.h5").string());
  h5::Handle s = r.snapshot(r.snapshots().back()); // end of the wet stage
  Snapshot out;
  out.position = h5::read_doubles(s.get(), "position");
  out.radius = h5::read_doubles(s.get(), "radius");
  out.box_min = h5::read_doubles(s.get(), "box_min");
  out.box_max = h5::read_doubles(s.get(), "box_max");
  out.contact_pair = h5::read_ints(s.get(), "contact_pair");
  out.normal_force = h5::read_doubles(s.get(), "contact_normal_force");
  out.shear_force = h5::read_doubles(s.get(), "contact_tangential_force");
  out.meniscus_pair = h5::read_ints(s.get(), "meniscus_pair");
  out.meniscus_force = h5::read_doubles(s.get(), "meniscus_force");
  out.engine_unbalanced = r.series("unbalanced").back();
  fs::remove_all(dir);
  fs::remove(scene);
  return out;
}

struct Balance {
  double ratio;        // mean |ΣF| per particle / mean |F| per touching pair
  double worst;        // largest |ΣF| / mean |F| per touching pair
  std::size_t menisci; // bridges in the snapshot
};

Balance balance(const Snapshot& s, bool with_capillary) {
  const std::size_t n = s.radius.size();
  std::vector<Vec3> net(n, Vec3::Zero());
  const auto centre = [&](std::int64_t i) -> Vec3 {
    return Vec3{s.position[3 * i], s.position[3 * i + 1], s.position[3 * i + 2]};
  };
  const auto unit = [&](std::int64_t i, std::int64_t j) -> Vec3 { // from i towards j
    const Vec3 d = centre(j) - centre(i);
    return d * (1.0 / d.norm());
  };
  // Capillary force per touching pair, to count it in that pair's force as the engine does.
  std::map<std::pair<std::int64_t, std::int64_t>, double> capillary;
  if (with_capillary)
    for (std::size_t k = 0; k < s.meniscus_force.size(); ++k) {
      const auto i = s.meniscus_pair[2 * k], j = s.meniscus_pair[2 * k + 1];
      const Vec3 f = unit(i, j) * s.meniscus_force[k]; // attraction: pulls j towards i
      net[j] -= f;
      net[i] += f;
      capillary[{i, j}] = s.meniscus_force[k];
    }
  double pair_sum = 0;
  const std::size_t m = s.normal_force.size();
  for (std::size_t k = 0; k < m; ++k) {
    const auto i = s.contact_pair[2 * k], j = s.contact_pair[2 * k + 1];
    const Vec3 nij = unit(i, j);
    const Vec3 shear{s.shear_force[3 * k], s.shear_force[3 * k + 1], s.shear_force[3 * k + 2]};
    const Vec3 on_j = nij * s.normal_force[k] + shear; // repulsion plus shear on the second
    net[j] += on_j;
    net[i] -= on_j;
    const auto c = capillary.find({i, j});
    pair_sum += (on_j - nij * (c == capillary.end() ? 0.0 : c->second)).norm();
  }
  // Walls: the R → ∞ limit of the normal law, Kn = 2·E·R, pushing the sphere inwards.
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      const double r = s.radius[p], x = s.position[3 * p + a];
      const double lo = r - (x - s.box_min[a]), hi = r - (s.box_max[a] - x);
      if (lo > 0) net[p][a] += 2.0 * kYoung * r * lo;
      if (hi > 0) net[p][a] -= 2.0 * kYoung * r * hi;
    }
  double resultant = 0, worst = 0;
  for (const Vec3& f : net) {
    resultant += f.norm();
    worst = std::max(worst, f.norm());
  }
  const double mean_pair = pair_sum / double(m);
  return {resultant / double(n) / mean_pair, worst / mean_pair, s.meniscus_force.size()};
}

} // namespace

TEST(ForceBalance, WettingPackingAtEquilibriumBalancesContactCapillaryAndWallForces) {
  const Snapshot s = wet_equilibrium("wetting");
  ASSERT_GT(s.meniscus_force.size(), 100u);
  const Balance with = balance(s, true), without = balance(s, false);
  RecordProperty("ratio", std::to_string(with.ratio));
  EXPECT_LT(s.engine_unbalanced, kThreshold);
  EXPECT_LT(with.ratio, kThreshold) << "worst particle " << with.worst;
  EXPECT_GT(without.ratio, 10 * kThreshold) << "capillary forces do not matter to the balance";
}

TEST(ForceBalance, DryingPackingWithStretchedBridgesBalancesToo) {
  const Snapshot s = wet_equilibrium("drying");
  const Balance with = balance(s, true), without = balance(s, false);
  EXPECT_LT(with.ratio, kThreshold) << "worst particle " << with.worst;
  EXPECT_GT(without.ratio, 10 * kThreshold);
}
