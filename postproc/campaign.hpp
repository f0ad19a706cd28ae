#pragma once
// Campaign tables: runs grouped by (state, suction, branch), a Mohr-Coulomb
// envelope per group, the wet groups' cohesion, K_m at peak and mean capillary force
// against Sr, and the drying/wetting comparison. docs/post-processing.md lists the files
// and their columns; write_campaign writes them.
#include "postproc/mohr_coulomb.hpp"
#include "postproc/run_summary.hpp"
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pendular::post {

struct CampaignOptions {
  RunOptions run;
  // Friction angle for the wet groups' fixed-Φ cohesion. Unset: the dry group's fitted Φ
  // (none in the campaign, or its fit refused: the fixed-Φ columns stay empty).
  std::optional<double> dry_phi_deg;
};

struct Stat {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0; // sd with n − 1 (NaN for n < 2); mean NaN for n = 0
};
Stat stat_of(const std::vector<double>& v);

struct GroupResult {
  GroupKey key;
  std::vector<std::size_t> runs;      // indices into Campaign::runs, input order
  std::vector<std::size_t> peak_runs; // those with a peak (the fitted states, in order)
  // "least_squares" (≥ 3 states), "exact_two_points" (2: no uncertainty) or "refused".
  std::string fit_status;
  std::string message; // why refused, or what the two-point fit lacks
  std::optional<EnvelopeFit> fit;
  std::optional<FixedPhiFit> fixed; // wet groups with a dry Φ and ≥ 1 peak state
  std::string fixed_message;
  Stat sr_start;           // % over all runs of the group (the state before shearing); wet only
  Stat km_start;           // over all runs of the group; wet only
  Stat km_peak, fcap_peak; // over the runs with a peak; wet only
  double confinement_min = 0.0, confinement_max = 0.0; // Pa, over all runs
};

struct Comparison { // one suction with both a drying and a wetting group
  double suction = 0.0;
  std::size_t drying = 0, wetting = 0; // indices into Campaign::groups
};

struct Campaign {
  CampaignOptions options;
  std::vector<RunSummary> runs;
  std::vector<GroupResult> groups; // dry first, then by branch and suction
  std::vector<Comparison> comparisons;
  double dry_phi_deg = 0.0;   // NaN when none
  std::string dry_phi_source; // "option --dry-phi", "dry group fit", or why there is none
  std::vector<std::string> warnings;
};

/// Groups and fits. Throws InputError for no runs or one file given twice.
Campaign analyse_campaign(std::vector<RunSummary> runs, const CampaignOptions& options);

/// The file names written, in writing order (campaign.json is last: a Make target).
std::vector<std::string> campaign_files();

/// Writes every table of campaign_files() into `dir` (created if missing).
void write_campaign(const Campaign& c, const std::filesystem::path& dir);

} // namespace pendular::post
