#pragma once
// ship120 as bundled (hull and actuators), its hydrodynamic database (strip theory at the hull
// file's settings, from the on-disk cache when it is there) and the benchmarks' 32-component
// sea, built once per process for the benchmarks that need them (engine_world_bench.cpp,
// panel_forces_bench.cpp, ship120_database_bench.cpp, ghost_bench.cpp).
#include <memory>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "engine/vessel_design.h"
#include "hydro/database.h"
#include "ocean/sea_state.h"
#include "ocean/wave_field.h"

namespace seaway::bench {

/// ship120's hull and actuators without its database (the constant-estimate physics the
/// EngineWorld and PanelForces benchmarks have always measured; ship120_database() is apart).
inline const engine::VesselDesign& ship120_vessel() {
  static const engine::VesselDesign v =
      config::load_vessel("ship120", config::Hydrodynamics::kSpecOnly);
  return v;
}

inline const buoyancy::Hull& ship120() { return ship120_vessel().hull; }

/// The panel and engine benchmarks' sea: JONSWAP Hs 3 m, Tp 9 s, γ 3.3, spreading s = 10,
/// 32 components, seed 11.
inline std::shared_ptr<const ocean::WaveField> jonswap32() {
  static const auto f = [] {
    ocean::SeaStateSpec s;
    s.type = ocean::SeaType::kJonswap;
    s.hs_m = 3.0;
    s.tp_s = 9.0;
    s.gamma = 3.3;
    s.spreading_s = 10.0;
    s.components = 32;
    s.seed = 11;
    return std::make_shared<const ocean::WaveField>(ocean::build_wave_field(s));
  }();
  return f;
}

/// Null when the hull has no database.
inline std::shared_ptr<const hydro::Database> ship120_database() {
  static const std::shared_ptr<const hydro::Database> db = [] {
    return config::shared_hydrodynamics(ship120());
  }();
  return db;
}

}  // namespace seaway::bench
