// The RAO ghost's cost per frame for ship120 in the default drive sea (JONSWAP Hs 2.5 m, Tp 8 s,
// s = 10, 128 components): apps/vessel_art.h RaoShip, kLinear. With the database,
// hydro::LinearResponder gives each component's response (impedance at its own encounter
// frequency × tabulated excitation), cached while speed and heading stay put; the baseline is the
// response-table lookup the ghost used before (buoyancy::RaoVessel over the table of the same
// linear model: the same sum, a table interpolation per component and dof instead of a cached
// response). Cases: heading held (the cache reused: the superposition only) and heading
// changing every frame (a turn: all 128 responses recomputed). The models are built once,
// outside the timing.
#include <benchmark/benchmark.h>

#include "apps/vessel_art.h"
#include "bench/ship120_fixture.h"
#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "hydro/linear_model.h"
#include "ocean/sea_state.h"

namespace {

using namespace seaway;

const ocean::WaveField& sea() {
  static const ocean::WaveField f = [] {
    ocean::SeaStateSpec s;
    s.type = ocean::SeaType::kJonswap;
    s.hs_m = 2.5;
    s.tp_s = 8.0;
    s.gamma = 3.3;
    s.spreading_s = 10.0;
    s.components = 128;
    s.seed = 1;
    return ocean::build_wave_field(s);
  }();
  return f;
}

const buoyancy::Hull& ship() { return bench::ship120(); }
std::shared_ptr<const hydro::Database> database() { return bench::ship120_database(); }

// the ghost with the database (LinearResponder)
apps::RaoShip& responder_ghost() {
  static apps::RaoShip* g = [] {
    auto* r = new apps::RaoShip(ship(), database(), 1025.0, 9.81, apps::RaoModel::kLinear, false);
    r->bind(sea());
    return r;
  }();
  return *g;
}

// the same linear model as a response table (what the ghost interpolated before)
const buoyancy::RaoVessel& table_ghost() {
  static const buoyancy::RaoTable table = [] {
    const apps::LinearGhostGrid grid = apps::linear_ghost_grid(ship(), 9.81);
    return hydro::linear_model_table(ship(), database().get(), grid.speeds_m_s, grid.mus_rad,
                                     grid.omegas_rad_s, hydro::LinearModelOptions{}, false);
  }();
  static const buoyancy::RaoVessel v(table, sea());
  return v;
}

void Ghost_baseline_table(benchmark::State& st) {
  const auto& v = table_ghost();
  double t = 0.0, sum = 0.0;
  for (auto _ : st) {
    sum += v.motion(10.0, 20.0, 0.5236, 6.4, t).roll();
    t += 0.05;
  }
  benchmark::DoNotOptimize(sum);
  st.SetItemsProcessed(st.iterations());
}

void Ghost_responder(benchmark::State& st) {
  const bool turning = st.range(0) != 0;
  auto& g = responder_ghost();
  double t = 0.0, heading = 0.5236, sum = 0.0;
  for (auto _ : st) {
    if (turning) heading += 0.002;  // 0.11° a frame: past the cache's 0.05°
    sum += g.motion(Eigen::Vector2d(10.0, 20.0), heading, 6.4, t).roll();
    t += 0.05;
  }
  benchmark::DoNotOptimize(sum);
  st.SetItemsProcessed(st.iterations());
}

const bool registered = [] {
  benchmark::RegisterBenchmark("Ghost/baseline_table_128_components", Ghost_baseline_table)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Ghost/responder_heading_held", Ghost_responder)
      ->Arg(0)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Ghost/responder_turning", Ghost_responder)->Arg(1)->UseRealTime();
  return true;
}();

}  // namespace
