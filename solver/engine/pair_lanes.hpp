#pragma once
// The pair loop's structure-of-arrays chunk. The step runs over its pairs in chunks of
// kLanes pairs that carry a force or must forget one: a gather four candidates at a time
// skips the others (engine/pair_gather.hpp),
// what the contact law needs is moved into the chunk's columns four lanes at a time (4 × 4
// transposes of the spheres' padded rows, engine/lane_transpose.hpp), jump-free loops
// evaluate contact kinematics and the law on every lane at once (SIMD), and a scalar pass
// adds the results, as rows, to the spheres in pair order (engine/simulation.cpp). Lanes that do
// not touch (a meniscus holding a pair apart, a pair that just separated) are evaluated too and
// their elastic results dropped by a select.
//
// Every lane does the operations of the scalar law (physics/elastic_coulomb.hpp) in the
// same order, so the chunked step gives the same bits as a pair-by-pair one.
#include "engine/lane_transpose.hpp"
#include "physics/elastic_coulomb.hpp"
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace pendular {

struct PairLanes {
  // 32 lanes: the chunk's columns and rows take 13.5 KB, under half of a 32 KB first-level data
  // cache, beside the spheres' and pairs' rows that stream through it. With 64 (31 KB), the
  // columns were evicted between the loops that write and read them: callgrind's cache model
  // counted 4.4 M write misses per 20 steps at 10,000 spheres against 1.2 M with 32.
  static constexpr std::size_t kLanes = 32;

  // Gathered per pair (i = first, j = second).
  alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes]; // x_j − x_i, m
  alignas(64) double radius_i[kLanes], radius_j[kLanes];
  alignas(64) double vix[kLanes], viy[kLanes], viz[kLanes]; // m/s
  alignas(64) double vjx[kLanes], vjy[kLanes], vjz[kLanes];
  alignas(64) double wix[kLanes], wiy[kLanes], wiz[kLanes]; // rad/s
  alignas(64) double wjx[kLanes], wjy[kLanes], wjz[kLanes];
  alignas(64) double tx[kLanes], ty[kLanes], tz[kLanes]; // shear force history on j, N
  alignas(64) double kn[kLanes];                         // eq. E, N/m
  // In: the elastic normal force of the last evaluation (0: was not touching). Out: the
  // new one, 0 when not touching, else at least the smallest positive double (a touching
  // pair reports a positive normal force even at zero overlap).
  alignas(64) double normal_force[kLanes];
  std::uint32_t pair[kLanes];     // index in the contact store
  std::uint32_t sphere_i[kLanes]; // its first sphere
  std::uint32_t sphere_j[kLanes]; // its second sphere
  // The row of the step's sums that receives the force and torque on the second sphere
  // (ContactStore::second_sum): the sphere's own, or the pair's cross row.
  std::uint32_t second_sum[kLanes];

  /// What the gather places in a lane (engine/pair_gather.hpp), to move it to another.
  struct Gathered {
    std::uint32_t pair, sphere_i, sphere_j, second_sum;
    double dx, dy, dz, radius_i, radius_j, kn, normal_force;
  };
  Gathered gathered(std::size_t q) const {
    return {pair[q], sphere_i[q], sphere_j[q], second_sum[q], dx[q],          dy[q],
            dz[q],   radius_i[q], radius_j[q], kn[q],         normal_force[q]};
  }
  void set_gathered(std::size_t q, const Gathered& g) {
    pair[q] = g.pair, sphere_i[q] = g.sphere_i, sphere_j[q] = g.sphere_j;
    second_sum[q] = g.second_sum;
    dx[q] = g.dx, dy[q] = g.dy, dz[q] = g.dz, radius_i[q] = g.radius_i, radius_j[q] = g.radius_j;
    kn[q] = g.kn, normal_force[q] = g.normal_force;
  }

  // Results per pair.
  // New shear force on j: zero for pairs that just separated, the history for other
  // non-touching pairs (already empty).
  alignas(64) double shear_x[kLanes], shear_y[kLanes], shear_z[kLanes];
  alignas(64) double nx[kLanes], ny[kLanes], nz[kLanes]; // unit normal i → j
  alignas(64) double distance[kLanes];                   // m
  // Between the loops of evaluate: sliding velocity of j's contact point relative to i's, in
  // the contact plane (m/s), and the pair's mean spin about the normal (rad/s).
  alignas(64) double slide_x[kLanes], slide_y[kLanes], slide_z[kLanes];
  alignas(64) double spin[kLanes];
  alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes]; // contact force on j, N
  // The torques of the shear force are arm · (−(n × Ft)) on each sphere, the arm from its
  // centre to the contact point in the middle of the overlap (m); −(n × Ft) in N, the sums
  // multiply it by each arm (the same product per component as forming both torques here).
  alignas(64) double arm_i[kLanes], arm_j[kLanes];
  alignas(64) double torque_per_arm_x[kLanes], torque_per_arm_y[kLanes], torque_per_arm_z[kLanes];
  alignas(64) double slip[kLanes];           // J, this step
  alignas(64) double force_norm[kLanes];     // wet: |contact force| of a touching lane, N
  alignas(64) double meniscus_force[kLanes]; // wet: attractive magnitude, N
  // The force on j and the torque per arm as padded rows (x y z 0), for the sums.
  alignas(64) double force_row[kLanes][4];
  alignas(64) double torque_per_arm_row[kLanes][4];

  /// Contact kinematics and the elastic-Coulomb law (eqs. Kn, Kt, E) on lanes [0, count).
  /// Reads the gathered columns; writes the results and normal_force.
  ///
  /// Five loops, cut after each square root and quotient that the next statements wait
  /// for: one loop holding the whole law was about 300 instructions per four lanes, more
  /// than the processor's reorder window, so the latencies of its square roots and
  /// quotients in a row added up, chunk after chunk. The cut loops pass values through
  /// columns (normal, distance, sliding velocity, trial and final shear) and recompute the
  /// few cheap ones (overlap, arms, touch test) with the same operations, so the bits do not
  /// change.
  void evaluate(std::size_t count, double stiffness_ratio, double friction_coefficient, double dt) {
    // Normal and distance.
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      const double dist2 = (dx[q] * dx[q] + dy[q] * dy[q]) + dz[q] * dz[q];
      const double dist = std::sqrt(dist2);
      // One quotient for the three components: the square-root and division unit is what
      // these loops wait for (four square roots and six quotients per lane before).
      const double inverse = 1.0 / dist;
      nx[q] = dx[q] * inverse;
      ny[q] = dy[q] * inverse;
      nz[q] = dz[q] * inverse;
      distance[q] = dist;
    }
    // Relative motion of the contact points: sliding velocity and spin about the normal.
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      const double ux = nx[q], uy = ny[q], uz = nz[q];
      const double un = distance[q] - (radius_i[q] + radius_j[q]);
      // Contact point in the middle of the overlap.
      const double ai = radius_i[q] + 0.5 * un, aj = radius_j[q] + 0.5 * un;
      // Velocities of the two contact points: v + arm·(ω × n) on i, v − arm·(ω × n) on j.
      const double vcix = vix[q] + ai * (wiy[q] * uz - wiz[q] * uy);
      const double vciy = viy[q] + ai * (wiz[q] * ux - wix[q] * uz);
      const double vciz = viz[q] + ai * (wix[q] * uy - wiy[q] * ux);
      const double vcjx = vjx[q] - aj * (wjy[q] * uz - wjz[q] * uy);
      const double vcjy = vjy[q] - aj * (wjz[q] * ux - wjx[q] * uz);
      const double vcjz = vjz[q] - aj * (wjx[q] * uy - wjy[q] * ux);
      const double rx = vcjx - vcix, ry = vcjy - vciy, rz = vcjz - vciz;
      const double rn = (rx * ux + ry * uy) + rz * uz;
      slide_x[q] = rx - rn * ux;
      slide_y[q] = ry - rn * uy;
      slide_z[q] = rz - rn * uz;
      spin[q] = 0.5 * (((wix[q] + wjx[q]) * ux + (wiy[q] + wjy[q]) * uy) + (wiz[q] + wjz[q]) * uz);
    }
    // The shear force carried into the contact plane plus its elastic increment (trial
    // shear, in the shear columns).
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      double sx = tx[q], sy = ty[q], sz = tz[q];
      physics::carry_shear_lane(nx[q], ny[q], nz[q], slide_x[q], slide_y[q], slide_z[q], spin[q],
                                stiffness_ratio * kn[q], dt, sx, sy, sz);
      shear_x[q] = sx;
      shear_y[q] = sy;
      shear_z[q] = sz;
    }
    // Coulomb limit; a lane that does not touch keeps no elastic force and forgets its shear
    // if it just separated.
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      const double dist2 = (dx[q] * dx[q] + dy[q] * dy[q]) + dz[q] * dz[q];
      const double reach = radius_i[q] + radius_j[q];
      // Un = 0 counts as contact (U_creation = 0).
      const bool touch = !(dist2 > reach * reach);
      const double fn = -kn[q] * (distance[q] - reach); // eq. Kn, repulsive magnitude
      double sx = shear_x[q], sy = shear_y[q], sz = shear_z[q], dissipation;
      physics::coulomb_limit_lane(fn, stiffness_ratio * kn[q], friction_coefficient, sx, sy, sz,
                                  dissipation);
      // Apart: the history, forgotten if the pair just separated, selected into a value
      // first: as one nested select per store, GCC made the stores masked stores
      // (vmaskmovpd, slow on Zen 3) of each branch's lanes. (The history is still read with
      // masked loads.)
      const bool separated = normal_force[q] != 0.0;
      const double apart_x = separated ? 0.0 : tx[q], apart_y = separated ? 0.0 : ty[q];
      const double apart_z = separated ? 0.0 : tz[q];
      shear_x[q] = touch ? sx : apart_x;
      shear_y[q] = touch ? sy : apart_y;
      shear_z[q] = touch ? sz : apart_z;
      normal_force[q] = touch ? std::max(fn, std::numeric_limits<double>::min()) : 0.0;
      slip[q] = touch ? dissipation : 0.0;
    }
    // Contact force and the torques of its shear part (used on touching lanes only).
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      const double ux = nx[q], uy = ny[q], uz = nz[q];
      const double reach = radius_i[q] + radius_j[q];
      const double un = distance[q] - reach;
      const double ai = radius_i[q] + 0.5 * un, aj = radius_j[q] + 0.5 * un;
      const double fn = -kn[q] * un;
      const double sx = shear_x[q], sy = shear_y[q], sz = shear_z[q];
      const double gx = fn * ux + sx, gy = fn * uy + sy, gz = fn * uz + sz;
      fx[q] = gx;
      fy[q] = gy;
      fz[q] = gz;
      arm_i[q] = ai;
      arm_j[q] = aj;
      torque_per_arm_x[q] = -(uy * sz - uz * sy);
      torque_per_arm_y[q] = -(uz * sx - ux * sz);
      torque_per_arm_z[q] = -(ux * sy - uy * sx);
    }
  }

  /// Wet lanes: the meniscus force (set by the caller) added to the contact force
  /// of a touching lane along the normal (eq. CapillaryForce: the bridge at Un = 0 while in
  /// contact); on a lane that does not touch, the whole force: attractive, along the centre
  /// line (j pulled towards i), no torque. Also |F| of the touching lanes, for the
  /// unbalanced-force ratio (a dry step's follows from the pairs' stored forces instead,
  /// ContactStore::contact_force_sum).
  void add_capillary(std::size_t count) {
#pragma omp simd
    for (std::size_t q = 0; q < count; ++q) {
      const double f = meniscus_force[q];
      const bool touch = normal_force[q] > 0.0;
      const double gx = touch ? fx[q] - f * nx[q] : -f * nx[q];
      const double gy = touch ? fy[q] - f * ny[q] : -f * ny[q];
      const double gz = touch ? fz[q] - f * nz[q] : -f * nz[q];
      fx[q] = gx, fy[q] = gy, fz[q] = gz;
      force_norm[q] = std::sqrt((gx * gx + gy * gy) + gz * gz);
      // No torque apart (the arms are positive there: arm · 0 = +0, as a 0 torque was).
      torque_per_arm_x[q] = touch ? torque_per_arm_x[q] : 0.0;
      torque_per_arm_y[q] = touch ? torque_per_arm_y[q] : 0.0;
      torque_per_arm_z[q] = touch ? torque_per_arm_z[q] : 0.0;
    }
  }

  /// force_row and torque_per_arm_row of lanes [0, count), four at a time: the lanes
  /// up to the next multiple of four are formed too (the step evaluates them as repeats of
  /// its last lane, and does not add them).
  void form_rows(std::size_t count) {
    for (std::size_t q = 0; q < count; q += 4) {
      lanes::columns_to_rows(fx + q, fy + q, fz + q, force_row + q);
      lanes::columns_to_rows(torque_per_arm_x + q, torque_per_arm_y + q, torque_per_arm_z + q,
                             torque_per_arm_row + q);
    }
  }
};
// The cache budget the lane count is chosen for (see kLanes).
static_assert(sizeof(PairLanes) <= 13.5 * 1024);

} // namespace pendular
