// Energy balance of an undamped dry run: with
// engine.damping = 0 and no gravity, the work the walls do on the particles equals
// what the sample stores and dissipates,
//   W_walls = ΔE_elastic + ΔE_kinetic + D_slip,
// up to the time discretisation. Two O(dt) effects make the tally inexact:
//   - leapfrog velocities live at half steps, so E_kinetic is evaluated dt/2 away from the
//     positions that give E_elastic;
//   - the wall power F·v is taken once per step with the force at the start of the step
//     (left-endpoint rule), and contact work of an increment is likewise one-sided.
// An energy leak in the contact law, the shear-force rotation or the wall law would not
// shrink with dt. So the test does not assert a tuned constant: it runs the same physical
// compression (same wall velocities, same duration) at safety 0.3, 0.1 and 0.03 and
// requires the residual to decrease from 0.3 to 0.1 and to shrink from 0.3 to 0.03 at least
// as fast as dt to the power 0.6 (first order: ×0.1, a leak: ×1; the bound is ×0.25). The
// tenfold span is needed: over 0.3 → 0.1 alone the frictional residual shrank by ×0.32 to
// ×0.51 over seeds 7–10 (chaotic trajectories scatter it), too close to a ×0.52 criterion.
// Plus a loose absolute bound stated below. The residual compared is the largest over the
// run (sampled every 10 steps, relative to the final wall work): the compression (walls
// moving, the sample in motion) and a hold of the same length (box fixed, the sample
// ringing, undamped). The balance at the end of each phase is printed for the record.
// Measured (seeds 7–10): max residual 0.9–1.2e-2 (frictionless) and 1.1–1.3e-3 (30°) at
// safety 0.3; ratio 0.03/0.3 of 0.09–0.16, i.e. first order.
// Not covered here: a loose, collisional (gas-like) frictional flow, where the residual
// was 3.7e-2 at 0.3, 2.0e-2 at 0.1 and 7.2e-3 at 0.03 (positive: more work in than
// accounted for); it converges, but only slowly at coarse dt. The slip tally
// ft_max·(|ft_trial| − ft_max)/Kt is smaller than the elastic energy the cut removes,
// ½(|ft_trial|² − ft_max²)/Kt, by ½(|ft_trial| − ft_max)²/Kt per slipping step, an O(dt)
// bias of one sign that is large where fn changes fast (short impacts).
// Sample: 300 spheres (radii 17.5–35 µm, seed 7) generated at solid fraction 0.35; each
// wall travels 9% of the side in 0.2 ms (strain rate ≈ 900/s, fast: the sample is
// dynamic), ending near solid fraction 0.62, a dense contact network.
#include "engine/simulation.hpp"
#include "loading/generation.hpp"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace pendular;

namespace {
struct Balance {
  double wall_work, elastic, kinetic, slip; // J, since the start (elastic, kinetic: now)
  double residual;                          // |W − (ΔE_el + ΔE_kin + D_slip)| / W
  std::size_t touching;
};

struct Run {
  Balance compressed, held;
  // max over the run (sampled every 10 steps) of |W − (ΔE_el + ΔE_kin + D_slip)|, relative
  // to the wall work at the end: a maximum over time, so that the comparison between two
  // time steps does not hinge on where a residual of changing sign happens to cross zero.
  double max_residual;
};

Run compress(double safety, double friction_deg) {
  Simulation sim;
  sim.engine.damping = 0.0;
  sim.engine.timestep_safety = safety;
  sim.contact_law.friction_deg = friction_deg;
  loading::generate_cloud(sim, {300, 7, 1.75e-5, 3.5e-5, 2600.0, 0.35});
  sim.prepare();
  const double e0 = sim.elastic_energy() + sim.kinetic_energy();
  const auto measure = [&] {
    Balance b{};
    b.wall_work = sim.energy.wall_work;
    b.elastic = sim.elastic_energy();
    b.kinetic = sim.kinetic_energy();
    b.slip = sim.energy.slip_dissipation;
    b.touching = sim.contacts.touching_count();
    b.residual = std::abs(b.wall_work - (b.elastic + b.kinetic + b.slip - e0)) / b.wall_work;
    return b;
  };
  const double side = sim.walls.upper[0] - sim.walls.lower[0];
  const double duration = 2.0e-4; // s, per phase
  const double v = 0.09 * side / duration;
  for (int a = 0; a < 3; ++a) {
    sim.walls.lower_velocity[a] = v;
    sim.walls.upper_velocity[a] = -v;
  }
  const auto steps = static_cast<std::int64_t>(std::llround(duration / sim.timestep));
  double max_abs = 0.0;
  const auto run = [&] {
    for (std::int64_t k = 1; k <= steps; ++k) {
      sim.step();
      if (k % 10 == 0)
        max_abs = std::max(
            max_abs, std::abs(sim.energy.wall_work - (sim.elastic_energy() + sim.kinetic_energy() +
                                                      sim.energy.slip_dissipation - e0)));
    }
  };
  run();
  Run r;
  r.compressed = measure();
  sim.walls.lower_velocity = sim.walls.upper_velocity = {};
  run();
  r.held = measure();
  r.max_residual = max_abs / r.held.wall_work;
  return r;
}

void check(double friction_deg) {
  const Run coarse = compress(0.3, friction_deg), fine = compress(0.1, friction_deg),
            finest = compress(0.03, friction_deg);
  for (const Run* r : {&coarse, &fine, &finest}) {
    // The test means something only if the walls did work into a contact network that
    // stores and moves energy (and, with friction, dissipates it).
    ASSERT_GT(r->held.wall_work, 0.0);
    EXPECT_GT(r->held.touching, 300u) << "no contact network formed";
    EXPECT_GT(r->held.elastic, 0.05 * r->held.wall_work);
    if (friction_deg > 0) {
      EXPECT_GT(r->held.slip, 0.01 * r->held.wall_work);
    } else {
      EXPECT_GT(r->compressed.kinetic, 0.01 * r->compressed.wall_work); // in motion
    }
  }
  for (const Balance* b : {&coarse.compressed, &coarse.held, &fine.compressed, &fine.held})
    std::printf("friction %g: W = %.4g J = elastic %.3f + kinetic %.3f + slip %.3f (of W), "
                "residual %.3e\n",
                friction_deg, b->wall_work, b->elastic / b->wall_work, b->kinetic / b->wall_work,
                b->slip / b->wall_work, b->residual);
  const double c = coarse.max_residual, f = fine.max_residual, ff = finest.max_residual;
  std::printf("friction %g: max residual over the run %.3e (safety 0.3), %.3e (0.1), %.3e (0.03); "
              "ratios %.3f (0.1/0.3), %.3f (0.03/0.3)\n",
              friction_deg, c, f, ff, f / c, ff / c);
  ::testing::Test::RecordProperty("max_residual_0.3", std::to_string(c));
  ::testing::Test::RecordProperty("max_residual_0.1", std::to_string(f));
  ::testing::Test::RecordProperty("max_residual_0.03", std::to_string(ff));
  // Convergence: an O(1) leak would leave the residual unchanged.
  EXPECT_LT(f, c);
  EXPECT_LT(ff, 0.25 * c); // (0.1)^0.6 ≈ 0.25; first order gives 0.1
  // Absolute: the half-step lag alone gives |ΔE|/E ≈ ω·dt/2 per oscillating contact
  // (tests/scenario/test_collision.cpp: drift < 0.6·safety) and only part of W is in
  // oscillation, so 0.1·safety bounds the residual loosely: 3% of W at 0.3, 1% at 0.1.
  EXPECT_LT(c, 0.1 * 0.3);
  EXPECT_LT(f, 0.1 * 0.1);
  EXPECT_LT(ff, 0.1 * 0.03);
}
} // namespace

TEST(EnergyBalance, UndampedFrictionalCompressionClosesToFirstOrderInDt) {
  check(30.0);
}

// Without friction: walls, normal springs and the integrator alone (no shear history, no
// slip), so a leak found here is not in the Coulomb law.
TEST(EnergyBalance, UndampedFrictionlessCompressionClosesToFirstOrderInDt) {
  check(0.0);
}
