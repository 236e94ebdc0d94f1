// ctest-labels: physics slow
// The bundled hemisphere (R = 5 m) with its Hulme (1982) database in the numerical towing tank
// (sim/towing_tank.h, U = 0, H/λ = 1/200): the heave RAO of the time-domain model (nonlinear
// Froude–Krylov and hydrostatic panels + Cummins radiation memory + scattered excitation)
// against Hulme's published linear one-degree-of-freedom RAO
//   |ξ₃/a| = |X₃| / |C₃₃ − ω²(m + A₃₃) + iωB₃₃|,  |X₃| = √(2ρg³B₃₃/ω³) (Haskind, deep water),
// C₃₃ = ρgπa², m = ρ(2/3)πa³, A₃₃ and B₃₃ from assets/reference/hulme1982_hemisphere_heave_
// coefficients.csv, within 3% over Ka 0.1–3 (K = ω²/g) as issue 14 asks. The database comes
// with the vessel design (config::load_vessel), as in seaway rao. Skin friction stays on (the
// tank's default): its heave damping is far below B33.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/hulme.h"
#include "config/hydrodb/loader.h"
#include "sim/towing_tank.h"

namespace seaway::engine {
namespace {

TEST(HydroForcesRao, HemisphereHeaveRaoInTheTankMatchesHulme) {
  const VesselDesign vessel = config::load_vessel("hemisphere");
  ASSERT_NE(vessel.database, nullptr);
  const double a = 5.0, rho = 1025.0, g = 9.81;
  const double m0 = rho * 2.0 / 3.0 * M_PI * a * a * a, C = rho * g * M_PI * a * a;
  const auto table = config::read_hulme_table(std::string(SEAWAY_REFERENCE_DIR) +
                                              "/hulme1982_hemisphere_heave_coefficients.csv");
  int checked = 0;
  for (const auto& r : table) {
    // Ka = ka here (K = ω²/g, a the radius); a spread of the table's rows in 0.1–3
    if (!(r.ka == 0.1 || r.ka == 0.3 || r.ka == 0.6 || r.ka == 1.0 || r.ka == 1.4 || r.ka == 2.0 ||
          r.ka == 3.0))
      continue;
    const double w = std::sqrt(r.ka * g / a);
    const double A = m0 * r.a_nd, B = m0 * w * r.b_nd;
    const double X = std::sqrt(2 * rho * g * g * g * B / (w * w * w));
    const double expect = X / std::abs(std::complex<double>(C - w * w * (m0 + A), w * B));
    sim::TowingCase c;
    c.omega_rad_s = w;
    c.steepness = 0.005;
    const sim::TowingResult res = sim::run_towing_case(vessel, c);
    std::printf("ka %.2f: tank %.4f m/m, Hulme %.4f m/m (%+.2f%%)\n", r.ka, res.amp[0], expect,
                100.0 * (res.amp[0] / expect - 1.0));
    EXPECT_TRUE(res.converged) << "ka " << r.ka;
    EXPECT_NEAR(res.amp[0], expect, 0.03 * expect) << "ka " << r.ka;
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

}  // namespace
}  // namespace seaway::engine
