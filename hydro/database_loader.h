#pragma once
// The hook through which code below config/ (engine/runner.cpp, engine/towing_tank.cpp) gets a
// hull's hydrodynamic database without depending on the file readers (config_hydro sits above
// engine). The application's main installs a loader (config::load_hydrodynamics wrapped, see
// apps/main.cpp); tests that need it install one too. Without a loader every hull runs with its
// constant estimates, as before the database existed (docs/architecture.md, "Hydrodynamic
// databases in the engine").
#include <functional>
#include <memory>

#include "buoyancy/hull.h"
#include "hydro/database.h"

namespace seaway::hydro {

/// Returns the hull's database (about G, body axes) or nullptr when it has none; may throw
/// seaway::Error naming the files.
using DatabaseLoader = std::function<std::shared_ptr<const Database>(const buoyancy::Hull&)>;

/// Installs (or with an empty function removes) the process-wide loader. Call before threads
/// that load hulls start.
void set_database_loader(DatabaseLoader loader);

/// The hull's database through the installed loader, cached per database file (thread safe);
/// nullptr when no loader is installed or the hull names no database.
std::shared_ptr<const Database> load_database(const buoyancy::Hull& hull);

}  // namespace seaway::hydro
