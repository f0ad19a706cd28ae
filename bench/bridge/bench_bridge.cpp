// Google Benchmark kernels for the liquid-bridge library (results in docs/accuracy.md).
//   pendular_bridge_bench --benchmark_filter=... [--benchmark_min_time=0.2]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bridge/capillary_table.hpp"
#include "bridge/exact_solver.hpp"
#include "bridge/rabinovich.hpp"
#include "bridge/table.hpp"
#include "bridge/toroidal.hpp"
#include "bridge/willett.hpp"

using namespace pendular::bridge;

namespace {

// The case grid of the accuracy study (accuracy_study.cpp): r × u* × θ.
struct GridCase {
  double r, u, theta;
};
std::vector<GridCase> grid() {
  std::vector<GridCase> g;
  for (double r : {1.0, 1.5, 2.0, 5.0, 10.0})
    for (double u : {1.0, 10.0, 100.0, 1e3, 1e4})
      for (double th : {0.0, 30.0}) g.push_back({r, u, th * deg});
  return g;
}

// Reference for the error counters: per grid case, the exact rupture and the stable bridge at
// S*_rup/2, tolerance 1e-13 (computed once, outside every timing loop).
struct Reference {
  double S_rup, S, F, V;
};
const std::vector<Reference>& reference() {
  static const std::vector<Reference> ref = [] {
    std::vector<Reference> out;
    for (const GridCase& c : grid()) {
      const ExactSolver s({c.r, c.u, c.theta}, {1e-13, 400000});
      const double Sr = s.rupture().separation;
      const Bridge b = s.at_separation(0.5 * Sr);
      out.push_back({Sr, 0.5 * Sr, b.force, b.volume});
    }
    return out;
  }();
  return ref;
}

// Error counters "beside each time": max over the grid of |ΔF*|/F*, |ΔV*|/V*, |ΔS*_rup|/S*_rup
// (docs/accuracy.md has medians too, over a 5× larger grid).
struct Errors {
  double F = 0, V = 0, S = 0;
  void add(const Reference& r, double F_, double V_, double S_) {
    F = std::max(F, std::fabs(F_ - r.F) / r.F);
    if (V_ >= 0) V = std::max(V, std::fabs(V_ - r.V) / r.V);
    if (S_ >= 0) S = std::max(S, std::fabs(S_ - r.S_rup) / r.S_rup);
  }
  void set(benchmark::State& st) const {
    st.counters["F_err_max"] = F;
    st.counters["V_err_max"] = V;
    st.counters["Srup_err_max"] = S;
  }
};

// One profile integration (given δ1), cycling over the grid at δ1 = 5°.
void BM_ExactProfile(benchmark::State& st) {
  const double tol = std::pow(10.0, -static_cast<double>(st.range(0)));
  const auto g = grid();
  std::size_t i = 0;
  for (auto _ : st) {
    const GridCase& c = g[i++ % g.size()];
    benchmark::DoNotOptimize(
        solve_from_filling_angle({c.r, c.u, c.theta}, 5.0 * deg, {tol, 100000}));
  }
}
BENCHMARK(BM_ExactProfile)->Arg(4)->Arg(6)->Arg(9)->Arg(12)->Unit(benchmark::kMicrosecond);

// A complete bridge from nothing: rupture search plus the stable bridge at S = S_rup/2.
void BM_ExactBridgeAtSeparation(benchmark::State& st) {
  const double tol = std::pow(10.0, -static_cast<double>(st.range(0)));
  const auto g = grid();
  std::size_t i = 0;
  for (auto _ : st) {
    const GridCase& c = g[i++ % g.size()];
    const ExactSolver s({c.r, c.u, c.theta}, {tol, 100000});
    benchmark::DoNotOptimize(s.at_separation(0.5 * s.rupture().separation));
  }
  Errors e;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const ExactSolver s({g[k].r, g[k].u, g[k].theta}, {tol, 100000});
    const Bridge b = s.at_separation(reference()[k].S);
    e.add(reference()[k], b.force, b.volume, s.rupture().separation);
  }
  e.set(st);
}
BENCHMARK(BM_ExactBridgeAtSeparation)
    ->Arg(4)
    ->Arg(6)
    ->Arg(9)
    ->Arg(12)
    ->Unit(benchmark::kMicrosecond);

void BM_ToroidalBridgeAtSeparation(benchmark::State& st) {
  const auto g = grid();
  std::size_t i = 0;
  for (auto _ : st) {
    const GridCase& c = g[i++ % g.size()];
    const ToroidalModel t({c.r, c.u, c.theta});
    benchmark::DoNotOptimize(t.at_separation(0.5 * t.rupture().separation));
  }
  Errors e;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const ToroidalModel t({g[k].r, g[k].u, g[k].theta});
    const Bridge b = t.at_separation(reference()[k].S);
    if (b.exists) e.add(reference()[k], b.force, b.volume, t.rupture().separation);
  }
  e.set(st);
}
BENCHMARK(BM_ToroidalBridgeAtSeparation)->Unit(benchmark::kMicrosecond);

// Closed forms: one force evaluation given (V*, S*).
// Counters: force error given the exact volume (volume-controlled forms take V* as input).
template <double (*F)(const VolumeCase&, double)> void BM_ClosedForm(benchmark::State& st) {
  double S = 0.0;
  for (auto _ : st) {
    S = S < 0.05 ? S + 1e-4 : 0.0;
    benchmark::DoNotOptimize(F({1.7, 0.2, 1e-3}, S));
  }
  const auto g = grid();
  Errors e;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const Reference& r = reference()[k];
    e.add(r, F({g[k].r, g[k].theta, r.V}, r.S), -1.0, -1.0);
  }
  st.counters["F_err_max"] = e.F; // V* is their input; their rupture is volume-controlled
}
BENCHMARK(BM_ClosedForm<willett_numeric_force>)->Name("BM_WillettNumeric");
BENCHMARK(BM_ClosedForm<willett_analytic_force>)->Name("BM_WillettAnalytic");
BENCHMARK(BM_ClosedForm<rabinovich_force>)->Name("BM_Rabinovich");

// Table lookups at three resolutions; points spread over the table (no cache-friendly repeat).
TableSpec spec_at(int level) {
  TableSpec s;
  s.r_max = 2.0;
  s.u_min = 100.0;
  s.u_max = 200.0;
  s.n_r = 1 + 4 * level;   // 5, 9, 17
  s.n_u = 1 + 2 * level;   // 3, 5, 9
  s.n_xi = 1 + 16 * level; // 17, 33, 65
  return s;
}
// Counters: the table's own measure_error (100 random off-grid points in its range).
void BM_TableLookup(benchmark::State& st) {
  const BridgeTable t = BridgeTable::build(spec_at(static_cast<int>(st.range(0))));
  double r = 1.0, u = 100.0, x = 0.0;
  for (auto _ : st) {
    r = r < 1.99 ? r + 0.0137 : 1.0;
    u = u < 199.0 ? u + 1.37 : 100.0;
    x = x < 0.9 ? x + 0.0113 : 0.0;
    benchmark::DoNotOptimize(t.at(r, u, x * 0.005));
  }
  const TableError e = t.measure_error(100);
  st.counters["F_err_max"] = e.force_max;
  st.counters["V_err_max"] = e.volume_max;
  st.counters["Srup_err_max"] = e.rupture_max;
}
BENCHMARK(BM_TableLookup)->Arg(1)->Arg(2)->Arg(4);

// The DEM's call: dimensional pair lookup (radii 17.5–35 µm, Δu = 1 MPa).
void BM_CapillaryPairLookup(benchmark::State& st) {
  const CapillaryTable t = CapillaryTable::build({1e6, 0.073, 0.0}, 1.75e-5, 3.5e-5);
  double Ra = 1.75e-5, Rb = 3.5e-5, Un = 0.0;
  for (auto _ : st) {
    Ra = Ra < 3.4e-5 ? Ra + 3.1e-7 : 1.75e-5;
    Rb = Rb > 1.8e-5 ? Rb - 2.3e-7 : 3.5e-5;
    Un = Un < 1e-7 ? Un + 1.3e-9 : -1e-9;
    benchmark::DoNotOptimize(t.at(Ra, Rb, Un));
  }
}
BENCHMARK(BM_CapillaryPairLookup);

// Build costs: the table a 10,000-sphere run needs (r in [1, 2], radii
// 17.5–35 µm, one suction) and a YADE-equivalent set (10 r from 1 to 10, 350 u*, 80 S*).
void BM_BuildTableForRun(benchmark::State& st) {
  for (auto _ : st)
    benchmark::DoNotOptimize(CapillaryTable::build({1e6, 0.073, 0.0}, 1.75e-5, 3.5e-5));
}
BENCHMARK(BM_BuildTableForRun)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_BuildYadeEquivalentTable(benchmark::State& st) {
  TableSpec s;
  s.r_max = 10.0;
  s.n_r = 10;
  s.u_min = 0.002;
  s.u_max = 13000.0;
  s.n_u = 350;
  s.n_xi = 80;
  int unreachable = 0;
  for (auto _ : st) unreachable = BridgeTable::build(s).unreachable_nodes();
  st.counters["unreachable_nodes"] = unreachable;
}
BENCHMARK(BM_BuildYadeEquivalentTable)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
