// ctest-labels: unit
// `seaway run` end to end: a short bundled scenario with --json and the files it writes,
// usage errors (exit 2), bad scenarios (exit 1, one line naming the file and key path), and a
// non-finite run (exit 1 with the message, recording kept). No progress bar when stderr is not
// a terminal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/run.h"
#include "tests/support/scratch.h"

namespace seaway {
namespace {

namespace fs = std::filesystem;
using testing::run_seaway;

fs::path scratch(const std::string& n) { return testing::scratch_dir("cmdrun_" + n); }

TEST(RunCli, BundledScenarioJsonSummaryAndFiles) {
  const fs::path d = scratch("ok");
  const auto r =
      run_seaway("run box_barge_waves --duration 2 --json --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no progress bar: stderr is not a terminal
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["steps"], 400);
  EXPECT_EQ(j["vessels"][0]["name"], "barge");
  EXPECT_TRUE(j["vessels"][0]["metrics"].contains("rms_heave_m"));
  EXPECT_TRUE(fs::exists(d / "out" / "recording.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
  fs::remove_all(d);
}

// Not a terminal: one progress line per tenth of the duration, in order, ending at 100 %;
// --quiet silences them (and the older --no-progress too).
TEST(RunCli, ProgressLinesWhenNotATerminalAndQuietSilencesThem) {
  const fs::path d = scratch("progress");
  const auto r = run_seaway("run box_barge_waves --duration 30 --out " + (d / "o").string());
  ASSERT_EQ(r.code, 0) << r.err;
  int last = 0, lines = 0;
  std::istringstream in(r.err);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("run: ", 0) != 0) continue;  // "run:  40% (12.0 / 30.0 s simulated), …"
    const int pct = std::stoi(line.substr(5, 3));
    EXPECT_GT(pct, last) << r.err;
    EXPECT_EQ(pct % 10, 0) << line;
    EXPECT_NE(line.find("s simulated)"), std::string::npos) << line;
    last = pct;
    ++lines;
  }
  EXPECT_EQ(last, 100) << r.err;
  EXPECT_GE(lines, 1);
  EXPECT_LE(lines, 10);
  for (const char* flag : {" --quiet", " --no-progress"}) {
    const auto q =
        run_seaway("run box_barge_waves --duration 4 --out " + (d / "q").string() + flag);
    ASSERT_EQ(q.code, 0) << q.err;
    EXPECT_EQ(q.err.find("% ("), std::string::npos) << flag << ": " << q.err;
  }
  fs::remove_all(d);
}

// A finite blow-up ends the run with exit 1 and the implausible-state line, after the
// warning that the step cannot resolve the hull's heave period (engine/plausibility.h).
TEST(RunCli, ImplausibleStateExits1AfterTheTimeStepWarning) {
  const fs::path d = scratch("ball");
  const fs::path f = d / "ball.json";
  std::ofstream(f) << R"({"world": {"duration_s": 60, "time_step_s": 0.05,
      "sea": {"type": "jonswap", "hs_m": 14, "tp_s": 15, "components": 32, "seed": 7}},
    "vessels": [{"name": "ball", "hull": {"definition": {"name": "ball",
      "geometry": {"generator": "sphere", "radius_m": 0.01, "segments": 24, "rings": 12},
      "water_density_kg_m3": 1025, "float_at_draft_m": 0.01, "kg_m": 0.01,
      "gyradii_m": [0.006, 0.006, 0.006]}}}],
    "outputs": {"interval_s": 1}})";
  const auto r = run_seaway("run " + f.string() + " --quiet --out " + (d / "o").string());
  EXPECT_EQ(r.code, 1) << r.err;
  const std::size_t warn = r.err.find("steps per heave period");
  const std::size_t stop = r.err.find("run stopped: implausible state at t = ");
  EXPECT_NE(warn, std::string::npos) << r.err;
  EXPECT_NE(stop, std::string::npos) << r.err;
  EXPECT_LT(warn, stop);
  EXPECT_TRUE(fs::exists(d / "o" / "recording.csv"));
  fs::remove_all(d);
}

// --list-metrics prints the metrics table (sim/metrics.h) without a scenario
TEST(RunCli, ListMetricsPrintsTheTable) {
  const auto r = run_seaway("run --list-metrics");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("metric ", 0), 0u) << r.out;
  for (const char* n : {"final_speed_m_s", "tactical_diameter_L", "pitch_band3_ratio_linear"})
    EXPECT_NE(r.out.find(std::string("\n") + n + " "), std::string::npos) << n;
}

TEST(RunCli, UsageErrorsExit2) {
  auto r = run_seaway("run");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("seaway: error: run:"), std::string::npos) << r.err;
  r = run_seaway("run box_barge_waves");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = run_seaway("run box_barge_waves --out /tmp --bogus");
  EXPECT_EQ(r.code, 2);
}

TEST(RunCli, BadScenarioOneLineNamingFileAndKey) {
  const fs::path d = scratch("bad");
  const fs::path f = d / "bad.json";
  std::ofstream(f) << R"({"world": {"duration_s": 5},
    "vessels": [{"name": "a", "hull": {"name": "box_barge", "mas": 3}}]})";
  const auto r = run_seaway("run " + f.string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "seaway: error: " + f.string() + ": vessels[0].hull.mas: unknown key\n");
  std::ofstream(f) << "{\"world\": ";
  const auto r2 = run_seaway("run " + f.string() + " --out " + (d / "o").string());
  EXPECT_EQ(r2.code, 1);
  EXPECT_NE(r2.err.find(f.string() + ": invalid JSON"), std::string::npos) << r2.err;
  fs::remove_all(d);
}

TEST(RunCli, NonFiniteStateExits1AfterRecording) {
  const fs::path d = scratch("nan");
  const fs::path f = d / "broken.json";
  std::ofstream(f) << R"({"world": {"duration_s": 5, "time_step_s": 0.01},
    "vessels": [{"name": "a", "trim_deg": 2, "hull": {"definition": {"name": "broken",
      "geometry": {"generator": "box", "length_m": 20, "beam_m": 8, "depth_m": 4, "nx": 4,
      "ny": 2, "nz": 2}, "float_at_draft_m": 2, "kg_m": 2, "gyradii_m": [3, 6, 6],
      "damping": {"linear": [0, 0, 1e13, 0, 0, 0]}}}}]})";
  const auto r = run_seaway("run " + f.string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 1);
  // the plausibility guard (engine/plausibility.h) stops the divergence before it overflows
  EXPECT_NE(r.err.find("run stopped: implausible state at t = "), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(d / "o" / "recording.csv"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace seaway
