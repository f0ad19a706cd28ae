#include "loading/physical_checks.hpp"
#include <cstdio>

namespace pendular::loading {

namespace {
const char* axis_name(int a) {
  return a == 0 ? "x" : a == 1 ? "y" : "z";
}
std::string at_step(const Simulation& sim) {
  return "physically impossible state at step " + std::to_string(sim.step_count) + ": ";
}
std::string limits_hint() {
  return " (docs/physics.md, \"Failure detection\")";
}
} // namespace

std::string physical_violation(const Simulation& sim) {
  const Particles& P = sim.particles;
  const WallBox& w = sim.walls;
  char buf[320];
  for (int a = 0; a < 3; ++a)
    if (!(w.upper[a] > w.lower[a])) {
      std::snprintf(buf, sizeof buf,
                    "the walls crossed on axis %s (lower %.6g m, upper %.6g m): allowed: lower < "
                    "upper",
                    axis_name(a), w.lower[a], w.upper[a]);
      return at_step(sim) + buf + limits_hint();
    }
  const double porosity = sim.porosity();
  if (!(porosity > 0.0 && porosity < 1.0)) {
    std::snprintf(buf, sizeof buf,
                  "porosity %.6g (solid volume %.6g m³ in a box of %.6g m³): allowed: 0 < "
                  "porosity < 1",
                  porosity, sim.solid_volume(), w.volume());
    return at_step(sim) + buf + limits_hint();
  }
  // Negated comparisons: a NaN centre counts as outside.
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!(P.position[i][a] > w.lower[a] && P.position[i][a] < w.upper[a])) {
        std::snprintf(buf, sizeof buf,
                      "the centre of particle %zu is outside the wall box (%s = %.6g m, walls at "
                      "%.6g and %.6g m): allowed: every centre inside the box",
                      i, axis_name(a), P.position[i][a], w.lower[a], w.upper[a]);
        return at_step(sim) + buf + limits_hint();
      }
  const LargestOverlap o = largest_overlap(P, w, sim.contacts.first, sim.contacts.second);
  if (o.relative > kMaxRunOverlap) {
    std::snprintf(buf, sizeof buf, ": allowed: overlaps up to %g%%", 100 * kMaxRunOverlap);
    return at_step(sim) + "overlap: " + describe(o) + buf + limits_hint();
  }
  const double max_stress = kMaxWallStressPerYoung * sim.contact_law.young_modulus;
  for (int wall = 0; wall < 6; ++wall) {
    const int a = wall % 3;
    const double force = wall < 3 ? w.lower_force[a] : w.upper_force[a];
    const double stress = force / w.face_area(a);
    if (!(stress <= max_stress)) {
      std::snprintf(buf, sizeof buf,
                    "wall stress: the %s wall carries %.4g Pa (%.4g N on %.4g m²): allowed: up to "
                    "%g × material.young_modulus = %.4g Pa",
                    wall_name(wall), stress, force, w.face_area(a), kMaxWallStressPerYoung,
                    max_stress);
      return at_step(sim) + buf + limits_hint();
    }
  }
  return "";
}

void check_physical_state(const Simulation& sim) {
  if (std::string what = physical_violation(sim); !what.empty()) throw PhysicalFailure(what);
}

} // namespace pendular::loading
