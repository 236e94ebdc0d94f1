// seaway snapshot: runs a scenario's physics headless up to the requested time (the bundled
// default_drive when none is given) and renders the vessels there (OSMesa) into a PNG, or a
// numbered PNG sequence (and an MP4 when ffmpeg is on PATH) with --frames: flags -> study
// and report (apps/snapshot_study.h).
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/snapshot_study.h"
#include "core/error.h"
#include "render/cameras.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;

// the output directory must exist and be writable (checked before any rendering)
void check_writable(const fs::path& out) {
  if (out.empty() || out.filename().empty())
    throw UsageError("snapshot: --out: expected a file name, got '" + out.string() + "'");
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error("snapshot: --out: cannot write '" + out.string() + "': no such directory '" +
                dir.string() + "'");
  if (::access(dir.c_str(), W_OK) != 0)
    throw Error("snapshot: --out: cannot write '" + out.string() + "': directory '" + dir.string() +
                "' is not writable");
  if (fs::is_directory(out, ec))
    throw Error("snapshot: --out: '" + out.string() + "' is a directory");
}

// the request from the flags, each checked before the physics runs
SnapshotRequest snapshot_request(const ArgParser& a) {
  if (a.positionals().size() > 1)
    throw UsageError("snapshot: expected at most one scenario, got '" + a.positionals()[1] + "'");
  SnapshotRequest req;
  req.scenario = a.positionals().empty() ? std::string() : a.positionals()[0];
  req.sea_file = a.given("sea-file") ? a.str("sea-file") : std::string();
  req.time_s = a.number("time");
  if (req.time_s < 0.0) throw UsageError("snapshot: --time: must be >= 0, got " + a.str("time"));
  try {
    req.camera = render::camera_mode_from_name(a.str("camera"));
  } catch (const Error& e) {
    throw UsageError(std::string("snapshot: --camera: ") + e.what());
  }
  std::tie(req.width, req.height) = parse_size(a.str("size"), "snapshot", 1);
  req.frames = a.integer("frames");
  if (req.frames < 1 || req.frames > 100000)
    throw UsageError("snapshot: --frames: must be 1 to 100000, got " + a.str("frames"));
  req.fps = a.number("fps");
  if (!(req.fps > 0.0) || req.fps > 1000.0)
    throw UsageError("snapshot: --fps: must be > 0 and <= 1000, got " + a.str("fps"));
  req.heading_deg = a.given("heading-deg") ? a.number("heading-deg") : NAN;
  const AntiAlias aa = parse_antialias(a, "snapshot", "msaa");
  req.msaa = aa.msaa;
  req.fxaa = aa.fxaa;
  {
    // the framebuffer's size: colour and depth (8 bytes) per sample, samples = pixels × msaa;
    // capped at 8192 × 8192 samples (~0.5 GB) — 8192x8192 with --msaa 8 would be 4.3 GB
    const double samples = double(req.width) * double(req.height) * std::max(1, req.msaa);
    constexpr double kMaxSamples = 8192.0 * 8192.0;
    if (samples > kMaxSamples) {
      char b[320];
      std::snprintf(b, sizeof b,
                    "snapshot: --size %dx%d with --msaa %d: %.0f samples (%.1f GB of framebuffer), "
                    "more than %.0f (8192x8192 without msaa, ~0.5 GB): lower --size or --msaa",
                    req.width, req.height, req.msaa, samples, samples * 8.0 / 1e9, kMaxSamples);
      throw UsageError(b);
    }
  }
  req.out = a.str("out");
  std::string ext = req.out.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png")
    throw UsageError("snapshot: --out: expected a .png file name, got '" + req.out.string() + "'");
  check_writable(req.out);
  req.ghost_offset_m = a.number("ghost-offset");
  req.wireframe = a.flag_set("wireframe");
  req.wakes = !a.flag_set("no-wake");
  req.whitecaps = !a.flag_set("no-whitecaps");
  try {
    req.light = render::time_of_day_from_name(a.str("light"));
  } catch (const Error& e) {
    throw UsageError(std::string("snapshot: --light: ") + e.what());
  }
  req.json = a.flag_set("json");
  return req;
}

}  // namespace

int cmd_snapshot(const std::vector<std::string>& args) {
  ArgParser a(
      "snapshot",
      "[SCENARIO] [--sea-file FILE] [--time S] [--camera bridge|periscope|chase|orbit|waterline] "
      "[--size WxH] [--out FILE.png] [--frames N --fps F] [--aa msaa|fxaa|none] [--msaa N] "
      "[--wireframe] [--no-wake] "
      "[--no-whitecaps] [--json]",
      "Runs a scenario's physics headless up to --time and renders that instant (OSMesa,\n"
      "OpenGL 3.3 core) into a PNG: every vessel at its pose, RAO-driven traffic on its\n"
      "course, the first vessel's kinematic RAO vessel as a translucent ghost beside it\n"
      "(linear-model RAOs) on the radial LOD ocean; the cameras follow the first vessel.\n"
      "SCENARIO is a file or a bundled name (assets/scenarios); without one, the bundled\n"
      "default_drive: ship120 under way in a moderate sea with three traffic ships.\n"
      "--frames N writes OUT_0000.png … (frame k at time S + k/F) and, when ffmpeg is on\n"
      "PATH, OUT.mp4.");
  a.positional("SCENARIO", "scenario file or bundled name (default: default_drive)")
      .option("sea-file", "FILE", "replace the scenario's sea by this sea state JSON")
      .option("time", "S", "simulated time of the (first) frame [s]", std::string("30"))
      .option("camera", "NAME", "bridge | periscope | chase | orbit | waterline",
              std::string("bridge"))
      .option("size", "WxH", "image size [pixels]", std::string("1280x720"))
      .option("out", "FILE", "PNG to write", std::string("snapshot.png"))
      .option("frames", "N", "write a sequence of N frames", std::string("1"))
      .option("fps", "F", "frames per second of a sequence", std::string("25"))
      .option("heading-deg", "DEG", "replace the first vessel's initial heading, compass [deg]")
      .option("ghost-offset", "M", "the RAO ghost this far to starboard [m] (0 = over the ship)",
              std::string("40"))
      .option("aa", "MODE",
              "anti-aliasing: msaa (the default), fxaa (a post pass over the edges: on llvmpipe "
              "about 0.7 of 4x msaa's frame time) or none (about 0.55)")
      .option("msaa", "N", "the samples of --aa msaa: 2, 4 or 8 (alone: 0 is --aa none)",
              std::string("4"))
      .flag("wireframe", "draw the ocean's mesh edges (the constant-angle rings)")
      .flag("no-wake", "draw no wakes (Kelvin waves, foam trail, bow foam and spray)")
      .flag("no-whitecaps", "draw no whitecaps")
      .option("light", "NAME", "day | dusk | night (navigation lights at dusk and night)",
              std::string("day"))
      .flag("json", "print statistics (triangles drawn, culled fraction, timing) as JSON");
  if (!a.parse(args)) return 0;
  const SnapshotRequest req = snapshot_request(a);
  const SnapshotStudy study = render_snapshot(req);
  report_snapshot(req, study);
  return 0;
}

}  // namespace seaway::apps
