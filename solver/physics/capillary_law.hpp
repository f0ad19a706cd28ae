#pragma once
// Suction-controlled capillary law of Scholtès et al. (2009), "Capillary model":
// for an imposed capillary pressure Δu, each meniscus' force and volume follow from its
// pair's current separation through the Young-Laplace solutions (solver/bridge).
//
// Meniscus life cycle (fig. CapillaryLaw): a meniscus forms when Un ≤ U_creation and
// breaks when Un > U_rupture(R1, R2, Δu, θ), the largest separation at which the
// Young-Laplace equation has a solution. U_creation = 0 (bridges appear at contact,
// adsorbed water neglected, as in the paper). Drying branch: when the wet state starts,
// menisci exist wherever Un ≤ U_rupture (stretched bridges); afterwards, on both
// branches, they only re-form at contact. The force is attractive along the line of
// centres and equals its Un = 0 value while Un ≤ 0. No menisci on walls.
#include "bridge/capillary_table.hpp"
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pendular::physics {

enum class HydraulicBranch { wetting, drying };

struct CapillaryParams {
  double suction = 0.0;           // Δu, Pa
  double surface_tension = 0.073; // γ, N/m
  double contact_angle_deg = 0.0; // θ
  HydraulicBranch branch = HydraulicBranch::wetting;
  bool detect_fusion = false;
  bridge::BridgeModel model = bridge::BridgeModel::table; // capillary.model
};

/// Per-pair meniscus history: whether the bridge exists (the rest follows from geometry).
using MeniscusFlag = std::uint8_t;

/// One step of the life cycle for a pair at separation un (m). `may_form_stretched` is
/// true only in the evaluation that starts a drying-branch wet state. Returns the
/// attractive force magnitude (N), 0 when there is no meniscus. Reads the table only.
inline double meniscus_force(const bridge::CapillaryTable& table, double ri, double rj, double un,
                             bool may_form_stretched, MeniscusFlag& exists) {
  if (!exists && !(un <= 0.0 || may_form_stretched)) return 0.0; // U_creation = 0
  const double f = table.force(ri, rj, un);                      // negative beyond U_rupture
  exists = f >= 0.0;
  return exists ? f : 0.0;
}

/// The same step of the life cycle with the pair's lookup cache (the DEM step's form): the
/// (r, u*) part of the table lookup is done once per pair, not at every step
/// (bridge::MeniscusProfile). Reads the table; writes `exists` and `profile`.
inline double meniscus_force(const bridge::CapillaryTable& table, double ri, double rj, double un,
                             bool may_form_stretched, MeniscusFlag& exists,
                             bridge::MeniscusProfile& profile) {
  if (!exists && !(un <= 0.0 || may_form_stretched)) return 0.0; // U_creation = 0
  const double f = table.force(ri, rj, un, profile);             // negative beyond U_rupture
  exists = f >= 0.0;
  return exists ? f : 0.0;
}

} // namespace pendular::physics
