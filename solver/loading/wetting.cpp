#include "loading/wetting.hpp"
#include <algorithm>
#include <cstdio>
#include <numbers>

namespace pendular::loading {

std::shared_ptr<const bridge::CapillaryTable>
build_capillary_table(const Simulation& sim, const physics::CapillaryParams& p, double refinement) {
  const auto [lo, hi] =
      std::minmax_element(sim.particles.radius.begin(), sim.particles.radius.end());
  bridge::CapillaryConditions c{p.suction, p.surface_tension,
                                p.contact_angle_deg * std::numbers::pi / 180.0};
  // exact / toroidal: no table, every lookup solves the bridge (verification, accuracy).
  if (p.model != bridge::BridgeModel::table)
    return std::make_shared<const bridge::CapillaryTable>(
        bridge::CapillaryTable::solved(c, *lo, *hi, p.model));
  bridge::CapillaryResolution res;
  // capillary.table_refinement scales the node density on every axis.
  res.max_ln_r_spacing /= refinement;
  res.max_ln_u_spacing /= refinement;
  res.n_xi = std::max(5, int(res.n_xi * refinement + 0.5));
  return std::make_shared<const bridge::CapillaryTable>(
      bridge::CapillaryTable::build(c, *lo, *hi, res));
}

StageEnd wet_state(StageDriver& d, const EquilibriumParams& eq, const physics::CapillaryParams& p,
                   double refinement) {
  Simulation& sim = d.sim();
  sim.set_capillary(build_capillary_table(sim, p, refinement), p,
                    p.branch == physics::HydraulicBranch::drying);
  return equilibrate_isotropic(d, eq);
}

StageEnd suction_path(StageDriver& d, const EquilibriumParams& eq,
                      const physics::CapillaryParams& p, const std::vector<double>& suctions,
                      double refinement, StageObserver* observer) {
  Simulation& sim = d.sim();
  const bool start_dry = !sim.capillary;
  for (std::size_t level = 0; level < suctions.size(); ++level) {
    physics::CapillaryParams at = p;
    at.suction = suctions[level];
    // A drying path that starts dry first creates the drying-branch state (stretched
    // bridges); afterwards menisci only form at contact, on both branches.
    const bool stretched = start_dry && level == 0 && p.branch == physics::HydraulicBranch::drying;
    sim.set_capillary(build_capillary_table(sim, at, refinement), at, stretched);
    char detail[64];
    std::snprintf(detail, sizeof detail, "suction %.4g Pa (%zu/%zu)", at.suction, level + 1,
                  suctions.size());
    d.progress(double(level) / double(suctions.size()), detail);
    if (equilibrate_isotropic(d, eq) == StageEnd::StepLimit) return StageEnd::StepLimit;
    if (observer) observer->suction_level(sim, at.suction, d.stage_index());
  }
  return StageEnd::Completed;
}

} // namespace pendular::loading
