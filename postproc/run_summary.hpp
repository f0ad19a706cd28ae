#pragma once
// One triaxial run reduced to its peak state, and the key that
// groups it with others for an envelope.
//
// Read from run.h5: the rows of the last stage named "triaxial" (series), the stored
// effective scene (attribute `scene`) and the status. Every quantity "at peak" is the
// centred moving average of its column (the window of postproc/peak.hpp) at the peak
// row of the smoothed deviator q; σ3 is the mean of the two lateral stresses σ2, σ3.
//
// Group key (state, suction, branch):
//   - state "dry" when the scene has no [capillary] section, or has one but the run never
//     wets (no "wet" or "suction_path" stage and zero suction during the triaxial);
//     otherwise "wet" (a run continued with --from a wet state has only a triaxial stage
//     but a non-zero suction column, and is wet);
//   - suction: the suction imposed during the triaxial (series `suction` at its first
//     row), which is capillary.suction unless a suction_path stage ran before; 0 if dry;
//   - branch: capillary.branch ("wetting" | "drying"); "none" if dry.
// The confinement is loading.confinement of the scene.
#include <cstddef>
#include <string>

namespace pendular::post {

struct RunOptions {
  std::size_t window = 9;         // moving-average window, series rows (peak.hpp: why 9)
  double residual_fraction = 0.2; // residual q: last fraction of the triaxial's ε1 range
};

struct GroupKey {
  std::string state = "dry"; // "dry" | "wet"
  double suction = 0.0;      // Pa
  std::string branch = "none";
  bool operator==(const GroupKey&) const = default;
  /// "dry" or e.g. "wetting 30 kPa": the legend label of the group.
  std::string label() const;
};

struct RunSummary {
  std::string path;
  std::string status; // completed | step_limit
  GroupKey key;
  double confinement = 0.0; // Pa, loading.confinement
  std::size_t rows = 0;     // series rows of the triaxial stage
  double eps1_end = 0.0;    // axial strain of the last row

  bool peak_found = false; // false: still hardening at the end; peak fields then NaN
  std::size_t peak_row = 0;
  double q_peak = 0.0, eps1_peak = 0.0, eps_v_peak = 0.0;    // Pa, -, -
  double sigma1_peak = 0.0, sigma3_peak = 0.0, p_peak = 0.0; // Pa
  double dilatancy_peak = 0.0; // −dε_v/dε1 at peak (> 0: dilating), least squares on the window
  double q_residual = 0.0;     // Pa: mean q over the rows of the last residual_fraction of ε1
  std::size_t residual_rows = 0;

  // Wet runs only (NaN when dry):
  double sr_start = 0.0, sr_peak = 0.0; // %, first triaxial row / at peak
  double km_start = 0.0, km_peak = 0.0; // menisci per particle
  double fcap_peak = 0.0;               // N, mean capillary force at peak
};

/// Reads and reduces one run. Throws InputError (or an h5::Error from the reader: not HDF5,
/// not a run file, unknown format_version, a file that breaks the schema, see
/// runfile/run_reader.hpp) naming the file and dataset for bad input: no triaxial stage, a
/// missing column, a malformed scene, a failed or unfinished run, fewer than 2 triaxial rows.
RunSummary summarise_run(const std::string& path, const RunOptions& options);

} // namespace pendular::post
