// The engine's own step (Simulation::step, the SIMD pair lanes and the integration the runs
// use) against closed forms computed here from the scene's values, never from the code's
// helpers (physics::normal_stiffness, friction_coefficient(), critical_timestep): an error
// made in a helper and in the step at once must still fail here.
//
// Set-ups are kinematic: before every step the spheres are put back at their positions and
// given prescribed velocities, so each step sees the same geometry and the only history is
// the shear force the law accumulates (dUt = vt·dt per step). Gravity is off unless a test
// sets it; walls are far away unless a test presses a sphere into one.
//
// Tolerances: every expected value is a handful of floating-point operations on doubles
// away from the engine's (one square root, one quotient for the normal, sums of at most 60
// increments: 1e-14 relative at worst). Relative 1e-9 is 10^5 times that rounding and
// 5·10^7 times smaller than the smallest planted error of the mutation check (5%,
// scripts/mutate.sh).
#include "engine/simulation.hpp"
#include "io/scene.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace pendular;

namespace {

constexpr double kRel = 1e-9;

/// The paper's parameters: the defaults every scene starts from, with `overrides`.
io::Scene scene(const std::vector<std::string>& overrides = {}) {
  return io::parse_scene("", "defaults", overrides);
}

/// An empty simulation with the scene's material and engine constants, set as the run
/// command sets them (solver/app/run_command.cpp), the friction of the scene's `friction`
/// stage, and walls 1 m away.
Simulation from_scene(const io::Scene& s) {
  Simulation sim;
  sim.contact_law = {s.material.young_modulus, s.material.stiffness_ratio, s.material.friction_deg};
  sim.engine = {s.engine.damping, s.engine.timestep_safety, s.engine.skin_ratio, s.engine.gravity};
  sim.density = s.particles.density;
  sim.set_friction(s.material.friction_deg);
  sim.walls.lower = {-1, -1, -1};
  sim.walls.upper = {1, 1, 1};
  return sim;
}

double sphere_mass(double density, double r) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

/// eq. E, written out here: Kn = 2E·R1R2/(R1+R2).
double closed_form_kn(const io::Scene& s, double r1, double r2) {
  return 2.0 * s.material.young_modulus * r1 * r2 / (r1 + r2);
}

/// Sphere 0 (radius R1 = radius_min) at the origin, sphere 1 (R2 = radius_max) above it
/// along +z, overlapping by `overlap`. Each call of `step(v)` puts them back, sphere 0 at
/// rest, sphere 1 sliding at velocity v in the contact plane, no spin, and steps once.
struct ShearedPair {
  io::Scene s;
  double r1, r2, overlap;
  Simulation sim;
  ShearedPair(const io::Scene& scene, double overlap_fraction)
      : s(scene), r1(s.particles.radius_min), r2(s.particles.radius_max),
        overlap(overlap_fraction * r1), sim(from_scene(s)) {
    sim.particles.add(Vec3::Zero(), r1, s.particles.density);
    sim.particles.add(centre_1(), r2, s.particles.density);
    sim.prepare();
  }
  Vec3 centre_1() const { return Vec3(0, 0, r1 + r2 - overlap); }
  void step(const Vec3& v) {
    Particles& p = sim.particles;
    p.position[0] = Vec3::Zero();
    p.position[1] = centre_1();
    p.velocity[0] = Vec3::Zero();
    p.velocity[1] = v;
    p.angular_velocity[0] = p.angular_velocity[1] = Vec3::Zero();
    sim.step();
  }
  Vec3 force_on_1() const { return sim.particles.force[1]; }
  double kn() const { return closed_form_kn(s, r1, r2); }
};

} // namespace

// Fn = Kn·δ along the line of centres (eq. Kn), Kn from eq. E with the scene's E and the two
// scene radii (unequal, so that the harmonic mean matters); equal and opposite on the pair.
TEST(EngineValues, NormalForceIsKnTimesOverlap) {
  ShearedPair pair(scene(), 1e-3);
  pair.step(Vec3::Zero());
  const double expected = pair.kn() * pair.overlap;
  const Vec3 f1 = pair.force_on_1();
  EXPECT_NEAR(f1.z(), expected, kRel * expected);
  EXPECT_EQ(f1.x(), 0.0);
  EXPECT_EQ(f1.y(), 0.0);
  EXPECT_NEAR(pair.sim.particles.force[0].z(), -expected, kRel * expected);
  EXPECT_NEAR(pair.sim.contacts.normal_force[0], expected, kRel * expected);
}

// Elastic range: n steps of sliding at vt accumulate Ft = −Kt·vt·dt·n on the sliding sphere
// (eq. Kt, dFt = −Kt·dUt), Kt = α·Kn with the scene's α, well below the Coulomb limit
// (|Ft| = 0.1·Fn here, the limit is tan 30°·Fn). The torques are those of Ft applied at the
// contact point, the middle of the overlap: arms R − δ/2 from each centre. Every step starts
// the spheres without spin, so the step turns the sliding sphere at dω/dt = (T/I)·(1 − λ),
// I = 2/5·m·R² (from rest the torque drives the spin: local damping's 1 − λ).
TEST(EngineValues, ShearForceIsKtTimesTangentialDisplacement) {
  ShearedPair pair(scene(), 1e-3);
  const io::Scene& s = pair.s;
  const double kt = s.material.stiffness_ratio * pair.kn();
  const double dt = pair.sim.timestep; // the displacement per step is vt·dt
  const int steps = 20;
  const double ft_target = 0.1 * pair.kn() * pair.overlap;
  const double vt = ft_target / (kt * dt * steps);
  for (int k = 0; k < steps; ++k) pair.step(Vec3(vt, 0, 0));
  const double expected = -kt * vt * dt * steps;
  const Vec3 f1 = pair.force_on_1();
  EXPECT_NEAR(f1.x(), expected, kRel * std::abs(expected));
  EXPECT_EQ(f1.y(), 0.0);
  EXPECT_NEAR(f1.z(), pair.kn() * pair.overlap, kRel * pair.kn() * pair.overlap);

  const Vec3 n(0, 0, 1), ft(expected, 0, 0);
  const Vec3 t0 = (pair.r1 - 0.5 * pair.overlap) * n.cross(-ft); // on sphere 0: −Ft at +arm·n
  const Vec3 t1 = -(pair.r2 - 0.5 * pair.overlap) * n.cross(ft); // on sphere 1: Ft at −arm·n
  const Particles& p = pair.sim.particles;
  EXPECT_NEAR(p.torque[0].y(), t0.y(), kRel * std::abs(t0.y()));
  EXPECT_NEAR(p.torque[1].y(), t1.y(), kRel * std::abs(t1.y()));
  const double inertia_1 = 0.4 * sphere_mass(s.particles.density, pair.r2) * pair.r2 * pair.r2;
  const double spin_rate = p.angular_velocity[1].y() / dt; // ω = 0 before the step
  const double expected_rate = t1.y() / inertia_1 * (1.0 - s.engine.damping);
  EXPECT_NEAR(spin_rate, expected_rate, kRel * std::abs(expected_rate));
}

// Sliding far past the elastic range: the shear force stops at the Coulomb limit
// |Ft| = μ·Fn with μ = tan φc of the scene's material.friction_deg (converted here), Fn =
// Kn·δ, and points against the sliding.
TEST(EngineValues, SlidingSphereOnSphereReachesCoulombLimit) {
  for (const double phi_deg : {30.0, 12.0}) {
    SCOPED_TRACE(phi_deg);
    ShearedPair pair(scene({"material.friction_deg=" + std::to_string(phi_deg)}), 1e-3);
    const double mu = std::tan(pair.s.material.friction_deg * std::numbers::pi / 180.0);
    const double fn = pair.kn() * pair.overlap;
    const double kt = pair.s.material.stiffness_ratio * pair.kn();
    // Three times the limit within 30 steps: the last steps all slip.
    const double vt = 3.0 * mu * fn / (kt * pair.sim.timestep * 30);
    for (int k = 0; k < 60; ++k) pair.step(Vec3(0, vt, 0));
    const Vec3 f1 = pair.force_on_1();
    EXPECT_NEAR(f1.y(), -mu * fn, kRel * mu * fn);
    EXPECT_EQ(f1.x(), 0.0);
    EXPECT_NEAR(f1.z(), fn, kRel * fn);
  }
}

// Walls are frictionless planes (docs/physics.md, "Walls"; the paper's rigid walls): a
// sphere pressed into the lower z wall and sliding along it keeps a purely normal force
// Kn·δ with the wall's Kn = 2E·R (the R2 → ∞ limit of eq. E), and no torque, however long
// it slides.
TEST(EngineValues, SphereSlidingOnWallFeelsOnlyTheNormalForce) {
  const io::Scene s = scene();
  Simulation sim = from_scene(s);
  const double r = s.particles.radius_min, overlap = 1e-3 * r;
  sim.walls.lower[2] = 0.0;
  const Vec3 centre(0, 0, r - overlap);
  sim.particles.add(centre, r, s.particles.density);
  sim.prepare();
  for (int k = 0; k < 50; ++k) {
    sim.particles.position[0] = centre;
    sim.particles.velocity[0] = Vec3(0.01, 0.02, 0);
    sim.particles.angular_velocity[0] = Vec3::Zero();
    sim.step();
  }
  const double expected = 2.0 * s.material.young_modulus * r * overlap;
  EXPECT_NEAR(sim.particles.force[0].z(), expected, kRel * expected);
  EXPECT_EQ(sim.particles.force[0].x(), 0.0);
  EXPECT_EQ(sim.particles.force[0].y(), 0.0);
  EXPECT_EQ(sim.particles.torque[0].norm(), 0.0);
  EXPECT_NEAR(sim.walls.lower_force[2], expected, kRel * expected);
}

// Cundall's local damping (docs/physics.md, "Integration"): F_d = F·(1 − λ·sgn(F·v)), v
// the velocity estimated at t. A free sphere under the scene's gravity (overridden on):
// falling from rest, gravity drives the motion at every step, a = g·(1 − λ); thrown
// upwards fast enough to keep rising during the steps tested, gravity opposes the motion,
// a = g·(1 + λ). λ = engine.damping of the scene. The position follows x += dt·v_new.
TEST(EngineValues, LocalDampingUnderGravity) {
  const io::Scene s = scene({"engine.gravity=[0, 0, -9.81]"});
  const double lambda = s.engine.damping, g = s.engine.gravity.z();
  ASSERT_GT(lambda, 0.0);
  for (const double v0 : {0.0, 1.0}) {
    SCOPED_TRACE(v0);
    Simulation sim = from_scene(s);
    sim.particles.add(Vec3::Zero(), s.particles.radius_min, s.particles.density);
    sim.prepare();
    sim.particles.velocity[0] = Vec3(0, 0, v0);
    const double dt = sim.timestep;
    const int steps = 10;
    for (int k = 0; k < steps; ++k) sim.step();
    const double a = v0 == 0.0 ? g * (1.0 - lambda) : g * (1.0 + lambda);
    const Particles& p = sim.particles;
    EXPECT_NEAR((p.velocity[0].z() - v0) / (steps * dt), a, kRel * std::abs(a));
    EXPECT_EQ(p.velocity[0].x(), 0.0);
    // x_n = n·dt·v0 + dt²·a·n(n+1)/2 (each step adds dt·a to v, then dt·v to x).
    const double x = steps * dt * v0 + dt * dt * a * steps * (steps + 1) / 2.0;
    EXPECT_NEAR(p.position[0].z(), x, kRel * std::abs(x));
  }
}

// The same law under a wall's force: a sphere at rest pressed into the lower z wall by δ
// feels F = 2E·R·δ (upwards, driving it off the wall: a = F/m·(1 − λ)); one moving into the
// wall is braked, a = F/m·(1 + λ). m = ρ·4/3·π·R³ from the scene's density.
TEST(EngineValues, LocalDampingUnderWallForce) {
  const io::Scene s = scene();
  const double r = s.particles.radius_max, overlap = 1e-3 * r, lambda = s.engine.damping;
  const double f = 2.0 * s.material.young_modulus * r * overlap;
  const double m = sphere_mass(s.particles.density, r);
  for (const double v0 : {0.0, -1.0}) {
    SCOPED_TRACE(v0);
    Simulation sim = from_scene(s);
    sim.walls.lower[2] = 0.0;
    sim.particles.add(Vec3(0, 0, r - overlap), r, s.particles.density);
    sim.prepare();
    sim.particles.velocity[0] = Vec3(0, 0, v0);
    sim.step();
    const double a = f / m * (v0 == 0.0 ? 1.0 - lambda : 1.0 + lambda);
    EXPECT_NEAR((sim.particles.velocity[0].z() - v0) / sim.timestep, a, kRel * a);
  }
}

// dt = timestep_safety · min_i sqrt(m_i / (2E·R_i)) (docs/physics.md, "Time step"): the wall
// spring 2E·R is the stiffest a sphere meets; m_i/(2E·R_i) = ρ·(2π/3)·R_i²/E, smallest for
// the smallest sphere. From the scene's E, ρ, radii and safety, at two safeties (the
// default and another, so that the factor is read from the scene).
TEST(EngineValues, TimestepFromSceneValues) {
  for (const char* safety : {"0.3", "0.55"}) {
    SCOPED_TRACE(safety);
    const io::Scene s = scene({std::string("engine.timestep_safety=") + safety});
    Simulation sim = from_scene(s);
    const double r_min = s.particles.radius_min, r_max = s.particles.radius_max;
    sim.particles.add(Vec3(0, 0, 0), r_max, s.particles.density);
    sim.particles.add(Vec3(0, 0, 0.5), r_min, s.particles.density);
    sim.particles.add(Vec3(0, 0.5, 0), 0.5 * (r_min + r_max), s.particles.density);
    sim.prepare();
    const double expected =
        s.engine.timestep_safety * std::sqrt(s.particles.density * 2.0 * std::numbers::pi / 3.0 *
                                             r_min * r_min / s.material.young_modulus);
    EXPECT_NEAR(sim.timestep, expected, kRel * expected);
  }
}
