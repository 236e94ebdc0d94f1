#pragma once
// Force elements of a hull with a hydrodynamic database (hydro/database.h; docs/physics.md §8,
// "Time domain"): the Cummins (1962) radiation force and the scattered wave excitation.
//
// RadiationElement:  F_r = −A(∞) ν̇ − B(∞) ν − ∫₀ᵗ K(t − τ) ν(τ) dτ      (body axes, about G)
//   - A(∞) replaces the hull's constant added mass in the implicit preconditioner
//     M (M + A)⁻¹ (contribute_added_mass): never a differentiated acceleration.
//   - The memory integral by the state-space realisation of K (hydro/state_space.h; state
//     allocated in make_state, advanced in advance() from the body velocity after each
//     substep, exact for ν linear over the substep), or by direct convolution (the reference,
//     hydro::RadiationConvolution) when asked.
//   - B(∞) ≠ 0 (forward speed) as a constant linear damping.
//   - The database at the vessel's speed U (interpolated; the nearest speed outside the data).
//   Linear radiation about the mean position and heading: body axes are used as the
//   equilibrium axes (valid for small angular motions).
// DiffractionElement: F_sc = Σ_i a_i Re{X̂_sc(ω_i, β_i, U) e^{−iψ_i}} (hydro/scattered_excitation.h)
//   over the wave field's components at the vessel's current position and heading; ONLY the
//   scattered part (the nonlinear Froude–Krylov and hydrostatic pressure is the pressure
//   element). Rebuilt on a sea-state change (rebind).
#include <memory>

#include "engine/force_element.h"
#include "hydro/database.h"
#include "hydro/radiation_kernel.h"
#include "hydro/state_space.h"

namespace seaway::engine {

class RadiationElement final : public ForceElement {
 public:
  /// Fits the state space (or samples the kernel for the convolution) once, at speed U.
  RadiationElement(std::shared_ptr<const hydro::Database> db, double speed_m_s, double substep_s,
                   bool convolution = false);
  const char* name() const override { return "radiation"; }
  void contribute_added_mass(Matrix6d& A) const override;
  std::unique_ptr<ElementState> make_state(const VesselDef& vessel) const override;
  void add_wrench(const ForceInput& in, VesselData& vessel, ElementState* state,
                  BodyWrench& acc) const override;
  void advance(const ForceInput& in, ElementState* state) const override;
  const hydro::StateSpaceRadiation& state_space() const { return ss_; }

 private:
  std::shared_ptr<const hydro::Database> db_;
  double h_;
  bool convolution_;
  hydro::RadiationKernel kernel_;
  hydro::StateSpaceRadiation ss_;
  Matrix6d a_inf_, b_inf_;
};

class DiffractionElement final : public ForceElement {
 public:
  DiffractionElement(std::shared_ptr<const hydro::Database> db, double speed_m_s);
  const char* name() const override { return "diffraction"; }
  std::unique_ptr<ElementState> make_state(const VesselDef& vessel) const override;
  void rebind(const ocean::WaveField& field, ElementState* state) const override;
  void add_wrench(const ForceInput& in, VesselData& vessel, ElementState* state,
                  BodyWrench& acc) const override;

 private:
  std::shared_ptr<const hydro::Database> db_;
  double U_;
};

/// True when the database has scattered excitation (a diffraction element makes sense).
bool has_scattered_excitation(const hydro::Database& db);

}  // namespace seaway::engine
