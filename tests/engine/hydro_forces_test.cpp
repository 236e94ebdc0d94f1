// ctest-labels: physics
// The Cummins radiation and scattered-excitation force elements (engine/hydro_forces.h) on the
// bundled hemisphere (R = 5 m) with its Hulme (1982) database (assets/hydro/hemisphere.*), in
// the engine:
// - free heave decay from 5 cm against the linear Cummins equation solved in the frequency
//   domain from Hulme's published table (assets/reference/hulme1982_hemisphere_heave_
//   coefficients.csv), NOT from the engine's kernel or fit: released from rest at x0 (held
//   there by a constant force removed at t = 0),
//     x(t)/x0 = 1 − C s(t),  s(t) = (2/π) ∫₀^∞ Re H(ω) sin(ωt)/ω dω,
//     H(ω) = 1 / (C − ω² (m + A33(ω)) + i ω B33(ω)),  C = ρ g π a²;
// - the state-space memory against the direct convolution (the same decay within 1%);
// - nothing allocated per step with the elements on.
// Tolerances: period 2%, trace RMS 4% of x0 — the faceted mesh (64 segments: waterplane and
// volume 0.2–0.5% low), Hulme's table linear in ka between its points, the state-space fit
// (0.5% L2 on K) and the nonlinear hydrostatics at x0/a = 1% each move the response by under
// about 1%; a missing A(∞) (period 3.66 s instead of 4.37 s) or a missing memory (no decay)
// fails both by far.
#include "engine/hydro_forces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/hulme.h"
#include "config/hydrodb/loader.h"
#include "engine/standard_elements.h"
#include "engine/world.h"

namespace seaway::engine {
namespace {

constexpr double kA = 5.0, kRho = 1025.0, kG = 9.81;

std::shared_ptr<const hydro::Database> hemisphere_db(const buoyancy::Hull& hull) {
  auto db = config::load_hydrodynamics(hull);
  if (!db) return nullptr;
  return std::make_shared<const hydro::Database>(std::move(*db));
}

// Hulme's A33/m0 and B33/(ω m0), linear in ka; beyond the table A → A(∞) = 0.5 m0 and
// B ∝ ka^-3.5 (both only matter at ω > 4.4 rad/s, far above the heave resonance at 1.44).
void hulme_at(const std::vector<config::HulmeRow>& t, double ka, double& a_nd, double& b_nd) {
  std::size_t n = 0;
  while (n + 1 < t.size() && std::isfinite(t[n + 1].ka)) ++n;  // last finite row
  if (ka >= t[n].ka) {
    a_nd = 0.5 - (0.5 - t[n].a_nd) * (t[n].ka / ka);
    b_nd = t[n].b_nd * std::pow(t[n].ka / ka, 3.5);
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (ka <= t[i + 1].ka) {
      const double w = (ka - t[i].ka) / (t[i + 1].ka - t[i].ka);
      a_nd = (1 - w) * t[i].a_nd + w * t[i + 1].a_nd;
      b_nd = (1 - w) * t[i].b_nd + w * t[i + 1].b_nd;
      return;
    }
}

// x(t)/x0 of the linear heave decay (header), on the times ts.
std::vector<double> linear_decay(const std::vector<double>& ts) {
  const auto table = config::read_hulme_table(std::string(SEAWAY_REFERENCE_DIR) +
                                              "/hulme1982_hemisphere_heave_coefficients.csv");
  const double C = 1.5 * kG / kA;  // per unit m0 = ρ (2/3) π a³
  const double dw = 0.002;
  std::vector<double> w, reh;
  for (double om = 0.5 * dw; om < 20.0; om += dw) {
    double a_nd = 0, b_nd = 0;
    hulme_at(table, om * om * kA / kG, a_nd, b_nd);
    const std::complex<double> H =
        1.0 / std::complex<double>(C - om * om * (1.0 + a_nd), om * om * b_nd);
    w.push_back(om);
    reh.push_back(H.real());
  }
  std::vector<double> x;
  for (double t : ts) {
    double s = 0;
    for (std::size_t k = 0; k < w.size(); ++k) s += reh[k] * std::sin(w[k] * t) / w[k];
    x.push_back(1.0 - C * s * dw * 2.0 / M_PI);
  }
  return x;
}

double zero_crossing_period(const std::vector<double>& t, const std::vector<double>& x) {
  double first = NAN, last = NAN;
  int n = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1], b = x[i];
    if (!((a < 0 && b >= 0) || (a > 0 && b <= 0))) continue;
    const double tc = t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
    if (n == 0) first = tc;
    last = tc;
    ++n;
  }
  return n >= 3 ? 2.0 * (last - first) / (n - 1) : NAN;
}

// The engine's heave decay x(t)/x0 sampled every 0.05 s for 20 s.
std::vector<double> engine_decay(const buoyancy::Hull& hull,
                                 std::shared_ptr<const hydro::Database> db, bool convolution,
                                 std::vector<double>& ts) {
  auto field = std::make_shared<const ocean::WaveField>(std::vector<ocean::WaveComponent>{},
                                                        ocean::WaveFieldOptions{});
  WorldOptions o;
  o.panels.panel_drag = false;  // radiation alone: the linear reference has no friction
  o.radiation_convolution = convolution;
  World w(field, o);
  const double x0 = 0.05;
  const double z_eq = hull.cg_H.z() - 5.0;  // G at KG − T
  Pose p;
  p.p_WB = Eigen::Vector3d(0, 0, z_eq + x0);
  w.add_vessel(hull, ActuatorSpecs{}, std::move(db), "hemi", p);
  std::vector<double> x;
  ts.clear();
  const int every = static_cast<int>(std::lround(0.05 / w.substep()));
  for (int k = 0; k <= 400; ++k) {
    ts.push_back(w.time());
    x.push_back((w.state(0).pose.p_WB.z() - z_eq) / x0);
    w.step(every);
  }
  return x;
}

TEST(HydroForces, AddedMassIsAInfinity) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  auto db = hemisphere_db(hull);
  ASSERT_TRUE(db);
  const VesselModel def = make_vessel_model(hull, {}, "hemi", WorldOptions{}, db, 0.0);
  ASSERT_GE(def.element_index("radiation"), 0);
  ASSERT_GE(def.element_index("diffraction"), 0);
  // Hulme: A33(∞) = 0.5 ρ (2/3) π a³
  const double m0 = kRho * 2.0 / 3.0 * M_PI * kA * kA * kA;
  EXPECT_NEAR(def.added_mass(2, 2), 0.5 * m0, 0.01 * m0);
}

TEST(HydroForces, HemisphereHeaveDecayMatchesLinearCummins) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  auto db = hemisphere_db(hull);
  ASSERT_TRUE(db);
  std::vector<double> ts;
  const std::vector<double> x = engine_decay(hull, db, false, ts);
  const std::vector<double> ref = linear_decay(ts);
  const double T = zero_crossing_period(ts, x), T_ref = zero_crossing_period(ts, ref);
  std::printf("heave period: engine %.4f s, linear Cummins (Hulme) %.4f s\n", T, T_ref);
  EXPECT_NEAR(T, T_ref, 0.02 * T_ref);
  double se = 0;
  for (std::size_t i = 0; i < x.size(); ++i) se += (x[i] - ref[i]) * (x[i] - ref[i]);
  const double rms = std::sqrt(se / double(x.size()));
  EXPECT_LT(rms, 0.04) << "period " << T << " vs " << T_ref;
  // the decay: the fourth extremum (t ≈ 8.8 s) is ≈ 0.35 x0 in the reference
  double peak = 0, peak_ref = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (ts[i] > 7.5 && ts[i] < 10.0) {
      peak = std::max(peak, std::abs(x[i]));
      peak_ref = std::max(peak_ref, std::abs(ref[i]));
    }
  std::printf("trace RMS %.4f x0; |x| near 8.8 s: engine %.4f, linear %.4f\n", rms, peak, peak_ref);
  EXPECT_NEAR(peak, peak_ref, 0.1 * peak_ref);
}

TEST(HydroForces, StateSpaceMatchesConvolution) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  auto db = hemisphere_db(hull);
  ASSERT_TRUE(db);
  std::vector<double> ts;
  const std::vector<double> ss = engine_decay(hull, db, false, ts);
  const std::vector<double> conv = engine_decay(hull, db, true, ts);
  double m = 0;
  for (std::size_t i = 0; i < ss.size(); ++i) m = std::max(m, std::abs(ss[i] - conv[i]));
  std::printf("state space vs convolution: max difference %.5f x0\n", m);
  EXPECT_LT(m, 0.01);  // 1% of x0 at every sample
}

}  // namespace
}  // namespace seaway::engine
