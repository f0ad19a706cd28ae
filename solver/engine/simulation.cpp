#include "engine/simulation.hpp"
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
  if (grid.needs_rebuild(particles)) {
    std::vector<std::uint32_t> f, s;
    grid.build(particles, f, s);
    contacts.replace_pairs(std::move(f), std::move(s), particles.size());
  }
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
// block). Reads: positions, velocities, angular velocities, radii, masses, pair list, shear
// history. Writes: normal force and shear history of the block's pairs; force and torque of
// the block's particles: gravity, then every pair of the block in pair order, added to both
// spheres when the second one lies in the block too, else written to the pair's cross line
// (added in sum_walls_and_integrate); per-block slip dissipation and Σ|F| over touching
// pairs, combined in block order.
template <bool Wet> void Simulation::compute_pair_forces() {
  const double alpha = contact_law.stiffness_ratio;
  const double mu = contact_law.friction_coefficient();
  const double dt = timestep;
  const Vec3* x = particles.position.data();
  const Vec3* v = particles.velocity.data();
  const Vec3* w = particles.angular_velocity.data();
  const double* rad = particles.radius.data();
  const double* mass = particles.mass.data();
  const Vec3 gravity = engine.gravity;
  Vec3* force = particles.force.data();
  Vec3* torque = particles.torque.data();
  ContactStore& c = contacts;
  const bridge::CapillaryTable* table = capillary.get();
  const bool stretched = form_stretched_menisci_;
  const std::size_t n = particles.size();
  const std::size_t blocks = (n + parallel::kBlock - 1) / parallel::kBlock;
  std::vector<double> slip(blocks, 0.0), force_sum(blocks, 0.0);
  parallel::for_each_block(n, [&](std::size_t b, std::size_t p_begin, std::size_t p_end) {
    for (std::size_t p = p_begin; p < p_end; ++p) {
      force[p] = mass[p] * gravity;
      torque[p].setZero();
    }
    // Pairs are sorted by `first`: the first sphere's sums stay in registers (fi, ti)
    // while its pairs run, in the same order as in memory.
    std::uint32_t current = ~std::uint32_t(0);
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    auto flush = [&] {
      if (current != ~std::uint32_t(0)) {
        force[current] = fi;
        torque[current] = ti;
      }
    };
    // The pair's force on both spheres, or on `first` and into the cross line.
    auto add = [&](std::uint32_t, std::uint32_t j, const ContactStore::PairResult& r,
                   ContactStore::PairResult* cross) {
      fi -= r.force_on_second;
      ti += r.arm_first * r.torque_per_arm;
      if (cross) {
        *cross = r;
      } else {
        force[j] += r.force_on_second;
        torque[j] += r.arm_second * r.torque_per_arm;
      }
    };
    double block_slip = 0.0, block_force = 0.0;
    std::size_t slot = c.block_cross_offset[b]; // cross lines are in pair order
    const std::size_t begin = c.block_pair_offset[b], end = c.block_pair_offset[b + 1];
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t i = c.first[k], j = c.second[k];
      if (i != current) {
        flush();
        current = i;
        fi = force[i];
        ti = torque[i];
      }
      ContactStore::PairResult* cross = j < p_end ? nullptr : &c.cross_result[slot++];
      const Vec3 d = x[j] - x[i];
      const double dist2 = d.squaredNorm();
      const double reach = rad[i] + rad[j];
      if (dist2 > reach * reach) { // not touching (Un = 0 counts as contact: U_creation = 0): no
                                   // elastic force, and the shear is forgotten
        if (c.normal_force[k] != 0.0) {
          c.normal_force[k] = 0.0;
          c.friction[k].shear_force.setZero();
        }
        if constexpr (Wet) { // a stretched meniscus may hold the pair
          if (c.meniscus[k] || stretched) {
            const double dist = std::sqrt(dist2);
            const double fcap =
                physics::meniscus_force(*table, rad[i], rad[j], dist - reach, stretched,
                                        c.meniscus[k], c.meniscus_profile[k]);
            if (fcap > 0.0) { // attractive: j pulled towards i; arms non-zero: a force
              add(i, j, {-(fcap / dist) * d, Vec3::Zero(), rad[i], rad[j]}, cross);
              continue;
            }
          }
        }
        if (cross) cross->arm_first = 0.0; // no force on this pair
        continue;
      }
      const double dist = std::sqrt(dist2);
      physics::PairGeometry g;
      g.normal = d / dist;
      g.separation = dist - reach;
      g.radius_i = rad[i];
      g.radius_j = rad[j];
      // Contact point in the middle of the overlap.
      const double arm_i = rad[i] + 0.5 * g.separation, arm_j = rad[j] + 0.5 * g.separation;
      const Vec3 vi = v[i] + arm_i * w[i].cross(g.normal);
      const Vec3 vj = v[j] - arm_j * w[j].cross(g.normal);
      const Vec3 vrel = vj - vi;
      g.relative_velocity_tangential = vrel - vrel.dot(g.normal) * g.normal;
      g.spin_about_normal = 0.5 * (w[i] + w[j]).dot(g.normal);
      const physics::ContactForce f =
          physics::elastic_coulomb_force_kn(g, c.normal_stiffness[k], alpha, mu, dt, c.friction[k]);
      ContactStore::PairResult out;
      out.force_on_second = f.force_on_j;
      if constexpr (Wet) // in contact the meniscus pulls with its Un = 0 force (eq. CapillaryForce)
        out.force_on_second -=
            physics::meniscus_force(*table, rad[i], rad[j], g.separation, stretched, c.meniscus[k],
                                    c.meniscus_profile[k]) *
            g.normal;
      out.torque_per_arm = -g.normal.cross(c.friction[k].shear_force);
      out.arm_first = arm_i;
      out.arm_second = arm_j;
      // A touching pair always reports a positive normal force, even at zero overlap.
      c.normal_force[k] = std::max(f.normal_force, std::numeric_limits<double>::min());
      block_slip += f.slip_dissipation;
      block_force += out.force_on_second.norm();
      add(i, j, out, cross);
    }
    flush();
    slip[b] = block_slip;
    force_sum[b] = block_force;
  });
  c.contact_force_sum = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    energy.slip_dissipation += slip[b];
    c.contact_force_sum += force_sum[b];
  }
}

namespace {
struct WallPartial {
  std::array<double, 3> lower_force{}, upper_force{}, lower_stiffness{}, upper_stiffness{};
  std::array<int, 3> lower_contacts{}, upper_contacts{};
};
// Cundall's non-viscous local damping: each force component is reduced by λ·|F| against
// the direction of motion, F_d = F·(1 − λ·sgn(F·v)), v estimated at t (mid-step + a·dt/2).
inline double damp(double f, double v, double lambda) {
  return f * (1.0 - lambda * ((f * v > 0.0) - (f * v < 0.0)));
}
struct StepPartial {
  double damping_work = 0.0;
  double gravity_work = 0.0;
  std::size_t first_bad = ~std::size_t(0);
};
} // namespace

// Per particle block: the cross-block pairs (on their second sphere, in pair order), the
// wall contacts, then the leapfrog step:
//   v(t+dt/2) = v(t−dt/2) + dt·F_d/m, x(t+dt) = x(t) + dt·v(t+dt/2); same for spin.
// Reads: per-pair result lines of cross pairs, cross lists, radii, mass, inertia, force and
// torque of the pair loop. Writes: force, torque, velocity, angular velocity, position;
// per-block wall and energy partials, combined serially in block order.
void Simulation::sum_walls_and_integrate() {
  const std::size_t n = particles.size();
  const std::size_t blocks = (n + parallel::kBlock - 1) / parallel::kBlock;
  const double young = contact_law.young_modulus;
  const double dt = timestep, lambda = engine.damping;
  const bool gravity = !engine.gravity.isZero(0.0); // chosen once, outside the loop
  std::vector<WallPartial> wall_partial(blocks);
  std::vector<StepPartial> step_partial(blocks);
  const ContactStore& c = contacts;
  Particles& P = particles;
  parallel::for_each_block(n, [&](std::size_t b, std::size_t begin, std::size_t end) {
    WallPartial& wp = wall_partial[b];
    StepPartial& sp = step_partial[b];
    for (std::size_t p = begin; p < end; ++p) {
      Vec3 f = P.force[p], t = P.torque[p];
      for (std::uint32_t e = c.cross_offset[p]; e < c.cross_offset[p + 1]; ++e) {
        const ContactStore::PairResult& r = c.cross_result[c.cross_slot[e]];
        if (r.arm_first == 0.0) continue; // no force on this pair
        f += r.force_on_second;
        t += r.arm_second * r.torque_per_arm;
      }
      const Vec3& xp = P.position[p];
      const double rp = P.radius[p];
      for (int a = 0; a < 3; ++a) {
        // Wall = infinite-radius limit of the normal law; frictionless, so no torque.
        const double un_lo = (xp[a] - walls.lower[a]) - rp;
        if (un_lo < 0.0) {
          const double kw = physics::wall_normal_stiffness(young, rp);
          f[a] += -kw * un_lo;
          wp.lower_force[a] += -kw * un_lo;
          wp.lower_stiffness[a] += kw;
          ++wp.lower_contacts[a];
        }
        const double un_hi = (walls.upper[a] - xp[a]) - rp;
        if (un_hi < 0.0) {
          const double kw = physics::wall_normal_stiffness(young, rp);
          f[a] -= -kw * un_hi;
          wp.upper_force[a] += -kw * un_hi;
          wp.upper_stiffness[a] += kw;
          ++wp.upper_contacts[a];
        }
      }
      P.force[p] = f;
      P.torque[p] = t;

      // Integration.
      const double dt_m = dt / P.mass[p], dt_i = dt / P.inertia[p];
      Vec3& v = P.velocity[p];
      Vec3& w = P.angular_velocity[p];
      Vec3 fd, td;
      for (int a = 0; a < 3; ++a) {
        fd[a] = damp(f[a], v[a] + 0.5 * dt_m * f[a], lambda);
        td[a] = damp(t[a], w[a] + 0.5 * dt_i * t[a], lambda);
      }
      const Vec3 v_new = v + dt_m * fd;
      const Vec3 w_new = w + dt_i * td;
      sp.damping_work +=
          0.5 * dt * ((f - fd).dot(v + v_new) + (t - td).dot(w + w_new)); // at mid-step velocity
      if (gravity) sp.gravity_work += P.mass[p] * engine.gravity.dot(v_new) * dt;
      v = v_new;
      w = w_new;
      Vec3& x = P.position[p];
      x += dt * v_new;
      // NaN and Inf propagate through the sum: one test per sphere.
      if (!std::isfinite(x.sum() + v_new.sum() + w_new.sum()) && sp.first_bad == ~std::size_t(0))
        sp.first_bad = p;
    }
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
  const double contact_sum = contacts.contact_force_sum; // of the last force evaluation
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
