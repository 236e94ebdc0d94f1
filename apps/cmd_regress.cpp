// seaway regress: the unattended physics regression suite. Runs the `expect` sections of
// scenario files in parallel (sim/runner.h), prints a table (scenario, metric, expected,
// got, tolerance, pass/fail), writes JUnit XML (--junit) and an HTML report (--html), both
// atomically. A scenario that cannot be read or whose run stops (non-finite state) fails with
// its one-line message; the others go on. Exit 0 all passed, 1 any failure, 2 usage.
// Default catalogue: assets/scenarios/regress/. Adding a scenario: docs/regress.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/progress.h"
#include "buoyancy/hull.h"
#include "config/scenario_json.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/golden.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;

struct Row {
  std::string metric;               // "vessel.metric", or "golden:vessel.column:l2"
  std::string expected, tolerance;  // as shown: "0.5" / "≤ 0.08"; "0.02" / "-"
  double got = 0.0;
  bool pass = false;
};

struct Outcome {
  std::string file, name;
  bool ok = false;    // loaded and ran to the end
  std::string error;  // one line when !ok
  std::vector<Row> rows;
  double wall_s = 0.0;
  bool pass() const {
    return ok && !rows.empty() &&
           std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.pass; });
  }
};

std::vector<std::string> collect(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  std::vector<std::string> inputs = args;
  if (inputs.empty()) inputs.push_back((buoyancy::asset_dir() / "scenarios" / "regress").string());
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> dir;
      for (const auto& e : fs::directory_iterator(in, ec))
        if (e.is_regular_file() && e.path().extension() == ".json")
          dir.push_back(e.path().string());
      if (ec) throw Error(in + ": cannot list the directory: " + ec.message());
      std::sort(dir.begin(), dir.end());
      if (dir.empty()) throw UsageError("regress: " + in + ": no *.json scenario files");
      files.insert(files.end(), dir.begin(), dir.end());
    } else {
      files.push_back(in);  // a missing file fails its own scenario
    }
  }
  return files;
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string fmt(double x);

// "≤ 1e-06" for a golden tolerance (one-sided: the difference must not exceed it)
sim::Expectation golden_bound(double tol) {
  sim::Expectation e;
  e.one_sided = true;
  e.max = tol;
  return e;
}

void golden_rows(const sim::GoldenSpec& g, const std::vector<sim::ChannelDiff>& diffs,
                 std::vector<Row>& rows) {
  for (std::size_t c = 0; c < g.channels.size(); ++c) {
    const auto& ch = g.channels[c];
    const auto& d = diffs[c];
    if (ch.l2) {
      const sim::Expectation e = golden_bound(*ch.l2);
      rows.push_back({"golden:" + ch.name + ":l2", e.expected_text(), "-", d.l2, e.holds(d.l2)});
    }
    if (ch.linf) {
      const sim::Expectation e = golden_bound(*ch.linf);
      rows.push_back(
          {"golden:" + ch.name + ":linf", e.expected_text(), "-", d.linf, e.holds(d.linf)});
    }
  }
}

std::vector<std::string> channel_names(const sim::GoldenSpec& g) {
  std::vector<std::string> n;
  for (const auto& ch : g.channels) n.push_back(ch.name);
  return n;
}

Outcome run_one(const std::string& file) {
  Outcome o;
  o.file = file;
  o.name = fs::path(file).stem().string();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const sim::Scenario s = config::load_scenario(file);
    if (!s.name.empty()) o.name = s.name;
    if (s.expect.empty() && !s.golden)
      throw Error(file + ": no `expect` section: nothing to check");
    const sim::RunResult r = sim::run_scenario(s);
    if (!r.ok) throw Error(file + ": run stopped: " + r.error);
    o.ok = true;
    for (const auto& e : r.expectations)
      o.rows.push_back({e.expected.vessel + "." + e.expected.metric, e.expected.expected_text(),
                        e.expected.tolerance_text(), e.actual, e.pass});
    if (s.golden) {
      const std::string where = file + ": golden.file: " + s.golden->file_as_given;
      if (!fs::exists(s.golden->file))
        throw Error(where + ": no such golden file: create it with `seaway regress " +
                    "--update-golden " + file + "` (and check the trajectory before committing)");
      const sim::Channels golden = sim::read_channels_csv(s.golden->file);
      golden_rows(*s.golden,
                  sim::compare_channels(golden, r.golden_channels, channel_names(*s.golden), where),
                  o.rows);
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.error = one_line(e.what());
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

// --update-golden: runs the scenario and rewrites its golden file (atomically); the report
// says per channel how far the new trajectory lies from the old file (l2, linf as compared).
struct Update {
  std::string file, name;
  bool ok = false, skipped = false;
  std::string error;
  std::vector<std::string> lines;
};

Update update_one(const std::string& file) {
  Update u;
  u.file = file;
  u.name = fs::path(file).stem().string();
  try {
    const sim::Scenario s = config::load_scenario(file);
    if (!s.name.empty()) u.name = s.name;
    if (!s.golden) {
      u.ok = u.skipped = true;
      return u;
    }
    const sim::RunResult r = sim::run_scenario(s);
    if (!r.ok) throw Error(file + ": run stopped: " + r.error);
    const std::vector<std::string> names = channel_names(*s.golden);
    std::vector<sim::ChannelDiff> diffs;
    std::string old_state = "created";
    if (fs::exists(s.golden->file)) {
      try {
        diffs = sim::compare_channels(sim::read_channels_csv(s.golden->file), r.golden_channels,
                                      names, s.golden->file.string());
        old_state = "updated";
      } catch (const std::exception& e) {
        old_state = "replaced (the old file could not be compared: " + one_line(e.what()) + ")";
      }
    }
    fs::create_directories(s.golden->file.parent_path());
    write_file_atomic(s.golden->file, sim::channels_csv(r.golden_channels));
    u.lines.push_back(s.golden->file.string() + ": " + old_state + ", " +
                      std::to_string(r.golden_channels.rows()) + " rows");
    for (std::size_t c = 0; c < s.golden->channels.size(); ++c) {
      const auto& ch = s.golden->channels[c];
      std::string line = "  " + ch.name + ": ";
      if (diffs.empty()) {
        line += "new";
      } else {
        line += "moved l2 " + fmt(diffs[c].l2) + ", linf " + fmt(diffs[c].linf) +
                " (old file vs new run; tolerance l2 " + (ch.l2 ? fmt(*ch.l2) : "-") + ", linf " +
                (ch.linf ? fmt(*ch.linf) : "-") + "; now 0, 0)";
      }
      u.lines.push_back(line);
    }
    u.ok = true;
  } catch (const std::exception& e) {
    u.ok = false;
    u.error = one_line(e.what());
  }
  return u;
}

// display width of UTF-8 text (code points; "≤" is one column)
std::size_t width_of(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}
std::string pad_left(const std::string& s, std::size_t w) {
  const std::size_t n = width_of(s);
  return n >= w ? s : std::string(w - n, ' ') + s;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fmt(double x) {
  if (std::isnan(x)) return "NaN";
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string junit(const std::vector<Outcome>& all, double wall, const std::string& note = "") {
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const auto& o : all) {
    if (!o.ok) {
      ++tests;
      ++errors;
    }
    tests += o.rows.size();
    for (const auto& r : o.rows) failures += r.pass ? 0 : 1;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"seaway regress\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << fmt(wall) << "\">\n";
  if (!note.empty())
    x << "  <properties><property name=\"status\" value=\"" << xml_escape(note)
      << "\"/></properties>\n";
  for (const auto& o : all) {
    const std::size_t n = o.rows.size() + (o.ok ? 0 : 1);
    std::size_t f = 0;
    for (const auto& r : o.rows) f += r.pass ? 0 : 1;
    x << "  <testsuite name=\"" << xml_escape(o.name) << "\" tests=\"" << n << "\" failures=\"" << f
      << "\" errors=\"" << (o.ok ? 0 : 1) << "\" time=\"" << fmt(o.wall_s) << "\" file=\""
      << xml_escape(o.file) << "\">\n";
    if (!o.ok) {
      x << "    <testcase classname=\"" << xml_escape(o.name) << "\" name=\"load_and_run\">\n"
        << "      <error message=\"" << xml_escape(o.error) << "\"/>\n"
        << "    </testcase>\n";
    }
    for (const auto& r : o.rows) {
      x << "    <testcase classname=\"" << xml_escape(o.name) << "\" name=\""
        << xml_escape(r.metric) << "\"";
      if (r.pass) {
        x << "/>\n";
      } else {
        x << ">\n      <failure message=\""
          << xml_escape("expected " + r.expected +
                        (r.tolerance == "-" ? std::string() : " +- " + r.tolerance) + ", got " +
                        fmt(r.got))
          << "\"/>\n    </testcase>\n";
      }
    }
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

std::string html(const std::vector<Outcome>& all, double wall, std::size_t passed,
                 const std::string& note = "") {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>seaway regress</title>\n"
    << "<style>body{font-family:sans-serif}table{border-collapse:collapse}"
       "td,th{border:1px solid #999;padding:2px 8px;text-align:left}"
       ".pass{background:#cfc}.fail{background:#fcc}</style></head><body>\n"
    << "<h1>seaway regress</h1>\n<p>" << passed << " of " << all.size() << " scenarios passed in "
    << fmt(wall) << " s.</p>\n"
    << (note.empty() ? std::string() : "<p><b>" + xml_escape(note) + "</b></p>\n")
    << "<table><tr><th>scenario</th><th>metric</th><th>expected</th><th>got</th>"
       "<th>tolerance</th><th>result</th></tr>\n";
  for (const auto& o : all) {
    if (!o.ok) {
      h << "<tr class=\"fail\"><td>" << xml_escape(o.name) << "</td><td colspan=\"4\">"
        << xml_escape(o.error) << "</td><td>ERROR</td></tr>\n";
    }
    for (const auto& r : o.rows)
      h << "<tr class=\"" << (r.pass ? "pass" : "fail") << "\"><td>" << xml_escape(o.name)
        << "</td><td>" << xml_escape(r.metric) << "</td><td>" << xml_escape(r.expected)
        << "</td><td>" << fmt(r.got) << "</td><td>" << xml_escape(r.tolerance) << "</td><td>"
        << (r.pass ? "pass" : "FAIL") << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

nlohmann::json to_json(const Outcome& o) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : o.rows)
    rows.push_back({{"metric", r.metric},
                    {"expected", r.expected},
                    {"tolerance", r.tolerance},
                    {"got", std::isfinite(r.got) ? nlohmann::json(r.got) : nlohmann::json()},
                    {"pass", r.pass}});
  nlohmann::json j = {{"file", o.file},   {"name", o.name},     {"ok", o.ok},
                      {"pass", o.pass()}, {"wall_s", o.wall_s}, {"checks", rows}};
  if (!o.ok) j["error"] = o.error;
  return j;
}

Outcome outcome_from_json(const nlohmann::json& j) {
  Outcome o;
  o.file = j.at("file").get<std::string>();
  o.name = j.at("name").get<std::string>();
  o.ok = j.at("ok").get<bool>();
  o.error = j.value("error", std::string());
  o.wall_s = j.value("wall_s", 0.0);
  for (const auto& r : j.at("checks"))
    o.rows.push_back({r.at("metric").get<std::string>(), r.at("expected").get<std::string>(),
                      r.at("tolerance").get<std::string>(),
                      r.at("got").is_number() ? r.at("got").get<double>() : NAN,
                      r.at("pass").get<bool>()});
  return o;
}

std::size_t count_passed(const std::vector<Outcome>& all) {
  std::size_t n = 0;
  for (const auto& o : all) n += o.pass() ? 1 : 0;
  return n;
}

nlohmann::json results_json(const std::vector<Outcome>& all, double wall, int total,
                            const std::string& shard, bool incomplete) {
  nlohmann::json sc = nlohmann::json::array();
  for (const auto& o : all) sc.push_back(to_json(o));
  nlohmann::json j = {{"tool", "seaway regress"},
                      {"passed", count_passed(all)},
                      {"scenarios_run", all.size()},
                      {"scenarios_total", total},
                      {"wall_s", wall},
                      {"scenarios", sc}};
  if (!shard.empty()) j["shard"] = shard;
  if (incomplete) j["incomplete"] = true;
  return j;
}

void print_table(const std::vector<Outcome>& all) {
  std::size_t width = 8, mwidth = 6, ewidth = 12;
  for (const auto& o : all) {
    width = std::max(width, o.name.size());
    for (const auto& r : o.rows) {
      mwidth = std::max(mwidth, r.metric.size());
      ewidth = std::max(ewidth, width_of(r.expected));
    }
  }
  const int w = static_cast<int>(width), mw = static_cast<int>(mwidth);
  std::printf("%-*s  %-*s  %s  %12s  %10s  %s\n", w, "scenario", mw, "metric",
              pad_left("expected", ewidth).c_str(), "got", "tolerance", "result");
  for (const auto& o : all) {
    if (!o.ok)
      std::printf("%-*s  %-*s  %s\n", w, o.name.c_str(), mw, "-", ("ERROR " + o.error).c_str());
    for (const auto& r : o.rows)
      std::printf("%-*s  %-*s  %s  %12s  %s  %s\n", w, o.name.c_str(), mw, r.metric.c_str(),
                  pad_left(r.expected, ewidth).c_str(), fmt(r.got).c_str(),
                  pad_left(r.tolerance, 10).c_str(), r.pass ? "pass" : "FAIL");
  }
}

struct ShardSpec {
  int k = 1, n = 1;
};

ShardSpec parse_shard_spec(const std::string& s) {
  ShardSpec sh;
  const auto slash = s.find('/');
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < s.size() &&
            s.find_first_not_of("0123456789/") == std::string::npos &&
            s.find('/', slash + 1) == std::string::npos && s.size() < 12;
  if (ok) {
    sh.k = std::stoi(s.substr(0, slash));
    sh.n = std::stoi(s.substr(slash + 1));
    ok = sh.n >= 1 && sh.k >= 1 && sh.k <= sh.n;
  }
  if (!ok)
    throw UsageError("regress: --shard: expected K/N with 1 ≤ K ≤ N (e.g. 2/8), got '" + s + "'");
  return sh;
}

// seaway regress merge: joins the JSON results of shards (each `--json` or `--results`)
int cmd_regress_merge(const std::vector<std::string>& args) {
  ArgParser a("regress merge", "RESULTS.json... [--junit FILE] [--html FILE] [--json]",
              "Joins the JSON results of the shards of a suite (each run with --shard K/N and\n"
              "--results FILE or --json) into one table, JUnit XML and HTML report. Exit 0 when\n"
              "every scenario of every shard passed, 1 otherwise (also when a shard is missing\n"
              "or incomplete).");
  a.positional("RESULTS.json...", "JSON results of the shards")
      .option("junit", "FILE", "write a JUnit XML report")
      .option("html", "FILE", "write an HTML report")
      .flag("json", "print the merged JSON document on stdout");
  if (!a.parse(args)) return 0;
  if (a.positionals().empty()) throw UsageError("regress merge: give the shards' JSON results");
  if (a.given("junit")) check_output_file(a.str("junit"), "regress merge: --junit");
  if (a.given("html")) check_output_file(a.str("html"), "regress merge: --html");
  std::vector<Outcome> all;
  double wall = 0.0;
  int total = -1;
  bool incomplete = false;
  std::vector<std::string> seen;
  for (const auto& f : a.positionals()) {
    check_input_file(f, "regress merge");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(f));
      if (j.value("tool", std::string()) != "seaway regress")
        throw Error(f + ": not a seaway regress result (tool: \"seaway regress\")");
      incomplete = incomplete || j.value("incomplete", false);
      wall = std::max(wall, j.value("wall_s", 0.0));
      total = j.value("scenarios_total", -1);
      for (const auto& sc : j.at("scenarios")) {
        Outcome o = outcome_from_json(sc);
        if (std::find(seen.begin(), seen.end(), o.file) != seen.end())
          throw Error(f + ": scenario " + o.file + " appears in two shards");
        seen.push_back(o.file);
        all.push_back(o);
      }
    } catch (const nlohmann::json::exception& e) {
      throw Error(f + ": invalid regress results: " + one_line(e.what()));
    }
  }
  std::sort(all.begin(), all.end(),
            [](const Outcome& x, const Outcome& y) { return x.file < y.file; });
  std::string note;
  if (incomplete) note = "INCOMPLETE: a shard was interrupted";
  if (total >= 0 && static_cast<int>(all.size()) < total && note.empty())
    note = "INCOMPLETE: " + std::to_string(all.size()) + " of " + std::to_string(total) +
           " scenarios present; a shard is missing";
  const std::size_t passed = count_passed(all);
  if (a.given("junit")) write_file_atomic(a.str("junit"), junit(all, wall, note));
  if (a.given("html")) write_file_atomic(a.str("html"), html(all, wall, passed, note));
  if (a.flag_set("json")) {
    std::printf("%s\n", results_json(all, wall, total, "", !note.empty()).dump(2).c_str());
  } else {
    print_table(all);
    std::printf("%zu of %zu scenarios passed (merged from %zu results)\n", passed, all.size(),
                a.positionals().size());
    if (!note.empty()) std::printf("%s\n", note.c_str());
  }
  return passed == all.size() && note.empty() ? 0 : 1;
}

}  // namespace

int cmd_regress(const std::vector<std::string>& args) {
  ArgParser a("regress", "[DIR|FILES...] [--jobs N] [--junit FILE] [--html FILE] [--update-golden]",
              "Runs the `expect` sections of scenario files in parallel and prints a table\n"
              "(scenario, metric, expected, got, tolerance, pass/fail). DIR runs every *.json\n"
              "in it; the default is the bundled catalogue assets/scenarios/regress/. A bad\n"
              "scenario file fails that scenario with its one-line message and the suite goes\n"
              "on. Exit 0 when everything passed, 1 otherwise. --update-golden rewrites the\n"
              "golden trajectory files of the given scenarios instead and reports what moved.\n"
              "Adding a scenario: docs/regress.md.");
  if (!args.empty() && args[0] == "merge") return cmd_regress_merge({args.begin() + 1, args.end()});
  a.positional("DIR|FILES", "scenario directories or files")
      .option("jobs", "N", "scenarios run at once (default: hardware threads)")
      .option("junit", "FILE", "write a JUnit XML report (rewritten as each scenario finishes)")
      .option("html", "FILE", "write an HTML report (rewritten as each scenario finishes)")
      .option("results", "FILE", "write the JSON results (for `seaway regress merge`)")
      .option("shard", "K/N", "run the K-th of N shares of the scenarios (merge: regress merge)")
      .flag("json", "print one JSON document on stdout instead of the table")
      .flag("quiet", "no progress on stderr")
      .flag("update-golden",
            "rewrite the golden files of the scenarios (their `golden` sections) from a new run");
  if (!a.parse(args)) return 0;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  if (a.given("jobs")) {
    const int j = a.integer("jobs");
    if (j < 1) throw UsageError("regress: --jobs: must be >= 1");
    jobs = static_cast<unsigned>(j);
  }
  std::vector<std::string> files = collect(a.positionals());
  const int total_files = static_cast<int>(files.size());
  if (a.given("shard")) {
    const ShardSpec sh = parse_shard_spec(a.str("shard"));
    std::vector<std::string> mine;
    for (std::size_t i = 0; i < files.size(); ++i)
      if (static_cast<int>(i % sh.n) == sh.k - 1) mine.push_back(files[i]);
    files = mine;
  }
  if (a.flag_set("update-golden")) {
    if (a.given("junit") || a.given("html") || a.given("results"))
      throw UsageError(
          "regress: --update-golden writes no reports (drop --junit, --html, --results)");
    std::vector<Update> ups(files.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t i = next++; i < files.size(); i = next++) ups[i] = update_one(files[i]);
    };
    {
      std::vector<std::jthread> pool;
      const unsigned n = std::min<unsigned>(jobs, static_cast<unsigned>(files.size()));
      for (unsigned k = 1; k < n; ++k) pool.emplace_back(worker);
      worker();
    }
    std::size_t updated = 0, failed = 0;
    for (const auto& u : ups) {
      if (u.skipped) continue;
      if (!u.ok) {
        ++failed;
        std::printf("%s: ERROR %s\n", u.name.c_str(), u.error.c_str());
        continue;
      }
      ++updated;
      std::printf("%s: golden %s\n", u.name.c_str(), u.lines[0].c_str());
      for (std::size_t k = 1; k < u.lines.size(); ++k) std::printf("%s\n", u.lines[k].c_str());
    }
    std::printf("%zu golden files written, %zu failed, %zu scenarios without a golden section\n",
                updated, failed, files.size() - updated - failed);
    return failed == 0 ? 0 : 1;
  }
  for (const char* opt : {"junit", "html", "results"})
    if (a.given(opt)) check_output_file(a.str(opt), std::string("regress: --") + opt);
  std::vector<Outcome> all(files.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::string shard = a.given("shard") ? a.str("shard") : std::string();
  // reports are rewritten (atomically) as each scenario finishes, and on SIGINT/SIGTERM they
  // are finished with the scenarios done, marked incomplete (exit 130/143)
  std::vector<std::size_t> done;  // indices of the finished scenarios
  auto write_reports = [&](const std::string& note) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto idx = done;
    std::sort(idx.begin(), idx.end());
    std::vector<Outcome> sorted;
    for (std::size_t i : idx) sorted.push_back(all[i]);
    const std::size_t passed = count_passed(sorted);
    if (a.given("junit")) write_file_atomic(a.str("junit"), junit(sorted, wall, note));
    if (a.given("html")) write_file_atomic(a.str("html"), html(sorted, wall, passed, note));
    if (a.given("results"))
      write_file_atomic(
          a.str("results"),
          results_json(sorted, wall, total_files, shard, !note.empty()).dump(2) + "\n");
  };
  install_interrupt_handlers();
  Progress progress("regress", "scenarios", files.size(), a.flag_set("quiet"));
  const int sig = run_items(
      files.size(), jobs, [&](std::size_t i) { all[i] = run_one(files[i]); },
      [&](std::size_t i) {
        done.push_back(i);
        progress.done(all[i].name + (all[i].pass() ? ": pass" : ": FAIL"));
        if (done.size() < files.size())
          write_reports("INCOMPLETE: running, " + std::to_string(done.size()) + " of " +
                        std::to_string(files.size()) + " done");
      });
  progress.finish();
  if (sig != 0) {
    const std::string note = "INCOMPLETE: interrupted (signal " + std::to_string(sig) + ") after " +
                             std::to_string(done.size()) + " of " + std::to_string(files.size()) +
                             " scenarios";
    write_reports(note);
    std::fprintf(stderr, "seaway: regress: %s\n", note.c_str());
    exit_interrupted(sig);
  }
  write_reports("");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t passed = count_passed(all);
  if (a.flag_set("json")) {
    std::printf("%s\n", results_json(all, wall, total_files, shard, false).dump(2).c_str());
  } else {
    print_table(all);
    std::printf("%zu of %zu scenarios passed (%.1f s wall, %u jobs)\n", passed, all.size(), wall,
                jobs);
  }
  return passed == all.size() ? 0 : 1;
}

}  // namespace seaway::apps
