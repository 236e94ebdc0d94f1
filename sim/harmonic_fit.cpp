#include "sim/harmonic_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace seaway::sim {

double HarmonicFit::amplitude() const { return std::hypot(a, b); }
double HarmonicFit::second_amplitude() const { return std::hypot(a2, b2); }

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x,
                          std::size_t begin, std::size_t end, double we) {
  if (end > std::min(t.size(), x.size()) || end < begin + 5)
    throw Error("fit_harmonics: needs at least 5 samples inside the trace");
  // normal equations of the 5-term basis
  Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
  for (std::size_t i = begin; i < end; ++i) {
    Eigen::Matrix<double, 5, 1> f;
    f << 1.0, std::cos(we * t[i]), std::sin(we * t[i]), std::cos(2 * we * t[i]),
        std::sin(2 * we * t[i]);
    N += f * f.transpose();
    r += f * x[i];
  }
  const Eigen::Matrix<double, 5, 1> c = N.ldlt().solve(r);
  HarmonicFit fit;
  fit.mean = c(0);
  fit.a = c(1);
  fit.b = c(2);
  fit.a2 = c(3);
  fit.b2 = c(4);
  double ss = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double m = c(0) + c(1) * std::cos(we * t[i]) + c(2) * std::sin(we * t[i]) +
                     c(3) * std::cos(2 * we * t[i]) + c(4) * std::sin(2 * we * t[i]);
    ss += (x[i] - m) * (x[i] - m);
  }
  fit.residual = std::sqrt(ss / double(end - begin));
  return fit;
}

SampleRange last_whole_periods(const std::vector<double>& t, double we, double t_start) {
  SampleRange s;
  if (t.empty() || !(we > 0.0)) return s;
  const double T = 2.0 * M_PI / we, t_end = t.back();
  s.periods = static_cast<int>(std::floor((t_end - t_start) / T + 1e-9));
  if (s.periods < 1) {
    s.periods = 0;
    return s;
  }
  // the window (t_end − n T, t_end]: with samples at a fixed step, n T of samples
  const double t0 = t_end - s.periods * T;
  s.begin = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t0 + 1e-12) - t.begin());
  s.end = t.size();
  return s;
}

}  // namespace seaway::sim
