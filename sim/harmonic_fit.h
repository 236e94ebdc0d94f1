#pragma once
// Least-squares harmonic fit of a sampled steady oscillation at a known frequency ω:
//   x(t) ≈ c + a cos ωt + b sin ωt + a₂ cos 2ωt + b₂ sin 2ωt,
// first-harmonic amplitude √(a² + b²), phase lead ε = atan2(−b, a) over cos ωt. Over whole
// periods the basis is (nearly) orthogonal, so the first harmonic is insensitive to a mean
// offset and to the second harmonic a nonlinear response carries. Used by the towing tank
// (sim/towing_tank.h) and the regular-wave RAO metrics of a scenario (sim/runner.h).
#include <cstddef>
#include <vector>

namespace seaway::sim {

struct HarmonicFit {
  double mean = 0.0;                ///< c [unit of x]
  double a = 0.0, b = 0.0;          ///< first harmonic: cos, sin coefficients
  double a2 = 0.0, b2 = 0.0;        ///< second harmonic
  double residual = 0.0;            ///< RMS of x minus the fitted model
  double amplitude() const;         ///< √(a² + b²)
  double second_amplitude() const;  ///< √(a₂² + b₂²)
};

/// Fits samples [begin, end) of (t [s], x) at omega [rad/s]. Needs end − begin ≥ 5.
HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x,
                          std::size_t begin, std::size_t end, double omega_rad_s);

/// Sample index range [begin, end) of the largest whole number of periods 2π/ω that ends at
/// the last sample and starts at or after t_start_s (t ascending). begin == end when not even
/// one period fits.
struct SampleRange {
  std::size_t begin = 0, end = 0;
  int periods = 0;
};
SampleRange last_whole_periods(const std::vector<double>& t, double omega_rad_s, double t_start_s);

}  // namespace seaway::sim
