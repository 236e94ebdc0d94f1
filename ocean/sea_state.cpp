#include "ocean/sea_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/rng.h"
#include "core/text.h"
#include "ocean/spectrum.h"

namespace seaway::ocean {

const char* sea_type_name(SeaType t) {
  switch (t) {
    case SeaType::kRegular:
      return "regular";
    case SeaType::kSeed:
      return "seed";
    case SeaType::kJonswap:
      return "jonswap";
    case SeaType::kPiersonMoskowitz:
      return "pm";
    case SeaType::kList:
      return "list";
  }
  return "?";
}

namespace {

bool set(double v) { return !std::isnan(v); }

void require_positive(const char* key, double v) {
  if (!set(v)) throw Error(std::string(key) + ": missing (required for this sea type)");
  if (!(std::isfinite(v) && v > 0.0))
    throw Error(std::string(key) + ": must be a positive finite number, got " + num(v));
}

void require_finite(const char* key, double v) {
  if (!std::isfinite(v)) throw Error(std::string(key) + ": must be a finite number, got " + num(v));
}

void forbid(const char* key, double v, SeaType t) {
  if (set(v)) throw Error(std::string(key) + ": not used by sea type '" + sea_type_name(t) + "'");
}

// ω of a wave of wavelength λ at depth h: k = 2π/λ, ω² = g k tanh(kh)
double omega_of_wavelength(double wavelength_m, double depth_m) {
  return angular_frequency(kTwoPi / wavelength_m, depth_m);
}

void check_breaking(double height_m, double wavelength_m, const std::string& what) {
  const double s = height_m / wavelength_m;
  if (s > kBreakingSteepness) {
    throw Error(what + ": steeper than breaking: H/L = " + num(s) + " > 1/7 (H = " + num(height_m) +
                " m, L = " + num(wavelength_m) + " m)");
  }
}

std::vector<WaveComponent> regular(const SeaStateSpec& s) {
  forbid("hs_m", s.hs_m, s.type);
  forbid("tp_s", s.tp_s, s.type);
  forbid("gamma", s.gamma, s.type);
  if (set(s.height_m) == set(s.amplitude_m))
    throw Error("height_m: give exactly one of height_m and amplitude_m");
  if (set(s.period_s) == set(s.wavelength_m))
    throw Error("period_s: give exactly one of period_s and wavelength_m");
  double a;
  if (set(s.height_m)) {
    require_positive("height_m", s.height_m);
    a = 0.5 * s.height_m;
  } else {
    require_positive("amplitude_m", s.amplitude_m);
    a = s.amplitude_m;
  }
  double omega;
  if (set(s.period_s)) {
    require_positive("period_s", s.period_s);
    omega = kTwoPi / s.period_s;
  } else {
    require_positive("wavelength_m", s.wavelength_m);
    omega = omega_of_wavelength(s.wavelength_m, s.depth_m);
  }
  require_finite("phase_deg", s.phase_deg);
  const double lambda = kTwoPi / wavenumber(omega, s.depth_m);
  check_breaking(2.0 * a, lambda, set(s.height_m) ? "height_m" : "amplitude_m");
  WaveComponent c;
  c.amplitude_m = a;
  c.omega_rad_s = omega;
  c.direction_rad = deg_to_rad(s.direction_deg);
  c.phase_rad = deg_to_rad(s.phase_deg);
  return {c};
}

// The seed's generator (thesis Fig. 8; shared/reference/README.md): N components spread
// evenly over ±90° about θ0 (spacing 180°/(N+1)), amplitude (A/N) cos(θ_i − θ0), one
// wavelength L. Evaluated as true directional plane waves.
std::vector<WaveComponent> seed_generator(const SeaStateSpec& s) {
  forbid("hs_m", s.hs_m, s.type);
  forbid("tp_s", s.tp_s, s.type);
  forbid("height_m", s.height_m, s.type);
  forbid("period_s", s.period_s, s.type);
  require_positive("amplitude_m", s.amplitude_m);
  require_positive("wavelength_m", s.wavelength_m);
  const int n = s.components > 0 ? s.components : 3;
  if (n > 10000) throw Error("components: at most 10000, got " + std::to_string(n));
  check_breaking(2.0 * s.amplitude_m, s.wavelength_m, "amplitude_m");
  const double omega = omega_of_wavelength(s.wavelength_m, s.depth_m);
  Rng rng(s.seed);
  std::vector<WaveComponent> out;
  for (int i = 1; i <= n; ++i) {
    const double off_deg = -90.0 + i * 180.0 / (n + 1);
    WaveComponent c;
    c.amplitude_m = s.amplitude_m / n * std::cos(deg_to_rad(off_deg));
    c.omega_rad_s = omega;
    c.direction_rad = deg_to_rad(s.direction_deg + off_deg);
    c.phase_rad = s.random_phases ? rng.uniform(0.0, kTwoPi) : 0.0;
    out.push_back(c);
  }
  return out;
}

// Cumulative energy of the spectrum on a fine grid, for quantiles and bin energies.
struct SpectrumTable {
  std::vector<double> w, cum;  // cum[i] = ∫_0^{w_i} S
  double total() const { return cum.back(); }
  double cdf(double omega) const {
    if (omega <= w.front()) return 0.0;
    if (omega >= w.back()) return cum.back();
    const auto it = std::upper_bound(w.begin(), w.end(), omega);
    const std::size_t i = static_cast<std::size_t>(it - w.begin());
    const double f = (omega - w[i - 1]) / (w[i] - w[i - 1]);
    return cum[i - 1] + f * (cum[i] - cum[i - 1]);
  }
  double quantile(double q) const {
    const double target = q * total();
    const auto it = std::lower_bound(cum.begin(), cum.end(), target);
    const std::size_t i = std::max<std::size_t>(1, static_cast<std::size_t>(it - cum.begin()));
    if (i >= cum.size()) return w.back();
    const double f = (target - cum[i - 1]) / std::max(cum[i] - cum[i - 1], 1e-300);
    return w[i - 1] + f * (w[i] - w[i - 1]);
  }
};

SpectrumTable spectrum_table(double hs, double tp, double gamma) {
  const double wp = kTwoPi / tp;
  const int n = 40000;
  const double lo = 0.2 * wp, hi = 25.0 * wp;  // S below 0.2 ωp is < e^-780 of the peak
  SpectrumTable t;
  t.w.resize(n + 1);
  t.cum.resize(n + 1);
  double prev = 0.0;
  for (int i = 0; i <= n; ++i) {
    t.w[i] = lo + (hi - lo) * i / n;
    const double s = jonswap(t.w[i], hs, tp, gamma);
    t.cum[i] = i == 0 ? 0.0 : t.cum[i - 1] + 0.5 * (s + prev) * (t.w[i] - t.w[i - 1]);
    prev = s;
  }
  return t;
}

// Inverse-CDF sampler of the cos-2s spreading about 0.
class SpreadingSampler {
 public:
  explicit SpreadingSampler(double s) {
    const int n = 4000;
    th_.resize(n + 1);
    cum_.resize(n + 1);
    for (int i = 0; i <= n; ++i) {
      th_[i] = -kPi + kTwoPi * i / n;
      const double d = cos2s_spreading(th_[i], s);
      cum_[i] = i == 0 ? 0.0 : cum_[i - 1] + 0.5 * (d + prev_) * (th_[i] - th_[i - 1]);
      prev_ = d;
    }
  }
  double sample(double u) const {
    const double target = u * cum_.back();
    const auto it = std::lower_bound(cum_.begin(), cum_.end(), target);
    const std::size_t i =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - cum_.begin()), 1, cum_.size() - 1);
    const double f = (target - cum_[i - 1]) / std::max(cum_[i] - cum_[i - 1], 1e-300);
    return th_[i - 1] + f * (th_[i] - th_[i - 1]);
  }

 private:
  std::vector<double> th_, cum_;
  double prev_ = 0.0;
};

std::vector<WaveComponent> spectral(const SeaStateSpec& s) {
  forbid("height_m", s.height_m, s.type);
  forbid("period_s", s.period_s, s.type);
  forbid("wavelength_m", s.wavelength_m, s.type);
  forbid("amplitude_m", s.amplitude_m, s.type);
  require_positive("hs_m", s.hs_m);
  require_positive("tp_s", s.tp_s);
  double gamma = 1.0;
  if (s.type == SeaType::kJonswap) {
    if (set(s.gamma)) {
      if (!(std::isfinite(s.gamma) && s.gamma >= 1.0 && s.gamma <= 20.0))
        throw Error("gamma: must be in [1, 20], got " + num(s.gamma));
      gamma = s.gamma;
    } else {
      gamma = dnv_gamma(s.hs_m, s.tp_s);
    }
  } else {
    forbid("gamma", s.gamma, s.type);
  }
  if (!(std::isfinite(s.spreading_s) && s.spreading_s >= 0.0 && s.spreading_s <= 1000.0))
    throw Error("spreading_s: must be in [0, 1000] (0 = long-crested), got " + num(s.spreading_s));
  const int n = s.components > 0 ? s.components : kDefaultSpectralComponents;
  if (n > 100000) throw Error("components: at most 100000, got " + std::to_string(n));

  const SpectrumTable table = spectrum_table(s.hs_m, s.tp_s, gamma);
  // Breaking: a sea whose significant wave at the peak wavelength is steeper than 1/7 cannot
  // exist. The message also says how much of the spectrum lies at wavelengths below 7 Hs, the
  // part where a wave of the significant height would break.
  {
    const double lambda_p = kTwoPi / wavenumber(kTwoPi / s.tp_s, s.depth_m);
    const double sp = s.hs_m / lambda_p;
    if (sp > kBreakingSteepness) {
      double lo_w = 0.0, hi_w = table.w.back();  // bisect λ(ω) = 7 Hs
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo_w + hi_w);
        (kTwoPi / wavenumber(mid, s.depth_m) > 7.0 * s.hs_m ? lo_w : hi_w) = mid;
      }
      const double frac = 1.0 - table.cdf(hi_w) / table.total();
      throw Error("hs_m: steeper than breaking: Hs/λp = " + num(sp) + " > 1/7 (λp = " +
                  num(lambda_p) + " m at tp_s = " + num(s.tp_s) + " s); " + num(100.0 * frac) +
                  "% of m0 lies at wavelengths below 7 Hs, where waves of "
                  "the significant height break");
    }
  }
  const double lo = table.quantile(0.001), hi = table.quantile(0.995);
  Rng rng(s.seed);
  const SpreadingSampler spread(std::max(s.spreading_s, 1e-9));
  std::vector<WaveComponent> out;
  out.reserve(n);
  // Equal-width bins over [lo, hi]; each component carries its bin's integrated energy
  // (a = √(2 ∫_bin S dω), so Σ a²/2 is the band's m0 exactly) at a random frequency inside the
  // bin (no common period: the record never repeats), with a random phase and, when spread, a
  // direction drawn from D(θ).
  const double dw = (hi - lo) / n;
  for (int i = 0; i < n; ++i) {
    const double b0 = lo + i * dw, b1 = b0 + dw;
    WaveComponent c;
    c.amplitude_m = std::sqrt(2.0 * (table.cdf(b1) - table.cdf(b0)));
    c.omega_rad_s = rng.uniform(b0, b1);
    c.bandwidth_rad_s = dw;
    c.phase_rad = rng.uniform(0.0, kTwoPi);
    const double u = rng.uniform();
    c.direction_rad = deg_to_rad(s.direction_deg) + (s.spreading_s > 0.0 ? spread.sample(u) : 0.0);
    out.push_back(c);
  }
  // breaking: report how much of the realised sea exceeds H/L > 1/7
  int steep = 0;
  double steep_energy = 0.0, total = 0.0;
  for (const auto& c : out) {
    const double e = 0.5 * c.amplitude_m * c.amplitude_m;
    total += e;
    const double lambda = kTwoPi / wavenumber(c.omega_rad_s, s.depth_m);
    if (2.0 * c.amplitude_m / lambda > kBreakingSteepness) {
      ++steep;
      steep_energy += e;
    }
  }
  if (steep > 0) {
    throw Error("hs_m: " + std::to_string(steep) + " of " + std::to_string(n) +
                " components, carrying " + num(100.0 * steep_energy / total) +
                "% of m0, are steeper than breaking (H/L > 1/7); lower hs_m, raise tp_s, or use "
                "more components");
  }
  return out;
}

std::vector<WaveComponent> listed(const SeaStateSpec& s) {
  if (s.waves.empty()) throw Error("waves: a list sea needs at least one wave");
  std::vector<WaveComponent> out;
  for (std::size_t i = 0; i < s.waves.size(); ++i) {
    const auto& w = s.waves[i];
    const std::string where = "waves[" + std::to_string(i) + "].";
    if (!(std::isfinite(w.amplitude_m) && w.amplitude_m >= 0.0))
      throw Error(where + "amplitude_m: must be finite and >= 0, got " + num(w.amplitude_m));
    if (!(std::isfinite(w.period_s) && w.period_s > 0.0))
      throw Error(where + "period_s: must be a positive finite number, got " + num(w.period_s));
    if (!std::isfinite(w.direction_deg)) throw Error(where + "direction_deg: must be finite");
    if (!std::isfinite(w.phase_deg)) throw Error(where + "phase_deg: must be finite");
    WaveComponent c;
    c.amplitude_m = w.amplitude_m;
    c.omega_rad_s = kTwoPi / w.period_s;
    c.direction_rad = deg_to_rad(w.direction_deg);
    c.phase_rad = deg_to_rad(w.phase_deg);
    check_breaking(2.0 * c.amplitude_m, kTwoPi / wavenumber(c.omega_rad_s, s.depth_m),
                   where + "amplitude_m");
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::vector<WaveComponent> build_components(const SeaStateSpec& s) {
  if (!(s.depth_m > 0.0))
    throw Error("depth_m: must be > 0 (absent = deep water), got " + num(s.depth_m));
  require_finite("direction_deg", s.direction_deg);
  if (s.components < 0)
    throw Error("components: must be >= 1, got " + std::to_string(s.components));
  switch (s.type) {
    case SeaType::kRegular:
      return regular(s);
    case SeaType::kSeed:
      return seed_generator(s);
    case SeaType::kJonswap:
    case SeaType::kPiersonMoskowitz:
      return spectral(s);
    case SeaType::kList:
      return listed(s);
  }
  throw Error("type: unknown sea type");
}

WaveField build_wave_field(const SeaStateSpec& s) {
  WaveFieldOptions o;
  o.depth_m = s.depth_m;
  o.density_kg_m3 = s.density_kg_m3;
  o.gerstner_steepness = s.gerstner_steepness;
  o.ramp_s = s.ramp_s;
  return WaveField(build_components(s), o);
}

SpectralBand spectral_band(double hs_m, double tp_s, double gamma) {
  const SpectrumTable t = spectrum_table(hs_m, tp_s, gamma);
  SpectralBand b;
  b.omega_lo = t.quantile(0.001);
  b.omega_hi = t.quantile(0.995);
  b.energy_fraction = (t.cdf(b.omega_hi) - t.cdf(b.omega_lo)) / t.total();
  return b;
}

}  // namespace seaway::ocean
