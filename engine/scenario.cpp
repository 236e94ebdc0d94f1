#include "engine/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"
#include "engine/metrics.h"
#include "engine/recorder.h"

namespace seaway::engine {

bool Expectation::holds(double actual) const {
  if (std::isnan(actual)) return false;
  if (!one_sided) return std::abs(actual - value) <= tolerance;
  return (!min || actual >= *min) && (!max || actual <= *max);
}

namespace {
std::string num_text(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
}  // namespace

std::string Expectation::expected_text(bool ascii_only) const {
  if (!one_sided) return num_text(value);
  if (min && max) return "[" + num_text(*min) + ", " + num_text(*max) + "]";
  if (max) return std::string(ascii_only ? "<= " : "≤ ") + num_text(*max);
  return std::string(ascii_only ? ">= " : "≥ ") + num_text(*min);
}

std::string Expectation::tolerance_text() const {
  return one_sided ? std::string("-") : num_text(tolerance);
}

std::vector<std::string> scenario_metric_names(const Manoeuvre& m) {
  // the metrics every vessel has and its manoeuvre's (engine/metrics.h)
  VesselSpec v;
  v.manoeuvre = m;
  std::vector<std::string> names;
  for (const MetricDef& d : metric_table())
    if (d.scope != MetricScope::kRegularLinear && d.scope != MetricScope::kIrregularLinear &&
        metric_applies(d, v, 0))
      names.emplace_back(d.name);
  return names;
}

namespace {

const MetricDef* find_metric(const std::string& name) {
  for (const MetricDef& d : metric_table())
    if (name == d.name) return &d;
  return nullptr;
}

}  // namespace

std::vector<std::string> scenario_metric_names(const VesselSpec& v, int sea_components) {
  std::vector<std::string> names;
  for (const MetricDef& d : metric_table())
    if (metric_applies(d, v, sea_components)) names.emplace_back(d.name);
  return names;
}

std::string linear_metric_requirement(const std::string& metric, const VesselSpec& v,
                                      int sea_components) {
  const MetricDef* d = find_metric(metric);
  const bool rao = d && d->scope == MetricScope::kRegularLinear,
             irr = d && d->scope == MetricScope::kIrregularLinear;
  if (!rao && !irr) return "";
  if (!v.restraint.enabled)
    return metric +
           " compares with the linear model about steady motion: the vessel needs a "
           "`restraint` (soft surge/sway/yaw springs)";
  if (rao && sea_components != 1)
    return metric + " needs a regular sea (exactly one wave component), the sea has " +
           std::to_string(sea_components);
  if (irr && sea_components < 2)
    return metric + " needs an irregular sea (two or more wave components), the sea has " +
           std::to_string(sea_components);
  return "";
}

}  // namespace seaway::engine
