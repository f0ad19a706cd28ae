// Engine kernels on a dense 10,000-sphere packing (the paper's material): one full step,
// the neighbour-list build, and the step with 1 and 2 threads. The packing is the state
// file named by PENDULAR_BENCH_STATE (e.g. a compacted sample written by save_state), or,
// without it, a cloud compressed for 4,000 steps (dense, about 4 contacts per sphere).
// BM_WetStep runs the wet state named by PENDULAR_BENCH_WET_STATE (a state saved during a
// wet stage) at the suction PENDULAR_BENCH_SUCTION (Pa, default 30e3); skipped without it.
//   export PENDULAR_BENCH_STATE=dry.h5 PENDULAR_BENCH_WET_STATE=wet.h5
//   build/bench/pendular_engine_bench --benchmark_min_time=2
#include "engine/parallel.hpp"
#include "io/state_file.hpp"
#include "loading/equilibrium.hpp"
#include "loading/generation.hpp"
#include "loading/wetting.hpp"
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <memory>

using namespace pendular;

namespace {
const Simulation& packing() {
  static Simulation s = [] {
    Simulation sim;
    sim.contact_law.friction_deg = 30;
    if (const char* path = std::getenv("PENDULAR_BENCH_STATE")) {
      io::load_state(sim, path);
      sim.contact_law.friction_deg = 30;
      sim.prepare();
      return sim;
    }
    loading::generate_cloud(sim, {10000, 1, 1.75e-5, 3.5e-5, 2600, 0.3});
    sim.prepare();
    loading::StageDriver d(sim, nullptr, nullptr, 4000, 0);
    d.begin(0, "compact");
    loading::EquilibriumParams p;
    p.max_strain_rate = 3000;
    loading::compact_isotropic(d, p, 30.0);
    return sim;
  }();
  return s;
}

void BM_Step(benchmark::State& state) {
  parallel::set_threads(static_cast<int>(state.range(0)));
  Simulation sim = packing();
  const std::uint64_t builds = sim.grid.builds(), selections = sim.grid.candidate_selections();
  for (auto _ : state) sim.step();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      double(sim.particles.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_particle"] = sim.coordination_number();
  state.counters["neighbour_builds"] = double(sim.grid.builds() - builds);
  state.counters["candidate_selections"] = double(sim.grid.candidate_selections() - selections);
  parallel::set_threads(1);
}
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

const Simulation* wet_packing() {
  static const std::unique_ptr<Simulation> s = []() -> std::unique_ptr<Simulation> {
    const char* path = std::getenv("PENDULAR_BENCH_WET_STATE");
    if (!path) return nullptr;
    auto sim = std::make_unique<Simulation>();
    io::load_state(*sim, path);
    sim->contact_law.friction_deg = 30;
    sim->prepare();
    physics::CapillaryParams p;
    const char* suction = std::getenv("PENDULAR_BENCH_SUCTION");
    p.suction = suction ? std::atof(suction) : 30e3;
    sim->set_capillary(loading::build_capillary_table(*sim, p, 1.0), p, false);
    return sim;
  }();
  return s.get();
}

void BM_WetStep(benchmark::State& state) {
  if (!wet_packing()) {
    state.SkipWithError("PENDULAR_BENCH_WET_STATE not set");
    return;
  }
  parallel::set_threads(static_cast<int>(state.range(0)));
  Simulation sim = *wet_packing();
  for (auto _ : state) sim.step();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      double(sim.particles.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["menisci_per_particle"] =
      2.0 * double(std::count(sim.contacts.meniscus.begin(), sim.contacts.meniscus.end(), 1)) /
      double(sim.particles.size());
  parallel::set_threads(1);
}
BENCHMARK(BM_WetStep)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_NeighbourBuild(benchmark::State& state) {
  parallel::set_threads(static_cast<int>(state.range(0)));
  Simulation sim = packing();
  std::vector<std::uint32_t> f, s;
  for (auto _ : state) {
    sim.grid.build(sim.particles, f, s);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["pairs"] = double(f.size());
  parallel::set_threads(1);
}
BENCHMARK(BM_NeighbourBuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
} // namespace

BENCHMARK_MAIN();
