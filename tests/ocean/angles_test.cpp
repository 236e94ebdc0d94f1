// ctest-labels: unit
// The one attitude and compass conversion (ocean/angles.h): known rotations, the edges of the
// ranges (roll (−π, π], pitch [−π/2, π/2], heading [0, 2π)), and round trips.
#include "ocean/angles.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace seaway::ocean {
namespace {

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

TEST(Angles, DegreesAndRadians) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), M_PI);
  EXPECT_DOUBLE_EQ(rad_to_deg(M_PI / 2), 90.0);
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(37.5)), 37.5);
}

TEST(Angles, WrapRanges) {
  EXPECT_EQ(wrap_two_pi(0.0), 0.0);
  EXPECT_FALSE(std::signbit(wrap_two_pi(-0.0)));
  EXPECT_EQ(wrap_two_pi(kTwoPi), 0.0);
  EXPECT_NEAR(wrap_two_pi(-0.25 * kPi), 1.75 * kPi, 1e-15);
  EXPECT_NEAR(wrap_two_pi(5 * kPi), kPi, 1e-14);
  // just below zero: never 2π itself
  EXPECT_LT(wrap_two_pi(-1e-18), kTwoPi);
  EXPECT_GE(wrap_two_pi(-1e-18), 0.0);
  EXPECT_NEAR(wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_EQ(wrap_pi(kPi), kPi);  // (−π, π]: π stays
  EXPECT_NEAR(wrap_pi(-kPi), kPi, 1e-15);
}

TEST(Angles, CompassAndYaw) {
  // north is yaw π/2, east yaw 0, south yaw −π/2 (= 3π/2), west yaw π
  EXPECT_DOUBLE_EQ(compass_to_yaw(0.0), 0.5 * kPi);
  EXPECT_DOUBLE_EQ(compass_to_yaw(0.5 * kPi), 0.0);
  EXPECT_NEAR(yaw_to_compass(0.5 * kPi), 0.0, 1e-15);
  EXPECT_NEAR(yaw_to_compass(0.0), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(yaw_to_compass(kPi), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(yaw_to_compass(-0.5 * kPi), kPi, 1e-15);
  for (double psi = 0.0; psi < kTwoPi; psi += 0.1)
    EXPECT_NEAR(yaw_to_compass(compass_to_yaw(psi)), psi, 1e-14) << psi;
}

TEST(Angles, HeadingRotationPointsBodyXAlongTheCompass) {
  // heading 0: north (+y); 90°: east (+x); 225°: south-west
  EXPECT_TRUE((heading_rotation(0.0).col(0) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
  EXPECT_TRUE((heading_rotation(0.5 * kPi).col(0) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-15);
  const double s = std::sqrt(0.5);
  EXPECT_TRUE((heading_rotation(deg_to_rad(225)).col(0) - Eigen::Vector3d(-s, -s, 0)).norm() <
              1e-15);
  // and body y (port) is 90° anticlockwise of it, z stays up
  EXPECT_TRUE((heading_rotation(0.0).col(1) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
  EXPECT_TRUE((heading_rotation(1.0).col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  for (double psi : {0.0, 0.3, 3.0, 3.2, 6.2})
    EXPECT_NEAR(compass_heading_of(heading_rotation(psi)), psi, 1e-14) << psi;
  // headings given outside [0, 2π) come back wrapped
  EXPECT_NEAR(compass_heading_of(heading_rotation(-1.0)), kTwoPi - 1.0, 1e-14);
  EXPECT_NEAR(compass_heading_of(heading_rotation(7.0)), 7.0 - kTwoPi, 1e-14);
}

TEST(Angles, KnownRotations) {
  // a heel of +0.2 rad about body x: starboard (−y) goes down
  const Attitude r = attitude_of(Rx(0.2));
  EXPECT_NEAR(r.roll_rad, 0.2, 1e-15);
  EXPECT_NEAR(r.pitch_rad, 0.0, 1e-15);
  EXPECT_LT((Rx(0.2) * Eigen::Vector3d(0, -1, 0)).z(), 0.0);
  // +0.1 rad about body y (to port): the bow (+x) goes down
  const Attitude p = attitude_of(Ry(0.1));
  EXPECT_NEAR(p.pitch_rad, 0.1, 1e-15);
  EXPECT_LT((Ry(0.1) * Eigen::Vector3d(1, 0, 0)).z(), 0.0);
  // identity: heading east (yaw 0)
  EXPECT_NEAR(attitude_of(Eigen::Matrix3d::Identity()).heading_rad, 0.5 * kPi, 1e-15);
  // a yaw of 0.3 rad anticlockwise from east: compass 90° − 0.3 rad
  EXPECT_NEAR(attitude_of(Rz(0.3)).heading_rad, 0.5 * kPi - 0.3, 1e-15);
}

TEST(Angles, RangeEdges) {
  // roll past 90° (capsized): still recovered exactly within (−π, π]
  EXPECT_NEAR(attitude_of(Rx(2.5)).roll_rad, 2.5, 1e-14);
  EXPECT_NEAR(attitude_of(Rx(-2.5)).roll_rad, -2.5, 1e-14);
  EXPECT_NEAR(std::abs(attitude_of(Rx(kPi)).roll_rad), kPi, 1e-14);
  // pitch at ±90°: asin clamps against rounding, never NaN
  const Attitude up = attitude_of(Ry(0.5 * kPi));
  EXPECT_FALSE(std::isnan(up.pitch_rad));
  EXPECT_NEAR(up.pitch_rad, 0.5 * kPi, 1e-7);
  EXPECT_NEAR(attitude_of(Ry(-0.5 * kPi)).pitch_rad, -0.5 * kPi, 1e-7);
  // heading just west of north is near 2π, never negative
  const double h = attitude_of(heading_rotation(-1e-9)).heading_rad;
  EXPECT_GE(h, 0.0);
  EXPECT_LT(h, kTwoPi);
  EXPECT_NEAR(h, kTwoPi - 1e-9, 1e-12);
}

TEST(Angles, RoundTrip) {
  for (double roll : {-2.0, -0.3, 0.0, 0.1, 1.2, 3.0})
    for (double pitch : {-1.4, -0.2, 0.0, 0.05, 1.0})
      for (double hdg : {0.0, 0.7, 3.1, 4.0, 6.0}) {
        const Attitude a{roll, pitch, hdg};
        const Eigen::Matrix3d R = rotation_of(a);
        // R_WB = Rz(π/2 − ψ) Ry(pitch) Rx(roll), written out
        EXPECT_TRUE((R - Rz(0.5 * kPi - hdg) * Ry(pitch) * Rx(roll)).norm() < 1e-14);
        const Attitude b = attitude_of(R);
        EXPECT_NEAR(b.roll_rad, roll, 1e-12) << roll << " " << pitch << " " << hdg;
        EXPECT_NEAR(b.pitch_rad, pitch, 1e-12) << roll << " " << pitch << " " << hdg;
        // (north may come back as 2π − ε: equal as directions)
        EXPECT_NEAR(wrap_pi(b.heading_rad - hdg), 0.0, 1e-12) << roll << " " << pitch << " " << hdg;
        EXPECT_GE(b.heading_rad, 0.0);
        EXPECT_LT(b.heading_rad, kTwoPi);
        EXPECT_TRUE((rotation_of(b) - R).norm() < 1e-12);
      }
}

TEST(Angles, ZyxEulerRoundTripAndGimbalLock) {
  for (double yaw : {-3.0, -0.4, 0.0, 1.0, 3.1})
    for (double pitch : {-1.5, -0.3, 0.0, 0.8, 1.5})
      for (double roll : {-2.5, 0.0, 0.2, 3.0}) {
        const Eigen::Matrix3d R = Rz(yaw) * Ry(pitch) * Rx(roll);
        EXPECT_TRUE((rotation_of(ZyxEuler{yaw, pitch, roll}) - R).norm() < 1e-14);
        const ZyxEuler e = zyx_euler_of(R);
        EXPECT_NEAR(e.yaw_rad, yaw, 1e-10);
        EXPECT_NEAR(e.pitch_rad, pitch, 1e-10);
        EXPECT_NEAR(e.roll_rad, roll, 1e-10);
      }
  // straight up: roll and yaw are the same axis; all of it goes into yaw, and the rotation
  // comes back
  const Eigen::Matrix3d up = Rz(0.3) * Ry(0.5 * kPi) * Rx(0.2);
  const ZyxEuler e = zyx_euler_of(up);
  EXPECT_EQ(e.roll_rad, 0.0);
  EXPECT_NEAR(e.pitch_rad, 0.5 * kPi, 1e-7);
  EXPECT_LT((rotation_of(e) - up).norm(), 1e-6);
  // attitude_of shares it: roll and pitch are the Z-Y-X ones of R_WB
  const Eigen::Matrix3d R = Rz(1.1) * Ry(-0.2) * Rx(0.4);
  EXPECT_EQ(attitude_of(R).roll_rad, zyx_euler_of(R).roll_rad);
  EXPECT_EQ(attitude_of(R).pitch_rad, zyx_euler_of(R).pitch_rad);
}

}  // namespace
}  // namespace seaway::ocean
