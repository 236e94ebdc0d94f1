// The study of `seaway snapshot` (apps/snapshot_study.h).
#include "apps/snapshot_study.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "apps/cli.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "render/context.h"
#include "render/image.h"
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

// frames > 1: OUT_0000.png … into OUT.mp4 with ffmpeg (when on PATH); returns the file or ""
std::string encode_mp4(const SnapshotRequest& req) {
  const fs::path& out = req.out;
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    std::fprintf(stderr, "seaway snapshot: ffmpeg not found on PATH: wrote PNGs only\n");
    return "";
  }
  const fs::path target = out.parent_path() / (out.stem().string() + ".mp4");
  const fs::path tmp = out.parent_path() / (out.stem().string() + ".tmp.mp4");
  const std::string pattern = (out.parent_path() / (out.stem().string() + "_%04d.png")).string();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", req.fps);
  const std::string cmd = shell_quote(ffmpeg) + " -loglevel error -y -framerate " + rate + " -i " +
                          shell_quote(pattern) + " -pix_fmt yuv420p -vf " +
                          shell_quote("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " " +
                          shell_quote(tmp.string());
  if (std::system(cmd.c_str()) != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw Error("snapshot: ffmpeg failed to write " + target.string());
  }
  fs::rename(tmp, target);
  return target.string();
}

// frame k → path
fs::path frame_path(const SnapshotRequest& req, int k) {
  if (req.frames == 1) return req.out;
  char num[16];
  std::snprintf(num, sizeof num, "_%04d", k);
  return req.out.parent_path() / (req.out.stem().string() + num + ".png");
}

}  // namespace

SnapshotStudy render_snapshot(const SnapshotRequest& req) {
  const auto t_setup = Clock::now();
  sim::Scenario scenario;
  try {
    scenario = load_app_scenario(req.scenario, req.sea_file, req.heading_deg);
  } catch (const Error& e) {
    throw Error(std::string("snapshot: ") + e.what());
  }
  SnapshotOptions so;
  so.wakes = req.wakes;
  so.whitecaps = req.whitecaps;
  so.light = req.light;
  so.ghost_offset_m = req.ghost_offset_m;
  so.image_height_px = req.height;
  so.times_s.clear();
  for (int k = 0; k < req.frames; ++k) so.times_s.push_back(req.time_s + k / req.fps);
  if (so.times_s.back() > scenario.duration_s + 1e-9) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "snapshot: --time: %g s%s is past the end of scenario '%s' (world.duration_s "
                  "= %g s)",
                  so.times_s.back(), req.frames > 1 ? " (the last frame)" : "",
                  scenario.name.c_str(), scenario.duration_s);
    throw UsageError(b);
  }
  SnapshotStudy st;
  st.scene = std::make_unique<SnapshotScene>(scenario, so);
  SnapshotScene& scene = *st.scene;
  auto ctx = render::make_osmesa_context(req.width, req.height);
  st.context = ctx->description();
  render::Renderer renderer(*ctx, req.msaa, req.fxaa);
  scene.attach(renderer);
  st.setup_ms = ms_since(t_setup);

  double frame_ms_sum = 0.0, draw_ms_sum = 0.0;
  const double aspect = double(req.width) / double(req.height);
  for (int k = 0; k < req.frames; ++k) {
    const double t = req.time_s + k / req.fps;
    const auto f0 = Clock::now();
    const render::SceneView v = scene.view(t, req.camera, aspect, req.wireframe);
    const double animate_ms = ms_since(f0);
    const auto d0 = Clock::now();
    renderer.draw(v);
    const render::Image img = renderer.read_image();
    const double draw_ms = ms_since(d0);
    render::write_png(frame_path(req, k), img);
    st.pngs.push_back(frame_path(req, k));
    const double frame_ms = ms_since(f0);
    frame_ms_sum += frame_ms;
    draw_ms_sum += draw_ms;
    st.max_frame_ms = std::max(st.max_frame_ms, frame_ms);
    st.last = renderer.last_stats();
    st.culled_fraction = scene.ocean().adapter().culled_fraction();
    if (req.frames <= 1000)
      st.per_frame.push_back({{"t_s", t},
                              {"file", frame_path(req, k).string()},
                              {"ocean_triangles", st.last.ocean_triangles},
                              {"animate_cull_ms", animate_ms},
                              {"draw_read_ms", draw_ms},
                              {"frame_ms", frame_ms}});
  }
  st.mean_frame_ms = frame_ms_sum / req.frames;
  st.mean_draw_read_ms = draw_ms_sum / req.frames;
  if (req.frames > 1) st.mp4 = encode_mp4(req);
  return st;
}

void report_snapshot(const SnapshotRequest& req, const SnapshotStudy& st) {
  const SnapshotScene& scene = *st.scene;
  if (!req.json) {
    // say what was written
    if (req.frames == 1)
      std::printf("wrote %s (%dx%d)\n", req.out.string().c_str(), req.width, req.height);
    else
      std::printf("wrote %d frames %s … %s (%dx%d)\n", req.frames, st.pngs.front().string().c_str(),
                  st.pngs.back().string().c_str(), req.width, req.height);
    if (!st.mp4.empty()) std::printf("wrote %s\n", st.mp4.c_str());
    return;
  }
  const double t0 = req.time_s;
  const render::Camera cam = scene.camera(req.camera);
  nlohmann::json j;
  j["context"] = st.context;
  j["camera"] = render::camera_mode_name(req.camera);
  j["eye_m"] = {cam.eye_W.x(), cam.eye_W.y(), cam.eye_W.z()};
  j["size"] = {req.width, req.height};
  j["scenario"] = scene.scenario().name;
  j["scenario_file"] = scene.scenario().file;
  if (!req.sea_file.empty()) j["sea_file"] = req.sea_file;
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
  j["frames"] = req.frames;
  j["fps"] = req.fps;
  j["ocean_triangles_total"] = scene.ocean().adapter().total_triangles();
  j["ocean_triangles_drawn"] = st.last.ocean_triangles;
  j["culled_fraction"] = st.culled_fraction;
  j["mesh_triangles_drawn"] = st.last.mesh_triangles;
  j["timing_ms"] = {{"setup", st.setup_ms},
                    {"mean_frame", st.mean_frame_ms},
                    {"max_frame", st.max_frame_ms},
                    {"mean_draw_read", st.mean_draw_read_ms}};
  j["out"] = st.pngs.front().string();
  if (!st.mp4.empty()) j["mp4"] = st.mp4;
  if (req.frames > 1) j["per_frame"] = st.per_frame;
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace seaway::apps
