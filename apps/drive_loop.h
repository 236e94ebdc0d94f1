#pragma once
// `seaway drive`'s fixed-step loop: the physics advances in whole substeps of the scenario's
// time step, in real time × the time scale, decoupled from the frame rate (a frame runs as
// many substeps as the wall time it took asks for, carrying the fraction over). Telemetry is
// sampled at fixed simulated times (every log interval, exactly: the loop stops at each).
// No window, no GL: tested headless (tests/apps/drive_loop_test.cpp).
#include <functional>

#include "apps/drive_sim.h"

namespace seaway::apps {

class FixedStepLoop {
 public:
  /// log_interval_s: simulated time between telemetry samples; budget_ms: wall time of
  /// physics a frame may take before the backlog is dropped (a machine that cannot keep up
  /// runs slower than real time; the real-time factor shows it).
  explicit FixedStepLoop(double log_interval_s = 0.1, double budget_ms = 50.0);
  /// Starts (or restarts after a reset) at the simulation's current time: no backlog, and
  /// the first sample due one log interval on.
  void restart(const DriveSim& sim);
  /// Advances sim by wall_dt_s × time_scale (plus the carried fraction of a substep),
  /// calling on_log() each time a sample is due. Returns the substeps run.
  long advance(DriveSim& sim, double wall_dt_s, double time_scale,
               const std::function<void()>& on_log);
  double log_interval_s() const { return log_dt_; }
  double next_log_s() const { return next_log_; }
  /// True when the last advance() dropped its backlog to stay within the budget.
  bool dropped() const { return dropped_; }

 private:
  double log_dt_, budget_ms_;
  double debt_ = 0.0, next_log_ = 0.0;
  bool dropped_ = false;
};

}  // namespace seaway::apps
