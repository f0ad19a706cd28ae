#include "io/progress.hpp"
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <utility>

namespace pendular::io {

Progress::Progress(bool terminal, double log_interval, LogLine log_line)
    : terminal_(terminal && isatty(STDERR_FILENO)), log_interval_(log_interval),
      log_line_(std::move(log_line)) {}

void Progress::begin_stage(const std::string& stage, std::int64_t step, Clock::time_point now) {
  finish_line();
  stage_ = stage;
  stage_start_ = last_log_ = now;
  stage_first_step_ = step;
  equilibrium_start_ = -1;
  errors_.clear();
}

double Progress::rate(std::int64_t step, Clock::time_point now) const {
  const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
  return elapsed > 0 ? double(step - stage_first_step_) / elapsed : 0.0;
}

void Progress::report(const std::string& stage, double fraction, const std::string& detail,
                      std::int64_t step) {
  if (!terminal_ && !(log_interval_ > 0)) return;
  const auto now = Clock::now();
  if (stage != stage_) {
    begin_stage(stage, step, now);
    first_fraction_ = fraction;
  }
  std::string eta = "ETA ?";
  // The clock starts at the stage's first report: the fraction done since then is f − f0.
  if (fraction > first_fraction_ && first_fraction_ >= 0.0 && fraction <= 1.0) {
    const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
    char text[48];
    std::snprintf(text, sizeof text, "ETA %.3g s",
                  elapsed * (1.0 - fraction) / (fraction - first_fraction_));
    eta = text;
  }
  emit(stage, step, detail, eta, now);
}

void Progress::report_error(const std::string& stage, double error, double tolerance,
                            const std::string& detail, std::int64_t step,
                            std::int64_t equilibrium_start) {
  if (!terminal_ && !(log_interval_ > 0)) return;
  const auto now = Clock::now();
  if (stage != stage_) begin_stage(stage, step, now);
  if (equilibrium_start != equilibrium_start_) { // a new target (a suction path's next level)
    equilibrium_start_ = equilibrium_start;
    errors_.clear();
  }
  if (error > 0 && std::isfinite(error)) {
    if (errors_.size() == kErrorWindow) errors_.erase(errors_.begin());
    errors_.push_back({step, std::log(error)});
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s, stress error %.3g (tolerance %.3g)", detail.c_str(), error,
                tolerance);
  emit(stage, step, text, error_eta(error, tolerance, step, now), now);
}

std::string Progress::error_eta(double error, double tolerance, std::int64_t step,
                                Clock::time_point now) const {
  if (error < tolerance) return "ETA: stress within tolerance, unbalanced force settling";
  if (errors_.size() < 3) return "ETA: stress error not yet measured over 3 reports";
  // Least-squares slope of ln e against the step over the window.
  double ms = 0, me = 0;
  for (const ErrorPoint& p : errors_) ms += double(p.step), me += p.log_error;
  ms /= double(errors_.size());
  me /= double(errors_.size());
  double sse = 0, sss = 0;
  for (const ErrorPoint& p : errors_) {
    sse += (double(p.step) - ms) * (p.log_error - me);
    sss += (double(p.step) - ms) * (double(p.step) - ms);
  }
  const double slope = sss > 0 ? sse / sss : 0.0; // per step
  if (!(slope < 0)) return "ETA: stress error not yet decreasing";
  const double steps_left = (std::log(tolerance) - std::log(error)) / slope;
  const double r = rate(step, now);
  if (!(r > 0)) return "ETA ?";
  char text[48];
  std::snprintf(text, sizeof text, "ETA %.3g s", steps_left / r);
  return text;
}

void Progress::emit(const std::string& stage, std::int64_t step, const std::string& detail,
                    const std::string& eta, Clock::time_point now) {
  const double r = rate(step, now);
  if (log_interval_ > 0 && now - last_log_ >= std::chrono::duration<double>(log_interval_)) {
    last_log_ = now;
    char line[512];
    std::snprintf(line, sizeof line, "progress: stage '%s' step %lld, %s, %.3g steps/s, %s",
                  stage.c_str(), static_cast<long long>(step), detail.c_str(), r, eta.c_str());
    log_line_(line);
  }
  if (!terminal_ || now - last_terminal_ < std::chrono::milliseconds(250)) return;
  last_terminal_ = now;
  std::fprintf(stderr, "\r\033[K[%s] step %lld  %s  %.3g steps/s  %s", stage.c_str(),
               static_cast<long long>(step), detail.c_str(), r, eta.c_str());
  std::fflush(stderr);
  line_open_ = true;
}

void Progress::finish_line() {
  if (line_open_) std::fputc('\n', stderr);
  line_open_ = false;
  stage_.clear(); // the next report starts a stage afresh, even one of the same name
}

} // namespace pendular::io
