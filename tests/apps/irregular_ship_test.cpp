// ctest-labels: physics slow
// `seaway irregular` on ship120 at Fn 0.2 (6.86 m/s) in a long-crested JONSWAP sea (Hs 2 m,
// Tp 9 s, γ 3.3; 64 components), head seas (180°) and bow-quartering seas (135°): three
// independent 20-minute realisations each. Heave and pitch σ of the towing-tank physics must
// agree with the linear response spectrum (ship120's strip-theory database, the same linear
// model `seaway rao` uses) within the 95 % band of the Gaussian theory for that record
// length, and so must the vertical motion at the bridge and the relative motion at the bow.
// Roll in bow-quartering seas is printed, not judged: its viscous damping is nonlinear in the
// physics and linearised in the linear model (docs/physics.md §9, "Limits").
// The physics runs at `seaway irregular`'s default step, 0.02 s, as a user's run does (the
// command's check, 20 steps or more in the sea's shortest encounter period, passes at both
// headings). Against the towing tank's default 0.005 s, at four times the cost, heave σ moves
// from +0.23 to +0.47 % of the linear model in head seas and from +0.34 to +0.45 % at 135°,
// pitch from +0.09 to +0.11 % and from −0.49 to −0.48 %: a small part of the ±7 % band.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>

#include "apps/irregular_study.h"
#include "config/hull_json.h"

namespace seaway::apps {
namespace {

IrregularStudy ship120_in(double heading_deg) {
  IrregularRequest req;
  req.vessel = config::load_vessel("ship120");
  const double L = req.vessel.hull.extent_m().x();
  req.fn = 0.2;
  req.base.speed_m_s = 0.2 * std::sqrt(9.81 * L);
  req.base.sea = {2.0, 9.0, 3.3, 0.0};
  req.base.mu0_rad = heading_deg * M_PI / 180.0;
  req.base.duration_s = 1200.0;
  req.base.components = 64;
  req.seeds = 3;
  req.jobs = 2;
  req.towing.substep_s = 0.02;
  req.quiet = true;
  req.points = {{"bridge", Eigen::Vector3d(-45, 0, 15)}, {"bow", Eigen::Vector3d(55, 0, 5)}};
  return run_irregular_study(req);
}

void check(const IrregularStudy& st, double heading_deg) {
  ASSERT_EQ(st.seeds_done, 3);
  ASSERT_EQ(st.responses.size(), 13u);  // + surge, sway, yaw
  for (const auto& r : st.responses)
    std::printf("%5.0f deg %-11s linear %.4g, physics %.4g %s (%+.2f %%, band ±%.2f %%)\n",
                heading_deg, r.name.c_str(), r.linear.sigma * r.scale, r.physics_sigma * r.scale,
                r.unit.c_str(), 100 * r.difference_rel, 100 * r.band_rel);
  // heave, pitch, the wave at G, the bridge's z, the bow's relative motion
  for (std::size_t k : {0u, 2u, 3u, 4u, 9u}) {
    const ResponseComparison& r = st.responses[k];
    EXPECT_LE(r.band_rel, 0.08) << r.name;
    EXPECT_TRUE(r.agree) << heading_deg << " deg " << r.name << ": physics " << r.physics_sigma
                         << ", linear " << r.linear.sigma << ", " << 100 * r.difference_rel
                         << " % against ±" << 100 * r.band_rel << " %";
  }
}

TEST(IrregularShip120, HeadSeasHeaveAndPitchAgreeWithTheLinearSpectrum) {
  check(ship120_in(180.0), 180.0);
}

TEST(IrregularShip120, BowQuarteringSeasHeaveAndPitchAgreeWithTheLinearSpectrum) {
  check(ship120_in(135.0), 135.0);
}

}  // namespace
}  // namespace seaway::apps
