#include "bridge/table.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bridge/exact_solver.hpp"

namespace pendular::bridge {

std::string TableSpec::validate() const {
  std::ostringstream m;
  // The bound in radians with a relative slack: callers convert degrees with other roundings.
  if (!(contact_angle >= 0.0 && contact_angle <= max_table_contact_angle_deg * deg * (1 + 1e-12)))
    m << "contact angle " << contact_angle / deg << "° outside the table's range [0°, "
      << max_table_contact_angle_deg << "°]";
  else if (!(r_min >= 1.0 && r_max >= r_min && r_max <= max_radius_ratio))
    m << "radius-ratio range [" << r_min << ", " << r_max << "] not within [1, " << max_radius_ratio
      << "]";
  else if (!(n_r >= 1 && n_r <= 4096) || (n_r == 1 && r_max != r_min))
    m << "n_r = " << n_r << " outside [1, 4096] (1 only if r_min = r_max)";
  else if (!(u_min >= 0.0 && u_max >= u_min && u_max <= max_suction_star))
    m << "suction range [" << u_min << ", " << u_max << "] not within [0, " << max_suction_star
      << "]";
  else if (!(n_u >= 1 && n_u <= 4096) || (n_u == 1 && u_max != u_min))
    m << "n_u = " << n_u << " outside [1, 4096] (1 only if u_min = u_max)";
  else if (n_u > 1 && !(u_min > 0.0))
    m << "u_min = " << u_min << ": a suction axis is logarithmic and needs u_min > 0";
  else if (!(n_xi >= 2 && n_xi <= 4096))
    m << "n_xi = " << n_xi << " outside [2, 4096]";
  else if (auto s = bridge::validate(solver); !s.empty())
    m << s;
  return m.str();
}

double BridgeTable::node_r(int i) const {
  if (spec_.n_r == 1) return spec_.r_min;
  return std::exp(std::log(spec_.r_min) +
                  i * (std::log(spec_.r_max) - std::log(spec_.r_min)) / (spec_.n_r - 1));
}

double BridgeTable::node_u(int j) const {
  if (spec_.n_u == 1) return spec_.u_min;
  return std::exp(std::log(spec_.u_min) +
                  j * (std::log(spec_.u_max) - std::log(spec_.u_min)) / (spec_.n_u - 1));
}

BridgeTable BridgeTable::build(const TableSpec& spec) {
  if (auto m = spec.validate(); !m.empty()) throw std::invalid_argument(m);
  const auto t0 = std::chrono::steady_clock::now();
  BridgeTable t;
  t.spec_ = spec;
  const int nr = spec.n_r, nu = spec.n_u, nx = spec.n_xi;
  t.rupture_.assign(static_cast<std::size_t>(nr) * nu, 0.0);
  t.nodes_.assign(static_cast<std::size_t>(nr) * nu * nx * n_fields, 0.0);
  // A node without a solution has no value to interpolate: the first one met per radius ratio
  // is kept and the table refused (no placeholder ever enters the nodes).
  struct Missing {
    int j = -1, k = -1; ///< u* and ξ node; k = -1: no rupture at (r, u*)
    double separation = 0.0;
  };
  std::vector<Missing> missing(nr);
  // One radius ratio per task; along u* (ascending) each rupture search starts from the
  // previous one (δ1_rup varies slowly in ln u*), along ξ each root from the previous two.
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < nr; ++i) {
    double prev_rup = 0.0;
    for (int j = 0; j < nu && missing[i].j < 0; ++j) {
      const ExactSolver s({t.node_r(i), t.node_u(j), spec.contact_angle}, spec.solver);
      const Rupture& rup =
          prev_rup > 0.0 ? s.rupture_near(0.6 * prev_rup, 1.3 * prev_rup) : s.rupture();
      if (!rup.exists || !(rup.separation > 0.0)) { // S*_rup is stored as its logarithm
        missing[i] = {j, -1, 0.0};
        break;
      }
      prev_rup = rup.delta1;
      t.rupture_[static_cast<std::size_t>(i) * nu + j] = std::log(rup.separation);
      double d_prev = rup.delta1, d_prev2 = rup.delta1;
      for (int k = 0; k < nx; ++k) {
        const double xi = t.node_xi(k);
        const double S = rup.separation * (1.0 - xi * xi);
        Bridge b = rup.bridge;
        if (k > 0) {
          const double hint = (k >= 2) ? 2.0 * d_prev - d_prev2 : d_prev * 1.02;
          b = s.at_separation(S, hint);
        }
        // No bridge (the stable branch ends above S), or values without a logarithm.
        if (!b.exists || !(b.force > 0.0 && b.volume > 0.0 && b.delta1 > 0.0 && b.delta2 > 0.0)) {
          missing[i] = {j, k, S};
          break;
        }
        d_prev2 = d_prev;
        d_prev = b.delta1;
        double* v = &t.nodes_[((static_cast<std::size_t>(i) * nu + j) * nx + k) * n_fields];
        // Logarithms: all four are positive on the stable branch and close to power laws of
        // u* and r (V* ∝ u*^-2 at contact), which cubic interpolation in ln u* then follows
        // almost exactly.
        v[force_f] = std::log(b.force);
        v[volume_f] = std::log(b.volume);
        v[delta1_f] = std::log(b.delta1);
        v[delta2_f] = std::log(b.delta2);
      }
    }
  }
  for (int i = 0; i < nr; ++i) {
    const Missing& f = missing[i];
    if (f.j < 0) continue;
    std::ostringstream m;
    m << "bridge table: no bridge at the node r = " << t.node_r(i) << ", u* = " << t.node_u(f.j)
      << ", θ = " << spec.contact_angle / deg << "°";
    if (f.k < 0)
      m << " (the exact solver finds no rupture)";
    else
      m << ", S* = " << f.separation << " (no bridge on the stable branch there)";
    m << ": outside the domain the table can cover";
    throw std::invalid_argument(m.str());
  }
  t.build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

BridgeTable BridgeTable::from_arrays(const TableSpec& spec, std::vector<double> rupture,
                                     std::vector<double> nodes, int unreachable) {
  if (auto m = spec.validate(); !m.empty()) throw std::invalid_argument(m);
  const std::size_t nru = static_cast<std::size_t>(spec.n_r) * spec.n_u;
  if (rupture.size() != nru || nodes.size() != nru * spec.n_xi * n_fields)
    throw std::invalid_argument("bridge table arrays do not match the table's grid sizes");
  for (double v : rupture)
    if (!std::isfinite(v))
      throw std::invalid_argument("bridge table holds a non-finite rupture separation");
  for (double v : nodes)
    if (!std::isfinite(v))
      throw std::invalid_argument("bridge table holds a non-finite node value");
  if (unreachable != 0)
    throw std::invalid_argument("bridge table holds " + std::to_string(unreachable) +
                                " nodes without a bridge (placeholders): rebuild it");
  BridgeTable t;
  t.spec_ = spec;
  t.rupture_ = std::move(rupture);
  t.nodes_ = std::move(nodes);
  return t;
}

BridgeTable::Stencil BridgeTable::stencil(double x, double x0, double dx, int n) noexcept {
  Stencil s;
  if (n == 1) return s;
  const double tpos = std::clamp((x - x0) / dx, 0.0, static_cast<double>(n - 1));
  const int cell = std::min(static_cast<int>(tpos), n - 2);
  s.count = std::min(n, 4);
  s.first = std::clamp(cell - 1, 0, n - s.count);
  // Lagrange weights on nodes first .. first + count − 1 (cubic inside, lower order on tiny grids)
  for (int m = 0; m < s.count; ++m) {
    double w = 1.0;
    for (int l = 0; l < s.count; ++l)
      if (l != m) w *= (tpos - (s.first + l)) / static_cast<double>(m - l);
    s.w[m] = w;
  }
  return s;
}

BridgeTable::Stencil BridgeTable::r_stencil(double r) const noexcept {
  if (spec_.n_r == 1) return {};
  const double l0 = std::log(spec_.r_min);
  return stencil(std::log(r), l0, (std::log(spec_.r_max) - l0) / (spec_.n_r - 1), spec_.n_r);
}

BridgeTable::Stencil BridgeTable::u_stencil(double u) const noexcept {
  if (spec_.n_u == 1) return {};
  const double l0 = std::log(spec_.u_min);
  return stencil(std::log(std::max(u, 1e-300)), l0, (std::log(spec_.u_max) - l0) / (spec_.n_u - 1),
                 spec_.n_u);
}

bool BridgeTable::covers(double r, double u) const noexcept {
  const double slack = 1e-12;
  return r >= spec_.r_min * (1 - slack) && r <= spec_.r_max * (1 + slack) &&
         u >= spec_.u_min * (1 - slack) && u <= spec_.u_max * (1 + slack);
}

double BridgeTable::rupture_separation(double r, double u) const noexcept {
  return rupture_at(r_stencil(r), u_stencil(u));
}

BridgeTable::Stencil BridgeTable::xi_stencil(double S, double s_rup) const noexcept {
  const double xi = std::sqrt(1.0 - std::max(S, 0.0) / s_rup); // Un <= 0 uses the contact value
  return stencil(xi, 0.0, 1.0 / (spec_.n_xi - 1), spec_.n_xi);
}

double BridgeTable::rupture_at(const Stencil& sr, const Stencil& su) const noexcept {
  double s = 0.0; // ln S*_rup
  for (int a = 0; a < sr.count; ++a)
    for (int b = 0; b < su.count; ++b)
      s += sr.w[a] * su.w[b] *
           rupture_[static_cast<std::size_t>(sr.first + a) * spec_.n_u + su.first + b];
  return std::exp(s);
}

bool BridgeTable::locate(double r, double u, double S, Stencil& sr, Stencil& su,
                         Stencil& sx) const noexcept {
  sr = r_stencil(r);
  su = u_stencil(u);
  const double s_rup = rupture_at(sr, su);
  if (!(S <= s_rup)) return false; // beyond the (interpolated) rupture edge
  sx = xi_stencil(S, s_rup);
  return true;
}

TableBridge BridgeTable::at(double r, double u, double S) const noexcept {
  TableBridge out;
  Stencil sr, su, sx;
  if (!locate(r, u, S, sr, su, sx)) return out;
  double acc[n_fields] = {0.0, 0.0, 0.0, 0.0};
  for (int a = 0; a < sr.count; ++a)
    for (int b = 0; b < su.count; ++b) {
      const double wab = sr.w[a] * su.w[b];
      const double* base = node_fields(sr.first + a, su.first + b, sx.first);
      for (int c = 0; c < sx.count; ++c) {
        const double w = wab * sx.w[c];
        for (int f = 0; f < n_fields; ++f) acc[f] += w * base[c * n_fields + f];
      }
    }
  out.exists = true;
  out.force = std::exp(acc[force_f]);
  out.volume = std::exp(acc[volume_f]);
  out.delta1 = std::exp(acc[delta1_f]);
  out.delta2 = std::exp(acc[delta2_f]);
  return out;
}

double BridgeTable::force_at(double r, double u, double S) const noexcept {
  Stencil sr, su, sx;
  if (!locate(r, u, S, sr, su, sx)) return -1.0;
  double acc = 0.0;
  for (int a = 0; a < sr.count; ++a)
    for (int b = 0; b < su.count; ++b) {
      const double wab = sr.w[a] * su.w[b];
      const double* base = node_fields(sr.first + a, su.first + b, sx.first);
      for (int c = 0; c < sx.count; ++c) acc += wab * sx.w[c] * base[c * n_fields + force_f];
    }
  return std::exp(acc);
}

double BridgeTable::force_at(double r, double u, double s_rup, double S,
                             ForceWindow& w) const noexcept {
  if (!(S <= s_rup)) return -1.0; // beyond the (interpolated) rupture edge, as in locate()
  const Stencil sx = xi_stencil(S, s_rup);
  if (sx.first != w.first) { // ξ left the window's cell: contract the (r, u*) stencils again
    const Stencil sr = r_stencil(r), su = u_stencil(u);
    for (double& g : w.ln_force) g = 0.0;
    for (int a = 0; a < sr.count; ++a)
      for (int b = 0; b < su.count; ++b) {
        const double wab = sr.w[a] * su.w[b];
        const double* base = node_fields(sr.first + a, su.first + b, sx.first);
        for (int c = 0; c < sx.count; ++c) w.ln_force[c] += wab * base[c * n_fields + force_f];
      }
    w.first = sx.first;
  }
  double acc = 0.0;
  for (int c = 0; c < sx.count; ++c) acc += sx.w[c] * w.ln_force[c];
  return std::exp(acc);
}

TableError BridgeTable::measure_error(int samples, unsigned seed) const {
  TableError e;
  std::vector<double> ef(samples, -1.0), ev(samples, -1.0), er(samples, 0.0), ed(samples, 0.0);
  std::vector<int> mismatch(samples, 0);
  // Points drawn up front so the result does not depend on the thread count.
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> pr(samples), pu(samples), ps(samples);
  for (int n = 0; n < samples; ++n) {
    pr[n] =
        std::exp(std::log(spec_.r_min) + U(gen) * (std::log(spec_.r_max) - std::log(spec_.r_min)));
    pu[n] = spec_.n_u == 1 ? spec_.u_min
                           : std::exp(std::log(spec_.u_min) +
                                      U(gen) * (std::log(spec_.u_max) - std::log(spec_.u_min)));
    ps[n] = U(gen);
  }
#pragma omp parallel for schedule(dynamic, 4)
  for (int n = 0; n < samples; ++n) {
    const ExactSolver s({pr[n], pu[n], spec_.contact_angle}, {1e-10, 20000});
    const Rupture& rup = s.rupture();
    if (!rup.exists) continue;
    const double S = ps[n] * rup.separation;
    const double s_tab = rupture_separation(pr[n], pu[n]);
    er[n] = std::fabs(s_tab - rup.separation) / rup.separation;
    const Bridge b = s.at_separation(S);
    const TableBridge tb = at(pr[n], pu[n], S);
    if (b.exists != tb.exists) {
      mismatch[n] = 1;
      continue;
    }
    if (!b.exists) continue;
    ef[n] = std::fabs(tb.force - b.force) / b.force;
    ev[n] = std::fabs(tb.volume - b.volume) / b.volume;
    ed[n] = std::max(std::fabs(tb.delta1 - b.delta1), std::fabs(tb.delta2 - b.delta2)) / deg;
  }
  std::vector<double> f, v;
  for (int n = 0; n < samples; ++n) {
    e.rupture_max = std::max(e.rupture_max, er[n]);
    e.edge_mismatches += mismatch[n];
    if (ef[n] < 0.0) continue;
    f.push_back(ef[n]);
    v.push_back(ev[n]);
    e.delta_max_deg = std::max(e.delta_max_deg, ed[n]);
  }
  e.samples = static_cast<int>(f.size());
  auto median = [](std::vector<double> x) {
    if (x.empty()) return 0.0;
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return x[x.size() / 2];
  };
  if (!f.empty()) {
    e.force_max = *std::max_element(f.begin(), f.end());
    e.volume_max = *std::max_element(v.begin(), v.end());
    e.force_median = median(f);
    e.volume_median = median(v);
  }
  return e;
}

} // namespace pendular::bridge
