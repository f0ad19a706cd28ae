#include "bridge/capillary_table.hpp"
#include "bridge/toroidal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bridge/exact_solver.hpp"

namespace pendular::bridge {

std::string CapillaryConditions::validate() const {
  std::ostringstream m;
  if (!(suction >= 0.0 && std::isfinite(suction)))
    m << "suction Δu = " << suction << " Pa outside [0, ∞)";
  else if (!(surface_tension > 0.0 && std::isfinite(surface_tension)))
    m << "surface tension γ = " << surface_tension << " N/m outside (0, ∞)";
  else if (!(contact_angle >= 0.0 && contact_angle < 0.5 * pi))
    m << "contact angle θ = " << contact_angle / deg << "° outside [0°, 90°)";
  return m.str();
}

namespace {

TableSpec spec_for(const CapillaryConditions& c, double rmin, double rmax,
                   const CapillaryResolution& res) {
  TableSpec s;
  s.contact_angle = c.contact_angle;
  s.r_min = 1.0;
  s.r_max = rmax / rmin;
  // nodes: 1 + ceil(range / largest spacing), at least 4 for cubic interpolation
  // (capped so that absurd spacings reach TableSpec::validate as "too many nodes", not UB)
  auto nodes = [](double range, double h) {
    return std::max(4, 1 + static_cast<int>(std::min(1e6, std::ceil(range / h - 1e-9))));
  };
  s.n_r = s.r_max > 1.0 ? nodes(std::log(s.r_max), res.max_ln_r_spacing) : 1;
  s.u_min = c.suction * rmin / c.surface_tension; // u* = Δu R2/γ for the smallest R2
  s.u_max = c.suction * rmax / c.surface_tension;
  s.n_u = s.u_max > s.u_min ? nodes(std::log(s.u_max / s.u_min), res.max_ln_u_spacing) : 1;
  s.n_xi = res.n_xi;
  s.solver.tolerance = res.node_tolerance;
  return s;
}

void check_range(double rmin, double rmax) {
  if (!(rmin > 0.0 && rmax >= rmin && std::isfinite(rmax)))
    throw std::invalid_argument("radius range [" + std::to_string(rmin) + ", " +
                                std::to_string(rmax) + "] m must satisfy 0 < R_min <= R_max");
  if (rmax / rmin > max_radius_ratio)
    throw std::invalid_argument("radius range R_max/R_min = " + std::to_string(rmax / rmin) +
                                " exceeds the largest radius ratio " +
                                std::to_string(max_radius_ratio));
}

} // namespace

CapillaryTable CapillaryTable::build(const CapillaryConditions& c, double rmin, double rmax,
                                     const CapillaryResolution& res) {
  if (auto m = c.validate(); !m.empty()) throw std::invalid_argument(m);
  check_range(rmin, rmax);
  if (!(res.max_ln_r_spacing > 0.0 && res.max_ln_u_spacing > 0.0))
    throw std::invalid_argument("table resolution: node spacings must be > 0");
  CapillaryTable t;
  t.cond_ = c;
  t.rmin_ = rmin;
  t.rmax_ = rmax;
  t.table_ = BridgeTable::build(spec_for(c, rmin, rmax, res));
  return t;
}

CapillaryTable CapillaryTable::solved(const CapillaryConditions& c, double rmin, double rmax,
                                      BridgeModel model) {
  if (auto m = c.validate(); !m.empty()) throw std::invalid_argument(m);
  check_range(rmin, rmax);
  if (model == BridgeModel::table)
    throw std::invalid_argument("CapillaryTable::solved: the table model is built, not solved");
  CapillaryTable t;
  t.cond_ = c;
  t.rmin_ = rmin;
  t.rmax_ = rmax;
  t.model_ = model;
  return t;
}

CapillaryTable CapillaryTable::from_table(const CapillaryConditions& c, double rmin, double rmax,
                                          BridgeTable table) {
  if (auto m = c.validate(); !m.empty()) throw std::invalid_argument(m);
  check_range(rmin, rmax);
  const TableSpec& s = table.spec();
  const double u0 = c.suction * rmin / c.surface_tension, u1 = c.suction * rmax / c.surface_tension;
  if (std::fabs(s.contact_angle - c.contact_angle) > 1e-12 || !table.covers(1.0, u0) ||
      !table.covers(rmax / rmin, u1))
    throw std::invalid_argument("stored bridge table does not cover these conditions and radii");
  CapillaryTable t;
  t.cond_ = c;
  t.rmin_ = rmin;
  t.rmax_ = rmax;
  t.table_ = std::move(table);
  return t;
}

bool CapillaryTable::covers(double Ra, double Rb) const noexcept {
  if (model_ != BridgeModel::table) return false;
  const double lo = std::min(Ra, Rb), hi = std::max(Ra, Rb);
  return lo >= rmin_ * (1 - 1e-12) && hi <= rmax_ * (1 + 1e-12);
}

PairBridge CapillaryTable::exact(double Ra, double Rb, double Un) const noexcept {
  fallbacks_.fetch_add(1, std::memory_order_relaxed);
  PairBridge p;
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  const BridgeCase bc{R2 / R1, cond_.suction * R2 / cond_.surface_tension, cond_.contact_angle};
  if (!validate(bc).empty() || !(R1 > 0.0)) return p;
  const double S = std::max(Un, 0.0) / R2;
  const Bridge b = model_ == BridgeModel::toroidal
                       ? ToroidalModel(bc).at_separation(S)
                       : ExactSolver(bc, {1e-10, 20000}).at_separation(S);
  if (!b.exists) return p;
  p.exists = true;
  p.force = 2.0 * pi * cond_.surface_tension * R2 * b.force;
  p.volume = R2 * R2 * R2 * b.volume;
  p.delta_a = Ra <= Rb ? b.delta1 : b.delta2;
  p.delta_b = Ra <= Rb ? b.delta2 : b.delta1;
  return p;
}

double CapillaryTable::rupture_separation(double Ra, double Rb) const noexcept {
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  if (!covers(Ra, Rb)) {
    fallbacks_.fetch_add(1, std::memory_order_relaxed);
    const BridgeCase bc{R2 / R1, cond_.suction * R2 / cond_.surface_tension, cond_.contact_angle};
    if (!validate(bc).empty() || !(R1 > 0.0)) return 0.0;
    const Rupture rup = model_ == BridgeModel::toroidal ? ToroidalModel(bc).rupture()
                                                        : ExactSolver(bc, {1e-10, 20000}).rupture();
    return rup.exists ? rup.separation * R2 : 0.0;
  }
  return R2 * table_.rupture_separation(R2 / R1, cond_.suction * R2 / cond_.surface_tension);
}

double CapillaryTable::max_rupture_separation() const noexcept {
  // Un_rup = R2·S*_rup(r, u*(R2)): scan pairs over the radius range (S*_rup falls with r and
  // u*, but R2 grows, so the maximum is not at a known corner), with a margin for the
  // interpolation between scan points.
  double m = 0.0;
  constexpr int n = 24;
  for (int i = 0; i <= n; ++i)
    for (int j = i; j <= n; ++j) {
      const double Ra = rmin_ * std::pow(rmax_ / rmin_, static_cast<double>(i) / n);
      const double Rb = rmin_ * std::pow(rmax_ / rmin_, static_cast<double>(j) / n);
      m = std::max(m, rupture_separation(Ra, Rb));
    }
  return m * 1.01;
}

PairBridge CapillaryTable::at(double Ra, double Rb, double Un) const noexcept {
  if (!covers(Ra, Rb)) return exact(Ra, Rb, Un);
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  // Dimensionless by the larger radius (DESIGN.md): r = R2/R1, u* = Δu R2/γ, S* = Un/R2
  const TableBridge b = table_.at(R2 / R1, cond_.suction * R2 / cond_.surface_tension, Un / R2);
  PairBridge p;
  if (!b.exists) return p;
  p.exists = true;
  p.force = 2.0 * pi * cond_.surface_tension * R2 * b.force; // F = 2πγR2·F*
  p.volume = R2 * R2 * R2 * b.volume;                        // V = R2³·V*
  p.delta_a = Ra <= Rb ? b.delta1 : b.delta2;                // δ1 belongs to the smaller sphere
  p.delta_b = Ra <= Rb ? b.delta2 : b.delta1;
  return p;
}

double CapillaryTable::force(double Ra, double Rb, double Un) const noexcept {
  if (!covers(Ra, Rb)) {
    const PairBridge b = exact(Ra, Rb, Un);
    return b.exists ? b.force : -1.0;
  }
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  const double f = table_.force_at(R2 / R1, cond_.suction * R2 / cond_.surface_tension, Un / R2);
  return f < 0.0 ? -1.0 : 2.0 * pi * cond_.surface_tension * R2 * f; // F = 2πγR2·F*
}

void CapillaryTable::fill_profile(double Ra, double Rb, MeniscusProfile& p) const noexcept {
  p = MeniscusProfile{};
  const double R1 = std::min(Ra, Rb), R2 = std::max(Ra, Rb);
  p.R2 = R2;
  if (!covers(Ra, Rb) || !(R2 > 0.0)) {
    p.s_rup = -1.0;
    return;
  }
  // The same r, u* and S*_rup as force(Ra, Rb, Un) computes at every call.
  const double r = R2 / R1, u = cond_.suction * R2 / cond_.surface_tension;
  p.s_rup = table_.rupture_separation(r, u);
  const double f0 = table_.force_at(r, u, p.s_rup, 0.0, p.window);
  p.contact_force = f0 < 0.0 ? -1.0 : 2.0 * pi * cond_.surface_tension * R2 * f0;
}

double CapillaryTable::force(double Ra, double Rb, double Un, MeniscusProfile& p) const noexcept {
  if (!(p.R2 > 0.0)) fill_profile(Ra, Rb, p);
  if (p.s_rup < 0.0) return force(Ra, Rb, Un); // outside the radius range
  if (Un <= 0.0) return p.contact_force;       // S* <= 0: the value at contact (ξ = 1)
  const double R2 = p.R2, R1 = std::min(Ra, Rb);
  const double f = table_.force_at(R2 / R1, cond_.suction * R2 / cond_.surface_tension, p.s_rup,
                                   Un / R2, p.window);
  return f < 0.0 ? -1.0 : 2.0 * pi * cond_.surface_tension * R2 * f; // F = 2πγR2·F*
}

} // namespace pendular::bridge
