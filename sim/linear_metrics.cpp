#include "sim/linear_metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "sim/harmonic_fit.h"
#include "sim/response_spectrum.h"

namespace seaway::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

namespace {

// Model: buoyancy::PanelLinearModel or hydro::LinearModel (response, encounter_frequency)
template <class Model>
std::vector<ResponseLine> response_lines(const Model& model,
                                         const std::vector<ocean::WaveComponent>& waves,
                                         double heading_rad, double x0, double y0) {
  std::vector<ResponseLine> out;
  out.reserve(waves.size());
  for (const auto& w : waves) {
    if (!(w.amplitude_m > 0.0)) continue;
    // encounter angle: μ = ψ − θ (compass heading minus the waves' direction of travel)
    const double mu = heading_rad - w.direction_rad;
    const auto X = model.response(w.omega_rad_s, mu);
    // the wave at G moving at U along the heading: η = a cos(k d·(p0 + U t h) − ω t + φ)
    //   = a cos(ω_e t − θ), θ = k d·p0 + φ, ω_e = ω − k U cos μ; the response leads it by ε
    const double theta =
        w.k_rad_m * (std::sin(w.direction_rad) * x0 + std::cos(w.direction_rad) * y0) + w.phase_rad;
    const double we = model.encounter_frequency(w.omega_rad_s, mu);
    ResponseLine l;
    l.omega_e_rad_s = std::abs(we);
    for (int d = 0; d < 3; ++d) {
      const std::complex<double> x = X(kResponseDofIndex[d]);
      l.amplitude[d] = w.amplitude_m * std::abs(x);
      l.energy[d] = 0.5 * l.amplitude[d] * l.amplitude[d];  // variance of a cos: a²/2
      const double ph = std::arg(x) - theta;
      l.phase_rad[d] = we >= 0.0 ? ph : -ph;  // cos(−|ω_e| t + ph) = cos(|ω_e| t − ph)
    }
    out.push_back(l);
  }
  std::stable_sort(out.begin(), out.end(), [](const ResponseLine& a, const ResponseLine& b) {
    return a.omega_e_rad_s < b.omega_e_rad_s;
  });
  return out;
}

}  // namespace

std::vector<ResponseLine> linear_response_lines(const buoyancy::PanelLinearModel& model,
                                                const std::vector<ocean::WaveComponent>& waves,
                                                double heading_rad, double x0, double y0) {
  return response_lines(model, waves, heading_rad, x0, y0);
}

std::vector<ResponseLine> linear_response_lines(const hydro::LinearModel& model,
                                                const std::vector<ocean::WaveComponent>& waves,
                                                double heading_rad, double x0, double y0) {
  return response_lines(model, waves, heading_rad, x0, y0);
}

std::vector<double> synthesise(const std::vector<ResponseLine>& lines, int d,
                               const std::vector<double>& t) {
  std::vector<double> x(t.size(), 0.0);
  for (const auto& l : lines)
    for (std::size_t i = 0; i < t.size(); ++i)
      x[i] += l.amplitude[d] * std::cos(l.omega_e_rad_s * t[i] + l.phase_rad[d]);
  return x;
}

double rao_ratio(const std::vector<double>& t, const std::vector<double>& x, double we,
                 double t_start, double expected) {
  if (!(expected > 0.0)) return kNaN;
  const SampleRange r = last_whole_periods(t, we, t_start);
  if (r.periods < 1 || r.end < r.begin + 5) return kNaN;
  return fit_harmonics(t, x, r.begin, r.end, we).amplitude() / expected;
}

double std_ratio(const std::vector<double>& x, double expected_variance) {
  if (x.size() < 2 || !(expected_variance > 0.0)) return kNaN;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / double(x.size())) / std::sqrt(expected_variance);
}

std::array<double, 4> band_edges(const std::vector<ResponseLine>& lines) {
  std::array<double, 4> e{kNaN, kNaN, kNaN, kNaN};
  const std::size_t n = lines.size();
  if (n < 3) return e;
  const double spacing = (lines.back().omega_e_rad_s - lines.front().omega_e_rad_s) / double(n - 1);
  e[0] = std::max(0.0, lines.front().omega_e_rad_s - 0.5 * spacing);
  e[3] = lines.back().omega_e_rad_s + 0.5 * spacing;
  for (int b = 1; b < 3; ++b) {
    const std::size_t i = n * static_cast<std::size_t>(b) / 3;  // first line of band b + 1
    e[b] = 0.5 * (lines[i - 1].omega_e_rad_s + lines[i].omega_e_rad_s);
  }
  return e;
}

std::array<double, 3> band_ratios(const std::vector<double>& x, const std::vector<double>& y,
                                  double dt, const std::vector<ResponseLine>& lines) {
  std::array<double, 3> r{kNaN, kNaN, kNaN};
  if (x.size() < 32 || x.size() != y.size() || lines.size() < 3) return r;
  const std::array<double, 4> e = band_edges(lines);
  const std::size_t n = fft_friendly_length(x.size());
  const auto from = static_cast<std::ptrdiff_t>(x.size() - n);
  const Spectrum sx = welch_psd(std::vector<double>(x.begin() + from, x.end()), dt, n);
  const Spectrum sy = welch_psd(std::vector<double>(y.begin() + from, y.end()), dt, n);
  for (int b = 0; b < 3; ++b) {
    const double lin = band_energy(sy, e[b], e[b + 1]);
    r[b] = lin > 0.0 ? band_energy(sx, e[b], e[b + 1]) / lin : kNaN;
  }
  return r;
}

}  // namespace seaway::sim
