#pragma once
// The accuracy-cost study (docs/accuracy.md): runs that differ from the reference
// run of their state (dry or wet) in one numerical knob, reduced to the error of each
// quantity against the reference and the wall time it took.
//
// The knob of a run is read, not declared: its effective scene (attribute `scene`) is
// compared key by key with the reference's, and the differing keys name it (keys of
// [output], engine.max_steps and loading.max_axial_strain excepted: they change what is
// recorded or where the run stops, not the run up to there):
//   engine.timestep_safety              timestep_safety (relative change < 1e-4: floor,
//                                       a change with no physical meaning that measures
//                                       the chaotic scatter of the result)
//   loading.strain_rate                 inertial_number, I = ε̇·d·√(ρ/σ3), d = Rmin + Rmax
//                                       (mean diameter of the uniform radii), σ3 the
//                                       confinement (GDR MiDi 2004)
//   engine.damping                      damping
//   engine.skin_ratio                   skin_ratio
//   capillary.model, .table_refinement  capillary_model
//   particles.count, particles.seed     sample_size (seeds of one N are pooled)
//   loading.confinement (+ others)      a member of the envelope of those other settings
//   anything else                       settings (all differing keys, e.g. a scale's own)
// The reference itself is the reference point of every knob (error 0).
//
// Error of a quantity at a knob value: |mean − reference| / |reference|, the mean over the
// value's runs that have a peak. For the floor, the largest such deviation of one run.
// Knobs with a converged end are measured against their most converged value (mean over
// its runs), not against the study's reference: the smallest timestep_safety and
// inertial_number, the largest N (seeds pooled), the finest table; damping and skin against
// the study's reference.
//
// Recommendation: per (state, knob), the cheapest value (mean wall time) whose error plus
// the state's floor stays within the tolerance (so that the chaotic noise of one run can
// not pass a biased setting), for each quantity alone and for "all" quantities together;
// "all" leaves out, and names, the quantities whose floor alone reaches the tolerance (no
// setting can be told apart by them). Speed-up against the axis' reference.
#include "postproc/campaign.hpp"
#include "postproc/mohr_coulomb.hpp"
#include "postproc/run_summary.hpp"
#include "postproc/scene_text.hpp"
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pendular::post {

struct AccuracyRun {
  RunSummary summary;
  std::map<std::string, std::string> scene; // "section.key" → value text as written
  double wall_seconds = 0.0;                // sum over the run's stages
};

/// Reads one run (summarise_run, its scene and stage wall times).
AccuracyRun read_accuracy_run(const std::string& path, const RunOptions& options);

/// A quantity compared with the reference: its column name and where it is in a summary.
struct AccuracyQuantity {
  const char* column; // value column (with unit), e.g. q_peak_Pa
  const char* name;   // short name: the error column is <name>_rel_err
  double RunSummary::*member;
  bool wet_only;
};
const std::vector<AccuracyQuantity>& accuracy_quantities();

struct KnobPoint {
  std::string state; // "dry" | "wet"
  std::string knob;  // timestep_safety, inertial_number, ... (see above)
  std::string value; // as text, e.g. "0.05", "table x0.5", "N=2000"
  double x = 0.0;    // the value as a number (NaN when it has none, e.g. "toroidal")
  bool reference = false;
  std::vector<std::size_t> runs; // indices into AccuracyStudy::runs
  std::size_t without_peak = 0;  // runs still hardening at the end (left out of the means)
  double wall_seconds = 0.0;     // mean over the runs
  std::vector<Stat> values;      // per accuracy_quantities(), over the runs with a peak
  std::vector<double> errors;    // per quantity (NaN: not applicable or no peak)
};

struct AccuracyEnvelope {
  std::string state;
  std::string settings; // "reference", or the differing keys "key=value, ..."
  std::vector<std::size_t> runs;
  std::string status; // "least_squares", "exact_two_points" or why there is none
  std::optional<EnvelopeFit> fit;
  double dphi_deg = 0.0, dc = 0.0; // against the reference envelope of the state (NaN: none)
};

struct Recommendation {
  std::string state, knob;
  std::string quantity; // a quantity's name, or "all" (every quantity of the state)
  std::string value;    // cheapest value within the tolerance ("" when none is)
  double wall_seconds = 0.0, speedup = 0.0; // its time; reference time / its time
  double error = 0.0;                       // its largest error over the quantity (or quantities)
  // "all" only: the quantities left out because the floor (a null perturbation) moves
  // them beyond the tolerance already, space separated.
  std::string left_out;
};

struct AccuracyStudy {
  double tolerance = 0.02;
  std::vector<AccuracyRun> runs;
  std::map<std::string, std::size_t> reference; // state → run index
  std::vector<KnobPoint> points;                // by state, knob, then x
  std::vector<AccuracyEnvelope> envelopes;
  std::vector<Recommendation> recommended;
};

/// Classifies and reduces. `references` are paths among the runs' summary paths, one per
/// state. Throws InputError for a missing or doubled reference, a run whose state has no
/// reference, or a file given twice.
AccuracyStudy analyse_accuracy(std::vector<AccuracyRun> runs,
                               const std::vector<std::string>& references, double tolerance);

/// Writes accuracy.csv, knob_<state>_<knob>.csv, envelopes.csv, recommended.csv,
/// accuracy.md (the tables as Markdown, for docs/accuracy.md) and, last, accuracy.json.
void write_accuracy(const AccuracyStudy& study, const std::filesystem::path& dir);

} // namespace pendular::post
