// ctest-labels: unit
// IMO manoeuvre measures on synthetic tracks with known answers: a perfect circle (advance =
// transfer = R, tactical diameter = 2R), a sinusoidal heading (overshoots = amplitude − ψ), a
// linear deceleration (track reach = u0 T / 2); and the zig-zag pilot on a first-order
// Nomoto ship (T r' + r = K δ).
#include "sim/manoeuvres.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ocean/angles.h"

namespace seaway::sim {
namespace {

// heading north at the origin for t < t0, then a starboard circle of radius R at speed U
std::vector<TrackSample> circle(double R, double U, double t0, double dt, double t_end) {
  std::vector<TrackSample> tr;
  for (double t = 0; t <= t_end; t += dt) {
    TrackSample s;
    s.t_s = t;
    s.u_m_s = U;
    if (t < t0) {
      s.y_m = U * (t - t0);
    } else {
      const double th = U * (t - t0) / R;  // heading change
      s.heading_rad = th;
      s.x_m = R - R * std::cos(th);
      s.y_m = R * std::sin(th);
    }
    tr.push_back(s);
  }
  return tr;
}

TEST(Manoeuvres, TurningCircleOfAPerfectCircle) {
  const double R = 300, U = 7;
  const auto tr = circle(R, U, 20, 0.05, 20 + 1.2 * M_PI * R / U);
  const TurningCircle tc = turning_circle(tr, 20);
  ASSERT_TRUE(tc.reached_90);
  ASSERT_TRUE(tc.reached_180);
  EXPECT_NEAR(tc.advance_m, R, 1e-3 * R);
  EXPECT_NEAR(tc.transfer_m, R, 1e-3 * R);
  EXPECT_NEAR(tc.tactical_diameter_m, 2 * R, 1e-3 * R);
  EXPECT_NEAR(tc.time_to_90_s, 0.5 * M_PI * R / U, 0.05);
  EXPECT_NEAR(tc.time_to_180_s, M_PI * R / U, 0.05);
}

TEST(Manoeuvres, TurningCircleIsIndependentOfTheOriginalCourse) {
  // the same circle rotated to start heading 135° (south-east) and turning to port
  const double R = 250, U = 6;
  auto tr = circle(R, U, 0, 0.05, 1.1 * M_PI * R / U);
  const double psi0 = ocean::deg_to_rad(135);
  for (auto& s : tr) {
    // mirror (port turn) then rotate the compass frame by psi0
    const double x = -s.x_m, y = s.y_m;
    s.x_m = x * std::cos(psi0) + y * std::sin(psi0);
    s.y_m = -x * std::sin(psi0) + y * std::cos(psi0);
    s.heading_rad = psi0 - s.heading_rad;
  }
  const TurningCircle tc = turning_circle(tr, 0);
  EXPECT_NEAR(tc.advance_m, R, 1e-3 * R);
  EXPECT_NEAR(tc.tactical_diameter_m, 2 * R, 1e-3 * R);
}

TEST(Manoeuvres, ZigZagOvershootsOfASinusoidalHeading) {
  // heading change 15° sin(ω t) after t0: with ψ = 10° the overshoots are 5° each
  std::vector<TrackSample> tr;
  const double w = 2 * M_PI / 100;
  for (double t = 0; t < 300; t += 0.05) {
    TrackSample s;
    s.t_s = t;
    s.u_m_s = 5;
    s.y_m = 5 * t;
    s.heading_rad = 0.3 + (t < 10 ? 0 : ocean::deg_to_rad(15) * std::sin(w * (t - 10)));
    tr.push_back(s);
  }
  const ZigZag z = zigzag(tr, 10, ocean::deg_to_rad(10), true);
  EXPECT_NEAR(z.first_overshoot_deg, 5, 1e-3);
  EXPECT_NEAR(z.second_overshoot_deg, 5, 1e-3);
  EXPECT_GE(z.reversals, 3);
  // 10° reached at sin = 2/3: t = asin(2/3)/ω, track 5 m/s × that
  EXPECT_NEAR(z.initial_turning_m, 5 * std::asin(2.0 / 3.0) / w, 0.5);
  // first rudder to port: the same heading reads as never reaching −10° first
  const ZigZag zp = zigzag(tr, 10, ocean::deg_to_rad(10), false);
  EXPECT_NEAR(zp.first_overshoot_deg, 5, 1e-3);  // mirrored: the port leg comes second
  EXPECT_TRUE(std::isnan(zp.second_overshoot_deg) || zp.second_overshoot_deg >= 0);
}

TEST(Manoeuvres, StoppingTrackReachOfALinearDeceleration) {
  const double u0 = 7, T = 200;
  std::vector<TrackSample> tr;
  double y = 0;
  for (double t = 0; t < 400; t += 0.05) {
    const double u = t < 20 ? u0 : u0 * (1 - (t - 20) / T);
    TrackSample s{t, 0.0, y, 0.0, u};
    tr.push_back(s);
    y += std::max(u, 0.0) * 0.05;
  }
  const Stopping sp = stopping(tr, 20);
  ASSERT_TRUE(sp.stopped);
  EXPECT_NEAR(sp.track_reach_m, u0 * T / 2, 1.0);
  EXPECT_NEAR(sp.head_reach_m, u0 * T / 2, 1.0);
  EXPECT_NEAR(sp.time_s, T, 0.1);
  EXPECT_NEAR(sp.lateral_deviation_m, 0, 1e-9);
}

TEST(Manoeuvres, ZigZagPilotOnANomotoShip) {
  // first-order Nomoto model T r' + r = K δ (Nomoto 1957), δ > 0 to port turns to port, i.e.
  // decreases the compass heading: r_compass = −r
  const double K = 0.1, T = 10, dt = 0.05;
  ZigZagPilot pilot(5, ocean::deg_to_rad(10), ocean::deg_to_rad(10), true);
  double psi = 0, r = 0;
  std::vector<TrackSample> tr;
  for (double t = 0; t < 400; t += dt) {
    const double d = pilot.rudder(t, psi);
    const double delta = std::isnan(d) ? 0 : d;
    r += dt * (K * (-delta) - r) / T;
    psi += dt * r;
    tr.push_back({t, 0, 0, psi, 5});
  }
  EXPECT_GE(pilot.reversals(), 4);
  const ZigZag z = zigzag(tr, 5, ocean::deg_to_rad(10), true);
  EXPECT_GT(z.first_overshoot_deg, 0);
  EXPECT_GT(z.second_overshoot_deg, 0);
  EXPECT_LT(z.first_overshoot_deg, 30);
}

TEST(Manoeuvres, UnwrapHeading) {
  EXPECT_NEAR(unwrap_heading(6.2, 0.1), 0.1 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(unwrap_heading(0.1, 6.2), 6.2 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(unwrap_heading(4 * M_PI + 1, 1.2), 4 * M_PI + 1.2, 1e-12);
}

}  // namespace
}  // namespace seaway::sim
