// The session of `seaway drive` (apps/drive_session.h): setup, the frame loop, the summary.
#include "apps/drive_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <vector>

#include "apps/drive_input.h"
#include "apps/drive_loop.h"
#include "apps/drive_net.h"
#include "apps/drive_panels.h"
#include "apps/drive_telemetry.h"
#include "apps/nav_lights.h"
#include "apps/progress.h"
#include "apps/snapshot_scene.h"
#include "apps/wake_track.h"
#include "buoyancy/mesh_io.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "ocean/constants.h"
#include "ocean/whitecaps.h"
#include "render/glfw_context.h"
#include "render/image.h"
#include "render/imgui_layer.h"
#include "render/ocean_animator.h"
#include "render/renderer.h"
#include "sim/scenario.h"

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path numbered(const fs::path& base, int k) {
  char num[16];
  std::snprintf(num, sizeof num, "_%04d", k);
  const std::string ext = base.extension().empty() ? ".png" : base.extension().string();
  return base.parent_path() / (base.stem().string() + num + ext);
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : "SIGTERM"; }

}  // namespace

// the session's state, declared in the order it is set up (and torn down in reverse)
struct DriveSession::Impl {
  DriveFlags flags;
  sim::Scenario scenario;
  std::unique_ptr<TelemetryLog> telemetry;
  std::unique_ptr<render::GlfwContext> ctx_ptr;
  std::unique_ptr<DriveSim> sim_ptr;
  std::unique_ptr<DriveNet> dis_net;
  DriveActions actions;
  render::ImGuiLayer* ui_layer = nullptr;
  std::unique_ptr<render::Renderer> renderer_ptr;
  std::unique_ptr<render::ImGuiLayer> imgui_ptr;
  double rho = 0.0, grav = ocean::kGravity;
  HullArt art;
  std::vector<int> vessel_art, traffic_art;
  DriveUi ui;
  render::RenderOceanSpec ospec;
  std::unique_ptr<render::OceanAnimator> ocean;
  render::CameraRig rig;
  std::size_t rig_vessel = 0;
  bool wireframe = false;
  // wakes (one track per physics vessel) and whitecaps, looks only
  std::vector<WakeTrack> tracks;
  std::vector<const buoyancy::Hull*> track_hulls;
  std::vector<WakeHullShape> traffic_shapes;
  std::shared_ptr<const ocean::WaveField> caps_field;
  std::unique_ptr<ocean::Whitecaps> caps;
  render::FoamGrid caps_grid;
  double caps_t = -1.0;
  std::map<const buoyancy::Hull*, std::vector<NavLight>> nav_rigs;  // navigation lights per hull
  FixedStepLoop loop{0.1};
  DrivePanels panels{300, loop.log_interval_s()};  // 30 s of history at 10 Hz

  Impl(const DriveFlags& f, const ArgParser& a);
  void sync_art();
  DriveSummary frame_loop();
};

DriveSession::Impl::Impl(const DriveFlags& f, const ArgParser& a) : flags(f) {
  // the scenario (a bad one fails before a window opens), the telemetry file (an unwritable
  // path fails here, too), then the window: without a display, fail before any physics
  try {
    scenario = load_app_scenario(flags.sim.scenario, flags.sim.sea_file, flags.sim.heading_deg);
  } catch (const Error& e) {
    throw Error(std::string("drive: ") + e.what());
  }
  if (!flags.telemetry.empty()) telemetry = std::make_unique<TelemetryLog>(flags.telemetry);
  try {
    ctx_ptr = std::make_unique<render::GlfwContext>(flags.width, flags.height, "seaway drive");
  } catch (...) {
    if (telemetry) telemetry->discard();  // nothing ran: leave no file behind
    throw;
  }
  install_interrupt_handlers();  // from here on SIGINT/SIGTERM end the loop (run)
  sim_ptr = std::make_unique<DriveSim>(scenario);
  dis_net = DriveNet::from_args(a, scenario);

  ctx_ptr->set_key_handler([this](const render::KeyEvent& e) {
    if (ui_layer && ui_layer->wants_text_input()) return;
    map_key(e, actions);
  });
  ctx_ptr->set_scroll_handler([this](double dy) { actions.scroll += dy; });
  renderer_ptr = std::make_unique<render::Renderer>(*ctx_ptr, flags.msaa, flags.fxaa);
  imgui_ptr = std::make_unique<render::ImGuiLayer>(*ctx_ptr);  // chains its callbacks to the above
  ui_layer = imgui_ptr.get();

  // meshes of every hull: split at the waterline, the superstructure
  rho = sim_ptr->field()->options().density_kg_m3;
  for (const TrafficShip& t : sim_ptr->traffic()) {
    traffic_art.push_back(art.add(*t.hull, rho, grav));
    traffic_shapes.push_back(wake_shape(*t.hull, rest_pose(*t.hull, rho, grav).draft_m));
  }
  sync_art();

  ui.time_scale = flags.time_scale;
  ui.camera = flags.camera;
  ui.spawn_hulls = buoyancy::bundled_hulls();
  for (std::size_t i = 0; i < ui.spawn_hulls.size(); ++i)
    if (ui.spawn_hulls[i] == "ship120_cpp") ui.spawn_choice = int(i);
  ui.sea.from(sim_ptr->sea_spec());
  ui.env.from(*sim_ptr);

  ospec.rays = flags.rays;
  ospec.image_height_px = flags.height;
  ocean = std::make_unique<render::OceanAnimator>(*sim_ptr->field(), ospec);

  rig = rig_for(sim_ptr->hull(), flags.camera);
  rig_vessel = sim_ptr->selected();
}

// (after a spawn or a reset: a hull's meshes are uploaded once, the first time it appears)
void DriveSession::Impl::sync_art() {
  vessel_art.resize(sim_ptr->vessel_count());
  for (std::size_t i = 0; i < sim_ptr->vessel_count(); ++i)
    vessel_art[i] = art.add(sim_ptr->vessel_hull(i), rho, grav);
  art.sync(*renderer_ptr);
}

DriveSummary DriveSession::Impl::frame_loop() {
  render::GlfwContext& ctx = *ctx_ptr;
  DriveSim& sim = *sim_ptr;
  render::Renderer& renderer = *renderer_ptr;
  render::ImGuiLayer& imgui = *imgui_ptr;
  // the rig follows the selected vessel's hull (mode and orbit angles kept)
  auto follow = [&]() {
    if (rig_vessel == sim.selected()) return;
    render::CameraRig r = rig_for(sim.hull(), rig.mode);
    r.orbit_yaw_rad = rig.orbit_yaw_rad;
    r.orbit_pitch_rad = rig.orbit_pitch_rad;
    rig = r;
    rig_vessel = sim.selected();
  };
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
  while (!ctx.should_close()) {
    ctx.poll_events();
    if ((interrupted = interrupt_signal()) != 0) break;
    // Esc / Q (the keys arrive in poll_events; the actions are cleared each frame below, so
    // the quit is taken here — it was lost and the keys did nothing)
    if (actions.quit) break;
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
    if (actions.wind_steps != 0 || actions.wind_dir_steps != 0) {
      ocean::WindSpec w = sim.wind_spec();
      w.speed_m_s = std::clamp(w.speed_m_s + 2.0 * actions.wind_steps, 0.0, 40.0);
      w.from_rad += ocean::deg_to_rad(15.0) * actions.wind_dir_steps;
      sim.set_wind(w);
      ui.env.from(sim);
    }
    if (actions.current_steps != 0 || actions.current_dir_steps != 0) {
      ui.env.from(sim);
      sim.set_current(std::clamp(ui.env.current_m_s + 0.25 * actions.current_steps, 0.0, 3.0),
                      ocean::deg_to_rad(ui.env.current_to_deg + 15.0 * actions.current_dir_steps));
      ui.env.from(sim);
    }
    rig.mode = render::CameraMode((int(rig.mode) + actions.cycle_camera) % 5);
    flags.light = render::TimeOfDay((int(flags.light) + actions.light) % 3);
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
    ocean->request(sim.time(), view.camera, aspect);
    view.ocean = &ocean->view(view.camera, aspect, wireframe);
    for (std::size_t i = 0; i < sim.vessel_count(); ++i)
      art.instances(vessel_art[i], sim.vessel_pose(i), own_palette(), view.meshes);
    const std::vector<HullPose> tp = sim.traffic_poses();
    for (std::size_t i = 0; i < tp.size(); ++i)
      art.instances(traffic_art[i], tp[i], traffic_palette(), view.meshes,
                    i < sim.traffic().size() ? traffic_lod(sim.traffic()[i].hull->extent_m().x(),
                                                           tp[i].p_WH, view.camera, ctx.height())
                                             : ArtLod::kLow);
    // the ghost at the low LOD; from the bridge only its hull (drawn over the ship, its
    // superstructure would stand around the eye)
    if (sim.has_ghost())
      art.instances(vessel_art[sim.selected()], sim.ghost_pose(), ghost_palette(0.35f), view.meshes,
                    rig.mode == render::CameraMode::kBridge ? ArtLod::kHullOnly : ArtLod::kLow);
    if (dis_net) dis_net->draw(renderer, view.meshes);
    view.time_s = sim.time();
    view.lighting = render::Lighting::preset(flags.light);
    if (flags.light != render::TimeOfDay::kDay) {
      auto rig_of = [&](const buoyancy::Hull& h) -> const std::vector<NavLight>& {
        auto it = nav_rigs.find(&h);
        if (it == nav_rigs.end()) it = nav_rigs.emplace(&h, nav_light_rig(h)).first;
        return it->second;
      };
      for (std::size_t i = 0; i < sim.vessel_count(); ++i)
        visible_nav_lights(rig_of(sim.vessel_hull(i)), sim.vessel_pose(i), view.camera.eye_W,
                           view.lights);
      for (std::size_t i = 0; i < tp.size() && i < sim.traffic().size(); ++i)
        visible_nav_lights(rig_of(*sim.traffic()[i].hull), tp[i], view.camera.eye_W, view.lights);
    }
    if (flags.wakes) {
      // one wake track per physics vessel (rebuilt when the vessels change: spawn, reset)
      bool same = track_hulls.size() == sim.vessel_count();
      for (std::size_t i = 0; same && i < sim.vessel_count(); ++i)
        same = track_hulls[i] == &sim.vessel_hull(i);
      if (!same) {
        tracks.clear();
        track_hulls.clear();
        for (std::size_t i = 0; i < sim.vessel_count(); ++i) {
          const buoyancy::Hull& h = sim.vessel_hull(i);
          tracks.emplace_back(wake_shape(h, rest_pose(h, rho, grav).draft_m));
          track_hulls.push_back(&h);
        }
      }
      for (std::size_t i = 0; i < sim.vessel_count(); ++i) {
        const engine::VesselTelemetry s = sim.vessel_state(i);
        tracks[i].record(sim.time(), s.pose.R_WB, s.pose.p_WB, s.twist.v_WB, s.twist.w_WB,
                         *sim.field());
        view.wakes.push_back(tracks[i].source());
      }
      const auto& traffic = sim.traffic();
      for (std::size_t i = 0; i < tp.size() && i < traffic.size(); ++i) {
        const WakeHullShape& sh = traffic_shapes[i];
        Eigen::Vector3d bow = tp[i].p_WH + tp[i].R_WH * (sh.bow_B + traffic[i].hull->cg_H);
        bow.z() = sim.field()->elevation(bow.x(), bow.y(), sim.time());
        const Eigen::Vector2d dir(std::sin(traffic[i].heading_rad),
                                  std::cos(traffic[i].heading_rad));
        view.wakes.push_back(straight_course_wake(sh, bow, dir, traffic[i].speed_m_s, sim.time()));
      }
    }
    if (flags.whitecaps) {
      if (caps_field != sim.field()) {  // a new sea: new whitecaps
        caps_field = sim.field();
        ocean::WhitecapOptions wo;
        wo.nx = wo.ny = 128;
        caps = std::make_unique<ocean::Whitecaps>(*caps_field, wo);
        caps_t = -1.0;
      }
      // at most 5 updates a simulated second (the foam decays over 3.85 s)
      if (caps_t < 0.0 || sim.time() < caps_t || sim.time() - caps_t >= 0.2) {
        Eigen::Vector2d fwd = view.camera.forward().head<2>();
        fwd = fwd.norm() > 0.2 ? Eigen::Vector2d(fwd.normalized()) : Eigen::Vector2d::Zero();
        caps->update(sim.time(),
                     view.camera.eye_W.head<2>() + 0.35 * caps->nx() * caps->spacing_m() * fwd);
        caps_t = sim.time();
      }
      caps_grid.coverage = caps->coverage().data();
      caps_grid.nx = caps->nx();
      caps_grid.ny = caps->ny();
      caps_grid.origin_W = caps->origin_W();
      caps_grid.spacing_m = caps->spacing_m();
      caps_grid.serial = caps->serial();
      view.whitecaps = &caps_grid;
    }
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
  DriveSummary s;
  s.sim_time_s = sim.time();
  s.mean_fps = fps_n ? fps_sum / fps_n : ui.fps;
  s.physics_ms = phys_ms_sum / std::max(1L, frames_total);
  s.draw_ms = draw_ms_sum / std::max(1L, frames_total);
  s.telemetry_rows = rows;
  s.ocean_frames = static_cast<unsigned long long>(ocean->frames_animated());
  s.ocean_ms = ocean->mean_animate_ms();
  s.signal = interrupted;
  if (telemetry) s.telemetry_path = telemetry->path().string();
  return s;
}

DriveSession::DriveSession(const DriveFlags& flags, const ArgParser& a)
    : impl_(std::make_unique<Impl>(flags, a)) {}
DriveSession::~DriveSession() = default;
DriveSummary DriveSession::run() { return impl_->frame_loop(); }

void write_drive_report(const DriveSummary& s) {
  std::fprintf(stderr,
               "seaway drive: %.1f s simulated, mean %.1f fps (physics %.1f ms, scene + draw + "
               "panels %.1f ms a frame), %zu telemetry rows, %llu ocean frames (%.1f ms each on "
               "their thread)\n",
               s.sim_time_s, s.mean_fps, s.physics_ms, s.draw_ms, s.telemetry_rows, s.ocean_frames,
               s.ocean_ms);
  if (s.signal)
    std::fprintf(stderr, "seaway drive: interrupted (%s)%s%s\n", signal_name(s.signal),
                 !s.telemetry_path.empty() ? ": telemetry finished in " : "",
                 s.telemetry_path.c_str());
}

}  // namespace seaway::apps
