// seaway hydrostatics: the hydrostatic table of a hull at a given draft, heel and trim, or at
// its free-floating equilibrium for its mass (or --mass) and centre of gravity.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "apps/cli.h"
#include "apps/commands.h"
#include "buoyancy/hull.h"
#include "buoyancy/hydrostatics.h"
#include "config/hull_json.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::apps {

namespace {

using ocean::deg_to_rad;
using ocean::rad_to_deg;

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

int cmd_hydrostatics(const std::vector<std::string>& args) {
  ArgParser a("hydrostatics",
              "--hull NAME|FILE [--draft M] [--heel-deg D] [--trim-deg D] [--mass KG] [--json]",
              "Prints the hydrostatic table of a hull: displaced volume, centre of buoyancy,\n"
              "waterplane area and centroid, I_T, I_L, KB, BM, GM and the 6x6 hydrostatic\n"
              "stiffness about G. With --draft, at that draft (and --heel-deg, --trim-deg);\n"
              "without it, at the free-floating equilibrium for the hull's mass (or --mass),\n"
              "solving draft, heel and trim (a heel or trim given is held fixed).\n"
              "Draft is at the hull origin (keel amidships); heel > 0 starboard down, trim > 0\n"
              "bow down. Bundled hulls: assets/hulls/*.json (or $SEAWAY_ASSETS/hulls).");
  a.option("hull", "NAME|FILE", "bundled hull name (e.g. wigley3) or a hull JSON file")
      .option("draft", "M", "draft at the hull origin [m] (absent: equilibrium)")
      .option("heel-deg", "DEG", "heel [deg], > 0 starboard down")
      .option("trim-deg", "DEG", "trim [deg], > 0 bow down")
      .option("mass", "KG", "mass [kg] instead of the hull file's")
      .option("density", "KG_M3", "water density [kg/m3] instead of the hull file's")
      .flag("json", "print one JSON document on stdout");
  if (!a.parse(args)) return 0;
  if (!a.given("hull")) throw UsageError("hydrostatics: --hull is required (e.g. --hull wigley3)");
  if (!a.positionals().empty()) throw UsageError("hydrostatics: unexpected argument");
  const buoyancy::Hull hull = config::load_hull(a.str("hull"));
  for (const auto& w : hull.warnings) std::fprintf(stderr, "seaway: warning: %s\n", w.c_str());

  double mass = hull.mass_kg;
  if (a.given("mass")) {
    mass = a.number("mass");
    if (!(mass > 0.0)) throw UsageError("hydrostatics: --mass: must be > 0");
  }
  double rho = hull.water_density_kg_m3;
  if (a.given("density")) {
    rho = a.number("density");
    if (!(rho > 0.0)) throw UsageError("hydrostatics: --density: must be > 0");
  }
  const double g = ocean::kGravity;
  buoyancy::FloatingAttitude att;
  if (a.given("heel-deg")) att.heel_rad = deg_to_rad(a.number("heel-deg"));
  if (a.given("trim-deg")) att.trim_rad = deg_to_rad(a.number("trim-deg"));
  if (std::abs(att.heel_rad) >= 0.5 * ocean::kPi || std::abs(att.trim_rad) >= 0.5 * ocean::kPi)
    throw UsageError("hydrostatics: --heel-deg and --trim-deg must lie within (-90, 90)");

  buoyancy::Hydrostatics h;
  std::string mode;
  int iterations = 0;
  if (a.given("draft")) {
    if (a.given("mass"))
      throw UsageError("hydrostatics: --mass applies to the equilibrium; drop --draft");
    att.draft_m = a.number("draft");
    // the draft is measured at the hull origin up to the waterline: it must lie between the
    // keel and the deck (the highest vertex of the hull), else nothing or everything is wet
    double zmax = -INFINITY;
    for (const auto& v : hull.mesh_H.vertices) {
      zmax = std::max(zmax, v.z());
    }
    char b[200];
    if (!(att.draft_m > 0.0)) {
      std::snprintf(b, sizeof b, "hydrostatics: --draft: must be > 0, got %g m", att.draft_m);
      throw UsageError(b);
    }
    if (att.draft_m > zmax) {
      std::snprintf(b, sizeof b,
                    "hydrostatics: --draft: %g m is beyond the hull's depth (%g m at the origin): "
                    "the hull would be submerged",
                    att.draft_m, zmax);
      throw UsageError(b);
    }
    h = buoyancy::compute_hydrostatics(hull.mesh_H, att, rho, g, mass, hull.cg_H);
    mode = "given draft";
  } else {
    buoyancy::EquilibriumOptions eo;
    eo.free_heel = !a.given("heel-deg");
    eo.free_trim = !a.given("trim-deg");
    try {
      const buoyancy::Equilibrium e =
          buoyancy::solve_equilibrium(hull.mesh_H, mass, hull.cg_H, rho, g, eo, att);
      h = e.hydrostatics;
      iterations = e.iterations;
    } catch (const Error& e) {
      throw Error(hull.source + ": " + e.what());
    }
    mode = "equilibrium";
  }

  const auto& C = h.stiffness;
  if (a.flag_set("json")) {
    nlohmann::json j;
    j["hull"] = hull.name;
    j["source"] = hull.source;
    j["mode"] = mode;
    if (mode == "equilibrium") j["iterations"] = iterations;
    j["water_density_kg_m3"] = rho;
    j["gravity_m_s2"] = g;
    j["mass_kg"] = mass;
    j["cg_m"] = vec(hull.cg_H);
    j["draft_m"] = h.attitude.draft_m;
    j["heel_deg"] = rad_to_deg(h.attitude.heel_rad);
    j["trim_deg"] = rad_to_deg(h.attitude.trim_rad);
    j["volume_m3"] = h.volume_m3;
    j["displacement_kg"] = h.displacement_kg;
    j["cb_m"] = vec(h.cb_H);
    j["wetted_area_m2"] = h.wetted_area_m2;
    j["waterplane_area_m2"] = h.waterplane_area_m2;
    j["cf_m"] = vec(h.cf_H);
    j["i_t_m4"] = h.i_t_m4;
    j["i_l_m4"] = h.i_l_m4;
    j["kb_m"] = h.kb_m;
    j["bm_t_m"] = h.bm_t_m;
    j["bm_l_m"] = h.bm_l_m;
    j["kg_m"] = h.kg_m;
    j["gm_t_m"] = h.gm_t_m;
    j["gm_l_m"] = h.gm_l_m;
    j["stiffness"] = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 6; ++c) row.push_back(C(r, c));
      j["stiffness"].push_back(row);
    }
    j["stiffness_units"] =
        "rows/cols: surge sway heave roll pitch yaw, about G, world axes; C[i][j] in N/m (force "
        "per translation), N/rad (force per rotation), N (moment per translation), N m/rad "
        "(moment per rotation)";
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("hull: %s (%s), %zu triangles\n", hull.name.c_str(), hull.source.c_str(),
              hull.mesh_H.size());
  std::printf("%s: draft %.6g m  heel %.4f deg  trim %.4f deg", mode.c_str(), h.attitude.draft_m,
              rad_to_deg(h.attitude.heel_rad), rad_to_deg(h.attitude.trim_rad));
  if (mode == "equilibrium") std::printf("  (%d Newton iterations)", iterations);
  std::printf("\nwater density %.6g kg/m3, g %.4g m/s2, mass %.6g kg, G (%.5g, %.5g, %.5g) m\n\n",
              rho, g, mass, hull.cg_H.x(), hull.cg_H.y(), hull.cg_H.z());
  auto row = [](const char* name, double v, const char* unit) {
    std::printf("  %-28s %14.6g %s\n", name, v, unit);
  };
  row("displaced volume", h.volume_m3, "m3");
  row("displacement", h.displacement_kg, "kg");
  std::printf("  %-28s (%.6g, %.6g, %.6g) m\n", "centre of buoyancy B", h.cb_H.x(), h.cb_H.y(),
              h.cb_H.z());
  row("wetted area", h.wetted_area_m2, "m2");
  row("waterplane area A_wp", h.waterplane_area_m2, "m2");
  std::printf("  %-28s (%.6g, %.6g, %.6g) m\n", "centre of flotation F", h.cf_H.x(), h.cf_H.y(),
              h.cf_H.z());
  row("I_T (about F)", h.i_t_m4, "m4");
  row("I_L (about F)", h.i_l_m4, "m4");
  row("KB", h.kb_m, "m");
  row("BM_T", h.bm_t_m, "m");
  row("BM_L", h.bm_l_m, "m");
  row("KG", h.kg_m, "m");
  row("GM_T", h.gm_t_m, "m");
  row("GM_L", h.gm_l_m, "m");
  // the full 6×6 C (force or moment per displacement or rotation), labelled; units per block:
  // translation rows/cols N/m, force per rotation N/rad, moment per translation N (= N m/m),
  // moment per rotation N m/rad
  std::printf(
      "\nhydrostatic stiffness C about G, world axes (row: force/moment; column: motion):\n");
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const char* col_units[6] = {"[m]", "[m]", "[m]", "[rad]", "[rad]", "[rad]"};
  const char* row_units[6] = {"[N]", "[N]", "[N]", "[N m]", "[N m]", "[N m]"};
  const double scale = C.cwiseAbs().maxCoeff();
  std::printf("  %-12s", "");
  for (int c = 0; c < 6; ++c) {
    char head[32];
    std::snprintf(head, sizeof head, "%s %s", names[c], col_units[c]);
    std::printf(" %13s", head);
  }
  std::printf("\n");
  for (int r = 0; r < 6; ++r) {
    char head[32];
    std::snprintf(head, sizeof head, "%s %s", names[r], row_units[r]);
    std::printf("  %-12s", head);
    // round-off terms (below 1e-12 of the largest) print as 0
    for (int c = 0; c < 6; ++c)
      std::printf(" %13.6g", std::abs(C(r, c)) < 1e-12 * scale ? 0.0 : C(r, c));
    std::printf("\n");
  }
  std::printf(
      "  units: force per metre N/m, force per radian N/rad, moment per metre N, moment per "
      "radian N m/rad\n");
  if (h.gm_t_m < 0.0)
    std::printf("\nwarning: GM_T < 0 — the hull is unstable upright at this condition\n");
  return 0;
}

}  // namespace seaway::apps
