#pragma once
// The vocabulary every module shares (DESIGN.md, "Conventions"): a body's pose and twist in the
// world frame W (right-handed, z up, x east, y north; mean free surface z = 0), wrenches about
// G in world or body axes (body frame B: x forward, y port, z up, origin at G), and the 6×6 and
// 6-vectors of rigid-body dynamics (order surge, sway, heave, roll, pitch, yaw). Names carry
// their frames as Drake's do: p_WB is the position of B in W, R_WB rotates B's axes into W's.
#include <Eigen/Core>
#include <complex>

namespace seaway {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;

/// Position and orientation of the body frame B (origin at G) in the world.
struct Pose {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();      ///< position of G [m]
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< rotation body -> world
};

/// Velocity of the body in world axes.
struct Twist {
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  ///< velocity of G [m/s]
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  ///< angular velocity [rad/s]
};

/// Force and moment about G, world axes.
struct Wrench {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();  ///< [N m]
  Wrench& operator+=(const Wrench& o) {
    force_W += o.force_W;
    torque_W += o.torque_W;
    return *this;
  }
};

/// Force and moment about G, body axes.
struct BodyWrench {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();  ///< [N m]
  BodyWrench& operator+=(const BodyWrench& o) {
    force_B += o.force_B;
    torque_B += o.torque_B;
    return *this;
  }
};

/// The world-axes wrench of a body-axes one at orientation R_WB.
inline Wrench to_world(const Eigen::Matrix3d& R_WB, const BodyWrench& b) {
  return {R_WB * b.force_B, R_WB * b.torque_B};
}

}  // namespace seaway
