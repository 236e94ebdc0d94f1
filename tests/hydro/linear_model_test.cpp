// ctest-labels: physics
// The linear frequency-domain model of the bundled hemisphere with its Hulme (1982) database
// (assets/hydro/hemisphere.*, read through the WAMIT importer): the heave RAO against the
// one-degree-of-freedom response built directly from Hulme's published table
// (assets/reference/hulme1982_hemisphere_heave_coefficients.csv) and the Haskind relation,
//   |ξ₃/a| = |X₃| / |C₃₃ − ω²(m + A₃₃) + iωB₃₃|,  |X₃| = √(2ρg³B₃₃/ω³),  C₃₃ = ρgπa²,
// within 3% over ka 0.1–3.
#include "hydro/linear_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/hulme.h"
#include "config/hydrodb/loader.h"

namespace seaway::hydro {
namespace {

TEST(LinearModel, HemisphereHeaveRaoMatchesHulme) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  const auto db = config::load_hydrodynamics(hull);
  ASSERT_TRUE(db.has_value());
  const LinearModel lm(hull, &*db, 0.0);
  EXPECT_EQ(lm.method(), Method::kImported);
  EXPECT_NE(lm.label().find("hemisphere.1"), std::string::npos) << lm.label();
  const double a = 5.0, rho = 1025.0, g = 9.81;
  const double m0 = rho * 2.0 / 3.0 * M_PI * a * a * a, C = rho * g * M_PI * a * a;
  const auto table = config::read_hulme_table(std::string(SEAWAY_REFERENCE_DIR) +
                                              "/hulme1982_hemisphere_heave_coefficients.csv");
  int checked = 0;
  for (const auto& r : table) {
    if (!(r.ka >= 0.1 && r.ka <= 3.0)) continue;
    const double w = std::sqrt(r.ka * g / a);
    const double A = m0 * r.a_nd, B = m0 * w * r.b_nd;
    const double X = std::sqrt(2 * rho * g * g * g * B / (w * w * w));
    const double expect = X / std::abs(std::complex<double>(C - w * w * (m0 + A), w * B));
    const double got = std::abs(lm.response(w, M_PI)[2]);
    EXPECT_NEAR(got, expect, 0.03 * expect) << "ka " << r.ka;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(LinearModel, WithoutDatabaseIsTheConstantEstimate) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  const LinearModel lm(hull, nullptr, 0.0);
  EXPECT_EQ(lm.method(), Method::kConstantEstimate);
  const buoyancy::PanelLinearModel ref(hull, 0.0);
  EXPECT_LT((lm.response(1.0, M_PI) - ref.response(1.0, M_PI)).norm(), 1e-12);
}

}  // namespace
}  // namespace seaway::hydro
