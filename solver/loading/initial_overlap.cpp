#include "loading/initial_overlap.hpp"
#include "engine/neighbour_grid.hpp"
#include "loading/physical_checks.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace pendular::loading {

const char* wall_name(int w) {
  static const char* names[] = {"lower x", "lower y", "lower z", "upper x", "upper y", "upper z"};
  return names[w];
}

namespace {
std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
} // namespace

LargestOverlap largest_overlap(const Particles& p, const WallBox& walls,
                               const std::vector<std::uint32_t>& first,
                               const std::vector<std::uint32_t>& second) {
  LargestOverlap worst;
  const std::size_t n = p.size();
  // Walls: the infinite-radius limit, overlap relative to the sphere's radius. (Compared
  // as depth > worst·r, without a division per candidate: the periodic checks of a running
  // state use this too, physical_checks.hpp.)
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    for (int a = 0; a < 3; ++a) {
      const double lo = r - (p.position[i][a] - walls.lower[a]);
      const double hi = r - (walls.upper[a] - p.position[i][a]);
      if (lo > 0 && lo > worst.relative * r) worst = {lo / r, lo, i, i, a};
      if (hi > 0 && hi > worst.relative * r) worst = {hi / r, hi, i, i, a + 3};
    }
  }
  for (std::size_t k = 0; k < first.size(); ++k) {
    const std::size_t i = first[k], j = second[k];
    const double contact = p.radius[i] + p.radius[j];
    const double d2 = (p.position[j] - p.position[i]).squaredNorm();
    if (!(d2 < contact * contact)) continue; // apart (the list holds pairs within its reach)
    const double depth = contact - std::sqrt(d2);
    const double r_min = std::min(p.radius[i], p.radius[j]);
    if (depth > 0 && depth > worst.relative * r_min) worst = {depth / r_min, depth, i, j, -1};
  }
  return worst;
}

LargestOverlap largest_overlap(const Particles& p, const WallBox& walls) {
  // Pairs: candidates closer than contact (no reach, no skin), then the exact overlap.
  NeighbourGrid grid(0.0, 0.0);
  std::vector<std::uint32_t> first, second;
  grid.build(p, first, second);
  return largest_overlap(p, walls, first, second);
}

std::string check_initial_state(const Particles& p, const WallBox& walls) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(walls.lower[a]) || !std::isfinite(walls.upper[a]) ||
        !(walls.upper[a] > walls.lower[a]))
      return "the wall box is not a finite box (axis " + std::to_string(a) + ": " +
             fmt("%.6g", walls.lower[a]) + " to " + fmt("%.6g", walls.upper[a]) +
             " m): allowed: finite walls with lower < upper";
  if (p.angular_velocity.size() != p.size() || p.velocity.size() != p.size() ||
      p.position.size() != p.size() || p.mass.size() != p.size())
    return "the particle arrays have different lengths (" + std::to_string(p.size()) +
           " radii): allowed: one position, velocity, angular velocity and mass per particle";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string who = "particle " + std::to_string(i);
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0))
      return who + " has radius " + fmt("%.6g", p.radius[i]) + " m: allowed: a finite radius > 0";
    if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0))
      return who + " has mass " + fmt("%.6g", p.mass[i]) + " kg: allowed: a finite mass > 0";
    if (!p.position[i].allFinite()) return who + " has a non-finite position";
    if (!p.velocity[i].allFinite()) return who + " has a non-finite velocity";
    if (!p.angular_velocity[i].allFinite()) return who + " has a non-finite angular velocity";
  }
  const LargestOverlap w = largest_overlap(p, walls);
  if (w.relative <= kMaxRunOverlap) return "";
  return describe(w) + ": allowed: overlaps up to " + fmt("%g", 100 * kMaxRunOverlap) +
         "% (docs/physics.md, \"Initial overlaps\")";
}

std::string describe(const LargestOverlap& w) {
  if (w.wall >= 0)
    return "particle " + std::to_string(w.i) + " overlaps the " + wall_name(w.wall) + " wall by " +
           fmt("%.3g", w.depth) + " m, " + fmt("%.3g", 100 * w.relative) + "% of its radius";
  return "particles " + std::to_string(w.i) + " and " + std::to_string(w.j) + " overlap by " +
         fmt("%.3g", w.depth) + " m, " + fmt("%.3g", 100 * w.relative) + "% of the smaller radius";
}

} // namespace pendular::loading
