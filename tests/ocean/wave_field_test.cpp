// ctest-labels: unit physics
// Wave-field queries against linear wave theory (Dean & Dalrymple 1991, ch. 3–4) and the
// incident pressure of shared/reference/README.md; batched kernels against the scalar ones.
#include "ocean/wave_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/thread_pool.h"
#include "ocean/sea_state.h"

namespace seaway::ocean {
namespace {

WaveField regular(double a, double T, double dir_deg, double depth = kDeepWater,
                  double phase = 0.3) {
  WaveComponent c;
  c.amplitude_m = a;
  c.omega_rad_s = kTwoPi / T;
  c.direction_rad = deg_to_rad(dir_deg);
  c.phase_rad = phase;
  WaveFieldOptions o;
  o.depth_m = depth;
  return WaveField({c}, o);
}

WaveField irregular(int n, std::uint64_t seed = 2, double depth = kDeepWater, double q = 0.0) {
  SeaStateSpec s;
  s.type = SeaType::kJonswap;
  s.hs_m = 3.0;
  s.tp_s = 9.0;
  s.spreading_s = 8.0;
  s.direction_deg = 30.0;
  s.components = n;
  s.seed = seed;
  s.depth_m = depth;
  s.gerstner_steepness = q;
  return build_wave_field(s);
}

TEST(WaveField, ElevationOfAPlaneWave) {
  // compass 90° = travelling east: η = a cos(k x − ω t + φ)
  const WaveField f = regular(1.5, 8.0, 90.0);
  const auto& c = f.components()[0];
  for (double x : {0.0, 17.0, -230.0}) {
    for (double t : {0.0, 3.3, 1000.0}) {
      EXPECT_NEAR(f.elevation(x, 55.0, t), 1.5 * std::cos(c.k_rad_m * x - c.omega_rad_s * t + 0.3),
                  1e-12);
    }
  }
  // a crest moves with the phase speed
  const double cp = c.omega_rad_s / c.k_rad_m;
  EXPECT_NEAR(f.elevation(cp * 2.0, 0.0, 2.0), f.elevation(0.0, 0.0, 0.0), 1e-9);
  // north-going wave does not vary along x
  const WaveField n = regular(1.0, 8.0, 0.0);
  EXPECT_NEAR(n.elevation(0.0, 10.0, 0.0), n.elevation(123.0, 10.0, 0.0), 1e-12);
}

TEST(WaveField, SlopeAndNormalMatchFiniteDifferences) {
  const WaveField f = irregular(40);
  const double h = 1e-4;
  for (double x : {0.0, 31.0, -77.0}) {
    const double y = 12.0, t = 5.0;
    const Eigen::Vector2d s = f.slope(x, y, t);
    EXPECT_NEAR(s.x(), (f.elevation(x + h, y, t) - f.elevation(x - h, y, t)) / (2 * h), 1e-6);
    EXPECT_NEAR(s.y(), (f.elevation(x, y + h, t) - f.elevation(x, y - h, t)) / (2 * h), 1e-6);
    const Eigen::Vector3d n = f.normal(x, y, t);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_NEAR(n.x() / n.z(), -s.x(), 1e-12);
  }
}

TEST(WaveField, KinematicSurfaceConditionAndPotentialFlow) {
  // linear kinematic condition: w(z = 0) = ∂η/∂t; deep-water orbits are circles of radius
  // a e^{kz}; the flow is incompressible (∂u/∂x + ∂w/∂z = 0) below the surface.
  const WaveField f = regular(0.5, 7.0, 90.0);
  const auto& c = f.components()[0];
  const double t = 2.0, dt = 1e-5;
  for (double x : {0.0, 5.0, 11.0}) {
    const double eta = f.elevation(x, 0, t);
    const double deta_dt = (f.elevation(x, 0, t + dt) - f.elevation(x, 0, t - dt)) / (2 * dt);
    // at the surface the stretched depth is 0: the velocity is the linear one at z = 0
    EXPECT_NEAR(f.velocity({x, 0, eta}, t).z(), deta_dt, 1e-6);
  }
  // below the surface, speed = a ω e^{k z'} with z' = z − η (Wheeler)
  const double x = 3.0, z = -4.0;
  const double zs = z - f.elevation(x, 0, t);
  EXPECT_NEAR(f.velocity({x, 0, z}, t).norm(), 0.5 * c.omega_rad_s * std::exp(c.k_rad_m * zs),
              1e-9);
  // acceleration is the time derivative of velocity at fixed stretched depth (calm-ish check:
  // compare with the analytic form a ω² e^{kz'})
  EXPECT_NEAR(f.acceleration({x, 0, z}, t).norm(),
              0.5 * c.omega_rad_s * c.omega_rad_s * std::exp(c.k_rad_m * zs), 1e-9);
}

TEST(WaveField, FiniteDepthVelocityProfile) {
  // u amplitude a ω cosh(k(z+h))/sinh(kh), w amplitude a ω sinh(k(z+h))/sinh(kh); w = 0 at
  // the bed. Tiny amplitude so that stretching is negligible.
  const double h = 8.0, a = 1e-4;
  const WaveField f = regular(a, 6.0, 90.0, h, 0.0);
  const auto& c = f.components()[0];
  const double k = c.k_rad_m, w = c.omega_rad_s;
  // at t = 0, x = 0: ψ = 0 → u is maximal, w zero; at x = λ/4 (ψ = π/2) w maximal
  for (double z : {-1.0, -4.0, -7.9}) {
    EXPECT_NEAR(f.velocity({0, 0, z}, 0).x(), a * w * std::cosh(k * (z + h)) / std::sinh(k * h),
                1e-8);
    EXPECT_NEAR(f.velocity({kPi / (2 * k), 0, z}, 0).z(),
                a * w * std::sinh(k * (z + h)) / std::sinh(k * h), 1e-8);
  }
  EXPECT_NEAR(f.velocity({kPi / (2 * k), 0, -h}, 0).z(), 0.0, 1e-12);
}

TEST(WaveField, PressureIsZeroAtTheSurfaceAndHydrostaticInCalmWater) {
  const WaveField calm;
  EXPECT_DOUBLE_EQ(calm.pressure({0, 0, -3}, 0), kSeaWaterDensity * kGravity * 3.0);
  EXPECT_DOUBLE_EQ(calm.pressure({0, 0, 1}, 0), 0.0);
  const WaveField f = irregular(32);
  for (double x : {0.0, 40.0}) {
    const double eta = f.elevation(x, 3.0, 7.0);
    EXPECT_NEAR(f.pressure({x, 3.0, eta - 1e-9}, 7.0), 0.0, 1e-3);
    EXPECT_EQ(f.pressure({x, 3.0, eta + 0.01}, 7.0), 0.0);
  }
  // deep below, the wave part decays: p → ρ g (−z)
  EXPECT_NEAR(f.pressure({0, 0, -400}, 7.0) / (kSeaWaterDensity * kGravity * 400.0), 1.0, 1e-6);
  // finite depth, small wave: p = ρ g [a cosh(k(z+h))/cosh(kh) cos ψ − z]
  const double h = 10.0, a = 1e-3;
  const WaveField s = regular(a, 5.0, 90.0, h, 0.0);
  const double k = s.components()[0].k_rad_m, z = -6.0;
  EXPECT_NEAR(s.pressure({0, 0, z}, 0),
              kSeaWaterDensity * kGravity * (a * std::cosh(k * (z + h)) / std::cosh(k * h) - z),
              1e-2);
}

TEST(WaveField, BatchedMatchesScalarWithinOneTenThousandthOfAmplitude) {
  for (int n : {1, 7, 64, 200}) {
    const WaveField f = n == 1 ? regular(1.2, 6.0, 33.0) : irregular(n);
    double amax = 0.0;
    for (const auto& c : f.components()) amax = std::max(amax, c.amplitude_m);
    std::vector<double> x, y;
    for (int i = 0; i < 3000; ++i) {
      x.push_back(-5000.0 + 3.7 * i);
      y.push_back(2000.0 - 1.3 * i);
    }
    std::vector<double> eta(x.size()), sx(x.size()), sy(x.size()), e2(x.size());
    for (bool simd : {true, false}) {
      BatchOptions o;
      o.simd = simd;
      const double t = 1234.5;
      f.sample_surface(x, y, t, eta, sx, sy, o);
      f.sample_elevation(x, y, t, e2, o);
      for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_NEAR(eta[i], f.elevation(x[i], y[i], t), 1e-4 * amax)
            << "n=" << n << " simd=" << simd;
        ASSERT_NEAR(e2[i], eta[i], 1e-6 * amax);
        const Eigen::Vector2d s = f.slope(x[i], y[i], t);
        ASSERT_NEAR(sx[i], s.x(), 1e-4 * std::max(1e-3, s.norm()) + 1e-6);
        ASSERT_NEAR(sy[i], s.y(), 1e-4 * std::max(1e-3, s.norm()) + 1e-6);
      }
    }
  }
  if (!WaveField::simd_available()) GTEST_LOG_(WARNING) << "AVX2 not available: portable path only";
}

TEST(WaveField, ParallelBatchesAreBitIdenticalToSerial) {
  const WaveField f = irregular(128);
  std::vector<double> x(50000), y(50000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::fmod(i * 7.31, 900.0);
    y[i] = std::fmod(i * 3.17, 700.0);
  }
  std::vector<double> a(x.size()), b(x.size()), sx(x.size()), sy(x.size());
  BatchOptions serial;
  serial.parallel = false;
  ThreadPool pool(2);
  BatchOptions par;
  par.pool = &pool;
  f.sample_surface(x, y, 3.0, a, sx, sy, serial);
  f.sample_surface(x, y, 3.0, b, sx, sy, par);
  EXPECT_EQ(a, b);
}

TEST(WaveField, BatchedPressureMatchesScalar) {
  const WaveField f = irregular(16, 4, 30.0);
  std::vector<double> x{0, 10, 20, 30}, y{0, 5, -5, 0}, z{-1, -3, 2, -29}, p(4);
  double sa = 0.0;
  for (const auto& c : f.components()) sa += c.amplitude_m;
  f.sample_pressure(x, y, z, 11.0, p);  // the SIMD kernel when the CPU has AVX2
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(p[i], f.pressure({x[i], y[i], z[i]}, 11.0),
                2e-6 * kSeaWaterDensity * kGravity * sa);
  BatchOptions scalar;
  scalar.simd = false;  // the scalar reference: the same numbers as the scalar query
  f.sample_pressure(x, y, z, 11.0, p, scalar);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(p[i], f.pressure({x[i], y[i], z[i]}, 11.0));
}

TEST(WaveField, GerstnerHeightIsThatOfTheDisplacedSurface) {
  const WaveField f = irregular(24, 5, kDeepWater, 0.8);
  double amax = 0.0;
  for (const auto& c : f.components()) amax = std::max(amax, c.amplitude_m);
  for (double X : {0.0, 13.0, -40.0, 222.0}) {
    const double Y = 0.5 * X, t = 9.0;
    const Eigen::Vector3d p = f.surface_point(X, Y, t);
    // the horizontal displacement is real (not a no-op) ...
    EXPECT_GT((p.head<2>() - Eigen::Vector2d(X, Y)).norm(), 1e-3);
    // ... and the height at the displaced position is the displaced point's height
    EXPECT_NEAR(f.elevation(p.x(), p.y(), t), p.z(), 1e-9);
    const Eigen::Vector2d U = f.undisplaced(p.x(), p.y(), t);
    EXPECT_NEAR(U.x(), X, 1e-9);
    EXPECT_NEAR(U.y(), Y, 1e-9);
    // batched Gerstner heights and slopes agree with the scalar ones
    double e, sx, sy;
    f.sample_surface(std::span<const double>(&p.x(), 1), std::span<const double>(&p.y(), 1), t,
                     std::span<double>(&e, 1), std::span<double>(&sx, 1),
                     std::span<double>(&sy, 1));
    EXPECT_NEAR(e, p.z(), 1e-4 * amax);
    const Eigen::Vector2d s = f.slope(p.x(), p.y(), t);
    EXPECT_NEAR(sx, s.x(), 1e-4);
    EXPECT_NEAR(sy, s.y(), 1e-4);
    // slope against finite differences of the inverted height
    const double h = 1e-4;
    EXPECT_NEAR(s.x(),
                (f.elevation(p.x() + h, p.y(), t) - f.elevation(p.x() - h, p.y(), t)) / (2 * h),
                1e-5);
  }
  // Gerstner crests are sharper: the crest of a regular Gerstner wave is narrower than its trough
}

TEST(WaveField, RejectsFoldingGerstnerAndBadComponents) {
  WaveComponent c;
  c.amplitude_m = 2.0;
  c.omega_rad_s = kTwoPi / 4.0;  // k = 0.25, a k = 0.5
  WaveFieldOptions o;
  o.gerstner_steepness = 1.0;
  EXPECT_NO_THROW(WaveField({c}, o));
  c.amplitude_m = 5.0;  // a k = 1.26
  EXPECT_THROW(WaveField({c}, o), Error);
  c.amplitude_m = NAN;
  EXPECT_THROW(WaveField({c}, WaveFieldOptions{}), Error);
  c.amplitude_m = 1.0;
  c.omega_rad_s = -1.0;
  EXPECT_THROW(WaveField({c}, WaveFieldOptions{}), Error);
}

// the sea bed must stay wet in the troughs: depth 0.01 m under a 0.25 m amplitude (H 0.5 m) or
// 1e-300 m is no sea; a depth just over the amplitude is accepted (the limit is stated)
TEST(WaveField, RejectsDepthShallowerThanTheTrough) {
  for (double depth : {0.01, 1e-300, 0.25}) {
    try {
      regular(0.25, 5.0, 0.0, depth);
      ADD_FAILURE() << "depth " << depth << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("not deeper than the wave trough"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(regular(0.25, 5.0, 0.0, 0.26));
  EXPECT_NO_THROW(irregular(64, 2, 20.0));  // Hs 3 m in 20 m of water
  EXPECT_THROW(irregular(64, 2, 1.0), Error);
}

TEST(WaveField, SummaryOfRegularWave) {
  const WaveField f = regular(1.0, 8.0, 0.0);
  const SeaSummary s = f.summary();
  EXPECT_DOUBLE_EQ(s.m0_m2, 0.5);
  EXPECT_NEAR(s.hs_m, 4.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.tp_s, 8.0, 1e-12);
  EXPECT_NEAR(s.tz_s, 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.max_crest_m(), 1.0);
}

}  // namespace
}  // namespace seaway::ocean

namespace seaway::ocean {
namespace {

TEST(WaveField, RampStartsTheSeaSmoothly) {
  WaveComponent c;
  c.amplitude_m = 1.0;
  c.omega_rad_s = 1.0;
  c.direction_rad = 0.3;
  WaveFieldOptions o;
  o.ramp_s = 20.0;
  const WaveField f({c}, o), g({c}, WaveFieldOptions{});
  EXPECT_EQ(f.elevation(3, 4, 0.0), 0.0);
  EXPECT_NEAR(f.elevation(3, 4, 10.0), 0.5 * g.elevation(3, 4, 10.0), 1e-12);
  EXPECT_EQ(f.elevation(3, 4, 25.0), g.elevation(3, 4, 25.0));
  // pressure stays zero at the (ramped) surface and hydrostatic at the start
  EXPECT_NEAR(f.pressure({0, 0, f.elevation(0, 0, 7.0) - 1e-9}, 7.0), 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(f.pressure({0, 0, -2}, 0.0), kSeaWaterDensity * kGravity * 2);
  // batched queries agree with the scalar ones during the ramp
  std::vector<double> x{0, 5, 9}, y{1, 2, 3}, e(3), sx(3), sy(3);
  f.sample_surface(x, y, 5.0, e, sx, sy);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(e[i], f.elevation(x[i], y[i], 5.0), 1e-6);
    EXPECT_NEAR(sx[i], f.slope(x[i], y[i], 5.0).x(), 1e-6);
  }
  // acceleration is the time derivative of the velocity, ramp included
  const Eigen::Vector3d p(2, 1, -3);
  const double h = 1e-5;
  const Eigen::Vector3d fd = (f.velocity(p, 6 + h) - f.velocity(p, 6 - h)) / (2 * h);
  // (stretching moves with η; compare below the crest region where z' ≈ z − η changes little)
  EXPECT_NEAR((f.acceleration(p, 6) - fd).norm(), 0.0, 0.02 * fd.norm() + 1e-6);
  WaveFieldOptions bad;
  bad.ramp_s = -1;
  EXPECT_THROW(WaveField({c}, bad), Error);
}

}  // namespace
}  // namespace seaway::ocean
