#include "sim/manoeuvres.h"

#include <cmath>
#include <limits>

#include "ocean/constants.h"

namespace seaway::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t first_at(const std::vector<TrackSample>& track, double start_s) {
  std::size_t i = 0;
  while (i < track.size() && track[i].t_s < start_s - 1e-9) ++i;
  return i;
}

// course direction and its starboard normal for compass heading psi (x east, y north)
struct Axes {
  double dx, dy, nx, ny;
};
Axes axes(double psi) { return {std::sin(psi), std::cos(psi), std::cos(psi), -std::sin(psi)}; }

double seg(const TrackSample& a, const TrackSample& b) {
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}
}  // namespace

double unwrap_heading(double previous, double h) {
  return previous + std::remainder(h - previous, 2.0 * M_PI);
}

TurningCircle turning_circle(const std::vector<TrackSample>& track, double start_s) {
  TurningCircle r;
  const std::size_t i0 = first_at(track, start_s);
  if (i0 >= track.size()) return r;
  const TrackSample& s0 = track[i0];
  const Axes a = axes(s0.heading_rad);
  for (std::size_t k = i0 + 1; k < track.size(); ++k) {
    const double c0 = std::abs(track[k - 1].heading_rad - s0.heading_rad);
    const double c1 = std::abs(track[k].heading_rad - s0.heading_rad);
    for (const double target : {0.5 * M_PI, M_PI}) {
      if (!(c0 < target && c1 >= target)) continue;
      // linear interpolation between the samples at the crossing
      const double f = (target - c0) / (c1 - c0);
      const double x = track[k - 1].x_m + f * (track[k].x_m - track[k - 1].x_m) - s0.x_m;
      const double y = track[k - 1].y_m + f * (track[k].y_m - track[k - 1].y_m) - s0.y_m;
      const double t = track[k - 1].t_s + f * (track[k].t_s - track[k - 1].t_s) - s0.t_s;
      if (target < 1.0 * M_PI) {
        r.reached_90 = true;
        r.advance_m = x * a.dx + y * a.dy;
        r.transfer_m = std::abs(x * a.nx + y * a.ny);
        r.time_to_90_s = t;
      } else {
        r.reached_180 = true;
        r.tactical_diameter_m = std::abs(x * a.nx + y * a.ny);
        r.time_to_180_s = t;
        return r;
      }
    }
  }
  return r;
}

ZigZag zigzag(const std::vector<TrackSample>& track, double start_s, double switch_rad,
              bool first_to_starboard) {
  ZigZag z;
  z.first_overshoot_deg = z.second_overshoot_deg = z.initial_turning_m = kNaN;
  const std::size_t i0 = first_at(track, start_s);
  if (i0 >= track.size()) return z;
  const double psi0 = track[i0].heading_rad;
  const double s = first_to_starboard ? 1.0 : -1.0;  // starboard rudder: heading increases
  double length = 0.0, peak = -1e300;
  // phase 0: before reversal 1; 1: after reversal 1 (peak of dev); 2: overshoot 1 complete,
  // waiting for reversal 2; 3: after reversal 2 (peak of −dev); 4: done
  int phase = 0;
  for (std::size_t k = i0; k < track.size(); ++k) {
    if (k > i0) length += seg(track[k - 1], track[k]);
    const double dev = s * (track[k].heading_rad - psi0);
    switch (phase) {
      case 0:
        if (dev >= switch_rad) {
          z.initial_turning_m = length;
          z.reversals = 1;
          phase = 1;
          peak = dev;
        }
        break;
      case 1:
        peak = std::max(peak, dev);
        if (dev < switch_rad) {
          z.first_overshoot_deg = ocean::rad_to_deg(peak - switch_rad);
          phase = 2;
        }
        break;
      case 2:
        if (-dev >= switch_rad) {
          z.reversals = 2;
          phase = 3;
          peak = -dev;
        }
        break;
      case 3:
        peak = std::max(peak, -dev);
        if (-dev < switch_rad) {
          z.second_overshoot_deg = ocean::rad_to_deg(peak - switch_rad);
          phase = 4;
        }
        break;
      default:
        if (dev >= switch_rad && z.reversals == 2) z.reversals = 3;
        break;
    }
  }
  return z;
}

Stopping stopping(const std::vector<TrackSample>& track, double start_s) {
  Stopping r;
  const std::size_t i0 = first_at(track, start_s);
  if (i0 >= track.size()) return r;
  const TrackSample& s0 = track[i0];
  const Axes a = axes(s0.heading_rad);
  double length = 0.0;
  for (std::size_t k = i0 + 1; k < track.size(); ++k) {
    const TrackSample& p = track[k - 1];
    const TrackSample& q = track[k];
    if (q.u_m_s <= 0.0 && p.u_m_s > 0.0) {
      const double f = p.u_m_s / (p.u_m_s - q.u_m_s);
      const double x = p.x_m + f * (q.x_m - p.x_m) - s0.x_m;
      const double y = p.y_m + f * (q.y_m - p.y_m) - s0.y_m;
      r.stopped = true;
      r.track_reach_m = length + f * seg(p, q);
      r.head_reach_m = x * a.dx + y * a.dy;
      r.lateral_deviation_m = std::abs(x * a.nx + y * a.ny);
      r.time_s = p.t_s + f * (q.t_s - p.t_s) - s0.t_s;
      return r;
    }
    length += seg(p, q);
  }
  r.track_reach_m = length;
  return r;
}

ZigZagPilot::ZigZagPilot(double start_s, double rudder_rad, double switch_rad,
                         bool first_to_starboard)
    : start_s_(start_s),
      delta_(std::abs(rudder_rad)),
      psi_(std::abs(switch_rad)),
      side_(first_to_starboard ? 1 : -1) {}

double ZigZagPilot::rudder(double t_s, double heading_rad) {
  if (t_s < start_s_ - 1e-9) return kNaN;
  if (!started_) {
    started_ = true;
    psi0_ = heading_rad;
  }
  // the heading change toward the side the rudder is on reached ψ: reverse
  if (side_ * (heading_rad - psi0_) >= psi_) {
    side_ = -side_;
    ++reversals_;
  }
  // starboard rudder (side +1) is a negative rudder_rad (> 0 is to port)
  return -side_ * delta_;
}

}  // namespace seaway::sim
