#pragma once
// The study of `seaway ocean`: a request (the mesh, the LOD and patch-tree options, the time and
// the eye, resolved from the flags by apps/cmd_ocean.cpp) and the animated surface it builds
// over a sea state. The report (OBJ / PLY file, statistics) is apps/ocean_report.h.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "ocean/ocean_surface.h"
#include "ocean/patch_tree.h"
#include "ocean/radial_mesh.h"
#include "ocean/wave_field.h"

namespace seaway::apps {

/// What one `seaway ocean` run builds, resolved from its flags.
struct OceanRequest {
  ocean::RadialMeshSpec mesh_spec;        ///< the mesh as resolved (angles [rad], lengths [m])
  std::optional<ocean::RadialMesh> mesh;  ///< built from mesh_spec (so validated)
  ocean::OceanSurfaceOptions surface;     ///< LOD options
  ocean::PatchTreeOptions tree;           ///< patch-tree options
  double time_s = 0.0;                    ///< wave time t [s]
  Eigen::Vector2d eye_m{0.0, 0.0};        ///< eye position in the world (x east, y north) [m]
  std::string sea_file;                   ///< the sea state JSON file
  std::string out;                        ///< the mesh file ("" none)
  std::string format;                     ///< obj | ply (with out)
  bool json = false;                      ///< the report is one JSON document on stdout
};

/// The animated ocean of a request.
struct OceanStudy {
  ocean::WaveField field;                        ///< the sea state's wave field
  std::unique_ptr<ocean::OceanSurface> surface;  ///< the mesh animated at time_s, eye_m
  std::optional<ocean::PatchTree> tree;          ///< the patch tree over the mesh
  const ocean::SurfaceFrame* frame = nullptr;    ///< the animated frame (owned by surface)
  double eta_min_m = 0.0;                        ///< lowest vertex height of the frame [m]
  double eta_max_m = 0.0;                        ///< highest vertex height of the frame [m]
};

/// Builds the surface and the patch tree of req over field and animates them at req.time_s for
/// an eye at req.eye_m, height eye_height_m. Throws Error "field: problem" (e.g. "lod_cut: …",
/// "arity: …") on bad options.
OceanStudy run_ocean_study(const OceanRequest& req, ocean::WaveField field);

}  // namespace seaway::apps
