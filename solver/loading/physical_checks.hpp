#pragma once
// Physical sanity of a running state, the second half of the numerical-failure detection
// (the first, in Simulation::step, stops at the first non-finite value). A finite state can
// still be impossible: under stresses far beyond what the stiffness carries (σ/E of order
// 1), spheres pass through each other and the walls cross the sample, and every
// measurement afterwards is meaningless (negative porosities). The loading stages check
// the state every kCheckInterval steps and at the first and last sample of every stage
// (StageDriver); the limits and their reasons are in docs/physics.md, "Failure detection".
#include "engine/simulation.hpp"
#include "loading/initial_overlap.hpp"
#include <cstdint>
#include <string>

namespace pendular::loading {

/// Largest overlap a running state may reach, as a fraction of the smaller radius (of the
/// sphere's radius at a wall). At an overlap of the whole smaller radius its centre reaches
/// the other sphere's surface and the centre-to-centre normal no longer describes a contact
/// of two surfaces; half of that leaves a factor 2 before this breakdown and 1.4× over the
/// largest overlap measured in runs at σ/E = 2·10⁻², a hundred times the scenes' (36%;
/// docs/physics.md, "Failure detection"). The initial-state rule (initial_overlap.hpp)
/// uses it too: a state the run may reach is a state it may start from.
inline constexpr double kMaxRunOverlap = 0.5;
/// Largest normal stress on any wall, as a multiple of the Young modulus E. Equal spheres
/// of radius R at the overlap limit f·R push a wall with Kw·f·R = 2E·f·R² each; at most
/// 0.907/(π·R²·(1 − f/2)²) of them fit on a unit area (hexagonal, centres at least
/// (2 − f)·R apart), so σ ≤ 0.577·f·E/(1 − f/2)² = 0.51·E (f = 0.5). The limit is twice
/// that: a wall stress above E needs overlaps beyond the limit, or a face area the walls
/// no longer enclose.
inline constexpr double kMaxWallStressPerYoung = 1.0;
/// Steps between checks (besides the first and last sample of every stage). A check is
/// O(N + pairs), a quarter of a step's time on 1,000 compacted spheres (docs/physics.md):
/// every 1,000 steps it costs 0.03% of the run.
inline constexpr std::int64_t kCheckInterval = 1000;

/// A finite but physically impossible state: names the quantity, its value, the limit,
/// the step and the particle, pair or wall.
struct PhysicalFailure : NumericalFailure {
  using NumericalFailure::NumericalFailure;
};

/// Empty if the state is physically possible, else what is not (the first of: the wall
/// box, the porosity, a centre outside the box, the largest overlap, a wall stress). Reads
/// only: a run that passes is bit-identical to one not checked.
std::string physical_violation(const Simulation& sim);

/// Throws PhysicalFailure with physical_violation's text if it is not empty.
void check_physical_state(const Simulation& sim);

} // namespace pendular::loading
