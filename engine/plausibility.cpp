#include "engine/plausibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "buoyancy/hydrostatics.h"
#include "engine/runner.h"
#include "engine/scenario.h"
#include "ocean/constants.h"

namespace seaway::engine {
namespace {

// v_w = Σ a ω coth(kh): every linear orbital velocity component at or below the surface is at
// most a ω coth(kh) per wave (Airy: horizontal a ω cosh k(z+h)/sinh kh, vertical
// a ω sinh k(z+h)/sinh kh; deep water coth → 1), so their sum bounds the orbital speed.
double orbital_speed_bound(const ocean::WaveField& field) {
  double v = 0.0;
  for (const auto& c : field.components()) {
    const double kh = c.k_rad_m * field.depth_m();
    const double coth = field.deep() || kh > 20.0 ? 1.0 : 1.0 / std::tanh(kh);
    v += c.amplitude_m * c.omega_rad_s * coth;
  }
  return v;
}

}  // namespace

PlausibilityBounds plausibility_bounds(const ocean::WaveField& field, const buoyancy::Hull& hull,
                                       double speed_m_s, double g) {
  PlausibilityBounds b;
  const double L = hull.extent_m().maxCoeff();
  const double v_w = orbital_speed_bound(field);
  b.max_height_m = field.max_crest_m() + 2.0 * L + (2.0 * v_w) * (2.0 * v_w) / (2.0 * g) + 1.0;
  b.max_speed_m_s = 2.0 * (std::abs(speed_m_s) + v_w) + 3.0 * std::sqrt(g * L) +
                    std::sqrt(2.0 * g * b.max_height_m);
  return b;
}

std::vector<std::string> time_step_warnings(const Scenario& s) {
  std::vector<std::string> out;
  const double dt = s.time_step_s;
  const auto field = scenario_wave_field(s);
  const double rho = field->options().density_kg_m3, g = 9.81;
  char line[512];
  for (const auto& v : s.vessels) {
    const buoyancy::Hull& h = *v.hull;
    // undamped natural periods at the calm-water equilibrium (none if the hull sinks)
    try {
      buoyancy::Attitude a0;
      a0.draft_m = h.design_draft_m.value_or(0.5 * h.extent_m().z());
      const auto eq = buoyancy::solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, rho, g, {}, a0);
      const Eigen::Matrix<double, 6, 6> M = h.mass_matrix() + h.added_mass;
      const Eigen::Matrix<double, 6, 6>& C = eq.hydrostatics.stiffness;
      const char* names[6] = {"", "", "heave", "roll", "pitch", ""};
      for (int j : {2, 3, 4}) {
        if (!(C(j, j) > 0.0) || !(M(j, j) > 0.0)) continue;  // unstable or free: no period
        const double T = ocean::kTwoPi * std::sqrt(M(j, j) / C(j, j));
        if (T / dt >= kMinSubstepsPerPeriod) continue;
        std::snprintf(line, sizeof line,
                      "%s: time_step_s %g s: only %.1f steps per %s period %.3g s of vessel '%s' "
                      "(at least %.0f resolve it)",
                      s.file.c_str(), dt, T / dt, names[j], T, v.name.c_str(),
                      kMinSubstepsPerPeriod);
        out.emplace_back(line);
      }
    } catch (const std::exception&) {
      // a hull that cannot float has no natural periods; the run reports its sinking
    }
    // the shortest wave, met head on at the initial speed: ω_e = ω + k U
    double we_max = 0.0;
    for (const auto& c : field->components())
      if (c.amplitude_m > 0.0)
        we_max = std::max(we_max, c.omega_rad_s + c.k_rad_m * std::abs(v.speed_m_s));
    if (we_max > 0.0) {
      const double T = ocean::kTwoPi / we_max;
      if (T / dt < kMinSubstepsPerPeriod) {
        std::snprintf(line, sizeof line,
                      "%s: time_step_s %g s: only %.1f steps per period %.3g s of the sea's "
                      "shortest wave as vessel '%s' meets it (at least %.0f resolve it)",
                      s.file.c_str(), dt, T / dt, T, v.name.c_str(), kMinSubstepsPerPeriod);
        out.emplace_back(line);
      }
    }
  }
  return out;
}

}  // namespace seaway::engine
