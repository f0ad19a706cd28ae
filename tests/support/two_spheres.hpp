#pragma once
// Two spheres at a prescribed separation, wetted at fixed suction: the set-up of the
// meniscus tests (tests/wet, tests/stability). R1 = 20 µm, R2 = 30 µm, water (γ = 0.073
// N/m), Δu = 30 kPa, contact angle 0, so r = R2/R1 = 1.5 and u* = Δu·R2/γ = 12.3. The walls
// are far away and gravity is off: the only forces are the contact and the meniscus.
#include "bridge/exact_solver.hpp"
#include "loading/wetting.hpp"
#include <numbers>
#include <utility>

namespace pendular::test_support {

inline constexpr double R1 = 2e-5, R2 = 3e-5, surface_tension = 0.073, suction = 30e3;

/// The dimensionless case of the pair for the bridge solvers (lengths by R2).
inline bridge::BridgeCase pair_case() {
  return {R2 / R1, suction * R2 / surface_tension, 0.0};
}

/// Force of dimensionless force F* (scaled by 2πγR2), N.
inline double dimensional_force(double force_star) {
  return 2 * std::numbers::pi * surface_tension * R2 * force_star;
}

struct TwoSpheres {
  Simulation sim;

  /// Sphere 2 at surface separation `separation` (m) along x from sphere 1; dry.
  explicit TwoSpheres(double separation = 0.0) {
    sim.particles.add(Vec3(0, 0, 0), R1, 2600);
    sim.particles.add(Vec3(R1 + R2 + separation, 0, 0), R2, 2600);
    sim.walls.lower = {-1, -1, -1};
    sim.walls.upper = {1, 1, 1};
    sim.prepare();
  }

  /// Switches the suction on (default table resolution); drying forms bridges at every
  /// pair closer than the rupture distance, wetting at contacts only.
  void wet(physics::HydraulicBranch branch = physics::HydraulicBranch::wetting,
           bridge::BridgeModel model = bridge::BridgeModel::table) {
    physics::CapillaryParams p;
    p.suction = suction;
    p.surface_tension = surface_tension;
    p.branch = branch;
    p.model = model;
    sim.set_capillary(loading::build_capillary_table(sim, p, 1.0), p,
                      branch == physics::HydraulicBranch::drying);
  }

  /// Places sphere 2 at rest at separation `un` (quasi-static), steps once, and returns
  /// the attractive force on sphere 2 along the axis (N) and whether a meniscus exists.
  std::pair<double, bool> at(double un) {
    sim.particles.position[0] = Vec3::Zero();
    sim.particles.position[1] = Vec3(R1 + R2 + un, 0, 0);
    sim.particles.velocity[0] = sim.particles.velocity[1] = Vec3::Zero();
    sim.step();
    const bool exists = !sim.contacts.meniscus.empty() && sim.contacts.meniscus[0];
    return {-sim.particles.force[1].x(), exists};
  }
};

} // namespace pendular::test_support
