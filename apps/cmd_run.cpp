// seaway run: runs a scenario file headless (sim/runner.h), writing the recording and the
// summary into --out DIR. Progress bar (simulated time, real-time factor) on stderr when it is
// a terminal, none otherwise. --json prints the summary on stdout. Exit 0 ok, 1 failure (bad
// scenario, non-finite state), 2 usage.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/net_flags.h"
#include "apps/progress.h"
#include "config/scenario_json.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "engine/plausibility.h"
#include "sim/metrics.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace seaway::apps {

namespace {

// On a terminal: a bar redrawn in place, with the real-time factor and the time left
void progress_bar(double t, double duration, double wall) {
  const int width = 30;
  const double f = duration > 0 ? std::min(1.0, t / duration) : 1.0;
  const int filled = static_cast<int>(f * width);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = 0;
  const double left = f > 0 ? wall * (1.0 - f) / f : 0.0;
  std::fprintf(stderr, "\r[%s] %7.1f / %.1f s  %6.1fx real time, ~%.0f s left ", bar, t, duration,
               wall > 0 ? t / wall : 0.0, left);
  std::fflush(stderr);
}

// Not a terminal (CI logs): one line at each tenth of the simulated duration
struct ProgressLines {
  int last_tenth = 0;
  void operator()(double t, double duration, double wall) {
    const double f = duration > 0 ? std::min(1.0, t / duration) : 1.0;
    const int tenth = static_cast<int>(std::floor(f * 10.0 + 1e-9));
    if (tenth <= last_tenth) return;
    last_tenth = tenth;
    std::fprintf(stderr, "run: %3d%% (%.1f / %.1f s simulated), %.1f s elapsed, ~%.0f s left\n",
                 10 * tenth, t, duration, wall, f > 0 ? wall * (1.0 - f) / f : 0.0);
    std::fflush(stderr);
  }
};

// Mean wall time per step of each stage (engine/step.h), on stderr when --json is given
void print_profile(const sim::RunResult& r, bool json) {
  FILE* out = json ? stderr : stdout;
  const double n = r.steps > 0 ? double(r.steps) : 1.0;
  const engine::StepProfile& p = r.profile;
  const std::pair<const char*, double> rows[] = {{"sample_waves", p.sample_waves_s},
                                                 {"clip_panels", p.clip_panels_s},
                                                 {"integrate_panels", p.integrate_panels_s},
                                                 {"actuators", p.actuators_s},
                                                 {"force_elements", p.force_elements_s},
                                                 {"added_mass", p.added_mass_s},
                                                 {"bullet", p.bullet_s},
                                                 {"check_state", p.check_state_s},
                                                 {"step", p.step_s}};
  std::fprintf(out, "profile (mean per step over %lld steps; stages 1-6 summed over vessels):\n",
               r.steps);
  auto row = [&](const char* name, double s, const char* indent) {
    std::fprintf(out, "%s%-*s %9.2f us %6.1f %%\n", indent, 18 - int(std::strlen(indent)), name,
                 1e6 * s / n, p.step_s > 0 ? 100.0 * s / p.step_s : 0.0);
  };
  for (const auto& [name, s] : rows) {
    row(name, s, "  ");
    if (std::strcmp(name, "force_elements") != 0) continue;
    // one row per force element (by name, summed over the vessels that have it)
    for (int k = 0; k < p.element_count; ++k)
      row(p.elements[std::size_t(k)].name, p.elements[std::size_t(k)].seconds, "    ");
  }
}

// Partial recordings of runs that were killed (SIGKILL, a crash): the temporary
// ".<name>.tmp<pid>" files of core/atomic_file.h whose process is gone. Each is renamed to
// "<stem>.partial-<pid><ext>" and said on stderr; returns how many.
int recover_partials(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  static const std::regex tmp_re(R"(^\.(.+)\.tmp([0-9]+)$)");
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(name, m, tmp_re)) continue;
    const long pid = std::stol(m[2].str());
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;  // still running
    const fs::path target(m[1].str());
    const fs::path dest =
        dir / (target.stem().string() + ".partial-" + m[2].str() + target.extension().string());
    std::size_t rows = 0;
    try {
      const std::string text = read_file(e.path());
      for (char c : text) rows += c == '\n';
      if (rows > 0) --rows;  // the header
    } catch (const Error&) {
    }
    fs::rename(e.path(), dest, ec);
    std::fprintf(stderr,
                 "seaway: note: run: %s: partial rows of a run that was killed (pid %ld): %zu "
                 "rows, now %s\n",
                 e.path().string().c_str(), pid, rows, (ec ? e.path() : dest).string().c_str());
    ++n;
  }
  return n;
}

}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  ArgParser a("run", "SCENARIO.json --out DIR [--json] [--duration S] [--profile] [--threads N]",
              "Runs a scenario headless: world (sea, depth, duration, step), vessels (hull,\n"
              "initial pose and speed, controls, schedule or manoeuvre), and writes the CSV\n"
              "recording and summary.json into DIR (created if missing). SCENARIO is a file or\n"
              "a bundled name (assets/scenarios/*.json or assets/scenarios/regress/*.json, e.g.\n"
              "ship120_turning_circle). Prints the metrics and the `expect` checks; a\n"
              "progress bar when stderr is a terminal, else a line per tenth (--quiet: none). Exit "
              "1 when an `expect` check fails (not\n"
              "with --duration); SIGINT/SIGTERM keep the recording, mark the summary\n"
              "\"interrupted\" and exit 130/143; --recover DIR names a killed run's rows.\n"
              "Format: docs/engine.md.");
  a.positional("SCENARIO", "scenario file or bundled scenario name")
      .option("out", "DIR", "output directory for the recording and summary")
      .option("duration", "S", "override world.duration_s [s]")
      .option("threads", "N", "vessels' force stages on N threads (default 1; same results)")
      .flag("profile", "print the mean time per step of each stage of the step")
      .option("recover", "DIR",
              "only look in DIR for partial recordings of killed runs and name them")
      .flag("json", "print the summary JSON on stdout")
      .flag("list-metrics", "print every metric an `expect` may name (unit, vessels, meaning)")
      .flag("quiet", "no progress (neither the bar on a terminal nor the lines otherwise)")
      .flag("no-progress", "the same as --quiet");
  declare_net_flags(a);  // --dis, --nmea, ... (docs/interop.md)
  if (!a.parse(args)) return 0;
  if (a.flag_set("list-metrics")) {
    static const char* const scope[] = {
        "every vessel", "any manoeuvre",           "turning circle",           "zig-zag",
        "stopping",     "restrained, regular sea", "restrained, irregular sea"};
    std::printf("%-26s %-5s %-26s %s\n", "metric", "unit", "vessels", "meaning");
    for (const sim::MetricDef& m : sim::metric_table())
      std::printf("%-26s %-5s %-26s %s\n", m.name, m.unit, scope[static_cast<int>(m.scope)],
                  m.description);
    return 0;
  }
  if (a.given("recover")) {
    const std::string dir = a.str("recover");
    if (!std::filesystem::is_directory(dir))
      throw Error("run: --recover: " + dir + ": no such directory");
    const int n = recover_partials(dir);
    std::printf("%d partial recording(s) found in %s\n", n, dir.c_str());
    return 0;
  }
  if (a.positionals().size() != 1)
    throw UsageError("run: expected one scenario file (seaway run SCENARIO.json --out DIR)");
  if (!a.given("out")) throw UsageError("run: --out DIR is required");
  double duration = 0.0;
  if (a.given("duration")) {
    duration = a.number("duration");
    if (!(duration > 0.0)) throw UsageError("run: --duration: must be > 0");
  }
  const sim::Scenario s = config::load_scenario(a.positionals()[0]);
  for (const auto& v : s.vessels)
    for (const auto& w : v.hull->warnings) std::fprintf(stderr, "seaway: warning: %s\n", w.c_str());
  // the scenario's sea, built once for the checks, the network traffic and the run
  const std::shared_ptr<const ocean::WaveField> field = sim::scenario_wave_field(s);
  for (const auto& w : sim::time_step_warnings(s, *field))
    std::fprintf(stderr, "seaway: warning: %s\n", w.c_str());
  if (!s.traffic.empty())
    std::fprintf(stderr,
                 "seaway: note: %s: %zu RAO-driven vessel(s) (model \"rao\") are traffic for "
                 "seaway drive and snapshot; run simulates the %zu physics vessel(s) only\n",
                 s.file.c_str(), s.traffic.size(), s.vessels.size());
  const std::filesystem::path out = a.str("out");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw Error(out.string() + ": cannot create the output directory" +
                (ec ? ": " + ec.message() : std::string()));

  const std::unique_ptr<NetOut> net = NetOut::from_args(a, s, field);
  recover_partials(out);  // what a killed earlier run left here
  if (s.outputs.recording.empty())
    std::fprintf(stderr,
                 "seaway: note: run: %s: outputs.recording is empty: nothing will be recorded\n",
                 s.file.c_str());

  sim::RunOptions ro;
  ro.field = field;
  ro.out_dir = out;
  ro.duration_s = duration;
  if (a.given("threads")) {
    const double n = a.number("threads");
    if (!(n >= 1 && n <= 256 && n == std::floor(n)))
      throw UsageError("run: --threads: must be a whole number in [1, 256]");
    ro.threads = static_cast<unsigned>(n);
  }
  // SIGINT/SIGTERM end the run at the next step: the recording is committed under its final
  // name and the summary is marked "interrupted": true (exit 130/143)
  install_interrupt_handlers();
  ro.on_step = [&net](const engine::World& w) {
    if (net) net->step(w);
    return interrupt_signal() == 0;
  };
  const bool quiet = a.flag_set("quiet") || a.flag_set("no-progress");
  const bool tty = ::isatty(STDERR_FILENO) && !quiet;
  if (tty)
    ro.progress = progress_bar;
  else if (!quiet)
    ro.progress = ProgressLines{};
  const sim::RunResult r = sim::run_scenario(s, ro);
  if (tty) std::fprintf(stderr, "\n");
  const int sig = interrupt_signal();
  if ((net || sig != 0) && !r.summary.empty()) {
    auto j = nlohmann::json::parse(read_file(r.summary));
    if (net) j["net"] = net->summary_json();  // the PDU and sentence counts join summary.json
    if (sig != 0) {
      j["interrupted"] = true;
      j["interrupted_by"] = sig == SIGINT ? "SIGINT" : "SIGTERM";
    }
    write_file_atomic(r.summary, j.dump(2) + "\n");
  }
  if (a.flag_set("json")) {
    nlohmann::json j = nlohmann::json::parse(sim::summary_json(s, r));
    if (net) j["net"] = net->summary_json();
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("scenario %s: %.1f s simulated in %.1f s (%.1fx real time), %lld steps\n",
                s.name.c_str(), r.sim_time_s, r.wall_s,
                r.wall_s > 0 ? r.sim_time_s / r.wall_s : 0.0, r.steps);
    for (const auto& v : r.vessels) {
      std::printf("vessel %s (L = %.1f m):\n", v.name.c_str(), v.length_m);
      for (const auto& m : v.metrics) std::printf("  %-22s %.6g\n", m.name.c_str(), m.value);
    }
    for (const auto& e : r.expectations) {
      const std::string want = e.expected.one_sided ? e.expected.expected_text()
                                                    : "= " + e.expected.expected_text() + " ± " +
                                                          e.expected.tolerance_text();
      std::printf("expect %s.%s %s: %.6g %s\n", e.expected.vessel.c_str(),
                  e.expected.metric.c_str(), want.c_str(), e.actual, e.pass ? "ok" : "FAIL");
    }
    if (!r.recording.empty())
      std::printf("recording: %s (%zu rows)\n", r.recording.string().c_str(), r.rows);
    if (!r.summary.empty()) std::printf("summary: %s\n", r.summary.string().c_str());
    if (net)
      for (const auto& l : net->summary_lines()) std::printf("%s\n", l.c_str());
  }
  if (a.flag_set("profile")) print_profile(r, a.flag_set("json"));
  if (sig != 0) {
    std::fprintf(stderr, "seaway: run: interrupted at t = %.3f s: %s%s\n", r.sim_time_s,
                 r.recording.empty() ? "" : ("recording " + r.recording.string()).c_str(),
                 r.summary.empty() ? "" : (", summary " + r.summary.string()).c_str());
    std::fflush(stdout);
    return interrupted_exit_code(sig);
  }
  if (!r.ok) throw Error(s.file + ": run stopped: " + r.error);
  // a failed `expect` check fails the run (exit 1), as in seaway regress; with --duration the
  // checks (written for the scenario's own duration) are shown but do not decide the exit code
  bool failed = false;
  for (const auto& e : r.expectations) failed = failed || !e.pass;
  if (failed && a.given("duration")) {
    std::fprintf(stderr,
                 "seaway: note: run: --duration changed the run: the failed expect checks do not "
                 "set the exit code\n");
    return 0;
  }
  return failed ? 1 : 0;
}

}  // namespace seaway::apps
