#pragma once
// Scenario metrics that compare a vessel's time-domain response with the linear
// frequency-domain model of the same hull (buoyancy/panel_linear_model.h), built at run time from
// the scenario's own sea and the vessel's restraint (docs/engine.md, "Metrics"). For dof d in
// {heave, roll, pitch} and the complex response X_d(ω, μ) per unit wave amplitude:
//   regular sea (one component of amplitude a):
//     <d>_rao_ratio_linear = |first harmonic at ω_e| / (|X_d| a), the harmonic fitted
//     (sim/harmonic_fit.h) over the last whole encounter periods after world.transient_s;
//   irregular sea (components a_i, ω_i, μ_i):
//     <d>_std_ratio_linear = σ_measured / √(Σ_i ½ a_i² |X_d(ω_i, μ_i)|²), σ over the record
//       after world.transient_s. The realised components, not the continuous spectrum: the
//       physics sees exactly these waves, so the spectrum's discretisation and the truncation of
//       its band (0.1 %–99.5 % energy quantiles) cancel; what remains is the sampling scatter of
//       σ over a finite record (1–2 % for 30 min, tests/sim/response_spectrum_test.cpp);
//     <d>_band<b>_ratio_linear, b = 1, 2, 3 = ∫_band Ŝ_measured dω / ∫_band Ŝ_linear dω, Ŝ the
//       Hann-windowed spectral estimate (sim/response_spectrum.h, one segment: the whole
//       record) of the measured record and of the linear model's response to the same
//       components over the same samples, x_lin(t) = Σ_i a_i |X_d,i| cos(ω_e,i t − θ_i + ε_d,i)
//       (θ_i the phase of wave i at G's initial position, ε its phase lead), so that the
//       record's sampling scatter (several % per band over 30 min) cancels and the ratio
//       measures the response spectrum's shape against |X_d|² S. Bands: the low, middle and
//       high thirds of the lines by count, edges halfway between neighbouring lines' encounter
//       frequencies. One segment because the estimate's resolution 2π/T_record (±2 bins main
//       lobe, 0.007 rad/s for 30 min) must be finer than the lines' spacing (0.02 rad/s for 64
//       components) or the edges would cut lines' energy in two; each band sums hundreds of
//       bins, which takes the place of Welch's averaging.
// A record too short for a period or a segment gives NaN (which fails any expectation).
#include <array>
#include <vector>

#include "buoyancy/panel_linear_model.h"
#include "hydro/linear_model.h"
#include "ocean/wave_field.h"

namespace seaway::sim {

/// The three response dofs the metrics cover, their names and their index in the linear
/// model's 6-vector (surge, sway, heave, roll, pitch, yaw).
inline constexpr std::array<const char*, 3> kResponseDofs = {"heave", "roll", "pitch"};
inline constexpr std::array<int, 3> kResponseDofIndex = {2, 3, 4};

/// One wave component's linear response x_d(t) = amplitude_d cos(ω_e t + phase_d): encounter
/// frequency |ω_e| [rad/s], ½ a² |X_d|² per response dof [m², rad²].
struct ResponseLine {
  double omega_e_rad_s = 0.0;
  std::array<double, 3> energy{};
  std::array<double, 3> amplitude{};  ///< a |X_d| [m, rad]
  std::array<double, 3> phase_rad{};  ///< [rad]
};

/// The linear model's response to every component of the field (zero-amplitude ones left
/// out) for a hull at compass heading heading_rad [rad] (μ_i = heading − θ_i: 180° head
/// seas) moving at the model's speed, G at p0_W (east, north) [m] at t = 0; sorted by ω_e.
std::vector<ResponseLine> linear_response_lines(const buoyancy::PanelLinearModel& model,
                                                const std::vector<ocean::WaveComponent>& waves,
                                                double heading_rad, double x0_m, double y0_m);
/// The same with the database model of hydro/linear_model.h (a hull with a hydrodynamic
/// database: the response the time domain's radiation and diffraction elements should give).
std::vector<ResponseLine> linear_response_lines(const hydro::LinearModel& model,
                                                const std::vector<ocean::WaveComponent>& waves,
                                                double heading_rad, double x0_m, double y0_m);

/// Σ_lines amplitude_d cos(ω_e t + phase_d) at every t [s].
std::vector<double> synthesise(const std::vector<ResponseLine>& lines, int dof,
                               const std::vector<double>& t);

/// First-harmonic amplitude at omega_e [rad/s] fitted over the last whole periods after
/// t_start_s, divided by expected_amplitude. NaN without a whole period or with
/// expected_amplitude ≤ 0.
double rao_ratio(const std::vector<double>& t, const std::vector<double>& x, double omega_e_rad_s,
                 double t_start_s, double expected_amplitude);

/// Standard deviation of x about its mean, divided by √expected_variance. NaN with fewer
/// than 2 samples or expected_variance ≤ 0.
double std_ratio(const std::vector<double>& x, double expected_variance);

/// The three band ratios of a measured record to a linear one (same samples, every dt_s) in
/// the bands of band_edges(lines); one segment of fft_friendly_length(n) samples (the
/// records' last ones). NaN when the records are shorter than 32 samples or differ in length,
/// or there are fewer than 3 lines.
std::array<double, 3> band_ratios(const std::vector<double>& measured,
                                  const std::vector<double>& linear, double dt_s,
                                  const std::vector<ResponseLine>& lines);

/// The edges [ω_0, ω_1, ω_2, ω_3] of the three bands (see above): ω_0, ω_3 half the mean line
/// spacing outside the first and last lines (sorted by ω_e).
std::array<double, 4> band_edges(const std::vector<ResponseLine>& lines);

}  // namespace seaway::sim
