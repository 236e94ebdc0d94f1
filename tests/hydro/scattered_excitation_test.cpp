// ctest-labels: unit
// The scattered excitation of a wave field at the vessel's position and heading: a regular
// wave's wrench follows F(t) = Re{X̂_sc a e^{iω t}} with the elevation a cos ωt at G
// (hydro/database.h convention), mirror symmetry flips sway/roll/yaw, and a yawed vessel sees
// the heading its axes say.
#include "hydro/scattered_excitation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "config/hydrodb/hulme.h"
#include "core/error.h"

namespace seaway::hydro {
namespace {

Database hemisphere() {
  const std::string r = SEAWAY_REFERENCE_DIR;
  return config::hulme_hemisphere(r + "/hulme1982_hemisphere_heave_coefficients.csv",
                                  r + "/hulme1982_hemisphere_surge_coefficients.csv");
}

ocean::WaveField wave(double omega, double dir_rad, double amp) {
  ocean::WaveComponent c;
  c.amplitude_m = amp;
  c.omega_rad_s = omega;
  c.direction_rad = dir_rad;
  return ocean::WaveField({c}, {});
}

TEST(ScatteredExcitation, RegularWaveFollowsTheComplexAmplitude) {
  const Database db = hemisphere();
  const double w = 1.2, a = 0.5;
  // ship at the origin heading east (body x = world east); waves travelling west: head seas
  const ocean::WaveField f = wave(w, 1.5 * M_PI, a);
  const ScatteredExcitation sc(db, f, 0.0);
  const Vector6c X = excitation_at(db, Excitation::kScattered, w, M_PI, 0.0);
  const Eigen::Vector3d p(0, 0, 0);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (double t : {0.0, 0.37, 1.1, 2.9}) {
    // elevation at G: a cos(−ωt) = Re{a e^{iωt}}; F = Re{X a e^{iωt}}
    const auto F = sc.wrench(p, R, t);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(F[i], a * (X[i] * std::polar(1.0, w * t)).real(), 1e-9 * a * X.norm());
    EXPECT_NEAR(f.elevation(0, 0, t), a * std::cos(w * t), 1e-12);
  }
}

TEST(ScatteredExcitation, HeadingFromBodyAxesAndMirror) {
  const Database db = hemisphere();
  const double w = 1.0;
  // waves travelling north; ship heading east: waves travel to port, β = π/2
  const ocean::WaveField f = wave(w, 0.0, 1.0);
  const ScatteredExcitation sc(db, f, 0.0);
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const auto port = sc.wrench(p, Eigen::Matrix3d::Identity(), 0.0);
  const Vector6c X = excitation_at(db, Excitation::kScattered, w, M_PI / 2, 0.0);
  EXPECT_NEAR(port[1], X[1].real(), 1e-9 * X.norm());
  // ship heading west (yawed 180°): the same waves travel to starboard, β = 3π/2 — sway in
  // body axes flips sign (mirror of the [0, π] data)
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto stbd = sc.wrench(p, R, 0.0);
  EXPECT_NEAR(stbd[1], -port[1], 1e-9 * std::abs(port[1]) + 1e-9);
  EXPECT_NEAR(stbd[2], port[2], 1e-9 * std::abs(port[2]) + 1e-9);
}

TEST(ScatteredExcitation, RefusesFrequenciesOutsideTheData) {
  const Database db = hemisphere();
  EXPECT_THROW(ScatteredExcitation(db, wave(10.0, 0.0, 1.0), 0.0), Error);
  InterpolationOptions o;
  o.frequency_tail = true;
  EXPECT_NO_THROW(ScatteredExcitation(db, wave(10.0, 0.0, 1.0), 0.0, o));
}

}  // namespace
}  // namespace seaway::hydro
