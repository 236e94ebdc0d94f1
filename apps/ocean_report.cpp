// The report of `seaway ocean` (apps/ocean_report.h): the OBJ / PLY file and the statistics.
#include "apps/ocean_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "ocean/constants.h"

namespace seaway::apps {

namespace {

using ocean::rad_to_deg;

void write_obj(std::ostream& o, const ocean::RadialMesh& m, const ocean::PatchTree& tree,
               const ocean::SurfaceFrame& f, const std::string& header) {
  char line[160];
  o << header << "o ocean\n";
  const std::size_t nv = m.vertex_count();
  for (std::size_t v = 0; v < nv; ++v) {
    std::snprintf(line, sizeof line, "v %.6f %.6f %.5f\n", f.origin_m.x() + m.x()[v],
                  f.origin_m.y() + m.y()[v], f.positions[3 * v + 2]);
    o << line;
  }
  for (std::size_t v = 0; v < nv; ++v) {
    std::snprintf(line, sizeof line, "vn %.6f %.6f %.6f\n", f.normals[3 * v], f.normals[3 * v + 1],
                  f.normals[3 * v + 2]);
    o << line;
  }
  // faces leaf by leaf, one group per patch-tree leaf (OBJ indices are 1-based)
  const auto& I = tree.indices();
  int leaf = 0;
  for (const auto& n : tree.nodes()) {
    if (n.child_count != 0) continue;
    o << "g patch" << leaf++ << "\n";
    for (std::uint32_t i = n.range.first; i < n.range.first + n.range.count; i += 3) {
      const unsigned a = I[i] + 1, b = I[i + 1] + 1, c = I[i + 2] + 1;
      std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
      o << line;
    }
  }
}

void write_ply(std::ostream& o, const ocean::RadialMesh& m, const ocean::PatchTree& tree,
               const ocean::SurfaceFrame& f, const std::string& header) {
  char line[160];
  o << "ply\nformat ascii 1.0\n";
  std::stringstream hs(header);
  std::string h;
  while (std::getline(hs, h)) o << "comment " << h.substr(h.rfind("# ", 0) == 0 ? 2 : 0) << "\n";
  o << "element vertex " << m.vertex_count() << "\n"
    << "property double x\nproperty double y\nproperty float z\n"
    << "property float nx\nproperty float ny\nproperty float nz\n"
    << "element face " << m.triangle_count() << "\n"
    << "property list uchar uint vertex_indices\nend_header\n";
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.5f %.6f %.6f %.6f\n", f.origin_m.x() + m.x()[v],
                  f.origin_m.y() + m.y()[v], f.positions[3 * v + 2], f.normals[3 * v],
                  f.normals[3 * v + 1], f.normals[3 * v + 2]);
    o << line;
  }
  const auto& I = tree.indices();
  for (std::size_t i = 0; i < I.size(); i += 3) {
    std::snprintf(line, sizeof line, "3 %u %u %u\n", I[i], I[i + 1], I[i + 2]);
    o << line;
  }
}

}  // namespace

int write_ocean_report(const OceanRequest& req, const OceanStudy& st) {
  const ocean::SurfaceFrame& frame = *st.frame;
  const ocean::RadialMesh& m = st.surface->mesh();
  if (!req.out.empty()) {
    char head[512];
    std::snprintf(head, sizeof head,
                  "# seaway ocean: %d rays x %d rings%s, eye height %g m, t = %g s\n"
                  "# sea: %s (%zu components); mesh origin (%.4f, %.4f) m\n"
                  "# world coordinates [m]: x east, y north, z up (mean sea level 0)\n",
                  m.rays(), m.angular_rings(), m.has_skirt() ? " + skirt" : "", m.eye_height_m(),
                  req.time_s, req.sea_file.c_str(), st.field.components().size(),
                  frame.origin_m.x(), frame.origin_m.y());
    AtomicFile f(req.out);
    if (req.format == "obj") {
      write_obj(f.stream(), m, *st.tree, frame, head);
    } else {
      write_ply(f.stream(), m, *st.tree, frame, head);
    }
    f.commit();
  }

  if (req.json) {
    nlohmann::json j;
    j["mesh"] = {{"rays", m.rays()},
                 {"rings", m.angular_rings()},
                 {"skirt", m.has_skirt()},
                 {"eye_height_m", m.eye_height_m()},
                 {"alpha0_deg", rad_to_deg(req.mesh_spec.alpha0_rad)},
                 {"delta_alpha_deg", rad_to_deg(req.mesh_spec.delta_alpha_rad)},
                 {"vertices", m.vertex_count()},
                 {"triangles", m.triangle_count()}};
    std::vector<double> radii(m.ring_radii_m().begin(),
                              m.ring_radii_m().begin() + m.angular_rings());
    j["mesh"]["ring_radii_m"] = radii;
    if (m.has_skirt()) j["mesh"]["skirt_radius_m"] = m.ring_radius_m(m.rings() - 1);
    j["tree"] = {
        {"arity", req.tree.arity},          {"max_leaf_triangles", req.tree.max_leaf_triangles},
        {"nodes", st.tree->nodes().size()}, {"leaves", st.tree->leaf_count()},
        {"depth", st.tree->depth()},        {"pad_m", st.field.max_crest_m()}};
    std::vector<std::size_t> per_ring;
    for (int g = 1; g < st.surface->group_count(); ++g)
      per_ring.push_back(st.surface->group_component_count(g));
    j["lod"] = {{"enabled", st.surface->lod_active()},
                {"cut", req.surface.lod_cut},
                {"full", req.surface.lod_full},
                {"components", st.field.components().size()},
                {"centre_components", st.surface->group_component_count(0)},
                {"components_per_ring", per_ring},
                {"mean_components_per_vertex", st.surface->mean_components_per_vertex()}};
    j["frame"] = {{"time_s", req.time_s},
                  {"eye_m", {req.eye_m.x(), req.eye_m.y()}},
                  {"origin_m", {frame.origin_m.x(), frame.origin_m.y()}},
                  {"snap_m", st.surface->snap_m()},
                  {"eta_min_m", st.eta_min_m},
                  {"eta_max_m", st.eta_max_m},
                  {"max_crest_m", st.field.max_crest_m()}};
    j["sea_file"] = req.sea_file;
    if (!req.out.empty()) j["out"] = {{"file", req.out}, {"format", req.format}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  std::printf(
      "ocean: %d rays x %d rings%s, eye height %g m: %zu vertices, %zu triangles, "
      "%zu leaves (n = %d, K = %zu)\n",
      m.rays(), m.angular_rings(), m.has_skirt() ? " + skirt" : "", m.eye_height_m(),
      m.vertex_count(), m.triangle_count(), st.tree->leaf_count(), req.tree.arity,
      req.tree.max_leaf_triangles);
  std::printf("rings: %.4g m .. %.6g m", m.ring_radius_m(0),
              m.ring_radius_m(m.angular_rings() - 1));
  if (m.has_skirt()) std::printf(", skirt %.6g m", m.ring_radius_m(m.rings() - 1));
  std::printf("; origin (%.4f, %.4f) m, snap %.4g m\n", frame.origin_m.x(), frame.origin_m.y(),
              st.surface->snap_m());
  std::printf(
      "lod: %s, %.1f of %zu components per vertex on average; eta in [%.4f, %.4f] m at t = %g s\n",
      st.surface->lod_active() ? "on" : "off", st.surface->mean_components_per_vertex(),
      st.field.components().size(), st.eta_min_m, st.eta_max_m, req.time_s);
  if (!req.out.empty()) std::printf("wrote %s (%s)\n", req.out.c_str(), req.format.c_str());
  return 0;
}

}  // namespace seaway::apps
