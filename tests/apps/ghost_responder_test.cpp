// ctest-labels: unit physics
// The RAO ghost of a hull with a hydrodynamic database (apps/vessel_art.h RaoShip, kLinear):
// each wave component's response comes from hydro::LinearResponder and is cached while speed
// and heading stay put. Checked: the ghost's motion is the superposition Σ Re{X_i a_i e^{−iψ_i}}
// of its responder's responses at the speed and heading asked for; after a turn or a speed change
// it is exactly what a fresh ghost gives there (the cache follows); within the cache's tolerance
// (0.05°, 0.01 m/s) it keeps the cached responses. Wigley III on strip theory (its database with
// the vessel design, as the CLI reads it) in a short-crested sea.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/vessel_art.h"
#include "buoyancy/encounter.h"
#include "config/hull_json.h"
#include "ocean/sea_state.h"

namespace seaway::apps {
namespace {

ocean::WaveField sea() {
  ocean::SeaStateSpec s;
  s.type = ocean::SeaType::kJonswap;
  s.hs_m = 0.1;
  s.tp_s = 1.4;
  s.spreading_s = 10;
  s.components = 24;
  s.seed = 3;
  return ocean::build_wave_field(s);
}

TEST(GhostResponder, MotionIsTheSuperpositionAndTheCacheFollowsTurnsAndSpeed) {
  const engine::VesselDesign vessel = config::load_vessel("wigley3");  // with its database
  const buoyancy::Hull& hull = vessel.hull;
  const ocean::WaveField field = sea();
  RaoShip ghost(hull, vessel.database, 1000.0, 9.81, RaoModel::kLinear, false);
  ghost.bind(field);
  const Eigen::Vector2d xy(3.0, -2.0);
  const double t = 7.3;

  // the superposition of the ghost's own responder's responses
  const hydro::LinearResponder* responder = ghost.responder();
  ASSERT_NE(responder, nullptr);  // wigley3 has a database: the ghost uses the responder
  const hydro::LinearResponder& r = *responder;
  auto expected = [&](double heading, double U) {
    buoyancy::RaoMotion m;
    for (const auto& c : field.components()) {
      const Vector6c X = r.response(U, buoyancy::encounter_angle(heading, c.direction_rad),
                                    c.omega_rad_s, std::hypot(c.kx(), c.ky()));
      const std::complex<double> e = buoyancy::wave_factor(c, xy.x(), xy.y(), t);
      for (int d : {2, 3, 4}) m.x[d] += (X[d] * e).real();
    }
    return m;
  };
  auto near = [](const buoyancy::RaoMotion& a, const buoyancy::RaoMotion& b, double tol) {
    for (int d : {2, 3, 4})
      if (std::abs(a.x[d] - b.x[d]) > tol * (std::abs(b.x[d]) + 1e-6)) return false;
    return true;
  };

  const buoyancy::RaoMotion m1 = ghost.motion(xy, 0.5, 0.6, t);
  EXPECT_TRUE(near(m1, expected(0.5, 0.6), 1e-9));
  EXPECT_GT(std::abs(m1.roll()), 1e-5);  // it rolls: the sea is short-crested
  // a turn of 10° and a speed change: recomputed, as a fresh ghost there
  const buoyancy::RaoMotion m2 = ghost.motion(xy, 0.5 + 0.1745, 0.9, t);
  EXPECT_TRUE(near(m2, expected(0.5 + 0.1745, 0.9), 1e-9));
  EXPECT_FALSE(near(m2, m1, 1e-3));
  // within the tolerance (0.01°, 0.005 m/s): the cached responses, to the same digits
  const buoyancy::RaoMotion m3 = ghost.motion(xy, 0.5 + 0.1745 + 1.7e-4, 0.905, t);
  EXPECT_EQ(m3.roll(), m2.roll());
  EXPECT_EQ(m3.heave(), m2.heave());
  // a new field: rebinding clears the cache
  ocean::SeaStateSpec s;
  s.type = ocean::SeaType::kRegular;
  s.height_m = 0.05;
  s.period_s = 1.2;
  s.direction_deg = 45;
  const ocean::WaveField regular = ocean::build_wave_field(s);
  ghost.bind(regular);
  EXPECT_NO_THROW(ghost.motion(xy, 0.5, 0.6, t));
  EXPECT_NE(ghost.motion(xy, 0.5, 0.6, t).heave(), m1.heave());
}

}  // namespace
}  // namespace seaway::apps
