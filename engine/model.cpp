#include "engine/model.h"

#include <Eigen/Dense>

namespace seaway::engine {

VesselModel::VesselModel(const buoyancy::Hull& h, ActuatorSpecs a, std::string n,
                         const WorldOptions& opts, std::shared_ptr<const hydro::Database> db,
                         ElementList list)
    : database(std::move(db)),
      name(std::move(n)),
      hull(&h),
      actuators(std::move(a)),
      panels(h),
      elements(std::move(list)) {
  // with a database the per-panel pressure drag sees the steady forward flow only (the
  // resistance); the oscillations it used to damp are the radiation's
  panels.steady_pressure_drag = database != nullptr && !opts.database_pressure_drag;
  for (const auto& e : elements) panel_drag = panel_drag || e->uses_panel_drag();
  mass = h.mass_matrix();
  added_mass = h.added_mass;
  for (const auto& e : elements) e->contribute_added_mass(added_mass);
  // M (M + A)⁻¹: symmetric positive definite M + A assumed (checked at hull load)
  precondition = mass * (mass + added_mass).inverse();
}

int VesselModel::element_index(std::string_view element_name) const {
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (element_name == elements[k]->name()) return static_cast<int>(k);
  return -1;
}

}  // namespace seaway::engine
