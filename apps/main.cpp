#include <memory>

#include "apps/commands.h"
#include "config/hydro/loader.h"
#include "hydro/database_loader.h"

int main(int argc, char** argv) {
  // the engine reads hulls' hydrodynamic databases through this hook (hydro/database_loader.h;
  // the file readers live in config_hydro, above the engine)
  seaway::hydro::set_database_loader(
      [](const seaway::buoyancy::Hull& hull) -> std::shared_ptr<const seaway::hydro::Database> {
        auto db = seaway::config::load_hydrodynamics(hull);
        if (!db) return nullptr;
        return std::make_shared<const seaway::hydro::Database>(std::move(*db));
      });
  return seaway::apps::run_cli(argc, argv);
}
