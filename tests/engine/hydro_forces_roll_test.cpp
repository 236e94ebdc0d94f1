// ctest-labels: physics slow
// Viscous roll damping in the time domain (issue 15): strip theory's equivalent linear roll
// damping (Ikeda's components, hydro/roll_damping.h) is applied by the radiation element beside
// B(∞), as one value at the roll natural frequency (hydro::equivalent_viscous_damping), and the
// linear model uses the same value; so Wigley III's beam-sea roll in the towing tank (nonlinear
// Froude–Krylov panels + Cummins radiation + scattered diffraction + that damping) matches
// hydro::LinearModel near roll resonance, where the damping decides the amplitude, and is closer
// to it than to the linear model without the viscous part. (For this restrained model-scale hull
// the viscous part is a small share of the roll damping at resonance: measured, leaving it out
// raises the linear peak by about 5%; the physics matches the model with it within 1.3%.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "config/hull_json.h"
#include "engine/hydro_forces.h"
#include "hydro/linear_model.h"
#include "hydro/strip_theory.h"
#include "ocean/dispersion.h"
#include "sim/towing_tank.h"

namespace seaway::engine {
namespace {

std::shared_ptr<const hydro::Database> beam_sea_database(const buoyancy::Hull& hull, bool viscous) {
  hydro::StripTheoryOptions o;
  o.stations = 40;
  o.froude_numbers = {0.0};
  o.headings_rad = {M_PI / 2};
  o.viscous_roll_damping = viscous;
  for (int i = 0; i < 40; ++i) o.omegas_rad_s.push_back(0.8 * std::pow(30.0 / 0.8, i / 39.0));
  return std::make_shared<const hydro::Database>(hydro::strip_theory(hull, o));
}

double linear_roll(const buoyancy::Hull& hull, const hydro::Database& db, double w) {
  const sim::Restraint rs = sim::towing_restraint(hull, w, {}, 0.0, &db);
  hydro::LinearModelOptions ho;
  ho.panel.extra_stiffness = rs.stiffness;
  ho.panel.extra_damping = rs.damping;
  ho.interpolation.frequency_tail = true;
  ho.interpolation.hold_speed = true;
  return std::abs(hydro::LinearModel(hull, &db, 0.0, ho).response(w, M_PI / 2)(3));
}

TEST(HydroForcesRoll, BeamSeaRollNearResonanceCarriesTheViscousDamping) {
  buoyancy::Hull hull = config::load_hull("wigley3");
  hull.hydrodynamics.kind = buoyancy::HydrodynamicsSpec::Kind::kStripTheory;
  const auto db = beam_sea_database(hull, true), db_pot = beam_sea_database(hull, false);
  const Matrix6d bv = hydro::equivalent_viscous_damping(*db, 0.0, hull.mass_matrix());
  ASSERT_GT(bv(3, 3), 0.0);
  // the roll natural frequency the damping was taken at
  const double C44 = db->hydrostatic_stiffness(3, 3);
  double w4 = std::sqrt(C44 / (hull.mass_matrix()(3, 3) + db->speeds[0].added_mass.back()(3, 3)));
  for (int k = 0; k < 8; ++k)
    w4 = std::sqrt(
        C44 / (hull.mass_matrix()(3, 3) + hydro::radiation_at(*db, w4, 0.0, {}).added_mass(3, 3)));
  // the coupled sway–roll resonance of the restrained hull: the peak of the linear roll response
  double w_peak = w4, best = 0.0;
  for (int i = 0; i <= 300; ++i) {
    const double w = w4 * (0.4 + 2.6 * i / 300.0), x = linear_roll(hull, *db, w);
    if (x > best) best = x, w_peak = w;
  }
  std::printf("ω4 %.3f rad/s (undamped roll), peak of the linear roll response %.3f rad/s\n", w4,
              w_peak);
  VesselDesign design;  // the hull with its database, as a hull file reads into
  design.hull = hull;
  design.database = db;
  double worst = 0.0, peak_gap = 0.0, peak_pot_gap = 0.0;
  for (double f : {0.9, 1.0, 1.1}) {
    sim::TowingCase c;
    c.speed_m_s = 0.0;
    c.mu_rad = M_PI / 2;
    c.omega_rad_s = f * w_peak;
    c.steepness = 1.0 / 400.0;
    const sim::TowingResult r = sim::run_towing_case(design, c);
    ASSERT_TRUE(r.converged) << "ω/ω_peak " << f;
    const double lin = linear_roll(hull, *db, c.omega_rad_s);
    const double pot = linear_roll(hull, *db_pot, c.omega_rad_s);
    const double k = ocean::wavenumber(c.omega_rad_s);
    std::printf(
        "ω/ω_peak %.2f: roll/(kζ) physics %.4f, linear %.4f (%+.2f%%), potential only %.4f\n", f,
        r.amp[2] / k, lin / k, 100.0 * (r.amp[2] / lin - 1.0), pot / k);
    worst = std::max(worst, std::abs(r.amp[2] / lin - 1.0));
    if (f == 1.0) {
      peak_gap = std::abs(r.amp[2] / lin - 1.0);
      peak_pot_gap = std::abs(r.amp[2] / pot - 1.0);
    }
  }
  // 5%: at resonance the roll is set by the damping alone, and the physics' panel friction and
  // the nonlinear panel pressure (H/λ = 1/400) add to the equivalent linear value
  EXPECT_LT(worst, 0.05);
  // at the peak the physics carries the viscous damping: it is at least twice as close to the
  // model with it as to the model without it
  EXPECT_LT(peak_gap, 0.5 * peak_pot_gap);
}

}  // namespace
}  // namespace seaway::engine
