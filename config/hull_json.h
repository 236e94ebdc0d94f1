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

/// Whether a vessel reader resolves the hull's "hydrodynamics" into VesselDesign::database.
enum class Hydrodynamics {
  kResolve,   ///< import the named files or compute strip theory (cached): the default
  kSpecOnly,  ///< read and check the spec, leave database null (fuzzing; a caller that
              ///< resolves it itself later, e.g. after changing the mass properties)
};

/// Reads a hull file's JSON object: the hull, its actuators and (kResolve) its hydrodynamic
/// database (config::shared_hydrodynamics). where: the file for messages; base_dir resolves
/// relative mesh paths. Errors: "<where>: <key>: <problem>", one line.
engine::VesselDesign read_vessel(const nlohmann::json& j, const std::string& where,
                                 const std::filesystem::path& base_dir,
                                 Hydrodynamics hydrodynamics = Hydrodynamics::kResolve);

/// Loads a hull file by bundled name ("wigley3" → assets/hulls/wigley3.json, see
/// buoyancy::bundled_hulls) or by path (anything with a '/' or ending in .json): the vessel
/// design with its database, as read_vessel.
engine::VesselDesign load_vessel(const std::string& name_or_path,
                                 Hydrodynamics hydrodynamics = Hydrodynamics::kResolve);

/// read_vessel's hull alone (the actuators read, checked and dropped; the database not
/// resolved): for what needs neither (hydrostatics, computing a database, geometry).
buoyancy::Hull read_hull(const nlohmann::json& j, const std::string& where,
                         const std::filesystem::path& base_dir);

/// load_vessel's hull alone.
buoyancy::Hull load_hull(const std::string& name_or_path);

}  // namespace seaway::config
