#pragma once
// Hull files (JSON): geometry (mesh file or generator), mass properties, damping, drag,
// hydrodynamics — into the plain buoyancy::Hull the physics takes — and actuators (propellers,
// rudders) into the engine::ActuatorSpecs beside it: together an engine::VesselDesign
// (engine/vessel_design.h). Every key, unit and default: docs/hulls.md. Reading is strict:
// unknown keys and bad values are one error line "<file>: <key>: <problem>".
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "buoyancy/hull.h"
#include "engine/vessel_design.h"

namespace seaway::config {

/// Reads a hull file's JSON object: the hull and its actuators. where: the file for messages;
/// base_dir resolves relative mesh paths. Errors: "<where>: <key>: <problem>", one line.
engine::VesselDesign read_vessel(const nlohmann::json& j, const std::string& where,
                                 const std::filesystem::path& base_dir);

/// Loads a hull file by bundled name ("wigley3" → assets/hulls/wigley3.json, see
/// buoyancy::bundled_hulls) or by path (anything with a '/' or ending in .json).
engine::VesselDesign load_vessel(const std::string& name_or_path);

/// read_vessel's hull alone (the actuators read, checked and dropped): for what needs no
/// propeller or rudder (hydrostatics, RAOs, hydrodynamic databases).
buoyancy::Hull read_hull(const nlohmann::json& j, const std::string& where,
                         const std::filesystem::path& base_dir);

/// load_vessel's hull alone.
buoyancy::Hull load_hull(const std::string& name_or_path);

}  // namespace seaway::config
