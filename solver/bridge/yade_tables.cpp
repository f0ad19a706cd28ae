#include "bridge/yade_tables.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bridge/exact_solver.hpp"

namespace pendular::bridge {

std::string YadeTableSpec::validate() const {
  std::ostringstream m;
  if (!(contact_angle >= 0.0 && contact_angle < 0.5 * pi))
    m << "contact angle " << contact_angle / deg << "° outside [0°, 90°)";
  else if (radius_ratios.empty())
    m << "no radius ratio given";
  else if (!(n_suctions >= 2 && n_suctions <= 100000))
    m << "number of suctions " << n_suctions << " outside [2, 100000]";
  else if (!(n_separations >= 2 && n_separations <= 100000))
    m << "number of separations " << n_separations << " outside [2, 100000]";
  else if (!(first_suction > 0.0))
    m << "first positive suction " << first_suction << " must be > 0";
  else if (!(min_contact_filling_angle > 0.0 && min_contact_filling_angle < 0.25 * pi))
    m << "contact filling angle criterion " << min_contact_filling_angle / deg
      << "° outside (0°, 45°)";
  else if (!(max_suction >= 0.0 && max_suction <= max_suction_star))
    m << "max suction " << max_suction << " outside [0, " << max_suction_star << "]";
  else if (auto s = bridge::validate(solver); !s.empty())
    m << s;
  for (double r : radius_ratios)
    if (m.str().empty() && !(r >= 1.0 && r <= max_radius_ratio))
      m << "radius ratio " << r << " outside [1, " << max_radius_ratio << "]";
  return m.str();
}

std::string yade_file_name(double r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "M(r=%g)", r); // matches MATLAB num2str for these values
  return buf;
}

double yade_max_suction(double r, double theta, double angle, const SolverOptions& o) {
  auto mean_delta = [&](double u) {
    const Bridge b = ExactSolver({r, u, theta}, o).at_contact();
    return b.exists ? 0.5 * (b.delta1 + b.delta2) : 0.0;
  };
  // Contact filling angles fall monotonically with u* (≈ sqrt(2/u*) for r = 1).
  double lo = 1.0, hi = 1.0;
  while (mean_delta(lo) < angle && lo > 1e-6) lo /= 10.0;
  while (mean_delta(hi) > angle && hi < max_suction_star) hi *= 10.0;
  for (int it = 0; it < 60 && hi / lo > 1.0 + 1e-6; ++it) {
    const double m = std::sqrt(lo * hi);
    (mean_delta(m) > angle ? lo : hi) = m;
  }
  return lo;
}

namespace {

struct Row {
  double u, V, F, d1, d2, nn11, nn33;
};

} // namespace

std::vector<YadeFileReport> write_yade_tables(const YadeTableSpec& spec, const std::string& dir) {
  if (auto m = spec.validate(); !m.empty()) throw std::invalid_argument(m);
  std::filesystem::create_directories(dir);
  std::vector<YadeFileReport> reports;
  for (double r : spec.radius_ratios) {
    const auto t0 = std::chrono::steady_clock::now();
    YadeFileReport rep;
    rep.radius_ratio = r;
    rep.path = (std::filesystem::path(dir) / yade_file_name(r)).string();
    // Separations: linear from contact to the rupture separation at zero suction, the
    // largest of all (S*_rup falls with u*).
    const ExactSolver s0({r, 0.0, spec.contact_angle}, spec.solver);
    if (!s0.rupture().exists) { // no separation axis: every block would sit at D* = 0
      std::ostringstream m;
      m << "YADE tables: no bridge at zero suction for r = " << r
        << ", θ = " << spec.contact_angle / deg
        << "° (the exact solver finds no rupture; docs/bridge.md §4.5)";
      throw std::invalid_argument(m.str());
    }
    const double maxD = s0.rupture().separation;
    const int nD = spec.n_separations, nU = spec.n_suctions;
    std::vector<double> D(nD);
    for (int k = 0; k < nD; ++k) D[k] = maxD * k / (nD - 1);
    D[nD - 1] = maxD;
    // Suctions: 0, then geometric from first_suction to the largest one.
    const double umax =
        spec.max_suction > 0.0
            ? spec.max_suction
            : yade_max_suction(r, spec.contact_angle, spec.min_contact_filling_angle, spec.solver);
    std::vector<double> U(nU);
    U[0] = 0.0;
    for (int j = 1; j < nU; ++j)
      U[j] = nU == 2
                 ? umax
                 : spec.first_suction * std::pow(umax / spec.first_suction, (j - 1.0) / (nU - 2.0));
    rep.max_suction = umax;
    rep.max_separation = maxD;
    // rows[j][k]: the stable bridge at (U[j], D[k]) if D[k] <= S*_rup(U[j]).
    std::vector<std::vector<Row>> rows(nU);
    std::vector<std::vector<char>> valid(nU, std::vector<char>(nD, 0));
    // Blocks of consecutive suctions, one block per task: inside a block each rupture search
    // starts from the previous suction's. Blocks are fixed, so the file does not depend on
    // the number of threads or on scheduling.
    constexpr int block = 8;
    const int n_blocks = (nU + block - 1) / block;
#pragma omp parallel for schedule(dynamic, 1)
    for (int bl = 0; bl < n_blocks; ++bl) {
      double last_rup = 0.0;
      for (int j = bl * block; j < std::min(nU, (bl + 1) * block); ++j) {
        const ExactSolver s({r, U[j], spec.contact_angle}, spec.solver);
        const Rupture& rup =
            last_rup > 0.0 ? s.rupture_near(0.6 * last_rup, 1.3 * last_rup) : s.rupture();
        last_rup = rup.exists ? rup.delta1 : 0.0;
        if (!rup.exists) continue;
        double dp = rup.delta1, dp2 = rup.delta1;
        // walk from the rupture end (largest D) towards contact, as the roots move smoothly
        std::vector<Row>& out = rows[j];
        out.resize(nD);
        int n = 0;
        for (int k = nD - 1; k >= 0; --k) {
          if (D[k] > rup.separation) continue;
          const double hint = (n >= 2) ? 2.0 * dp - dp2 : dp * 1.02;
          const Bridge b = s.at_separation(D[k], hint);
          if (!b.exists) continue;
          dp2 = dp;
          dp = b.delta1;
          out[k] = {U[j], b.volume, b.force, b.delta1 / deg, b.delta2 / deg, b.nn11, b.nn33};
          ++n;
          valid[j][k] = 1;
        }
      }
    }
    const std::string part = rep.path + ".part";
    {
      std::ofstream f(part);
      if (!f) throw std::runtime_error("cannot write " + part);
      // D* and u* round-trip exactly (%.17g): a reader recomputing a row gets the same bridge,
      // which matters next to rupture where F*(D*) has an infinite slope.
      char buf[512];
      std::snprintf(buf, sizeof buf, "%g\n%d\n", r, nD); // radius ratio, number of D blocks
      f << buf;
      for (int k = 0; k < nD; ++k) {
        int n = 0;
        for (int j = 0; j < nU; ++j) n += valid[j][k];
        f << n << (spec.nn_columns ? "\t0\t0\t0\t0\t0\t0\t0\n" : "\t0\t0\t0\t0\t0\n");
        for (int j = 0; j < nU; ++j) {
          if (!valid[j][k]) continue;
          const Row& w = rows[j][k];
          if (spec.nn_columns)
            std::snprintf(buf, sizeof buf,
                          "%.17g\t%.17g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\t%.12g\n", D[k], w.u,
                          w.V, w.F, w.d1, w.d2, w.nn11, w.nn33);
          else
            std::snprintf(buf, sizeof buf, "%.17g\t%.17g\t%.12g\t%.12g\t%.12g\t%.12g\n", D[k], w.u,
                          w.V, w.F, w.d1, w.d2);
          f << buf;
          ++rep.rows;
        }
      }
      if (!f) throw std::runtime_error("error while writing " + part);
    }
    std::filesystem::rename(part, rep.path);
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    reports.push_back(rep);
  }
  return reports;
}

} // namespace pendular::bridge
