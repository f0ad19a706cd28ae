#pragma once
// The first move of the pair loop (engine/simulation.cpp): choosing, from a block's contact
// candidates (dry) or pairs (wet), those that carry a force or must forget one, and
// placing their geometry in the chunk's columns (PairLanes). A pair is kept when it touches
// (!(|d|² > (Ri + Rj)²): Un = 0 touches, U_creation = 0), touched at the last evaluation
// (its lane forgets the shear) or, wet, holds a meniscus or may form a stretched one. Any
// other pair adds nothing to any sum, so leaving it out keeps the order of every sum.
//
// Four candidates at a time: their centre lines x_j − x_i as padded rows, one 4 × 4
// transpose into columns, the touch test on all four lanes, and the kept lanes packed to
// the front of each column by one permutation chosen by the four keep bits (in pair order),
// stored at the chunk's next free lane. A scalar test per candidate waited for each
// candidate's rows before the next candidate's lane could be stored. Without AVX2 the same
// lanes are filled one candidate at a time. Moves and the same subtraction per component:
// the bits do not depend on the version built.
#include "engine/pair_lanes.hpp"
#include "engine/vec.hpp"
#include <algorithm>
#include <cstddef>
#include <cstdint>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace pendular {

/// What the choice reads: the spheres' positions and radii, the pairs' spheres, last
/// normal force, normal stiffness and second-sphere sum (ContactStore::second_sum); dry,
/// the candidates with their pairs' first, second and second_sum (ContactStore, padded
/// past the last candidate); wet, the meniscus slots and whether a stretched meniscus may
/// form this step.
struct GatherInputs {
  const PaddedVec3* position;
  const double* radius;
  const std::uint32_t* first;
  const std::uint32_t* second;
  const double* normal_force;
  const double* normal_stiffness;
  const std::uint32_t* second_sum;
  const std::uint32_t* candidate = nullptr;
  const std::uint32_t* candidate_first = nullptr;
  const std::uint32_t* candidate_second = nullptr;
  const std::uint32_t* candidate_second_sum = nullptr;
  const std::uint8_t* meniscus = nullptr;
  bool stretched = false;
};

namespace gather_detail {
#if defined(__AVX2__)
// For each of the 16 keep masks of four lanes, the 32-bit element indices that move the kept
// lanes to the front in lane order, the others after them (a full permutation, so the lanes
// past the kept ones hold the group's other entries): for doubles (two elements each) and
// for 32-bit values.
struct PackTables {
  alignas(32) std::int32_t doubles[16][8];
  alignas(16) std::int32_t words[16][4];
};
constexpr PackTables make_pack_tables() {
  PackTables t{};
  for (int mask = 0; mask < 16; ++mask) {
    int at = 0;
    for (int pass = 0; pass < 2; ++pass)
      for (int l = 0; l < 4; ++l)
        if (((mask >> l) & 1) == (pass == 0 ? 1 : 0)) {
          t.doubles[mask][2 * at] = 2 * l;
          t.doubles[mask][2 * at + 1] = 2 * l + 1;
          t.words[mask][at] = l;
          ++at;
        }
  }
  return t;
}
inline constexpr PackTables kPack = make_pack_tables();

inline void store_packed(double* to, __m256d v, __m256i order) {
  _mm256_storeu_pd(to, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), order)));
}
inline void store_packed(std::uint32_t* to, __m128i v, __m128i order) {
  _mm_storeu_si128(reinterpret_cast<__m128i*>(to),
                   _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(v), order)));
}
#endif
} // namespace gather_detail

/// Fills lanes [count, ...) of L with the kept pairs among entries [at, end) of the block
/// (entry e names pair candidate[e] dry, pair e wet), until the chunk has no room for four
/// more or the entries are used up; advances `at` and returns the new count (at most
/// PairLanes::kLanes). Writes pair, sphere_i, sphere_j, dx, dy, dz, radius_i, radius_j, kn,
/// normal_force and second_sum of the kept lanes; lanes past the returned count may hold
/// other pairs (of this block, the next, or the candidates' padding).
template <bool Wet>
[[gnu::always_inline]] inline std::size_t gather_kept_pairs(PairLanes& L, std::size_t count,
                                                            const GatherInputs& in, std::size_t& at,
                                                            std::size_t end) {
  const auto pair_of = [&](std::size_t e) -> std::uint32_t {
    return Wet ? std::uint32_t(e) : in.candidate[e];
  };
#if defined(__AVX2__)
  namespace gd = gather_detail;
  const double* const x = in.position->data();
  for (; at < end && count + 4 <= PairLanes::kLanes; at += 4) {
    std::uint32_t k[4], i[4], j[4];
    __m128i k_word, i_word, j_word, sum_word;
    if constexpr (Wet) {
      // Past the block's last pair the lanes repeat it (and are not kept).
      const std::size_t last = end - 1;
      for (int l = 0; l < 4; ++l) {
        k[l] = pair_of(std::min(at + l, last));
        i[l] = in.first[k[l]], j[l] = in.second[k[l]];
      }
      k_word = _mm_setr_epi32(int(k[0]), int(k[1]), int(k[2]), int(k[3]));
      i_word = _mm_setr_epi32(int(i[0]), int(i[1]), int(i[2]), int(i[3]));
      j_word = _mm_setr_epi32(int(j[0]), int(j[1]), int(j[2]), int(j[3]));
      sum_word = _mm_setr_epi32(int(in.second_sum[k[0]]), int(in.second_sum[k[1]]),
                                int(in.second_sum[k[2]]), int(in.second_sum[k[3]]));
    } else {
      // Four candidates and their pairs' indices with one load each (past the block's last
      // candidate: the next block's, or the padding; not kept). The pair state read through
      // k (normal force, which the next block's thread writes) only for this block's: past
      // its last candidate the lanes repeat it.
      const auto words = [&](const std::uint32_t* from) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + at));
      };
      k_word = words(in.candidate), i_word = words(in.candidate_first);
      j_word = words(in.candidate_second), sum_word = words(in.candidate_second_sum);
      const std::size_t last = end - 1;
      for (int l = 0; l < 4; ++l)
        k[l] = in.candidate[std::min(at + l, last)], i[l] = in.candidate_first[at + l],
        j[l] = in.candidate_second[at + l];
    }
    __m256d d[4];
    for (int l = 0; l < 4; ++l)
      d[l] = _mm256_sub_pd(_mm256_load_pd(x + 4 * std::size_t(j[l])),
                           _mm256_load_pd(x + 4 * std::size_t(i[l])));
    __m256d dx, dy, dz;
    lanes::transpose_rows(d[0], d[1], d[2], d[3], dx, dy, dz);
    const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(dz, dz));
    const __m256d ri =
        _mm256_setr_pd(in.radius[i[0]], in.radius[i[1]], in.radius[i[2]], in.radius[i[3]]);
    const __m256d rj =
        _mm256_setr_pd(in.radius[j[0]], in.radius[j[1]], in.radius[j[2]], in.radius[j[3]]);
    const __m256d reach = _mm256_add_pd(ri, rj);
    const __m256d fn = _mm256_setr_pd(in.normal_force[k[0]], in.normal_force[k[1]],
                                      in.normal_force[k[2]], in.normal_force[k[3]]);
    // normal_force is 0 or positive (a NaN position stops the run in this step, and its
    // lane is kept: !(NaN > r²)).
    const __m256d keep = _mm256_or_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_NGT_UQ),
                                      _mm256_cmp_pd(fn, _mm256_setzero_pd(), _CMP_GT_OQ));
    unsigned mask = unsigned(_mm256_movemask_pd(keep));
    if constexpr (Wet) {
      for (int l = 0; l < 4; ++l) mask |= unsigned(in.meniscus[k[l]] != 0) << l;
      if (in.stretched) mask = 0xF;
    }
    if (end - at < 4) mask &= (1u << (end - at)) - 1u;
    const __m256i order =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(gd::kPack.doubles[mask]));
    const __m128i word_order =
        _mm_load_si128(reinterpret_cast<const __m128i*>(gd::kPack.words[mask]));
    gd::store_packed(L.dx + count, dx, order);
    gd::store_packed(L.dy + count, dy, order);
    gd::store_packed(L.dz + count, dz, order);
    gd::store_packed(L.radius_i + count, ri, order);
    gd::store_packed(L.radius_j + count, rj, order);
    gd::store_packed(L.normal_force + count, fn, order);
    gd::store_packed(L.kn + count,
                     _mm256_setr_pd(in.normal_stiffness[k[0]], in.normal_stiffness[k[1]],
                                    in.normal_stiffness[k[2]], in.normal_stiffness[k[3]]),
                     order);
    gd::store_packed(L.pair + count, k_word, word_order);
    gd::store_packed(L.sphere_i + count, i_word, word_order);
    gd::store_packed(L.sphere_j + count, j_word, word_order);
    gd::store_packed(L.second_sum + count, sum_word, word_order);
    count += std::size_t(__builtin_popcount(mask));
  }
  return count;
#else
  // One candidate at a time, its lane written whether kept or not (only a kept one moves
  // the count on: a dense packing's one-in-six non-touching candidates would mispredict a
  // branch). Stops where the vector version does: no room for four more.
  std::size_t group_end = at;
  for (; at < end && count + 4 <= PairLanes::kLanes; at = group_end) {
    group_end = std::min(at + 4, end);
    for (std::size_t e = at; e < group_end; ++e) {
      const std::uint32_t k = pair_of(e);
      const std::uint32_t i = Wet ? in.first[k] : in.candidate_first[e];
      const std::uint32_t j = Wet ? in.second[k] : in.candidate_second[e];
      const PaddedVec3 &xi = in.position[i], &xj = in.position[j];
      const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
      const double reach = in.radius[i] + in.radius[j];
      bool keep = !((dx * dx + dy * dy) + dz * dz > reach * reach) | (in.normal_force[k] > 0.0);
      if constexpr (Wet) keep = keep | (in.meniscus[k] != 0) | in.stretched;
      L.pair[count] = k;
      L.sphere_i[count] = i, L.sphere_j[count] = j;
      L.kn[count] = in.normal_stiffness[k];
      L.normal_force[count] = in.normal_force[k];
      L.dx[count] = dx, L.dy[count] = dy, L.dz[count] = dz;
      L.radius_i[count] = in.radius[i], L.radius_j[count] = in.radius[j];
      L.second_sum[count] = Wet ? in.second_sum[k] : in.candidate_second_sum[e];
      count += keep;
    }
  }
  return count;
#endif
}

} // namespace pendular
