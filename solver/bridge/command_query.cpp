// `pendular-solve bridge` query mode: one bridge from the chosen model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <ostream>

#include "bridge/command_support.hpp"
#include "bridge/exact_solver.hpp"
#include "bridge/lian_rupture.hpp"
#include "bridge/rabinovich.hpp"
#include "bridge/table.hpp"
#include "bridge/table_h5.hpp"
#include "bridge/toroidal.hpp"
#include "bridge/willett.hpp"

namespace pendular::bridge::command {

int run_query(const BridgeCommandOptions& o, std::ostream& out) {
  require(o.radius_given, "--radius-ratio is required");
  require(o.radius_ratio >= 1.0 && o.radius_ratio <= max_radius_ratio,
          "--radius-ratio " + num(o.radius_ratio) + " outside [1, 1000] (r = R2/R1 >= 1)");
  require(o.contact_angle_deg >= 0.0 && o.contact_angle_deg < 90.0,
          "--contact-angle-deg " + num(o.contact_angle_deg) + " outside [0, 90)");
  require(o.tolerance >= 1e-14 && o.tolerance <= 1e-2,
          "--tolerance " + num(o.tolerance) + " outside [1e-14, 1e-2]");
  const int modes = (o.filling_given ? 1 : 0) + (o.rupture ? 1 : 0) + (o.volume_given ? 1 : 0) +
                    ((o.separation_given && !o.volume_given) ? 1 : 0);
  require(modes == 1, "give exactly one of --separation-star, --filling-angle-deg, --rupture, "
                      "or --volume-star with --separation-star");
  if (o.volume_given) {
    require(o.volume_star > 0.0 && std::isfinite(o.volume_star),
            "--volume-star " + num(o.volume_star) + " outside (0, inf)");
    require(o.separation_given, "--volume-star needs --separation-star");
  } else {
    require(o.suction_given, "--suction-star is required (except with --volume-star)");
    require(o.suction_star >= 0.0 && o.suction_star <= max_suction_star,
            "--suction-star " + num(o.suction_star) + " outside [0, 1e6]");
  }
  if (o.separation_given)
    require(std::isfinite(o.separation_star), "--separation-star must be a finite number");
  const double theta = o.contact_angle_deg * deg;
  const double r = o.radius_ratio;
  if (o.filling_given)
    require(o.filling_angle_deg > 0.0 && o.filling_angle_deg < 180.0 - 2.0 * o.contact_angle_deg,
            "--filling-angle-deg " + num(o.filling_angle_deg) + " outside (0, " +
                num(180.0 - 2.0 * o.contact_angle_deg) + ") (δ1 + δ2 < 180° − 2θ)");
  // Un <= 0: the bridge at contact (DESIGN.md, capillary law), reported with S* = 0.
  const double S = std::max(o.separation_star, 0.0);
  const SolverOptions so{o.tolerance, 20000};
  const std::string& m = o.model;
  Record rec;

  if (m == "exact" || m == "toroidal") {
    if (o.volume_given) {
      require(m == "exact", "--volume-star is answered by --model exact, willett-numeric, "
                            "willett-analytic or rabinovich");
      const VolumeInverse inv = solve_for_volume(r, theta, o.volume_star, S, so);
      std::optional<double> rup;
      if (inv.exists) rup = ExactSolver({r, inv.suction_star, theta}, so).rupture().separation;
      put_bridge(rec, inv.bridge, rup, inv.exists ? inv.suction_star : NAN, m, true);
      rec.str("branch", inv.exists ? (inv.stable_branch ? "stable" : "suction-unstable") : "none");
    } else {
      const BridgeCase bc{r, o.suction_star, theta};
      Bridge b;
      std::optional<double> rup;
      if (m == "exact") {
        const ExactSolver s(bc, so);
        rup = s.rupture().exists ? std::optional<double>(s.rupture().separation) : std::nullopt;
        std::vector<ProfilePoint> prof;
        auto* pp = o.profile_csv.empty() ? nullptr : &prof;
        if (o.filling_given)
          b = s.at_filling_angle(o.filling_angle_deg * deg, pp);
        else if (o.rupture)
          b = s.rupture().exists ? s.at_filling_angle(s.rupture().delta1, pp) : Bridge{};
        else {
          b = s.at_separation(S);
          if (pp && b.exists) s.at_filling_angle(b.delta1, pp);
        }
        if (pp) {
          std::ofstream f(o.profile_csv);
          if (!f) throw std::runtime_error("cannot write " + o.profile_csv);
          f << "s_star,x_star,y_star,psi_rad\n";
          char line[160];
          for (const auto& p : prof) {
            std::snprintf(line, sizeof line, "%.12g,%.12g,%.12g,%.12g\n", p.s, p.x, p.y, p.psi);
            f << line;
          }
        }
        put_bridge(rec, b, rup, o.suction_star, m, true);
        rec.num("first_integral_drift",
                b.exists ? std::optional<double>(b.first_integral_drift) : std::nullopt);
      } else {
        const ToroidalModel t(bc);
        rup = t.rupture().exists ? std::optional<double>(t.rupture().separation) : std::nullopt;
        if (o.filling_given)
          b = t(o.filling_angle_deg * deg);
        else if (o.rupture)
          b = t.rupture().bridge;
        else
          b = t.at_separation(S);
        put_bridge(rec, b, rup, o.suction_star, m, true);
      }
    }
  } else if (m == "table") {
    require(!o.filling_given && !o.volume_given,
            "--model table answers --separation-star and --rupture only");
    // A table covers one contact angle, within [0, max_table_contact_angle_deg]; beyond it
    // the nodes would have no bridge to hold, so the question is refused, not answered.
    require(o.contact_angle_deg <= max_table_contact_angle_deg,
            "--contact-angle-deg " + num(o.contact_angle_deg) + " outside the table's range [0, " +
                num(max_table_contact_angle_deg) + "] (--model table; --model exact takes θ < 90)");
    BridgeTable tab;
    if (!o.table_file.empty()) {
      tab = load_table(o.table_file);
      const double stored = tab.spec().contact_angle / deg;
      require(std::fabs(stored - o.contact_angle_deg) <= 1e-9 * std::max(1.0, stored),
              "--contact-angle-deg " + num(o.contact_angle_deg) + " is not the stored table's " +
                  num(stored) + " (" + o.table_file + ")");
    } else {
      // The table a DEM run would use around this pair: r in [1, max(2, r)], u* within a
      // factor √2 either side (a radius range of 2), default resolution.
      TableSpec sp;
      sp.contact_angle = theta;
      sp.r_max = std::max(2.0, r);
      sp.n_r = 1 + static_cast<int>(std::ceil(13.0 * std::log(sp.r_max)));
      if (o.suction_star > 0.0) {
        sp.u_min = o.suction_star / std::sqrt(2.0);
        sp.u_max = o.suction_star * std::sqrt(2.0);
        sp.n_u = 5;
      } else {
        sp.u_min = sp.u_max = 0.0;
        sp.n_u = 1;
      }
      tab = BridgeTable::build(sp);
    }
    require(tab.covers(r, o.suction_star),
            "--radius-ratio/--suction-star outside the table's range");
    const double rup = tab.rupture_separation(r, o.suction_star);
    const TableBridge tb = tab.at(r, o.suction_star, o.rupture ? rup : S);
    Bridge b;
    b.exists = tb.exists;
    b.status = tb.exists ? BridgeStatus::ok : BridgeStatus::beyond_rupture;
    b.force = tb.force;
    b.volume = tb.volume;
    b.delta1 = tb.delta1;
    b.delta2 = tb.delta2;
    b.separation = o.rupture ? rup : S;
    put_bridge(rec, b, rup, o.suction_star, m, true, false); // the table stores no neck radius
  } else if (m == "willett-numeric" || m == "willett-analytic" || m == "rabinovich") {
    require(!o.filling_given,
            "--model " + m + " is volume-controlled and has no filling-angle query");
    // Volume: given, or that of the suction-controlled bridge (at S, or at contact for
    // --rupture: the meniscus forms at contact and keeps its volume as it stretches).
    double V = o.volume_star;
    double u = o.volume_given ? NAN : o.suction_star;
    if (!o.volume_given) {
      const ExactSolver s({r, o.suction_star, theta}, so);
      const Bridge e = o.rupture ? s.at_contact() : s.at_separation(S);
      if (!e.exists) {
        Bridge none;
        none.status = e.status;
        put_bridge(rec, none, std::nullopt, u, m, false);
        rec.print(out, o.json);
        return 0;
      }
      V = e.volume;
    }
    const VolumeCase vc{r, theta, V};
    const double Sc = (m == "willett-numeric" || m == "willett-analytic")
                          ? willett_rupture_separation(vc)
                          : lian_rupture_separation(vc);
    const double Sq = o.rupture ? Sc : S;
    Bridge b;
    b.exists = Sq <= Sc;
    b.status = b.exists ? BridgeStatus::ok : BridgeStatus::beyond_rupture;
    if (b.exists) {
      b.volume = V;
      b.separation = o.rupture ? Sc : S;
      b.force = m == "willett-numeric"    ? willett_numeric_force(vc, Sq)
                : m == "willett-analytic" ? willett_analytic_force(vc, Sq)
                                          : rabinovich_force(vc, Sq);
    }
    put_bridge(rec, b, Sc, u, m, false);
  } else {
    throw InvalidInput("--model " + m +
                       " not one of exact, table, toroidal, willett-numeric, willett-analytic, "
                       "rabinovich");
  }
  rec.num("radius_ratio", r);
  rec.num("contact_angle_deg", o.contact_angle_deg);
  rec.print(out, o.json);
  return 0;
}

} // namespace pendular::bridge::command
