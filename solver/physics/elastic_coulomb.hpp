#pragma once
// Linear elastic - Coulomb contact law of Scholtès et al. (2009), "Contact friction model":
//   Fn = Kn·Un for Un ≤ 0                        (eq. Kn)
//   dFt = −Kt·dUt                                (eq. Kt)
//   Kn = 2·E·R1·R2/(R1+R2),  Kt = α·Kn            (eq. E)
//   |Ft| ≤ tan(φc)·|Fn|, Fn the elastic (repulsive) part.
// The tangential force is incremental and lives in the contact plane, which rotates with
// the pair: before each increment it is carried along by the change of normal (projection
// with length kept) and by the pair's mean spin about the normal (twist).
#include "engine/vec.hpp"
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pendular::physics {

struct ElasticCoulombParams {
  double young_modulus = 50e6;  // E, Pa
  double stiffness_ratio = 0.5; // α = Kt/Kn
  double friction_deg = 30.0;   // φc

  double friction_coefficient() const { return std::tan(friction_deg * std::numbers::pi / 180.0); }
  void validate() const {
    if (!(young_modulus > 0 && std::isfinite(young_modulus)))
      throw std::invalid_argument("young_modulus must be > 0 and finite");
    if (!(stiffness_ratio >= 0 && stiffness_ratio <= 10))
      throw std::invalid_argument("stiffness_ratio must be in [0, 10]");
    if (!(friction_deg >= 0 && friction_deg < 90))
      throw std::invalid_argument("friction_deg must be in [0, 90)");
  }
};

/// Normal stiffness between spheres (eq. E); a wall is the limit R2 → ∞: Kn = 2·E·R1.
inline double normal_stiffness(double young, double r1, double r2) {
  return 2.0 * young * r1 * r2 / (r1 + r2);
}
inline double wall_normal_stiffness(double young, double r) {
  return 2.0 * young * r;
}

/// Geometry of one sphere pair at the current step (normal from i to j).
struct PairGeometry {
  Vec3 normal;       // n, unit, from i to j
  double separation; // Un = |xj − xi| − (Ri + Rj), negative = overlap
  double radius_i, radius_j;
  Vec3 relative_velocity_tangential; // of j's contact point relative to i's, in the plane
  double spin_about_normal;          // ((ωi + ωj)/2)·n, rad/s (twist of the plane)
};

/// History of the frictional slot: the tangential force on j (force on i is its opposite).
struct FrictionHistory {
  Vec3 shear_force = Vec3::Zero();
};

/// What one evaluation produced: force on j (on i: the opposite) and slip dissipation.
struct ContactForce {
  Vec3 force_on_j;
  double normal_force;     // elastic repulsive magnitude Kn·(−Un) ≥ 0
  double slip_dissipation; // J dissipated by Coulomb slip during this step
};

/// Evaluates the law for an overlapping pair (Un ≤ 0) over one step of length dt, with the
/// pair's normal stiffness kn = normal_stiffness(E, Ri, Rj) given (the DEM step keeps it per
/// pair, computed once per neighbour list). Reads: geometry, params; writes: history (shear
/// force). Pure otherwise.
inline ContactForce elastic_coulomb_force_kn(const PairGeometry& g, double kn,
                                             double stiffness_ratio, double friction_coefficient,
                                             double dt, FrictionHistory& history) {
  const double kt = stiffness_ratio * kn;
  const double fn = -kn * g.separation; // eq. Kn, repulsive magnitude

  // Carry the shear force into the current contact plane: remove its normal component
  // (the plane turned with the pair) keeping its length, then twist it with the pair.
  Vec3 ft = history.shear_force;
  const double len2 = ft.squaredNorm();
  if (len2 > 0.0) {
    ft -= ft.dot(g.normal) * g.normal;
    const double l2 = ft.squaredNorm();
    if (l2 > 0.0) ft *= std::sqrt(len2 / l2);
    ft += g.normal.cross(ft) * (g.spin_about_normal * dt); // rotation by ω_n·dt about n
  }
  ft -= kt * dt * g.relative_velocity_tangential; // eq. Kt: dFt = −Kt·dUt

  double dissipation = 0.0;
  const double ft_max = friction_coefficient * fn; // Coulomb limit on the elastic part
  const double ft_len = ft.norm();
  if (ft_len > ft_max) {
    if (kt > 0.0) dissipation = ft_max * (ft_len - ft_max) / kt; // slip length · limit force
    ft *= (ft_len > 0.0 ? ft_max / ft_len : 0.0);
  }
  history.shear_force = ft;
  return {fn * g.normal + ft, fn, dissipation};
}

/// The same with Kn from the radii (eq. E).
inline ContactForce elastic_coulomb_force(const PairGeometry& g, double young,
                                          double stiffness_ratio, double friction_coefficient,
                                          double dt, FrictionHistory& history) {
  return elastic_coulomb_force_kn(g, normal_stiffness(young, g.radius_i, g.radius_j),
                                  stiffness_ratio, friction_coefficient, dt, history);
}

} // namespace pendular::physics
