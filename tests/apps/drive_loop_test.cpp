// ctest-labels: unit
// `seaway drive`'s fixed-step loop (apps/drive_loop.h): whole substeps in real time × time
// scale, the fraction carried between frames, telemetry exactly every log interval. Times are
// binary fractions (substep 1/32 s, frames 1/64 s, log 1/8 s) so the counts are exact.
#include "apps/drive_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "config/scenario_json.h"
#include "sim/scenario.h"

namespace seaway::apps {
namespace {

DriveSim barge() {
  const std::string text = R"({"world": {"duration_s": 60, "time_step_s": 0.03125,
      "sea": {"type": "regular", "height_m": 1.0, "period_s": 8, "direction_deg": 0}},
      "vessels": [{"name": "b", "hull": "box_barge"}]})";
  return DriveSim(
      config::read_scenario(nlohmann::json::parse(text), "t.json", buoyancy::asset_dir()));
}

TEST(DriveLoop, RunsWholeSubstepsAndCarriesTheFraction) {
  DriveSim sim = barge();
  FixedStepLoop loop(0.125, 1e9);  // no budget: deterministic
  loop.restart(sim);
  std::vector<double> log_t;
  auto on_log = [&]() { log_t.push_back(sim.time()); };
  // 1/64 s frames at time scale 1: half a substep of debt each, a substep every other frame
  long steps = 0;
  for (int f = 0; f < 64; ++f) {
    const long n = loop.advance(sim, 1.0 / 64.0, 1.0, on_log);
    EXPECT_EQ(n, f % 2) << f;  // the fraction is carried, never lost or doubled
    steps += n;
  }
  EXPECT_EQ(steps, 32);
  EXPECT_NEAR(sim.time(), 1.0, 1e-12);
  // telemetry at 0.125, 0.25, …, 1 s exactly (whole substeps land on them)
  ASSERT_EQ(log_t.size(), 8u);
  for (std::size_t i = 0; i < log_t.size(); ++i)
    EXPECT_NEAR(log_t[i], 0.125 * double(i + 1), 1e-12) << i;
}

TEST(DriveLoop, TimeScaleMultipliesTheSimulatedTimeAndStopsAtEachSample) {
  DriveSim sim = barge();
  FixedStepLoop loop(0.125, 1e9);
  loop.restart(sim);
  int logs = 0;
  // one long frame (0.25 s of wall time at 8×): 2 s simulated, 16 samples, none skipped
  EXPECT_EQ(loop.advance(sim, 0.25, 8.0,
                         [&]() {
                           ++logs;
                           EXPECT_NEAR(std::remainder(sim.time(), 0.125), 0.0, 1e-12) << sim.time();
                         }),
            64);
  EXPECT_NEAR(sim.time(), 2.0, 1e-12);
  EXPECT_EQ(logs, 16);
  // a reset starts over: the next sample one interval after the new time
  sim.reset();
  loop.restart(sim);
  EXPECT_NEAR(loop.next_log_s(), 0.125, 1e-12);
  EXPECT_EQ(loop.advance(sim, 0.02, 1.0, nullptr), 0);  // less than a substep: carried
  EXPECT_EQ(loop.advance(sim, 0.02, 1.0, nullptr), 1);
}

}  // namespace
}  // namespace seaway::apps
