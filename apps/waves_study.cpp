// The study of `seaway waves` (apps/waves_study.h): the summary, the crests and the record.
#include "apps/waves_study.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <utility>

#include "core/atomic_file.h"

namespace seaway::apps {

namespace {

RecordStats record_stats(const std::vector<double>& eta, double dt) {
  RecordStats r;
  if (eta.empty()) return r;
  double sum = 0.0, sum2 = 0.0;
  r.max_m = r.min_m = eta[0];
  for (double e : eta) {
    sum += e;
    r.max_m = std::max(r.max_m, e);
    r.min_m = std::min(r.min_m, e);
  }
  r.mean_m = sum / eta.size();
  for (double e : eta) sum2 += (e - r.mean_m) * (e - r.mean_m);
  r.hs_m = 4.0 * std::sqrt(sum2 / eta.size());
  // mean zero up-crossing period from the first to the last up-crossing (interpolated)
  double first = -1.0, last = -1.0;
  for (std::size_t i = 1; i < eta.size(); ++i) {
    const double a = eta[i - 1] - r.mean_m, b = eta[i] - r.mean_m;
    if (a < 0.0 && b >= 0.0) {
      const double tc = (i - 1 + a / (a - b)) * dt;
      if (first < 0.0) first = tc;
      last = tc;
      ++r.upcrossings;
    }
  }
  if (r.upcrossings > 1) r.tz_s = (last - first) / (r.upcrossings - 1);
  return r;
}

}  // namespace

WavesStudy run_waves_study(const WavesRequest& req, ocean::WaveField field) {
  WavesStudy st;
  st.field = std::move(field);
  st.summary = st.field.summary();
  if (!req.out.empty()) {
    AtomicFile f(req.out);
    auto& o = f.stream();
    // enough significant digits that consecutive times differ: the digits of t_max / dt and
    // three more (t0 = 1e7 s at dt 0.05 s needs 12), from 9 to 17 (all a double holds)
    const double tmax = std::max(std::abs(req.t0_s), std::abs(req.t0_s + req.duration_s));
    const int time_digits = std::clamp(
        static_cast<int>(std::ceil(std::log10(std::max(tmax / req.dt_s, 1.0)))) + 3, 9, 17);
    o.precision(9);
    o << "t_s";
    for (std::size_t i = 0; i < req.points.size(); ++i) {
      if (req.eta) o << ",eta" << i << "_m";
      if (req.velocity) o << ",u" << i << "_m_s,v" << i << "_m_s,w" << i << "_m_s";
      if (req.pressure) o << ",p" << i << "_Pa";
    }
    o << "\n";
    const long n = static_cast<long>(std::floor(req.duration_s / req.dt_s + 1e-9)) + 1;
    std::vector<double> eta0;
    eta0.reserve(n);
    for (long s = 0; s < n; ++s) {
      const double t = req.t0_s + s * req.dt_s;
      o << std::setprecision(time_digits) << t << std::setprecision(9);
      for (std::size_t i = 0; i < req.points.size(); ++i) {
        const Eigen::Vector3d p(req.points[i].x, req.points[i].y, req.points[i].z);
        const double eta = st.field.elevation(p.x(), p.y(), t);
        if (i == 0) eta0.push_back(eta);
        if (req.eta) o << ',' << eta;
        if (req.velocity) {
          const Eigen::Vector3d v = st.field.velocity(p, t);
          o << ',' << v.x() << ',' << v.y() << ',' << v.z();
        }
        if (req.pressure) o << ',' << st.field.pressure(p, t);
      }
      o << '\n';
    }
    f.commit();
    st.record = record_stats(eta0, req.dt_s);
  }

  // Σ a bounds |η| (all crests in phase); the expected largest crest of a record of the
  // duration is smaller: for a narrow-band Gaussian sea the crests are Rayleigh distributed
  // with σ² = m0, and the largest of N ≈ duration / Tz waves has the expectation
  //   E[η_max] ≈ √(m0) (√(2 ln N) + γ / √(2 ln N)),  γ = 0.5772 (Euler)
  // (Longuet-Higgins 1952, J. Mar. Res. 11; Cartwright & Longuet-Higgins 1956). Valid for
  // N ≫ 1 linear waves; a single component's crest is its amplitude.
  st.expected_crest_m = st.summary.max_crest_m;
  if (st.field.components().size() > 1 && st.summary.tz_s > 0.0) {
    const double n_waves = req.duration_s / st.summary.tz_s;
    if (n_waves > 1.0) {
      const double l = std::sqrt(2.0 * std::log(n_waves));
      st.expected_crest_m =
          std::min(st.summary.max_crest_m, std::sqrt(st.summary.m0_m2) * (l + 0.5772 / l));
    }
  }
  st.short_record = !req.out.empty() && st.record.upcrossings < 2;
  return st;
}

}  // namespace seaway::apps
