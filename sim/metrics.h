#pragma once
// The scenario metrics as one table (name, unit, which vessels have it, how it is computed),
// read by the scenario reader to validate `expect` (sim/scenario.cpp) and by the runner to
// compute the results (sim/runner.cpp), so the two cannot drift apart. Each metric's meaning:
// docs/engine.md, "Metrics"; the linear-model ratios: sim/linear_metrics.h.
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/world.h"
#include "ocean/wave_field.h"
#include "sim/manoeuvres.h"
#include "sim/scenario.h"

namespace seaway::sim {

struct Metric {
  std::string name;
  double value = 0.0;  ///< NaN when the manoeuvre did not complete
};

/// Which vessels have a metric.
enum class MetricScope {
  kEvery,            ///< every physics vessel
  kManoeuvre,        ///< vessels with any standard manoeuvre
  kTurningCircle,    ///< "manoeuvre": turning circle
  kZigZag,           ///< zig-zag
  kStopping,         ///< stopping (crash stop)
  kRegularLinear,    ///< restrained vessels in a regular sea (one wave component)
  kIrregularLinear,  ///< restrained vessels in an irregular sea (two or more components)
};

/// What the runner gathered of one vessel over the run, and the analyses the metrics share
/// (computed on first use).
class MetricInput {
 public:
  const Scenario* scenario = nullptr;
  const VesselSpec* vessel = nullptr;
  int index = 0;  ///< the vessel's index in the world
  const engine::World* world = nullptr;
  const ocean::WaveField* field = nullptr;
  double g_m_s2 = 9.81;
  double length_m = 0.0;  ///< L: mesh length (L-scaled metrics, Fn)
  const std::vector<TrackSample>* track = nullptr;
  /// traces at every step: time, roll, heave (of G from its equilibrium), pitch
  const std::vector<double>*t = nullptr, *roll = nullptr, *heave = nullptr, *pitch = nullptr;
  double max_abs_roll_rad = 0.0, max_abs_pitch_rad = 0.0;
  double z_sum = 0.0, z_sq = 0.0;  ///< Σ z_G, Σ z_G² over the steps
  long long samples = 0;
  double approach_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  bool has_energy = false;  ///< calm water and a floating equilibrium: energy metrics exist
  double e0_J = 0.0, e_max_J = 0.0, e_last_J = 0.0;

  const TurningCircle& turning_circle() const;
  const ZigZag& zigzag() const;
  const Stopping& stopping() const;
  /// A linear-model ratio by name (sim/linear_metrics.h); NaN when not computed.
  double linear(const char* name) const;

 private:
  mutable std::optional<TurningCircle> turning_;
  mutable std::optional<ZigZag> zigzag_;
  mutable std::optional<Stopping> stopping_;
  mutable std::optional<std::vector<std::pair<std::string, double>>> linear_;
};

struct MetricDef {
  const char* name;
  const char* unit;  ///< SI unit, "-" for ratios and counts
  MetricScope scope;
  double (*compute)(const MetricInput&);
  const char* description;
};

/// Every metric, in output order.
std::span<const MetricDef> metric_table();
/// Whether a vessel of the scenario has the metric.
bool metric_applies(const MetricDef& m, const VesselSpec& v, int sea_components);
/// The metrics of one vessel (those that apply, in table order).
std::vector<Metric> compute_metrics(const MetricInput& in);

/// Metric names every vessel has, and those of its manoeuvre (docs/engine.md, "Metrics").
std::vector<std::string> scenario_metric_names(const Manoeuvre& m);
/// All metric names of vessel v in a sea of sea_components wave components: those above, and
/// with a restraint the linear-model metrics (sim/linear_metrics.h) — the regular-wave RAO
/// ratios with exactly one component, the irregular-sea ratios with two or more.
std::vector<std::string> scenario_metric_names(const VesselSpec& v, int sea_components);
/// Why a linear-model metric is not available for v ("" when it is, or for other metrics).
std::string linear_metric_requirement(const std::string& metric, const VesselSpec& v,
                                      int sea_components);

/// Mean period of an oscillation about zero from its zero crossings (linearly interpolated
/// between samples): twice the mean interval between successive crossings. A decaying free
/// oscillation gives its damped natural period. NaN with fewer than 3 crossings.
double zero_crossing_period(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace seaway::sim
