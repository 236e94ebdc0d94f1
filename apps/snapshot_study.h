#pragma once
// The study of `seaway snapshot`: the scenario's physics run headless up to the frames' times
// (apps/snapshot_scene.h) and each frame rendered offscreen (OSMesa) into a PNG, a numbered
// sequence encoded into an MP4 when ffmpeg is on PATH. The flags are apps/cmd_snapshot.cpp;
// the report (what was written, or statistics as JSON) is report_snapshot below.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/snapshot_scene.h"
#include "render/cameras.h"
#include "render/renderer.h"

namespace seaway::apps {

/// What one `seaway snapshot` renders, resolved from its flags.
struct SnapshotRequest {
  std::string scenario;      ///< file or bundled name ("" the default)
  std::string sea_file;      ///< replaces the scenario's sea ("" none)
  double heading_deg = NAN;  ///< replaces the first vessel's initial heading (NaN: no)
  double time_s = 30.0;      ///< time of the (first) frame
  render::CameraMode camera = render::CameraMode::kBridge;
  int width = 1280, height = 720;
  std::filesystem::path out;  ///< the PNG (a sequence: OUT_0000.png …)
  int frames = 1;
  double fps = 25.0;
  double ghost_offset_m = 40.0;
  int msaa = 4;
  bool fxaa = false;  // the FXAA pass instead of MSAA
  bool wireframe = false;
  bool wakes = true;      ///< draw the vessels' wakes (--no-wake: off)
  bool whitecaps = true;  ///< draw the sea's whitecaps (--no-whitecaps: off)
  render::TimeOfDay light = render::TimeOfDay::kDay;  ///< --light day|dusk|night
  bool json = false;
};

/// What was rendered.
struct SnapshotStudy {
  std::unique_ptr<SnapshotScene> scene;
  std::string context;                      ///< the GL context's description
  std::vector<std::filesystem::path> pngs;  ///< the frames written
  std::string mp4;                          ///< the video ("" none)
  render::FrameStats last{};                ///< of the last frame
  double culled_fraction = 0.0;
  double setup_ms = 0.0, mean_frame_ms = 0.0, max_frame_ms = 0.0, mean_draw_read_ms = 0.0;
  nlohmann::json per_frame = nlohmann::json::array();  ///< per frame (≤ 1000 frames)
};

/// Loads the scenario, checks the frames' times against its duration, runs the physics and
/// renders every frame. Throws Error (UsageError for a time past the scenario's end).
SnapshotStudy render_snapshot(const SnapshotRequest& req);

/// Says what was written on stdout, or prints the statistics as JSON (req.json).
void report_snapshot(const SnapshotRequest& req, const SnapshotStudy& st);

}  // namespace seaway::apps
