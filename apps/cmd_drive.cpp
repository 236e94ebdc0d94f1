// seaway drive: drive a scenario's vessels (the bundled default_drive: ship120 under way in a
// moderate sea with RAO-driven traffic) interactively in a GLFW window with Dear ImGui panels:
// select a vessel, spawn one, steer it (shaft rpm, or P/D for a controllable-pitch propeller,
// and rudder). Without a display it fails with one line pointing to `seaway snapshot`. Keys
// and panels: docs/drive.md. The pieces (docs/architecture.md, "seaway drive"):
//   apps/drive_sim.h        the simulation (World, helm stage, ghosts, traffic), headless
//   apps/drive_loop.h       the fixed-step loop: physics in real time × time scale
//   apps/drive_input.h      window-neutral key events (render/input.h) → actions
//   apps/drive_panels.h     the ImGui panels and strip charts
//   apps/drive_telemetry.h  --telemetry, streamed to disk as rows are produced
//   apps/drive_session.h    the session: window, frame loop and closing summary
// This file parses the flags, then runs the session; SIGINT/SIGTERM end the loop, the
// telemetry file is finished, and the exit code is 130/143.
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/drive_net.h"
#include "apps/drive_session.h"
#include "apps/progress.h"
#include "core/error.h"
#include "render/cameras.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;

void check_out_dir(const std::string& flag, const fs::path& out) {
  if (out.empty() || out.filename().empty())
    throw UsageError("drive: --" + flag + ": expected a file name, got '" + out.string() + "'");
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error("drive: --" + flag + ": cannot write '" + out.string() + "': no such directory '" +
                dir.string() + "'");
  if (fs::is_directory(out, ec))
    throw Error("drive: --" + flag + ": '" + out.string() + "' is a directory");
}

// false: --help was printed
bool parse_flags(const std::vector<std::string>& args, DriveFlags& f, ArgParser& a) {
  a.positional("SCENARIO", "scenario file or bundled name (default: default_drive)")
      .option("sea-file", "FILE", "replace the scenario's sea by this sea state JSON")
      .option("heading-deg", "DEG", "replace the first vessel's initial heading, compass [deg]")
      .option("size", "WxH", "window size [pixels]", std::string("1280x720"))
      .option("camera", "NAME", "initial camera: bridge | periscope | chase | orbit | waterline",
              std::string("chase"))
      .option("time-scale", "X", "initial time scale, 0.25 to 8", std::string("1"))
      .option("telemetry", "FILE",
              "stream telemetry CSV to FILE (10 rows per simulated second, flushed every second; "
              "checked writable at start)")
      .option("screenshot", "FILE", "F12 writes FILE_0001.png, FILE_0002.png, …",
              std::string("seaway_drive.png"))
      .option("screenshot-at", "S", "also take a screenshot at this simulation time [s]")
      .option("duration", "S", "quit after S seconds of wall time (for scripted runs)")
      .option("ocean-rays", "N", "rays of the radial ocean mesh (64 to 2048)", std::string("256"))
      .option("aa", "MODE",
              "anti-aliasing: fxaa (the default: a post pass over the edges, on llvmpipe about "
              "0.7 of 4x msaa's frame time), msaa or none (about 0.55)")
      .option("msaa", "N", "the samples of --aa msaa: 2, 4 or 8 (alone: 0 is --aa none)",
              std::string("4"))
      .flag("no-wake", "draw no wakes (Kelvin waves, foam trail, bow foam and spray)")
      .flag("no-whitecaps", "draw no whitecaps")
      .option("light", "NAME", "day | dusk | night (navigation lights at dusk and night)",
              std::string("day"));
  declare_drive_net_flags(a);  // --dis, --nmea, … (docs/interop.md)
  if (!a.parse(args)) return false;
  if (a.positionals().size() > 1)
    throw UsageError("drive: expected at most one scenario, got '" + a.positionals()[1] + "'");
  std::tie(f.width, f.height) = parse_size(a.str("size"), "drive", 64);
  try {
    f.camera = render::camera_mode_from_name(a.str("camera"));
  } catch (const Error& e) {
    throw UsageError(std::string("drive: --camera: ") + e.what());
  }
  f.time_scale = a.number("time-scale");
  if (!(f.time_scale >= 0.25 && f.time_scale <= 8.0))
    throw UsageError("drive: --time-scale: must be 0.25 to 8, got " + a.str("time-scale"));
  const AntiAlias aa = parse_antialias(a, "drive", "fxaa");
  f.msaa = aa.msaa;
  f.fxaa = aa.fxaa;
  f.wakes = !a.flag_set("no-wake");
  f.whitecaps = !a.flag_set("no-whitecaps");
  try {
    f.light = render::time_of_day_from_name(a.str("light"));
  } catch (const Error& e) {
    throw UsageError(std::string("drive: --light: ") + e.what());
  }
  f.rays = a.integer("ocean-rays");
  if (f.rays < 64 || f.rays > 2048)
    throw UsageError("drive: --ocean-rays: must be 64 to 2048, got " + a.str("ocean-rays"));
  if (a.given("duration")) {
    f.duration_s = a.number("duration");
    if (!(f.duration_s > 0.0))
      throw UsageError("drive: --duration: must be > 0 seconds, got " + a.str("duration"));
  }
  if (a.given("screenshot-at")) {
    f.shot_at_s = a.number("screenshot-at");
    if (f.shot_at_s < 0.0)
      throw UsageError("drive: --screenshot-at: must be >= 0, got " + a.str("screenshot-at"));
  }
  f.shot_base = a.str("screenshot");
  check_out_dir("screenshot", f.shot_base);
  if (a.given("telemetry")) f.telemetry = a.str("telemetry");
  if (!a.positionals().empty()) f.sim.scenario = a.positionals()[0];
  if (a.given("sea-file")) f.sim.sea_file = a.str("sea-file");
  if (a.given("heading-deg")) f.sim.heading_deg = a.number("heading-deg");
  return true;
}

}  // namespace

int cmd_drive(const std::vector<std::string>& args) {
  ArgParser a(
      "drive",
      "[SCENARIO] [--sea-file FILE] [--heading-deg DEG] [--size WxH] [--camera NAME] "
      "[--time-scale X] [--telemetry FILE.csv] [--screenshot FILE.png] "
      "[--screenshot-at S] [--duration S] [--ocean-rays N] [--aa fxaa|msaa|none] [--msaa N] "
      "[--no-wake] "
      "[--no-whitecaps] [--light day|dusk|night]",
      "Drives a scenario's vessels in a window (GLFW + Dear ImGui). SCENARIO is a file\n"
      "or a bundled name (assets/scenarios); without one, the bundled default_drive:\n"
      "ship120 under way in a moderate sea with three RAO-driven traffic ships. The\n"
      "selected vessel's kinematic RAO vessel is drawn as a translucent ghost over it.\n"
      "Tab selects a vessel, N spawns one, the helm keys steer the selected one (shaft\n"
      "rpm, or P/D for a controllable-pitch propeller). The physics runs at its fixed\n"
      "step in real time (time scale 0.25x to 8x); the sea-state panel changes the sea\n"
      "live for the ocean and the ships. F1 lists the keys (also docs/drive.md). Needs\n"
      "a display: for headless rendering use `seaway snapshot`. Ctrl-C (SIGINT) or\n"
      "SIGTERM finishes the telemetry file and exits 130 / 143.");
  DriveFlags flags;
  if (!parse_flags(args, flags, a)) return 0;

  DriveSession session(flags, a);  // the scenario, the telemetry file, then the window
  const DriveSummary summary = session.run();

  write_drive_report(summary);
  if (summary.signal)
    exit_interrupted(summary.signal);  // 130 / 143; the RAO builds running are not waited for
  return 0;
}

}  // namespace seaway::apps
