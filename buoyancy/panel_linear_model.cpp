#include "buoyancy/panel_linear_model.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "buoyancy/panel_forces.h"
#include "ocean/wave_field.h"

namespace seaway::buoyancy {

namespace {

Eigen::Matrix<double, 6, 1> stack(const Wrench& w) {
  Eigen::Matrix<double, 6, 1> v;
  v << w.force_W, w.torque_W;
  return v;
}

}  // namespace

PanelLinearModel::PanelLinearModel(const Hull& hull, double speed,
                                   const PanelLinearModelOptions& opts)
    : hull_(hull), opts_(opts), U_(speed) {
  rho_ = opts.density_kg_m3 > 0.0 ? opts.density_kg_m3 : hull.water_density_kg_m3;
  const Equilibrium e =
      solve_equilibrium(hull.mesh_H, hull.mass_kg, hull.cg_H, rho_, opts.gravity_m_s2);
  eq_ = e.hydrostatics;
  const Eigen::Isometry3d T_WH = attitude_pose(eq_.attitude);
  pose_WB_ = Eigen::Isometry3d::Identity();
  pose_WB_.linear() = T_WH.linear();
  pose_WB_.translation() = T_WH * hull.cg_H;
  M_ = hull.mass_matrix();
  A_ = hull.added_mass;

  // damping: B = −∂τ/∂ν at the steady towed motion, calm water, central differences
  ocean::WaveFieldOptions fo;
  fo.depth_m = opts.depth_m;
  fo.density_kg_m3 = rho_;
  fo.gravity_m_s2 = opts.gravity_m_s2;
  const ocean::WaveField calm({}, fo);
  auto panels = std::make_shared<PanelModel>(hull);
  panels->steady_pressure_drag = opts.steady_pressure_drag;
  panels_ = panels;
  const PanelModel& model = *panels_;
  PanelState state(model);
  Pose pose;
  pose.p_WB = pose_WB_.translation();
  pose.R_WB = pose_WB_.linear();
  const double h = 1e-4 * std::max(1.0, std::abs(U_));
  for (int j = 0; j < 6; ++j) {
    Twist plus, minus;
    plus.v_WB = minus.v_WB = Eigen::Vector3d(U_, 0, 0);
    if (j < 3) {
      plus.v_WB(j) += h;
      minus.v_WB(j) -= h;
    } else {
      plus.w_WB(j - 3) += h;
      minus.w_WB(j - 3) -= h;
    }
    const Eigen::Matrix<double, 6, 1> fp =
        stack(evaluate_panels(model, state, calm, 0.0, pose, plus).total);
    const Eigen::Matrix<double, 6, 1> fm =
        stack(evaluate_panels(model, state, calm, 0.0, pose, minus).total);
    B_.col(j) = -(fp - fm) / (2.0 * h);
  }
  for (int i = 0; i < 6; ++i) B_(i, i) += opts.extra_damping(i);

  // stiffness: C = −∂τ/∂q of the same panel forces about the steady towed state, calm water
  // (q: translations of G and small rotations about world axes at G). At U = 0 this is the
  // hydrostatic stiffness (compared with buoyancy/hydrostatics.h in the tests); at speed it
  // adds the attitude dependence of the damping forces (e.g. the heave force of B33 on a
  // pitched hull moving at U, the U·B33 coupling of strip theory).
  {
    Twist steady;
    steady.v_WB = Eigen::Vector3d(U_, 0, 0);
    const double dq = 1e-5 * std::max(1.0, hull.extent_m().x());
    for (int j = 0; j < 6; ++j) {
      Pose plus = pose, minus = pose;
      if (j < 3) {
        plus.p_WB(j) += dq;
        minus.p_WB(j) -= dq;
      } else {
        const double da = dq / std::max(1.0, hull.extent_m().x());
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(j - 3);
        plus.R_WB = Eigen::AngleAxisd(da, axis).toRotationMatrix() * pose.R_WB;
        minus.R_WB = Eigen::AngleAxisd(-da, axis).toRotationMatrix() * pose.R_WB;
        const Eigen::Matrix<double, 6, 1> fp =
            stack(evaluate_panels(model, state, calm, 0.0, plus, steady).total);
        const Eigen::Matrix<double, 6, 1> fm =
            stack(evaluate_panels(model, state, calm, 0.0, minus, steady).total);
        C_.col(j) = -(fp - fm) / (2.0 * da);
        continue;
      }
      const Eigen::Matrix<double, 6, 1> fp =
          stack(evaluate_panels(model, state, calm, 0.0, plus, steady).total);
      const Eigen::Matrix<double, 6, 1> fm =
          stack(evaluate_panels(model, state, calm, 0.0, minus, steady).total);
      C_.col(j) = -(fp - fm) / (2.0 * dq);
    }
    for (int i = 0; i < 6; ++i) C_(i, i) += opts.extra_stiffness(i);
  }
}

double PanelLinearModel::encounter_frequency(double omega, double mu) const {
  const double k = ocean::wavenumber(omega, opts_.depth_m, opts_.gravity_m_s2);
  return omega - k * U_ * std::cos(mu);
}

Vector6c PanelLinearModel::excitation(double omega, double mu) const {
  // a tiny wave whose elevation at G is a cos(ω_e t) for the hull towed along +x; wave
  // travelling at angle μ from the hull's x axis (toward +y): compass direction 90° − μ.
  const double a = 1e-4 * std::min(1.0, hull_.extent_m().x());
  ocean::WaveFieldOptions fo;
  fo.depth_m = opts_.depth_m;
  fo.density_kg_m3 = rho_;
  fo.gravity_m_s2 = opts_.gravity_m_s2;
  ocean::WaveComponent c;
  c.amplitude_m = a;
  c.omega_rad_s = omega;
  c.direction_rad = M_PI / 2 - mu;
  const double k = ocean::wavenumber(omega, opts_.depth_m, opts_.gravity_m_s2);
  const Eigen::Vector3d G = pose_WB_.translation();
  c.phase_rad = -k * (std::cos(mu) * G.x() + std::sin(mu) * G.y());
  const ocean::WaveField wave({c}, fo), calm({}, fo);
  const PanelModel& model = *panels_;
  PanelState state(model);
  const double we = encounter_frequency(omega, mu);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(U_, 0, 0);
  auto wrench_at = [&](double t, const ocean::WaveField& f) -> Eigen::Matrix<double, 6, 1> {
    Pose pose;
    pose.p_WB = G + Eigen::Vector3d(U_ * t, 0, 0);
    pose.R_WB = pose_WB_.linear();
    PanelOptions po;
    po.fast_kinematics = false;  // double precision for a 1e-4 m wave
    return stack(evaluate_panels(model, state, f, t, pose, tw, po).total);
  };
  using Vec6 = Eigen::Matrix<double, 6, 1>;  // not auto: Eigen expressions would dangle
  const Vec6 f0 = wrench_at(0.0, wave) - wrench_at(0.0, calm);
  const double tq = 0.5 * M_PI / we;
  const Vec6 fq = wrench_at(tq, wave) - wrench_at(tq, calm);
  // F(t) = Re(F̂ e^{iω_e t}): F(0) = Re F̂, F(T/4) = −Im F̂
  Vector6c F;
  for (int i = 0; i < 6; ++i) F(i) = std::complex<double>(f0(i), -fq(i)) / a;
  return F;
}

Vector6c PanelLinearModel::response(double omega, double mu) const {
  const double we = encounter_frequency(omega, mu);
  Eigen::Matrix<std::complex<double>, 6, 6> H;
  const std::complex<double> i(0.0, 1.0);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      H(r, c) = -we * we * (M_(r, c) + A_(r, c)) + i * we * B_(r, c) + C_(r, c);
  return H.fullPivLu().solve(excitation(omega, mu));
}

}  // namespace seaway::buoyancy
