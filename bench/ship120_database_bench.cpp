// Issue 14, "Performance": real-time factor of ship120 (4198 triangles, 7 m/s, 150 rpm,
// heading 0.5 rad) in the 32-component JONSWAP sea of engine_world_bench.cpp (Hs 3 m, Tp 9 s,
// s = 10) at 200 Hz on one core, with its strip-theory database (state-space radiation memory
// + scattered diffraction of the 32 components, engine/hydro_forces.h) against the same run
// without a database (the baseline). The ratio = RTF with / RTF without; goal ≥ 0.9
// (radiation must cost almost nothing). The database (strip theory, default settings) and its
// state-space fit are built once, outside the timing.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "bench/ship120_fixture.h"
#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "engine/world.h"
#include "ocean/sea_state.h"
#include "sim/runner.h"

namespace {

using namespace seaway;

constexpr double kDt = 1.0 / 200.0;

std::shared_ptr<const ocean::WaveField> sea() { return bench::jonswap32(); }

const buoyancy::Hull& ship() { return bench::ship120(); }
std::shared_ptr<const hydro::Database> database() { return bench::ship120_database(); }

// range(0): 1 with the database, 0 without
void Ship120Database(benchmark::State& st) {
  const bool with = st.range(0) != 0;
  if (with && !database()) {
    st.SkipWithError("ship120 has no hydrodynamic database");
    return;
  }
  engine::World w(sea());
  sim::VesselSpec v;
  v.hull = std::shared_ptr<const buoyancy::Hull>(&ship(), [](const buoyancy::Hull*) {});
  v.heading_rad = 0.5;
  const Pose p = sim::initial_pose(v, 1025, 9.81);
  Twist tw;
  tw.v_WB = p.R_WB * Eigen::Vector3d(7.0, 0, 0);
  const int k = w.add_vessel(bench::ship120(), bench::ship120_vessel().actuators,
                             with ? database() : nullptr, "ship120", p, tw);
  engine::Controls c;
  c.shaft_rpm = 150;
  w.set_controls(k, c);
  w.step(200);  // the first transients and any lazy set-up outside the timing
  for (auto _ : st) w.step();
  st.SetItemsProcessed(st.iterations());
  st.counters["rtf"] =
      benchmark::Counter(kDt * double(st.iterations()), benchmark::Counter::kIsRate);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("Ship120Database/baseline_no_database", Ship120Database)
      ->Arg(0)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Ship120Database/strip_theory_database_32_components",
                               Ship120Database)
      ->Arg(1)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  return true;
}();

}  // namespace
