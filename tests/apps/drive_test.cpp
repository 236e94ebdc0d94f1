// ctest-labels: render
// `seaway drive` end to end under Xvfb: the binary runs in a window on a private X server,
// xdotool types the helm orders into it (throttle up, rudder to starboard, F12), and the
// telemetry log and the screenshot show that the ship sped up, turned to starboard and was
// drawn on a sea; N spawns a controllable-pitch ship whose P/D the Up key then raises, and
// Tab selects ship120 again. Without a display it fails with one line pointing to
// `seaway snapshot`.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"
#include "tests/support/child.h"
#include "tests/support/csv.h"
#include "tests/support/run.h"
#include "tests/support/scratch.h"
#include "tests/support/xvfb.h"

namespace seaway {
namespace {

namespace fs = std::filesystem;
using testing::count_lines;
using testing::run_seaway;

fs::path temp_dir(const std::string& name) { return testing::scratch_dir("drive_" + name); }

int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

double wrap180(double d) {
  d = std::fmod(d + 540.0, 360.0) - 180.0;
  return d;
}

TEST(DriveCli, WithoutADisplayFailsWithOneLine) {
  const std::string saved = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const auto r = run_seaway("drive --duration 1");
  if (!saved.empty()) ::setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seaway snapshot"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(DriveCli, BadArgumentsAreOneLineUsageErrors) {
  for (const char* args :
       {"drive no_such_scenario_b7", "drive a b", "drive --size 10x10", "drive --size wide",
        "drive --time-scale 16", "drive --time-scale 0.1", "drive --camera drone",
        "drive --duration -3", "drive --msaa 3", "drive --aa smooth", "drive --aa none --msaa 8",
        "drive --ocean-rays 5", "drive --telemetry /no/such/dir/t.csv",
        "drive --telemetry /sys/seaway_drive_t.csv"}) {
    const auto r = run_seaway(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("seaway: error: drive: ", 0), 0u) << args << ": " << r.err;
  }
}

TEST(DriveCli, AnUnwritableTelemetryPathFailsBeforeTheWindow) {
  // without a display the window would fail with "no display": the telemetry check comes first
  const std::string saved = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
  ::unsetenv("DISPLAY");
  const fs::path d = temp_dir("tel_dir");
  const auto r = run_seaway("drive --telemetry " + d.string());             // a directory
  const auto r2 = run_seaway("drive --telemetry /sys/seaway_drive_t.csv");  // read-only
  if (!saved.empty()) ::setenv("DISPLAY", saved.c_str(), 1);
  for (const auto* x : {&r, &r2}) {
    EXPECT_EQ(x->code, 1) << x->err;
    EXPECT_EQ(count_lines(x->err), 1) << x->err;
    EXPECT_NE(x->err.find("drive: --telemetry: cannot write '"), std::string::npos) << x->err;
    EXPECT_EQ(x->err.find("no display"), std::string::npos) << x->err;
  }
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  fs::remove_all(d);
}

// Ctrl-C (SIGINT) or SIGTERM in the middle of a session: the telemetry was on disk while the
// session ran (streamed, not written at exit), every row is whole, the file is finished with
// the rows up to the signal, and the exit code is 128 + the signal.
void interrupt_drive(int sig, int code) {
  testing::Xvfb x("800x600x24");
  ASSERT_TRUE(x.ok()) << "could not start Xvfb (installed by scripts/install-deps.sh)";
  const fs::path d = temp_dir("signal_" + std::to_string(sig));
  {
    std::ofstream f(d / "sea.json");
    f << R"({"type": "jonswap", "hs_m": 2.0, "tp_s": 8.0, "gamma": 3.3, "direction_deg": 45,
             "spreading_s": 10, "components": 16, "seed": 1})";
  }
  const fs::path csv = d / "t.csv";
  const std::string saved = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
  ::setenv("DISPLAY", x.display().c_str(), 1);
  const pid_t pid = testing::spawn_seaway(
      {"drive", "--sea-file", (d / "sea.json").string(), "--size", "320x240", "--msaa", "0",
       "--ocean-rays", "64", "--telemetry", csv.string(), "--duration", "300"},
      (d / "out.txt").string(), (d / "err.txt").string());
  if (saved.empty())
    ::unsetenv("DISPLAY");
  else
    ::setenv("DISPLAY", saved.c_str(), 1);
  ASSERT_GT(pid, 0);
  // rows appear on disk while the session runs: at least 20 (2 s simulated)
  auto data_rows = [&]() {
    if (!fs::exists(csv)) return 0;
    return count_lines(testing::slurp(csv.string())) - 1;
  };
  const bool streamed = testing::wait_until([&]() { return data_rows() >= 20; }, 120.0);
  const int before = data_rows();
  ::kill(pid, sig);
  const int rc = testing::wait_child(pid);
  const std::string err = testing::slurp((d / "err.txt").string());
  ASSERT_TRUE(streamed) << "no telemetry rows on disk during the session: " << err;
  EXPECT_EQ(rc, code) << err;
  EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
  const std::string text = testing::slurp(csv.string());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut";
  const testing::CsvTable t = testing::read_csv(csv.string());
  EXPECT_GE(int(t.rows.size()), before);
  std::size_t cols = 0;
  for (char c : text.substr(0, text.find('\n'))) cols += c == ',';
  std::size_t start = 0;
  int n = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    std::size_t commas = 0;
    for (std::size_t i = start; i < end; ++i) commas += text[i] == ',';
    EXPECT_EQ(commas, cols) << "row " << n << " is not whole";
    start = end + 1;
    ++n;
  }
  // the time column rises by 0.1 s a row
  const std::size_t c_t = t.col("t_s");
  for (std::size_t i = 1; i < t.rows.size(); ++i)
    EXPECT_NEAR(t.rows[i][c_t] - t.rows[i - 1][c_t], 0.1, 1e-6) << i;
  fs::remove_all(d);
}

TEST(DriveCli, SigintFinishesTheTelemetryAndExits130) { interrupt_drive(SIGINT, 130); }
TEST(DriveCli, SigtermFinishesTheTelemetryAndExits143) { interrupt_drive(SIGTERM, 143); }

// Waits (up to timeout_s) until the telemetry written so far ends in a whole row for which
// pred(table, row) holds, so that each key is sent once the session has acted on the ones before
// (a loaded machine spawns and steps slower than fixed sleeps assumed: the spawned ship once
// missed its two P/D keys).
template <class Pred>
bool wait_telemetry(const std::string& csv, double timeout_s, Pred pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    try {
      const testing::CsvTable t = testing::read_csv(csv);
      std::size_t n = t.rows.size();
      while (n > 0 && t.text[n - 1].size() != t.columns.size()) --n;  // a row being written
      if (n > 0 && pred(t, n - 1)) return true;
    } catch (const std::exception&) {
      // not written yet
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return false;
}

TEST(DriveCli, KeysUnderXvfbSteerTheShipAndF12SavesAFrameOfSeaAndShip) {
  testing::Xvfb x("1024x768x24");
  ASSERT_TRUE(x.ok()) << "could not start Xvfb (installed by scripts/install-deps.sh)";
  ASSERT_EQ(sh("command -v xdotool >/dev/null"), 0) << "xdotool is not installed";
  const fs::path d = temp_dir("keys");
  // a 32-component sea keeps the physics well ahead of real time on a shared machine
  {
    std::ofstream f(d / "sea.json");
    f << R"({"type": "jonswap", "hs_m": 2.0, "tp_s": 8.0, "gamma": 3.3, "direction_deg": 45,
             "spreading_s": 10, "components": 32, "seed": 1})";
  }
  const std::string csv = (d / "t.csv").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("DISPLAY", x.display().c_str(), 1);
    const std::string out = (d / "drive.log").string();
    std::freopen(out.c_str(), "w", stderr);
    ::execl(SEAWAY_BINARY, SEAWAY_BINARY, "drive", "--sea-file", (d / "sea.json").c_str(), "--size",
            "800x600", "--msaa", "0", "--time-scale", "8", "--duration", "300", "--telemetry",
            csv.c_str(), "--screenshot", (d / "shot.png").c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  const std::string xd = "DISPLAY=" + x.display() + " xdotool ";
  // wait for the window, give it the keyboard and the pointer
  const int found = sh("DISPLAY=" + x.display() +
                       " timeout 20 xdotool search --sync --name 'seaway drive' >/dev/null");
  if (found == 0) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    sh(xd + "search --name 'seaway drive' windowfocus >/dev/null 2>&1");
    sh(xd + "mousemove 400 450");
    const auto num = [](const testing::CsvTable& t, std::size_t r, const char* c) {
      return t.rows[r][t.col(c)];
    };
    const auto vessel = [](const testing::CsvTable& t, std::size_t r) {
      return t.text[r][t.col("vessel")];
    };
    for (int i = 0; i < 8; ++i) sh(xd + "key Up");  // throttle: 8 × 10 % of max rpm
    // the rudder goes over once the ship has gained 0.3 m/s with it amidships: the turn bleeds
    // speed, so a rudder put over a few seconds after the throttle (how soon depended on the
    // machine's load) left too little of the rise to judge
    wait_telemetry(csv, 40, [&](const auto& t, std::size_t r) {
      return num(t, r, "shaft_rpm_cmd") > 100.0 &&
             num(t, r, "speed_m_s") > num(t, 0, "speed_m_s") + 0.3;
    });
    for (int i = 0; i < 4; ++i) sh(xd + "key Right");  // rudder 20° to starboard
    double t_rudder = NAN;
    wait_telemetry(csv, 30, [&](const auto& t, std::size_t r) {
      if (num(t, r, "rudder_cmd_deg") > -19.9) return false;
      t_rudder = num(t, r, "t_s");
      return true;
    });
    // 16 s of simulated time with the rudder over (the checks below want 15)
    wait_telemetry(
        csv, 60, [&](const auto& t, std::size_t r) { return num(t, r, "t_s") > t_rudder + 16.0; });
    sh(xd + "key F12");
    // spawn (N: the panel's default hull, ship120_cpp, selected at once), pitch up twice
    // (a CPP ship: Up changes P/D), then Tab back to ship120
    sh(xd + "key n");
    wait_telemetry(csv, 40,
                   [&](const auto& t, std::size_t r) { return vessel(t, r) == "ship120_cpp_1"; });
    sh(xd + "key Up");
    sh(xd + "key Up");
    wait_telemetry(csv, 30, [&](const auto& t, std::size_t r) {
      return vessel(t, r) == "ship120_cpp_1" && num(t, r, "pitch_ratio_cmd") > 1.09;
    });
    sh(xd + "key Tab");
    wait_telemetry(csv, 30,
                   [&](const auto& t, std::size_t r) { return vessel(t, r) == "ship120"; });
    // Q quits: the session ends after the keys however long the session took on a loaded
    // machine (--duration is only the bound; it ended a fixed 26 s in, and so flaked)
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    sh(xd + "key q");
  }
  int st = 0;
  for (int i = 0; i < 600 && ::waitpid(pid, &st, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (::waitpid(pid, &st, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    FAIL() << "seaway drive did not quit on Q";
  }
  const std::string log = testing::slurp((d / "drive.log").string());
  ASSERT_EQ(found, 0) << "no 'seaway drive' window appeared: " << log;
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << log;

  // telemetry: speed rose; after the starboard rudder the compass heading increased
  const testing::CsvTable t = testing::read_csv(csv);
  ASSERT_GT(t.rows.size(), 50u) << log;
  const std::size_t c_t = t.col("t_s"), c_u = t.col("speed_m_s"), c_h = t.col("heading_deg"),
                    c_rud = t.col("rudder_cmd_deg"), c_rpm = t.col("shaft_rpm_cmd");
  // the rows of ship120 (the selected vessel is logged; the spawned one was selected later)
  const std::size_t c_v = t.col("vessel");
  std::size_t n_own = 0, i_last = 0, i_cpp = t.rows.size();
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.text[i][c_v] == "ship120" && i_cpp == t.rows.size()) i_last = i, ++n_own;
    if (t.text[i][c_v] == "ship120_cpp_1") i_cpp = i;
  }
  ASSERT_LT(i_cpp, t.rows.size()) << "no rows of the spawned vessel ship120_cpp_1: " << log;
  // the spawned CPP ship's last row: P/D command 0.9 + 2 × 0.1, its shaft untouched
  std::size_t i_cpp_last = i_cpp;
  for (std::size_t i = i_cpp; i < t.rows.size(); ++i)
    if (t.text[i][c_v] == "ship120_cpp_1") i_cpp_last = i;
  EXPECT_NEAR(t.rows[i_cpp_last][t.col("pitch_ratio_cmd")], 1.1, 1e-6);
  EXPECT_NEAR(t.rows[i_cpp_last][c_rpm], 0.0, 1e-9);
  EXPECT_EQ(t.text.back()[c_v], "ship120") << "Tab did not select ship120 again";
  ASSERT_GT(n_own, 50u);
  const auto& first = t.rows.front();
  const auto& last = t.rows[i_last];
  EXPECT_GT(last[c_rpm], 100.0) << "throttle keys had no effect";
  std::size_t k = 0;
  while (k < i_last && t.rows[k][c_rud] > -1.0) ++k;
  ASSERT_LT(k, i_last) << "the rudder never went to starboard";
  // the speed rose under the throttle, with the rudder amidships
  EXPECT_GT(t.rows[k][c_u], first[c_u] + 0.3)
      << "speed did not rise: " << first[c_u] << " m/s at the start, " << t.rows[k][c_u]
      << " m/s at " << t.rows[k][c_t] << " s when the rudder went over";
  EXPECT_NEAR(last[c_rud], -20.0, 1e-6);
  ASSERT_GT(last[c_t] - t.rows[k][c_t], 15.0) << "too little simulated time after the rudder";
  const double turned = wrap180(last[c_h] - t.rows[k][c_h]);
  EXPECT_GT(turned, 3.0) << "heading " << t.rows[k][c_h] << " -> " << last[c_h];

  // the screenshot: sky above, sea below, the ship (grey, not blue) in the middle
  const fs::path shot = d / "shot_0001.png";
  ASSERT_TRUE(fs::exists(shot)) << log;
  const render::Image img = render::read_png(shot);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 600);
  // the median (by brightness) of a patch each: a glint, a foam patch or spray at one pixel
  // does not decide it (the picture's moment depends on how fast the session ran)
  const auto median = [&img](int x0, int y0, int w, int h) {
    std::vector<render::Rgba> p;
    for (int py = y0; py < y0 + h; ++py)
      for (int px = x0; px < x0 + w; ++px) p.push_back(img.at(px, py));
    std::nth_element(p.begin(), p.begin() + long(p.size() / 2), p.end(),
                     [](const render::Rgba& a, const render::Rgba& b) {
                       return int(a.r) + a.g + a.b < int(b.r) + b.g + b.b;
                     });
    return p[p.size() / 2];
  };
  const render::Rgba sky = median(350, 40, 100, 40), sea = median(100, 540, 120, 40);
  EXPECT_GT(sky.b, sky.r + 20);
  EXPECT_GT(sky.r + sky.g + sky.b, 3 * 150);
  EXPECT_GT(sea.b, sea.r + 20);
  EXPECT_LT(sea.r + sea.g + sea.b, sky.r + sky.g + sky.b - 120);
  int grey = 0;
  for (int y = 250; y < 550; ++y)
    for (int xx = 300; xx < 500; ++xx) {
      const render::Rgba c = img.at(xx, y);
      if (std::abs(int(c.b) - int(c.r)) < 25 && c.r > 30 && c.r < 235) ++grey;
    }
  EXPECT_GT(grey, 3000) << "no ship in the middle of the frame";
  fs::remove_all(d);
}

// The KVLCC2 drive scenario (full-scale tanker, wind from 300 with gusts, current toward 090):
// B twice (+4 m/s), V once (+15°: from 315), J once (+0.25 m/s), Shift+K once (−15°: to 075);
// the telemetry logs the new wind and current, and the screenshot shows the yellow wind arrow
// and the cyan current arrow in the Wind & current panel's compass.
TEST(DriveCli, WindAndCurrentKeysUnderXvfbChangeAndShowThem) {
  testing::Xvfb x("1024x768x24");
  ASSERT_TRUE(x.ok()) << "could not start Xvfb (installed by scripts/install-deps.sh)";
  ASSERT_EQ(sh("command -v xdotool >/dev/null"), 0) << "xdotool is not installed";
  const fs::path d = temp_dir("wind");
  const std::string csv = (d / "t.csv").string();
  const std::string scenario =
      std::string(SEAWAY_SOURCE_DIR) + "/assets/scenarios/kvlcc2_drive.json";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("DISPLAY", x.display().c_str(), 1);
    const std::string out = (d / "drive.log").string();
    std::freopen(out.c_str(), "w", stderr);
    ::execl(SEAWAY_BINARY, SEAWAY_BINARY, "drive", scenario.c_str(), "--size", "1000x700", "--msaa",
            "0", "--duration", "16", "--telemetry", csv.c_str(), "--screenshot",
            (d / "shot.png").c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  const std::string xd = "DISPLAY=" + x.display() + " xdotool ";
  const int found = sh("DISPLAY=" + x.display() +
                       " timeout 20 xdotool search --sync --name 'seaway drive' >/dev/null");
  if (found == 0) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    sh(xd + "search --name 'seaway drive' windowfocus >/dev/null 2>&1");
    sh(xd + "mousemove 500 450");
    sh(xd + "key b");
    sh(xd + "key b");
    sh(xd + "key v");
    sh(xd + "key j");
    sh(xd + "key shift+k");
    std::this_thread::sleep_for(std::chrono::seconds(6));
    sh(xd + "key F12");
  }
  int st = 0;
  for (int i = 0; i < 400 && ::waitpid(pid, &st, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (::waitpid(pid, &st, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    FAIL() << "seaway drive did not quit after --duration";
  }
  const std::string log = testing::slurp((d / "drive.log").string());
  ASSERT_EQ(found, 0) << "no 'seaway drive' window appeared: " << log;
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << log;
  const testing::CsvTable t = testing::read_csv(csv);
  ASSERT_GT(t.rows.size(), 5u) << log;
  const auto& first = t.rows.front();
  const auto& last = t.rows.back();
  EXPECT_EQ(t.text.back()[t.col("vessel")], "kvlcc2");
  EXPECT_NEAR(first[t.col("wind_from_deg")], 300.0, 1e-6);
  EXPECT_NEAR(last[t.col("wind_from_deg")], 315.0, 1e-6);
  EXPECT_NEAR(first[t.col("current_m_s")], 0.5, 1e-6);
  EXPECT_NEAR(last[t.col("current_m_s")], 0.75, 1e-6);
  EXPECT_NEAR(last[t.col("current_to_deg")], 75.0, 1e-6);
  EXPECT_GT(last[t.col("wind_m_s")], 10.0);  // 19 m/s mean, with gusts
  const fs::path shot = d / "shot_0001.png";
  ASSERT_TRUE(fs::exists(shot)) << log;
  const render::Image img = render::read_png(shot);
  int yellow = 0, cyan = 0;
  for (int y = 0; y < img.height; ++y)
    for (int xx = img.width / 2; xx < img.width; ++xx) {
      const render::Rgba c = img.at(xx, y);
      if (c.r > 220 && c.g > 190 && c.b < 90) ++yellow;
      if (c.r < 90 && c.g > 190 && c.b > 220) ++cyan;
    }
  EXPECT_GT(yellow, 60) << "no wind arrow";
  EXPECT_GT(cyan, 60) << "no current arrow";
  fs::remove_all(d);
}

}  // namespace
}  // namespace seaway
