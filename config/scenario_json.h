#pragma once
// Scenario files (JSON) into the plain sim::Scenario: a world (sea state, depth, duration,
// time step, seed), vessels (hull, initial pose and speed, controls, schedule or manoeuvre),
// outputs, expectations, golden. Every key, unit and default: docs/engine.md, "Scenario files".
// Strict: unknown keys and bad values are one line naming the file and the key's full path
// ("run.json: vessels[0].hull.mas: unknown key").
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "config/hull_json.h"
#include "sim/scenario.h"

namespace seaway::config {

/// Reads a scenario. file names the source in messages; base_dir resolves hull file paths.
/// With kResolve (the default) every vessel's hydrodynamic database is resolved
/// (VesselSpec::database, config::shared_hydrodynamics) after the rest has been checked, so a
/// World built from the scenario has the same physics whoever builds it.
sim::Scenario read_scenario(const nlohmann::json& j, const std::string& file,
                            const std::filesystem::path& base_dir,
                            Hydrodynamics hydrodynamics = Hydrodynamics::kResolve);
/// Reads a scenario file: a bundled name ("box_barge_waves" → assets/scenarios/…json, or when
/// not there assets/scenarios/regress/…json, e.g. "ship120_turning_circle"), or a path.
sim::Scenario load_scenario(const std::string& name_or_path,
                            Hydrodynamics hydrodynamics = Hydrodynamics::kResolve);

}  // namespace seaway::config
