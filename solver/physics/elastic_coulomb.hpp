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
  PaddedVec3 shear_force; // N, on j; padded, so the step moves it as one row
};

/// What one evaluation produced: force on j (on i: the opposite) and slip dissipation.
struct ContactForce {
  Vec3 force_on_j;
  double normal_force;     // elastic repulsive magnitude Kn·(−Un) ≥ 0
  double slip_dissipation; // J dissipated by Coulomb slip during this step
};

/// The law on plain components for one overlapping pair (Un ≤ 0), written without jumps
/// (every branch of the law is a select) so that the DEM step evaluates it on SIMD lanes
/// over a chunk of pairs (engine/pair_lanes.hpp). It comes in two parts, which the lanes run
/// as separate loops (each short enough for the processor to overlap the square roots and
/// quotients of several chunks of lanes): the shear force carried into the current contact
/// plane plus the elastic increment, then the Coulomb limit. Operations and their order are
/// those of the law written as Vec3 statements (kept as the reference in
/// tests/unit/test_pair_lanes.cpp, which checks that both give the same bits).
///
/// Part 1. Inputs: unit normal n (i to j), the tangential relative velocity vt, the spin
/// about the normal, kt = α·Kn, dt; in/out: the shear force (t_x, t_y, t_z) on j, out as the
/// trial force before the Coulomb limit.
inline void carry_shear_lane(double nx, double ny, double nz, double vtx, double vty, double vtz,
                             double spin, double kt, double dt, double& tx, double& ty,
                             double& tz) {
  // Carry the shear force into the current contact plane: remove its normal component
  // (the plane turned with the pair) keeping its length, then twist it with the pair by
  // ω_n·dt about n. A zero force stays zero: its rotated candidate (a 0/0 quotient) is
  // formed like every lane's, and not selected.
  const double len2 = (tx * tx + ty * ty) + tz * tz;
  const double along = (tx * nx + ty * ny) + tz * nz;
  const double px = tx - along * nx, py = ty - along * ny, pz = tz - along * nz;
  const double l2 = (px * px + py * py) + pz * pz;
  const double length_kept = std::sqrt(len2 / l2); // every quotient is formed, then selected
  const double keep = l2 > 0.0 ? length_kept : 1.0;
  const double qx = px * keep, qy = py * keep, qz = pz * keep;
  const double twist = spin * dt;
  const double cx = ny * qz - nz * qy, cy = nz * qx - nx * qz, cz = nx * qy - ny * qx;
  const bool carried = len2 > 0.0;
  const double ktdt = kt * dt; // eq. Kt: dFt = −Kt·dUt
  const double sx = (carried ? qx + cx * twist : tx) - ktdt * vtx;
  const double sy = (carried ? qy + cy * twist : ty) - ktdt * vty;
  const double sz = (carried ? qz + cz * twist : tz) - ktdt * vtz;
  tx = sx, ty = sy, tz = sz;
}

/// Part 2. Inputs: the elastic normal magnitude fn = Kn·(−Un) (eq. Kn), kt, tan φc; in/out:
/// the trial shear force, out limited to |Ft| ≤ tan φc·fn; out: the slip dissipation.
inline void coulomb_limit_lane(double fn, double kt, double friction_coefficient, double& tx,
                               double& ty, double& tz, double& slip_dissipation) {
  const double sx = tx, sy = ty, sz = tz;
  const double ft_max = friction_coefficient * fn; // Coulomb limit on the elastic part
  const double ft_len = std::sqrt((sx * sx + sy * sy) + sz * sz);
  const bool slips = ft_len > ft_max;
  const double slipped = ft_max * (ft_len - ft_max) / kt; // slip length · limit force
  slip_dissipation = slips & (kt > 0.0) ? slipped : 0.0;
  const double ratio = ft_max / ft_len;
  const double cut = ft_len > 0.0 ? ratio : 0.0;
  tx = slips ? sx * cut : sx;
  ty = slips ? sy * cut : sy;
  tz = slips ? sz * cut : sz;
}

/// Both parts for one pair: also returns the elastic normal magnitude.
inline void elastic_coulomb_lane(double nx, double ny, double nz, double separation, double vtx,
                                 double vty, double vtz, double spin, double kn,
                                 double stiffness_ratio, double friction_coefficient, double dt,
                                 double& tx, double& ty, double& tz, double& normal_force,
                                 double& slip_dissipation) {
  const double kt = stiffness_ratio * kn;
  const double fn = -kn * separation; // eq. Kn, repulsive magnitude
  carry_shear_lane(nx, ny, nz, vtx, vty, vtz, spin, kt, dt, tx, ty, tz);
  coulomb_limit_lane(fn, kt, friction_coefficient, tx, ty, tz, slip_dissipation);
  normal_force = fn;
}

/// Evaluates the law for an overlapping pair (Un ≤ 0) over one step of length dt, with the
/// pair's normal stiffness kn = normal_stiffness(E, Ri, Rj) given (the DEM step keeps it per
/// pair, computed once per neighbour list). Reads: geometry, params; writes: history (shear
/// force). Pure otherwise.
inline ContactForce elastic_coulomb_force_kn(const PairGeometry& g, double kn,
                                             double stiffness_ratio, double friction_coefficient,
                                             double dt, FrictionHistory& history) {
  Vec3& ft = history.shear_force;
  ContactForce out;
  elastic_coulomb_lane(g.normal.x(), g.normal.y(), g.normal.z(), g.separation,
                       g.relative_velocity_tangential.x(), g.relative_velocity_tangential.y(),
                       g.relative_velocity_tangential.z(), g.spin_about_normal, kn, stiffness_ratio,
                       friction_coefficient, dt, ft.x(), ft.y(), ft.z(), out.normal_force,
                       out.slip_dissipation);
  for (int a = 0; a < 3; ++a) out.force_on_j[a] = out.normal_force * g.normal[a] + ft[a];
  return out;
}

/// The same with Kn from the radii (eq. E).
inline ContactForce elastic_coulomb_force(const PairGeometry& g, double young,
                                          double stiffness_ratio, double friction_coefficient,
                                          double dt, FrictionHistory& history) {
  return elastic_coulomb_force_kn(g, normal_stiffness(young, g.radius_i, g.radius_j),
                                  stiffness_ratio, friction_coefficient, dt, history);
}

} // namespace pendular::physics
