// Issue 29's cost: a 1280×720 frame (OSMesa, llvmpipe, 4× MSAA) of ship120 under way in a
// Hs 3 m sea (default_drive with its JONSWAP Hs raised from 2.5 to 3 m, Tp 8 s, 128
// components) with five RAO traffic ships, with and without the wakes (Kelvin pattern, foam
// trail, bow foam and spray: render/ WakeSource) and whitecaps (ocean/whitecaps.h).
//
// Family RenderWake/… (ratios against its baseline, same run, same scene):
//   baseline_no_wake   the whole frame without wakes and whitecaps: the scene's view (ocean
//                      animated for the eye, culled), draw, read back
//   wake_and_foam      the same with every vessel's wake and the whitecaps (their grid of 192²
//                      kinematics points updated at 5 Hz of scene time, drive's rate; the frames
//                      go forward 0.04 s each over 10 s, so that no timed frame jumps back in
//                      time and spins the foam up again over 12 s, which a 2 s loop did every
//                      50 frames: 6 ms of CPU a frame that no running scene has)
//   wake_only          wakes, no whitecaps
//   *_draw             draw + read back only (the view built once, outside the timing)
//   wake_and_foam_fxaa the frame without MSAA, anti-aliased by the two FXAA passes
//                      instead (drive's default)
//   wake_and_foam_no_aa the frame without any anti-aliasing
//   boxes_*            the same scene with the ships drawn as before the visual models (the
//                      physics mesh in two flat tones and ship120_visual.obj's boxes): the
//                      before/after ratio of the models (assets/models/*.glb)
// Camera: chase (the wake and the traffic in view). Counters: wake_tris (ribbon triangles
// into the wake texture), spray (droplets drawn), ocean_tris, mesh_tris, cpu_ms (the whole
// process's CPU time per frame, llvmpipe's threads included: on a loaded machine the wall time
// includes waiting for the cores, the CPU time does not).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>

#include "apps/snapshot_scene.h"
#include "apps/vessel_art.h"
#include "buoyancy/hull.h"
#include "render/cameras.h"
#include "render/context.h"
#include "render/renderer.h"

namespace {

using namespace seaway;

constexpr int kW = 1280, kH = 720;

struct WakeFixture {
  static constexpr int kFrames = 250;  // 60 s + k × 0.04 s: a 10 s loop
  static sim::Scenario scenario(bool boxes) {
    sim::Scenario s = apps::load_app_scenario("", "");
    if (boxes) {  // every hull's visual model replaced by the old superstructure boxes
      const std::string old_art = (buoyancy::asset_dir() / "hulls" / "ship120_visual.obj").string();
      for (auto* list : {&s.vessels, &s.traffic})
        for (sim::VesselSpec& v : *list) {
          auto h = std::make_shared<buoyancy::Hull>(*v.hull);
          h->visual_mesh_file = h->name.rfind("ship120", 0) == 0 ? old_art : "";
          h->name += "_boxes";
          v.hull = h;
        }
    }
    s.sea.hs_m = 3.0;
    // five traffic ships: the three of default_drive and two more, on parallel courses
    const std::size_t n = s.traffic.size();
    for (std::size_t i = 0; s.traffic.size() < 5; ++i) {
      sim::VesselSpec v = s.traffic[i % n];
      v.name += "_2";
      v.x_m += 300.0;
      v.y_m -= 250.0;
      s.traffic.push_back(v);
    }
    return s;
  }
  static apps::SnapshotOptions options() {
    apps::SnapshotOptions o;
    o.times_s.clear();
    for (int k = 0; k < kFrames; ++k) o.times_s.push_back(60.0 + 0.04 * k);
    return o;
  }
  std::unique_ptr<render::GlContext> ctx = render::make_osmesa_context(kW, kH);
  render::Renderer renderer;
  apps::SnapshotScene scene;
  WakeFixture(bool boxes, bool fxaa, int msaa = 4)
      : renderer(*ctx, msaa, fxaa), scene(scenario(boxes), options()) {
    scene.attach(renderer);
  }
};

WakeFixture& wake_fixture(bool boxes, bool fxaa, bool no_aa = false) {
  if (no_aa) {
    static WakeFixture none(false, false, 0);
    return none;
  }
  if (fxaa) {
    static WakeFixture fast_aa(false, true);
    return fast_aa;
  }
  static WakeFixture models(false, false);
  if (!boxes) return models;
  static WakeFixture old_art(true, false);
  return old_art;
}

double cpu_s() {  // the process's user + system CPU time, every thread [s]
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void wake_frame(benchmark::State& state, bool wakes, bool caps, bool animate, bool boxes = false,
                bool fxaa = false, bool no_aa = false) {
  WakeFixture& f = wake_fixture(boxes, fxaa, no_aa);
  f.ctx->make_current();
  f.scene.set_effects(wakes, caps);
  const double aspect = double(kW) / kH;
  const auto mode = render::CameraMode::kChase;
  int k = 0;
  render::SceneView v = f.scene.view(60.0, mode, aspect, false);
  const double cpu0 = cpu_s();
  for (auto _ : state) {
    if (animate) {
      k = (k + 1) % WakeFixture::kFrames;
      v = f.scene.view(60.0 + 0.04 * k, mode, aspect, false);
    }
    f.renderer.draw(v);
    benchmark::DoNotOptimize(f.renderer.read_image());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["wake_tris"] = double(f.renderer.last_stats().wake_triangles);
  state.counters["spray"] = double(f.renderer.last_stats().spray_particles);
  state.counters["ocean_tris"] = double(f.renderer.last_stats().ocean_triangles);
  state.counters["mesh_tris"] = double(f.renderer.last_stats().mesh_triangles);
  state.counters["cpu_ms"] =
      1e3 * (cpu_s() - cpu0) / double(std::max<int64_t>(1, state.iterations()));
  f.scene.set_effects(true, true);
}

void base(benchmark::State& s) { wake_frame(s, false, false, true); }
void both(benchmark::State& s) { wake_frame(s, true, true, true); }
void wake_only(benchmark::State& s) { wake_frame(s, true, false, true); }
void base_draw(benchmark::State& s) { wake_frame(s, false, false, false); }
void both_draw(benchmark::State& s) { wake_frame(s, true, true, false); }
void boxes_both(benchmark::State& s) { wake_frame(s, true, true, true, true); }
void boxes_both_draw(benchmark::State& s) { wake_frame(s, true, true, false, true); }
void fxaa_both(benchmark::State& s) { wake_frame(s, true, true, true, false, true); }
void no_aa_both(benchmark::State& s) { wake_frame(s, true, true, true, false, false, true); }

}  // namespace

#define SEAWAY_WAKE_BENCH(fn, name) \
  BENCHMARK(fn)->Name(name)->Unit(benchmark::kMillisecond)->UseRealTime()
SEAWAY_WAKE_BENCH(base, "RenderWake/baseline_no_wake");
SEAWAY_WAKE_BENCH(both, "RenderWake/wake_and_foam");
SEAWAY_WAKE_BENCH(wake_only, "RenderWake/wake_only");
SEAWAY_WAKE_BENCH(base_draw, "RenderWake/no_wake_draw");
SEAWAY_WAKE_BENCH(both_draw, "RenderWake/wake_and_foam_draw");
SEAWAY_WAKE_BENCH(boxes_both, "RenderWake/boxes_wake_and_foam");
SEAWAY_WAKE_BENCH(boxes_both_draw, "RenderWake/boxes_wake_and_foam_draw");
SEAWAY_WAKE_BENCH(fxaa_both, "RenderWake/wake_and_foam_fxaa");
SEAWAY_WAKE_BENCH(no_aa_both, "RenderWake/wake_and_foam_no_aa");
