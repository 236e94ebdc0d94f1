// ctest-labels: unit physics
// hydro::linear_model_table (the RAO ghost's table in `seaway drive`): with a database it
// tabulates hydro::LinearModel of that database — for the hemisphere, Hulme's (1982) radiation
// (shared/reference hulme; config/hydrodb/hulme.cpp) — so a hull whose time domain uses a
// database is compared with the linear theory of the same hydrodynamics; without one it is the
// panel model's table (buoyancy::linear_model_table), number for number.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "buoyancy/rao_vessel.h"
#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "hydro/linear_model.h"

namespace seaway::hydro {
namespace {

TEST(LinearModelTable, WithADatabaseItIsThatDatabasesLinearModel) {
  const buoyancy::Hull hull = config::load_hull("hemisphere");
  const Database db = *config::load_hydrodynamics(hull);
  const std::vector<double> mus = {0.0, M_PI / 2, M_PI};
  const std::vector<double> ws = {0.8, 1.2, 1.6, 2.4};
  const buoyancy::RaoTable t = linear_model_table(hull, &db, {0.0}, mus, ws);
  LinearModelOptions o;
  o.interpolation.hold_speed = true;
  o.interpolation.frequency_tail = true;
  const LinearModel m(hull, &db, 0.0, o);
  const buoyancy::RaoTable panel = buoyancy::linear_model_table(hull, {0.0}, mus, ws);
  double largest_difference = 0.0;
  for (double mu : mus)
    for (double w : ws) {
      const std::complex<double> z = m.response(w, mu)(2);
      const std::complex<double> zt = t.at(buoyancy::Dof::kHeave, 0.0, mu, w);
      EXPECT_NEAR(std::abs(zt - z), 0.0, 1e-9 * std::abs(z)) << "mu " << mu << " w " << w;
      largest_difference =
          std::max(largest_difference,
                   std::abs(std::abs(zt) - std::abs(panel.at(buoyancy::Dof::kHeave, 0.0, mu, w))));
    }
  // and it is not the panel model's table: radiation damping moves the heave RAO near the
  // hemisphere's heave resonance (ω ≈ 1.44 rad/s) by far more than rounding
  EXPECT_GT(largest_difference, 0.05);
}

TEST(LinearModelTable, WithoutADatabaseItIsThePanelModelsTable) {
  const buoyancy::Hull hull = config::load_hull("box_barge");
  const std::vector<double> mus = {0.0, M_PI / 3, M_PI};
  const std::vector<double> ws = {0.6, 1.0, 1.5};
  const buoyancy::RaoTable a = linear_model_table(hull, nullptr, {0.0, 1.0}, mus, ws);
  const buoyancy::RaoTable b = buoyancy::linear_model_table(hull, {0.0, 1.0}, mus, ws);
  for (double U : {0.0, 1.0})
    for (double mu : mus)
      for (double w : ws)
        for (buoyancy::Dof d : {buoyancy::Dof::kHeave, buoyancy::Dof::kRoll, buoyancy::Dof::kPitch})
          EXPECT_EQ(a.at(d, U, mu, w), b.at(d, U, mu, w));
}

}  // namespace
}  // namespace seaway::hydro
