#pragma once
// Exactly mirror-symmetric test meshes for the panel method's symmetry reduction
// (tests/hydro/panel_method_symmetry_test.cpp, panel_method_depth*_test.cpp).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "buoyancy/mesh.h"

namespace seaway::testing {

// The part of `m` with centroid y > 0 (and x > 0 when `both`), mirrored to a whole mesh whose
// triangles pair up exactly (the generators split every quad along the same diagonal, so their
// meshes are not mirror-symmetric triangle by triangle). Coordinates within 1e-12 of a mirror
// plane are put on it, so the seams close.
inline buoyancy::TriMesh mirrored_mesh(const buoyancy::TriMesh& m, bool both) {
  buoyancy::TriMesh out;
  auto keep = [&](const Eigen::Vector3d& c) { return c.y() > 0.0 && (!both || c.x() > 0.0); };
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  for (const auto& t : m.triangles) {
    std::array<Eigen::Vector3d, 3> v{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    for (auto& p : v)
      for (int k = 0; k < 2; ++k)
        if (std::abs(p[k]) < 1e-12) p[k] = 0.0;
    if (keep((v[0] + v[1] + v[2]) / 3.0)) tris.push_back(v);
  }
  for (int axis : both ? std::vector<int>{1, 0} : std::vector<int>{1}) {
    const std::size_t n = tris.size();
    for (std::size_t i = 0; i < n; ++i) {
      auto v = tris[i];
      for (auto& p : v) p[axis] = -p[axis];
      std::swap(v[1], v[2]);  // keep the outward orientation
      tris.push_back(v);
    }
  }
  for (const auto& v : tris) {
    const auto k = std::uint32_t(out.vertices.size());
    for (const auto& p : v) out.vertices.push_back(p);
    out.triangles.push_back({k, k + 1, k + 2});
  }
  buoyancy::weld_vertices(out);
  return out;
}

}  // namespace seaway::testing
