// seaway ocean: build the radial LOD ocean mesh, animate it with a sea state at one time, and
// write it as OBJ or PLY (world coordinates, x east, y north, z up) so that any mesh tool can
// show it; --json prints the mesh statistics (vertices, triangles, leaves, ring radii, LOD).
// This file holds the flags; the study is apps/ocean_study.cpp, the report apps/ocean_report.cpp.
#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/ocean_report.h"
#include "apps/ocean_study.h"
#include "config/sea_state_json.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::apps {

namespace {

using ocean::deg_to_rad;

Eigen::Vector2d parse_xy(const std::string& text, const std::string& flag) {
  std::stringstream ss(text);
  std::string f;
  std::vector<double> v;
  while (std::getline(ss, f, ',')) v.push_back(parse_number(f, flag));
  if (v.size() != 2)
    throw UsageError("ocean: " + flag + ": expected x,y in metres, got '" + text + "'");
  return {v[0], v[1]};
}

// Rewrites "field: problem" from the ocean library as "--flag: problem".
[[noreturn]] void rethrow_as_flag(const Error& e,
                                  const std::vector<std::pair<std::string, std::string>>& map) {
  const std::string msg = e.what();
  for (const auto& [field, flag] : map) {
    if (msg.rfind(field + ":", 0) == 0)
      throw UsageError("ocean: " + flag + msg.substr(field.size()));
  }
  throw UsageError("ocean: " + msg);
}

// the flags that cannot be combined
void check_flag_combinations(const ArgParser& a) {
  if (a.given("alpha0-deg") && a.given("inner-radius"))
    throw UsageError("ocean: give at most one of --alpha0-deg and --inner-radius");
  if (a.given("delta-alpha-deg") && a.given("pixel-spacing"))
    throw UsageError("ocean: give at most one of --delta-alpha-deg and --pixel-spacing");
  if (!a.given("pixel-spacing") && (a.given("vfov-deg") || a.given("image-height")))
    throw UsageError("ocean: --vfov-deg and --image-height go with --pixel-spacing");
  if (a.given("rings") && a.given("max-range"))
    throw UsageError("ocean: give at most one of --rings and --max-range");
  if (a.flag_set("no-skirt") && a.given("skirt-radius"))
    throw UsageError("ocean: --skirt-radius cannot be combined with --no-skirt");
}

// the mesh file format: from --format, else from the --out extension ("" without --out)
std::string output_format(const ArgParser& a) {
  std::string format;
  if (a.given("format")) {
    format = a.str("format");
    if (format != "obj" && format != "ply")
      throw UsageError("ocean: --format: expected obj or ply, got '" + format + "'");
    if (!a.given("out")) throw UsageError("ocean: --format needs --out FILE");
  } else if (a.given("out")) {
    const std::string out = a.str("out");
    const auto dot = out.rfind('.');
    std::string ext = dot == std::string::npos ? "" : out.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != "obj" && ext != "ply")
      throw UsageError("ocean: --out: cannot tell the format of '" + out +
                       "' (use a .obj or .ply name, or --format)");
    format = ext;
  }
  if (a.given("out") && a.str("out").empty()) throw UsageError("ocean: --out: empty file name");
  return format;
}

// the flag that set each field the ocean library names in its errors
std::vector<std::pair<std::string, std::string>> flag_map(const ArgParser& a) {
  return {{"eye_height_m", "--eye-height"},
          {"rays", "--rays"},
          {"alpha0", a.given("inner-radius") ? "--inner-radius" : "--alpha0-deg"},
          {"inner_radius_m", "--inner-radius"},
          {"delta_alpha", a.given("pixel-spacing") ? "--pixel-spacing" : "--delta-alpha-deg"},
          {"pixel_spacing", "--pixel-spacing"},
          {"vfov", "--vfov-deg"},
          {"image_height_px", "--image-height"},
          {"rings", a.given("max-range") ? "--max-range" : "--rings"},
          {"max_range_m", "--max-range"},
          {"skirt_radius_m", "--skirt-radius"},
          {"arity", "--arity"},
          {"max_leaf_triangles", "--leaf-triangles"},
          {"lod_cut", "--lod-cut"},
          {"lod_full", "--lod-full"}};
}

// the mesh (built here, so validated), the surface and tree options, time and eye
OceanRequest ocean_request(const ArgParser& a,
                           const std::vector<std::pair<std::string, std::string>>& flag_of) {
  OceanRequest req;
  ocean::RadialMeshSpec& ms = req.mesh_spec;
  try {
    ms.rays = a.integer("rays");
    ms.eye_height_m = a.number("eye-height");
    if (!(ms.eye_height_m > 0.0))
      throw Error("eye_height_m: must be > 0, got " + a.str("eye-height"));
    if (a.given("inner-radius")) {
      ms.inner_radius(a.number("inner-radius"));
    } else {
      ms.alpha0_rad = deg_to_rad(a.given("alpha0-deg") ? a.number("alpha0-deg") : 1.0);
    }
    if (a.given("pixel-spacing")) {
      ms.pixel_spacing(a.number("pixel-spacing"), deg_to_rad(a.number("vfov-deg")),
                       a.integer("image-height"));
    } else {
      ms.delta_alpha_rad =
          deg_to_rad(a.given("delta-alpha-deg") ? a.number("delta-alpha-deg") : 0.5);
    }
    if (a.given("max-range")) {
      ms.rings = 0;
      ms.max_range_m = a.number("max-range");
    } else {
      ms.rings = a.given("rings") ? a.integer("rings") : 160;
      if (ms.rings < 1) throw Error("rings: must be >= 1, got " + a.str("rings"));
    }
    ms.skirt = !a.flag_set("no-skirt");
    if (a.given("skirt-radius")) {
      ms.skirt_radius_m = a.number("skirt-radius");
      if (!(ms.skirt_radius_m > 0.0))
        throw Error("skirt_radius_m: must be > 0, got " + a.str("skirt-radius"));
    }
    req.mesh.emplace(ms);
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    rethrow_as_flag(e, flag_of);
  }
  req.time_s = a.number("time");
  req.eye_m = parse_xy(a.str("eye"), "--eye");
  req.surface.lod = !a.flag_set("no-lod");
  req.surface.lod_cut = a.number("lod-cut");
  req.surface.lod_full = a.number("lod-full");
  req.tree.arity = a.integer("arity");
  {
    const int k = a.integer("leaf-triangles");
    if (k < 1)
      throw UsageError("ocean: --leaf-triangles: must be >= 1, got " + a.str("leaf-triangles"));
    req.tree.max_leaf_triangles = static_cast<std::size_t>(k);
  }
  return req;
}

}  // namespace

int cmd_ocean(const std::vector<std::string>& args) {
  ArgParser a(
      "ocean",
      "--sea-file FILE [mesh options] [--time S] [--eye X,Y] [--out FILE.obj|.ply] [--json]",
      "Builds the radial level-of-detail ocean mesh (rays equally spaced in azimuth, ring\n"
      "radii r_j = H tan(alpha0 + j delta_alpha), a far skirt to the horizon), animates it\n"
      "with the sea state at --time and writes it as OBJ or PLY in world coordinates\n"
      "(x east, y north, z up, metres). --json prints the mesh statistics.\n"
      "Give the ring spacing as --delta-alpha-deg or as --pixel-spacing (with --vfov-deg,\n"
      "--image-height), and the extent as --rings or --max-range.");
  a.option("sea-file", "FILE", "sea state JSON file (docs/formats.md)")
      .option("eye-height", "M", "nominal height of eye H [m]", std::string("15"))
      .option("rays", "N", "rays, equally spaced in azimuth", std::string("128"))
      .option("alpha0-deg", "DEG", "nadir angle of ring 0 [deg] (default 1)")
      .option("inner-radius", "M", "radius of ring 0 [m] (instead of --alpha0-deg)")
      .option("delta-alpha-deg", "DEG", "vertical angle between rings [deg] (default 0.5)")
      .option("pixel-spacing", "P", "ring spacing of P pixels (instead of --delta-alpha-deg)")
      .option("vfov-deg", "DEG", "with --pixel-spacing: vertical field of view [deg]",
              std::string("60"))
      .option("image-height", "PX", "with --pixel-spacing: image height [pixels]",
              std::string("720"))
      .option("rings", "N", "number of rings (default 160)")
      .option("max-range", "M", "rings out to this radius [m] (instead of --rings)")
      .flag("no-skirt", "no far skirt ring")
      .option("skirt-radius", "M", "skirt radius [m] (default: the geometric horizon)")
      .option("time", "S", "wave time [s]", std::string("0"))
      .option("eye", "X,Y", "eye position in the world [m]; the mesh snaps to it",
              std::string("0,0"))
      .flag("no-lod", "evaluate every wave component at every vertex")
      .option("lod-cut", "C", "skip components shorter than C x the local vertex spacing",
              std::string("2"))
      .option("lod-full", "C", "full weight for components longer than C x the spacing",
              std::string("4"))
      .option("arity", "N", "patch tree: children per split", std::string("6"))
      .option("leaf-triangles", "K", "patch tree: at most K triangles per leaf",
              std::string("1024"))
      .option("out", "FILE", "write the mesh here (.obj or .ply)")
      .option("format", "F", "obj | ply (default: from the --out extension)")
      .flag("json", "print the mesh statistics as one JSON document on stdout");
  if (!a.parse(args)) return 0;

  if (!a.given("sea-file")) throw UsageError("ocean: --sea-file FILE is required");
  check_flag_combinations(a);
  const std::string format = output_format(a);
  const auto flag_of = flag_map(a);
  OceanRequest req = ocean_request(a, flag_of);
  req.json = a.flag_set("json");
  if (a.given("out")) req.out = a.str("out");
  req.format = format;

  // sea (file errors name the file and key: exit 1)
  req.sea_file = a.str("sea-file");
  const ocean::SeaStateSpec spec = config::load_sea_state_file(req.sea_file);
  ocean::WaveField field = config::build_wave_field(spec, req.sea_file);

  std::optional<OceanStudy> study;
  try {
    study.emplace(run_ocean_study(req, std::move(field)));
  } catch (const Error& e) {
    rethrow_as_flag(e, flag_of);
  }

  return write_ocean_report(req, *study);
}

}  // namespace seaway::apps
