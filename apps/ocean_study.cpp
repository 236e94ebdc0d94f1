// The study of `seaway ocean` (apps/ocean_study.h): the surface, its patch tree and one frame.
#include "apps/ocean_study.h"

#include <utility>

namespace seaway::apps {

OceanStudy run_ocean_study(const OceanRequest& req, ocean::WaveField field) {
  OceanStudy st;
  st.field = std::move(field);
  st.surface = std::make_unique<ocean::OceanSurface>(*req.mesh, st.field, req.surface);
  st.tree.emplace(*req.mesh, st.field.max_crest_m(), req.tree);
  st.surface->animate(req.time_s,
                      Eigen::Vector3d(req.eye_m.x(), req.eye_m.y(), req.mesh_spec.eye_height_m));
  st.frame = &st.surface->acquire();
  const ocean::SurfaceFrame& frame = *st.frame;
  const ocean::RadialMesh& m = st.surface->mesh();
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const double z = frame.positions[3 * v + 2];
    if (v == 0 || z < st.eta_min_m) st.eta_min_m = z;
    if (v == 0 || z > st.eta_max_m) st.eta_max_m = z;
  }
  return st;
}

}  // namespace seaway::apps
