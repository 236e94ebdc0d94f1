// ctest-labels: physics
// Cummins radiation for the Hulme (1982) hemisphere (assets/reference/hulme1982_hemisphere_*):
// Kramers–Kronig (Ogilvie 1964) recovers A(ω) from B(ω) through K(t); the state-space
// realisation reproduces K(t) and the direct convolution; a heave decay agrees between them.
#include "hydro/radiation_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/hydrodb/hulme.h"
#include "hydro/state_space.h"

namespace seaway::hydro {
namespace {

const std::string kRef = SEAWAY_REFERENCE_DIR;

Database hemisphere() {
  return config::hulme_hemisphere(kRef + "/hulme1982_hemisphere_heave_coefficients.csv",
                                  kRef + "/hulme1982_hemisphere_surge_coefficients.csv");
}

TEST(RadiationKernel, KramersKronigRecoversHulmeAddedMass) {
  const Database db = hemisphere();
  const RadiationKernel rk = radiation_kernel(db, 0.0);
  ASSERT_GT(rk.K.size(), 100u);
  for (int mode : {0, 2}) {
    double worst = 0;
    for (std::size_t k = 0; k < db.omegas_rad_s.size(); ++k) {
      const double w = db.omegas_rad_s[k];
      const double a_db = db.speeds[0].added_mass[k](mode, mode);
      const double a_kk = added_mass_from_kernel(rk, w)(mode, mode);
      worst = std::max(worst, std::abs(a_kk - a_db) / a_db);
    }
    EXPECT_LT(worst, 0.02) << "mode " << mode + 1;
  }
}

TEST(RadiationKernel, KernelRecoversDampingAndKnownValue) {
  // K(0) = (2/π) ∫ (B − B∞) dω; and the cosine transform of K gives back B
  const Database db = hemisphere();
  const RadiationKernel rk = radiation_kernel(db, 0.0);
  for (std::size_t k = 5; k < db.omegas_rad_s.size(); k += 10) {
    const double w = db.omegas_rad_s[k];
    const double b = db.speeds[0].damping[k](2, 2);
    EXPECT_NEAR(damping_from_kernel(rk, w)(2, 2), b, 0.02 * db.speeds[0].damping[20](2, 2));
  }
}

TEST(StateSpace, ImpulseResponseMatchesKernel) {
  const Database db = hemisphere();
  const RadiationKernel rk = radiation_kernel(db, 0.0);
  const StateSpaceRadiation ss = fit_state_space(rk, {}, &db, 0.0);
  ASSERT_EQ(ss.couplings.size(), 3u);  // surge, sway, heave (about the centre)
  for (const auto& c : ss.couplings) {
    double e2 = 0, n2 = 0;
    for (std::size_t k = 0; k < rk.K.size(); ++k) {
      const double t = k * rk.dt_s;
      e2 += std::pow(ss.kernel(c.i, c.j, t) - rk.K[k](c.i, c.j), 2);
      n2 += std::pow(rk.K[k](c.i, c.j), 2);
    }
    EXPECT_LE(std::sqrt(e2 / n2), 0.02) << "K" << c.i + 1 << c.j + 1;
    EXPECT_GT(c.r2, 0.999);
    EXPECT_LE(c.order(), 20);
    EXPECT_LT(c.max_damping_error, 0.05);
    EXPECT_LT(c.max_added_mass_error, 0.05);
  }
}

TEST(StateSpace, MemoryMatchesConvolutionForAnyVelocity) {
  const Database db = hemisphere();
  const RadiationKernel rk = radiation_kernel(db, 0.0);
  const StateSpaceRadiation ss = fit_state_space(rk);
  const double h = 0.01;
  RadiationMemory mem(ss, h);
  RadiationConvolution conv(rk, h);
  double e2 = 0, n2 = 0;
  for (int n = 0; n < 4000; ++n) {
    const double t = n * h;
    Eigen::Matrix<double, 6, 1> nu = Eigen::Matrix<double, 6, 1>::Zero();
    nu[2] = std::sin(1.3 * t) * std::exp(-0.05 * t) + 0.3 * std::sin(2.9 * t);
    nu[0] = 0.5 * std::cos(0.8 * t);
    const auto a = mem.step(nu), b = conv.step(nu);
    e2 += (a - b).squaredNorm();
    n2 += b.squaredNorm();
  }
  EXPECT_LT(std::sqrt(e2 / n2), 0.02);
}

// 1-DOF Cummins heave decay: (m + A∞) ẍ + ∫K ẋ + C x = 0, x(0) = x0, same integrator
std::vector<double> heave_decay(bool state_space) {
  const Database db = hemisphere();
  const RadiationKernel rk = radiation_kernel(db, 0.0);
  const StateSpaceRadiation ss = fit_state_space(rk);
  const double a = 5.0, rho = 1025, g = 9.81, h = 0.01;
  const double m = rho * 2.0 / 3.0 * M_PI * a * a * a, C = rho * g * M_PI * a * a;
  const double mA = m + rk.added_mass_inf(2, 2);
  RadiationMemory mem(ss, h);
  RadiationConvolution conv(rk, h);
  double x = 1.0, v = 0.0;
  std::vector<double> xs;
  for (int n = 0; n < 3000; ++n) {
    Eigen::Matrix<double, 6, 1> nu = Eigen::Matrix<double, 6, 1>::Zero();
    nu[2] = v;
    const double f = state_space ? mem.step(nu)[2] : conv.step(nu)[2];
    v += h * (-C * x + f) / mA;
    x += h * v;
    xs.push_back(x);
  }
  return xs;
}

TEST(StateSpace, HeaveDecayAgreesWithConvolution) {
  const auto a = heave_decay(true), b = heave_decay(false);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 0.01);  // of the initial displacement 1 m
  // it decays (radiation damping) and oscillates near the heave natural period
  double late = 0;
  for (std::size_t i = 2000; i < a.size(); ++i) late = std::max(late, std::abs(a[i]));
  EXPECT_LT(late, 0.2);
}

TEST(StateSpace, HeaveDecayPeriodAndDampingMatchFrequencyDomain) {
  // frequency domain: natural frequency from C = ω²(m + A(ω)), damping ratio
  // ζ = B(ω_n)/(2 ω_n (m + A(ω_n))) — from the database (Hulme), not from the fit
  const Database db = hemisphere();
  const double a = 5.0, rho = 1025, g = 9.81;
  const double m = rho * 2.0 / 3.0 * M_PI * a * a * a, C = rho * g * M_PI * a * a;
  double wn = 1.0;
  for (int it = 0; it < 50; ++it)
    wn = std::sqrt(C / (m + radiation_at(db, wn, 0.0).added_mass(2, 2)));
  const Radiation r = radiation_at(db, wn, 0.0);
  const double zeta = r.damping(2, 2) / (2 * wn * (m + r.added_mass(2, 2)));
  // time domain: period between down-crossings and the log decrement between the first troughs
  const auto x = heave_decay(true);
  const double h = 0.01;
  std::vector<double> cross, troughs;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] > 0 && x[i] <= 0) cross.push_back((i - 1 + x[i - 1] / (x[i - 1] - x[i])) * h);
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] < x[i - 1] && x[i] <= x[i + 1] && x[i] < 0) troughs.push_back(-x[i]);
  ASSERT_GE(cross.size(), 3u);
  ASSERT_GE(troughs.size(), 2u);
  const double T = cross[2] - cross[1];
  EXPECT_NEAR(T, 2 * M_PI / wn, 0.05 * 2 * M_PI / wn);
  const double delta = std::log(troughs[0] / troughs[1]);
  const double zeta_td = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  EXPECT_NEAR(zeta_td, zeta, 0.3 * zeta);
}

}  // namespace
}  // namespace seaway::hydro
