#pragma once
// The linear frequency-domain model of a hull, obtained by linearising the very panel forces
// the time-domain physics applies (buoyancy/panel_forces.h), so both sides carry the same
// physics:
//   X(ω_e) = [−ω_e² (M + A) + i ω_e B + C]⁻¹ F,   ω_e = ω − k U cos μ
// M: rigid-body mass matrix at G; A: the hull's constant added mass; C: hydrostatic stiffness
// at the free-floating equilibrium (buoyancy/hydrostatics.h) plus any extra springs (the
// towing tank's soft surge/sway/yaw restraint); B = −∂τ/∂ν of the panel and hull damping
// about the steady towed motion (forward speed U, calm water; central differences) — at U = 0
// only the linear terms survive, since |v|v has zero slope at rest; F: the complex amplitude
// of the wrench on the hull held at its mean position (towed at U) in a wave of tiny amplitude
// — Froude–Krylov pressure over the mean wetted surface plus the drag driven by the orbital
// velocity — from two samples a quarter encounter period apart, minus the calm-water wrench
// (the waterline terms are O(a²)). Phases are leads over the wave elevation at G (RAO table
// convention); rotations about G in world-aligned axes (x forward, y port, z up). Valid for
// small motions about equilibrium; radiation and diffraction only through the hull's A and B
// (as on the physics side).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <complex>
#include <limits>
#include <memory>

#include "buoyancy/hull.h"
#include "buoyancy/hydrostatics.h"
#include "core/frames.h"

namespace seaway::buoyancy {

struct PanelLinearModelOptions {
  double density_kg_m3 = 0.0;  ///< 0: the hull's design water
  double gravity_m_s2 = 9.81;
  double depth_m = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, 6, 1> extra_stiffness = Eigen::Matrix<double, 6, 1>::Zero();  ///< diag
  Eigen::Matrix<double, 6, 1> extra_damping = Eigen::Matrix<double, 6, 1>::Zero();    ///< diag
  /// The panel model's pressure drag on the steady forward flow only
  /// (PanelModel::steady_pressure_drag: a hull with a database, as the time domain applies it).
  bool steady_pressure_drag = false;
};

struct PanelModel;  // buoyancy/panel_forces.h

class PanelLinearModel {
 public:
  /// Solves the equilibrium and linearises the panel forces about steady motion at
  /// speed_m_s (hull heading along world +x).
  PanelLinearModel(const Hull& hull, double speed_m_s, const PanelLinearModelOptions& opts = {});

  /// Complex response per unit wave amplitude (surge, sway, heave [m/m]; roll, pitch, yaw
  /// [rad/m]) to a wave of frequency omega [rad/s] at encounter angle mu [rad].
  Vector6c response(double omega_rad_s, double mu_rad) const;
  /// Excitation per unit amplitude [N/m, N m/m], world axes about G.
  Vector6c excitation(double omega_rad_s, double mu_rad) const;
  /// Encounter frequency of a wave of frequency omega at encounter angle mu [rad/s].
  double encounter_frequency(double omega_rad_s, double mu_rad) const;

  const Matrix6d& mass() const { return M_; }
  const Matrix6d& added_mass() const { return A_; }
  const Matrix6d& damping() const { return B_; }
  const Matrix6d& stiffness() const { return C_; }
  const Hydrostatics& equilibrium() const { return eq_; }
  /// Pose of the body frame (origin at G) at equilibrium.
  const Eigen::Isometry3d& pose_WB() const { return pose_WB_; }

 private:
  const Hull& hull_;
  /// The hull's panels, built once (immutable, shared by copies; excitation() is called per
  /// frequency and heading, from several threads at once)
  std::shared_ptr<const PanelModel> panels_;
  PanelLinearModelOptions opts_;
  double rho_, U_;
  Matrix6d M_, A_, B_, C_;
  Hydrostatics eq_;
  Eigen::Isometry3d pose_WB_;
};

}  // namespace seaway::buoyancy
