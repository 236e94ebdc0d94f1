#pragma once
// ship120 as bundled (hull and actuators) and its hydrodynamic database (strip theory at the hull
// file's settings, from the on-disk cache when it is there), built once per process for the
// benchmarks that need them (ship120_database_bench.cpp, ghost_bench.cpp).
#include <memory>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydro/loader.h"
#include "engine/vessel_design.h"
#include "hydro/database.h"

namespace seaway::bench {

inline const engine::VesselDesign& ship120_vessel() {
  static const engine::VesselDesign v = config::load_vessel("ship120");
  return v;
}

inline const buoyancy::Hull& ship120() { return ship120_vessel().hull; }

/// Null when the hull has no database.
inline std::shared_ptr<const hydro::Database> ship120_database() {
  static const std::shared_ptr<const hydro::Database> db = [] {
    auto d = config::load_hydrodynamics(ship120());
    return d ? std::make_shared<const hydro::Database>(std::move(*d)) : nullptr;
  }();
  return db;
}

}  // namespace seaway::bench
