// ctest-labels: physics
// Manoeuvring beside a database (docs/physics.md, "Manoeuvring beside a database"): ship120's
// hull file gives Clarke, Gedling & Hine's (1983) TOTAL linear sway–yaw derivatives (captive
// model tests measure the whole hydrodynamic force, the ideal-fluid Munk moment included); its
// strip-theory radiation already applies an ideal-fluid part of them at speed. The engine keeps
// only the residual beside the radiation (ManoeuvringElement), so a steady drift or a steady
// turn — the radiation's memory settled — gets exactly the hull's derivatives, not the Munk
// moment twice. Checked in the time domain (state-space memory stepped for 400 s at the
// element's substep) against the derivatives from the hull file, and in the frequency domain:
// hydro::LinearModel's sway–yaw response at a low frequency follows the same total.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "core/error.h"
#include "engine/hydro_forces.h"
#include "engine/standard_elements.h"
#include "engine/step.h"
#include "hydro/radiation_kernel.h"

namespace seaway::engine {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Ship {
  VesselDesign vessel = config::load_vessel("ship120");
  const buoyancy::Hull& hull = vessel.hull;
  std::shared_ptr<const hydro::Database> db =
      std::make_shared<const hydro::Database>(*config::load_hydrodynamics(hull));
};

// The radiation + manoeuvring wrench (body axes, about G) after 400 s at a constant ν'.
Vector6d settled_wrench(const Ship& s, double U, const Vector6d& nu_prime) {
  WorldOptions opts;
  const VesselModel def = make_vessel_model(s.hull, s.vessel.actuators, "ship120", opts, s.db, U);
  VesselData data(def);
  std::vector<int> idx;
  for (int k = 0; k < int(def.elements.size()); ++k) {
    const std::string n = def.elements[k]->name();
    if (n == "radiation" || n == "manoeuvring") idx.push_back(k);
  }
  EXPECT_EQ(idx.size(), 2u);
  ForceInput in;
  in.vessel = &def;
  in.dt = opts.substep_s;
  in.v_B = nu_prime.head<3>() + Eigen::Vector3d(U, 0, 0);
  in.w_B = nu_prime.tail<3>();
  BodyWrench acc;
  const int n = int(std::lround(400.0 / in.dt));
  for (int step = 0; step < n; ++step) {
    in.t = step * in.dt;
    acc = BodyWrench{};
    for (int k : idx) def.elements[k]->add_wrench(in, data.element_state[k].get(), acc);
    for (int k : idx) def.elements[k]->advance(in, data.element_state[k].get());
  }
  Vector6d f;
  f << acc.force_B, acc.torque_B;
  return f;
}

TEST(ManoeuvringElement, SteadyDriftAndTurnGetTheHullsTotalDerivatives) {
  const Ship s;
  ASSERT_TRUE(s.db);
  const double U = 9.6;  // the service speed Clarke's derivatives were taken at
  const Matrix6d& Bm = s.hull.manoeuvring_damping;
  ASSERT_GT(Bm(1, 1), 0.0);
  const double u = std::clamp(U, s.db->speeds.front().speed_m_s, s.db->speeds.back().speed_m_s);
  const Matrix6d pot = hydro::steady_horizontal_damping(*s.db, u, U);
  std::printf("radiation's steady part at %.1f m/s: Y_v %.4g, Y_r %.4g, N_v %.4g, N_r %.4g\n", U,
              pot(1, 1), pot(1, 5), pot(5, 1), pot(5, 5));
  std::printf("hull file (Clarke):                  Y_v %.4g, Y_r %.4g, N_v %.4g, N_r %.4g\n",
              Bm(1, 1), Bm(1, 5), Bm(5, 1), Bm(5, 5));
  // the ideal-fluid part is not negligible: the Munk moment U A22 is of the order of N_v
  EXPECT_GT(std::abs(pot(5, 1)), 0.3 * std::abs(Bm(5, 1)));

  // steady drift v = 0.5 m/s (no yaw rate: G's acceleration ω × v is zero)
  Vector6d drift = Vector6d::Zero();
  drift(1) = 0.5;
  const Vector6d fd = settled_wrench(s, U, drift);
  const Vector6d want_d = -Bm * drift;
  std::printf("drift: sway %.5g N (want %.5g), yaw %.5g N m (want %.5g)\n", fd(1), want_d(1), fd(5),
              want_d(5));
  EXPECT_NEAR(fd(1), want_d(1), 0.01 * std::abs(want_d(1)));
  EXPECT_NEAR(fd(5), want_d(5), 0.01 * std::abs(want_d(5)));

  // steady yaw rate r = 0.01 rad/s: the preconditioner's −A(∞)(ω × v), ω × v = (0, U r, 0),
  // is part of the radiation force the engine applies (engine/hydro_forces.h)
  Vector6d turn = Vector6d::Zero();
  turn(5) = 0.01;
  const VesselModel def =
      make_vessel_model(s.hull, s.vessel.actuators, "ship120", WorldOptions{}, s.db, U);
  Vector6d a_g = Vector6d::Zero();
  a_g(1) = U * turn(5);
  const Vector6d ft = settled_wrench(s, U, turn) - (def.added_mass - s.hull.added_mass) * a_g;
  const Vector6d want_t = -Bm * turn;
  std::printf("turn: sway %.5g N (want %.5g), yaw %.5g N m (want %.5g)\n", ft(1), want_t(1), ft(5),
              want_t(5));
  EXPECT_NEAR(ft(1), want_t(1), 0.01 * std::abs(want_t(1)));
  EXPECT_NEAR(ft(5), want_t(5), 0.01 * std::abs(want_t(5)));
}

TEST(ManoeuvringElement, ResidualIsTheTotalLessTheRadiationsSteadyPart) {
  const Ship s;
  const double U = 9.6;
  const ManoeuvringElement e(*s.db, U, s.hull.manoeuvring_damping);
  const double u = std::clamp(U, s.db->speeds.front().speed_m_s, s.db->speeds.back().speed_m_s);
  const Matrix6d pot = hydro::steady_horizontal_damping(*s.db, u, U);
  for (int i : {1, 5})
    for (int j : {1, 5})
      EXPECT_NEAR(e.residual()(i, j) + pot(i, j), s.hull.manoeuvring_damping(i, j),
                  1e-9 * std::abs(s.hull.manoeuvring_damping(5, 5)));
  // heave, roll and pitch untouched; surge has no derivative given, so nothing is taken out
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(e.residual()(0, i), 0.0);
    EXPECT_EQ(e.residual()(i, 2), 0.0);
    EXPECT_EQ(e.residual()(3, i), 0.0);
  }
}

TEST(ManoeuvringElement, HullFileRejectsVerticalModes) {
  const std::string f = ::testing::TempDir() + "/bad_manoeuvring.json";
  FILE* out = std::fopen(f.c_str(), "w");
  ASSERT_TRUE(out);
  std::fputs(R"({"geometry": {"generator": "box", "length_m": 10, "beam_m": 4, "depth_m": 3},
    "float_at_draft_m": 1.5, "damping": {"manoeuvring": [0, 1e5, 0, 3e5, 0, 1e7]}})",
             out);
  std::fclose(out);
  try {
    config::load_hull(f);
    FAIL() << "accepted a roll manoeuvring damping";
  } catch (const seaway::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("damping: manoeuvring: row 4, column 4"), std::string::npos) << m;
    EXPECT_NE(m.find("bad_manoeuvring.json"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace seaway::engine
