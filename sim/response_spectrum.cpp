#include "sim/response_spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <unsupported/Eigen/FFT>

#include "core/error.h"

namespace seaway::sim {

Spectrum welch_psd(const std::vector<double>& x, double dt, std::size_t n) {
  if (n < 8 || n > x.size())
    throw Error("welch_psd: segment of " + std::to_string(n) + " samples for a record of " +
                std::to_string(x.size()) + " (needs 8 <= segment <= record)");
  if (!(dt > 0.0)) throw Error("welch_psd: sample interval must be > 0");
  std::vector<double> w(n);
  double u = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::sin(M_PI * double(i) / double(n));
    w[i] = s * s;  // Hann (periodic)
    u += w[i] * w[i];
  }
  Spectrum out;
  out.d_omega_rad_s = 2.0 * M_PI / (double(n) * dt);
  out.density.assign(n / 2 + 1, 0.0);
  Eigen::FFT<double> fft;
  std::vector<double> seg(n);
  std::vector<std::complex<double>> X;
  const std::size_t hop = n / 2;
  for (std::size_t start = 0; start + n <= x.size(); start += hop) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= double(n);
    for (std::size_t i = 0; i < n; ++i) seg[i] = w[i] * (x[start + i] - mean);
    fft.fwd(X, seg);
    for (std::size_t k = 0; k <= n / 2; ++k) {
      const double c = (k == 0 || 2 * k == n) ? 1.0 : 2.0;
      out.density[k] += c * dt * std::norm(X[k]) / (2.0 * M_PI * u);
    }
    ++out.segments;
  }
  for (double& d : out.density) d /= double(out.segments);
  return out;
}

double band_energy(const Spectrum& s, double lo, double hi) {
  double e = 0.0;
  const double dw = s.d_omega_rad_s;
  for (std::size_t k = 0; k < s.density.size(); ++k) {
    const double b0 = std::max(0.0, (double(k) - 0.5) * dw), b1 = (double(k) + 0.5) * dw;
    const double overlap = std::min(b1, hi) - std::max(b0, lo);
    if (overlap > 0.0) e += s.density[k] * overlap;
  }
  return e;
}

std::size_t fft_friendly_length(std::size_t n) {
  for (std::size_t m = n; m > 8; --m) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
  return std::min<std::size_t>(n, 8);
}

}  // namespace seaway::sim
