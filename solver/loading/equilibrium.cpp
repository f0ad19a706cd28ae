#include "loading/equilibrium.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace pendular::loading {

StageEnd equilibrate_isotropic(StageDriver& d, const EquilibriumParams& p) {
  Simulation& sim = d.sim();
  const std::int64_t start = sim.step_count;
  d.sample();
  for (;;) {
    for (int a = 0; a < 3; ++a)
      d.servo_axis(a, p.target_stress, p.servo_gain, p.servo_integral_gain,
                   0.5 * p.max_strain_rate * sim.walls.length(a));
    if (!d.advance()) {
      sim.walls.stop();
      d.sample();
      return StageEnd::StepLimit;
    }
    const std::int64_t done = sim.step_count - start;
    if (done % p.check_interval == 0) {
      if (d.stable({true, true, true}, p.target_stress, p.stress_tolerance, p.unbalanced_threshold))
        break;
      if (done >= p.max_steps) {
        char msg[256];
        std::snprintf(
            msg, sizeof msg,
            "%s: not stable after %lld steps (σ = %.4g, %.4g, %.4g Pa for a target of %.4g Pa, "
            "unbalanced-force ratio %.3g, threshold %.3g); raise equilibrium.max_steps or check "
            "the scene",
            d.stage_name().c_str(), static_cast<long long>(done), sim.walls.stress(0),
            sim.walls.stress(1), sim.walls.stress(2), p.target_stress, sim.unbalanced_force_ratio(),
            p.unbalanced_threshold);
        throw StageFailure(msg);
      }
      if (done % (p.check_interval * 20) == 0) {
        char detail[160];
        std::snprintf(detail, sizeof detail, "σ = %.3g/%.3g/%.3g Pa, unbalanced %.3g",
                      sim.walls.stress(0), sim.walls.stress(1), sim.walls.stress(2),
                      sim.unbalanced_force_ratio());
        double error = 0.0; // what stable() compares with the tolerance, worst axis
        for (int a = 0; a < 3; ++a)
          error =
              std::max(error, std::abs(sim.walls.stress(a) - p.target_stress) / p.target_stress);
        d.progress_error(error, p.stress_tolerance, detail, start);
      }
    }
  }
  sim.walls.stop();
  d.sample();
  return StageEnd::Completed;
}

StageEnd compact_isotropic(StageDriver& d, const EquilibriumParams& p, double friction_deg) {
  d.sim().set_friction(friction_deg);
  return equilibrate_isotropic(d, p);
}

StageEnd switch_friction(StageDriver& d, const EquilibriumParams& p, double friction_deg) {
  d.sim().set_friction(friction_deg);
  return equilibrate_isotropic(d, p);
}

} // namespace pendular::loading
