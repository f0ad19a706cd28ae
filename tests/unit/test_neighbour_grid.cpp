// The cell-grid Verlet list equals the brute-force O(N²) list, and stays a superset of
// all touching pairs as particles move between rebuilds (the skin/2 rule).
#include "engine/contact_store.hpp"
#include "engine/neighbour_grid.hpp"
#include <gtest/gtest.h>
#include <random>

using namespace pendular;

namespace {
Particles random_cloud(std::size_t n, double side, double rmin, double rmax, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Particles p;
  for (std::size_t i = 0; i < n; ++i)
    p.add(Vec3(side * u(rng), side * u(rng), side * u(rng)), rmin + (rmax - rmin) * u(rng), 2600);
  return p;
}
} // namespace

TEST(NeighbourGrid, EqualsBruteForceOnRandomSets) {
  for (std::uint64_t seed : {1, 2, 3}) {
    // Dense, polydisperse, and a cloud extending beyond 1024 cells per axis is not needed here.
    Particles p = random_cloud(1500, 1.0, 0.01, 0.03 + 0.02 * seed, seed);
    for (double reach : {0.0, 0.02}) {
      NeighbourGrid g(0.01, reach);
      std::vector<std::uint32_t> f, s, bf, bs;
      g.build(p, f, s);
      brute_force_pairs(p, reach + 0.01, bf, bs);
      EXPECT_EQ(f, bf) << "seed " << seed;
      EXPECT_EQ(s, bs) << "seed " << seed;
      EXPECT_GT(f.size(), 1000u); // a meaningful number of pairs
    }
  }
}

TEST(NeighbourGrid, ListCoversEveryTouchingPairBetweenRebuilds) {
  Particles p = random_cloud(800, 1.0, 0.02, 0.04, 7);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> step(0.0, 0.0003);
  const double skin = 0.01;
  NeighbourGrid g(skin, 0.0);
  std::vector<std::uint32_t> f, s, bf, bs;
  int rebuilds = 0;
  for (int it = 0; it < 200; ++it) {
    if (g.needs_rebuild(p)) {
      g.build(p, f, s);
      ++rebuilds;
    }
    brute_force_pairs(p, 0.0, bf, bs); // pairs touching now
    std::size_t k = 0;
    for (std::size_t b = 0; b < bf.size(); ++b) {
      while (k < f.size() && (f[k] < bf[b] || (f[k] == bf[b] && s[k] < bs[b]))) ++k;
      ASSERT_TRUE(k < f.size() && f[k] == bf[b] && s[k] == bs[b])
          << "touching pair " << bf[b] << "-" << bs[b] << " missing at iteration " << it;
    }
    for (auto& x : p.position) x += Vec3(step(rng), step(rng), step(rng));
  }
  EXPECT_GT(rebuilds, 5);   // the rule triggered
  EXPECT_LT(rebuilds, 200); // and not every time
}

// The dry step's contact candidates (pairs closer than candidate_gap() at their selection,
// plus those touching at the last evaluation) must hold every touching pair until the
// finer rule (0.45·candidate_gap() of motion) asks for a new selection: a pair left out
// would lose its force without any error.
TEST(NeighbourGrid, CandidatesCoverEveryTouchingPairBetweenSelections) {
  Particles p = random_cloud(800, 1.0, 0.02, 0.04, 7);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> step(0.0, 0.0001);
  NeighbourGrid g(0.01, 0.0);
  ContactStore c;
  std::vector<std::uint32_t> bf, bs;
  std::size_t candidates = 0;
  for (int it = 0; it < 300; ++it) {
    c.refresh(g, p, true);                                        // what a dry step does first
    const std::size_t selected = c.block_candidate_offset.back(); // without the padding
    candidates += selected;
    brute_force_pairs(p, 0.0, bf, bs); // pairs touching now
    std::size_t at = 0;
    for (std::size_t b = 0; b < bf.size(); ++b) {
      auto before = [&](std::uint32_t k) {
        return c.first[k] < bf[b] || (c.first[k] == bf[b] && c.second[k] < bs[b]);
      };
      while (at < selected && before(c.candidate[at])) ++at;
      ASSERT_TRUE(at < selected && c.first[c.candidate[at]] == bf[b] &&
                  c.second[c.candidate[at]] == bs[b])
          << "touching pair " << bf[b] << "-" << bs[b] << " not a candidate at iteration " << it;
    }
    // What the step records: touching at this evaluation.
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double reach = p.radius[c.first[k]] + p.radius[c.second[k]];
      c.normal_force[k] =
          (p.position[c.second[k]] - p.position[c.first[k]]).squaredNorm() <= reach * reach;
    }
    for (auto& x : p.position) x += Vec3(step(rng), step(rng), step(rng));
  }
  const auto rebuilds = g.builds(), selections = g.candidate_selections();
  EXPECT_GT(selections, rebuilds + 10);  // the finer rule triggered between rebuilds
  EXPECT_LT(selections, 150u);           // and not at every step
  EXPECT_LT(candidates, 300 * c.size()); // fewer candidates than list pairs on average

  // Pairs replaced behind the grid's back (as a loaded state does): the grid sees no motion,
  // yet the store has no candidates, so the next refresh must select them.
  c.refresh(g, p, true); // current for the last motion
  std::vector<std::uint32_t> f = c.first, s = c.second;
  c.replace_pairs(std::move(f), std::move(s), p.size());
  EXPECT_FALSE(c.candidates_selected);
  ASSERT_FALSE(g.staleness(p, true).candidates);
  c.refresh(g, p, true);
  EXPECT_TRUE(c.candidates_selected);
  EXPECT_GT(c.block_candidate_offset.back(), 100u);
}

// The staleness checks answer from the displacements since the last build (skin/2) and the
// last selection (0.45·candidate_gap()); when the second is small enough the grid skips the
// first by the triangle inequality. Expected here from the positions the test records itself
// at each build and selection, over dry and wet phases (a wet refresh builds without
// selecting, which must not let the shortcut use the drift of an older list).
TEST(NeighbourGrid, StalenessEqualsBothDisplacementChecks) {
  Particles p = random_cloud(800, 1.0, 0.02, 0.04, 9);
  std::mt19937_64 rng(31);
  std::normal_distribution<double> step(0.0, 0.0001);
  NeighbourGrid g(0.01, 0.0);
  ContactStore c;
  SphereVectors at_build, at_selection;
  auto moved_beyond = [&](const SphereVectors& ref, double limit) {
    if (ref.size() != p.size()) return true;
    for (std::size_t i = 0; i < ref.size(); ++i)
      if ((p.position[i] - ref[i]).norm() > limit) return true;
    return false;
  };
  int list_answers = 0, candidate_answers = 0;
  for (int it = 0; it < 900; ++it) {
    const bool dry = (it / 150) % 2 == 0; // 150 dry steps, 150 wet, ...
    const bool list = moved_beyond(at_build, 0.5 * g.skin());
    const bool selection = moved_beyond(at_selection, 0.45 * g.candidate_gap());
    const NeighbourGrid::Staleness s = g.staleness(p, dry);
    ASSERT_EQ(s.list, list) << "iteration " << it;
    ASSERT_EQ(s.candidates, !dry || list || selection) << "iteration " << it;
    list_answers += list;
    candidate_answers += dry && selection && !list;
    const auto builds = g.builds(), selections = g.candidate_selections();
    c.refresh(g, p, dry);
    if (g.builds() != builds) at_build = p.position;
    if (g.candidate_selections() != selections) at_selection = p.position;
    for (auto& x : p.position) x += Vec3(step(rng), step(rng), step(rng));
  }
  EXPECT_GT(list_answers, 5);       // rebuilds in dry and wet phases
  EXPECT_GT(candidate_answers, 50); // selections between rebuilds

  // A wet rebuild after the particles moved away, then a return to the last selection's
  // positions: nothing moved since that selection, yet the list (built in between) is stale.
  c.refresh(g, p, true);
  const SphereVectors selected = p.position;
  for (auto& x : p.position) x += Vec3(0.6 * g.skin(), 0.0, 0.0);
  c.refresh(g, p, false); // rebuilds, selects nothing
  p.position = selected;
  EXPECT_TRUE(g.staleness(p, true).list);
}
