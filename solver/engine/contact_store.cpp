#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include <cmath>
#include <stdexcept>
#include <string>

namespace pendular {

void ContactStore::replace_pairs(std::vector<std::uint32_t>&& new_first,
                                 std::vector<std::uint32_t>&& new_second,
                                 std::size_t particle_count) {
  const std::size_t m = new_first.size();
  if (m >= kIndexLimit || particle_count >= kIndexLimit)
    throw std::length_error(
        "contact store: " + std::to_string(m) + " pairs of " + std::to_string(particle_count) +
        " particles; both must be below 2^31 (the 32-bit rows of the step's sums)");
  std::vector<physics::FrictionHistory> carried(m);
  std::vector<double> carried_normal(m, 0.0); // "touching at the last evaluation" is state too
  std::vector<std::uint8_t> carried_meniscus(menisci_enabled ? m : 0, 0);
  const bool carry_profiles = menisci_enabled && meniscus_profile.size() == first.size();
  std::vector<bridge::MeniscusProfile> carried_profile(menisci_enabled ? m : 0);
  std::size_t k = 0; // cursor in the old (sorted) list
  for (std::size_t p = 0; p < m; ++p) {
    const std::uint64_t key = (std::uint64_t(new_first[p]) << 32) | new_second[p];
    while (k < first.size() && ((std::uint64_t(first[k]) << 32) | second[k]) < key) ++k;
    if (k < first.size() && first[k] == new_first[p] && second[k] == new_second[p]) {
      carried[p] = friction[k];
      carried_normal[p] = normal_force[k];
      if (!carried_meniscus.empty()) carried_meniscus[p] = meniscus[k];
      if (carry_profiles) carried_profile[p] = meniscus_profile[k];
    }
  }
  first = std::move(new_first);
  second = std::move(new_second);
  friction = std::move(carried);

  normal_force = std::move(carried_normal);
  meniscus = std::move(carried_meniscus);
  meniscus_profile = std::move(carried_profile);
  formed_contact_force_sum = 0.0; // no force evaluated on this list yet
  normal_stiffness.clear();       // refilled by the next step

  const std::size_t blocks = (particle_count + parallel::kBlock - 1) / parallel::kBlock;
  block_pair_offset.assign(blocks + 1, std::uint32_t(m));
  block_pair_offset[0] = 0;
  for (std::size_t b = 1, p = 0; b < blocks; ++b) {
    while (p < m && first[p] < b * parallel::kBlock) ++p;
    block_pair_offset[b] = std::uint32_t(p);
  }
  // Cross lines numbered in pair order; per particle (as `second`) in pair order too.
  std::vector<std::uint32_t> line(m, ~std::uint32_t(0));
  std::uint32_t lines = 0;
  block_cross_offset.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    block_cross_offset[b] = lines;
    for (std::size_t p = block_pair_offset[b]; p < block_pair_offset[b + 1]; ++p)
      if (second[p] / parallel::kBlock != b) line[p] = lines++;
  }
  block_cross_offset[blocks] = lines;
  cross_row_base = particle_count;
  cross_offset.assign(particle_count + 1, 0);
  for (std::size_t p = 0; p < m; ++p)
    if (line[p] != ~std::uint32_t(0)) ++cross_offset[second[p] + 1];
  for (std::size_t i = 0; i < particle_count; ++i) cross_offset[i + 1] += cross_offset[i];
  second_sum.assign(second.begin(), second.end());
  for (std::size_t p = 0; p < m; ++p)
    if (line[p] != ~std::uint32_t(0)) second_sum[p] = std::uint32_t(particle_count + line[p]);
  candidate.clear(); // selected by the next dry step
  candidate_first.clear(), candidate_second.clear(), candidate_second_sum.clear();
  candidates_selected = false;
  block_candidate_offset.assign(blocks + 1, 0);
  cross_row.assign(cross_offset[particle_count], 0);
  cross_owner.assign(cross_offset[particle_count], 0);
  std::vector<std::uint32_t> fill(cross_offset.begin(), cross_offset.end() - 1);
  for (std::size_t p = 0; p < m; ++p)
    if (line[p] != ~std::uint32_t(0)) {
      cross_owner[fill[second[p]]] = second[p];
      cross_row[fill[second[p]]++] = std::uint32_t(particle_count + line[p]);
    }
}

void ContactStore::select_candidates(const Particles& p, double gap) {
  const std::size_t blocks = block_pair_offset.empty() ? 0 : block_pair_offset.size() - 1;
  candidate.clear();
  block_candidate_offset.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    block_candidate_offset[b] = std::uint32_t(candidate.size());
    for (std::size_t k = block_pair_offset[b]; k < block_pair_offset[b + 1]; ++k) {
      const std::uint32_t i = first[k], j = second[k];
      const double reach = p.radius[i] + p.radius[j] + gap;
      if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach || normal_force[k] > 0.0)
        candidate.push_back(std::uint32_t(k));
    }
  }
  block_candidate_offset[blocks] = std::uint32_t(candidate.size());
  if (!candidate.empty()) candidate.insert(candidate.end(), kCandidatePadding, candidate.back());
  candidate_first.resize(candidate.size());
  candidate_second.resize(candidate.size());
  candidate_second_sum.resize(candidate.size());
  for (std::size_t e = 0; e < candidate.size(); ++e) {
    candidate_first[e] = first[candidate[e]];
    candidate_second[e] = second[candidate[e]];
    candidate_second_sum[e] = second_sum[candidate[e]];
  }
  candidates_selected = true;
}

void ContactStore::refresh(NeighbourGrid& grid, const Particles& p, bool candidates) {
  const NeighbourGrid::Staleness stale = grid.staleness(p, candidates);
  if (stale.list) {
    std::vector<std::uint32_t> f, s;
    grid.build(p, f, s);
    replace_pairs(std::move(f), std::move(s), p.size());
  }
  if (candidates && (stale.candidates || !candidates_selected)) {
    select_candidates(p, grid.candidate_gap());
    grid.candidates_selected(p);
  }
}

double ContactStore::contact_force_sum() const {
  if (formed_contact_force_sum) return *formed_contact_force_sum;
  // Dry: F = Fn·n + Ft with Ft in the contact plane (the step projects it there and adds
  // increments in the plane), so |F| = sqrt(Fn² + |Ft|²) to round-off.
  return parallel::sum(size(), 0.0, [&](std::size_t k) {
    const double fn = normal_force[k];
    return fn > 0.0 ? std::sqrt(fn * fn + friction[k].shear_force.squaredNorm()) : 0.0;
  });
}

std::size_t ContactStore::touching_count() const {
  std::size_t n = 0;
  for (double f : normal_force) n += (f > 0.0);
  return n;
}

} // namespace pendular
