#pragma once
// The one place for angle conventions (docs/engine.md, "Frames and angles"):
//   world W: x east, y north, z up; body B: x forward, y to port, z up.
//   compass heading ψ: direction of body x, clockwise from north, in [0, 2π);
//   yaw ϑ: the same direction counter-clockwise from east (about z up): ϑ = π/2 − ψ.
//   R_WB = Rz(ϑ) Ry(pitch') Rx(roll) with roll > 0 starboard down and pitch > 0 bow down
//   (pitch' = pitch: a positive rotation about body y, which points to port, lowers the bow).
// Ranges returned: roll (−π, π], pitch [−π/2, π/2], heading [0, 2π).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ocean/constants.h"

namespace seaway::ocean {

/// An angle wrapped to [0, 2π) [rad].
inline double wrap_two_pi(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w + 0.0;  // −tiny + 2π can round up to 2π; + 0.0: no −0
}

/// An angle wrapped to (−π, π] [rad].
inline double wrap_pi(double a) {
  double w = wrap_two_pi(a);
  return w > kPi ? w - kTwoPi : w;
}

/// Compass heading ψ (clockwise from north) → yaw about z up from east: ϑ = π/2 − ψ [rad],
/// not wrapped.
inline constexpr double compass_to_yaw(double heading_rad) { return 0.5 * kPi - heading_rad; }

/// Yaw about z up from east → compass heading ψ = π/2 − ϑ in [0, 2π) [rad].
inline double yaw_to_compass(double yaw_rad) { return wrap_two_pi(0.5 * kPi - yaw_rad); }

/// The rotation taking body x to compass heading ψ (level): Rz(π/2 − ψ).
inline Eigen::Matrix3d heading_rotation(double heading_rad) {
  return Eigen::AngleAxisd(compass_to_yaw(heading_rad), Eigen::Vector3d::UnitZ())
      .toRotationMatrix();
}

/// Compass heading of body x in [0, 2π): atan2(east, north) of R_WB's first column. Exact for
/// any attitude whose body x is not vertical (then 0).
inline double compass_heading_of(const Eigen::Matrix3d& R_WB) {
  return wrap_two_pi(std::atan2(R_WB(0, 0), R_WB(1, 0)));
}

/// Compass direction of a horizontal world vector (east, north) — e.g. the course over ground of
/// a velocity — clockwise from north in [0, 2π) [rad]; 0 for the zero vector.
inline double compass_of(double east, double north) { return wrap_two_pi(std::atan2(east, north)); }

/// Yaw of a rotation about z: the angle of its first column from the x axis, counter-clockwise,
/// in (−π, π] [rad] (e.g. a body's yaw in a carriage's axes).
inline double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

/// Z-Y-X (yaw, pitch, roll) Euler angles of R = Rz(yaw) Ry(pitch) Rx(roll), the one decomposition
/// every attitude in seaway uses (attitude_of below; DIS orientation in net/geodesy.h):
/// pitch = asin(−R₃₁) (clamped), roll = atan2(R₃₂, R₃₃), yaw = atan2(R₂₁, R₁₁); at gimbal lock
/// (|R₃₁| = 1 to 1e-12) roll = 0 and the whole rotation about z goes into yaw = atan2(−R₁₂, R₂₂).
struct ZyxEuler {
  double yaw_rad = 0.0, pitch_rad = 0.0, roll_rad = 0.0;
};
inline ZyxEuler zyx_euler_of(const Eigen::Matrix3d& R) {
  ZyxEuler e;
  e.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12) {
    e.roll_rad = 0.0;
    e.yaw_rad = std::atan2(-R(0, 1), R(1, 1));
  } else {
    e.yaw_rad = std::atan2(R(1, 0), R(0, 0));
    e.roll_rad = std::atan2(R(2, 1), R(2, 2));
  }
  return e;
}
inline Eigen::Matrix3d rotation_of(const ZyxEuler& e) {
  return (Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Roll, pitch and compass heading of a body (ranges in the header comment).
struct Attitude {
  double roll_rad = 0.0;     ///< about body x, starboard down > 0, (−π, π]
  double pitch_rad = 0.0;    ///< about body y, bow down > 0, [−π/2, π/2]
  double heading_rad = 0.0;  ///< compass heading of body x, [0, 2π)
};

/// Attitude of R_WB = Rz(π/2 − ψ) Ry(pitch) Rx(roll): roll = atan2(R₃₂, R₃₃),
/// pitch = asin(−R₃₁) (clamped against rounding), ψ from the first column.
inline Attitude attitude_of(const Eigen::Matrix3d& R_WB) {
  const ZyxEuler e = zyx_euler_of(R_WB);
  Attitude a;
  a.roll_rad = e.roll_rad;
  a.pitch_rad = e.pitch_rad;
  a.heading_rad = compass_heading_of(R_WB);
  return a;
}

/// The rotation of an attitude: Rz(π/2 − ψ) Ry(pitch) Rx(roll) (inverse of attitude_of).
inline Eigen::Matrix3d rotation_of(const Attitude& a) {
  return rotation_of(ZyxEuler{compass_to_yaw(a.heading_rad), a.pitch_rad, a.roll_rad});
}

}  // namespace seaway::ocean
