#pragma once
// The session of `seaway drive`: the scenario, the telemetry file, the window and the frame
// loop (actions, physics in real time × time scale, scene, panels, screenshots), and the
// closing summary on stderr. The flags are apps/cmd_drive.cpp; the pieces the session drives
// are apps/drive_sim.h, drive_loop.h, drive_input.h, drive_panels.h and drive_telemetry.h.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/cli.h"
#include "apps/drive_sim.h"
#include "render/cameras.h"

namespace seaway::apps {

/// The flags of `seaway drive`, checked.
struct DriveFlags {
  DriveOptions sim;                ///< scenario, sea file, first vessel's heading [deg]
  int width = 1280, height = 720;  ///< window size [pixels]
  int msaa = 4;                    ///< multisample anti-aliasing samples (0 off)
  bool fxaa = false;               ///< the FXAA pass instead (render::Renderer)
  int rays = 256;                  ///< rays of the radial ocean mesh
  render::CameraMode camera = render::CameraMode::kChase;  ///< initial camera
  double time_scale = 1.0;                                 ///< initial time scale [-]
  double duration_s = -1.0;         ///< quit after this wall time [s] (< 0: never)
  double shot_at_s = -1.0;          ///< a screenshot at this simulation time [s] (< 0: none)
  std::filesystem::path shot_base;  ///< screenshots: <stem>_0001<ext>, …
  std::filesystem::path telemetry;  ///< telemetry CSV ("" none)
  bool wakes = true;                ///< draw the vessels' wakes (--no-wake: off)
  bool whitecaps = true;            ///< draw the sea's whitecaps (--no-whitecaps: off)
  render::TimeOfDay light = render::TimeOfDay::kDay;  ///< --light day|dusk|night
};

/// What a session did, for its closing line.
struct DriveSummary {
  double sim_time_s = 0.0;              ///< simulated time at the end [s]
  double mean_fps = 0.0;                ///< frames per second, mean after the first 3 s [1/s]
  double physics_ms = 0.0;              ///< physics, mean a frame [ms]
  double draw_ms = 0.0;                 ///< scene + draw + panels, mean a frame [ms]
  std::size_t telemetry_rows = 0;       ///< samples recorded
  unsigned long long ocean_frames = 0;  ///< ocean surfaces animated
  double ocean_ms = 0.0;                ///< mean time to animate one, on its thread [ms]
  int signal = 0;                       ///< SIGINT / SIGTERM that ended the loop, or 0
  std::string telemetry_path;           ///< the finished telemetry file ("" none)
};

/// A drive session: everything the window shows and the simulation behind it.
class DriveSession {
 public:
  /// Loads the scenario (Error "drive: …"), opens the telemetry file (an unwritable path
  /// fails here), then the window (without a display: Error, and no telemetry file is left),
  /// installs the SIGINT/SIGTERM handlers, builds the simulation and the --dis/--nmea links
  /// (DriveNet::from_args, from a) and the renderer, panels and ocean surface.
  DriveSession(const DriveFlags& flags, const ArgParser& a);
  ~DriveSession();
  DriveSession(const DriveSession&) = delete;
  DriveSession& operator=(const DriveSession&) = delete;

  /// Runs the frame loop until the window closes, quit, --duration or a signal, then finishes
  /// the telemetry file (a failed write throws Error). The session stays alive after: after a
  /// signal, exit_interrupted() without destroying it (RAO builds still running are not
  /// waited for).
  DriveSummary run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Prints the session's closing line on stderr ("seaway drive: 12.3 s simulated, …") and,
/// after a signal, the line saying so (and where the telemetry was finished).
void write_drive_report(const DriveSummary& s);

}  // namespace seaway::apps
