#pragma once
// What every loading stage shares: the step loop with the run's step limit, the strain
// reference (the box at the start of the stage), periodic sampling for the series, the
// physical checks of the state (physical_checks.hpp), the progress report, and the wall
// servo. Each stage (generation.hpp, compaction.hpp, ...) is a function of a StageDriver
// and its own parameters.
#include "engine/simulation.hpp"
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pendular::loading {

/// Macroscopic state measured on the walls. Axis convention: 1 = axial = z, 2 = x, 3 = y.
struct Measurements {
  double eps1, eps2, eps3, eps_v; // engineering strains from the stage start; εv = 1 − V/V0
  double sigma1, sigma2, sigma3;  // Pa, compression positive
  double q, p;                    // q = σ1 − (σ2+σ3)/2, p = (σ1+σ2+σ3)/3
  double porosity, coordination, unbalanced, kinetic_energy;
};

/// Receives what stages produce; the run recorder writes it to run.h5 / VTK.
class StageObserver {
public:
  virtual ~StageObserver() = default;
  virtual void sample(const Simulation& sim, const Measurements& m, int stage_index) = 0;
  virtual void snapshot(const Simulation& sim, const std::string& label, int stage_index) = 0;
  /// One equilibrated level of a suction path (the soil-water characteristic curve).
  virtual void suction_level(const Simulation& sim, double suction, int stage_index) = 0;
};

/// Progress of the current stage as a fraction in [0, 1] (or < 0 if unknown) and a text.
class ProgressSink {
public:
  virtual ~ProgressSink() = default;
  virtual void report(const std::string& stage, double fraction, const std::string& detail,
                      std::int64_t step) = 0;
  /// An equilibrium's convergence: the stress error max |σ − target|/target over the servoed
  /// axes and the tolerance it must fall below, from the equilibrium that began at step
  /// `equilibrium_start` (a stage may hold several, e.g. a suction path's levels).
  virtual void report_error(const std::string& stage, double error, double tolerance,
                            const std::string& detail, std::int64_t step,
                            std::int64_t equilibrium_start) {
    (void)error, (void)tolerance, (void)equilibrium_start;
    report(stage, -1.0, detail, step);
  }
};

/// A stage could not reach its goal (e.g. no stable state within equilibrium.max_steps).
struct StageFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StageDriver {
public:
  StageDriver(Simulation& sim, StageObserver* observer, ProgressSink* progress,
              std::int64_t max_steps, std::int64_t series_interval)
      : sim_(sim), observer_(observer), progress_(progress), max_steps_(max_steps),
        series_interval_(series_interval) {}

  Simulation& sim() { return sim_; }
  /// Starts stage `index` called `name`: the strain reference becomes the current box.
  void begin(int index, const std::string& name);
  /// One step, then a series row every series_interval steps and the physical checks
  /// every kCheckInterval steps (PhysicalFailure if one fails). False when the run's step
  /// limit (engine.max_steps) is reached: the stage must end at once.
  bool advance();
  /// engine.max_steps counts the steps this driver advanced (the run's steps), not the
  /// state's step number: a run from a saved state at step 23,700 still takes max_steps.
  bool step_limit_reached() const { return max_steps_ > 0 && steps_advanced_ >= max_steps_; }
  /// A series row where a stage asks for one (its first and last), then the physical
  /// checks (PhysicalFailure), so that no stage ends on an unchecked state; the impossible
  /// row is kept in the failed run's file as the evidence.
  void sample();
  void snapshot(const std::string& label);
  void progress(double fraction, const std::string& detail);
  void progress_error(double error, double tolerance, const std::string& detail,
                      std::int64_t equilibrium_start) {
    if (progress_)
      progress_->report_error(name_, error, tolerance, detail, sim_.step_count, equilibrium_start);
  }

  Measurements measure() const;
  const std::string& stage_name() const { return name_; }
  int stage_index() const { return index_; }

  /// Stiffness-based PI servo of both walls of axis a towards a normal stress (Pa). With
  /// e = (F − F_target)/ΣKn (m, the overlap change that would cancel the force error if
  /// the wall's contacts were the only springs), each wall moves per step by
  /// gain·e + I, I += integral_gain·e (outwards when pushed too hard), at most max_speed
  /// (m/s). The integral removes the steady lag a proportional servo has when the walls
  /// must keep moving (dilatancy during shear). A wall touching nothing closes in at
  /// max_speed.
  void servo_axis(int axis, double target_stress, double gain, double integral_gain,
                  double max_speed);
  /// True when every axis in `axes` has |σ − target|/target < tolerance and the
  /// unbalanced-force ratio is below threshold.
  bool stable(const std::array<bool, 3>& axes, double target_stress, double tolerance,
              double unbalanced_threshold) const;

private:
  void record(); // a series row, unchecked
  Simulation& sim_;
  StageObserver* observer_;
  ProgressSink* progress_;
  std::int64_t max_steps_, series_interval_;
  std::int64_t steps_advanced_ = 0;
  int index_ = 0;
  std::string name_;
  std::array<double, 3> reference_length_{};
  std::array<double, 3> lower_integral_{}, upper_integral_{}; // m per step
  double reference_volume_ = 0.0;
};

} // namespace pendular::loading
