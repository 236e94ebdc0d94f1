#include "buoyancy/hull.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "buoyancy/hull_generators.h"
#include "buoyancy/hydrostatics.h"
#include "buoyancy/mesh_io.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"

#ifndef SEAWAY_ASSET_DIR
#define SEAWAY_ASSET_DIR "assets"
#endif

namespace seaway::buoyancy {

TriMesh Hull::mesh_B() const {
  TriMesh m = mesh_H;
  transform_mesh(m, 1.0, -cg_H);
  return m;
}

Eigen::Matrix<double, 6, 6> Hull::mass_matrix() const {
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  M(0, 0) = M(1, 1) = M(2, 2) = mass_kg;
  for (int i = 0; i < 3; ++i) M(3 + i, 3 + i) = mass_kg * gyradius_m[i] * gyradius_m[i];
  return M;
}

Eigen::Vector3d Hull::extent_m() const {
  const VolumeProps vp = volume_props(mesh_H);
  return vp.max_m - vp.min_m;
}

std::filesystem::path asset_dir() {
  if (const char* env = std::getenv("SEAWAY_ASSETS"); env && *env) return env;
  return SEAWAY_ASSET_DIR;
}

std::vector<std::string> bundled_hulls() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(asset_dir() / "hulls", ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace seaway::buoyancy
