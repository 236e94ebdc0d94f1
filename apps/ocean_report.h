#pragma once
// The report of `seaway ocean` (apps/ocean_study.h): the mesh as OBJ or PLY in world
// coordinates, and the mesh statistics (or one JSON document) on stdout.
#include "apps/ocean_study.h"

namespace seaway::apps {

/// Writes req.out (if any) as req.format, world coordinates [m] (x east, y north, z up), then
/// prints the mesh, patch-tree, LOD and frame statistics (req.json: one JSON document).
/// Returns the exit code (0).
int write_ocean_report(const OceanRequest& req, const OceanStudy& study);

}  // namespace seaway::apps
