#include "postproc/accuracy.hpp"
#include "postproc/errors.hpp"
#include "postproc/tables.hpp"
#include "runfile/run_reader.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <tuple>

namespace pendular::post {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double kFloorChange = 1e-4; // a relative time-step change below this is no knob

double number_of(const std::string& text, const std::string& key) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError("scene key '" + key + "' = '" + text + "' is not a number");
}

std::string unquoted(const std::string& s) {
  return s.size() >= 2 && s.front() == '"' && s.back() == '"' ? s.substr(1, s.size() - 2) : s;
}

// Keys that change what is recorded or where the run stops, not what is simulated up to
// there, never make a knob: [output] (the state is bitwise the same for any series
// interval), engine.max_steps and loading.max_axial_strain (a run is the same up to its
// end; a shorter one has the start quantities and, if its peak came, the peak ones).
bool truncation_or_output(const std::string& k) {
  return k.rfind("output.", 0) == 0 || k == "engine.max_steps" || k == "loading.max_axial_strain";
}

std::vector<std::string> differing_keys(const AccuracyRun& a, const AccuracyRun& ref) {
  std::set<std::string> keys;
  for (const auto& [k, v] : a.scene)
    if (!ref.scene.count(k) || ref.scene.at(k) != v) keys.insert(k);
  for (const auto& [k, v] : ref.scene)
    if (!a.scene.count(k)) keys.insert(k);
  std::erase_if(keys, truncation_or_output);
  return {keys.begin(), keys.end()};
}

bool subset_of(const std::vector<std::string>& keys, std::initializer_list<const char*> allowed) {
  return std::all_of(keys.begin(), keys.end(), [&](const std::string& k) {
    return std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; });
  });
}

std::string key_values(const AccuracyRun& r, const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys)
    s += (s.empty() ? "" : ", ") + k + "=" + (r.scene.count(k) ? r.scene.at(k) : "(none)");
  return s;
}

double inertial_number(const AccuracyRun& r) {
  const auto at = [&](const char* k) {
    if (!r.scene.count(k))
      throw InputError("'" + r.summary.path + "' scene has no key '" + k + "'");
    return number_of(r.scene.at(k), k);
  };
  const double d = at("particles.radius_min") + at("particles.radius_max");
  return at("loading.strain_rate") * d *
         std::sqrt(at("particles.density") / at("loading.confinement"));
}

// Where one run sits in the study: its knob and value (empty knob: envelope member only).
struct Placement {
  std::string knob, value;
  double x = nan;
  std::string envelope_settings; // set when the confinement differs
  bool envelope_member = false;
};

Placement place(const AccuracyRun& r, const AccuracyRun& ref) {
  std::vector<std::string> keys = differing_keys(r, ref);
  Placement p;
  const auto confinement = std::find(keys.begin(), keys.end(), "loading.confinement");
  if (confinement != keys.end()) {
    keys.erase(confinement);
    p.envelope_member = true;
    p.envelope_settings = keys.empty() ? "reference" : key_values(r, keys);
    return p;
  }
  const auto num = [&](const char* k) { return number_of(r.scene.at(k), k); };
  if (keys.empty()) {
    p.knob = "reference";
  } else if (keys == std::vector<std::string>{"engine.timestep_safety"}) {
    const double v = num("engine.timestep_safety"), v0 = number_of(ref.scene.at(keys[0]), keys[0]);
    const bool floor = std::abs(v - v0) < kFloorChange * v0;
    p.knob = floor ? "floor" : "timestep_safety";
    p.value = floor ? "perturbed" : r.scene.at(keys[0]);
    p.x = floor ? nan : v;
  } else if (keys == std::vector<std::string>{"loading.strain_rate"}) {
    p.knob = "inertial_number";
    p.x = inertial_number(r);
    char s[32];
    std::snprintf(s, sizeof s, "%.3g", p.x);
    p.value = s;
  } else if (keys == std::vector<std::string>{"engine.damping"}) {
    p.knob = "damping";
    p.value = r.scene.at(keys[0]);
    p.x = num("engine.damping");
  } else if (keys == std::vector<std::string>{"engine.skin_ratio"}) {
    p.knob = "skin_ratio";
    p.value = r.scene.at(keys[0]);
    p.x = num("engine.skin_ratio");
  } else if (subset_of(keys, {"capillary.model", "capillary.table_refinement"})) {
    p.knob = "capillary_model";
    const std::string model = unquoted(r.scene.at("capillary.model"));
    if (model == "table") {
      p.x = num("capillary.table_refinement");
      p.value = "table x" + r.scene.at("capillary.table_refinement");
    } else {
      p.value = model;
    }
  } else if (subset_of(keys, {"particles.count", "particles.seed"})) {
    p.knob = "sample_size";
    p.x = num("particles.count");
    p.value = "N=" + r.scene.at("particles.count");
  } else {
    p.knob = "settings";
    p.value = key_values(r, keys);
  }
  return p;
}

// The reference's own value on a knob's axis (its point on every axis).
std::pair<std::string, double> reference_value(const std::string& knob, const AccuracyRun& ref) {
  const auto raw = [&](const char* k) { return ref.scene.count(k) ? ref.scene.at(k) : ""; };
  const auto num = [&](const char* k) { return number_of(raw(k), k); };
  if (knob == "timestep_safety")
    return {raw("engine.timestep_safety"), num("engine.timestep_safety")};
  if (knob == "floor") return {"perturbed", nan};
  if (knob == "damping") return {raw("engine.damping"), num("engine.damping")};
  if (knob == "skin_ratio") return {raw("engine.skin_ratio"), num("engine.skin_ratio")};
  if (knob == "sample_size") return {"N=" + raw("particles.count"), num("particles.count")};
  if (knob == "inertial_number") {
    char s[32];
    std::snprintf(s, sizeof s, "%.3g", inertial_number(ref));
    return {s, inertial_number(ref)};
  }
  if (knob == "capillary_model") {
    if (unquoted(raw("capillary.model")) != "table") return {unquoted(raw("capillary.model")), nan};
    return {"table x" + raw("capillary.table_refinement"), num("capillary.table_refinement")};
  }
  return {"reference", nan};
}

// Knobs whose results converge towards one end of their axis: (knob, the end is the
// largest value). The capillary model's end is the finest table (toroidal, exact: no x).
const std::vector<std::pair<std::string, bool>>& converged_ends() {
  static const std::vector<std::pair<std::string, bool>> e = {{"timestep_safety", false},
                                                              {"inertial_number", false},
                                                              {"sample_size", true},
                                                              {"capillary_model", true}};
  return e;
}

bool applies(const AccuracyQuantity& q, const std::string& state) {
  return !q.wet_only || state == "wet";
}

// The reference value of each quantity: the reference run's.
std::vector<double> values_of(const RunSummary& r) {
  std::vector<double> v;
  for (const AccuracyQuantity& q : accuracy_quantities()) v.push_back(r.*q.member);
  return v;
}

void reduce(KnobPoint& pt, const AccuracyStudy& s, const std::vector<double>& ref) {
  const auto& qs = accuracy_quantities();
  double wall = 0.0;
  pt.without_peak = 0;
  for (std::size_t i : pt.runs) {
    wall += s.runs[i].wall_seconds;
    if (!s.runs[i].summary.peak_found) ++pt.without_peak;
  }
  pt.wall_seconds = wall / double(pt.runs.size());
  pt.values.clear();
  pt.errors.clear();
  for (const AccuracyQuantity& q : qs) {
    std::vector<double> v;
    double worst = 0.0;
    const double r0 = ref[std::size_t(&q - qs.data())];
    for (std::size_t i : pt.runs) {
      const RunSummary& r = s.runs[i].summary;
      if (!r.peak_found && q.member != &RunSummary::sr_start && q.member != &RunSummary::km_start)
        continue;
      v.push_back(r.*q.member);
      worst = std::max(worst, std::abs(r.*q.member - r0) / std::abs(r0));
    }
    const Stat st = stat_of(v);
    pt.values.push_back(st);
    if (!applies(q, pt.state) || v.empty() || !std::isfinite(r0) || r0 == 0.0)
      pt.errors.push_back(nan);
    else if (pt.knob == "floor")
      pt.errors.push_back(worst);
    else
      pt.errors.push_back(std::abs(st.mean - r0) / std::abs(r0));
  }
}

// The error of quantity q at a point, 0 when it has none (its point is then incomplete).
double largest_error(const KnobPoint& p, std::size_t q) {
  return std::isfinite(p.errors[q]) ? p.errors[q] : 0.0;
}

// False when quantity q has no value at the point (no peak): not an acceptable setting.
bool complete(const KnobPoint& p, std::size_t q) {
  return !applies(accuracy_quantities()[q], p.state) || std::isfinite(p.errors[q]);
}

} // namespace

const std::vector<AccuracyQuantity>& accuracy_quantities() {
  static const std::vector<AccuracyQuantity> q = {
      {"q_peak_Pa", "q_peak", &RunSummary::q_peak, false},
      {"eps1_peak", "eps1_peak", &RunSummary::eps1_peak, false},
      {"Sr_start_percent", "Sr_start", &RunSummary::sr_start, true},
      {"Sr_peak_percent", "Sr_peak", &RunSummary::sr_peak, true},
      {"Km_start", "Km_start", &RunSummary::km_start, true},
      {"Km_peak", "Km_peak", &RunSummary::km_peak, true},
  };
  return q;
}

AccuracyRun read_accuracy_run(const std::string& path, const RunOptions& options) {
  AccuracyRun run;
  run.summary = summarise_run(path, options);
  const runfile::RunReader r(path);
  run.scene = SceneText(r.scene(), "'" + path + "' attribute 'scene'").values();
  for (const runfile::StageRecord& stage : r.stage_records())
    run.wall_seconds += stage.wall_seconds;
  return run;
}

AccuracyStudy analyse_accuracy(std::vector<AccuracyRun> runs,
                               const std::vector<std::string>& references, double tolerance) {
  if (!(tolerance > 0.0)) throw InputError("tolerance must be > 0");
  AccuracyStudy s;
  s.tolerance = tolerance;
  s.runs = std::move(runs);
  std::set<std::string> seen;
  for (const AccuracyRun& r : s.runs)
    if (!seen.insert(r.summary.path).second)
      throw InputError("run '" + r.summary.path + "' is given twice");
  for (const std::string& path : references) {
    const auto it = std::find_if(s.runs.begin(), s.runs.end(),
                                 [&](const AccuracyRun& r) { return r.summary.path == path; });
    if (it == s.runs.end())
      throw InputError("reference '" + path + "' is not among the runs given");
    const std::string state = it->summary.key.state;
    if (s.reference.count(state))
      throw InputError("two references for the " + state + " state: '" +
                       s.runs[s.reference[state]].summary.path + "' and '" + path + "'");
    s.reference[state] = std::size_t(it - s.runs.begin());
  }

  // Place every run; knob points keyed by (state, knob, value).
  std::map<std::tuple<std::string, std::string, std::string>, KnobPoint> points;
  std::map<std::pair<std::string, std::string>, AccuracyEnvelope> envelopes;
  std::set<std::pair<std::string, std::string>> knobs; // (state, knob) present
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const AccuracyRun& r = s.runs[i];
    const std::string& state = r.summary.key.state;
    if (!s.reference.count(state))
      throw InputError("run '" + r.summary.path + "' is " + state +
                       " but no reference of that state is given (--reference)");
    const AccuracyRun& ref = s.runs[s.reference.at(state)];
    const Placement p = place(r, ref);
    if (p.envelope_member) {
      AccuracyEnvelope& e = envelopes[{state, p.envelope_settings}];
      e.state = state, e.settings = p.envelope_settings;
      e.runs.push_back(i);
      continue;
    }
    if (p.knob == "reference") continue; // added to every axis below
    knobs.insert({state, p.knob});
    KnobPoint& pt = points[{state, p.knob, p.value}];
    pt.state = state, pt.knob = p.knob, pt.value = p.value, pt.x = p.x;
    pt.runs.push_back(i);
  }
  // An envelope of some settings also holds the run with those settings at the
  // reference's confinement (for "reference": the reference itself), first.
  for (auto& [key, e] : envelopes) {
    for (std::size_t i = s.runs.size(); i-- > 0;) {
      const AccuracyRun& r = s.runs[i];
      if (r.summary.key.state != key.first) continue;
      const std::vector<std::string> keys = differing_keys(r, s.runs[s.reference.at(key.first)]);
      if (std::find(keys.begin(), keys.end(), "loading.confinement") != keys.end()) continue;
      if ((keys.empty() ? "reference" : key_values(r, keys)) == key.second)
        e.runs.insert(e.runs.begin(), i);
    }
  }

  // The reference on every axis of its state; a sample-size point at its N takes it as
  // one more seed, the floor point as the unperturbed run.
  for (const auto& [state, knob] : knobs) {
    if (knob == "settings") continue;
    const std::size_t ri = s.reference.at(state);
    const auto [value, x] = reference_value(knob, s.runs[ri]);
    KnobPoint& pt = points[{state, knob, value}];
    pt.state = state, pt.knob = knob, pt.value = value, pt.x = x;
    pt.reference = knob != "floor"; // the floor point pools the reference with its perturbations
    pt.runs.insert(pt.runs.begin(), ri);
  }
  for (auto& [key, pt] : points) {
    reduce(pt, s, values_of(s.runs[s.reference.at(pt.state)].summary));
    s.points.push_back(pt);
  }
  // Knobs with a converged end are measured against their most converged value (the mean
  // over its runs), not against the study's reference: the smallest time step and inertial
  // number, the largest N and the finest table. Damping has no converged end.
  for (const std::string state : {"dry", "wet"})
    for (const auto& [knob, finest_is_max] : converged_ends()) {
      KnobPoint* end = nullptr;
      for (KnobPoint& p : s.points)
        if (p.state == state && p.knob == knob && std::isfinite(p.x) &&
            (!end || (finest_is_max ? p.x > end->x : p.x < end->x)))
          end = &p;
      if (!end) continue;
      std::vector<double> ref;
      for (const Stat& v : end->values) ref.push_back(v.mean);
      for (KnobPoint& p : s.points)
        if (p.state == state && p.knob == knob) {
          reduce(p, s, ref);
          p.reference = &p == end;
        }
    }
  std::stable_sort(s.points.begin(), s.points.end(), [](const KnobPoint& a, const KnobPoint& b) {
    if (a.state != b.state) return a.state < b.state;
    if (a.knob != b.knob) return a.knob < b.knob;
    if (std::isfinite(a.x) != std::isfinite(b.x)) return std::isfinite(a.x);
    return a.x < b.x;
  });

  // Envelopes, each compared with its state's reference envelope.
  for (auto& [key, e] : envelopes) {
    std::vector<PeakState> states;
    for (std::size_t i : e.runs)
      if (s.runs[i].summary.peak_found)
        states.push_back({s.runs[i].summary.sigma1_peak, s.runs[i].summary.sigma3_peak});
    try {
      e.fit = fit_mohr_coulomb(states);
      e.status = e.fit->has_uncertainty ? "least_squares" : "exact_two_points";
    } catch (const std::invalid_argument& ex) {
      e.status = ex.what();
    }
    s.envelopes.push_back(e);
  }
  for (AccuracyEnvelope& e : s.envelopes) {
    e.dphi_deg = e.dc = nan;
    const auto ref = std::find_if(s.envelopes.begin(), s.envelopes.end(), [&](const auto& o) {
      return o.state == e.state && o.settings == "reference";
    });
    if (ref != s.envelopes.end() && ref->fit && e.fit) {
      e.dphi_deg = e.fit->phi_deg - ref->fit->phi_deg;
      e.dc = e.fit->c - ref->fit->c;
    }
  }

  // Recommendations (accuracy.hpp): per (state, knob), the cheapest value whose error plus
  // the state's floor stays within the tolerance, so that round-off noise can not pass a
  // biased setting; for each quantity alone, and for "all" the floor leaves room for.
  const auto& qs = accuracy_quantities();
  for (const auto& [state, knob] : knobs) {
    if (knob == "settings" || knob == "floor") continue;
    const auto floor = std::find_if(s.points.begin(), s.points.end(), [&](const KnobPoint& p) {
      return p.state == state && p.knob == "floor";
    });
    const auto floor_of = [&](std::size_t q) {
      return floor != s.points.end() && std::isfinite(floor->errors[q]) ? floor->errors[q] : 0.0;
    };
    double ref_wall = nan;
    for (const KnobPoint& p : s.points)
      if (p.state == state && p.knob == knob && p.reference) ref_wall = p.wall_seconds;
    std::vector<std::size_t> resolvable;
    std::string unresolved;
    for (std::size_t q = 0; q < qs.size(); ++q) {
      if (!applies(qs[q], state)) continue;
      if (floor_of(q) >= tolerance)
        unresolved += (unresolved.empty() ? "" : " ") + std::string(qs[q].name);
      else
        resolvable.push_back(q);
    }
    for (std::size_t k = 0; k <= qs.size(); ++k) {
      if (k < qs.size() && !applies(qs[k], state)) continue;
      const std::vector<std::size_t> judged =
          k < qs.size() ? std::vector<std::size_t>{k} : resolvable;
      Recommendation rec{state, knob, k < qs.size() ? qs[k].name : "all", "", nan,
                         nan,   nan,  k < qs.size() ? "" : unresolved};
      for (const KnobPoint& p : s.points) {
        if (p.state != state || p.knob != knob || judged.empty()) continue;
        double worst = 0.0;
        bool accepted = true;
        for (std::size_t q : judged) {
          accepted = accepted && complete(p, q) && largest_error(p, q) + floor_of(q) <= tolerance;
          worst = std::max(worst, largest_error(p, q));
        }
        if (accepted && (rec.value.empty() || p.wall_seconds < rec.wall_seconds))
          rec.value = p.value, rec.wall_seconds = p.wall_seconds, rec.error = worst;
      }
      if (!rec.value.empty()) rec.speedup = ref_wall / rec.wall_seconds;
      s.recommended.push_back(rec);
    }
  }
  return s;
}

namespace {

Record point_record(const KnobPoint& p) {
  Record r{{"state", p.state},
           {"knob", p.knob},
           {"value", p.value},
           {"x", p.x},
           {"reference", p.reference},
           {"runs", p.runs.size()},
           {"without_peak", p.without_peak},
           {"wall_s", p.wall_seconds}};
  const auto& qs = accuracy_quantities();
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const bool use = applies(qs[k], p.state);
    r.push_back({qs[k].column, use ? p.values[k].mean : nan});
    r.push_back({std::string(qs[k].column) + "_sd", use ? p.values[k].sd : nan});
  }
  for (std::size_t k = 0; k < qs.size(); ++k)
    r.push_back({std::string(qs[k].name) + "_rel_err", p.errors[k]});
  return r;
}

Record envelope_record(const AccuracyStudy& s, const AccuracyEnvelope& e) {
  const bool fit = e.fit.has_value(), unc = fit && e.fit->has_uncertainty;
  double wall = 0.0;
  for (std::size_t i : e.runs) wall += s.runs[i].wall_seconds;
  return {{"state", e.state},
          {"settings", e.settings},
          {"runs", e.runs.size()},
          {"fit", e.status},
          {"phi_deg", fit ? e.fit->phi_deg : nan},
          {"phi_se_deg", unc ? e.fit->phi_se_deg : nan},
          {"c_Pa", fit ? e.fit->c : nan},
          {"c_se_Pa", unc ? e.fit->c_se : nan},
          {"r_squared", fit ? e.fit->r_squared : nan},
          {"dphi_deg", e.dphi_deg},
          {"dc_Pa", e.dc},
          {"wall_s", wall}};
}

Record recommendation_record(const Recommendation& r) {
  return {{"state", r.state},         {"knob", r.knob},
          {"quantity", r.quantity},   {"value", r.value},
          {"wall_s", r.wall_seconds}, {"speedup_vs_reference", r.speedup},
          {"largest_error", r.error}, {"left_out", r.left_out}};
}

std::string g3(double v) {
  if (!std::isfinite(v)) return "–";
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

std::string percent(double v) {
  if (!std::isfinite(v)) return "–";
  char s[32];
  std::snprintf(s, sizeof s, v < 0.001 ? "%.2g %%" : "%.2f %%", 100 * v);
  return v == 0.0 ? "0" : s;
}

std::string markdown(const AccuracyStudy& s) {
  const auto& qs = accuracy_quantities();
  std::string md;
  std::string state, knob;
  for (const KnobPoint& p : s.points) {
    if (p.state != state || p.knob != knob) {
      state = p.state, knob = p.knob;
      md += "\n#### " + state + ": " + knob + "\n\n| value | runs | wall s |";
      std::string rule = "\n|---|---|---|";
      for (const AccuracyQuantity& q : qs)
        if (applies(q, state)) md += std::string(" err ") + q.name + " |", rule += "---|";
      md += rule + "\n";
    }
    md += "| " + p.value + (p.reference ? " (ref)" : "") + " | " + std::to_string(p.runs.size()) +
          (p.without_peak ? " (" + std::to_string(p.without_peak) + " no peak)" : "") + " | " +
          g3(p.wall_seconds) + " |";
    for (std::size_t k = 0; k < qs.size(); ++k)
      if (applies(qs[k], state)) md += " " + percent(p.errors[k]) + " |";
    md += "\n";
  }
  md += "\n#### Envelopes\n\n| state | settings | runs | Φ (deg) | c (kPa) | ΔΦ (deg) | Δc (kPa) |"
        "\n|---|---|---|---|---|---|---|\n";
  for (const AccuracyEnvelope& e : s.envelopes) {
    const bool unc = e.fit && e.fit->has_uncertainty;
    md += "| " + e.state + " | " + e.settings + " | " + std::to_string(e.runs.size()) + " | " +
          (e.fit ? g3(e.fit->phi_deg) + (unc ? " ± " + g3(e.fit->phi_se_deg) : "") : e.status) +
          " | " + (e.fit ? g3(e.fit->c / 1e3) + (unc ? " ± " + g3(e.fit->c_se / 1e3) : "") : "–") +
          " | " + g3(e.dphi_deg) + " | " + g3(e.dc / 1e3) + " |\n";
  }
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g %%", 100 * s.tolerance);
  md += std::string("\n#### Cheapest value with error + floor within ") + tol +
        " of the reference (every quantity the floor leaves room for)\n\n| state | knob | value | "
        "wall s | speed-up | largest error | left out (floor at or above the tolerance) "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const Recommendation& r : s.recommended)
    if (r.quantity == "all")
      md += "| " + r.state + " | " + r.knob + " | " + (r.value.empty() ? "none" : r.value) + " | " +
            g3(r.wall_seconds) + " | " + g3(r.speedup) + " | " + percent(r.error) + " | " +
            (r.left_out.empty() ? "–" : r.left_out) + " |\n";
  return md;
}

} // namespace

void write_accuracy(const AccuracyStudy& s, const std::filesystem::path& dir) {
  create_output_dir(dir);
  TableSet tables;
  const auto add = [&](const std::string& table, Record r) { tables.add(table, std::move(r)); };
  for (const KnobPoint& p : s.points) {
    add("accuracy", point_record(p));
    // The per-knob tables carry the state's floor beside each error, a flat line on a
    // figure: errors below it are round-off amplified by the chaotic dynamics.
    Record r = point_record(p);
    const auto floor = std::find_if(s.points.begin(), s.points.end(), [&](const KnobPoint& o) {
      return o.state == p.state && o.knob == "floor";
    });
    const auto& qs = accuracy_quantities();
    for (std::size_t k = 0; k < qs.size(); ++k)
      r.push_back(
          {std::string(qs[k].name) + "_floor", floor != s.points.end() ? floor->errors[k] : nan});
    add("knob_" + p.state + "_" + p.knob, std::move(r));
  }
  for (const AccuracyEnvelope& e : s.envelopes) add("envelopes", envelope_record(s, e));
  for (const Recommendation& r : s.recommended) add("recommended", recommendation_record(r));

  std::string json = "{\n  \"tolerance\": " + json_number(s.tolerance) + ",\n  \"references\": {";
  bool first = true;
  for (const auto& [state, i] : s.reference) {
    json += std::string(first ? "" : ", ") + json_string(state) + ": " +
            json_string(s.runs[i].summary.path);
    first = false;
  }
  json += "}";
  for (const char* name : {"accuracy", "envelopes", "recommended"}) {
    json += ",\n  " + json_string(name) + ": [";
    const auto& rows = tables.rows(name);
    for (std::size_t i = 0; i < rows.size(); ++i)
      json += std::string(i ? "," : "") + "\n    " + json_object(rows[i], 4);
    json += "\n  ]";
  }
  json += "\n}\n";

  for (const std::string& name : tables.table_names())
    write_atomically(dir / (name + ".csv"), tables.csv(name));
  write_atomically(dir / "accuracy.md", markdown(s));
  write_atomically(dir / "accuracy.json", json);
}

} // namespace pendular::post
