// ctest-labels: unit physics
// `seaway drive`'s RAO ghost rolls (apps/drive_sim.h): its linear-model RAOs are built on a
// background thread while the simulation runs, and once they are in, the ghost of a box barge
// in a long regular beam sea rolls like a single-degree-of-freedom oscillator driven by the
// wave slope — and so does the physics hull:
//   φ_a = k a / |1 − (ω/ω44)²|,  ω44 = √(g GM_T) / k44_eff
// with the box barge's GM_T = KB + B²/(12 T) − KG = 1 + 100/24 − 2.5 = 2.667 m and its roll
// gyradius 3.5 m (assets/hulls/box_barge.json; no roll added inertia), a the wave amplitude and
// k = 2π/λ (λ = 300 m ≫ B: the Froude–Krylov roll moment is the quasi-static ρ g ∇ GM k a;
// shared/reference/README.md, "Roll natural period").
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/drive_sim.h"
#include "config/scenario_json.h"
#include "ocean/angles.h"
#include "sim/runner.h"

namespace seaway::apps {
namespace {

constexpr double kG = 9.81, kLambda = 300.0, kH = 2.0;

TEST(DriveGhost, TheLinearGhostRollsWithTheSlopeLikeThePhysicsHull) {
  const double k = 2 * M_PI / kLambda, w = std::sqrt(kG * k), T = 2 * M_PI / w;
  // the barge heads north; the waves travel east: beam seas from port
  const std::string text = R"({"world": {"duration_s": 600, "sea": {"type": "regular",
      "height_m": )" + std::to_string(kH) +
                           R"(, "period_s": )" + std::to_string(T) +
                           R"(, "direction_deg": 90, "ramp_s": 30}},
      "vessels": [{"name": "b", "hull": "box_barge", "heading_deg": 0}]})";
  DriveSim sim(config::read_scenario(nlohmann::json::parse(text), "t.json", buoyancy::asset_dir()));
  // the linear model arrives from its background thread (seconds); until then the box has no
  // ghost at all (the closed form, fitted to ship sections, refuses C_B = 1)
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.ghost_model() != RaoModel::kLinear &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(sim.ghost_model(), RaoModel::kLinear);
  ASSERT_TRUE(sim.has_ghost());

  const double gm = 1.0 + 100.0 / 24.0 - 2.5, w44 = std::sqrt(kG * gm) / 3.5;
  const double expected_deg = k * kH / 2 / std::abs(1 - (w / w44) * (w / w44)) * 180 / M_PI;
  sim.step(int(90.0 / sim.substep()));  // ramp and transient
  double ghost_max = 0, phys_max = 0;
  const int n = int(2 * T / sim.substep());  // two wave periods
  for (int i = 0; i < n; i += 10) {
    sim.step(10);
    const TelemetrySample s = sim.sample();
    ghost_max = std::max(ghost_max, std::abs(s.ghost_roll_deg));
    phys_max = std::max(phys_max, std::abs(s.roll_deg));
  }
  std::printf("roll amplitude: expected %.3f deg, ghost %.3f deg, physics %.3f deg\n", expected_deg,
              ghost_max, phys_max);
  EXPECT_NEAR(ghost_max / expected_deg, 1.0, 0.1) << "ghost " << ghost_max << "°";
  // the physics hull also has its quadratic bilge drag and free sway: 15 %
  EXPECT_NEAR(phys_max / expected_deg, 1.0, 0.15) << "physics " << phys_max << "°";
}

// The ghost starts on the closed-form RAOs and switches to the linear model when its
// background build is done. A switch must not make the ghost jump: its heave and pitch are
// sampled every substep across the switch, and no change between two samples may exceed
// what a smooth response allows. For a sinusoid of amplitude A at the encounter frequency
// ω_e, |Δx| ≤ A ω_e Δt per substep Δt; the crossfade over T_b adds at most
// 1.5 |x_lin − x_cf| Δt / T_b (the blend weight 3s² − 2s³ has slope ≤ 1.5 / T_b). Both are
// far below the size of the step a hard switch makes (|x_lin − x_cf|, of order A).
TEST(DriveGhost, SwitchingFromTheClosedFormToTheLinearModelTakesNoStep) {
  const double lambda = 150.0, k = 2 * M_PI / lambda, w = std::sqrt(kG * k), T = 2 * M_PI / w;
  const std::string text = R"({"world": {"duration_s": 600, "time_step_s": 0.02,
      "sea": {"type": "regular", "height_m": 3.0, "period_s": )" +
                           std::to_string(T) + R"(, "direction_deg": 150}},
      "vessels": [{"name": "s", "hull": "ship120", "heading_deg": 0}]})";
  DriveSim sim(config::read_scenario(nlohmann::json::parse(text), "t.json", buoyancy::asset_dir()));
  ASSERT_TRUE(sim.has_ghost());
  ASSERT_EQ(sim.ghost_model(), RaoModel::kClosedForm) << "the linear model arrived at once";
  const double dt = sim.substep();
  TelemetrySample prev = sim.sample();
  double t_switch = -1.0, max_dheave = 0.0, max_dpitch = 0.0, amp_heave = 0.0, amp_pitch = 0.0;
  double gap_heave = 0.0, gap_pitch = 0.0;  // largest |linear − closed| seen in the blend
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(240)) {
    sim.step(1);
    const TelemetrySample s = sim.sample();
    if (t_switch < 0.0 && sim.ghost_model() == RaoModel::kLinear) t_switch = s.t_s;
    max_dheave = std::max(max_dheave, std::abs(s.ghost_heave_m - prev.ghost_heave_m));
    max_dpitch = std::max(max_dpitch, std::abs(s.ghost_pitch_deg - prev.ghost_pitch_deg));
    amp_heave = std::max(amp_heave, std::abs(s.ghost_heave_m));
    amp_pitch = std::max(amp_pitch, std::abs(s.ghost_pitch_deg));
    prev = s;
    if (t_switch >= 0.0 && s.t_s > t_switch + DriveSim::kGhostBlendSeconds + T) break;
  }
  ASSERT_GE(t_switch, 0.0) << "the linear model never arrived";
  // the two models disagree by a sizeable fraction of the response (else the test is void):
  // compare them directly now that both exist, over one wave period
  {
    RaoShip linear(sim.hull(), sim.database(), 1025.0, kG, RaoModel::kLinear, false);
    RaoShip cf(sim.hull(), nullptr, 1025.0, kG, RaoModel::kClosedForm);
    cf.bind(*sim.field());
    linear.bind(*sim.field());
    const engine::VesselTelemetry st = sim.ship_state();
    const double hdg = ocean::compass_heading_of(st.pose.R_WB);
    const double u = st.twist.v_WB.dot(st.pose.R_WB.col(0));
    for (double t = sim.time(); t < sim.time() + T; t += T / 40) {
      const auto a = cf.motion(st.pose.p_WB.head<2>(), hdg, u, t);
      const auto b = linear.motion(st.pose.p_WB.head<2>(), hdg, u, t);
      gap_heave = std::max(gap_heave, std::abs(a.heave() - b.heave()));
      gap_pitch = std::max(gap_pitch, ocean::rad_to_deg(std::abs(a.pitch() - b.pitch())));
    }
  }
  std::printf(
      "switch at t = %.2f s; models differ by %.3f m heave, %.3f deg pitch; largest "
      "change a substep: %.5f m, %.5f deg\n",
      t_switch, gap_heave, gap_pitch, max_dheave, max_dpitch);
  ASSERT_GT(gap_heave + gap_pitch, 0.05) << "the two models agree: nothing to test";
  const double we = 1.6 * w;  // an upper bound on ω_e (head seas, U ≤ 7 m/s here)
  const double blend = 1.5 * dt / DriveSim::kGhostBlendSeconds;
  EXPECT_LE(max_dheave, amp_heave * we * dt + blend * gap_heave + 1e-9);
  EXPECT_LE(max_dpitch, amp_pitch * we * dt + blend * gap_pitch + 1e-9);
}

}  // namespace
}  // namespace seaway::apps
