#include "loading/stage_driver.hpp"
#include "loading/physical_checks.hpp"
#include <algorithm>
#include <cmath>

namespace pendular::loading {

void StageDriver::begin(int index, const std::string& name) {
  index_ = index;
  name_ = name;
  for (int a = 0; a < 3; ++a) reference_length_[a] = sim_.walls.length(a);
  reference_volume_ = sim_.walls.volume();
  lower_integral_ = upper_integral_ = {};
}

bool StageDriver::advance() {
  if (step_limit_reached()) return false;
  sim_.step();
  ++steps_advanced_;
  if (series_interval_ > 0 && sim_.step_count % series_interval_ == 0) record();
  if (sim_.step_count % kCheckInterval == 0) check_physical_state(sim_);
  return !step_limit_reached();
}

Measurements StageDriver::measure() const {
  const WallBox& w = sim_.walls;
  Measurements m{};
  auto strain = [&](int a) { return (reference_length_[a] - w.length(a)) / reference_length_[a]; };
  m.eps1 = strain(2);
  m.eps2 = strain(0);
  m.eps3 = strain(1);
  m.eps_v = 1.0 - w.volume() / reference_volume_;
  m.sigma1 = w.stress(2);
  m.sigma2 = w.stress(0);
  m.sigma3 = w.stress(1);
  m.q = m.sigma1 - 0.5 * (m.sigma2 + m.sigma3);
  m.p = (m.sigma1 + m.sigma2 + m.sigma3) / 3.0;
  m.porosity = sim_.porosity();
  m.coordination = sim_.coordination_number();
  m.unbalanced = sim_.unbalanced_force_ratio();
  m.kinetic_energy = sim_.kinetic_energy();
  return m;
}

void StageDriver::record() {
  if (observer_) observer_->sample(sim_, measure(), index_);
}

void StageDriver::sample() {
  record();
  check_physical_state(sim_);
}

void StageDriver::snapshot(const std::string& label) {
  if (observer_) observer_->snapshot(sim_, label, index_);
}

void StageDriver::progress(double fraction, const std::string& detail) {
  if (progress_) progress_->report(name_, fraction, detail, sim_.step_count);
}

void StageDriver::servo_axis(int a, double target_stress, double gain, double integral_gain,
                             double max_speed) {
  WallBox& w = sim_.walls;
  const double target_force = target_stress * w.face_area(a);
  const double dt = sim_.timestep;
  const double limit = max_speed * dt;
  auto displacement = [&](double force, double stiffness, double& integral) {
    // Positive = outwards (the wall is pushed harder than the target).
    if (!(stiffness > 0.0)) {
      integral = 0.0;
      return -limit;
    }
    const double e = (force - target_force) / stiffness;
    integral = std::clamp(integral + integral_gain * e, -limit, limit); // anti-windup
    return std::clamp(gain * e + integral, -limit, limit);
  };
  w.lower_velocity[a] =
      -displacement(w.lower_force[a], w.lower_stiffness[a], lower_integral_[a]) / dt;
  w.upper_velocity[a] =
      displacement(w.upper_force[a], w.upper_stiffness[a], upper_integral_[a]) / dt;
}

bool StageDriver::stable(const std::array<bool, 3>& axes, double target, double tolerance,
                         double threshold) const {
  for (int a = 0; a < 3; ++a)
    if (axes[a] && !(std::abs(sim_.walls.stress(a) - target) < tolerance * target)) return false;
  return sim_.unbalanced_force_ratio() < threshold;
}

} // namespace pendular::loading
