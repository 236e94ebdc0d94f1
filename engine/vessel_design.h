#pragma once
// What a hull file defines (docs/hulls.md): the hull — geometry, mass properties, damping,
// hydrodynamics (buoyancy::Hull) — and the actuators that propel and steer it
// (engine::ActuatorSpecs). Read by config::load_vessel / read_vessel (config/hull_json.h);
// engine::World::add_vessel and engine::run_towing_case take one. Not to be confused with
// engine::VesselDef (engine/step.h), the per-vessel model a World builds from it.
#include "buoyancy/hull.h"
#include "engine/actuator_specs.h"

namespace seaway::engine {

struct VesselDesign {
  buoyancy::Hull hull;
  ActuatorSpecs actuators;
};

}  // namespace seaway::engine
