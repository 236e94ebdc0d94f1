// ctest-labels: unit physics
// The batched kinematics query (ocean/wave_kinematics.h): the scalar reference against the
// analytic Airy formulas (Dean & Dalrymple 1991, ch. 3–4; Wheeler 1970 stretching;
// shared/reference/README.md, "Linear incident pressure"), deep and finite depth, below and
// above the mean level; the SIMD kernel against the scalar reference over a sweep of seas and
// points, to the stated tolerance.
#include "ocean/wave_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/thread_pool.h"
#include "ocean/sea_state.h"
#include "ocean/wave_field.h"

namespace seaway::ocean {
namespace {

constexpr double kRhoG = kSeaWaterDensity * kGravity;

WaveField regular(double a, double T, double dir_deg, double depth, double phase,
                  double ramp_s = 0.0) {
  WaveComponent c;
  c.amplitude_m = a;
  c.omega_rad_s = kTwoPi / T;
  c.direction_rad = deg_to_rad(dir_deg);
  c.phase_rad = phase;
  WaveFieldOptions o;
  o.depth_m = depth;
  o.ramp_s = ramp_s;
  return WaveField({c}, o);
}

// k of ω² = g k tanh(k h) by bisection (written here, independent of ocean/dispersion.h)
double wavenumber_bisect(double omega, double h) {
  if (!std::isfinite(h)) return omega * omega / kGravity;
  double lo = 1e-9, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double k = 0.5 * (lo + hi);
    (omega * omega > kGravity * k * std::tanh(k * h) ? lo : hi) = k;
  }
  return 0.5 * (lo + hi);
}

struct Out {
  std::vector<double> eta, sx, sy, u, v, w, ax, ay, az, p;
  explicit Out(std::size_t n) : eta(n), sx(n), sy(n), u(n), v(n), w(n), ax(n), ay(n), az(n), p(n) {}
  KinematicsBatch batch(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& z) {
    KinematicsBatch b;
    b.n = x.size();
    b.x = x.data();
    b.y = y.data();
    b.z = z.data();
    b.eta = eta.data();
    b.slope_x = sx.data();
    b.slope_y = sy.data();
    b.u = u.data();
    b.v = v.data();
    b.w = w.data();
    b.ax = ax.data();
    b.ay = ay.data();
    b.az = az.data();
    b.p = p.data();
    return b;
  }
};

// One regular wave: the reference at points under crest, trough and mid-phase, below and
// above the mean level, against η = a cos ψ, u = a ω Zu(z') cos ψ d, w = a ω Zw(z') sin ψ,
// ∂u/∂t = a ω² Zu sin ψ d, ∂w/∂t = −a ω² Zw cos ψ, p = ρ g [a Zp(z') cos ψ − z] below η,
// z' = h (z − η)/(h + η) (deep: z − η), clamped to [−h, 0].
void check_airy(double h) {
  const double a = 1.5, T = 8.0, dir = deg_to_rad(60.0), phi = 0.7, t = 13.0;
  const WaveField f = regular(a, T, 60.0, h, phi);
  const double w0 = kTwoPi / T, k = wavenumber_bisect(w0, h);
  ASSERT_NEAR(f.components()[0].k_rad_m, k, 1e-9 * k);
  const double dx = std::sin(dir), dy = std::cos(dir);
  const bool deep = !std::isfinite(h);
  std::vector<double> x, y, z;
  for (double psi0 : {0.0, 0.9, kPi / 2, 2.0, kPi, 4.4})  // ψ at the point
    for (double zz : {1.2, 0.5, 0.0, -0.5, -3.0, -11.0}) {
      if (!deep && zz <= -h) continue;
      // a point on the wave ray at phase psi0: k d·x = psi0 + ω t − φ
      const double s = (psi0 + w0 * t - phi) / k;
      x.push_back(s * dx + 7.0 * dy);  // plus an offset along the crest
      y.push_back(s * dy - 7.0 * dx);
      z.push_back(zz);
    }
  Out o(x.size());
  f.kinematics_reference(o.batch(x, y, z), t);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double psi = k * (dx * x[i] + dy * y[i]) - w0 * t + phi;
    const double eta = a * std::cos(psi);
    double zs = deep ? z[i] - eta : h * (z[i] - eta) / (h + eta);
    zs = std::min(zs, 0.0);
    const double Zp = deep ? std::exp(k * zs) : std::cosh(k * (zs + h)) / std::cosh(k * h);
    const double Zu = deep ? std::exp(k * zs) : std::cosh(k * (zs + h)) / std::sinh(k * h);
    const double Zw = deep ? std::exp(k * zs) : std::sinh(k * (zs + h)) / std::sinh(k * h);
    const double uh = a * w0 * Zu * std::cos(psi), ah = a * w0 * w0 * Zu * std::sin(psi);
    const double tol = 1e-9;
    SCOPED_TRACE(testing::Message() << "h=" << h << " point " << i << " z=" << z[i]);
    EXPECT_NEAR(o.eta[i], eta, tol);
    EXPECT_NEAR(o.sx[i], -a * k * dx * std::sin(psi), tol);
    EXPECT_NEAR(o.sy[i], -a * k * dy * std::sin(psi), tol);
    EXPECT_NEAR(o.u[i], uh * dx, tol);
    EXPECT_NEAR(o.v[i], uh * dy, tol);
    EXPECT_NEAR(o.w[i], a * w0 * Zw * std::sin(psi), tol);
    EXPECT_NEAR(o.ax[i], ah * dx, tol);
    EXPECT_NEAR(o.ay[i], ah * dy, tol);
    EXPECT_NEAR(o.az[i], -a * w0 * w0 * Zw * std::cos(psi), tol);
    const double p = z[i] < eta ? kRhoG * (a * Zp * std::cos(psi) - z[i]) : 0.0;
    EXPECT_NEAR(o.p[i], p, 1e-9 * kRhoG);
  }
}

TEST(WaveKinematics, ReferenceIsAiryDeepWaterWithWheelerStretching) { check_airy(kDeepWater); }

TEST(WaveKinematics, ReferenceIsAiryFiniteDepthWithWheelerStretching) {
  check_airy(20.0);  // k h ≈ 1.4: intermediate depth
  check_airy(6.0);   // k h ≈ 0.7: shallow side
}

TEST(WaveKinematics, StretchingAboveTheMeanLevel) {
  // Under a crest (η = a) a point at z = a/2 sits a/2 below the surface: Wheeler evaluates the
  // profile at z' = −a/2, not at z = +a/2 (where e^{kz} would over-predict)
  const double a = 2.0;
  const WaveField f = regular(a, 10.0, 90.0, kDeepWater, 0.0);
  const double k = f.components()[0].k_rad_m, w0 = kTwoPi / 10.0;
  const Eigen::Vector3d q(0, 0, 0.5 * a);  // ψ = 0 at t = 0: a crest
  EXPECT_NEAR(f.elevation(0, 0, 0), a, 1e-12);
  EXPECT_NEAR(f.velocity(q, 0).x(), a * w0 * std::exp(-0.5 * k * a), 1e-12);
  EXPECT_NEAR(f.pressure(q, 0), kRhoG * (a * std::exp(-0.5 * k * a) - 0.5 * a), 1e-6);
  // at the surface p = 0 whatever the profile
  EXPECT_NEAR(f.pressure({0, 0, a - 1e-12}, 0), 0.0, 1e-6);
}

TEST(WaveKinematics, RampScalesTheWavePartAndAddsItsRate) {
  const WaveField f = regular(1.0, 7.0, 20.0, kDeepWater, 0.4, 10.0);
  const WaveField full = regular(1.0, 7.0, 20.0, kDeepWater, 0.4);
  const double t = 3.0, r = f.ramp(t), rr = f.ramp_rate(t);
  ASSERT_GT(rr, 0.0);
  std::vector<double> x{3.0}, y{-2.0}, z{-1.5};
  Out o(1), g(1);
  f.kinematics_reference(o.batch(x, y, z), t);
  full.kinematics_reference(g.batch(x, y, z), t);
  EXPECT_NEAR(o.eta[0], r * g.eta[0], 1e-12);
  // the same point relative to the ramped surface: velocity r u(z − r η), ∂/∂t adds ṙ u
  std::vector<double> z2{-1.5 - o.eta[0] + g.eta[0]};
  Out h(1);
  full.kinematics_reference(h.batch(x, y, z2), t);
  EXPECT_NEAR(o.u[0], r * h.u[0], 1e-12);
  EXPECT_NEAR(o.ax[0], r * h.ax[0] + rr * h.u[0], 1e-12);
}

// The SIMD kernel against the scalar reference: |Δ| ≤ 1e-6 of the scale of each quantity
// (Σa for η, Σak for ∇η, Σaω for u, Σaω² for ∂u/∂t, ρ g Σa for p).
TEST(WaveKinematics, SimdMatchesReferenceOverSeasAndPoints) {
  if (!WaveField::simd_available()) GTEST_SKIP() << "no AVX2: the reference is the only path";
  struct Sea {
    int n;
    double depth, ramp;
  };
  const Sea seas[] = {{1, kDeepWater, 0.0},    {32, kDeepWater, 0.0}, {32, 40.0, 0.0},
                      {100, kDeepWater, 30.0}, {48, 15.0, 0.0},       {300, kDeepWater, 0.0}};
  double worst[5] = {};
  for (const Sea& sea : seas) {
    WaveField f;
    if (sea.n == 1) {
      f = regular(1.3, 9.0, 250.0, sea.depth, 1.1);
    } else {
      SeaStateSpec s;
      s.type = SeaType::kJonswap;
      s.hs_m = 4.0;
      s.tp_s = 10.0;
      s.spreading_s = 6.0;
      s.direction_deg = 120.0;
      s.components = sea.n;
      s.seed = 17;
      s.depth_m = sea.depth;
      s.ramp_s = sea.ramp;
      f = build_wave_field(s);
    }
    double sa = 0, sak = 0, saw = 0, saw2 = 0;
    for (const auto& c : f.components()) {
      sa += c.amplitude_m;
      sak += c.amplitude_m * c.k_rad_m;
      saw += c.amplitude_m * c.omega_rad_s;
      saw2 += c.amplitude_m * c.omega_rad_s * c.omega_rad_s;
    }
    // 1001 points (not a multiple of 8): far from the origin, crests to the bed
    std::vector<double> x, y, z;
    for (int i = 0; i < 1001; ++i) {
      x.push_back(-3000.0 + 6.1 * i);
      y.push_back(12000.0 - 2.3 * i);
      const double zmax = 4.0, zmin = std::isfinite(sea.depth) ? -sea.depth : -60.0;
      z.push_back(zmax + (zmin - zmax) * ((i * 37) % 1001) / 1000.0);
    }
    for (double t : {0.0, 7.5, 3600.0}) {
      Out s(x.size()), r(x.size());
      BatchOptions o;
      o.parallel = false;
      f.kinematics(s.batch(x, y, z), t, o);
      f.kinematics_reference(r.batch(x, y, z), t);
      for (std::size_t i = 0; i < x.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "n=" << sea.n << " h=" << sea.depth << " t=" << t
                                        << " point " << i << " z=" << z[i]);
        const double d[5] = {
            std::abs(s.eta[i] - r.eta[i]) / sa,
            std::max(std::abs(s.sx[i] - r.sx[i]), std::abs(s.sy[i] - r.sy[i])) / sak,
            std::max(
                {std::abs(s.u[i] - r.u[i]), std::abs(s.v[i] - r.v[i]), std::abs(s.w[i] - r.w[i])}) /
                saw,
            std::max({std::abs(s.ax[i] - r.ax[i]), std::abs(s.ay[i] - r.ay[i]),
                      std::abs(s.az[i] - r.az[i])}) /
                saw2,
            std::abs(s.p[i] - r.p[i]) / (kRhoG * sa)};
        for (int j = 0; j < 5; ++j) {
          ASSERT_LE(d[j], 1e-6) << "quantity " << j;
          worst[j] = std::max(worst[j], d[j]);
        }
      }
    }
  }
  std::printf("worst relative differences: eta %.2g slope %.2g u %.2g a %.2g p %.2g\n", worst[0],
              worst[1], worst[2], worst[3], worst[4]);
}

TEST(WaveKinematics, OnlyTheRequestedOutputsAreWrittenAndParallelIsSerial) {
  SeaStateSpec s;
  s.type = SeaType::kJonswap;
  s.hs_m = 2.0;
  s.tp_s = 8.0;
  s.components = 64;
  s.seed = 4;
  const WaveField f = build_wave_field(s);
  std::vector<double> x(20000), y(20000), z(20000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::fmod(i * 7.31, 900.0);
    y[i] = std::fmod(i * 3.17, 700.0);
    z[i] = -std::fmod(i * 0.37, 20.0);
  }
  Out a(x.size()), b(x.size());
  KinematicsBatch ba = a.batch(x, y, z), bb = b.batch(x, y, z);
  ba.ax = ba.ay = ba.az = nullptr;  // no acceleration: left as it was (0)
  BatchOptions serial;
  serial.parallel = false;
  ThreadPool pool(2);
  BatchOptions par;
  par.pool = &pool;
  f.kinematics(ba, 5.0, serial);
  f.kinematics(bb, 5.0, par);
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.p, b.p);
  for (double v : a.ax) ASSERT_EQ(v, 0.0);
  // and p alone equals p with everything else
  std::vector<double> p(x.size());
  f.sample_pressure(x, y, z, 5.0, p, serial);
  EXPECT_EQ(p, a.p);
}

}  // namespace
}  // namespace seaway::ocean
