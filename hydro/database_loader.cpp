#include "hydro/database_loader.h"

#include <map>
#include <mutex>
#include <string>

namespace seaway::hydro {
namespace {
struct Registry {
  std::mutex mutex;
  DatabaseLoader loader;
  std::map<std::string, std::shared_ptr<const Database>> cache;
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

void set_database_loader(DatabaseLoader loader) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.loader = std::move(loader);
  r.cache.clear();
}

std::shared_ptr<const Database> load_database(const buoyancy::Hull& hull) {
  if (hull.hydrodynamics.kind == buoyancy::HydrodynamicsSpec::Kind::kNone) return nullptr;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.loader) return nullptr;
  const std::string key = hull.source + "|" + hull.hydrodynamics.file + "|" +
                          std::to_string(hull.hydrodynamics.ulen_m) + "|" +
                          hull.hydrodynamics.strip_theory_json;
  auto it = r.cache.find(key);
  if (it != r.cache.end()) return it->second;
  auto db = r.loader(hull);
  r.cache.emplace(key, db);
  return db;
}

}  // namespace seaway::hydro
