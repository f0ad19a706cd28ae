// Strongly overlapping initial particles. The rule (docs/physics.md, "Initial overlaps";
// loading/initial_overlap.hpp): a state given with --from is refused (exit 2, nothing
// started) when a sphere overlaps another by more than 50% of the smaller radius (or a wall
// by more than 50% of its radius), the limit a running state is held to
// (loading::kMaxRunOverlap), naming the pair and the overlap; smaller overlaps are accepted
// and the damped dynamics separates them. A state a high-confinement run saved itself
// (13% overlap) is accepted.
//
// Both sides are tested, and the engine is also shown to separate a 30% overlap without
// blowing up (the limit is about the meaning of the contact law, not about numerical
// stability). Sample: a simple cubic lattice of 5×5×5 equal spheres (R = 25 µm) whose
// spacing 2R(1 − f/2) makes every nearest-neighbour pair overlap by f·R, far from the
// walls, no gravity. Released, the lattice springs apart; with the walls at rest and no
// gravity no work enters, so the mechanical energy (kinetic + elastic) can only fall from
// the stored ½·Kn·δ² per pair, up to the leapfrog's O(dt) bookkeeping error (kinetic energy
// at half steps: tests/scenario/test_collision.cpp measures < 0.6·safety = 18% at safety
// 0.3). The bound asserted is 1.2·E0 at every step; a blow-up is orders of magnitude.
// "Separated": every pair overlap below a tenth of the initial one (measured: after 12–13
// steps, about half an oscillation period), within 5000 steps; the energy bound is checked
// until 500 steps after that (measured max 1.02·E0 damped, 1.06·E0 undamped, at 5% and at
// 30% alike: the law is linear).
#include "app/run_command.hpp"
#include "engine/simulation.hpp"
#include "io/state_file.hpp"
#include "loading/initial_overlap.hpp"
#include "physics/elastic_coulomb.hpp"
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>
#include <unistd.h>

using namespace pendular;

namespace {
constexpr double kR = 25e-6;
constexpr int kSide = 5;

Simulation lattice(double overlap_fraction, double damping = 0.2) {
  Simulation sim;
  sim.engine.damping = damping;
  sim.contact_law.friction_deg = 30;
  const double spacing = 2 * kR * (1 - overlap_fraction / 2);
  const double box = 9 * kSide * 2 * kR; // walls ~4 lattice widths from the lattice
  const double origin = 0.5 * box - 0.5 * (kSide - 1) * spacing;
  for (int z = 0; z < kSide; ++z)
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        sim.particles.add(Vec3(origin + x * spacing, origin + y * spacing, origin + z * spacing),
                          kR, sim.density);
  sim.walls.lower = {0, 0, 0};
  sim.walls.upper = {box, box, box};
  sim.prepare();
  return sim;
}

/// Largest pair overlap relative to the smaller radius (brute force: 125 spheres).
double largest_pair_overlap(const Particles& P) {
  double worst = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t j = i + 1; j < P.size(); ++j)
      worst = std::max(worst, (P.radius[i] + P.radius[j] - (P.position[j] - P.position[i]).norm()) /
                                  std::min(P.radius[i], P.radius[j]));
  return worst;
}

/// Elastic energy stored in the overlaps of the state: Σ ½·Kn·δ² over overlapping pairs.
double stored_energy(const Simulation& sim) {
  const Particles& P = sim.particles;
  double e = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t j = i + 1; j < P.size(); ++j) {
      const double d = P.radius[i] + P.radius[j] - (P.position[j] - P.position[i]).norm();
      if (d > 0)
        e += 0.5 *
             physics::normal_stiffness(sim.contact_law.young_modulus, P.radius[i], P.radius[j]) *
             d * d;
    }
  return e;
}

struct Release {
  double e0, max_energy_ratio;
  int steps_to_separate; // until the largest pair overlap is below a tenth of the initial (-1:
                         // never)
  bool finite;
};

// Released, stepped until separated (at most max_steps), then 500 steps more (the spheres
// fly apart; some reach the walls, 4 lattice widths away, and bounce).
Release release(double overlap_fraction, double damping, int max_steps) {
  Simulation sim = lattice(overlap_fraction, damping);
  Release r{stored_energy(sim), 0.0, -1, true};
  for (int k = 1; k <= max_steps; ++k) {
    sim.step();
    const double e = sim.kinetic_energy() + sim.elastic_energy();
    r.finite = r.finite && std::isfinite(e);
    r.max_energy_ratio = std::max(r.max_energy_ratio, e / r.e0);
    if (r.steps_to_separate < 0 && largest_pair_overlap(sim.particles) < 0.1 * overlap_fraction) {
      r.steps_to_separate = k;
      max_steps = std::min(max_steps, k + 500);
    }
  }
  std::printf("overlap %.0f%%, damping %.1f: E0 = %.3g J, max (Ekin + Eel)/E0 = %.3f, separated "
              "(largest pair overlap < %.1f%%) after %d steps\n",
              100 * overlap_fraction, damping, r.e0, r.max_energy_ratio, 10 * overlap_fraction,
              r.steps_to_separate);
  return r;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("pendular-overlap-" + name + "-" + std::to_string(::getpid())))
      .string();
}
} // namespace

TEST(InitialOverlap, FivePercentSeparatesWithoutEnergyGain) {
  for (double damping : {0.2, 0.0}) {
    const Release r = release(0.05, damping, 5000);
    ASSERT_TRUE(r.finite);
    EXPECT_GT(r.e0, 0.0);
    EXPECT_LT(r.max_energy_ratio, 1.2);
    EXPECT_GT(r.steps_to_separate, 0) << "not separated within 5000 steps";
  }
}

TEST(InitialOverlap, ThirtyPercentAlsoSeparatesInTheEngine) {
  // Accepted at the command line (below): the release is no explosion either.
  for (double damping : {0.2, 0.0}) {
    const Release r = release(0.30, damping, 5000);
    ASSERT_TRUE(r.finite);
    EXPECT_LT(r.max_energy_ratio, 1.2);
    EXPECT_GT(r.steps_to_separate, 0) << "not separated within 5000 steps";
  }
}

TEST(InitialOverlap, RuleNamesThePairAndTheOverlap) {
  // Accepted up to the run's limit, kMaxRunOverlap = 50%, refused just above it.
  for (const double f : {0.05, 0.30, 0.49, 0.499}) {
    const Simulation s = lattice(f);
    EXPECT_EQ(loading::check_initial_state(s.particles, s.walls), "") << f;
  }
  const Simulation s = lattice(0.51);
  const std::string e = loading::check_initial_state(s.particles, s.walls);
  EXPECT_NE(e.find("particles "), std::string::npos) << e;
  EXPECT_NE(e.find(" overlap by "), std::string::npos) << e;
  EXPECT_NE(e.find("51% of the smaller radius"), std::string::npos) << e;
  EXPECT_NE(e.find("up to 50%"), std::string::npos) << e;
  const Simulation t = lattice(0.501);
  EXPECT_NE(loading::check_initial_state(t.particles, t.walls), "");

  // The pair named is the most overlapping one, smaller radius as the reference.
  Simulation two;
  two.particles.add(Vec3(1e-3, 1e-3, 1e-3), 20e-6, 2600);
  two.particles.add(Vec3(1e-3 + 20e-6 + 40e-6 - 0.3 * 20e-6, 1e-3, 1e-3), 40e-6, 2600);
  two.particles.add(Vec3(1.5e-3, 1.5e-3, 1.5e-3), 20e-6, 2600);
  two.walls.lower = {0, 0, 0};
  two.walls.upper = {2e-3, 2e-3, 2e-3};
  const auto w = loading::largest_overlap(two.particles, two.walls);
  EXPECT_EQ(w.wall, -1);
  EXPECT_EQ(w.i, 0u);
  EXPECT_EQ(w.j, 1u);
  EXPECT_NEAR(w.relative, 0.3, 1e-9);

  // Walls: the sphere's radius is the reference (45% accepted, 55% refused); outside the box
  // is refused.
  two.particles.position[2] = Vec3(1.5e-3, 1.5e-3, 2e-3 - 0.55 * 20e-6);
  EXPECT_EQ(loading::check_initial_state(two.particles, two.walls), "");
  two.particles.position[2].z() = 2e-3 - 0.45 * 20e-6;
  const std::string wall = loading::check_initial_state(two.particles, two.walls);
  EXPECT_NE(wall.find("particle 2 overlaps the upper z wall"), std::string::npos) << wall;
  two.particles.position[2].z() = 5e-3;
  EXPECT_NE(loading::check_initial_state(two.particles, two.walls).find("particle 2"),
            std::string::npos);
  // Non-finite values are named, before any overlap is computed.
  two.particles.position[2].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(loading::check_initial_state(two.particles, two.walls)
                .find("particle 2 has a non-finite position"),
            std::string::npos);
  two.particles.position[2].z() = 1e-3;
  two.particles.radius[1] = -1;
  EXPECT_NE(loading::check_initial_state(two.particles, two.walls).find("particle 1 has radius"),
            std::string::npos);
}

TEST(InitialOverlap, CommandLineRefuses51PercentAndRuns30Percent) {
  for (const double f : {0.51, 0.30}) {
    const std::string name = f > 0.5 ? "51" : "30";
    const std::string state = temp_path(name) + ".h5", out = temp_path(name + "-out");
    std::filesystem::remove_all(out);
    io::save_state(lattice(f), state);
    app::RunOptions o;
    o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/tests/regression/small-triaxial.toml";
    o.out_dir = out;
    o.from_state = state;
    o.overrides = {"stages=[\"friction\"]", "engine.max_steps=300", "output.vtk=false"};
    o.quiet = true;
    const int rc = app::run_scene(o);
    if (f > 0.5) {
      EXPECT_EQ(rc, 2);
      EXPECT_FALSE(std::filesystem::exists(out)) << "a refused run created its output folder";
    } else {
      EXPECT_EQ(rc, 0);
      EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "run.h5"));
    }
    std::filesystem::remove_all(out);
    std::filesystem::remove(state);
  }
}

// A state the solver saved itself is a valid start: the tiny scene compacted at 500 kPa
// (σ/E = 10⁻²) saves a state whose largest overlap is 13.4% of the smaller radius (pair 79,
// 81), which a 10% limit would refuse, and a triaxial continues from it. The saved state
// passed the run's own check (≤ kMaxRunOverlap at the stage's last sample), so the initial
// rule, with the same limit, must accept it. 0.3 s.
TEST(InitialOverlap, StateSavedByAHighConfinementRunIsAccepted) {
  const std::string saved = temp_path("saved-out"), out = temp_path("from-saved-out");
  std::filesystem::remove_all(saved);
  std::filesystem::remove_all(out);
  const std::string scene = std::string(PENDULAR_SOURCE_DIR) + "/studies/scenes/tiny.toml";
  app::RunOptions o;
  o.scene_path = scene;
  o.out_dir = saved;
  o.overrides = {"stages=[\"generate\", \"compact\", \"friction\", \"save_state\"]",
                 "loading.confinement=500e3", "compaction.stress=500e3", "output.vtk=false"};
  o.quiet = true;
  ASSERT_EQ(app::run_scene(o), 0);
  const std::string state = (std::filesystem::path(saved) / "state.h5").string();

  Simulation sim;
  io::load_state(sim, state);
  const loading::LargestOverlap w = loading::largest_overlap(sim.particles, sim.walls);
  std::printf("saved state: %s\n", loading::describe(w).c_str());
  // Meaningful only if the state is beyond a 10% limit (measured 13.4%).
  EXPECT_GT(w.relative, 0.10);
  EXPECT_EQ(loading::check_initial_state(sim.particles, sim.walls), "");

  app::RunOptions from;
  from.scene_path = scene;
  from.out_dir = out;
  from.from_state = state;
  from.overrides = {"stages=[\"triaxial\"]", "loading.confinement=500e3", "engine.max_steps=200",
                    "output.vtk=false"};
  from.quiet = true;
  EXPECT_EQ(app::run_scene(from), 0);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "run.h5"));
  std::filesystem::remove_all(saved);
  std::filesystem::remove_all(out);
}
