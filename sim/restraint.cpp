#include "sim/restraint.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "buoyancy/panel_forces.h"
#include "core/error.h"
#include "hydro/database.h"
#include "ocean/angles.h"

namespace seaway::sim {

Restraint soft_restraint(const buoyancy::Hull& hull, double period_s, double damping_ratio) {
  if (!(period_s > 0.0 && std::isfinite(period_s)))
    throw Error("restraint period must be > 0 s, got " + std::to_string(period_s));
  if (!(damping_ratio >= 0.0 && std::isfinite(damping_ratio)))
    throw Error("restraint damping ratio must be >= 0, got " + std::to_string(damping_ratio));
  Restraint r;
  const Eigen::Matrix<double, 6, 6> M = hull.mass_matrix() + hull.added_mass;
  const double wn = 2.0 * M_PI / period_s;
  for (int i : {0, 1, 5}) {
    r.stiffness(i) = M(i, i) * wn * wn;                 // k = (m + a) ω_r²
    r.damping(i) = 2.0 * damping_ratio * M(i, i) * wn;  // c = 2 ζ (m + a) ω_r
  }
  return r;
}

engine::ExternalWrench restraint_wrench(const Restraint& rs, const Carriage& c) {
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return [rs, c, Rz](double t, const Pose& p, const Twist& tw) {
    // carriage at p0 + U t x̂_c; springs and dampers on surge, sway, yaw in its axes
    const Eigen::Vector3d d =
        Rz.transpose() * (p.p_WB - c.p0_W) - Eigen::Vector3d(c.speed_m_s * t, 0, 0);
    const Eigen::Vector3d v = Rz.transpose() * tw.v_WB;
    const Eigen::Matrix3d R = Rz.transpose() * p.R_WB;  // body in carriage axes
    const double yaw = ocean::yaw_of(R);
    Eigen::Vector3d f_c = Eigen::Vector3d::Zero();
    f_c.x() = c.tow_force_N - rs.stiffness(0) * d.x() - rs.damping(0) * (v.x() - c.speed_m_s);
    f_c.y() = -rs.stiffness(1) * d.y() - rs.damping(1) * v.y();
    Wrench f;
    f.force_W = Rz * f_c;
    f.torque_W.z() = -rs.stiffness(5) * yaw - rs.damping(5) * tw.w_WB.z();
    return f;
  };
}

double calm_water_tow_force(const buoyancy::Hull& hull, const Pose& pose, double speed_m_s,
                            const ocean::WaveFieldOptions& fo) {
  if (speed_m_s == 0.0) return 0.0;
  const buoyancy::PanelModel pm(hull);
  buoyancy::PanelState ps(pm);
  const ocean::WaveField calm({}, fo);
  Twist tw;
  const Eigen::Vector3d x_W = pose.R_WB.col(0);
  tw.v_WB = speed_m_s * x_W;
  return -buoyancy::evaluate_panels(pm, ps, calm, 0.0, pose, tw).total.force_W.dot(x_W);
}

double speed_yaw_stiffness(const hydro::Database* db, double U) {
  if (!db || !(U > 0.0) || db->speeds.empty()) return 0.0;
  hydro::InterpolationOptions io;
  io.hold_speed = true;
  double k = U * hydro::damping_inf_at(*db, U, io)(5, 1);  // N ⊃ U B₆₂ ψ
  if (db->speeds.front().speed_m_s == 0.0) {
    for (double w : db->omegas_rad_s)
      k = std::max(k, U * (hydro::radiation_at(*db, w, U, io).damping(5, 1) -
                           hydro::radiation_at(*db, w, 0.0, io).damping(5, 1)));
  }
  return 2.0 * std::max(0.0, k);
}

}  // namespace seaway::sim
