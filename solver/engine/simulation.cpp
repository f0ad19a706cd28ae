#include "engine/simulation.hpp"
#include "engine/lane_transpose.hpp"
#include "engine/pair_gather.hpp"
#include "engine/pair_lanes.hpp"
#include "engine/parallel.hpp"
#include "engine/timestep.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace pendular {

void Simulation::prepare() {
  contact_law.validate();
  double r_min = particles.size() ? particles.radius[0] : 0.0;
  for (double r : particles.radius) r_min = std::min(r_min, r);
  grid.set_skin(engine.skin_ratio * r_min);
  timestep = engine.timestep_safety * critical_timestep(particles, contact_law.young_modulus);
}

void Simulation::step() {
  contacts.refresh(grid, particles, /*candidates=*/!capillary); // a wet step uses the whole list
  if (contacts.normal_stiffness.size() != contacts.size() ||
      contacts.stiffness_young != contact_law.young_modulus) { // per-pair constants (eq. E)
    const double young = contact_law.young_modulus;
    ContactStore& c = contacts;
    const double* rad = particles.radius.data();
    c.normal_stiffness.resize(c.size());
    parallel::for_each_index(c.size(), [&](std::size_t k) {
      c.normal_stiffness[k] = physics::normal_stiffness(young, rad[c.first[k]], rad[c.second[k]]);
    });
    c.stiffness_young = young;
  }
  if (contacts.cross_row_base != particles.size()) // the grid rebuilds for a new sphere count
    throw std::logic_error("pair list built for " + std::to_string(contacts.cross_row_base) +
                           " spheres, stepping " + std::to_string(particles.size()));
  force_rows_.resize(contacts.sum_rows());
  torque_rows_.resize(contacts.sum_rows());
  if (capillary) { // physics chosen once per step, outside the pair loop
    if (contacts.meniscus_profile.size() != contacts.size()) contacts.reset_meniscus_profiles();
    compute_pair_forces<true>();
  } else {
    compute_pair_forces<false>();
  }
  form_stretched_menisci_ = false;
  sum_walls_and_integrate();
  for (int a = 0; a < 3; ++a) {
    walls.lower[a] += walls.lower_velocity[a] * timestep;
    walls.upper[a] += walls.upper_velocity[a] * timestep;
  }
  ++step_count;
  time += timestep;
}

// Hot kernel, over fixed blocks of particles (the pairs whose first sphere lies in the
// block), in chunks of PairLanes::kLanes pairs: gather, evaluate on SIMD lanes, then add in
// pair order. Reads: positions, velocities, angular velocities, radii, masses, pair list,
// Kn, shear history. Writes: normal force and shear history of the block's pairs; the
// block's rows of the sums (force_rows_, torque_rows_): gravity, then every pair of the
// block in pair order, added to both spheres when the second one lies in the block too,
// else to the pair's cross row (added to its sphere in sum_walls_and_integrate); per-block
// slip dissipation and (wet) Σ|F| over touching pairs, combined in block order.
template <bool Wet> void Simulation::compute_pair_forces() {
  // The shear histories are moved as rows of the friction array (4 doubles per pair).
  static_assert(sizeof(physics::FrictionHistory) == sizeof(PaddedVec3));
  const double alpha = contact_law.stiffness_ratio;
  const double mu = contact_law.friction_coefficient();
  const double dt = timestep;
  const Vec3 gravity = engine.gravity;
  ContactStore& c = contacts;
  const bridge::CapillaryTable* table = capillary.get();
  const bool stretched = form_stretched_menisci_;
  const std::size_t n = particles.size();
  const std::size_t blocks = (n + parallel::kBlock - 1) / parallel::kBlock;
  std::vector<double> slip(blocks, 0.0), force_sum(blocks, 0.0);
  parallel::for_each_block(n, [&](std::size_t b, std::size_t p_begin, std::size_t p_end) {
    // Every array through a pointer local to the thread: Eigen's vector stores may alias
    // anything, so a pointer read through the closure or a std::vector would be reloaded
    // after each of them.
    const PaddedVec3* const x = particles.position.data();
    const PaddedVec3* const v = particles.velocity.data();
    const PaddedVec3* const w = particles.angular_velocity.data();
    const double* const rad = particles.radius.data();
    const double* const mass = particles.mass.data();
    PaddedVec3* const force = force_rows_.data();
    PaddedVec3* const torque = torque_rows_.data();
    const std::uint32_t* const first = c.first.data();
    const std::uint32_t* const second = c.second.data();
    physics::FrictionHistory* const friction = c.friction.data();
    double* const normal_force = c.normal_force.data();
    const double* const normal_stiffness = c.normal_stiffness.data();
    std::uint8_t* const meniscus = c.meniscus.data();
    bridge::MeniscusProfile* const meniscus_profile = c.meniscus_profile.data();
    // As rows (Eigen's fixed-size products were scalar moves, a double at a time).
    const lanes::Row gravity_row = {gravity.x(), gravity.y(), gravity.z(), 0.0};
    for (std::size_t p = p_begin; p < p_end; ++p) {
      lanes::store_row(force[p].data(), mass[p] * gravity_row);
      lanes::store_row(torque[p].data(), lanes::Row{});
    }
    // Every cross row starts the step as "no force" (−0.0, which adds as nothing); the
    // pair adds its result to it if it carries one.
    const lanes::Row no_force = {-0.0, -0.0, -0.0, -0.0};
    const std::size_t cross_rows = c.cross_row_base;
    for (std::size_t e = cross_rows + c.block_cross_offset[b];
         e < cross_rows + c.block_cross_offset[b + 1]; ++e) {
      lanes::store_row(force[e].data(), no_force);
      lanes::store_row(torque[e].data(), no_force);
    }
    PairLanes L; // on the thread's stack, 13.5 KB
    double block_slip = 0.0, block_force = 0.0;
    // A dry step looks at its contact candidates only (the pairs that can touch before the
    // next selection, ContactStore::select_candidates); a wet one at every pair of the list.
    const GatherInputs gather_inputs{.position = x,
                                     .radius = rad,
                                     .first = first,
                                     .second = second,
                                     .normal_force = normal_force,
                                     .normal_stiffness = normal_stiffness,
                                     .second_sum = c.second_sum.data(),
                                     .candidate = c.candidate.data(),
                                     .candidate_first = c.candidate_first.data(),
                                     .candidate_second = c.candidate_second.data(),
                                     .candidate_second_sum = c.candidate_second_sum.data(),
                                     .meniscus = meniscus,
                                     .stretched = stretched};
    std::size_t at = Wet ? c.block_pair_offset[b] : c.block_candidate_offset[b];
    const std::size_t end = Wet ? c.block_pair_offset[b + 1] : c.block_candidate_offset[b + 1];
    std::size_t carried = 0; // kept lanes gathered for the next chunk, at its front
    while (at < end) {
      // The next pairs that carry a force or must forget one (engine/pair_gather.hpp). A
      // chunk takes whole fours of them and carries the rest (at most three) into the next,
      // except the block's last chunk, which takes all.
      const std::size_t gathered = gather_kept_pairs<Wet>(L, carried, gather_inputs, at, end);
      const std::size_t count = at < end ? gathered / 4 * 4 : gathered;
      carried = gathered - count;
      if (count == 0) continue;
      // Lanes past `count`, up to the next multiple of four, repeat the last kept lane: the
      // four-lane moves and the evaluation read and compute them (their results are never
      // used), and the pair they name is of this block, which no other thread writes.
      // (With lanes carried, count is a multiple of four: nothing below reads or writes
      // lanes from count on.)
      const std::size_t lanes_used = (count + 3) / 4 * 4;
      for (std::size_t q = count; q < lanes_used; ++q) L.set_gathered(q, L.gathered(count - 1));
      // The lanes' motion and history into columns, four lanes at a time.
      for (std::size_t q = 0; q < lanes_used; q += 4) {
        // Where the rows start, in doubles: the spheres', the pair's.
        std::size_t offset_i[4], offset_j[4], offset_pair[4];
        for (int l = 0; l < 4; ++l) {
          offset_i[l] = 4 * std::size_t(L.sphere_i[q + l]);
          offset_j[l] = 4 * std::size_t(L.sphere_j[q + l]);
          offset_pair[l] = 4 * std::size_t(L.pair[q + l]);
        }
        lanes::rows_to_columns(v->data(), offset_i, L.vix + q, L.viy + q, L.viz + q);
        lanes::rows_to_columns(v->data(), offset_j, L.vjx + q, L.vjy + q, L.vjz + q);
        lanes::rows_to_columns(w->data(), offset_i, L.wix + q, L.wiy + q, L.wiz + q);
        lanes::rows_to_columns(w->data(), offset_j, L.wjx + q, L.wjy + q, L.wjz + q);
        lanes::rows_to_columns(friction->shear_force.data(), offset_pair, L.tx + q, L.ty + q,
                               L.tz + q);
      }
      L.evaluate(lanes_used, alpha, mu, dt);
      if constexpr (Wet) {
        // A wet lane always asks its meniscus (it was kept because it touches, holds a
        // meniscus, may form a stretched one, or just separated): the force at Un = 0 while
        // in contact (eq. CapillaryForce), 0 once the bridge is gone or if none formed.
        for (std::size_t q = 0; q < count; ++q) {
          const std::size_t p = L.pair[q];
          const double ri = L.radius_i[q], rj = L.radius_j[q];
          L.meniscus_force[q] =
              physics::meniscus_force(*table, ri, rj, L.distance[q] - (ri + rj), stretched,
                                      meniscus[p], meniscus_profile[p]);
        }
        L.add_capillary(count);
      }
      L.form_rows(count);
      // The new shear forces, four lanes at a time up to the last full four (lanes past
      // `count` must not write), then one by one.
      std::size_t q_written = 0;
      for (; q_written + 4 <= count; q_written += 4) {
        const std::uint32_t* const p = L.pair + q_written;
        const std::size_t offset_pair[4] = {4 * std::size_t(p[0]), 4 * std::size_t(p[1]),
                                            4 * std::size_t(p[2]), 4 * std::size_t(p[3])};
        lanes::columns_to_rows(L.shear_x + q_written, L.shear_y + q_written, L.shear_z + q_written,
                               friction->shear_force.data(), offset_pair);
      }
      for (std::size_t q = q_written; q < count; ++q)
        friction[L.pair[q]].shear_force = Vec3(L.shear_x[q], L.shear_y[q], L.shear_z[q]);
      // Add in pair order. Pairs are sorted by `first`, so the first sphere's sums receive
      // its pairs in memory order, after every pair that has it as second sphere.
      for (std::size_t q = 0; q < count; ++q) {
        const std::size_t p = L.pair[q];
        const std::uint32_t i = L.sphere_i[q];
        normal_force[p] = L.normal_force[q];
        const bool touching = L.normal_force[q] > 0.0;
        // A pair that just separated carries no force; a wet one may still hold a meniscus.
        if (!(touching || (Wet && L.meniscus_force[q] > 0.0))) continue;
        if (touching) {
          block_slip += L.slip[q];
          if constexpr (Wet) block_force += L.force_norm[q];
        }
        lanes::subtract_row(force[i].data(), L.force_row[q]);
        lanes::add_scaled_row(torque[i].data(), L.arm_i[q], L.torque_per_arm_row[q]);
        // The second sphere's row or the pair's cross row.
        const std::uint32_t j_row = L.second_sum[q];
        lanes::add_row(force[j_row].data(), L.force_row[q]);
        lanes::add_scaled_row(torque[j_row].data(), L.arm_j[q], L.torque_per_arm_row[q]);
      }
      for (std::size_t r = 0; r < carried; ++r) L.set_gathered(r, L.gathered(count + r));
    }
    slip[b] = block_slip;
    force_sum[b] = block_force;
  });
  double wet_force_sum = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    energy.slip_dissipation += slip[b];
    wet_force_sum += force_sum[b];
  }
  c.formed_contact_force_sum = Wet ? std::optional<double>(wet_force_sum) : std::nullopt;
}

namespace {
struct WallPartial {
  std::array<double, 3> lower_force{}, upper_force{}, lower_stiffness{}, upper_stiffness{};
  std::array<int, 3> lower_contacts{}, upper_contacts{};
};
// Cundall's non-viscous local damping: each force component is reduced by λ·|F| against
// the direction of motion, F_d = F·(1 − λ·sgn(F·v)), v estimated at t (mid-step + a·dt/2).
// On the components of padded rows (a 0 component stays 0). The factor 1 − λ·sgn is one of
// three constants, chosen per component: 1 − λ·1 and 1 − λ·(−1) round to the same doubles
// as 1 − λ and 1 + λ, and 1 − λ·0 is 1.
struct LocalDamping {
  // The factor when the force component drives the motion (F·v > 0: 1 − λ), opposes it
  // (1 + λ), or neither (1), in every component.
  lanes::Row driving, opposing, neither;
  explicit LocalDamping(double lambda)
      : driving{1.0 - lambda, 1.0 - lambda, 1.0 - lambda, 1.0 - lambda},
        opposing{1.0 + lambda, 1.0 + lambda, 1.0 + lambda, 1.0 + lambda}, neither{1.0, 1.0, 1.0,
                                                                                  1.0} {}
  lanes::Row operator()(lanes::Row f, lanes::Row v) const {
    const lanes::Row fv = f * v, zero = {};
    return f * (fv > zero ? driving : (fv < zero ? opposing : neither)); // NaN: neither
  }
};
struct StepPartial {
  double damping_work = 0.0;
  double gravity_work = 0.0;
  std::size_t first_bad = ~std::size_t(0);
};
} // namespace

// Per particle block: the cross-block pairs (on their second sphere, in pair order), the
// wall contacts, then the leapfrog step:
//   v(t+dt/2) = v(t−dt/2) + dt·F_d/m, x(t+dt) = x(t) + dt·v(t+dt/2); same for spin.
// Reads: the sums' rows of the pair loop (the spheres' and the cross pairs'), cross lists,
// radii, mass, inertia. Writes: the spheres' rows (cross pairs and walls added), the
// resultant force and torque (particles.force, .torque), velocity, angular velocity,
// position; per-block wall and energy partials, combined serially in block order.
void Simulation::sum_walls_and_integrate() {
  const std::size_t n = particles.size();
  const std::size_t blocks = (n + parallel::kBlock - 1) / parallel::kBlock;
  const double young_modulus = contact_law.young_modulus;
  const double step_dt = timestep, damping = engine.damping;
  const bool with_gravity = !engine.gravity.isZero(0.0); // chosen once, outside the loop
  std::vector<WallPartial> wall_partial(blocks);
  std::vector<StepPartial> step_partial(blocks);
  const Vec3 gravity_acceleration = engine.gravity;
  parallel::for_each_block(n, [&](std::size_t b, std::size_t begin, std::size_t end) {
    // Pointers, constants, walls and partials local to the thread (as in the pair loop):
    // Eigen's stores may alias anything, so values read through the closure would be
    // reloaded (dt and the gravity flag were, once per sphere).
    const double young = young_modulus, dt = step_dt, lambda = damping;
    const bool gravity = with_gravity;
    const Vec3 g = gravity_acceleration;
    PaddedVec3* const force = force_rows_.data();
    PaddedVec3* const torque = torque_rows_.data();
    PaddedVec3* const resultant = particles.force.data();
    PaddedVec3* const resultant_torque = particles.torque.data();
    PaddedVec3* const velocity = particles.velocity.data();
    PaddedVec3* const spin = particles.angular_velocity.data();
    PaddedVec3* const position = particles.position.data();
    const double* const radius = particles.radius.data();
    const double* const mass = particles.mass.data();
    const double* const inertia = particles.inertia.data();
    const std::uint32_t* const cross_offset = contacts.cross_offset.data();
    const std::uint32_t* const cross_row = contacts.cross_row.data();
    const std::uint32_t* const cross_owner = contacts.cross_owner.data();
    const std::array<double, 3> lower = walls.lower, upper = walls.upper;
    WallPartial wp;
    StepPartial sp;
    // One flat loop over the block's cross rows, sorted by sphere (no loop per sphere,
    // whose trip count of 0, 1, 2... would mispredict).
    for (std::uint32_t e = cross_offset[begin]; e < cross_offset[end]; ++e) {
      // −0.0 from a pair without force: adds nothing.
      lanes::add_row(force[cross_owner[e]].data(), force[cross_row[e]].data());
      lanes::add_row(torque[cross_owner[e]].data(), torque[cross_row[e]].data());
    }
    // Walls = infinite-radius limit of the normal law; frictionless, so no torque. A first
    // pass without jumps lists the spheres that touch a wall (a fifth of a dense sample, in runs
    // the branch predictor could not learn: six tests per sphere mispredicted); the second adds
    // their wall forces in sphere order, on plain doubles (a Vec3 indexed by axis lived on the
    // stack, and its stores and loads of different widths stalled).
    // The same loop forms dt/m and dt/I of the block's spheres: quotients four at a time
    // (the integration below, one sphere at a time, waited for two scalar ones per sphere).
    std::uint32_t at_wall[parallel::kBlock];
    alignas(64) std::uint8_t near_wall[parallel::kBlock];
    alignas(64) double dt_over_mass[parallel::kBlock], dt_over_inertia[parallel::kBlock];
    const double* const X0 = position[begin].data();
    const std::size_t m = end - begin;
#pragma omp simd
    for (std::size_t p = 0; p < m; ++p) {
      dt_over_mass[p] = dt / mass[begin + p];
      dt_over_inertia[p] = dt / inertia[begin + p];
      const double* const xp = X0 + 4 * p;
      const double rp = radius[begin + p];
      double closest = std::numeric_limits<double>::infinity(); // the overlaps tested below
      for (int a = 0; a < 3; ++a) {
        closest = std::min(closest, (xp[a] - lower[a]) - rp);
        closest = std::min(closest, (upper[a] - xp[a]) - rp);
      }
      near_wall[p] = closest < 0.0;
    }
    std::size_t touching_walls = 0;
    for (std::size_t p = 0; p < m; ++p) {
      at_wall[touching_walls] = std::uint32_t(begin + p);
      touching_walls += near_wall[p];
    }
    for (std::size_t w_at = 0; w_at < touching_walls; ++w_at) {
      const std::size_t p = at_wall[w_at];
      double* const f = force[p].data();
      const double* const xp = position[p].data();
      const double rp = radius[p];
      const double kw = physics::wall_normal_stiffness(young, rp);
      for (int a = 0; a < 3; ++a) {
        const double un_lo = (xp[a] - lower[a]) - rp;
        if (un_lo < 0.0) {
          f[a] += -kw * un_lo;
          wp.lower_force[a] += -kw * un_lo;
          wp.lower_stiffness[a] += kw;
          ++wp.lower_contacts[a];
        }
        const double un_hi = (upper[a] - xp[a]) - rp;
        if (un_hi < 0.0) {
          f[a] -= -kw * un_hi;
          wp.upper_force[a] += -kw * un_hi;
          wp.upper_stiffness[a] += kw;
          ++wp.upper_contacts[a];
        }
      }
    }

    // Integration, sphere by sphere on padded rows (every component at once, the padding
    // computing 0s from 0s), without jumps; the tallies in sphere order.
    // 0 while every new component is finite; NaN (0·Inf, 0·NaN) once one is not.
    lanes::Row nonfinite = {};
    // Damping work per component, summed over the block's spheres in order; the components
    // are added at the end of the block (a tally only: no trajectory reads it).
    lanes::Row damping_work = {};
    const LocalDamping damp(lambda);
    for (std::size_t p = begin; p < end; ++p) {
      using lanes::load_row, lanes::store_row;
      const double dt_m = dt_over_mass[p - begin], dt_i = dt_over_inertia[p - begin];
      const lanes::Row f = load_row(force[p].data()), t = load_row(torque[p].data());
      store_row(resultant[p].data(), f); // the step's sums are complete
      store_row(resultant_torque[p].data(), t);
      const lanes::Row v = load_row(velocity[p].data()), w = load_row(spin[p].data());
      const lanes::Row fd = damp(f, v + 0.5 * dt_m * f);
      const lanes::Row td = damp(t, w + 0.5 * dt_i * t);
      const lanes::Row v_new = v + dt_m * fd, w_new = w + dt_i * td;
      // Damping work at mid-step velocity.
      const lanes::Row work_f = (f - fd) * (v + v_new), work_t = (t - td) * (w + w_new);
      store_row(velocity[p].data(), v_new);
      store_row(spin[p].data(), w_new);
      const lanes::Row x_new = load_row(position[p].data()) + dt * v_new;
      store_row(position[p].data(), x_new);
      nonfinite += 0.0 * x_new + 0.0 * v_new + 0.0 * w_new;
      damping_work += work_f + work_t;
      if (gravity) sp.gravity_work += mass[p] * g.dot(velocity[p]) * dt;
    }
    sp.damping_work = 0.5 * dt * ((damping_work[0] + damping_work[1]) + damping_work[2]);
    if (!(nonfinite[0] == 0.0 && nonfinite[1] == 0.0 && nonfinite[2] == 0.0))
      // the first sphere of the block with a non-finite component
      for (std::size_t p = begin; p < end && sp.first_bad == ~std::size_t(0); ++p)
        if (!(position[p].allFinite() && velocity[p].allFinite() && spin[p].allFinite()))
          sp.first_bad = p;
    wall_partial[b] = wp;
    step_partial[b] = sp;
  });
  walls.lower_force = walls.upper_force = walls.lower_stiffness = walls.upper_stiffness = {};
  walls.lower_contacts = walls.upper_contacts = {};
  for (const WallPartial& wp : wall_partial)
    for (int a = 0; a < 3; ++a) {
      walls.lower_force[a] += wp.lower_force[a];
      walls.upper_force[a] += wp.upper_force[a];
      walls.lower_stiffness[a] += wp.lower_stiffness[a];
      walls.upper_stiffness[a] += wp.upper_stiffness[a];
      walls.lower_contacts[a] += wp.lower_contacts[a];
      walls.upper_contacts[a] += wp.upper_contacts[a];
    }
  energy.wall_work += walls.power() * timestep;
  std::size_t bad = ~std::size_t(0);
  for (const StepPartial& sp : step_partial) {
    energy.damping_dissipation += sp.damping_work;
    energy.gravity_work += sp.gravity_work;
    bad = std::min(bad, sp.first_bad);
  }
  if (bad != ~std::size_t(0)) {
    const Particles& P = particles;
    std::ostringstream msg;
    msg.precision(6);
    const char* what = !P.force[bad].allFinite()              ? "force"
                       : !P.torque[bad].allFinite()           ? "torque"
                       : !P.velocity[bad].allFinite()         ? "velocity"
                       : !P.angular_velocity[bad].allFinite() ? "angular_velocity"
                                                              : "position";
    msg << "non-finite " << what << " at step " << step_count + 1 << " on particle " << bad
        << " (position " << P.position[bad].transpose() << ", velocity "
        << P.velocity[bad].transpose() << ", force " << P.force[bad].transpose() << ")";
    throw NumericalFailure(msg.str());
  }
}

void Simulation::set_capillary(std::shared_ptr<const bridge::CapillaryTable> table,
                               const physics::CapillaryParams& params, bool stretched) {
  capillary = std::move(table);
  capillary_params = params;
  contacts.enable_menisci(); // also drops the lookup caches of the previous table
  // The Verlet list must hold every pair that can carry a meniscus.
  grid.set_reach(capillary->max_rupture_separation());
  form_stretched_menisci_ = stretched;
}

void Simulation::set_friction(double friction_deg) {
  contact_law.friction_deg = friction_deg;
  contact_law.validate();
  const double mu = contact_law.friction_coefficient();
  parallel::for_each_index(contacts.size(), [&](std::size_t k) {
    Vec3& ft = contacts.friction[k].shear_force;
    const double limit = mu * contacts.normal_force[k];
    const double len = ft.norm();
    if (len > limit) ft *= (len > 0.0 ? limit / len : 0.0);
  });
}

double Simulation::kinetic_energy() const {
  return parallel::sum(particles.size(), 0.0, [&](std::size_t p) {
    return 0.5 * particles.mass[p] * particles.velocity[p].squaredNorm() +
           0.5 * particles.inertia[p] * particles.angular_velocity[p].squaredNorm();
  });
}

double Simulation::elastic_energy() const {
  const double young = contact_law.young_modulus, alpha = contact_law.stiffness_ratio;
  const Particles& P = particles;
  double e = parallel::sum(contacts.size(), 0.0, [&](std::size_t k) {
    const double fn = contacts.normal_force[k];
    if (fn == 0.0) return 0.0;
    const double kn =
        physics::normal_stiffness(young, P.radius[contacts.first[k]], P.radius[contacts.second[k]]);
    const double ft2 = contacts.friction[k].shear_force.squaredNorm();
    return 0.5 * fn * fn / kn + (alpha > 0.0 ? 0.5 * ft2 / (alpha * kn) : 0.0);
  });
  e += parallel::sum(P.size(), 0.0, [&](std::size_t p) {
    double s = 0.0;
    const double kw = physics::wall_normal_stiffness(young, P.radius[p]);
    for (int a = 0; a < 3; ++a) {
      const double lo = std::min(0.0, P.position[p][a] - walls.lower[a] - P.radius[p]);
      const double hi = std::min(0.0, walls.upper[a] - P.position[p][a] - P.radius[p]);
      s += 0.5 * kw * (lo * lo + hi * hi);
    }
    return s;
  });
  return e;
}

double Simulation::unbalanced_force_ratio() const {
  const double contact_sum = contacts.contact_force_sum(); // of the last force evaluation
  const std::size_t touching = contacts.touching_count();
  if (touching == 0 || contact_sum == 0.0) return 1.0; // no contact network: not in equilibrium
  const double resultant_sum = parallel::sum(
      particles.size(), 0.0, [&](std::size_t p) { return particles.force[p].norm(); });
  return (resultant_sum / double(particles.size())) / (contact_sum / double(touching));
}

double Simulation::solid_volume() const {
  return parallel::sum(particles.size(), 0.0, [&](std::size_t p) {
    const double r = particles.radius[p];
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
  });
}

double Simulation::coordination_number() const {
  return particles.size() ? 2.0 * double(contacts.touching_count()) / double(particles.size())
                          : 0.0;
}

} // namespace pendular
