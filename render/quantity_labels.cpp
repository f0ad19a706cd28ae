#include "quantity_labels.hpp"

#include <map>
#include <utility>

namespace pendular::render {

namespace {

// Descriptive names of run-series columns (docs: /series) and of table bases.
const std::map<std::string, std::string>& descriptions() {
  static const std::map<std::string, std::string> d = {
      {"step", "step"},
      {"time", "time t"},
      {"eps1", "axial strain ε1"},
      {"eps2", "lateral strain ε2"},
      {"eps3", "lateral strain ε3"},
      {"eps_v", "volumetric strain εv"},
      {"sigma1", "axial stress σ1"},
      {"sigma2", "lateral stress σ2"},
      {"sigma3", "lateral stress σ3"},
      {"sigma", "normal stress σ"},
      {"tau", "shear stress τ"},
      {"q", "deviator stress q"},
      {"q_peak", "peak deviator stress q"},
      {"p", "mean stress p"},
      {"porosity", "porosity n"},
      {"coordination", "coordination number Z"},
      {"unbalanced", "unbalanced force ratio"},
      {"kinetic_energy", "kinetic energy"},
      {"stage", "stage"},
      {"suction", "suction Δu"},
      {"du", "suction Δu"},
      {"saturation", "degree of saturation Sr"},
      {"Sr", "degree of saturation Sr"},
      {"menisci_per_particle", "menisci per particle Km"},
      {"Km", "menisci per particle Km"},
      {"Km_peak", "menisci per particle at peak Km"},
      {"menisci", "number of menisci Nm"},
      {"mean_capillary_force", "mean capillary force <Fcap>"},
      {"Fcap", "mean capillary force <Fcap>"},
      {"mean_Fcap", "mean capillary force <Fcap>"},
      {"fused_menisci", "fused menisci"},
      {"c", "apparent cohesion c"},
      {"c_fixed_phi", "apparent cohesion c, Φ fixed to the dry value"},
      {"c_fixed_phi_ratio", "cohesion ratio drying / wetting"},
      {"Km_peak_ratio", "Km-at-peak ratio drying / wetting"},
      {"Km_start", "menisci per particle at the start Km"},
      {"mean_Fcap_peak", "mean capillary force at peak <Fcap>"},
      {"Sr_start", "degree of saturation at the start Sr"},
      {"Sr_peak", "degree of saturation at peak Sr"},
      {"q_residual", "residual deviator stress q"},
      {"phi", "friction angle φ"},
  };
  return d;
}

// Units of run-series columns, which carry no suffix (SI as stored).
const std::map<std::string, std::string>& series_units() {
  static const std::map<std::string, std::string> u = {
      {"time", "s"},
      {"eps1", "1"},
      {"eps2", "1"},
      {"eps3", "1"},
      {"eps_v", "1"},
      {"sigma1", "Pa"},
      {"sigma2", "Pa"},
      {"sigma3", "Pa"},
      {"q", "Pa"},
      {"p", "Pa"},
      {"suction", "Pa"},
      {"saturation", "percent"},
      {"kinetic_energy", "J"},
      {"mean_capillary_force", "N"},
  };
  return u;
}

// Unit suffix -> (shown unit, scale from stored to shown). Strains (unit "1") show in %.
std::pair<std::string, double> shown_unit(const std::string& unit) {
  if (unit == "Pa") return {"kPa", 1e-3};
  if (unit == "kPa") return {"kPa", 1.0};
  if (unit == "MPa") return {"MPa", 1.0};
  if (unit == "percent" || unit == "pct") return {"%", 1.0};
  if (unit == "1") return {"%", 100.0};
  if (unit == "deg") return {"°", 1.0};
  if (unit == "N") return {"µN", 1e6};
  if (unit == "m") return {"µm", 1e6};
  if (unit == "m3") return {"m³", 1.0};
  if (unit == "s") return {"s", 1.0};
  if (unit == "J") return {"J", 1.0};
  return {"", 1.0};
}

std::string describe(const std::string& base) {
  const auto it = descriptions().find(base);
  return it == descriptions().end() ? base : it->second;
}

AxisQuantity make(const std::string& base, const std::string& unit) {
  const auto [shown, scale] = shown_unit(unit);
  return {describe(base) + " (" + (shown.empty() ? "–" : shown) + ")", scale};
}

} // namespace

AxisQuantity quantity_for(const std::string& name) {
  if (const auto it = series_units().find(name); it != series_units().end())
    return make(name, it->second);
  const auto cut = name.rfind('_');
  if (cut != std::string::npos && cut + 1 < name.size()) {
    const std::string unit = name.substr(cut + 1);
    if (unit == "Pa" || unit == "kPa" || unit == "MPa" || unit == "percent" || unit == "pct" ||
        unit == "deg" || unit == "N" || unit == "m" || unit == "m3" || unit == "s" || unit == "J")
      return make(name.substr(0, cut), unit);
  }
  return make(name, "");
}

} // namespace pendular::render
