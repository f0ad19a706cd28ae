#pragma once
// The initial-state rule (docs/physics.md, "Initial overlaps"): a state the run starts
// from (--from STATE) is checked before any work. Every particle must have a finite
// position and velocity and a positive finite radius and mass, and no sphere may overlap
// another sphere or a wall by more than kMaxRunOverlap of the smaller radius (of the
// sphere's radius at a wall), the limit a running state is held to (physical_checks.hpp):
// a state the run may reach is a state it may start from, so every state a run saves is
// accepted again (high-confinement runs save states with overlaps of 10–36%). Overlaps
// within the limit are left to the dynamics: the elastic law is linear, so the damped
// dynamics pushes them apart with a bounded energy, ½·Kn·δ² per pair, which only decreases
// afterwards. Generated clouds never overlap (generation.hpp).
#include "engine/particles.hpp"
#include "engine/wall_box.hpp"
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pendular::loading {

struct LargestOverlap {
  double relative = 0.0; // overlap / smaller radius (0: nothing touches)
  double depth = 0.0;    // m, Ri + Rj − |xj − xi| (or R − distance to the wall)
  std::size_t i = 0, j = 0;
  int wall = -1; // −1: a pair (i, j); else the wall of sphere i: 0..2 lower x,y,z, 3..5 upper
};

/// The largest overlap in the state (pairs through the neighbour grid, O(N)). Requires
/// finite positions and radii (see check_initial_state).
LargestOverlap largest_overlap(const Particles& particles, const WallBox& walls);
/// The same over the walls and the given pairs only (first[k], second[k]): a running
/// simulation's neighbour list holds every pair that can touch, so no grid is built.
LargestOverlap largest_overlap(const Particles& particles, const WallBox& walls,
                               const std::vector<std::uint32_t>& first,
                               const std::vector<std::uint32_t>& second);

/// "lower x" ... "upper z" for the wall numbering of LargestOverlap::wall.
const char* wall_name(int wall);
/// "particles i and j overlap by D m, P% of the smaller radius" (or the sphere and its wall).
std::string describe(const LargestOverlap& overlap);

/// Empty if the state obeys the rule, else what is wrong: the particle (pair or wall),
/// the quantity or the overlap, and what is allowed.
std::string check_initial_state(const Particles& particles, const WallBox& walls);

} // namespace pendular::loading
