#pragma once
// What a hull file defines (docs/hulls.md): the hull — geometry, mass properties, damping,
// the hydrodynamics spec (buoyancy::Hull) —, the actuators that propel and steer it
// (engine::ActuatorSpecs) and the hydrodynamic database its spec resolves to (imported, or
// computed by strip theory; resolved by the reader, so every World built from the same file
// has the same physics). Read by config::load_vessel / read_vessel (config/hull_json.h);
// engine::World::add_vessel and sim::run_towing_case take one. Not to be confused with
// engine::VesselModel (engine/step.h), the per-vessel model a World builds from it.
#include <memory>

#include "buoyancy/hull.h"
#include "engine/actuator_specs.h"
#include "hydro/database.h"

namespace seaway::engine {

struct VesselDesign {
  buoyancy::Hull hull;
  ActuatorSpecs actuators;
  /// The resolved "hydrodynamics" of the hull (about G, body axes); nullptr: none, the hull's
  /// constant added mass and damping estimates.
  std::shared_ptr<const hydro::Database> database;
};

}  // namespace seaway::engine
