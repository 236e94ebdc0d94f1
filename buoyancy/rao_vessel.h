#pragma once
// The kinematic "RAO vessel" (the seed thesis's method): a ship whose motions are the linear
// superposition of every wave component's response at its own encounter frequency and angle,
//   ξ_j(t) = Σ_i a_i Re{ X_j(U, μ_i, ω_i) e^{−i ψ_i(x(t), t)} },
// with ψ_i the component's phase at the ship's reference point x(t) (so a moving ship meets
// each component at ω_e = ω − k U cos μ) and μ_i = heading − θ_i. Cheap enough for hundreds of
// ships (6 × components complex multiply-adds per ship and time), drawn as a ghost beside the
// physics hull. Linear: valid where the RAOs are, small motions, no memory effects beyond
// the RAO's.
#include <array>
#include <complex>
#include <functional>
#include <string>

#include "buoyancy/hull.h"
#include "buoyancy/panel_linear_model.h"
#include "buoyancy/rao_closed_form.h"
#include "buoyancy/rao_table.h"
#include "ocean/wave_field.h"

namespace seaway::buoyancy {

struct RaoMotion {
  std::array<double, kDofCount> x{};  ///< surge, sway, heave [m]; roll, pitch, yaw [rad]
  double heave() const { return x[2]; }
  double roll() const { return x[3]; }
  double pitch() const { return x[4]; }
};

/// a e^{−iψ} of one wave component at world (x, y) and time t, ψ = k·x − ωt + phase: the factor
/// its response X (a lead over the wave at the point) is multiplied by, Re{X a e^{−iψ}}.
inline std::complex<double> wave_factor(const ocean::WaveComponent& c, double x, double y,
                                        double t) {
  return std::polar(c.amplitude_m, -(c.kx() * x + c.ky() * y - c.omega_rad_s * t + c.phase_rad));
}

class RaoVessel {
 public:
  /// Keeps references: table and field must outlive the vessel.
  RaoVessel(const RaoTable& table, const ocean::WaveField& field) : table_(table), field_(field) {}

  /// Motions of a ship whose reference point is at world (x, y) at time t, heading toward
  /// compass heading_rad at speed_m_s (the speed selects the RAO; the motion of the point
  /// itself is the caller's: pass the current position).
  RaoMotion motion(double x, double y, double heading_rad, double speed_m_s, double t) const;

 private:
  const RaoTable& table_;
  const ocean::WaveField& field_;
};

/// Tabulates the closed-form heave and pitch RAOs on a grid, with quasi-static phases: heave
/// in phase with the wave at the CG (ε = 0), pitch following the wave slope (ε = −π/2 for
/// cos μ < 0, +π/2 for cos μ > 0; pitch positive bow down). The closed form gives magnitudes
/// only; these phases are its long-wave limit, stated as an assumption.
RaoTable closed_form_table(const MainParticulars& p, const std::vector<double>& speeds_m_s,
                           const std::vector<double>& mus_rad,
                           const std::vector<double>& omegas_rad_s);

/// A model's response function at one speed: (ω, μ) → the 6-DOF complex response.
using ResponseAtSpeed = std::function<std::function<Vector6c(double, double)>(double speed_m_s)>;

/// Tabulates `dofs` (default heave, roll and pitch) of the response functions make(U) on speeds × μ
/// × ω (one model per speed, built by make on the pool's threads when parallel; the table does not
/// depend on the thread count). The loop behind linear_model_table and
/// hydro::linear_model_table.
RaoTable tabulate_responses(const std::vector<double>& speeds_m_s,
                            const std::vector<double>& mus_rad,
                            const std::vector<double>& omegas_rad_s, const ResponseAtSpeed& make,
                            const std::string& label, bool parallel = true,
                            const std::vector<Dof>& dofs = {Dof::kHeave, Dof::kRoll, Dof::kPitch});

/// Tabulates heave, roll and pitch of the linear frequency-domain model (buoyancy/
/// linear_model.h: the hull's own panel forces linearised, one model per speed) on a grid —
/// the RAO vessel's alternative to the closed form when roll is wanted. μ from 0 to π (port–
/// starboard symmetry supplies the rest); phases are the model's leads over the wave at G.
/// Surge, sway and yaw are left out: the free hull has no stiffness in them, so their
/// "RAOs" are drift, not oscillation. Costs one linearisation per speed plus one excitation
/// (two held-hull panel evaluations) per (μ, ω): about 0.1 s per 100 grid points for ship120.
/// parallel: the speeds are shared out over ThreadPool::shared() (false: all on the calling
/// thread — for a background build that must not hold the shared pool); the table is the same.
RaoTable linear_model_table(const Hull& hull, const std::vector<double>& speeds_m_s,
                            const std::vector<double>& mus_rad,
                            const std::vector<double>& omegas_rad_s,
                            const PanelLinearModelOptions& opts = {}, bool parallel = true);

}  // namespace seaway::buoyancy
