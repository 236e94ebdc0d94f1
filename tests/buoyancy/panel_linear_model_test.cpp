// ctest-labels: unit physics
// The linear frequency-domain model against closed-form results for a box barge: the heave
// Froude–Krylov force in head seas F3 = ρ g ζ B L e^{−kT} sin(kL/2)/(kL/2), the quasi-static
// long-wave limit (heave → 1, pitch → wave slope), the heave resonance at
// ω_n = √(C33/(m + A33)), and the linearised damping B33 = C_L L B + B1_33 at rest.
#include "buoyancy/panel_linear_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/hull.h"
#include "config/hull_json.h"

namespace seaway::buoyancy {
namespace {

constexpr double kL = 30, kB = 10, kT = 2, kRho = 1025, kG = 9.81;

Hull box(const std::string& extra = "") {
  const std::string j =
      R"({"name": "box", "geometry": {"generator": "box", "length_m": 30, "beam_m": 10,
      "depth_m": 4, "nx": 60, "ny": 20, "nz": 8}, "water_density_kg_m3": 1025, "float_at_draft_m": 2,
      "kg_m": 2.5, "gyradii_m": [3.5, 7.5, 7.5])" +
      extra + "}";
  return config::read_hull(nlohmann::json::parse(j), "box.json", ".");
}

TEST(PanelLinearModel, HeaveFroudeKrylovOfABoxInHeadSeas) {
  const Hull h =
      box(R"(, "panel_drag": {"cd_pressure": 0, "cd_suction": 0, "skin_friction": false})");
  const PanelLinearModel m(h, 0.0);
  for (double lambda : {20.0, 45.0, 90.0, 300.0}) {
    const double k = 2 * M_PI / lambda, w = std::sqrt(kG * k);
    const double x = k * kL / 2;
    const double f3 = kRho * kG * kB * kL * std::exp(-k * kT) * std::sin(x) / x;
    const auto F = m.excitation(w, M_PI);
    EXPECT_NEAR(F(2).real(), f3, 0.02 * std::abs(f3) + 1e-6 * kRho * kG * kB * kL)
        << "λ=" << lambda;
    EXPECT_NEAR(F(2).imag(), 0.0, 0.01 * kRho * kG * kB * kL) << "λ=" << lambda;
  }
}

TEST(PanelLinearModel, LongWavesAreQuasiStatic) {
  const Hull h =
      box(R"(, "panel_drag": {"cd_pressure": 0, "cd_suction": 0, "skin_friction": false})");
  const PanelLinearModel m(h, 0.0);
  const double lambda = 3000.0, k = 2 * M_PI / lambda, w = std::sqrt(kG * k);
  const Vector6c x = m.response(w, M_PI);
  EXPECT_NEAR(std::abs(x(2)), 1.0, 0.01);
  EXPECT_NEAR(std::arg(x(2)), 0.0, 0.01);
  // pitch (bow down positive) follows the slope: −∂η/∂x = −a k sin ψ for head seas → lag 90°
  EXPECT_NEAR(std::abs(x(4)) / k, 1.0, 0.02);
  EXPECT_NEAR(std::arg(x(4)), -M_PI / 2, 0.02);
  EXPECT_NEAR(std::abs(x(3)), 0.0, 1e-6);  // no roll in head seas
  // the stiffness is the hydrostatic one: C33 = ρ g L B
  EXPECT_NEAR(m.stiffness()(2, 2), kRho * kG * kL * kB, 1e-6 * kRho * kG * kL * kB);
}

TEST(PanelLinearModel, HeaveResonanceAtTheNaturalFrequency) {
  const double mass = kRho * kL * kB * kT, a33 = 0.8 * mass;
  const Hull h =
      box(R"(, "added_mass": [0, 0, )" + std::to_string(a33) +
          R"(, 0, 0, 0], "panel_drag": {"cd_pressure": 0, "cd_suction": 0, "skin_friction": false},
                     "damping": {"linear": [0, 0, 2e4, 0, 0, 0]})");
  const PanelLinearModel m(h, 0.0);
  const double wn = std::sqrt(kRho * kG * kL * kB / (mass + a33));
  // beam seas: heave excitation without the length sinc, so the peak is the oscillator's
  double best_w = 0, best = 0;
  for (double w = 0.6 * wn; w < 1.4 * wn; w += 0.0005 * wn) {
    const double r = std::abs(m.response(w, M_PI / 2)(2));
    if (r > best) {
      best = r;
      best_w = w;
    }
  }
  EXPECT_NEAR(best_w / wn, 1.0, 0.01);
  EXPECT_GT(best, 3.0);  // lightly damped: a real resonance
}

TEST(PanelLinearModel, DampingLinearisedAtRest) {
  const double cl = 500.0, b1 = 3e4;
  const Hull h =
      box(R"(, "panel_drag": {"linear_pressure_pa_s_m": 500, "cd_pressure": 1.0, "cd_suction": 0.5},
                     "damping": {"linear": [0, 0, 30000, 0, 0, 0]})");
  const PanelLinearModel m(h, 0.0);
  // quadratic drag and friction have zero slope at rest: only the linear terms remain
  EXPECT_NEAR(m.damping()(2, 2), cl * kL * kB + b1, 1e-3 * (cl * kL * kB + b1));
  // surge: the linear drag on the two end faces (area B T each)
  EXPECT_NEAR(m.damping()(0, 0), cl * 2 * kB * kT, 0.01 * cl * 2 * kB * kT);
  // forward speed adds damping (quadratic drag and friction linearised about U)
  const PanelLinearModel moving(h, 5.0);
  EXPECT_GT(moving.damping()(0, 0), 1.5 * m.damping()(0, 0));
}

}  // namespace
}  // namespace seaway::buoyancy

namespace seaway::buoyancy {
namespace {

TEST(PanelLinearModel, StiffnessAtRestIsTheHydrostaticOne) {
  // C = −∂τ/∂q of the panel forces equals the analytic hydrostatic stiffness (WAMIT eq. 3.3)
  for (const char* name : {"box_barge", "wigley3"}) {
    const Hull h = config::load_hull(name);
    const PanelLinearModel m(h, 0.0);
    const Matrix6d& C = m.stiffness();
    const Matrix6d& H = m.equilibrium().stiffness;
    for (int i : {2, 3, 4})
      EXPECT_NEAR(C(i, i), H(i, i), 0.005 * std::abs(H(i, i))) << name << " C" << i + 1 << i + 1;
    EXPECT_NEAR(C(2, 4), H(2, 4), 0.005 * std::abs(H(2, 2)) * h.extent_m().x()) << name;
  }
}

}  // namespace
}  // namespace seaway::buoyancy
