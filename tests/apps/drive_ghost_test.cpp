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
#include "engine/runner.h"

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

}  // namespace
}  // namespace seaway::apps
