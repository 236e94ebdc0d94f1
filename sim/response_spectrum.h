#pragma once
// Spectral estimates of a sampled response (Welch 1967, "The use of fast Fourier transform for
// the estimation of power spectra", IEEE Trans. Audio Electroacoust. 15(2)): the record is cut
// into segments of N samples overlapping by half, each segment's mean is removed and it is
// multiplied by a Hann window w_n = sin²(π n / N); the periodograms are averaged. One-sided
// density in angular frequency, normalised so that its integral is the variance:
//   S(ω_k) = c_k Δt |Σ_n w_n x_n e^{−i 2π k n / N}|² / (2π Σ_n w_n²),  ω_k = k Δω,
//   Δω = 2π / (N Δt),  c_k = 2 for 0 < k < N/2, 1 at k = 0 and N/2,
// so Σ_k S(ω_k) Δω equals the window-weighted mean square of the segments (Parseval). The FFT is
// Eigen's (unsupported/Eigen/FFT). Valid for a stationary record much longer than a segment;
// resolution Δω (the Hann main lobe spans ±2Δω).
#include <cstddef>
#include <vector>

namespace seaway::sim {

struct Spectrum {
  double d_omega_rad_s = 0.0;   ///< bin spacing Δω [rad/s]; bin k is at ω = k Δω
  std::vector<double> density;  ///< one-sided S(ω_k) [unit²·s/rad], k = 0 … N/2
  int segments = 0;             ///< periodograms averaged
};

/// Welch estimate of x sampled every dt_s [s] with segments of segment_samples (≥ 8, ≤ the
/// record length). Throws seaway::Error otherwise.
Spectrum welch_psd(const std::vector<double>& x, double dt_s, std::size_t segment_samples);

/// ∫_lo^hi S dω [unit²]: each bin stands for [ω_k − Δω/2, ω_k + Δω/2) and contributes the part
/// of it inside [lo, hi].
double band_energy(const Spectrum& s, double lo_rad_s, double hi_rad_s);

/// The largest length ≤ n (and ≥ 8 when n ≥ 8) whose prime factors are 2, 3 and 5 only, so
/// that the FFT stays O(n log n): the segment of a single-segment estimate of a record.
std::size_t fft_friendly_length(std::size_t n);

}  // namespace seaway::sim
