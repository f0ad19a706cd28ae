#pragma once
// Candidate pairs from the neighbour search, with their history and per-step results.
//
// Pairs are kept sorted by (first, second), first < second. When the neighbour list is
// rebuilt the history of pairs present in both lists is carried over (a linear merge of
// two sorted lists), new pairs start with empty history, vanished pairs are dropped.
// Forces are summed per particle in a fixed order, which is what makes results independent
// of the thread count: the pair loop runs over fixed blocks of particles (the pairs whose
// `first` lies in the block, contiguous since pairs are sorted) and adds each pair's force to
// both spheres when both lie in the block (85% of the pairs of a Morton-ordered packing);
// the other pairs leave their second sphere's share in a row of their own, added to that
// sphere afterwards from the per-particle cross lists (CSR), in pair order.
#include "engine/neighbour_grid.hpp"
#include "engine/particles.hpp"
#include "engine/vec.hpp"
#include "physics/capillary_law.hpp"
#include "physics/elastic_coulomb.hpp"
#include <cstdint>
#include <optional>
#include <vector>

namespace pendular {

struct ContactStore {
  // Pair list and history (carried over rebuilds).
  std::vector<std::uint32_t> first, second;
  std::vector<physics::FrictionHistory> friction;
  /// Capillary slot: 1 where a meniscus exists. Never allocated in a dry run.
  std::vector<std::uint8_t> meniscus;
  /// Capillary lookup cache per pair (pure function of the pair's radii and the table, so
  /// not part of the state: reset when the table changes, carried over rebuilds, refilled
  /// on demand). Sized with `meniscus`; never allocated in a dry run.
  std::vector<bridge::MeniscusProfile> meniscus_profile;
  bool menisci_enabled = false;

  std::vector<double> normal_force; // N, elastic repulsive magnitude (0: not touching)
  /// Kn per pair (eq. E), a function of the radii and E: filled by the step for the
  /// current list and E (`stiffness_young`), cleared when the list changes.
  std::vector<double> normal_stiffness;
  double stiffness_young = 0.0;
  /// Σ |force| over the touching pairs at the last force evaluation (N), for the
  /// unbalanced-force ratio. A wet step forms it (`formed_contact_force_sum`: its meniscus
  /// forces are not kept per pair); after a dry step it is found from the pairs' stored
  /// normal and shear forces when asked for, since it is read every few hundred steps, not
  /// every step. 0 before the first evaluation on this list.
  double contact_force_sum() const;
  std::optional<double> formed_contact_force_sum = 0.0;

  // Pairs of particle block b (particles [b·kBlock, (b+1)·kBlock), parallel::kBlock):
  // [block_pair_offset[b], block_pair_offset[b+1]), the pairs whose `first` is in the block.
  std::vector<std::uint32_t> block_pair_offset;
  // The step adds every pair's force and torque into rows of its sums (Simulation): rows
  // [0, N) are the spheres', and each cross-block pair (`second` in a later block than
  // `first`) has one more row, N + its line, lines numbered in pair order; block b's lines
  // are [block_cross_offset[b], block_cross_offset[b+1]). sum_rows() = N + lines.
  std::vector<std::uint32_t> block_cross_offset;
  std::size_t cross_row_base = 0; // N of the list
  std::size_t sum_rows() const {
    return cross_row_base + (block_cross_offset.empty() ? 0 : block_cross_offset.back());
  }
  // By their `second` particle p: entries [cross_offset[p], cross_offset[p+1]) of
  // `cross_row`, the rows of its cross-block pairs in increasing pair order;
  // cross_owner[e] = p.
  std::vector<std::uint32_t> cross_offset;
  std::vector<std::uint32_t> cross_row;
  std::vector<std::uint32_t> cross_owner;
  // Per pair, the row that receives the force and torque on its second sphere: the sphere's
  // own (second_sum = second) or, for a cross-block pair, its line's (N + line).
  // replace_pairs refuses lists of 2^31 pairs or particles or more, so rows fit 32 bits.
  static constexpr std::size_t kIndexLimit = std::size_t(1) << 31;
  std::vector<std::uint32_t> second_sum;

  // Contact candidates of a dry step, ascending: the pairs whose surfaces are closer than
  // the gap given to select_candidates, and those touching at the last evaluation (they
  // must go through the law once more to forget their shear). Block b's candidates are
  // [block_candidate_offset[b], block_candidate_offset[b+1]). With each candidate, its
  // pair's first, second and second_sum, so that the step reads four candidates' indices
  // with one load each. All four arrays end with kCandidatePadding repeats of the last
  // candidate (the step reads candidates four at a time past a block's end).
  std::vector<std::uint32_t> candidate;
  std::vector<std::uint32_t> candidate_first, candidate_second, candidate_second_sum;
  std::vector<std::uint32_t> block_candidate_offset;
  static constexpr std::size_t kCandidatePadding = 3;
  /// False from replace_pairs until select_candidates: a store whose pairs were replaced
  /// (a new list, a loaded state) has no candidates yet, whatever the grid says.
  bool candidates_selected = false;

  std::size_t size() const { return first.size(); }

  /// Installs a new sorted pair list, carrying history over; rebuilds the block ranges and
  /// the cross lists.
  void replace_pairs(std::vector<std::uint32_t>&& new_first,
                     std::vector<std::uint32_t>&& new_second, std::size_t particle_count);
  /// Selects the contact candidates at the current positions (one pass over the list).
  void select_candidates(const Particles& p, double gap);
  /// What a step does first: rebuilds the pair list when the grid's skin/2 rule asks for it
  /// (carrying history over) and, with `candidates` (dry steps), selects the candidates when
  /// the finer rule asks for it or the list is new.
  void refresh(NeighbourGrid& grid, const Particles& p, bool candidates);
  /// Allocates the capillary slot (all pairs without meniscus); kept over rebuilds.
  void enable_menisci() {
    if (!menisci_enabled) meniscus.assign(first.size(), 0);
    menisci_enabled = true;
    reset_meniscus_profiles();
  }
  /// Drops every capillary lookup cache (the table changed, or the slot was loaded).
  void reset_meniscus_profiles() {
    meniscus_profile.assign(menisci_enabled ? first.size() : 0, {});
  }
  /// Number of pairs in elastic contact after the last force evaluation.
  std::size_t touching_count() const;
};

} // namespace pendular
