#include "apps/drive_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace seaway::apps {

FixedStepLoop::FixedStepLoop(double log_interval_s, double budget_ms)
    : log_dt_(log_interval_s), budget_ms_(budget_ms) {}

void FixedStepLoop::restart(const DriveSim& sim) {
  debt_ = 0.0;
  next_log_ = sim.time() + log_dt_;
  dropped_ = false;
}

long FixedStepLoop::advance(DriveSim& sim, double wall_dt_s, double time_scale,
                            const std::function<void()>& on_log) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const double h = sim.substep();
  long steps = 0;
  dropped_ = false;
  debt_ += wall_dt_s * time_scale;
  while (debt_ >= h) {
    // whole substeps, but none past the next sample time
    const int n =
        std::max(1, std::min(static_cast<int>(debt_ / h),
                             static_cast<int>(std::ceil((next_log_ - sim.time()) / h - 1e-9))));
    sim.step(n);
    steps += n;
    debt_ -= n * h;
    if (sim.time() >= next_log_ - 1e-9) {
      if (on_log) on_log();
      next_log_ += log_dt_;
    }
    if (std::chrono::duration<double, std::milli>(Clock::now() - t0).count() > budget_ms_) {
      debt_ = 0.0;  // cannot keep up: drop the backlog
      dropped_ = true;
      break;
    }
  }
  return steps;
}

}  // namespace seaway::apps
