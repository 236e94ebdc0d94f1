// ctest-labels: unit
// zero_crossing_period (the roll_period_s metric of `seaway regress`): a damped
// sinusoid's damped period from its interpolated zero crossings, a phase offset and a coarse
// sampling, and NaN for too few crossings.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/runner.h"

namespace seaway::sim {
namespace {

void damped(double period, double zeta, double dt, double t_end, double phase,
            std::vector<double>& t, std::vector<double>& x) {
  t.clear();
  x.clear();
  const double wd = 2 * M_PI / period, wn = wd / std::sqrt(1 - zeta * zeta);
  for (double s = 0; s <= t_end; s += dt) {
    t.push_back(s);
    x.push_back(std::exp(-zeta * wn * s) * std::cos(wd * s + phase));
  }
}

TEST(regress, ZeroCrossingPeriodOfDampedSinusoid) {
  std::vector<double> t, x;
  damped(4.3, 0.09, 0.005, 20.0, 0.0, t, x);
  EXPECT_NEAR(zero_crossing_period(t, x), 4.3, 1e-4);
  damped(3.5, 0.0, 0.1, 30.0, 0.7, t, x);  // coarse: linear interpolation between samples
  EXPECT_NEAR(zero_crossing_period(t, x), 3.5, 5e-3);
}

TEST(regress, ZeroCrossingPeriodNeedsThreeCrossings) {
  std::vector<double> t, x;
  damped(10.0, 0.0, 0.01, 12.0, 0.0, t, x);  // crossings at 2.5 and 7.5 s only
  EXPECT_TRUE(std::isnan(zero_crossing_period(t, x)));
  EXPECT_TRUE(std::isnan(zero_crossing_period({}, {})));
  EXPECT_TRUE(std::isnan(zero_crossing_period({0, 1, 2}, {1, 1, 1})));
}

}  // namespace
}  // namespace seaway::sim
