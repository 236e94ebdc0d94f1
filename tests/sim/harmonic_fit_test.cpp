// ctest-labels: unit physics
// The harmonic fit (sim/harmonic_fit.h) and the whole-period window on synthetic signals with
// known answers, and the RAO ratio of sim/linear_metrics.h built on them.
#include "sim/harmonic_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/linear_metrics.h"

namespace seaway::sim {
namespace {

struct Trace {
  std::vector<double> t, x;
};

// x = c + A cos(ωt + ε) + A2 cos(2ωt + ε2) (+ a slow drift), sampled at dt
Trace synth(double c, double A, double eps, double A2, double w, double dt, double T,
            double drift = 0.0) {
  Trace s;
  for (double t = dt; t <= T + 1e-12; t += dt) {
    s.t.push_back(t);
    s.x.push_back(c + A * std::cos(w * t + eps) + A2 * std::cos(2 * w * t + 0.3) + drift * t);
  }
  return s;
}

TEST(HarmonicFit, RecoversAmplitudePhaseMeanAndSecondHarmonic) {
  const double w = 2.0;
  const Trace s = synth(0.7, 0.25, 0.4, 0.05, w, 0.005, 40.0);
  const HarmonicFit f = fit_harmonics(s.t, s.x, 0, s.t.size(), w);
  EXPECT_NEAR(f.mean, 0.7, 1e-9);
  EXPECT_NEAR(f.amplitude(), 0.25, 1e-9);
  EXPECT_NEAR(std::atan2(-f.b, f.a), 0.4, 1e-9);  // phase lead over cos ωt
  EXPECT_NEAR(f.second_amplitude(), 0.05, 1e-9);
  EXPECT_LT(f.residual, 1e-9);
}

TEST(HarmonicFit, NeedsFiveSamples) {
  const std::vector<double> t = {0, 1, 2, 3}, x = {0, 1, 0, -1};
  EXPECT_THROW(fit_harmonics(t, x, 0, 4, 1.0), std::exception);
}

TEST(HarmonicFit, LastWholePeriodsEndAtTheLastSample) {
  const double w = 2.0 * M_PI / 1.5;  // T = 1.5 s
  const Trace s = synth(0, 1, 0, 0, w, 0.01, 20.0);
  const SampleRange r = last_whole_periods(s.t, w, 10.0);
  EXPECT_EQ(r.periods, 6);  // floor((20 − 10)/1.5)
  EXPECT_EQ(r.end, s.t.size());
  EXPECT_NEAR(s.t.back() - s.t[r.begin], 6 * 1.5 - 0.01, 1e-9);  // (20 − 9, 20]
  EXPECT_EQ(last_whole_periods(s.t, w, 19.0).periods, 0);
}

TEST(HarmonicFit, RaoRatioIgnoresTheTransientBeforeTheWindow) {
  // a large decaying transient before t = 20 s and the steady response A = 0.2 after it
  const double w = 5.0;
  Trace s;
  for (double t = 0.005; t <= 40.0 + 1e-12; t += 0.005) {
    s.t.push_back(t);
    const double transient = t < 20.0 ? 3.0 * std::cos(7.3 * t) : 0.0;
    s.x.push_back(0.2 * std::cos(w * t - 1.0) + transient + 0.01 * std::cos(2 * w * t));
  }
  EXPECT_NEAR(rao_ratio(s.t, s.x, w, 20.0, 0.2), 1.0, 1e-6);
  EXPECT_NEAR(rao_ratio(s.t, s.x, w, 20.0, 0.1), 2.0, 1e-6);
  EXPECT_TRUE(std::isnan(rao_ratio(s.t, s.x, w, 39.5, 0.2)));  // not one whole period
  EXPECT_TRUE(std::isnan(rao_ratio(s.t, s.x, w, 20.0, 0.0)));
}

TEST(HarmonicFit, ASlowDriftBarelyMovesTheFirstHarmonic) {
  // a drift of 1 mm/s over 20 whole periods: the first harmonic is nearly orthogonal to it
  const double w = 2.0 * M_PI;
  const Trace s = synth(0.0, 0.1, 0.0, 0.0, w, 0.005, 20.0, 0.001);
  const SampleRange r = last_whole_periods(s.t, w, 0.0);
  EXPECT_NEAR(fit_harmonics(s.t, s.x, r.begin, r.end, w).amplitude(), 0.1, 0.002);
}

}  // namespace
}  // namespace seaway::sim
