// The pair loop's choice of lanes (engine/pair_gather.hpp), built twice like the transposes:
// with the project's flags (the four-candidate AVX2 version on the build machines) and, in
// pendular_lane_fallback_tests, without AVX (one candidate at a time). Both must keep
// exactly the pairs a direct test keeps — touching (!(|d|² > (Ri + Rj)²), contact at
// Un = 0 included), touching at the last evaluation (normal force > 0) and, wet, holding a
// meniscus or all of them while stretched menisci may form — in pair order, and place
// every gathered value bit for bit (the centre line is one subtraction per component in
// either version). Chunks are filled as the step fills them: until fewer than four lanes
// are free or the block's entries are used up, so every chunk but a block's last holds
// kLanes − 3 to kLanes pairs.
#include "engine/contact_store.hpp"
#include "engine/pair_gather.hpp"
#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <random>
#include <vector>

#if defined(__AVX2__)
#define GATHER_SUITE PairGatherAvx2
#else
#define GATHER_SUITE PairGatherScalar
#endif

using namespace pendular;

namespace {
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Scene {
  std::vector<PaddedVec3> position;
  std::vector<double> radius;
  std::vector<std::uint32_t> first, second, second_sum;
  std::vector<double> normal_force, normal_stiffness;
  std::vector<std::uint8_t> meniscus;
};

// A random chain of spheres (radii 0.8-1.2), each placed from the last along a random
// direction at overlap or apart; every pair within three places in the chain, so pairs
// touch, are apart, or have a history of contact (normal force > 0) while apart.
Scene make_scene(std::size_t spheres) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0), u(-1.0, 1.0);
  Scene s;
  Vec3 x = Vec3::Zero();
  for (std::size_t p = 0; p < spheres; ++p) {
    const double r = 0.8 + 0.4 * unit(rng);
    if (p > 0) {
      const double reach = r + s.radius.back();
      const Vec3 direction = Vec3(u(rng), u(rng), u(rng)).normalized();
      x +=
          direction * (reach * (unit(rng) < 0.5 ? 1.0 - 0.01 * unit(rng) : 1.0 + 0.01 * unit(rng)));
    }
    s.position.push_back(PaddedVec3(x));
    s.radius.push_back(r);
  }
  for (std::size_t i = 0; i < spheres; ++i)
    for (std::size_t j = i + 1; j < std::min(spheres, i + 4); ++j) {
      s.first.push_back(std::uint32_t(i));
      s.second.push_back(std::uint32_t(j));
      s.second_sum.push_back(std::uint32_t(j) + (j % 5 == 0 ? 100000u : 0u)); // own or cross row
      s.normal_force.push_back(unit(rng) < 0.3 ? 1e-3 * unit(rng) + 1e-9 : 0.0);
      s.normal_stiffness.push_back(1e5 + unit(rng));
      s.meniscus.push_back(unit(rng) < 0.2);
    }
  return s;
}

// Candidates as ContactStore::select_candidates leaves them: with their pairs' first, second
// and second_sum, and padded with repeats of the last one.
struct Candidates {
  std::vector<std::uint32_t> pair, first, second, second_sum;
  Candidates(const Scene& s, std::vector<std::uint32_t> chosen) : pair(std::move(chosen)) {
    const std::size_t count = pair.size();
    pair.insert(pair.end(), ContactStore::kCandidatePadding, pair.back());
    for (std::uint32_t k : pair)
      first.push_back(s.first[k]), second.push_back(s.second[k]),
          second_sum.push_back(s.second_sum[k]);
    size = count;
  }
  std::size_t size = 0; // without the padding
};

GatherInputs inputs(const Scene& s, bool stretched, const Candidates* c = nullptr) {
  GatherInputs in{s.position.data(),  s.radius.data(),       s.first.data(),
                  s.second.data(),    s.normal_force.data(), s.normal_stiffness.data(),
                  s.second_sum.data()};
  if (c) {
    in.candidate = c->pair.data(), in.candidate_first = c->first.data();
    in.candidate_second = c->second.data(), in.candidate_second_sum = c->second_sum.data();
  }
  in.meniscus = s.meniscus.data();
  in.stretched = stretched;
  return in;
}

bool touching(const Scene& s, std::size_t k) {
  const PaddedVec3 &xi = s.position[s.first[k]], &xj = s.position[s.second[k]];
  const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
  const double reach = s.radius[s.first[k]] + s.radius[s.second[k]];
  return !((dx * dx + dy * dy) + dz * dz > reach * reach);
}

bool kept(const Scene& s, std::size_t k, bool wet, bool stretched) {
  return touching(s, k) || s.normal_force[k] > 0.0 || (wet && (s.meniscus[k] != 0 || stretched));
}

// Runs the gather over entries [begin, end) chunk by chunk, as the step does, each chunk
// starting at lane `start` (the step carries up to three kept lanes into the next chunk:
// those must be left as they are), and checks every kept lane against the direct test;
// returns the number of pairs kept.
template <bool Wet>
std::size_t check_gather(const Scene& s, const Candidates* candidates, std::size_t begin,
                         std::size_t end, bool stretched, std::size_t start = 0) {
  std::vector<std::size_t> expected;
  for (std::size_t e = begin; e < end; ++e) {
    const std::size_t k = Wet ? e : candidates->pair[e];
    if (kept(s, k, Wet, stretched)) expected.push_back(k);
  }
  const GatherInputs in = inputs(s, stretched, candidates);
  auto L = std::make_unique<PairLanes>();
  std::size_t at = begin, seen = 0;
  while (at < end) {
    for (std::size_t q = 0; q < start; ++q) L->pair[q] = 1000000 + std::uint32_t(q);
    const std::size_t count = gather_kept_pairs<Wet>(*L, start, in, at, end);
    EXPECT_LE(count, PairLanes::kLanes);
    if (at < end) {
      EXPECT_GT(count + 4, PairLanes::kLanes) << "chunk closed with room for four";
    }
    for (std::size_t q = 0; q < start; ++q)
      EXPECT_EQ(L->pair[q], 1000000 + q) << "carried lane " << q << " overwritten";
    for (std::size_t q = start; q < count; ++q, ++seen) {
      if (seen >= expected.size()) {
        ADD_FAILURE() << "more lanes than kept pairs";
        return seen;
      }
      const std::size_t k = expected[seen];
      EXPECT_EQ(L->pair[q], k) << "lane " << q;
      EXPECT_EQ(L->sphere_i[q], s.first[k]);
      EXPECT_EQ(L->sphere_j[q], s.second[k]);
      EXPECT_EQ(L->second_sum[q], s.second_sum[k]);
      const PaddedVec3 &xi = s.position[s.first[k]], &xj = s.position[s.second[k]];
      EXPECT_TRUE(same_bits(L->dx[q], xj[0] - xi[0]) && same_bits(L->dy[q], xj[1] - xi[1]) &&
                  same_bits(L->dz[q], xj[2] - xi[2]))
          << "pair " << k;
      EXPECT_TRUE(same_bits(L->radius_i[q], s.radius[s.first[k]]) &&
                  same_bits(L->radius_j[q], s.radius[s.second[k]]));
      EXPECT_TRUE(same_bits(L->kn[q], s.normal_stiffness[k]) &&
                  same_bits(L->normal_force[q], s.normal_force[k]));
    }
  }
  EXPECT_EQ(seen, expected.size());
  return seen;
}
} // namespace

TEST(GATHER_SUITE, DryKeepsTouchingAndJustSeparatedCandidatesInOrder) {
  const Scene s = make_scene(400);
  // Candidates: two pairs in three, so their entries skip pairs as a selection does.
  std::vector<std::uint32_t> chosen;
  for (std::size_t k = 0; k < s.first.size(); ++k)
    if (k % 3 != 2) chosen.push_back(std::uint32_t(k));
  const Candidates candidates(s, chosen);
  // Ranges ending 0-3 entries past a multiple of four inside the list: the gather reads the
  // next entries, which must not be kept; the sample must have kept pairs there, else a
  // missing tail mask would pass. Chunks starting at lanes 0-3.
  const std::size_t begin = 5;
  for (std::size_t tail = 0; tail < 4; ++tail) {
    const std::size_t end = begin + 4 * 60 + tail;
    bool kept_past_end = false;
    for (std::size_t e = end; e < end + 3; ++e)
      kept_past_end |= kept(s, candidates.pair[e], false, false);
    EXPECT_TRUE(tail == 0 || kept_past_end) << "sample: nothing kept past entry " << end;
    for (std::size_t start = 0; start < 4; ++start)
      check_gather<false>(s, &candidates, begin, end, false, start);
  }
  // The whole list (its padding is read).
  const std::size_t all = check_gather<false>(s, &candidates, 0, candidates.size, false);
  // Both kinds present and a sizeable share dropped, and pairs apart kept for their history
  // (touching at the last evaluation), else the test would not discriminate.
  std::size_t apart_kept = 0;
  for (std::size_t e = 0; e < candidates.size; ++e) {
    const std::size_t k = candidates.pair[e];
    apart_kept += !touching(s, k) && s.normal_force[k] > 0.0;
  }
  EXPECT_GT(all, candidates.size / 4);
  EXPECT_LT(all, candidates.size * 9 / 10);
  EXPECT_GT(apart_kept, 10u);
}

TEST(GATHER_SUITE, ContactAtZeroGapIsKept) {
  // Three spheres exactly touching in a row (gap 0) and one well apart, no history.
  Scene s;
  for (double x : {0.0, 2.0, 4.0, 10.0})
    s.position.push_back(PaddedVec3(x, 0.0, 0.0)), s.radius.push_back(1.0);
  for (std::uint32_t i = 0; i < 4; ++i)
    for (std::uint32_t j = i + 1; j < 4; ++j) {
      s.first.push_back(i), s.second.push_back(j), s.second_sum.push_back(j);
      s.normal_force.push_back(0.0), s.normal_stiffness.push_back(1.0), s.meniscus.push_back(0);
    }
  std::vector<std::uint32_t> every(s.first.size());
  for (std::size_t k = 0; k < every.size(); ++k) every[k] = std::uint32_t(k);
  const Candidates candidates(s, every);
  auto L = std::make_unique<PairLanes>();
  std::size_t at = 0;
  const std::size_t count =
      gather_kept_pairs<false>(*L, 0, inputs(s, false, &candidates), at, candidates.size);
  // Pairs (0,1) and (1,2) touch at Un = 0: entries 0 and 3.
  ASSERT_EQ(count, 2u);
  EXPECT_EQ(L->pair[0], 0u);
  EXPECT_EQ(L->pair[1], 3u);
}

TEST(GATHER_SUITE, WetKeepsPairsHoldingAMeniscusAndAllWhenStretchedMenisciMayForm) {
  const Scene s = make_scene(300);
  const std::size_t with_menisci = check_gather<true>(s, nullptr, 3, s.first.size(), false);
  const std::size_t stretched = check_gather<true>(s, nullptr, 3, s.first.size(), true);
  EXPECT_EQ(stretched, s.first.size() - 3);
  EXPECT_LT(with_menisci, stretched);
}
