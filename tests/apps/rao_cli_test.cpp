// ctest-labels: unit physics
// `seaway rao` end to end: closed-form check values through the CLI, outputs, shards and
// merge, the physics path on one case, --tolerance, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run.h"

namespace seaway {
namespace {

using testing::run_seaway;
namespace fs = std::filesystem;

std::string dir(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("rao_cli_" + name);
  fs::remove_all(p);
  return p.string();
}

TEST(RaoCli, ClosedFormCheckValuesFromParticulars) {
  const std::string out = dir("cf");
  const auto r = run_seaway(
      "rao --particulars L=100,B=20,T=6,CB=0.7 --no-physics --fn 0 "
      "--lambda-over-l 1,1.5,2,3 --out " +
      out + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 4u);
  const double want[] = {0.0, 0.438, 0.660, 0.842};  // shared/reference/README.md
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(j["cases"][i]["closed_form"]["heave"]["amp"].get<double>(), want[i], 0.0005);
  for (const char* f : {"cases.csv", "report.html", "run.json", "rao_heave.png", "rao_pitch.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const std::string html = testing::slurp(out + "/report.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("seaway_version"), std::string::npos);
}

TEST(RaoCli, ShardsMergeIntoTheFullSweep) {
  const std::string a = dir("s1"), b = dir("s2"), m = dir("merged"), full = dir("full");
  const std::string base =
      "rao --particulars L=100,B=20,T=6,CB=0.7 --no-physics --fn 0,0.2 --lambda-over-l 0.5:3:7 ";
  ASSERT_EQ(run_seaway(base + "--shard 1/2 --out " + a).code, 0);
  ASSERT_EQ(run_seaway(base + "--shard 2/2 --out " + b).code, 0);
  ASSERT_EQ(run_seaway(base + "--out " + full).code, 0);
  ASSERT_EQ(run_seaway("rao merge " + a + " " + b + " --out " + m).code, 0);
  EXPECT_EQ(testing::slurp(m + "/cases.csv"), testing::slurp(full + "/cases.csv"));
  const auto missing = run_seaway("rao merge " + a + " --out " + m);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("a shard is missing"), std::string::npos) << missing.err;
}

TEST(RaoCli, PhysicsOnOneCaseAgreesAndTolerance) {
  const std::string out = dir("phys");
  auto r = run_seaway("rao --hull wigley3 --fn 0 --lambda-over-l 2 --tolerance 0.03 --out " + out +
                      " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& c = j["cases"][0];
  EXPECT_TRUE(c["physics_diagnostics"]["converged"].get<bool>());
  EXPECT_NEAR(c["physics"]["heave"]["amp"].get<double>(), c["linear"]["heave"]["amp"].get<double>(),
              0.03 * c["linear"]["heave"]["amp"].get<double>());
  EXPECT_EQ(j["outside_tolerance"].get<int>(), 0);
  // an impossible tolerance exits 3
  r = run_seaway("rao --hull wigley3 --fn 0 --lambda-over-l 2 --tolerance 1e-9 --out " + out);
  EXPECT_EQ(r.code, 3) << r.err;
}

TEST(RaoCli, BadInputIsOneClearLine) {
  const std::string out = dir("bad");
  const std::string ref = ::testing::TempDir() + "/rao_cli_bad_ref.csv";
  std::ofstream(ref) << "dof,speed,heading\n";
  struct Case {
    std::string args;
    int code;
    const char* contains;
  };
  const Case cases[] = {
      {"rao --hull nope --no-physics", 1, "no bundled hull of that name"},
      {"rao --hull wigley3 --no-physics --lambda-over-l 0", 2, "--lambda-over-l: must be > 0"},
      {"rao --hull wigley3 --no-physics --steepness 0.2", 2, "steeper than breaking"},
      {"rao --hull wigley3 --no-physics --fn 0.9 --heading 0 --lambda-over-l 0.3", 2,
       "the ship outruns the waves"},
      {"rao --hull wigley3 --no-physics --reference " + ref, 1, "header must be"},
      {"rao --particulars L=100,B=20 --no-physics", 2, "T missing"},
      {"rao --particulars L=100,B=20,T=6,CB=0.7", 2, "add --no-physics"},
      {"rao --hull wigley3 --no-physics --shard 3/2", 2, "--shard"},
      {"rao --hull wigley3 --no-physics --lambda-over-l 1:2", 2, "START:STOP:COUNT"},
  };
  for (const auto& c : cases) {
    const auto r = run_seaway(c.args + " --out " + out);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_EQ(testing::count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.contains), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(fs::path(out) / "cases.csv"));
}

// --reference in the experiment format (docs/formats.md): points with their label on the
// per-case figure, the report's summary gives each model's mean absolute error at the points
// (model interpolated linearly in λ/L between cases); points outside the sweep are counted in a
// note and never compared. The closed-form heave values at λ/L 1.5, 2 (0.438, 0.660:
// shared/reference/README.md) offset by 0.1 must give an error of exactly 0.100.
TEST(RaoCli, ExperimentPointsAndTheirError) {
  const std::string out = dir("exp");
  const fs::path csv = fs::path(::testing::TempDir()) / "rao_cli_exp.csv";
  {
    std::ofstream f(csv);
    f << "# test points\n"
         "dof,fn,heading_deg,lambda_over_l,amplitude,phase_deg,label\n"
         "heave,0,180,1.5,0.538,,tank A\n"
         "heave,0,180,1.75,0.649,-10,tank A\n"
         "heave,0,180,2,0.560,,tank A\n"
         "heave,0,180,10,0.9,,tank A\n";
  }
  const auto r = run_seaway(
      "rao --particulars L=100,B=20,T=6,CB=0.7 --no-physics --fn 0 --lambda-over-l 1,1.5,2,3 "
      "--reference " +
      csv.string() + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("1 of 4 points"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "rao_case_fn0.00_mu180.png"));
  const std::string html = testing::slurp(out + "/report.html");
  EXPECT_NE(html.find("closed_form heave against tank A: mean absolute error 0.100 over 3 points"),
            std::string::npos)
      << html.substr(0, 3000);
  EXPECT_NE(html.find("<b>tank A</b> = experiment points"), std::string::npos);
}

TEST(RaoCli, BadExperimentFileIsOneLine) {
  const fs::path csv = fs::path(::testing::TempDir()) / "rao_cli_exp_bad.csv";
  for (const std::string& text : {std::string("dof,lambda_over_l,amp\nheave,1,0.5\n"),
                                  std::string("dof,lambda_over_l,amplitude\nheave,1,x\n"),
                                  std::string("dof,lambda_over_l,amplitude\nsurge,1,0.5\n"),
                                  std::string("dof,lambda_over_l,amplitude\nheave,-1,0.5\n")}) {
    {
      std::ofstream f(csv);
      f << text;
    }
    const auto r = run_seaway(
        "rao --particulars L=100,B=20,T=6,CB=0.7 --no-physics --fn 0 --lambda-over-l 1,2 "
        "--reference " +
        csv.string() + " --out " + dir("exp_bad"));
    EXPECT_NE(r.code, 0) << text;
    EXPECT_NE(r.err.find(csv.filename().string()), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace seaway
