// ctest-labels: unit
// `seaway drive --telemetry` (apps/drive_telemetry.h): the file exists with its header as soon
// as the log is opened, rows reach the disk whole at each flush (not only at exit), an
// unwritable path is one clear error at open, and discard() leaves nothing behind.
#include "apps/drive_telemetry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "tests/support/run.h"
#include "tests/support/scratch.h"

namespace seaway::apps {
namespace {

namespace fs = std::filesystem;

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TelemetrySample sample(double t) {
  TelemetrySample s;
  s.t_s = t;
  s.vessel = "ship";
  s.speed_m_s = 3.5;
  return s;
}

TEST(DriveTelemetry, HeaderAtOpenRowsWholeAtEachFlush) {
  const fs::path d = testing::scratch_dir("drive_telemetry_stream");
  const fs::path p = d / "t.csv";
  {
    TelemetryLog log(p, 1e9);  // no flush by time: only explicit ones
    std::string text = testing::slurp(p.string());
    EXPECT_EQ(text, "run," + telemetry_csv_header());  // on disk before any row
    log.append(1, sample(0.0));
    log.append(1, sample(0.1));
    EXPECT_EQ(lines(testing::slurp(p.string())), 1);  // buffered
    log.flush();
    text = testing::slurp(p.string());
    EXPECT_EQ(lines(text), 3);
    EXPECT_EQ(text.back(), '\n');  // whole rows only
    EXPECT_NE(text.find("\n1," + telemetry_csv_row(sample(0.1))), std::string::npos);
    log.append(2, sample(0.0));
    log.close();
    EXPECT_EQ(lines(testing::slurp(p.string())), 4);
    EXPECT_EQ(log.rows(), 3u);
  }
  {
    TelemetryLog log(p, 0.0);  // a flush due at every row: each is on disk at once
    for (int i = 0; i < 5; ++i) {
      log.append(1, sample(0.1 * i));
      EXPECT_EQ(lines(testing::slurp(p.string())), 2 + i);
    }
  }  // the destructor closes
  fs::remove_all(d);
}

TEST(DriveTelemetry, UnwritablePathsFailAtOpenWithOneLine) {
  const fs::path d = testing::scratch_dir("drive_telemetry_bad");
  for (const fs::path& p : {d / "no_such_dir" / "t.csv", d, fs::path("/sys/seaway_t.csv")}) {
    try {
      TelemetryLog log(p);
      FAIL() << "opened " << p;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("drive: --telemetry: cannot write '" + p.string() + "': ", 0), 0u) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  EXPECT_THROW(TelemetryLog(fs::path("")), UsageError);
  fs::remove_all(d);
}

TEST(DriveTelemetry, DiscardRemovesTheFile) {
  const fs::path d = testing::scratch_dir("drive_telemetry_discard");
  TelemetryLog log(d / "t.csv");
  EXPECT_TRUE(fs::exists(d / "t.csv"));
  log.discard();
  EXPECT_FALSE(fs::exists(d / "t.csv"));
  log.close();  // harmless after discard
  fs::remove_all(d);
}

}  // namespace
}  // namespace seaway::apps
