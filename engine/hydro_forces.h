#pragma once
// Force elements of a hull with a hydrodynamic database (hydro/database.h; docs/physics.md §8,
// "Time domain"): the Cummins (1962) radiation force and the scattered wave excitation.
//
// RadiationElement:  F_r = −A(∞) a_G − B(∞, U) ν' − ∫₀ᵗ K^B(t − τ) ν'(τ) dτ   (body axes, G)
//   ν' = (v_B − U x̂, ω_B), a_G = G's acceleration in body axes (ν̇ + ω × v).
//   - A(∞) replaces the hull's constant added mass in the implicit preconditioner
//     M (M + A)⁻¹ (contribute_added_mass): never a differentiated acceleration.
//   - K^B: the kernel of the database re-expressed for body-axis velocities
//     (hydro::body_axes_radiation; at U = 0 the database itself). With the preconditioner's
//     A(∞)(ω × v) and B(∞, U) on ν' this reproduces the database's seakeeping-frame A(ω, U),
//     B(ω, U) to first order, without counting the speed terms twice (docs/physics.md, "Time
//     domain at forward speed").
//   - The memory integral by the state-space realisation of K^B (hydro/state_space.h; state
//     allocated in make_state, advanced in advance() from ν' after each substep, exact for ν'
//     linear over the substep), or by direct convolution (the reference,
//     hydro::RadiationConvolution) when asked. Kernel and fit are memoised per process.
//   - At U > 0, ν' fed to B(∞, U) and the memory is extrapolated half a substep,
//     1.5 ν'_n − 0.5 ν'_{n−1} (semi-implicit Euler's velocity lags the position by h/2; an O(h)
//     damping error at speed).
//   - The database at the vessel's speed U (interpolated; the nearest speed outside the data).
//   Linear radiation about the mean position and heading: body axes are used as the
//   equilibrium axes (valid for small angular motions).
// DiffractionElement: F_sc = Σ_i a_i Re{X̂_sc(ω_i, β_i, U) e^{−iψ_i}} (hydro/scattered_excitation.h)
//   over the wave field's components at the vessel's current position and heading; ONLY the
//   scattered part (the nonlinear Froude–Krylov and hydrostatic pressure is the pressure
//   element). Rebuilt on a sea-state change (rebind).
#include <complex>
#include <memory>

#include "engine/force_element.h"
#include "hydro/database.h"
#include "hydro/radiation_kernel.h"
#include "hydro/state_space.h"

namespace seaway::engine {

/// The kernel and its state-space fit of one (database, speed): memoised per process.
struct FittedRadiation {
  hydro::RadiationKernel kernel;  ///< on ν' (zero-speed kernel when `displacement`)
  hydro::StateSpaceRadiation ss;
  bool displacement = false;        ///< the speed part is a displacement-driven memory
  hydro::RadiationKernel kernel_u;  ///< K_P (hydro::displacement_radiation), input −U ζ
  hydro::StateSpaceRadiation ss_u;
};

class RadiationElement final : public ForceElement {
 public:
  /// Fits the state space (or samples the kernel for the convolution) once, at speed U. With
  /// the rigid-body mass matrix (about G, body axes) the database's equivalent linear viscous
  /// damping (hydro::equivalent_viscous_damping: Ikeda's roll damping of strip theory) acts on
  /// ν' beside B(∞); without it (nullptr) it is left out.
  RadiationElement(std::shared_ptr<const hydro::Database> db, double speed_m_s, double substep_s,
                   bool convolution = false, const Matrix6d* rigid_body_mass = nullptr);
  const char* name() const override { return "radiation"; }
  void contribute_added_mass(Matrix6d& A) const override;
  std::unique_ptr<ElementState> make_state(const VesselModel& vessel) const override;
  void add_wrench(const ForceInput& in, ElementState* state, BodyWrench& acc) const override;
  void advance(const ForceInput& in, ElementState* state) const override;
  const hydro::StateSpaceRadiation& state_space() const { return fit_->ss; }
  const FittedRadiation& fit() const { return *fit_; }
  /// The memory's total frequency response on ν', K̂(ω) (the memory wrench is −K̂ ν'), from the
  /// fitted state spaces (or the sampled kernels with the convolution).
  Eigen::Matrix<std::complex<double>, 6, 6> memory_response(double omega_rad_s) const;
  const hydro::RadiationKernel& kernel() const { return fit_->kernel; }
  /// A(∞, U) (into the preconditioner) and the database's B(∞, U) (on ν').
  const Matrix6d& added_mass_inf() const { return a_inf_; }
  const Matrix6d& damping_inf() const { return b_inf_; }
  /// The equivalent linear viscous damping applied beside B(∞) (zero when none).
  const Matrix6d& viscous_damping() const { return b_visc_; }
  double speed_m_s() const { return U_; }
  /// ν' = (v_B − U x̂, ω_B): the velocity radiation acts on.
  Eigen::Matrix<double, 6, 1> perturbation(const ForceInput& in) const;

 private:
  std::shared_ptr<const hydro::Database> db_;
  double h_;
  bool convolution_;
  double U_;
  std::shared_ptr<const FittedRadiation> fit_;
  Matrix6d a_inf_, b_inf_, b_visc_ = Matrix6d::Zero();
};

class DiffractionElement final : public ForceElement {
 public:
  DiffractionElement(std::shared_ptr<const hydro::Database> db, double speed_m_s);
  const char* name() const override { return "diffraction"; }
  std::unique_ptr<ElementState> make_state(const VesselModel& vessel) const override;
  void rebind(const ocean::WaveField& field, ElementState* state) const override;
  void add_wrench(const ForceInput& in, ElementState* state, BodyWrench& acc) const override;

 private:
  std::shared_ptr<const hydro::Database> db_;
  double U_;
};

/// The hull's linear manoeuvring damping beside a database (docs/physics.md, "Manoeuvring
/// beside a database"): F = −D_r ν', ν' = (v_B − U x̂, ω_B), with D_r =
/// hydro::manoeuvring_residual(db, U, B_m) — the hull's total steady surge–sway–yaw derivatives
/// B_m less what the radiation already applies at ω → 0 (the Munk moment U A₂₂ and the rest of
/// B^B(0, U)), so radiation plus this element give a slow drift or turn exactly B_m, and the
/// lift the potential flow lacks (Y_v, N_r's viscous part) is kept at wave frequencies too.
class ManoeuvringElement final : public ForceElement {
 public:
  ManoeuvringElement(const hydro::Database& db, double speed_m_s, const Matrix6d& total);
  const char* name() const override { return "manoeuvring"; }
  void add_wrench(const ForceInput& in, ElementState* state, BodyWrench& acc) const override;
  const Matrix6d& residual() const { return residual_; }

 private:
  double U_;
  Matrix6d residual_;
};

/// True when the database has scattered excitation (a diffraction element makes sense).
bool has_scattered_excitation(const hydro::Database& db);

}  // namespace seaway::engine
