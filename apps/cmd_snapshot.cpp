// seaway snapshot: runs a scenario's physics headless up to the requested time (the bundled
// default_drive when none is given) and renders the vessels there (OSMesa) into a PNG, or a
// numbered PNG sequence (and an MP4 when ffmpeg is on PATH) with --frames.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/snapshot_scene.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "render/cameras.h"
#include "render/context.h"
#include "render/image.h"
#include "render/renderer.h"
#include "sim/scenario.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// an executable named `name` on PATH, or ""
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty()) {
      const fs::path f = fs::path(dir) / name;
      if (::access(f.c_str(), X_OK) == 0 && fs::is_regular_file(f)) return f.string();
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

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

}  // namespace

int cmd_snapshot(const std::vector<std::string>& args) {
  ArgParser a("snapshot",
              "[SCENARIO] [--sea-file FILE] [--time S] [--camera bridge|periscope|chase|orbit] "
              "[--size WxH] [--out FILE.png] [--frames N --fps F] [--wireframe] [--json]",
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
      .option("camera", "NAME", "bridge | periscope | chase | orbit", std::string("bridge"))
      .option("size", "WxH", "image size [pixels]", std::string("1280x720"))
      .option("out", "FILE", "PNG to write", std::string("snapshot.png"))
      .option("frames", "N", "write a sequence of N frames", std::string("1"))
      .option("fps", "F", "frames per second of a sequence", std::string("25"))
      .option("heading-deg", "DEG", "replace the first vessel's initial heading, compass [deg]")
      .option("ghost-offset", "M", "the RAO ghost this far to starboard [m] (0 = over the ship)",
              std::string("40"))
      .option("msaa", "N", "multisample anti-aliasing samples: 0 (off), 2, 4 or 8",
              std::string("4"))
      .flag("wireframe", "draw the ocean's mesh edges (the constant-angle rings)")
      .flag("json", "print statistics (triangles drawn, culled fraction, timing) as JSON");
  if (!a.parse(args)) return 0;
  if (a.positionals().size() > 1)
    throw UsageError("snapshot: expected at most one scenario, got '" + a.positionals()[1] + "'");
  const double t0 = a.number("time");
  if (t0 < 0.0) throw UsageError("snapshot: --time: must be >= 0, got " + a.str("time"));
  render::CameraMode mode;
  try {
    mode = render::camera_mode_from_name(a.str("camera"));
  } catch (const Error& e) {
    throw UsageError(std::string("snapshot: --camera: ") + e.what());
  }
  const auto [w, h] = parse_size(a.str("size"), "snapshot", 1);
  const int frames = a.integer("frames");
  if (frames < 1 || frames > 100000)
    throw UsageError("snapshot: --frames: must be 1 to 100000, got " + a.str("frames"));
  const double fps = a.number("fps");
  if (!(fps > 0.0) || fps > 1000.0)
    throw UsageError("snapshot: --fps: must be > 0 and <= 1000, got " + a.str("fps"));
  const double heading = a.given("heading-deg") ? a.number("heading-deg") : NAN;
  const int msaa = a.integer("msaa");
  if (msaa != 0 && msaa != 2 && msaa != 4 && msaa != 8)
    throw UsageError("snapshot: --msaa: expected 0, 2, 4 or 8, got " + a.str("msaa"));
  const fs::path out = a.str("out");
  {
    std::string ext = out.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png")
      throw UsageError("snapshot: --out: expected a .png file name, got '" + out.string() + "'");
  }
  check_writable(out);

  const auto t_setup = Clock::now();
  sim::Scenario scenario;
  try {
    scenario = load_app_scenario(a.positionals().empty() ? std::string() : a.positionals()[0],
                                 a.given("sea-file") ? a.str("sea-file") : std::string(), heading);
  } catch (const Error& e) {
    throw Error(std::string("snapshot: ") + e.what());
  }
  SnapshotOptions so;
  so.ghost_offset_m = a.number("ghost-offset");
  so.times_s.clear();
  for (int k = 0; k < frames; ++k) so.times_s.push_back(t0 + k / fps);
  if (so.times_s.back() > scenario.duration_s + 1e-9) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "snapshot: --time: %g s%s is past the end of scenario '%s' (world.duration_s "
                  "= %g s)",
                  so.times_s.back(), frames > 1 ? " (the last frame)" : "", scenario.name.c_str(),
                  scenario.duration_s);
    throw UsageError(b);
  }
  SnapshotScene scene(scenario, so);
  auto ctx = render::make_osmesa_context(w, h);
  render::Renderer renderer(*ctx, msaa);
  scene.attach(renderer);
  const double setup_ms = ms_since(t_setup);

  // frame k → path
  auto frame_path = [&](int k) {
    if (frames == 1) return out;
    char num[16];
    std::snprintf(num, sizeof num, "_%04d", k);
    return out.parent_path() / (out.stem().string() + num + ".png");
  };
  double frame_ms_sum = 0.0, draw_ms_sum = 0.0, max_frame_ms = 0.0;
  nlohmann::json per_frame = nlohmann::json::array();
  render::FrameStats last{};
  double culled = 0.0;
  const double aspect = double(w) / double(h);
  for (int k = 0; k < frames; ++k) {
    const double t = t0 + k / fps;
    const auto f0 = Clock::now();
    const render::SceneView v = scene.view(t, mode, aspect, a.flag_set("wireframe"));
    const double animate_ms = ms_since(f0);
    const auto d0 = Clock::now();
    renderer.draw(v);
    const render::Image img = renderer.read_image();
    const double draw_ms = ms_since(d0);
    render::write_png(frame_path(k), img);
    const double frame_ms = ms_since(f0);
    frame_ms_sum += frame_ms;
    draw_ms_sum += draw_ms;
    max_frame_ms = std::max(max_frame_ms, frame_ms);
    last = renderer.last_stats();
    culled = scene.ocean().adapter().culled_fraction();
    if (frames <= 1000)
      per_frame.push_back({{"t_s", t},
                           {"file", frame_path(k).string()},
                           {"ocean_triangles", last.ocean_triangles},
                           {"animate_cull_ms", animate_ms},
                           {"draw_read_ms", draw_ms},
                           {"frame_ms", frame_ms}});
  }
  std::string mp4;
  if (frames > 1) {
    const std::string ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty()) {
      std::fprintf(stderr, "seaway snapshot: ffmpeg not found on PATH: wrote PNGs only\n");
    } else {
      const fs::path target = out.parent_path() / (out.stem().string() + ".mp4");
      const fs::path tmp = out.parent_path() / (out.stem().string() + ".tmp.mp4");
      const std::string pattern =
          (out.parent_path() / (out.stem().string() + "_%04d.png")).string();
      char rate[32];
      std::snprintf(rate, sizeof rate, "%g", fps);
      const std::string cmd = shell_quote(ffmpeg) + " -loglevel error -y -framerate " + rate +
                              " -i " + shell_quote(pattern) + " -pix_fmt yuv420p -vf " +
                              shell_quote("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " " +
                              shell_quote(tmp.string());
      if (std::system(cmd.c_str()) != 0) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw Error("snapshot: ffmpeg failed to write " + target.string());
      }
      fs::rename(tmp, target);
      mp4 = target.string();
    }
  }
  if (a.flag_set("json")) {
    const render::Camera cam = scene.camera(mode);
    nlohmann::json j;
    j["context"] = ctx->description();
    j["camera"] = render::camera_mode_name(mode);
    j["eye_m"] = {cam.eye_W.x(), cam.eye_W.y(), cam.eye_W.z()};
    j["size"] = {w, h};
    j["scenario"] = scene.scenario().name;
    j["scenario_file"] = scene.scenario().file;
    if (a.given("sea-file")) j["sea_file"] = a.str("sea-file");
    j["hull"] = scene.hull().name;
    j["draft_m"] = scene.draft_m();
    j["physics_s"] = scene.physics_wall_s();
    j["physics_time_s"] = scene.times().front();
    nlohmann::json vs = nlohmann::json::array();
    for (std::size_t i = 0; i < scene.scenario().vessels.size(); ++i) {
      const CapturedVessel& c = scene.vessel(i, t0);
      const double hdg = ocean::rad_to_deg(ocean::compass_heading_of(c.R_WB));
      vs.push_back({{"name", scene.scenario().vessels[i].name},
                    {"hull", scene.scenario().vessels[i].hull->name},
                    {"x_m", c.p_WB.x()},
                    {"y_m", c.p_WB.y()},
                    {"z_m", c.p_WB.z()},
                    {"heading_deg", hdg},
                    {"speed_m_s", c.v_WB.dot(c.R_WB.col(0))}});
    }
    j["vessels"] = vs;
    j["traffic"] = scene.scenario().traffic.size();
    const buoyancy::RaoMotion m = scene.ghost_motion(t0);
    j["ghost_at_time"] = {{"heave_m", m.heave()}, {"roll_rad", m.roll()}, {"pitch_rad", m.pitch()}};
    j["frames"] = frames;
    j["fps"] = fps;
    j["ocean_triangles_total"] = scene.ocean().adapter().total_triangles();
    j["ocean_triangles_drawn"] = last.ocean_triangles;
    j["culled_fraction"] = culled;
    j["mesh_triangles_drawn"] = last.mesh_triangles;
    j["timing_ms"] = {{"setup", setup_ms},
                      {"mean_frame", frame_ms_sum / frames},
                      {"max_frame", max_frame_ms},
                      {"mean_draw_read", draw_ms_sum / frames}};
    j["out"] = frames == 1 ? out.string() : frame_path(0).string();
    if (!mp4.empty()) j["mp4"] = mp4;
    if (frames > 1) j["per_frame"] = per_frame;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    // say what was written
    if (frames == 1)
      std::printf("wrote %s (%dx%d)\n", out.string().c_str(), w, h);
    else
      std::printf("wrote %d frames %s … %s (%dx%d)\n", frames, frame_path(0).string().c_str(),
                  frame_path(frames - 1).string().c_str(), w, h);
    if (!mp4.empty()) std::printf("wrote %s\n", mp4.c_str());
  }
  return 0;
}

}  // namespace seaway::apps
