#include "engine/plausibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "buoyancy/hydrostatics.h"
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

}  // namespace seaway::engine
