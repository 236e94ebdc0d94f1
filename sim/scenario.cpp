#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"

namespace seaway::sim {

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

}  // namespace seaway::sim
