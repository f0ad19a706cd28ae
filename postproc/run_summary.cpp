#include "postproc/run_summary.hpp"
#include "postproc/errors.hpp"
#include "postproc/peak.hpp"
#include "postproc/scene_text.hpp"
#include "postproc/stage_series.hpp"
#include "runfile/run_reader.hpp"
#include "runfile/schema.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pendular::post {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double smoothed_at(const std::vector<double>& v, std::size_t window, std::size_t row) {
  return centred_moving_average(v, window)[row];
}

} // namespace

std::string GroupKey::label() const {
  if (state == "dry") return "dry";
  char s[64];
  std::snprintf(s, sizeof s, " %g kPa", suction / 1e3);
  return branch + s;
}

RunSummary summarise_run(const std::string& path, const RunOptions& o) {
  if (o.window < 1) throw InputError("moving-average window must be at least 1 row");
  if (!(o.residual_fraction > 0.0 && o.residual_fraction <= 1.0))
    throw InputError("residual fraction " + std::to_string(o.residual_fraction) +
                     " is outside (0, 1]");
  const runfile::RunReader r(path);
  RunSummary out;
  out.path = path;
  out.status = r.status();
  if (out.status != runfile::kStatusCompleted && out.status != runfile::kStatusStepLimit)
    throw InputError("'" + path + "' attribute 'status' is '" + out.status +
                     "': only completed (or step_limit) runs are post-processed");

  const SceneText scene(r.scene(), "'" + path + "' attribute 'scene'");
  out.confinement = scene.number("loading.confinement");

  const StageSeries t = read_stage(r, "triaxial");
  out.rows = t.size();
  if (out.rows < 2)
    throw InputError("'" + path + "' stage 'triaxial' has " + std::to_string(out.rows) +
                     " series row(s); a loading curve needs at least 2");

  // Group key.
  const std::vector<std::string> stages = scene.string_list("stages");
  const bool wetting_stage =
      std::find(stages.begin(), stages.end(), "wet") != stages.end() ||
      std::find(stages.begin(), stages.end(), "suction_path") != stages.end();
  if (scene.has_section("capillary")) {
    double suction = 0.0;
    if (t.columns.count("suction")) suction = t.at("suction").front();
    if (wetting_stage || suction != 0.0) {
      out.key.state = "wet";
      out.key.suction = suction != 0.0 ? suction : scene.number("capillary.suction");
      out.key.branch = scene.string("capillary.branch");
    }
  }

  const std::size_t w = o.window;
  const auto& q = t.at("q");
  const auto& eps1 = t.at("eps1");
  const auto& eps_v = t.at("eps_v");
  const auto& s1 = t.at("sigma1");
  const auto& s2 = t.at("sigma2");
  const auto& s3 = t.at("sigma3");
  const auto& p = t.at("p");
  out.eps1_end = eps1.back();

  // Residual q: rows in the last fraction of the axial-strain range of the test.
  const double e_lo = eps1.front() + (1.0 - o.residual_fraction) * (eps1.back() - eps1.front());
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (eps1[i] >= e_lo) sum += q[i], ++out.residual_rows;
  out.q_residual = sum / double(out.residual_rows); // ≥ 1 row: the last one qualifies

  const Peak pk = find_peak(q, w);
  out.peak_found = pk.found;
  const bool wet = out.key.state == "wet";
  if (wet) {
    out.sr_start = t.at("saturation").front();
    out.km_start = t.at("menisci_per_particle").front();
    t.at("mean_capillary_force"); // needed at the peak: refused before work if absent
  } else {
    out.sr_start = out.km_start = nan;
  }
  if (!pk.found) {
    out.q_peak = out.eps1_peak = out.eps_v_peak = out.sigma1_peak = out.sigma3_peak = nan;
    out.p_peak = out.dilatancy_peak = out.sr_peak = out.km_peak = out.fcap_peak = nan;
    return out;
  }
  const std::size_t i = pk.index;
  out.peak_row = i;
  out.q_peak = pk.value;
  out.eps1_peak = smoothed_at(eps1, w, i);
  out.eps_v_peak = smoothed_at(eps_v, w, i);
  out.sigma1_peak = smoothed_at(s1, w, i);
  std::vector<double> lateral(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) lateral[k] = 0.5 * (s2[k] + s3[k]);
  out.sigma3_peak = smoothed_at(lateral, w, i);
  out.p_peak = smoothed_at(p, w, i);
  // Compression positive: ε_v grows in contraction, so dilation is −dε_v/dε1 > 0.
  out.dilatancy_peak = -local_slope(eps1, eps_v, i, w);
  if (wet) {
    out.sr_peak = smoothed_at(t.at("saturation"), w, i);
    out.km_peak = smoothed_at(t.at("menisci_per_particle"), w, i);
    out.fcap_peak = smoothed_at(t.at("mean_capillary_force"), w, i);
  } else {
    out.sr_peak = out.km_peak = out.fcap_peak = nan;
  }
  return out;
}

} // namespace pendular::post
