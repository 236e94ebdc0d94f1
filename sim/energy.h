#pragma once
// Mechanical energy of a vessel in calm water, relative to nothing in particular (subtract
// the value at the calm-water equilibrium to get the energy that damping must remove):
//   E = ½ νᵀ (M_RB + A) ν + m g z_G − ρ g ∫_{V_sub} z dV
// ν = (v_B, ω_B) body-axis velocities at G; M_RB the rigid-body mass matrix (Hull::mass_matrix),
// A the hull's added mass (the preconditioned world integrates (M_RB + A) ν̇ = τ, whose kinetic
// energy is ½ νᵀ (M_RB + A) ν); V_sub the part of the closed mesh below z = 0.
// −ρ g ∫_{V_sub} z dV is the exact potential of the hydrostatic pressure p = ρ g max(−z, 0) on
// the closed hull: moving or turning the body by δ changes it by −ρ g ∇ δz (the integrand
// vanishes on the cut z = 0), i.e. the pressure's force ρ g ∇ ẑ and its moment about G. By
// the divergence theorem (the cut z = 0 contributes nothing to either integral)
//   ∫_{V_sub} z dV = ∮ ½ z² n_z dA  over the submerged pieces of the hull surface,
// exact for a polyhedral mesh (z linear on each piece: ∫ z² dA = (A/6)(Σ z_i² + Σ_{i<j} z_i z_j)),
// the same pieces (buoyancy/clipping.h) the panel forces integrate the pressure over.
// Valid only in calm water (no waves): in waves the pressure field is not a potential.
#include <array>
#include <vector>

#include "buoyancy/hull.h"
#include "buoyancy/panel_forces.h"

namespace seaway::sim {

class CalmWaterEnergy {
 public:
  /// hull must outlive the object; rho [kg/m³], g [m/s²].
  CalmWaterEnergy(const buoyancy::Hull& hull, double rho_kg_m3, double g_m_s2);
  /// m g z_G − ρ g ∫_{V_sub} z dV [J].
  double potential_J(const Pose& pose);
  /// ½ νᵀ (M_RB + A) ν [J]; twist in world axes.
  double kinetic_J(const Pose& pose, const Twist& twist) const;
  double total_J(const Pose& pose, const Twist& twist) {
    return kinetic_J(pose, twist) + potential_J(pose);
  }
  /// ∫_{V_sub} z dV [m⁴] and ∇ [m³] of the last potential_J call (tests).
  double last_z_moment_m4() const { return z_moment_; }
  double last_volume_m3() const { return volume_; }

 private:
  const buoyancy::Hull* hull_;
  double rho_, g_;
  buoyancy::TriMesh mesh_B_;
  Eigen::Matrix<double, 6, 6> inertia_;  // M_RB + A
  std::vector<Eigen::Vector3d> w_;       // vertices in the world (scratch, sized once)
  double z_moment_ = 0.0, volume_ = 0.0;
};

}  // namespace seaway::sim
