#pragma once
// Progress of long stages, to two places:
// - stderr, when it is a terminal and the run is not quiet: one line rewritten in place;
// - run.log, every `log_interval` seconds of wall clock (output.progress_interval), whatever
//   stderr is and --quiet or not, so that batch runs (Make, Slurm) show how far a stage is.
// A line holds the stage, the step, the stage's own detail (strain, stresses), steps/s and
// an ETA. The clock is read only when a stage reports (every 500 steps in triaxial, every
// 20 stability checks in an equilibrium), never per step; nothing here touches the state.
//
// ETA. A stage with a known fraction f of its goal (triaxial: ε1/ε1_max) extrapolates
// linearly: t·(1 − f)/(f − f0), t and f0 from the stage's first report. An equilibrium
// (compaction, friction, wetting) reports its stress error e = max over axes of
// |σ − σ_target|/σ_target and the tolerance; its ETA fits ln e against the step over the
// last kErrorWindow reports and extrapolates to ln tolerance at the stage's steps/s,
// assuming the recent exponential decay goes on. When that is not honest (too few reports,
// the error not decreasing, the error already under the tolerance while the unbalanced
// force settles) the line says so in words.
#include "loading/stage_driver.hpp"
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace pendular::io {

class Progress : public loading::ProgressSink {
public:
  using LogLine = std::function<void(const std::string&)>;
  /// `terminal`: the stderr line is wanted (not --quiet); it is shown only on a terminal.
  /// `log_interval` (s): 0 writes no progress line to `log_line`.
  Progress(bool terminal, double log_interval, LogLine log_line);
  void report(const std::string& stage, double fraction, const std::string& detail,
              std::int64_t step) override;
  void report_error(const std::string& stage, double error, double tolerance,
                    const std::string& detail, std::int64_t step,
                    std::int64_t equilibrium_start) override;
  /// Ends the terminal line; called at the end of every stage and on a failure.
  void finish_line();

  static constexpr std::size_t kErrorWindow = 5; // reports in the log-linear fit (>= 3)

private:
  using Clock = std::chrono::steady_clock;
  struct ErrorPoint {
    std::int64_t step;
    double log_error;
  };
  void begin_stage(const std::string& stage, std::int64_t step, Clock::time_point now);
  void emit(const std::string& stage, std::int64_t step, const std::string& detail,
            const std::string& eta, Clock::time_point now);
  double rate(std::int64_t step, Clock::time_point now) const; // steps/s in this stage
  std::string error_eta(double error, double tolerance, std::int64_t step,
                        Clock::time_point now) const;

  bool terminal_;
  double log_interval_;
  LogLine log_line_;
  std::string stage_;
  Clock::time_point stage_start_, last_terminal_, last_log_;
  std::int64_t stage_first_step_ = 0;
  double first_fraction_ = -1.0; // the fraction at the stage's first report
  std::int64_t equilibrium_start_ = -1;
  std::vector<ErrorPoint> errors_; // this equilibrium's recent reports, oldest first
  bool line_open_ = false;
};

} // namespace pendular::io
