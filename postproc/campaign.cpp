#include "postproc/campaign.hpp"
#include "postproc/errors.hpp"
#include "postproc/tables.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace pendular::post {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Scholtès et al. (2009), section 3.2: at Δu = 20 kPa, c_drying/c_wetting = 1.3 against
// K_m^drying/K_m^wetting at the q-peak = 7.4/5.5 = 1.34.
constexpr double kPaperCRatio = 1.3, kPaperKmRatio = 1.34, kPaperSuction = 20e3;

bool group_less(const GroupKey& a, const GroupKey& b) {
  if (a.state != b.state) return a.state == "dry";
  if (a.branch != b.branch) return a.branch < b.branch;
  return a.suction < b.suction;
}

double se_or_nan(bool has, double se) {
  return has ? se : nan;
}

// R = a/b with first-order (delta-method) standard error for independent a, b.
std::pair<double, double> ratio(double a, double sa, double b, double sb) {
  const double r = a / b;
  return {r, std::abs(r) * std::sqrt((sa / a) * (sa / a) + (sb / b) * (sb / b))};
}

double se_of_mean(const Stat& s) {
  return s.n >= 2 ? s.sd / std::sqrt(double(s.n)) : nan;
}

std::string join_messages(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

// --- Records (one per table row); column names carry units, see docs/post-processing.md.

Record run_record(const RunSummary& r) {
  return {{"run", r.path},
          {"label", r.key.label()},
          {"state", r.key.state},
          {"branch", r.key.branch},
          {"suction_Pa", r.key.suction},
          {"confinement_Pa", r.confinement},
          {"status", r.status},
          {"rows", r.rows},
          {"eps1_end", r.eps1_end},
          {"peak_found", r.peak_found},
          {"peak_row", r.peak_found ? double(r.peak_row) : nan},
          {"q_peak_Pa", r.q_peak},
          {"eps1_peak", r.eps1_peak},
          {"eps_v_peak", r.eps_v_peak},
          {"sigma1_Pa", r.sigma1_peak},
          {"sigma3_Pa", r.sigma3_peak},
          {"p_peak_Pa", r.p_peak},
          {"dilatancy_peak", r.dilatancy_peak},
          {"q_residual_Pa", r.q_residual},
          {"residual_rows", r.residual_rows},
          {"Sr_start_percent", r.sr_start},
          {"Sr_peak_percent", r.sr_peak},
          {"Km_start", r.km_start},
          {"Km_peak", r.km_peak},
          {"mean_Fcap_peak_N", r.fcap_peak}};
}

Record group_record(const Campaign& c, const GroupResult& g) {
  const bool fit = g.fit.has_value(), unc = fit && g.fit->has_uncertainty;
  const bool wet = g.key.state == "wet";
  return {{"label", g.key.label()},
          {"state", g.key.state},
          {"branch", g.key.branch},
          {"suction_Pa", g.key.suction},
          {"n_runs", g.runs.size()},
          {"n_peaks", g.peak_runs.size()},
          {"fit", g.fit_status},
          {"phi_deg", fit ? g.fit->phi_deg : nan},
          {"phi_se_deg", unc ? g.fit->phi_se_deg : nan},
          {"c_Pa", fit ? g.fit->c : nan},
          {"c_se_Pa", unc ? g.fit->c_se : nan},
          {"R2", fit ? g.fit->r_squared : nan},
          {"dof", fit ? double(g.fit->dof) : nan},
          {"dry_phi_deg", wet ? c.dry_phi_deg : nan},
          {"c_fixed_phi_Pa", g.fixed ? g.fixed->c : nan},
          {"c_fixed_phi_se_Pa", g.fixed ? se_or_nan(g.fixed->has_uncertainty, g.fixed->c_se) : nan},
          {"confinement_min_Pa", g.confinement_min},
          {"confinement_max_Pa", g.confinement_max},
          {"Sr_percent", g.sr_start.mean},
          {"Sr_sd_percent", g.sr_start.sd},
          {"Km_peak", g.km_peak.mean},
          {"Km_peak_sd", g.km_peak.sd},
          {"mean_Fcap_peak_N", g.fcap_peak.mean},
          {"mean_Fcap_peak_sd_N", g.fcap_peak.sd},
          {"message", join_messages(g.message, g.fixed_message)}};
}

} // namespace

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) {
    s.mean = s.sd = nan;
    return s;
  }
  for (double x : v) s.mean += x;
  s.mean /= double(s.n);
  if (s.n < 2) {
    s.sd = nan;
    return s;
  }
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / double(s.n - 1));
  return s;
}

Campaign analyse_campaign(std::vector<RunSummary> runs, const CampaignOptions& o) {
  if (runs.empty()) throw InputError("campaign: no runs given");
  std::map<std::string, std::string> seen; // canonical path → as given
  for (const RunSummary& r : runs) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(r.path, ec);
    const auto [it, added] = seen.emplace(ec ? r.path : canonical.string(), r.path);
    if (!added)
      throw InputError("campaign: run '" + r.path + "' is given twice" +
                       (it->second == r.path ? "" : " (also as '" + it->second + "')"));
  }
  Campaign c;
  c.options = o;
  c.runs = std::move(runs);

  // Groups by key; the order of the runs inside a group is the input order.
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const GroupKey& k = c.runs[i].key;
    auto it = std::find_if(c.groups.begin(), c.groups.end(),
                           [&](const GroupResult& g) { return g.key == k; });
    if (it == c.groups.end()) {
      c.groups.push_back({});
      c.groups.back().key = k;
      it = c.groups.end() - 1;
    }
    it->runs.push_back(i);
    if (c.runs[i].peak_found)
      it->peak_runs.push_back(i);
    else
      c.warnings.push_back("run '" + c.runs[i].path +
                           "' has no peak (still hardening at the end of the test, eps1 = " +
                           std::to_string(c.runs[i].eps1_end) + "); left out of its envelope");
  }
  std::stable_sort(
      c.groups.begin(), c.groups.end(),
      [](const GroupResult& a, const GroupResult& b) { return group_less(a.key, b.key); });

  for (GroupResult& g : c.groups) {
    std::vector<PeakState> states;
    std::vector<double> sr, km0, km, fc, conf;
    for (std::size_t i : g.runs) {
      conf.push_back(c.runs[i].confinement);
      if (g.key.state == "wet") sr.push_back(c.runs[i].sr_start), km0.push_back(c.runs[i].km_start);
    }
    for (std::size_t i : g.peak_runs) {
      const RunSummary& r = c.runs[i];
      states.push_back({r.sigma1_peak, r.sigma3_peak});
      if (g.key.state == "wet") km.push_back(r.km_peak), fc.push_back(r.fcap_peak);
    }
    g.confinement_min = *std::min_element(conf.begin(), conf.end());
    g.confinement_max = *std::max_element(conf.begin(), conf.end());
    g.sr_start = stat_of(sr), g.km_start = stat_of(km0), g.km_peak = stat_of(km),
    g.fcap_peak = stat_of(fc);
    if (states.size() >= 2 && g.confinement_min == g.confinement_max)
      c.warnings.push_back("group '" + g.key.label() + "': all runs at one confinement (" +
                           std::to_string(g.confinement_min) +
                           " Pa); its envelope rests on the scatter of the peaks alone");
    try {
      g.fit = fit_mohr_coulomb(states);
      g.fit_status = g.fit->has_uncertainty ? "least_squares" : "exact_two_points";
      if (!g.fit->has_uncertainty)
        g.message = "2 peak states: the line through them is exact, no standard error can be "
                    "estimated";
    } catch (const std::invalid_argument& e) {
      g.fit_status = "refused";
      g.message = e.what();
      c.warnings.push_back("group '" + g.key.label() + "': envelope refused: " + e.what());
    }
  }

  // The dry Φ for the wet groups' fixed-Φ cohesion.
  c.dry_phi_deg = nan;
  if (o.dry_phi_deg) {
    c.dry_phi_deg = *o.dry_phi_deg;
    c.dry_phi_source = "option --dry-phi";
  } else {
    const auto dry = std::find_if(c.groups.begin(), c.groups.end(),
                                  [](const GroupResult& g) { return g.key.state == "dry"; });
    if (dry == c.groups.end())
      c.dry_phi_source = "none: no dry group in the campaign";
    else if (!dry->fit)
      c.dry_phi_source = "none: the dry envelope was refused";
    else {
      c.dry_phi_deg = dry->fit->phi_deg;
      c.dry_phi_source = "dry group fit";
    }
  }
  for (GroupResult& g : c.groups) {
    if (g.key.state != "wet") continue;
    if (!std::isfinite(c.dry_phi_deg)) {
      g.fixed_message = "no fixed-Phi cohesion (dry Phi " + c.dry_phi_source + ")";
      continue;
    }
    std::vector<PeakState> states;
    for (std::size_t i : g.peak_runs)
      states.push_back({c.runs[i].sigma1_peak, c.runs[i].sigma3_peak});
    try {
      g.fixed = fit_cohesion_fixed_phi(states, c.dry_phi_deg);
    } catch (const std::invalid_argument& e) {
      g.fixed_message = std::string("fixed-Phi cohesion refused: ") + e.what();
    }
  }

  // Drying/wetting pairs at one suction.
  for (std::size_t d = 0; d < c.groups.size(); ++d)
    for (std::size_t w = 0; w < c.groups.size(); ++w)
      if (c.groups[d].key.state == "wet" && c.groups[d].key.branch == "drying" &&
          c.groups[w].key.branch == "wetting" && c.groups[w].key.suction == c.groups[d].key.suction)
        c.comparisons.push_back({c.groups[d].key.suction, d, w});
  return c;
}

std::vector<std::string> campaign_files() {
  return {"peaks.csv",         "envelopes.csv",       "envelope_points.csv", "cohesion_vs_Sr.csv",
          "Km_peak_vs_Sr.csv", "Fcap_peak_vs_Sr.csv", "drying_wetting.csv",  "campaign.json"};
}

void write_campaign(const Campaign& c, const std::filesystem::path& dir) {
  create_output_dir(dir);
  TableSet tables; // every table is built before the first file is written
  const auto add = [&](const std::string& table, Record r) { tables.add(table, std::move(r)); };

  for (const RunSummary& r : c.runs) add("peaks", run_record(r));
  for (const GroupResult& g : c.groups) {
    add("envelopes", group_record(c, g));
    for (std::size_t k = 0; k < g.peak_runs.size(); ++k) {
      const RunSummary& r = c.runs[g.peak_runs[k]];
      add("envelope_points", {{"label", g.key.label()},
                              {"run", r.path},
                              {"confinement_Pa", r.confinement},
                              {"sigma1_Pa", r.sigma1_peak},
                              {"sigma3_Pa", r.sigma3_peak},
                              {"s_Pa", 0.5 * (r.sigma1_peak + r.sigma3_peak)},
                              {"t_Pa", 0.5 * (r.sigma1_peak - r.sigma3_peak)},
                              {"residual_Pa", g.fit ? g.fit->residuals[k] : nan},
                              {"fixed_phi_residual_Pa", g.fixed ? g.fixed->residuals[k] : nan}});
    }
  }

  // Against Sr (the group's mean Sr at the start of the triaxial; 0 for the dry group),
  // sorted by branch then Sr so that a line per branch joins its points in order.
  std::vector<const GroupResult*> by_sr;
  for (const GroupResult& g : c.groups) by_sr.push_back(&g);
  const auto sr_of = [](const GroupResult* g) {
    return g->key.state == "dry" ? 0.0 : g->sr_start.mean;
  };
  std::stable_sort(by_sr.begin(), by_sr.end(), [&](const GroupResult* a, const GroupResult* b) {
    if (a->key.state != b->key.state) return a->key.state == "dry";
    if (a->key.branch != b->key.branch) return a->key.branch < b->key.branch;
    return sr_of(a) < sr_of(b);
  });
  for (const GroupResult* g : by_sr) {
    const bool fit = g->fit.has_value(), unc = fit && g->fit->has_uncertainty;
    const bool dry = g->key.state == "dry";
    add("cohesion_vs_Sr",
        {{"label", g->key.label()},
         {"state", g->key.state},
         {"branch", g->key.branch},
         {"suction_Pa", g->key.suction},
         {"Sr_percent", sr_of(g)},
         {"Sr_sd_percent", dry ? nan : g->sr_start.sd},
         {"n_peaks", g->peak_runs.size()},
         {"fit", g->fit_status},
         {"phi_deg", fit ? g->fit->phi_deg : nan},
         {"c_Pa", fit ? g->fit->c : nan},
         {"c_se_Pa", unc ? g->fit->c_se : nan},
         {"c_fixed_phi_Pa", g->fixed ? g->fixed->c : nan},
         {"c_fixed_phi_se_Pa",
          g->fixed ? se_or_nan(g->fixed->has_uncertainty, g->fixed->c_se) : nan}});
    if (dry) continue;
    add("Km_peak_vs_Sr", {{"label", g->key.label()},
                          {"branch", g->key.branch},
                          {"suction_Pa", g->key.suction},
                          {"Sr_percent", g->sr_start.mean},
                          {"Sr_sd_percent", g->sr_start.sd},
                          {"n_runs", g->runs.size()},
                          {"n_peaks", g->peak_runs.size()},
                          {"Km_start", g->km_start.mean},
                          {"Km_peak", g->km_peak.mean},
                          {"Km_peak_sd", g->km_peak.sd}});
    add("Fcap_peak_vs_Sr", {{"label", g->key.label()},
                            {"branch", g->key.branch},
                            {"suction_Pa", g->key.suction},
                            {"Sr_percent", g->sr_start.mean},
                            {"Sr_sd_percent", g->sr_start.sd},
                            {"n_peaks", g->peak_runs.size()},
                            {"mean_Fcap_peak_N", g->fcap_peak.mean},
                            {"mean_Fcap_peak_sd_N", g->fcap_peak.sd}});
  }

  for (const Comparison& k : c.comparisons) {
    const GroupResult &d = c.groups[k.drying], &w = c.groups[k.wetting];
    const auto c_of = [](const GroupResult& g) { return g.fit ? g.fit->c : nan; };
    const auto cse_of = [](const GroupResult& g) {
      return g.fit && g.fit->has_uncertainty ? g.fit->c_se : nan;
    };
    const auto cf_of = [](const GroupResult& g) { return g.fixed ? g.fixed->c : nan; };
    const auto cfse_of = [](const GroupResult& g) {
      return g.fixed && g.fixed->has_uncertainty ? g.fixed->c_se : nan;
    };
    const auto [cr, cr_se] = ratio(c_of(d), cse_of(d), c_of(w), cse_of(w));
    const auto [fr, fr_se] = ratio(cf_of(d), cfse_of(d), cf_of(w), cfse_of(w));
    const auto [kr, kr_se] =
        ratio(d.km_peak.mean, se_of_mean(d.km_peak), w.km_peak.mean, se_of_mean(w.km_peak));
    add("drying_wetting", {{"suction_Pa", k.suction},
                           {"Sr_drying_percent", d.sr_start.mean},
                           {"Sr_wetting_percent", w.sr_start.mean},
                           {"c_drying_Pa", c_of(d)},
                           {"c_drying_se_Pa", cse_of(d)},
                           {"c_wetting_Pa", c_of(w)},
                           {"c_wetting_se_Pa", cse_of(w)},
                           {"c_ratio", cr},
                           {"c_ratio_se", cr_se},
                           {"c_fixed_phi_drying_Pa", cf_of(d)},
                           {"c_fixed_phi_wetting_Pa", cf_of(w)},
                           {"c_fixed_phi_ratio", fr},
                           {"c_fixed_phi_ratio_se", fr_se},
                           {"Km_peak_drying", d.km_peak.mean},
                           {"Km_peak_wetting", w.km_peak.mean},
                           {"Km_peak_ratio", kr},
                           {"Km_peak_ratio_se", kr_se}});
  }
  // Headers of tables that may have no rows (a dry campaign has no wet tables).
  const std::map<std::string, std::vector<std::string>> empty_headers = {
      {"Km_peak_vs_Sr",
       {"label", "branch", "suction_Pa", "Sr_percent", "Sr_sd_percent", "n_runs", "n_peaks",
        "Km_start", "Km_peak", "Km_peak_sd"}},
      {"Fcap_peak_vs_Sr",
       {"label", "branch", "suction_Pa", "Sr_percent", "Sr_sd_percent", "n_peaks",
        "mean_Fcap_peak_N", "mean_Fcap_peak_sd_N"}},
      {"drying_wetting",
       {"suction_Pa", "Sr_drying_percent", "Sr_wetting_percent", "c_drying_Pa", "c_drying_se_Pa",
        "c_wetting_Pa", "c_wetting_se_Pa", "c_ratio", "c_ratio_se", "c_fixed_phi_drying_Pa",
        "c_fixed_phi_wetting_Pa", "c_fixed_phi_ratio", "c_fixed_phi_ratio_se", "Km_peak_drying",
        "Km_peak_wetting", "Km_peak_ratio", "Km_peak_ratio_se"}},
      {"envelope_points",
       {"label", "run", "confinement_Pa", "sigma1_Pa", "sigma3_Pa", "s_Pa", "t_Pa", "residual_Pa",
        "fixed_phi_residual_Pa"}}};
  for (const auto& [name, header] : empty_headers) tables.declare(name, header);

  std::string json = "{\n  \"format\": \"pendular-post campaign\",\n  \"format_version\": 1,\n";
  json += "  \"settings\": " +
          json_object({{"window_rows", c.options.run.window},
                       {"residual_fraction", c.options.run.residual_fraction},
                       {"dry_phi_deg", c.dry_phi_deg},
                       {"dry_phi_source", c.dry_phi_source},
                       {"Sr_percent", "group mean of Sr at the first row of the triaxial stage"}},
                      2) +
          ",\n";
  json += "  \"paper_reference\": " +
          json_object({{"source", "Scholtes et al. 2009, section 3.2"},
                       {"suction_Pa", kPaperSuction},
                       {"c_ratio", kPaperCRatio},
                       {"Km_peak_ratio", kPaperKmRatio}},
                      2) +
          ",\n";
  std::vector<std::string> files = campaign_files();
  for (const std::string& f : files) {
    if (f == "campaign.json") continue;
    const std::string name = f.substr(0, f.size() - 4);
    json += "  " + json_string(name) + ": [";
    const auto& rows = tables.rows(name);
    for (std::size_t i = 0; i < rows.size(); ++i) json += (i ? ", " : "") + json_object(rows[i], 4);
    json += "],\n";
  }
  json += "  \"warnings\": [";
  for (std::size_t i = 0; i < c.warnings.size(); ++i)
    json += (i ? ",\n    " : "\n    ") + json_string(c.warnings[i]);
  json += c.warnings.empty() ? "]\n}\n" : "\n  ]\n}\n";

  for (const std::string& f : files) {
    if (f == "campaign.json") continue;
    const std::string name = f.substr(0, f.size() - 4);
    write_atomically(dir / f, tables.csv(name));
  }
  write_atomically(dir / "campaign.json", json);
}

} // namespace pendular::post
