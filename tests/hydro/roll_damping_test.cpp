// ctest-labels: unit physics
// Ikeda's viscous roll damping components (hydro/roll_damping.h): the Lewis forms the eddy part
// rests on reproduce their section's H₀ and σ (closed form and a numerically integrated area);
// the eddy-making coefficient vanishes for a circle rolling about its centre (no separation:
// the flow is the same at every angle) and grows with the bilge's sharpness; the equivalent
// linear value scales with ω φ_a (a moment quadratic in the roll velocity); forward speed
// reduces it by Ikeda's factor (0.04K)²/(1 + (0.04K)²), K = ωL/U.
#include "hydro/roll_damping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// the Lewis contour's half-beam/draft and area coefficient, from the map itself: the port half
// from keel (ψ = 0) to waterline (ψ = π/2), area by the shoelace formula
void lewis_section(const LewisForm& f, double& H0, double& sigma) {
  const int n = 4000;
  double area = 0.0, yp = 0.0, zp = -(1.0 - f.a1 + f.a3);
  for (int i = 1; i <= n; ++i) {
    const double p = 0.5 * kPi * i / n;
    const double y = (1.0 + f.a1) * std::sin(p) - f.a3 * std::sin(3.0 * p);
    const double z = -((1.0 - f.a1) * std::cos(p) + f.a3 * std::cos(3.0 * p));
    area += yp * z - y * zp;  // closed by the axis and the waterline: both contribute 0
    yp = y;
    zp = z;
  }
  area = 0.5 * std::abs(area);  // half section, port side (shoelace: twice the area)
  const double half_beam = 1.0 + f.a1 + f.a3, draft = 1.0 - f.a1 + f.a3;
  H0 = half_beam / draft;
  sigma = area / (half_beam * draft);  // (2·area) / (2·half_beam·draft)
}

TEST(Lewis, SemicircleIsTheIdentityMap) {
  const LewisForm f = lewis_form(1.0, kPi / 4.0);
  EXPECT_TRUE(f.valid);
  EXPECT_NEAR(f.a1, 0.0, 1e-12);
  EXPECT_NEAR(f.a3, 0.0, 1e-12);
}

TEST(Lewis, FormsReproduceTheirSection) {
  int checked = 0;
  for (double H0 : {0.4, 0.8, 1.0, 1.3, 2.0, 3.0})
    for (double sigma : {0.6, 0.7, 0.8, 0.9, 0.95}) {
      const LewisForm f = lewis_form(H0, sigma);
      if (!f.valid) continue;
      double h = 0.0, s = 0.0;
      lewis_section(f, h, s);
      EXPECT_NEAR(h, H0, 1e-9 * H0) << "H0 " << H0 << " sigma " << sigma;
      EXPECT_NEAR(s, sigma, 1e-5) << "H0 " << H0 << " sigma " << sigma;
      ++checked;
    }
  EXPECT_GE(checked, 20);  // the usual ship range has Lewis forms
}

TEST(Lewis, OutsideTheRangeTheNearestSimpleFormIsUsed) {
  // H₀ = 1 and σ = 0.2 (a deep V) has no simple Lewis contour: a₃ > 1/3 folds the map; the
  // limit is σ = (3π/32)(2 − 1/H₀) ≈ 0.295 (Journée & Massie 2001 §3)
  const LewisForm f = lewis_form(1.0, 0.2);
  EXPECT_FALSE(f.valid);
  double h = 0.0, s = 0.0;
  lewis_section(f, h, s);
  EXPECT_NEAR(h, 1.0, 1e-9);
  EXPECT_GT(s, 0.2);
  EXPECT_NEAR(s, 3.0 * kPi / 32.0, 0.005);
}

TEST(EddyMaking, ACircleAboutItsCentreShedsAlmostNothing) {
  const double d = 5.0;
  const double circle = eddy_coefficient(1.0, kPi / 4.0, d, 0.0);
  const double full = eddy_coefficient(1.0, 0.95, d, 0.0);  // a full, sharp-bilged section
  EXPECT_GT(full, 0.0);
  EXPECT_LT(circle, 0.02 * full) << circle << " vs " << full;
  // sharper bilge, more eddies
  EXPECT_GT(full, eddy_coefficient(1.0, 0.85, d, 0.0));
  // never negative (f₂ < 0 on fine sections)
  for (double sigma : {0.5, 0.6, 0.667, 0.75})
    for (double og : {-2.0, 0.0, 2.0}) EXPECT_GE(eddy_coefficient(0.8, sigma, d, og), 0.0);
}

RollDampingInput box_ship() {
  RollDampingInput in;
  in.length_m = 100.0;
  in.beam_m = 16.0;
  in.draft_m = 6.0;
  in.block_coefficient = 0.7;
  in.midship_coefficient = 0.95;
  in.wetted_area_m2 = 2500.0;
  in.og_m = -1.0;
  for (int i = 0; i < 20; ++i) in.stations.push_back({5.0, 8.0, 6.0, 0.95 * 16.0 * 6.0});
  return in;
}

TEST(EddyMaking, EquivalentLinearValueScalesWithOmegaAndAmplitude) {
  const RollDampingInput in = box_ship();
  const double e = ikeda_roll_damping(in, 0.5, 0.0, 0.1).eddy;
  EXPECT_GT(e, 0.0);
  EXPECT_NEAR(ikeda_roll_damping(in, 1.0, 0.0, 0.1).eddy, 2.0 * e, 1e-9 * e);
  EXPECT_NEAR(ikeda_roll_damping(in, 0.5, 0.0, 0.2).eddy, 2.0 * e, 1e-9 * e);
  // the sum of the strips: (4/3π) ρ d⁴ ω φ_a C_R L
  const double cr = eddy_coefficient(8.0 / 6.0, 0.95, 6.0, -1.0);
  EXPECT_NEAR(e, 4.0 / (3.0 * kPi) * in.rho * std::pow(6.0, 4) * 0.5 * 0.1 * cr * 100.0, 1e-9 * e);
}

TEST(EddyMaking, ForwardSpeedReducesItByIkedasFactor) {
  const RollDampingInput in = box_ship();
  const double w = 0.5, e0 = ikeda_roll_damping(in, w, 0.0, 0.1).eddy;
  // 0.04 ωL/U = 1 at U = 0.04 ωL: half
  EXPECT_NEAR(ikeda_roll_damping(in, w, 0.04 * w * in.length_m, 0.1).eddy, 0.5 * e0, 1e-9 * e0);
  // K = 10 → (0.4)²/(1.16)
  const double U = w * in.length_m / 10.0;
  EXPECT_NEAR(ikeda_roll_damping(in, w, U, 0.1).eddy, e0 * 0.16 / 1.16, 1e-9 * e0);
}

}  // namespace
}  // namespace seaway::hydro
