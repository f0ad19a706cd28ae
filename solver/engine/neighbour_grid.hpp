#pragma once
// O(N) neighbour search: a uniform cell grid builds a Verlet list of candidate pairs
// whose surfaces are closer than reach + skin. The list stays valid while no particle has
// moved more than skin/2 since it was built (two particles closing in can then have
// gained at most `skin` on each other), so it is rebuilt only when that happens.
// `reach` is how far beyond contact the physics acts (0 dry; the largest rupture
// distance when menisci exist).
//
// A dry step needs less than the list: only the pairs that can touch soon. The grid also
// keeps the validity of that finer selection (ContactStore::select_candidates: the pairs
// closer than candidate_gap(), a sixth of the skin), by the same argument with
// 0.45·candidate_gap(): most list pairs of a dense packing are never looked at between two
// selections, and a selection is one pass over the list.
#include "engine/particles.hpp"
#include <cstdint>
#include <limits>
#include <vector>

namespace pendular {

class NeighbourGrid {
public:
  NeighbourGrid(double skin = 0.0, double reach = 0.0) : skin_(skin), reach_(reach) {}

  double skin() const { return skin_; }
  double reach() const { return reach_; }
  void set_reach(double reach) {
    reach_ = reach;
    invalidate();
  }
  void set_skin(double skin) {
    skin_ = skin;
    invalidate();
  }
  void invalidate() { reference_.clear(); }

  /// Surface gap below which a list pair is a contact candidate (dry steps), m.
  double candidate_gap() const { return skin_ / 6.0; }

  struct Staleness {
    bool list;       // some particle moved more than skin/2 since the last build
    bool candidates; // ... more than 0.45·candidate_gap() since the last candidate selection
  };
  /// Both checks (`candidates` true unless asked for and a selection was recorded for as
  /// many particles): the candidate check first, then the list check unless the candidate
  /// check proves it would pass (see staleness()). A new list needs a new selection too:
  /// ContactStore::refresh sees to that.
  Staleness staleness(const Particles& p, bool with_candidates) const;
  bool needs_rebuild(const Particles& p) const { return staleness(p, false).list; }
  /// Records the positions at which the candidates were selected, and how far the farthest
  /// particle then was from its position at the last build.
  void candidates_selected(const Particles& p);

  /// Sorted candidate pairs (first < second) with |xj − xi| < Ri + Rj + reach + skin.
  void build(const Particles& p, std::vector<std::uint32_t>& first,
             std::vector<std::uint32_t>& second);

  std::uint64_t builds() const { return builds_; }
  std::uint64_t candidate_selections() const { return candidate_selections_; }

private:
  double skin_, reach_;
  SphereVectors reference_, candidate_reference_;
  // max |x − x_build| at the last selection since the last build (infinite if none), m
  double drift_at_selection_ = std::numeric_limits<double>::infinity();
  std::uint64_t builds_ = 0, candidate_selections_ = 0;
};

/// Brute-force O(N²) reference of NeighbourGrid::build (tests only).
void brute_force_pairs(const Particles& p, double cutoff_gap, std::vector<std::uint32_t>& first,
                       std::vector<std::uint32_t>& second);

} // namespace pendular
