#include "engine/neighbour_grid.hpp"
#include "engine/lane_transpose.hpp"
#include "engine/parallel.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pendular {

namespace {
/// Whether some particle lies farther than √limit2 from its reference position. On padded
/// rows (Eigen's 3-vector difference and norm were scalar code, a pass every step).
bool moved_beyond(const Particles& p, const SphereVectors& reference, double limit2) {
  const PaddedVec3* const x = p.position.data();
  const PaddedVec3* const x_ref = reference.data();
  const std::size_t moved = parallel::sum(p.size(), std::size_t(0), [=](std::size_t i) {
    const lanes::Row d = lanes::load_row(x[i].data()) - lanes::load_row(x_ref[i].data());
    const lanes::Row d2 = d * d;
    return std::size_t((d2[0] + d2[1]) + d2[2] > limit2);
  });
  return moved != 0;
}
} // namespace

NeighbourGrid::Staleness NeighbourGrid::staleness(const Particles& p, bool with_candidates) const {
  const std::size_t n = p.size();
  if (reference_.size() != n) return {true, true};
  const double limit2 = 0.25 * skin_ * skin_;
  if (!(with_candidates && candidate_reference_.size() == n))
    return {moved_beyond(p, reference_, limit2), true};
  // 0.45 rather than 0.5 of the gap: a margin for the round-off of the distances compared.
  const double gap = candidate_gap();
  const bool candidates = moved_beyond(p, candidate_reference_, (0.45 * gap) * (0.45 * gap));
  // While no particle has moved 0.45·gap since the selection, none has moved more than
  // 0.45·gap + drift_at_selection_ since the build (triangle inequality): if that is below
  // skin/2 (with a margin far above the round-off of the distances), the list check would
  // find nothing, and is not made.
  if (!candidates && (0.45 * gap + drift_at_selection_) < 0.999 * (0.5 * skin_))
    return {false, false};
  const bool list = moved_beyond(p, reference_, limit2);
  return {list, list || candidates};
}

void NeighbourGrid::candidates_selected(const Particles& p) {
  candidate_reference_ = p.position;
  ++candidate_selections_;
  drift_at_selection_ = std::numeric_limits<double>::infinity();
  if (reference_.size() != p.size()) return; // no list for these particles
  double drift2 = 0.0;                       // once per selection: serial
  for (std::size_t i = 0; i < p.size(); ++i)
    drift2 = std::max(drift2, (p.position[i] - reference_[i]).squaredNorm());
  drift_at_selection_ = std::sqrt(drift2);
}

void NeighbourGrid::build(const Particles& p, std::vector<std::uint32_t>& first,
                          std::vector<std::uint32_t>& second) {
  const std::size_t n = p.size();
  first.clear();
  second.clear();
  reference_ = p.position;
  drift_at_selection_ = std::numeric_limits<double>::infinity(); // until the next selection
  ++builds_;
  if (n == 0) return;

  double r_max = 0.0;
  Vec3 lo = p.position[0], hi = p.position[0];
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
  }
  if (!lo.allFinite() || !hi.allFinite())
    throw std::runtime_error("neighbour search: non-finite particle position");
  const double gap = reach_ + skin_;
  const double cell = 2.0 * r_max + gap;
  std::array<long long, 3> dims{};
  for (int a = 0; a < 3; ++a) {
    dims[a] = std::max<long long>(1, static_cast<long long>((hi[a] - lo[a]) / cell) + 1);
    // A runaway particle must not make the grid explode in memory: cap the cells per axis.
    dims[a] = std::min<long long>(dims[a], 1024);
  }
  const double inv_cell[3] = {dims[0] / std::max(hi[0] - lo[0] + cell, cell),
                              dims[1] / std::max(hi[1] - lo[1] + cell, cell),
                              dims[2] / std::max(hi[2] - lo[2] + cell, cell)};
  auto coord = [&](const Vec3& x, int a) {
    long long c = static_cast<long long>((x[a] - lo[a]) * inv_cell[a]);
    return std::clamp<long long>(c, 0, dims[a] - 1);
  };

  // Counting sort of particles into cells; within a cell, particles keep index order.
  const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<std::uint32_t> cell_of(n), start(cells + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    cell_of[i] =
        static_cast<std::uint32_t>((coord(x, 2) * dims[1] + coord(x, 1)) * dims[0] + coord(x, 0));
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Each fixed block of particles i collects its partners j > i; blocks are concatenated
  // in order, so the list comes out sorted by (i, j) whatever the thread count.
  const std::size_t blocks = (n + parallel::kBlock - 1) / parallel::kBlock;
  std::vector<std::vector<std::uint32_t>> block_first(blocks), block_second(blocks);
  parallel::for_each_block(n, [&](std::size_t b, std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> partners;
    auto& bf = block_first[b];
    auto& bs = block_second[b];
    for (std::size_t i = begin; i < end; ++i) {
      partners.clear();
      const Vec3& xi = p.position[i];
      const long long cx = coord(xi, 0), cy = coord(xi, 1), cz = coord(xi, 2);
      for (long long z = std::max(0LL, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
        for (long long y = std::max(0LL, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
          for (long long x = std::max(0LL, cx - 1); x <= std::min(dims[0] - 1, cx + 1); ++x) {
            const std::size_t c = static_cast<std::size_t>((z * dims[1] + y) * dims[0] + x);
            for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
              const std::uint32_t j = members[k];
              if (j <= i) continue;
              const double cut = p.radius[i] + p.radius[j] + gap;
              if ((p.position[j] - xi).squaredNorm() < cut * cut) partners.push_back(j);
            }
          }
      std::sort(partners.begin(), partners.end());
      for (std::uint32_t j : partners) {
        bf.push_back(static_cast<std::uint32_t>(i));
        bs.push_back(j);
      }
    }
  });
  std::size_t total = 0;
  for (const auto& b : block_first) total += b.size();
  first.reserve(total);
  second.reserve(total);
  for (std::size_t b = 0; b < blocks; ++b) {
    first.insert(first.end(), block_first[b].begin(), block_first[b].end());
    second.insert(second.end(), block_second[b].begin(), block_second[b].end());
  }
}

void brute_force_pairs(const Particles& p, double cutoff_gap, std::vector<std::uint32_t>& first,
                       std::vector<std::uint32_t>& second) {
  first.clear();
  second.clear();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + cutoff_gap;
      if ((p.position[j] - p.position[i]).squaredNorm() < cut * cut) {
        first.push_back(static_cast<std::uint32_t>(i));
        second.push_back(static_cast<std::uint32_t>(j));
      }
    }
}

} // namespace pendular
