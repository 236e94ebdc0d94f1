// Real-time factor of the engine (issue 5): ship120 (4198 triangles) under way in a
// 32-component JONSWAP sea (Hs 3 m, Tp 9 s, spreading s = 10) at 200 Hz on one core (the
// panel forces run serially), and ten ship120s at once. Goal: ≥ 30× real time for one ship.
// Item = one simulated 1/200 s step of the whole world; counter rtf = simulated seconds per
// wall second. Baseline: the panel forces of one ship alone (buoyancy::evaluate_panels, the
// bulk of a step), so the ratio shows what the rest of the step (actuators, preconditioning,
// Bullet) costs: ship120_200Hz ≈ 1 means the engine adds nothing. ship120_x10_200Hz_2threads
// runs the vessels' force stages on a 2-thread pool (WorldOptions::pool).
// EngineDatabase (issue 14): the hemisphere (R 5 m) in the same sea with its Hulme database
// (state-space radiation memory, 30 states, + scattered excitation of the 32 components;
// engine/hydro_forces.h) against the baseline of the same hemisphere without (constant
// estimates): the ratio is the real-time factor with a database / without (goal ≥ 0.9).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <optional>

#include "bench/ship120_fixture.h"
#include "buoyancy/hull.h"
#include "buoyancy/panel_forces.h"
#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "core/thread_pool.h"
#include "engine/world.h"
#include "ocean/sea_state.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace {

using namespace seaway;

constexpr double kDt = 1.0 / 200.0;

std::shared_ptr<const ocean::WaveField> sea32() { return bench::jonswap32(); }

const engine::VesselDesign& ship_vessel() { return bench::ship120_vessel(); }
const buoyancy::Hull& ship() { return bench::ship120(); }

void EngineWorld_baseline_panel_forces(benchmark::State& st) {
  buoyancy::PanelModel m(ship());
  buoyancy::PanelState s(m);
  Pose pose;
  pose.p_WB = Eigen::Vector3d(0, 0, ship().cg_H.z() - 6.0);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(7.0, 0, 0);
  double t = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(buoyancy::evaluate_panels(m, s, *sea32(), t, pose, tw));
    t += kDt;
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["rtf"] =
      benchmark::Counter(kDt * double(st.iterations()), benchmark::Counter::kIsRate);
}

void EngineWorld_ships(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const unsigned threads = st.range(1) > 1 ? unsigned(st.range(1)) : 1u;
  std::optional<ThreadPool> pool;
  engine::WorldOptions wo;
  if (threads > 1) {
    pool.emplace(threads);
    wo.pool = &*pool;
  }
  engine::World w(sea32(), wo);
  sim::VesselSpec v;
  v.hull = std::shared_ptr<const buoyancy::Hull>(&ship(), [](const buoyancy::Hull*) {});
  for (int i = 0; i < n; ++i) {
    v.x_m = 400.0 * (i % 5);
    v.y_m = 300.0 * (i / 5);
    v.heading_rad = 0.5;
    const Pose p = sim::initial_pose(v, 1025, 9.81);
    Twist tw;
    tw.v_WB = p.R_WB * Eigen::Vector3d(7.0, 0, 0);
    const int k = w.add_vessel(ship_vessel(), "s" + std::to_string(i), p, tw);
    engine::Controls c;
    c.shaft_rpm = 150;
    w.set_controls(k, c);
  }
  w.step(200);  // settle the first transients outside the timing
  for (auto _ : st) w.step();
  st.SetItemsProcessed(st.iterations());
  st.counters["rtf"] =
      benchmark::Counter(kDt * double(st.iterations()), benchmark::Counter::kIsRate);
}

// the hemisphere with (range 1) or without (0) its hydrodynamic database
void EngineDatabase_hemisphere(benchmark::State& st) {
  static const buoyancy::Hull hull = config::load_hull("hemisphere");
  static const std::shared_ptr<const hydro::Database> db = [] {
    auto d = config::load_hydrodynamics(hull);
    return std::make_shared<const hydro::Database>(std::move(*d));
  }();
  engine::World w(sea32());
  Pose p;
  p.p_WB = Eigen::Vector3d(0, 0, hull.cg_H.z() - 5.0);
  w.add_vessel(hull, engine::ActuatorSpecs{}, st.range(0) ? db : nullptr, "hemi", p);
  w.step(200);
  for (auto _ : st) w.step();
  st.SetItemsProcessed(st.iterations());
  st.counters["rtf"] =
      benchmark::Counter(kDt * double(st.iterations()), benchmark::Counter::kIsRate);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("EngineDatabase/baseline_hemisphere_constant_estimates",
                               EngineDatabase_hemisphere)
      ->Arg(0)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("EngineDatabase/hemisphere_hulme_database",
                               EngineDatabase_hemisphere)
      ->Arg(1)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("EngineWorld/baseline_panel_forces",
                               EngineWorld_baseline_panel_forces)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("EngineWorld/ship120_200Hz", EngineWorld_ships)
      ->Args({1, 1})
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("EngineWorld/ship120_x10_200Hz", EngineWorld_ships)
      ->Args({10, 1})
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  // the vessels' force stages on a 2-thread pool (engine/step.h): the N-thread speed-up
  benchmark::RegisterBenchmark("EngineWorld/ship120_x10_200Hz_2threads", EngineWorld_ships)
      ->Args({10, 2})
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  return true;
}();

}  // namespace
