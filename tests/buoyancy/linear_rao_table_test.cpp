// ctest-labels: unit physics
// The linear-model RAO table (buoyancy/rao_vessel.h linear_model_table) and the RAO vessel
// driven by it, against closed-form results for the bundled box barge (30 × 10 m, T = 2 m,
// KG 2.5 m): the quasi-static long-wave limits (heave follows the surface, roll and pitch
// follow the wave slope, with the right signs — roll starboard down where the surface falls to
// starboard), and the roll natural frequency ω44 = √(ρ g ∇ GM_T / (I44 + A44)) with
// GM_T = KB + B²/(12 T) − KG (shared/reference/README.md, "Hydrostatics of a box").
#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/hull.h"
#include "buoyancy/panel_linear_model.h"
#include "buoyancy/rao_vessel.h"
#include "config/hull_json.h"
#include "ocean/wave_field.h"

namespace seaway::buoyancy {
namespace {

constexpr double kG = 9.81;

const Hull& barge() {
  static const Hull h = config::load_hull("box_barge");
  return h;
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

ocean::WaveField regular(double a, double lambda_m, double dir_deg) {
  ocean::WaveComponent c;
  c.amplitude_m = a;
  c.k_rad_m = 2 * M_PI / lambda_m;
  c.omega_rad_s = std::sqrt(kG * c.k_rad_m);
  c.direction_rad = dir_deg * M_PI / 180;
  return ocean::WaveField({c}, {});
}

// The table keys its grid to 1e-9 (values read from text), so a grid point sits up to 5e-10
// from the requested ω: agreement to ~1e-7 relative, not bitwise.
TEST(LinearRaoTable, GridValuesAreTheModelsResponses) {
  const std::vector<double> mus = linspace(0, M_PI, 5), ws = linspace(0.3, 1.5, 7);
  const RaoTable t = linear_model_table(barge(), {0.0}, mus, ws);
  const PanelLinearModel m(barge(), 0.0);
  ASSERT_TRUE(t.has(Dof::kHeave) && t.has(Dof::kRoll) && t.has(Dof::kPitch));
  EXPECT_FALSE(t.has(Dof::kSurge) || t.has(Dof::kSway) || t.has(Dof::kYaw));
  for (double mu : mus)
    for (double w : ws) {
      const Vector6c x = m.response(w, mu);
      for (Dof d : {Dof::kHeave, Dof::kRoll, Dof::kPitch})
        EXPECT_LE(std::abs(t.at(d, 0.0, mu, w) - x(static_cast<int>(d))),
                  1e-7 * std::abs(x(static_cast<int>(d))) + 1e-9)
            << dof_name(d) << " μ=" << mu << " ω=" << w;
    }
}

TEST(LinearRaoTable, LongWavesFollowTheSurfaceAndItsSlope) {
  // λ = 3000 m ≫ L, B: the barge is a raft on the surface
  const double lambda = 3000, k = 2 * M_PI / lambda, w = std::sqrt(kG * k);
  const RaoTable t = linear_model_table(barge(), {0.0}, linspace(0, M_PI, 7), {0.5 * w, w, 2 * w});
  EXPECT_NEAR(std::abs(t.at(Dof::kHeave, 0, M_PI, w)), 1.0, 0.01);
  EXPECT_NEAR(std::abs(t.at(Dof::kHeave, 0, M_PI / 2, w)), 1.0, 0.01);
  EXPECT_NEAR(std::abs(t.at(Dof::kRoll, 0, M_PI / 2, w)) / k, 1.0, 0.03);  // beam: slope
  EXPECT_NEAR(std::abs(t.at(Dof::kPitch, 0, M_PI, w)) / k, 1.0, 0.03);     // head: slope
  EXPECT_LT(std::abs(t.at(Dof::kRoll, 0, M_PI, w)) / k, 1e-3);             // no roll head-on
}

TEST(LinearRaoTable, GhostRollsWithTheSlopeStarboardDownWhereTheSurfaceFalls) {
  // barge heading north (compass 0°): starboard is east. Waves travelling east (dir 90°) are
  // beam seas from port. Quasi-static roll φ (starboard down > 0) = −∂η/∂x_east.
  const double lambda = 3000, k = 2 * M_PI / lambda;
  const ocean::WaveField f = regular(2.0, lambda, 90.0);
  const double w = f.components()[0].omega_rad_s;
  const RaoTable t =
      linear_model_table(barge(), {0.0}, linspace(0, M_PI, 13), linspace(0.5 * w, 2 * w, 4));
  const RaoVessel ghost(t, f);
  const double amp_slope = 2.0 * k;
  for (double time : {0.0, 300.0, 650.0, 1000.0}) {
    const RaoMotion m = ghost.motion(100.0, -50.0, 0.0, 0.0, time);
    const Eigen::Vector2d s = f.slope(100.0, -50.0, time);
    EXPECT_NEAR(m.roll(), -s.x(), 0.03 * amp_slope) << "t=" << time;
    EXPECT_NEAR(m.heave(), f.elevation(100.0, -50.0, time), 0.01 * 2.0) << "t=" << time;
    EXPECT_NEAR(m.pitch(), 0.0, 1e-3 * amp_slope) << "t=" << time;
  }
}

TEST(LinearRaoTable, BeamSeaRollPeaksAtTheHydrostaticNaturalFrequency) {
  const Hull& h = barge();
  const PanelLinearModel m(h, 0.0);
  // the box: L 30, B 10, T 2, KG 2.5 (assets/hulls/box_barge.json)
  const double L = 30, B = 10, T = 2, KG = 2.5;
  const double gm = T / 2 + B * B / (12 * T) - KG;
  const double rho = m.mass()(0, 0) / (L * B * T);
  const double c44 = rho * kG * L * B * T * gm;
  const double i44 = m.mass()(3, 3) + m.added_mass()(3, 3);
  EXPECT_NEAR(m.stiffness()(3, 3) / c44, 1.0, 0.01);
  const double wn = std::sqrt(c44 / i44);
  const std::vector<double> ws = linspace(0.6 * wn, 1.4 * wn, 321);
  const RaoTable t = linear_model_table(h, {0.0}, {0.0, M_PI / 2, M_PI}, ws);
  double best_w = 0, best = 0;
  for (double w : ws) {
    const double r = std::abs(t.at(Dof::kRoll, 0.0, M_PI / 2, w));
    if (r > best) {
      best = r;
      best_w = w;
    }
  }
  // the damped peak of |X44| lies within ζ² of ω_n for the barge's light roll damping
  EXPECT_NEAR(best_w / wn, 1.0, 0.03);
}

}  // namespace
}  // namespace seaway::buoyancy
