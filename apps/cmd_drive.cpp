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
// This file parses the flags, opens the window and runs the frame loop; SIGINT/SIGTERM end
// the loop, the telemetry file is finished, and the exit code is 130/143.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/drive_input.h"
#include "apps/drive_loop.h"
#include "apps/drive_net.h"
#include "apps/drive_panels.h"
#include "apps/drive_sim.h"
#include "apps/drive_telemetry.h"
#include "apps/progress.h"
#include "apps/snapshot_scene.h"
#include "buoyancy/mesh_io.h"
#include "core/error.h"
#include "sim/scenario.h"
#include "ocean/angles.h"
#include "ocean/constants.h"
#include "render/cameras.h"
#include "render/glfw_context.h"
#include "render/image.h"
#include "render/imgui_layer.h"
#include "render/ocean_animator.h"
#include "render/renderer.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DriveFlags {
  DriveOptions sim;
  int width = 1280, height = 720, msaa = 4, rays = 256;
  render::CameraMode camera = render::CameraMode::kChase;
  double time_scale = 1.0, duration_s = -1.0, shot_at_s = -1.0;
  fs::path shot_base, telemetry;
};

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
      .option("camera", "NAME", "initial camera: bridge | periscope | chase | orbit",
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
      .option("msaa", "N", "multisample anti-aliasing samples: 0 (off), 2, 4 or 8",
              std::string("4"));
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
  f.msaa = a.integer("msaa");
  if (f.msaa != 0 && f.msaa != 2 && f.msaa != 4 && f.msaa != 8)
    throw UsageError("drive: --msaa: expected 0, 2, 4 or 8, got " + a.str("msaa"));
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

fs::path numbered(const fs::path& base, int k) {
  char num[16];
  std::snprintf(num, sizeof num, "_%04d", k);
  const std::string ext = base.extension().empty() ? ".png" : base.extension().string();
  return base.parent_path() / (base.stem().string() + num + ext);
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : "SIGTERM"; }

}  // namespace

int cmd_drive(const std::vector<std::string>& args) {
  ArgParser a("drive",
              "[SCENARIO] [--sea-file FILE] [--heading-deg DEG] [--size WxH] [--camera NAME] "
              "[--time-scale X] [--telemetry FILE.csv] [--screenshot FILE.png] "
              "[--screenshot-at S] [--duration S] [--ocean-rays N] [--msaa N]",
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

  // the scenario (a bad one fails before a window opens), the telemetry file (an unwritable
  // path fails here, too), then the window: without a display, fail before any physics
  sim::Scenario scenario;
  try {
    scenario = load_app_scenario(flags.sim.scenario, flags.sim.sea_file, flags.sim.heading_deg);
  } catch (const Error& e) {
    throw Error(std::string("drive: ") + e.what());
  }
  std::unique_ptr<TelemetryLog> telemetry;
  if (!flags.telemetry.empty()) telemetry = std::make_unique<TelemetryLog>(flags.telemetry);
  std::unique_ptr<render::GlfwContext> ctx_ptr;
  try {
    ctx_ptr = std::make_unique<render::GlfwContext>(flags.width, flags.height, "seaway drive");
  } catch (...) {
    if (telemetry) telemetry->discard();  // nothing ran: leave no file behind
    throw;
  }
  render::GlfwContext& ctx = *ctx_ptr;
  install_interrupt_handlers();  // from here on SIGINT/SIGTERM end the loop (below)
  DriveSim sim(scenario);
  const std::unique_ptr<DriveNet> dis_net = DriveNet::from_args(a, scenario);

  DriveActions actions;
  render::ImGuiLayer* ui_layer = nullptr;
  ctx.set_key_handler([&](const render::KeyEvent& e) {
    if (ui_layer && ui_layer->wants_text_input()) return;
    map_key(e, actions);
  });
  ctx.set_scroll_handler([&](double dy) { actions.scroll += dy; });
  render::Renderer renderer(ctx, flags.msaa);
  render::ImGuiLayer imgui(ctx);  // chains its callbacks to the handlers above
  ui_layer = &imgui;

  // meshes of every hull: split at the waterline, the superstructure
  const double rho = sim.field()->options().density_kg_m3, grav = ocean::kGravity;
  HullArt art;
  std::vector<int> vessel_art, traffic_art;
  // (after a spawn or a reset: a hull's meshes are uploaded once, the first time it appears)
  auto sync_art = [&]() {
    vessel_art.resize(sim.vessel_count());
    for (std::size_t i = 0; i < sim.vessel_count(); ++i)
      vessel_art[i] = art.add(sim.vessel_hull(i), rho, grav);
    art.sync(renderer);
  };
  for (const TrafficShip& t : sim.traffic()) traffic_art.push_back(art.add(*t.hull, rho, grav));
  sync_art();

  DriveUi ui;
  ui.time_scale = flags.time_scale;
  ui.camera = flags.camera;
  ui.spawn_hulls = buoyancy::bundled_hulls();
  for (std::size_t i = 0; i < ui.spawn_hulls.size(); ++i)
    if (ui.spawn_hulls[i] == "ship120_cpp") ui.spawn_choice = int(i);
  ui.sea.from(sim.sea_spec());

  render::RenderOceanSpec ospec;
  ospec.rays = flags.rays;
  ospec.image_height_px = flags.height;
  auto ocean = std::make_unique<render::OceanAnimator>(*sim.field(), ospec);

  render::CameraRig rig = rig_for(sim.hull(), flags.camera);
  std::size_t rig_vessel = sim.selected();
  // the rig follows the selected vessel's hull (mode and orbit angles kept)
  auto follow = [&]() {
    if (rig_vessel == sim.selected()) return;
    render::CameraRig r = rig_for(sim.hull(), rig.mode);
    r.orbit_yaw_rad = rig.orbit_yaw_rad;
    r.orbit_pitch_rad = rig.orbit_pitch_rad;
    rig = r;
    rig_vessel = sim.selected();
  };
  bool wireframe = false;
  FixedStepLoop loop(0.1);
  DrivePanels panels(300, loop.log_interval_s());  // 30 s of history at 10 Hz
  int run = 1;
  std::size_t rows = 0;
  TelemetrySample last;
  auto record = [&]() {
    last = sim.sample();
    if (telemetry) telemetry->append(run, last);
    ++rows;
    panels.push(last);
  };
  int shots = 0;
  bool shot_at_done = false;
  double mouse_x0 = 0.0, mouse_y0 = 0.0;

  const auto t_start = Clock::now();
  auto last_frame = t_start;
  // fps and real-time factor over a sliding second
  double acc_wall = 0.0, acc_sim = 0.0, fps_sum = 0.0, phys_ms_sum = 0.0, draw_ms_sum = 0.0;
  int acc_frames = 0, fps_n = 0;
  long frames_total = 0;
  int interrupted = 0;
  record();
  loop.restart(sim);
  while (!ctx.should_close() && !actions.quit) {
    ctx.poll_events();
    if ((interrupted = interrupt_signal()) != 0) break;
    const auto now = Clock::now();
    const double wall_dt = std::min(0.25, std::chrono::duration<double>(now - last_frame).count());
    last_frame = now;
    if (flags.duration_s > 0.0 &&
        std::chrono::duration<double>(now - t_start).count() >= flags.duration_s)
      break;

    // --- actions ------------------------------------------------------------------------------
    if (actions.select != 0) {
      sim.select_next(actions.select);
      ui.status = "selected " + sim.vessel_name(sim.selected());
      panels.clear();
    }
    for (; actions.spawn > 0; --actions.spawn) {
      try {
        const std::size_t k = sim.spawn(ui.spawn_hulls.at(std::size_t(ui.spawn_choice)));
        sync_art();
        sim.select(k);
        panels.clear();
        ui.status = "spawned and selected " + sim.vessel_name(k);
      } catch (const Error& e) {
        ui.status = e.what();
      }
    }
    follow();
    if (actions.throttle_steps != 0) {
      if (sim.controllable_pitch())
        sim.set_pitch_ratio(sim.pitch_ratio_cmd() + 0.1 * actions.throttle_steps);
      else
        sim.set_shaft_rpm(sim.shaft_rpm_cmd() + 0.1 * sim.max_rpm() * actions.throttle_steps);
    }
    if (actions.shaft_steps != 0)
      sim.set_shaft_rpm(sim.shaft_rpm_cmd() + 0.1 * sim.max_rpm() * actions.shaft_steps);
    if (actions.rudder_steps != 0)
      sim.set_rudder_rad(sim.rudder_cmd_rad() + ocean::deg_to_rad(5.0) * actions.rudder_steps);
    if (actions.amidships) sim.set_rudder_rad(0.0);
    rig.mode = render::CameraMode((int(rig.mode) + actions.cycle_camera) % 4);
    ui.camera = rig.mode;
    if (actions.pause % 2) ui.paused = !ui.paused;
    ui.time_scale =
        std::clamp(ui.time_scale * std::pow(2.0, actions.faster - actions.slower), 0.25, 8.0);
    if (actions.help % 2) ui.show_help = !ui.show_help;
    if (actions.wireframe % 2) wireframe = !wireframe;
    if (actions.reset) {
      sim.reset();
      sync_art();
      follow();
      ++run;  // the log keeps the earlier runs (t_s restarts at 0 with a new run number)
      panels.clear();
      record();
      loop.restart(sim);
    }
    if (rig.mode == render::CameraMode::kOrbit && !imgui.wants_mouse()) {
      const render::PointerState p = ctx.pointer();
      if (p.left_down) {
        rig.orbit_yaw_rad += 0.005 * (p.x - mouse_x0);
        rig.orbit_pitch_rad = std::clamp(rig.orbit_pitch_rad + 0.005 * (p.y - mouse_y0), 0.02, 1.5);
      }
      mouse_x0 = p.x;
      mouse_y0 = p.y;
      rig.orbit_distance_m =
          std::clamp(rig.orbit_distance_m * std::pow(0.9, actions.scroll), 30.0, 3000.0);
    }
    const int screenshot_keys = actions.screenshot;
    actions.clear();

    // --- physics: fixed substeps in real time × time scale ----------------------------------
    const auto p0 = Clock::now();
    const double sim_t0 = sim.time();
    if (!ui.paused) loop.advance(sim, wall_dt, ui.time_scale, record);
    if (dis_net) dis_net->update(sim);
    ui.phys_ms = std::chrono::duration<double, std::milli>(Clock::now() - p0).count();
    phys_ms_sum += ui.phys_ms;
    ++frames_total;
    const auto d0 = Clock::now();
    acc_sim += sim.time() - sim_t0;
    acc_wall += wall_dt;
    ++acc_frames;
    if (acc_wall >= 1.0) {
      ui.fps = acc_frames / acc_wall;
      ui.rtf = acc_sim / acc_wall;
      if (std::chrono::duration<double>(now - t_start).count() > 3.0) {
        fps_sum += ui.fps;
        ++fps_n;
      }
      acc_wall = acc_sim = 0.0;
      acc_frames = 0;
    }

    // --- scene ----------------------------------------------------------------------------------
    const engine::VesselTelemetry vs = sim.ship_state();
    render::SceneView view;
    view.camera = vessel_camera(rig, sim.hull(), vs.pose.R_WB, vs.pose.p_WB);
    const double aspect = double(ctx.width()) / double(std::max(1, ctx.height()));
    ocean->request(sim.time(), view.camera.eye_W);
    view.ocean = &ocean->view(view.camera, aspect, wireframe);
    for (std::size_t i = 0; i < sim.vessel_count(); ++i)
      art.instances(vessel_art[i], sim.vessel_pose(i), own_palette(), view.meshes);
    const std::vector<HullPose> tp = sim.traffic_poses();
    for (std::size_t i = 0; i < tp.size(); ++i)
      art.instances(traffic_art[i], tp[i], traffic_palette(), view.meshes);
    if (sim.has_ghost())
      art.instances(vessel_art[sim.selected()], sim.ghost_pose(), ghost_palette(0.35f),
                    view.meshes);
    if (dis_net) dis_net->draw(renderer, view.meshes);
    renderer.draw(view);

    // --- panels ---------------------------------------------------------------------------------
    imgui.new_frame();
    if (panels.draw(sim, last, ui, actions, ctx.width(), ctx.height())) {
      ocean.reset();  // the sea changed: a new surface for the new field
      ocean = std::make_unique<render::OceanAnimator>(*sim.field(), ospec);
    }
    if (dis_net) dis_net->panel(view.camera, aspect);
    imgui.render();

    // --- screenshots: the frame as shown, panels included
    const bool timed = flags.shot_at_s >= 0.0 && !shot_at_done && sim.time() >= flags.shot_at_s;
    if (screenshot_keys > 0 || timed) {
      if (timed) shot_at_done = true;
      const fs::path p = numbered(flags.shot_base, ++shots);
      render::write_png(p, renderer.read_image());
      ui.status = "saved " + p.string();
      std::fprintf(stderr, "seaway drive: screenshot %s\n", p.string().c_str());
    }
    ctx.swap();
    draw_ms_sum += std::chrono::duration<double, std::milli>(Clock::now() - d0).count();
  }
  if (!interrupted) interrupted = interrupt_signal();
  if (telemetry) telemetry->close();  // a failed write says so (and exits 1)
  std::fprintf(stderr,
               "seaway drive: %.1f s simulated, mean %.1f fps (physics %.1f ms, scene + draw + "
               "panels %.1f ms a frame), %zu telemetry rows, %llu ocean frames (%.1f ms each on "
               "their thread)\n",
               sim.time(), fps_n ? fps_sum / fps_n : ui.fps,
               phys_ms_sum / std::max(1L, frames_total), draw_ms_sum / std::max(1L, frames_total),
               rows, static_cast<unsigned long long>(ocean->frames_animated()),
               ocean->mean_animate_ms());
  if (interrupted) {
    std::fprintf(stderr, "seaway drive: interrupted (%s)%s%s\n", signal_name(interrupted),
                 telemetry ? ": telemetry finished in " : "",
                 telemetry ? telemetry->path().c_str() : "");
    exit_interrupted(interrupted);  // 130 / 143; the RAO builds still running are not waited for
  }
  return 0;
}

}  // namespace seaway::apps
