// ctest-labels: unit physics
// The Welch spectrum (sim/response_spectrum.h) and the irregular-sea ratios of
// sim/linear_metrics.h on synthetic records with known answers: a sinusoid puts a²/2 at its
// frequency, white noise has a flat density of σ²/ω_Nyquist, a sum of random-phase components
// has the band energies of its lines; and the sampling scatter of the ratios over 30 minutes.
#include "sim/response_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ocean/spectrum.h"
#include "sim/linear_metrics.h"

namespace seaway::sim {
namespace {

TEST(ResponseSpectrum, SinusoidPutsItsVarianceAtItsFrequency) {
  const double dt = 0.05, w = 0.8, a = 0.5;
  std::vector<double> x;
  for (int i = 0; i < 36000; ++i) x.push_back(0.3 + a * std::cos(w * i * dt + 0.2));
  const Spectrum s = welch_psd(x, dt, 4096);
  EXPECT_EQ(s.segments, 2 * 36000 / 4096 - 1);
  EXPECT_NEAR(s.d_omega_rad_s, 2 * M_PI / (4096 * dt), 1e-12);
  // all of a²/2 within the Hann main lobe, ±2 bins
  const double e = band_energy(s, w - 3 * s.d_omega_rad_s, w + 3 * s.d_omega_rad_s);
  EXPECT_NEAR(e, 0.5 * a * a, 0.01 * 0.5 * a * a);
  EXPECT_NEAR(band_energy(s, 0.0, 100.0), 0.5 * a * a, 0.01 * 0.5 * a * a);  // mean removed
  EXPECT_LT(band_energy(s, 0.0, w - 0.1) + band_energy(s, w + 0.1, 100.0), 1e-4 * a * a);
}

TEST(ResponseSpectrum, WhiteNoiseIsFlat) {
  // σ² spread evenly over [0, π/dt]: S = σ² dt / π
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 2.0);
  const double dt = 0.1;
  std::vector<double> x(1 << 17);
  for (double& v : x) v = n(rng);
  const Spectrum s = welch_psd(x, dt, 1024);
  const double expected = 4.0 * dt / M_PI;
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k) mean += s.density[k];
  mean /= double(s.density.size() - 2);
  EXPECT_NEAR(mean, expected, 0.02 * expected);
  // one band of a fifth of the range holds a fifth of the variance
  EXPECT_NEAR(band_energy(s, 2.0, 2.0 + 0.2 * M_PI / dt), 0.8, 0.03 * 0.8);
}

TEST(ResponseSpectrum, RejectsBadSegments) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_psd(x, 0.1, 4), std::exception);
  EXPECT_THROW(welch_psd(x, 0.1, 101), std::exception);
  EXPECT_THROW(welch_psd(x, 0.0, 64), std::exception);
  EXPECT_EQ(fft_friendly_length(36000), 36000u);  // 2^5 3^2 5^3
  EXPECT_EQ(fft_friendly_length(90001), 90000u);
  EXPECT_EQ(fft_friendly_length(97), 96u);
  EXPECT_EQ(fft_friendly_length(10), 10u);
}

// lines like a spectral sea's: 64 equal bins over [lo, hi], a random frequency in each bin, a
// smooth "response spectrum" (a peaked shape); the record is Σ A_i cos(ω_i t + φ_i)
struct Lines {
  std::vector<ResponseLine> lines;
  std::vector<double> phase;
};
Lines make_lines(std::uint64_t seed, double lo, double hi, int n, double gamma = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Lines L;
  const double dw = (hi - lo) / n, wp = 0.5;
  for (int i = 0; i < n; ++i) {
    ResponseLine l;
    l.omega_e_rad_s = lo + (i + u(rng)) * dw;
    const double w = l.omega_e_rad_s;
    // PM shape (peak at 0.5 rad/s), or with gamma > 0 the JONSWAP of the barge scenario
    // (Hs 1 m, Tp 13 s)
    const double S = gamma > 0.0 ? ocean::jonswap(w, 1.0, 13.0, gamma)
                                 : std::pow(wp / w, 5) * std::exp(-1.25 * std::pow(wp / w, 4));
    for (int d = 0; d < 3; ++d) {
      l.energy[d] = S * dw * (d == 0 ? 1.0 : 1.0 / (1.0 + w * w));
      l.amplitude[d] = std::sqrt(2.0 * l.energy[d]);
    }
    L.lines.push_back(l);
    L.phase.push_back(2 * M_PI * u(rng));
    L.lines.back().phase_rad = {L.phase.back(), L.phase.back(), L.phase.back()};
  }
  return L;
}
std::vector<double> record(const Lines& L, int d, double dt, double T) {
  std::vector<double> x(static_cast<std::size_t>(T / dt));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) * dt;
    double v = 0.0;
    for (std::size_t j = 0; j < L.lines.size(); ++j)
      v += L.lines[j].amplitude[d] * std::cos(L.lines[j].omega_e_rad_s * t + L.phase[j]);
    x[i] = v;
  }
  return x;
}

TEST(ResponseSpectrum, BandEdgesSplitTheLinesInThirds) {
  const Lines L = make_lines(3, 0.33, 1.75, 64);
  const auto e = band_edges(L.lines);
  int count[3] = {0, 0, 0};
  for (const auto& l : L.lines)
    for (int b = 0; b < 3; ++b)
      if (l.omega_e_rad_s >= e[b] && l.omega_e_rad_s < e[b + 1]) ++count[b];
  EXPECT_EQ(count[0], 21);  // lines 0–20, 21–41, 42–63
  EXPECT_EQ(count[1], 21);
  EXPECT_EQ(count[2], 22);
  EXPECT_LT(e[0], L.lines.front().omega_e_rad_s);
  EXPECT_GT(e[3], L.lines.back().omega_e_rad_s);
  EXPECT_NEAR(e[1], 0.5 * (L.lines[20].omega_e_rad_s + L.lines[21].omega_e_rad_s), 1e-15);
}

TEST(ResponseSpectrum, StdRatioOfALinearRecordScattersByAboutOnePercentOver30Minutes) {
  // The record of 30 min (at 0.1 s) of the lines themselves: the ratio measures only the
  // finite record. Over 40 seeds (random frequencies in the bins and random phases, as
  // ocean/sea_state.cpp draws them) the std ratio scatters by about 1 % (deterministic
  // amplitudes: only the cross terms of lines closer than ~2π/T remain).
  const double dt = 0.1, T = 1800.0;
  double s1 = 0, s2 = 0, worst = 0;
  const int n = 40;
  for (int seed = 1; seed <= n; ++seed) {
    const Lines L = make_lines(static_cast<std::uint64_t>(seed), 0.33, 1.75, 64);
    const std::vector<double> x = record(L, 0, dt, T);
    double var = 0.0;
    for (const auto& l : L.lines) var += l.energy[0];
    const double r = std_ratio(x, var);
    s1 += r;
    s2 += r * r;
    worst = std::max(worst, std::abs(r - 1.0));
  }
  const double mean = s1 / n, sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
  std::printf("std ratio over %d seeds: mean %.4f sd %.4f worst |r-1| %.4f\n", n, mean, sd, worst);
  EXPECT_NEAR(mean, 1.0, 0.005);
  EXPECT_LT(sd, 0.015);
  EXPECT_GT(sd, 0.002);  // a finite record does scatter
}

TEST(ResponseSpectrum, StdRatioScatterForThePeakedJonswapOfTheBargeScenario) {
  // the same with the barge scenario's JONSWAP (Tp 13 s, γ 3.3) over its realised band
  // 0.32–1.73 rad/s: the energy sits in fewer lines, so σ scatters more (sd about 2 %, and a
  // seed with two strong lines closer than 2π/T beats: worst of 40 about 10 %). The statistical
  // basis of the std tolerance of assets/scenarios/regress/box_barge_jonswap_head_seas.json.
  const double dt = 0.1, T = 1800.0;
  double s1 = 0, s2 = 0, worst = 0;
  const int n = 40;
  for (int seed = 1; seed <= n; ++seed) {
    const Lines L = make_lines(static_cast<std::uint64_t>(seed), 0.32, 1.73, 64, 3.3);
    const std::vector<double> x = record(L, 0, dt, T);
    double var = 0.0;
    for (const auto& l : L.lines) var += l.energy[0];
    const double r = std_ratio(x, var);
    s1 += r;
    s2 += r * r;
    worst = std::max(worst, std::abs(r - 1.0));
  }
  const double mean = s1 / n, sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
  std::printf("JONSWAP 3.3: std ratio over %d seeds: mean %.4f sd %.4f worst |r-1| %.4f\n", n, mean,
              sd, worst);
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_LT(sd, 0.02);
}

TEST(ResponseSpectrum, BandRatiosSeeAShapeErrorAndCancelTheRecordsScatter) {
  const double dt = 0.1, T = 1800.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Lines L = make_lines(seed, 0.33, 1.75, 64);
    std::vector<double> t;
    for (double x = 0.0; x < T - 1e-9; x += dt) t.push_back(x);
    for (std::size_t i = 0; i < L.lines.size(); ++i) L.lines[i].phase_rad[0] = L.phase[i];
    const std::vector<double> lin = synthesise(L.lines, 0, t);
    EXPECT_NEAR(lin[5], record(L, 0, dt, 1.0)[5], 1e-12);
    // the same record: exactly one in every band
    const auto same = band_ratios(lin, lin, dt, L.lines);
    for (double r : same) EXPECT_DOUBLE_EQ(r, 1.0);
    // the middle third of the lines 10 % larger in amplitude (21 % in energy), the record
    // otherwise the same realisation: seen in band 2 only (leakage of the lines next to the
    // edges is below 1 %)
    Lines M = L;
    for (std::size_t i = 21; i < 42; ++i) M.lines[i].amplitude[0] *= 1.1;
    const auto r = band_ratios(synthesise(M.lines, 0, t), lin, dt, L.lines);
    EXPECT_NEAR(r[0], 1.0, 0.01) << "seed " << seed;
    EXPECT_NEAR(r[1], 1.21, 0.01) << "seed " << seed;
    EXPECT_NEAR(r[2], 1.0, 0.01) << "seed " << seed;
    // against the lines' own Σ ½ A² instead, band 2 would scatter by several % per seed
  }
}

}  // namespace
}  // namespace seaway::sim
