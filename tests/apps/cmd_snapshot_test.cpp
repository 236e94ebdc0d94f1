// ctest-labels: render
// `seaway snapshot` end to end: runs the binary, reads back the PNGs it wrote; bad arguments
// are one-line errors with exit 2 (usage) or 1 (failure) and leave no file behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "render/image.h"
#include "tests/support/run.h"
#include "tests/support/scratch.h"

namespace seaway {
namespace {

namespace fs = std::filesystem;
using testing::count_lines;
using testing::run_seaway;

fs::path temp_dir(const std::string& name) { return testing::scratch_dir("snapshot_" + name); }

double luminance(render::Rgba c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(SnapshotCli, WritesAPngOfTheDefaultSceneAndJsonStats) {
  const fs::path d = temp_dir("one");
  const fs::path out = d / "shot.png";
  const auto r = run_seaway("snapshot --time 30 --camera chase --size 320x180 --out " +
                            out.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const render::Image img = render::read_png(out);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 180);
  // sky on top, darker sea at the bottom: not black, not garbled
  const render::Rgba top = img.at(10, 5), bottom = img.at(10, 175);
  EXPECT_GT(top.b, top.r);
  EXPECT_GT(luminance(top), 120.0);
  EXPECT_LT(luminance(bottom), luminance(top) - 30.0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["camera"], "chase");
  EXPECT_EQ(j["hull"], "ship120");
  EXPECT_EQ(j["scenario"], "default_drive");
  ASSERT_EQ(j["vessels"].size(), 1u);
  EXPECT_NEAR(j["vessels"][0]["speed_m_s"].get<double>(), 6.4, 0.5);  // under way
  EXPECT_EQ(j["traffic"], 3);
  EXPECT_GT(j["ocean_triangles_drawn"].get<double>(), 1000.0);
  EXPECT_LT(j["ocean_triangles_drawn"].get<double>(), 250000.0);
  EXPECT_GT(j["culled_fraction"].get<double>(), 0.3);
  EXPECT_LT(j["culled_fraction"].get<double>(), 1.0);
  EXPECT_GT(j["mesh_triangles_drawn"].get<double>(), 1000.0);
  EXPECT_GT(j["timing_ms"]["mean_frame"].get<double>(), 0.0);
  fs::remove_all(d);
}

// without --json it says what it wrote
TEST(SnapshotCli, PrintsWhatItWrote) {
  const fs::path d = temp_dir("said");
  const fs::path out = d / "shot.png";
  const auto r = run_seaway("snapshot --size 160x90 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + out.string() + " (160x90)\n");
  EXPECT_TRUE(fs::exists(out));
}

TEST(SnapshotCli, ABundledScenarioAtTIsWhereSeawayRunRecordsIt) {
  const fs::path d = temp_dir("scen");
  const auto run =
      run_seaway("run box_barge_waves --duration 10 --no-progress --out " + d.string());
  ASSERT_EQ(run.code, 0) << run.err;
  const auto r = run_seaway(
      "snapshot box_barge_waves --time 10 --camera chase --size 320x180 "
      "--out " +
      (d / "barge.png").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "box_barge_waves");
  EXPECT_EQ(j["hull"], "box_barge");
  // the last recording row is t = 10 s
  std::ifstream in(d / "recording.csv");
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  auto cells = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(c);
    return v;
  };
  const auto h = cells(header), row = cells(last);
  auto col = [&](const std::string& n) -> double {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == n) return std::stod(row.at(i));
    ADD_FAILURE() << "no column " << n;
    return NAN;
  };
  EXPECT_NEAR(col("time_s"), 10.0, 1e-9);
  const std::string v = j["vessels"][0]["name"];
  for (const char* c : {"x_m", "y_m", "z_m", "heading_deg"})
    EXPECT_NEAR(j["vessels"][0][c].get<double>(), col(v + "." + c), 1e-7) << c;
  const render::Image img = render::read_png(d / "barge.png");
  EXPECT_EQ(img.width, 320);
  fs::remove_all(d);
}

TEST(SnapshotCli, FramesWriteANumberedSequenceAndAnMp4WhenFfmpegIsThere) {
  const fs::path d = temp_dir("seq");
  // a stand-in ffmpeg that writes its last argument, to see that it is found and called
  const fs::path bin = d / "bin";
  fs::create_directories(bin);
  {
    std::ofstream f(bin / "ffmpeg");
    f << "#!/bin/sh\nfor a; do last=\"$a\"; done\necho fake > \"$last\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const auto r = run_seaway("snapshot --frames 3 --fps 10 --size 160x90 --camera orbit --out " +
                            (d / "seq.png").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* n : {"seq_0000.png", "seq_0001.png", "seq_0002.png"})
    EXPECT_TRUE(fs::exists(d / n)) << n;
  EXPECT_FALSE(fs::exists(d / "seq_0003.png"));
  EXPECT_FALSE(fs::exists(d / "seq.png"));
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["per_frame"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["per_frame"][1]["t_s"].get<double>(), 30.1);
  // the frames differ (the sea moves)
  EXPECT_NE(render::read_png(d / "seq_0000.png").rgba, render::read_png(d / "seq_0002.png").rgba);
  if (!j.contains("mp4")) {
    EXPECT_NE(r.err.find("ffmpeg not found"), std::string::npos) << r.err;
  }
  // with (the stand-in) ffmpeg on PATH
  const std::string path_env = "PATH=" + bin.string() + ":/usr/bin:/bin ";
  const int rc =
      std::system(("env " + path_env + SEAWAY_BINARY + " snapshot --frames 2 --size 160x90 --out " +
                   (d / "v.png").string() + " >/dev/null 2>&1")
                      .c_str());
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(testing::slurp((d / "v.mp4").string()), "fake\n");
  EXPECT_FALSE(fs::exists(d / "v.tmp.mp4"));
  fs::remove_all(d);
}

TEST(SnapshotCli, BadArgumentsAreOneLineErrorsAndLeaveNoFile) {
  const fs::path d = temp_dir("bad");
  const std::string out = (d / "bad.png").string();
  // scenario files outside d (d must stay empty)
  const fs::path sd = temp_dir("bad_scenarios");
  const fs::path bad_json = sd / "bad.json", broken_json = sd / "broken.json";
  std::ofstream(bad_json) << R"({"world": {"duration_s": 10},
      "vessels": [{"name": "a", "hull": "ship120", "colour": 1}]})";
  std::ofstream(broken_json) << R"({"world": )";
  struct Case {
    std::string args;
    int code;
    std::string needle;
  };
  const Case cases[] = {
      {"--camera sideways --out " + out, 2, "--camera: unknown camera 'sideways'"},
      {"--size 0x720 --out " + out, 2, "--size"},
      {"--size abc --out " + out, 2, "--size: expected WIDTHxHEIGHT"},
      {"--size 1280x --out " + out, 2, "--size"},
      {"--time nan --out " + out, 2, "--time"},
      {"--time -3 --out " + out, 2, "--time"},
      {"--frames 0 --out " + out, 2, "--frames"},
      {"--fps 0 --out " + out, 2, "--fps"},
      {"--msaa 3 --out " + out, 2, "--msaa"},
      {"--aa smooth --out " + out, 2, "--aa: expected fxaa, msaa or none, got 'smooth'"},
      {"--aa fxaa --msaa 4 --out " + out, 2, "--msaa 4 is the samples of --aa msaa"},
      {"--aa msaa --msaa 0 --out " + out, 2, "--aa msaa needs --msaa 2, 4 or 8"},
      {"--out " + (d / "shot.jpg").string(), 2, "--out: expected a .png"},
      {"--out /nonexistent_dir_b7/shot.png", 1, "no such directory"},
      {"--out " + d.string() + "/", 2, "--out"},
      {"no_such_scenario_b7 --out " + out, 1, "no such scenario file"},
      {bad_json.string() + " --out " + out, 1, "vessels[0].colour: unknown key"},
      {broken_json.string() + " --out " + out, 1, "invalid JSON"},
      {"ship120_turning_circle --time 401 --out " + out, 2,
       "--time: 401 s is past the end of scenario 'ship120_turning_circle'"},
      {"--time 3599 --frames 30 --fps 1 --out " + out, 2, "(the last frame) is past the end"},
      {"a b --out " + out, 2, "expected at most one scenario"},
      {"--sea-file /nonexistent_b7.json --out " + out, 1, "/nonexistent_b7.json"},
      {"--bogus --out " + out, 2, "--bogus"},
  };
  for (const Case& c : cases) {
    const auto r = run_seaway("snapshot " + c.args);
    EXPECT_EQ(r.code, c.code) << c.args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("seaway: error: ", 0), 0u) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_TRUE(fs::is_empty(d)) << "a bad run left a file in " << d;
  fs::remove_all(d);
  fs::remove_all(sd);
}

TEST(SnapshotCli, UnwritableDirectoryIsAFailure) {
  // a directory nobody may create files in: a read-only one for an ordinary user; /proc, which
  // refuses new files even to root, when the tests run as root
  fs::path d;
  if (::geteuid() == 0) {
    d = "/proc";
  } else {
    d = temp_dir("ro");
    fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const auto r = run_seaway("snapshot --size 64x36 --out " + (d / "seaway_x.png").string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(testing::count_lines(r.err), 1) << r.err;
  EXPECT_TRUE(r.err.find("not writable") != std::string::npos ||
              r.err.find("cannot write") != std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "seaway_x.png"));
  if (d != "/proc") {
    fs::permissions(d, fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(d));
    fs::remove_all(d);
  }
}

}  // namespace
}  // namespace seaway
