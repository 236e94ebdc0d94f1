#pragma once
// Plausibility of a running simulation, beside the non-finite check of the step (stage 6,
// engine/step.h): a blow-up that stays finite (a 1 cm sphere thrown 461 km up by an Hs 14 m sea
// at a 0.05 s step) must stop the run with the same diagnostic instead of ending "ok". And the
// warnings a user needs before such a run: a time step too long for the hull's natural periods
// or for the sea's shortest waves. Bounds and criteria: docs/engine.md, "Plausibility guard".
#include <limits>
#include <string>
#include <vector>

#include "buoyancy/hull.h"
#include "ocean/wave_field.h"

namespace seaway::engine {

/// Loose bounds that no physical motion of this hull in this sea reaches; a state beyond them
/// is a numerical blow-up.
struct PlausibilityBounds {
  /// Height of G above the still-water level [m]: the crest bound Σa, plus twice the hull's
  /// largest extent, plus the ballistic rise (2 v_w)²/(2g) of a body thrown up at twice the
  /// orbital-velocity bound v_w = Σ a ω coth(kh), plus 1 m.
  double max_height_m = std::numeric_limits<double>::infinity();
  /// Speed of G [m/s]: 2 (U₀ + v_w) + 3 √(g L) (Froude number 3 on the largest extent L) +
  /// √(2 g max_height_m) (falling from the height bound).
  double max_speed_m_s = std::numeric_limits<double>::infinity();
};

/// The bounds for a hull in a wave field, moving initially at speed_m_s.
PlausibilityBounds plausibility_bounds(const ocean::WaveField& field, const buoyancy::Hull& hull,
                                       double speed_m_s, double g_m_s2);

}  // namespace seaway::engine
