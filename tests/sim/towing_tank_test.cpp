// ctest-labels: physics slow
// Consistency of the time-domain physics with the linear frequency-domain model (issue 6):
// at steepness H/λ = 1/100 the towing tank's heave and pitch of Wigley III in head seas agree
// with the linear model within 3% (0.02 absolute where the RAO is below 0.1) at Fn 0 and 0.2,
// λ/L from 0.5 to 3; and the box barge's roll in beam seas away from roll resonance (at
// resonance the quadratic bilge drag, which the linear model drops, limits the roll — see
// docs/physics.md). Both sides use the same hull, coefficients and panel forces. This is the
// consistency of the constant-coefficient model (a hull without a hydrodynamic database): the
// bundled wigley3 now carries strip theory (tests/engine/hydro_forces_speed_test.cpp checks that
// model), so the test gives it back the constant estimates its file carried before (A33 = m,
// A55 = I55, A44 = 0.2 I44; B33, B55 for a damping ratio of 0.2, B44 for 0.05).
#include "sim/towing_tank.h"

#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/panel_linear_model.h"
#include "config/hull_json.h"

namespace seaway::sim {
namespace {

struct Pair {
  TowingResult physics;
  Vector6c linear;
  double k;
};

buoyancy::Hull wigley3_with_constant_estimates() {
  buoyancy::Hull h = config::load_hull("wigley3");
  h.hydrodynamics = {};
  Eigen::Matrix<double, 6, 1> a, b;
  a << 3.894, 62.308, 77.885, 0.1717, 43.81, 35.048;
  b << 0, 0, 390.5, 0.685, 201.1, 0;
  h.added_mass = a.asDiagonal();
  h.linear_damping = b.asDiagonal();
  return h;
}

Pair run(const buoyancy::Hull& h, double fn, double mu, double lambda_over_l) {
  const double L = h.extent_m().x(), U = fn * std::sqrt(9.81 * L);
  const double k = 2 * M_PI / (lambda_over_l * L), w = std::sqrt(9.81 * k);
  TowingCase c;
  c.speed_m_s = U;
  c.mu_rad = mu;
  c.omega_rad_s = w;
  c.steepness = 0.01;
  Pair p;
  p.physics = run_towing_case(h, c);
  const Restraint rs = towing_restraint(h, p.physics.omega_e_rad_s);
  buoyancy::PanelLinearModelOptions lo;
  lo.extra_stiffness = rs.stiffness;
  lo.extra_damping = rs.damping;
  p.linear = buoyancy::PanelLinearModel(h, U, lo).response(w, mu);
  p.k = k;
  return p;
}

void expect_close(double phys, double lin, const char* what, double fn, double lol) {
  const double tol = lin < 0.1 ? 0.02 : 0.03 * lin;
  EXPECT_NEAR(phys, lin, tol) << what << " Fn " << fn << " λ/L " << lol;
}

TEST(TowingTank, WigleyIIIHeadSeasMatchesTheLinearModel) {
  const buoyancy::Hull h = wigley3_with_constant_estimates();
  for (double fn : {0.0, 0.2}) {
    for (double lol : {0.5, 0.8, 1.1, 1.5, 2.0, 3.0}) {
      const Pair p = run(h, fn, M_PI, lol);
      ASSERT_TRUE(p.physics.converged) << "Fn " << fn << " λ/L " << lol;
      expect_close(p.physics.amp[0], std::abs(p.linear(2)), "heave", fn, lol);
      // pitch per unit wave slope
      expect_close(p.physics.amp[1] / p.k, std::abs(p.linear(4)) / p.k, "pitch/k", fn, lol);
      if (std::abs(p.linear(2)) > 0.1) {
        EXPECT_NEAR(std::remainder(p.physics.phase_rad[0] - std::arg(p.linear(2)), 2 * M_PI), 0.0,
                    0.05)
            << "heave phase Fn " << fn << " λ/L " << lol;
      }
    }
  }
}

TEST(TowingTank, BoxBargeRollInBeamSeas) {
  const buoyancy::Hull h = config::load_hull("box_barge");
  for (double lol : {2.0, 4.0}) {
    const Pair p = run(h, 0.0, M_PI / 2, lol);
    ASSERT_TRUE(p.physics.converged);
    expect_close(p.physics.amp[2] / p.k, std::abs(p.linear(3)) / p.k, "roll/k", 0.0, lol);
    expect_close(p.physics.amp[0], std::abs(p.linear(2)), "heave", 0.0, lol);
  }
}

TEST(TowingTank, SteepWavesShowTheNonlinearity) {
  // at H/λ = 1/20 near the heave/pitch peak the response departs from the linear model and the
  // second harmonic grows: the measurement is able to see the nonlinearity
  const buoyancy::Hull h = wigley3_with_constant_estimates();
  const double L = h.extent_m().x(), k = 2 * M_PI / (1.2 * L), w = std::sqrt(9.81 * k);
  TowingCase c;
  c.speed_m_s = 0.2 * std::sqrt(9.81 * L);
  c.omega_rad_s = w;
  c.steepness = 0.01;
  const TowingResult small = run_towing_case(h, c);
  c.steepness = 0.05;
  const TowingResult steep = run_towing_case(h, c);
  EXPECT_GT(steep.second_harmonic, 2.0 * small.second_harmonic);
  EXPECT_GT(std::abs(steep.amp[0] - small.amp[0]), 0.01 * small.amp[0]);
}

}  // namespace
}  // namespace seaway::sim
