// ctest-labels: unit physics
// hydro::LinearResponder (the RAO ghost of a database hull): X = Z(ω_e, U)⁻¹ F(ω, μ, U) with the
// impedance at the wave's own encounter frequency and the excitation tabulated. On the table's
// nodes it is hydro::LinearModel exactly; between them, at a roll resonance that a response
// table smears (interpolating X across a narrow peak), it follows the model built at that
// very speed and angle. Wigley III on strip theory, whose beam-sea roll resonance at speed is
// sharp (ζ of a few %).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "hydro/linear_model.h"

namespace seaway::hydro {
namespace {

struct Fixture {
  buoyancy::Hull hull = config::load_hull("wigley3");
  Database db = *config::load_hydrodynamics(hull);
};
const Fixture& fx() {
  static const Fixture f;
  return f;
}

LinearModelOptions model_options() {
  LinearModelOptions o;
  o.interpolation.hold_speed = true;
  o.interpolation.frequency_tail = true;
  return o;
}

const std::vector<double> kSpeeds = {0.0, 0.5, 1.0};
std::vector<double> grid(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}
const std::vector<double> kMus = grid(0.0, M_PI, 13);     // 15° apart
const std::vector<double> kOmegas = grid(2.0, 12.0, 30);  // wave frequencies [rad/s]

TEST(LinearResponder, OnTheNodesItIsTheLinearModel) {
  const auto& f = fx();
  const LinearResponder r(f.hull, f.db, kSpeeds, kMus, kOmegas, model_options());
  for (double U : kSpeeds) {
    const LinearModel m(f.hull, &f.db, U, model_options());
    for (double mu : {kMus[2], kMus[6], kMus[11]})
      for (double w : {kOmegas[3], kOmegas[10], kOmegas[20]}) {
        const Vector6c a = r.response(U, mu, w, w * w / 9.81), b = m.response(w, mu);
        for (int d = 1; d < 5; ++d)  // sway, heave, roll, pitch
          // (the table's grid keys are rounded when it is built: measured ≤ 2e-9 relative, and
          // ≤ 1e-9 absolute on couplings that vanish by symmetry, e.g. pitch in beam seas)
          EXPECT_LE(std::abs(a[d] - b[d]), 1e-7 * std::abs(b[d]) + 1e-9)
              << "U " << U << " mu " << mu << " w " << w << " dof " << d;
      }
  }
}

TEST(LinearResponder, BetweenTheNodesItKeepsAResonanceATableSmears) {
  const auto& f = fx();
  const LinearResponder r(f.hull, f.db, kSpeeds, kMus, kOmegas, model_options());
  const buoyancy::RaoTable table =
      linear_model_table(f.hull, &f.db, kSpeeds, kMus, kOmegas, model_options());
  // between speed and angle nodes: U 0.75 m/s, μ 97.5° (waves from the beam, slightly ahead)
  const double U = 0.75, mu = M_PI * 97.5 / 180.0;
  const LinearModel exact(f.hull, &f.db, U, model_options());
  double peak = 0.0, err_responder = 0.0, err_table = 0.0, w_peak = 0.0;
  for (int i = 0; i <= 800; ++i) {
    const double w = 2.0 + 10.0 * i / 800.0;
    const std::complex<double> x = exact.response(w, mu)[3];
    if (std::abs(x) > peak) {
      peak = std::abs(x);
      w_peak = w;
    }
    err_responder = std::max(err_responder, std::abs(r.response(U, mu, w, w * w / 9.81)[3] - x));
    err_table = std::max(err_table, std::abs(table.at(buoyancy::Dof::kRoll, U, mu, w) - x));
  }
  std::printf("roll peak %.3f rad/m at %.3f rad/s; largest error: responder %.1f%%, table %.1f%%\n",
              peak, w_peak, 100 * err_responder / peak, 100 * err_table / peak);
  // measured: responder 3.7% (the excitation's and impedance's linear interpolation), table
  // 13.1% (the peak itself interpolated between nodes 15° and 0.5 m/s apart)
  EXPECT_LT(err_responder, 0.05 * peak);
  EXPECT_GT(err_table, 2.5 * err_responder);  // what the responder is for
}

}  // namespace
}  // namespace seaway::hydro
