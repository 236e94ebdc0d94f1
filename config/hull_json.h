#pragma once
// Hull files (JSON): geometry (mesh file or generator), mass properties, damping, drag,
// actuators, hydrodynamics — into the plain buoyancy::Hull the physics takes. Every key, unit
// and default: docs/hulls.md. Reading is strict: unknown keys and bad values are one error line
// "<file>: <key>: <problem>".
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "buoyancy/hull.h"

namespace seaway::config {

/// Reads a hull from a JSON object. where: the file for messages; base_dir resolves relative
/// mesh paths. Errors: "<where>: <key>: <problem>", one line.
buoyancy::Hull read_hull(const nlohmann::json& j, const std::string& where,
                         const std::filesystem::path& base_dir);

/// Loads a hull by bundled name ("wigley3" → assets/hulls/wigley3.json, see
/// buoyancy::bundled_hulls) or by path (anything with a '/' or ending in .json).
buoyancy::Hull load_hull(const std::string& name_or_path);

}  // namespace seaway::config
