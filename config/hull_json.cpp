#include "config/hull_json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "buoyancy/hull_generators.h"
#include "buoyancy/hydrostatics.h"
#include "buoyancy/mesh_io.h"
#include "config/hydrodb/loader.h"
#include "config/json_reader.h"
#include "config/offsets_csv.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::config {

using namespace buoyancy;
using V3 = Eigen::Vector3d;

namespace {

// why a path named in a hull file is not a readable file: a directory, or nothing there
std::string not_a_file(const std::filesystem::path& p) {
  return std::filesystem::is_directory(p) ? p.string() + " is a directory, not a file"
                                          : "no such file " + p.string();
}

V3 vec3(const ObjectReader& r, const std::string& key) {
  const auto& a = r.array(key);
  if (a.size() != 3) r.fail(key, "expected an array of 3 numbers");
  V3 v;
  for (int i = 0; i < 3; ++i) {
    if (!a[i].is_number()) r.fail(key, "expected an array of 3 numbers");
    v[i] = a[i].get<double>();
    if (!std::isfinite(v[i])) r.fail(key, "must be finite");
  }
  return v;
}

double positive(const ObjectReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v > 0.0)) r.fail(key, "must be positive, got " + std::to_string(v));
  return v;
}

double non_negative(const ObjectReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v >= 0.0)) r.fail(key, "must be >= 0, got " + std::to_string(v));
  return v;
}

// a list of numbers, each checked by ok (with its rule in words for the message)
std::vector<double> number_list(const ObjectReader& r, const std::string& key, bool (*ok)(double),
                                const char* rule) {
  const auto& a = r.array(key);
  if (a.empty()) r.fail(key, "expected a non-empty array of numbers");
  std::vector<double> v;
  for (const auto& x : a) {
    if (!x.is_number()) r.fail(key, "expected an array of numbers");
    v.push_back(x.get<double>());
    if (!std::isfinite(v.back()) || !ok(v.back()))
      r.fail(key, std::string("each value must be ") + rule + ", got " + std::to_string(v.back()));
  }
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) r.fail(key, "values must be strictly ascending");
  return v;
}

// "hydrodynamics": {"strip_theory": {...}} (docs/hulls.md, "Strip theory")
StripTheorySettings strip_theory_settings(const nlohmann::json& j, const std::string& where) {
  ObjectReader r(j, where);
  StripTheorySettings s;
  auto int_in = [&](const char* key, int fb, int lo, int hi) {
    const int v = r.integer(key, fb);
    if (v < lo || v > hi)
      r.fail(key, "must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                      std::to_string(v));
    return v;
  };
  s.stations = int_in("stations", s.stations, 4, 400);
  s.panels = int_in("panels", s.panels, 4, 200);
  s.frequencies = int_in("frequencies", s.frequencies, 4, 400);
  if (r.has("froude_numbers") && r.has("speeds_m_s"))
    r.fail("speeds_m_s", "give froude_numbers or speeds_m_s, not both");
  if (r.has("froude_numbers"))
    s.froude_numbers = number_list(
        r, "froude_numbers", [](double v) { return v >= 0.0 && v < 1.0; }, "in [0, 1)");
  if (r.has("speeds_m_s"))
    s.speeds_m_s = number_list(
        r, "speeds_m_s", [](double v) { return v >= 0.0 && v < 100.0; }, ">= 0");
  if (r.has("headings_deg"))
    s.headings_deg = number_list(
        r, "headings_deg", [](double v) { return v >= 0.0 && v <= 180.0; }, "in [0, 180]");
  if (r.has("omega_range_rad_s")) {
    const auto w = number_list(
        r, "omega_range_rad_s", [](double v) { return v > 0.0; }, "> 0");
    if (w.size() != 2) r.fail("omega_range_rad_s", "expected [min, max]");
    s.omega_range_rad_s = std::pair{w[0], w[1]};
  }
  s.viscous_roll_damping = r.boolean("viscous_roll_damping", s.viscous_roll_damping);
  s.roll_amplitude_deg = positive(r, "roll_amplitude_deg", s.roll_amplitude_deg);
  if (s.roll_amplitude_deg > 45.0)
    r.fail("roll_amplitude_deg", "must be at most 45, got " + std::to_string(s.roll_amplitude_deg));
  r.finish();
  return s;
}

PanelMethodSettings panel_method_settings(const nlohmann::json& j, const std::string& where) {
  ObjectReader r(j, where);
  PanelMethodSettings s;
  s.frequencies = r.integer("frequencies", s.frequencies);
  if (s.frequencies < 2 || s.frequencies > 400)
    r.fail("frequencies", "must be 2 to 400, got " + std::to_string(s.frequencies));
  if (r.has("max_panel_m")) s.max_panel_m = positive(r, "max_panel_m", 1.0);
  s.lid = r.boolean("lid", s.lid);
  if (r.has("lid_panel_m")) s.lid_panel_m = positive(r, "lid_panel_m", 1.0);
  if (r.has("symmetry")) {
    s.symmetry = r.string("symmetry");
    if (s.symmetry != "auto" && s.symmetry != "none" && s.symmetry != "port_starboard" &&
        s.symmetry != "fore_aft" && s.symmetry != "both")
      r.fail("symmetry",
             "must be \"auto\", \"none\", \"port_starboard\", \"fore_aft\" or "
             "\"both\", got \"" +
                 s.symmetry + "\"");
  }
  if (r.has("headings_deg"))
    s.headings_deg = number_list(
        r, "headings_deg", [](double v) { return v >= 0.0 && v <= 180.0; }, "in [0, 180]");
  for (std::size_t i = 1; i < s.headings_deg.size(); ++i)
    if (!(s.headings_deg[i] > s.headings_deg[i - 1]))
      r.fail("headings_deg", "must be strictly ascending");
  if (r.has("omega_range_rad_s")) {
    const auto w = number_list(
        r, "omega_range_rad_s", [](double v) { return v > 0.0; }, "> 0");
    if (w.size() != 2) r.fail("omega_range_rad_s", "expected [min, max]");
    if (!(w[1] > w[0])) r.fail("omega_range_rad_s", "max must exceed min");
    s.omega_range_rad_s = std::pair{w[0], w[1]};
  }
  // water depth: a number, ≤ 0 deep water (the hull's mesh is checked against it when solved)
  if (r.has("depth_m")) {
    s.depth_m = r.number("depth_m");
    if (!std::isfinite(s.depth_m)) r.fail("depth_m", "must be a finite number (<= 0: deep water)");
  }
  r.finish();
  return s;
}

// a 6×6 matrix given as {"diagonal": [6]} or {"matrix": [[6]×6]} or directly as either array
Eigen::Matrix<double, 6, 6> matrix6(const nlohmann::json& j, const std::string& where,
                                    bool need_psd_diag) {
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  auto num = [&](const nlohmann::json& v) {
    if (!v.is_number()) throw Error(where + ": expected numbers, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Error(where + ": must be finite");
    return d;
  };
  if (!j.is_array() || (j.size() != 6))
    throw Error(where + ": expected 6 numbers (diagonal) or 6 rows of 6 numbers");
  if (j[0].is_array()) {
    for (int r = 0; r < 6; ++r) {
      if (!j[r].is_array() || j[r].size() != 6)
        throw Error(where + ": row " + std::to_string(r + 1) + ": expected 6 numbers");
      for (int c = 0; c < 6; ++c) M(r, c) = num(j[r][c]);
    }
  } else {
    for (int i = 0; i < 6; ++i) M(i, i) = num(j[i]);
  }
  if (need_psd_diag)
    for (int i = 0; i < 6; ++i)
      if (M(i, i) < 0.0)
        throw Error(where + ": diagonal term " + std::to_string(i + 1) + " must be >= 0");
  return M;
}

TriMesh read_geometry(const nlohmann::json& j, const std::string& where,
                      const std::filesystem::path& base, Hull& h) {
  ObjectReader r(j, where);
  const bool has_mesh = r.has("mesh"), has_gen = r.has("generator"), has_off = r.has("offsets");
  if (int(has_mesh) + int(has_gen) + int(has_off) != 1)
    r.fail("mesh",
           "give exactly one of 'mesh' (a file), 'offsets' (an offsets table) and 'generator'");
  TriMesh m;
  if (has_off) {
    // an offsets table (config/offsets_csv.h) meshed at the chosen resolution
    std::filesystem::path p = r.string("offsets");
    if (p.is_relative()) p = base / p;
    h.mesh_file = p.string();
    OffsetsMeshParams mp;
    auto count = [&](const char* key, int fb, int lo, int hi) {
      const int v = r.integer(key, fb);
      if (v < lo || v > hi)
        r.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return v;
    };
    mp.stations = count("stations", mp.stations, 2, 2000);
    mp.levels = count("levels", mp.levels, 1, 1000);
    const V3 off = r.has("offset_m") ? vec3(r, "offset_m") : V3::Zero();
    r.finish();
    if (!std::filesystem::is_regular_file(p)) throw Error(where + ": offsets: " + not_a_file(p));
    const OffsetsTable t = read_offsets_csv(p);  // its errors name the file and line
    try {
      m = make_offsets_hull(t, mp);
    } catch (const Error& e) {
      throw Error(where + ": offsets: " + p.string() + ": " + e.what());
    }
    transform_mesh(m, 1.0, off);
  } else if (has_mesh) {
    std::filesystem::path p = r.string("mesh");
    if (p.is_relative()) p = base / p;
    h.mesh_file = p.string();
    const double scale = positive(r, "scale", 1.0);
    const V3 off = r.has("offset_m") ? vec3(r, "offset_m") : V3::Zero();
    // a GDF open at its waterline is closed by walls of this height and a deck
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (r.has("freeboard_m") && ext != ".gdf")
      r.fail("freeboard_m", "only for a .gdf mesh open at the waterline");
    const double freeboard = r.has("freeboard_m") ? non_negative(r, "freeboard_m", 0.0) : -1.0;
    r.finish();
    if (!std::filesystem::is_regular_file(p)) throw Error(where + ": mesh: " + not_a_file(p));
    try {
      m = load_mesh_file(p, freeboard);
    } catch (const Error& e) {
      throw Error(where + ": mesh: " + e.what());
    }
    transform_mesh(m, scale, off);
  } else {
    const std::string g = r.string("generator");
    h.generator = g;
    auto count = [&](const char* key, int fb) {
      const int v = r.integer(key, fb);
      if (v < 1 || v > 10000) r.fail(key, "must be in [1, 10000]");
      return v;
    };
    try {
      if (g == "wigley") {
        WigleyParams p;
        p.length_m = positive(r, "length_m", p.length_m);
        p.beam_m = positive(r, "beam_m", p.beam_m);
        p.draft_m = positive(r, "draft_m", p.draft_m);
        p.depth_m = positive(r, "depth_m", 1.6 * p.draft_m);
        p.a1 = r.number("a1", p.a1);
        p.a2 = r.number("a2", p.a2);
        p.a3 = r.number("a3", p.a3);
        p.stations = count("stations", p.stations);
        p.levels = count("levels", p.levels);
        p.levels_above = count("levels_above", p.levels_above);
        r.finish();
        m = make_wigley(p);
      } else if (g == "box") {
        BoxParams p;
        p.length_m = positive(r, "length_m", p.length_m);
        p.beam_m = positive(r, "beam_m", p.beam_m);
        p.depth_m = positive(r, "depth_m", p.depth_m);
        p.nx = count("nx", p.nx);
        p.ny = count("ny", p.ny);
        p.nz = count("nz", p.nz);
        r.finish();
        m = make_box(p);
      } else if (g == "cylinder") {
        CylinderParams p;
        p.radius_m = positive(r, "radius_m", p.radius_m);
        p.height_m = positive(r, "height_m", p.height_m);
        p.segments = count("segments", p.segments);
        p.levels = count("levels", p.levels);
        p.rings = count("rings", p.rings);
        r.finish();
        m = make_cylinder(p);
      } else if (g == "sphere") {
        SphereParams p;
        p.radius_m = positive(r, "radius_m", p.radius_m);
        p.segments = count("segments", p.segments);
        p.rings = count("rings", p.rings);
        r.finish();
        m = make_sphere(p);
      } else if (g == "hemisphere") {
        HemisphereParams p;
        p.radius_m = positive(r, "radius_m", p.radius_m);
        p.deck_above_m = non_negative(r, "deck_above_m", p.deck_above_m);
        p.segments = count("segments", p.segments);
        p.rings = count("rings", p.rings);
        p.rings_above = count("rings_above", p.rings_above);
        r.finish();
        m = make_hemisphere(p);
      } else {
        r.fail("generator",
               "unknown generator '" + g + "' (wigley, box, cylinder, sphere, hemisphere)");
      }
    } catch (const Error& e) {
      const std::string msg = e.what();
      if (msg.rfind(where, 0) == 0) throw;
      throw Error(where + ": " + msg.substr(msg.find(": ") + 2));
    }
  }
  return m;
}

}  // namespace

// "manoeuvring": {"mmg": {...}} (docs/hulls.md, "MMG"): every prime of Yasukawa & Yoshimura
// (2015) by its name in the paper (without the dash); the hull terms default to 0, the rest is
// required. One line per bad value: file, field, what is wrong.
static MmgCoefficients read_mmg(const nlohmann::json& j, const std::string& where) {
  ObjectReader r(j, where);
  MmgCoefficients c;
  auto any = [&](const char* key, double fb) {
    const double v = r.number(key, fb);
    if (!std::isfinite(v)) r.fail(key, "must be finite");
    return v;
  };
  auto req = [&](const char* key) {
    if (!r.has(key)) r.fail(key, "missing");
    return any(key, 0.0);
  };
  auto pos = [&](const char* key) {
    const double v = req(key);
    if (!(v > 0.0)) r.fail(key, "must be positive, got " + std::to_string(v));
    return v;
  };
  auto frac = [&](const char* key) {  // in [0, 1)
    const double v = req(key);
    if (!(v >= 0.0 && v < 1.0)) r.fail(key, "must be in [0, 1), got " + std::to_string(v));
    return v;
  };
  auto neg = [&](const char* key) {  // a position aft of midship (prime)
    const double v = req(key);
    if (!(v < 0.0 && v > -1.0))
      r.fail(key, "must be in (-1, 0) (aft of midship, a fraction of L), got " + std::to_string(v));
    return v;
  };
  c.L_m = pos("L_pp_m");
  c.d_m = pos("d_m");
  c.R_0 = pos("R_0");
  c.X_vv = any("X_vv", 0.0);
  c.X_vr = any("X_vr", 0.0);
  c.X_rr = any("X_rr", 0.0);
  c.X_vvvv = any("X_vvvv", 0.0);
  c.Y_v = any("Y_v", 0.0);
  c.Y_r = any("Y_r", 0.0);
  c.Y_vvv = any("Y_vvv", 0.0);
  c.Y_vvr = any("Y_vvr", 0.0);
  c.Y_vrr = any("Y_vrr", 0.0);
  c.Y_rrr = any("Y_rrr", 0.0);
  c.N_v = any("N_v", 0.0);
  c.N_r = any("N_r", 0.0);
  c.N_vvv = any("N_vvv", 0.0);
  c.N_vvr = any("N_vvr", 0.0);
  c.N_vrr = any("N_vrr", 0.0);
  c.N_rrr = any("N_rrr", 0.0);
  if (c.Y_v > 0.0) r.fail("Y_v", "must be <= 0 (a drift to starboard draws a force to port)");
  if (c.N_r > 0.0) r.fail("N_r", "must be <= 0 (yaw damping)");
  c.D_P_m = pos("D_P_m");
  c.t_P = frac("t_P");
  c.w_P0 = frac("w_P0");
  c.x_P = neg("x_P");
  c.k_0 = pos("k_0");
  c.k_1 = any("k_1", 0.0);
  c.k_2 = any("k_2", 0.0);
  // the wake model: C_1, C_2_plus, C_2_minus all three (the paper's eq. 16) or none
  // (w_P = w_P0 exp(−4 β_P²))
  c.wake_c1c2 = r.has("C_1") || r.has("C_2_plus") || r.has("C_2_minus");
  if (c.wake_c1c2) {
    c.C_1 = req("C_1");
    c.C_2_plus = req("C_2_plus");
    c.C_2_minus = req("C_2_minus");
    if (c.C_1 < 0.0) r.fail("C_1", "must be >= 0");
  }
  c.A_R_m2 = pos("A_R_m2");
  c.H_R_m = pos("H_R_m");
  c.t_R = frac("t_R");
  c.a_H = any("a_H", 0.0);
  c.x_H = neg("x_H");
  c.x_R = neg("x_R");
  c.epsilon = pos("epsilon");
  c.kappa = pos("kappa");
  c.f_alpha = pos("f_alpha");
  c.l_R = any("l_R", 0.0);
  c.gamma_R_plus = pos("gamma_R_plus");
  c.gamma_R_minus = pos("gamma_R_minus");
  c.m_x = any("m_x", 0.0);
  c.m_y = any("m_y", 0.0);
  c.J_z = any("J_z", 0.0);
  if (c.m_x < 0.0 || c.m_y < 0.0 || c.J_z < 0.0)
    r.fail(c.m_x < 0.0 ? "m_x" : c.m_y < 0.0 ? "m_y" : "J_z", "must be >= 0");
  r.finish();
  return c;
}

engine::VesselDesign read_vessel(const nlohmann::json& j, const std::string& where,
                                 const std::filesystem::path& base_dir,
                                 Hydrodynamics hydrodynamics) {
  ObjectReader r(j, where);
  engine::VesselDesign v;
  Hull& h = v.hull;
  h.source = where;
  h.name = r.has("name") ? r.string("name") : std::filesystem::path(where).stem().string();
  h.description = r.has("description") ? r.string("description") : "";
  if (!r.has("geometry")) r.fail("geometry", "missing (a mesh file or a generator)");
  h.mesh_H = read_geometry(j.at("geometry"), where + ": geometry", base_dir, h);
  MeshReport rep = validate_mesh(h.mesh_H, where + ": geometry");
  h.warnings = rep.warnings;
  if (r.has("visual_mesh")) {
    std::filesystem::path p = r.string("visual_mesh");
    if (p.is_relative()) p = base_dir / p;
    if (!std::filesystem::is_regular_file(p)) r.fail("visual_mesh", not_a_file(p));
    h.visual_mesh_file = p.string();
  }
  h.water_density_kg_m3 = positive(r, "water_density_kg_m3", ocean::kSeaWaterDensity);
  const double g = ocean::kGravity;
  const VolumeProps vp = volume_props(h.mesh_H);
  const V3 ext = vp.max_m - vp.min_m;

  // mass: exactly one of mass_kg and float_at_draft_m
  const bool has_mass = r.has("mass_kg"), has_draft = r.has("float_at_draft_m");
  if (has_mass == has_draft)
    r.fail("mass_kg", "give exactly one of 'mass_kg' and 'float_at_draft_m'");
  std::optional<Hydrostatics> level;
  if (has_mass) {
    h.mass_kg = positive(r, "mass_kg", 0.0);
    if (h.mass_kg >= h.water_density_kg_m3 * vp.volume_m3)
      r.fail("mass_kg", "exceeds the displacement of the whole hull (" +
                            std::to_string(h.water_density_kg_m3 * vp.volume_m3) +
                            " kg): it would sink");
  } else {
    const double T = positive(r, "float_at_draft_m", 0.0);
    if (T >= vp.max_m.z() || T <= vp.min_m.z())
      r.fail("float_at_draft_m", "must lie between the keel and the deck (" +
                                     std::to_string(vp.min_m.z()) + " to " +
                                     std::to_string(vp.max_m.z()) + " m)");
    h.design_draft_m = T;
    level =
        compute_hydrostatics(h.mesh_H, {T, 0.0, 0.0}, h.water_density_kg_m3, g, 0.0, V3::Zero());
    h.mass_kg = level->displacement_kg;
  }
  // centre of gravity: cg_m [x, y, z] or kg_m (z only; x, y from B at the design draft or 0)
  if (r.has("cg_m") && r.has("kg_m")) r.fail("kg_m", "give only one of 'cg_m' and 'kg_m'");
  if (r.has("cg_m")) {
    h.cg_H = vec3(r, "cg_m");
  } else {
    // x, y under B at the level floating draft, so the hull floats level by default
    const double kg = r.number("kg_m", vp.centroid_m.z());
    if (!level) {
      EquilibriumOptions eo;
      eo.free_heel = eo.free_trim = false;
      try {
        level = solve_equilibrium(h.mesh_H, h.mass_kg, V3::Zero(), h.water_density_kg_m3, g, eo)
                    .hydrostatics;
      } catch (const Error& e) {
        r.fail("mass_kg", std::string("cannot float the hull level: ") + e.what());
      }
    }
    h.cg_H = V3(level->cb_H.x(), level->cb_H.y(), kg);
  }
  // radii of gyration: defaults 0.35 B (roll), 0.25 L (pitch, yaw) — rules of thumb for
  // ships (e.g. Journée & Massie 2001, Offshore Hydromechanics, ch. 6)
  if (r.has("gyradii_m")) {
    h.gyradius_m = vec3(r, "gyradii_m");
    for (int i = 0; i < 3; ++i)
      if (!(h.gyradius_m[i] > 0.0)) r.fail("gyradii_m", "every radius must be positive");
  } else {
    h.gyradius_m = V3(0.35 * ext.y(), 0.25 * ext.x(), 0.25 * ext.x());
  }
  if (r.has("added_mass")) h.added_mass = matrix6(j.at("added_mass"), where + ": added_mass", true);
  if (r.has("damping")) {
    ObjectReader d(j.at("damping"), where + ": damping");
    if (d.has("linear"))
      h.linear_damping = matrix6(j.at("damping").at("linear"), d.where() + ": linear", true);
    if (d.has("manoeuvring")) {
      const std::string w = d.where() + ": manoeuvring";
      h.manoeuvring_damping = matrix6(j.at("damping").at("manoeuvring"), w, true);
      auto vertical = [](int k) { return k == 2 || k == 3 || k == 4; };
      for (int row = 0; row < 6; ++row)
        for (int col = 0; col < 6; ++col)
          if (h.manoeuvring_damping(row, col) != 0.0 && (vertical(row) || vertical(col)))
            throw Error(w + ": row " + std::to_string(row + 1) + ", column " +
                        std::to_string(col + 1) +
                        ": only surge, sway and yaw (rows and columns 1, 2, 6) are manoeuvring "
                        "modes; put heave, roll and pitch damping in \"linear\"");
    }
    if (d.has("quadratic")) {
      const auto& q = d.array("quadratic");
      if (q.size() != 6) d.fail("quadratic", "expected 6 numbers (the diagonal)");
      for (int i = 0; i < 6; ++i) {
        if (!q[i].is_number() || !std::isfinite(q[i].get<double>()) || q[i].get<double>() < 0.0)
          d.fail("quadratic", "expected 6 finite numbers >= 0");
        h.quadratic_damping[i] = q[i].get<double>();
      }
    }
    d.finish();
  }
  if (r.has("panel_drag")) {
    ObjectReader d(j.at("panel_drag"), where + ": panel_drag");
    auto& c = h.drag;
    c.linear_pressure_pa_s_m = non_negative(d, "linear_pressure_pa_s_m", c.linear_pressure_pa_s_m);
    c.cd_pressure = non_negative(d, "cd_pressure", c.cd_pressure);
    c.cd_suction = non_negative(d, "cd_suction", c.cd_suction);
    c.skin_friction = d.boolean("skin_friction", c.skin_friction);
    c.form_factor = non_negative(d, "form_factor", c.form_factor);
    c.kinematic_viscosity_m2_s =
        positive(d, "kinematic_viscosity_m2_s", c.kinematic_viscosity_m2_s);
    d.finish();
  }
  // "manoeuvring": {"mmg": {...}}: the MMG standard method's primes (docs/hulls.md, "MMG")
  if (r.has("manoeuvring")) {
    ObjectReader m(j.at("manoeuvring"), where + ": manoeuvring");
    if (!m.has("mmg")) m.fail("mmg", "missing (the only manoeuvring model is \"mmg\")");
    h.mmg = read_mmg(j.at("manoeuvring").at("mmg"), m.where() + ".mmg");
    m.finish();
    if (!h.manoeuvring_damping.isZero())
      r.fail("manoeuvring",
             "give either damping.manoeuvring or manoeuvring.mmg, not both "
             "(both would count the hull's steady sway-yaw forces)");
    {  // the MMG added masses m_x, m_y, J_z (primes) at G; heave, roll, pitch from added_mass
      for (int k : {0, 1, 5})
        for (int l = 0; l < 6; ++l)
          if (h.added_mass(k, l) != 0.0 || h.added_mass(l, k) != 0.0)
            r.fail("added_mass",
                   "with manoeuvring.mmg the surge, sway and yaw added masses are "
                   "the model's m_x, m_y, J_z: leave rows and columns 1, 2, 6 zero");
      // with a hydrodynamic database its A(∞) is the sway and yaw added mass (the radiation
      // adds it to the preconditioner): only m_x, which strip theory lacks, comes from the MMG
      const MmgCoefficients& c = *h.mmg;
      const bool database = r.has("hydrodynamics");
      const double q = 0.5 * h.water_density_kg_m3 * c.L_m * c.L_m * c.d_m;
      h.added_mass(0, 0) = c.m_x * q;
      if (!database) h.added_mass(1, 1) = c.m_y * q;
      if (!database) h.added_mass(5, 5) = c.J_z * q * c.L_m * c.L_m;
    }
  }
  // "windage": {...}: Isherwood's (1973) above-water parameters (docs/hulls.md, "Windage")
  if (r.has("windage")) {
    ObjectReader w(j.at("windage"), where + ": windage");
    buoyancy::Windage x;
    auto pos = [&](const char* key) {
      const double val = w.number(key);
      if (!(std::isfinite(val) && val > 0.0))
        w.fail(key, "must be positive, got " + std::to_string(val));
      return val;
    };
    x.length_m = pos("length_m");
    x.beam_m = pos("beam_m");
    x.frontal_area_m2 = pos("frontal_area_m2");
    x.lateral_area_m2 = pos("lateral_area_m2");
    x.superstructure_area_m2 = w.number("superstructure_area_m2", 0.0);
    if (!(x.superstructure_area_m2 >= 0.0 && x.superstructure_area_m2 <= x.lateral_area_m2))
      w.fail("superstructure_area_m2", "must lie in [0, lateral_area_m2]");
    x.perimeter_m = pos("perimeter_m");
    x.centroid_from_bow_m = w.number("centroid_from_bow_m");
    if (!(x.centroid_from_bow_m > 0.0 && x.centroid_from_bow_m < x.length_m))
      w.fail("centroid_from_bow_m", "must lie in (0, length_m)");
    x.mast_groups = w.integer("mast_groups", 0);
    if (x.mast_groups < 0 || x.mast_groups > 10) w.fail("mast_groups", "must lie in [0, 10]");
    x.bow_x_m = w.number("bow_x_m");
    if (!std::isfinite(x.bow_x_m)) w.fail("bow_x_m", "must be finite");
    x.centroid_z_m = w.number("centroid_z_m");
    if (!std::isfinite(x.centroid_z_m)) w.fail("centroid_z_m", "must be finite");
    w.finish();
    h.windage = x;
  }
  if (r.has("actuators")) {
    const auto& arr = r.array("actuators");
    for (std::size_t i = 0; i < arr.size(); ++i) {
      ObjectReader a(arr[i], where + ": actuators[" + std::to_string(i) + "]");
      const std::string type = a.string("type");
      if (type == "propeller") {
        engine::PropellerSpec p;
        p.position_m = vec3(a, "position_m");
        p.diameter_m = positive(a, "diameter_m", 0.0);
        p.pitch_ratio = positive(a, "pitch_ratio", p.pitch_ratio);
        p.blade_area_ratio = positive(a, "blade_area_ratio", p.blade_area_ratio);
        p.blades = a.integer("blades", p.blades);
        if (p.blades < 2 || p.blades > 7) a.fail("blades", "must be in [2, 7] (B-series)");
        p.max_rpm = positive(a, "max_rpm", 0.0);
        p.rpm_rate = non_negative(a, "rpm_rate", p.rpm_rate);
        p.wake_fraction = non_negative(a, "wake_fraction", p.wake_fraction);
        p.thrust_deduction = non_negative(a, "thrust_deduction", p.thrust_deduction);
        if (p.wake_fraction >= 1.0) a.fail("wake_fraction", "must be < 1");
        if (p.thrust_deduction >= 1.0) a.fail("thrust_deduction", "must be < 1");
        p.controllable_pitch = a.boolean("controllable_pitch", false);
        if (!p.controllable_pitch && (a.has("pitch_range") || a.has("pitch_rate_per_s")))
          a.fail(a.has("pitch_range") ? "pitch_range" : "pitch_rate_per_s",
                 "only for a controllable-pitch propeller (\"controllable_pitch\": true)");
        if (a.has("pitch_range")) {
          const auto& pr = a.array("pitch_range");
          if (pr.size() != 2 || !pr[0].is_number() || !pr[1].is_number())
            a.fail("pitch_range", "expected [min, max] P/D");
          p.min_pitch_ratio = pr[0].get<double>();
          p.max_pitch_ratio = pr[1].get<double>();
          // the B-series fit covers 0.5 <= P/D <= 1.4 (engine/propeller.h): no zero or
          // astern pitch
          if (!(p.min_pitch_ratio >= 0.5 && p.max_pitch_ratio <= 1.4 &&
                p.min_pitch_ratio < p.max_pitch_ratio))
            a.fail("pitch_range", "must satisfy 0.5 <= min < max <= 1.4 (the B-series range)");
        }
        p.pitch_rate_per_s = positive(a, "pitch_rate_per_s", p.pitch_rate_per_s);
        if (p.controllable_pitch &&
            !(p.pitch_ratio >= p.min_pitch_ratio && p.pitch_ratio <= p.max_pitch_ratio))
          a.fail("pitch_ratio", "the initial P/D must lie in pitch_range");
        a.finish();
        v.actuators.propellers.push_back(p);
      } else if (type == "rudder") {
        engine::RudderSpec d;
        d.position_m = vec3(a, "position_m");
        d.area_m2 = positive(a, "area_m2", 0.0);
        d.span_m = positive(a, "span_m", 0.0);
        d.max_angle_rad = ocean::deg_to_rad(positive(a, "max_angle_deg", 35.0));
        d.rate_rad_s = ocean::deg_to_rad(positive(a, "rate_deg_s", 65.0 / 28.0));
        d.stall_angle_rad = ocean::deg_to_rad(positive(a, "stall_angle_deg", 35.0));
        a.finish();
        v.actuators.rudders.push_back(d);
      } else {
        a.fail("type", "unknown actuator type '" + type + "' (propeller, rudder)");
      }
    }
  }
  // "hydrodynamics": the hull's hydrodynamic database (docs/formats.md); resolved later by
  // config/hydrodb/loader.h — only parsed here
  if (r.has("hydrodynamics")) {
    const auto& hj = j.at("hydrodynamics");
    ObjectReader d(hj, where + ": hydrodynamics");
    auto& hs = h.hydrodynamics;
    using K = HydrodynamicsSpec::Kind;
    int kinds = 0;
    for (const auto& [key, kind] : {std::pair{"wamit", K::kWamit},
                                    {"capytaine", K::kCapytaine},
                                    {"bemio", K::kBemio},
                                    {"strip_theory", K::kStripTheory},
                                    {"panel_method", K::kPanelMethod}}) {
      if (!d.has(key)) continue;
      ++kinds;
      hs.kind = kind;
      if (kind == K::kStripTheory) {
        if (!hj.at(key).is_object()) d.fail(key, "expected an object of settings");
        hs.strip_theory_json = hj.at(key).dump();
        hs.strip_theory = strip_theory_settings(hj.at(key), where + ": hydrodynamics.strip_theory");
      } else if (kind == K::kPanelMethod) {
        if (!hj.at(key).is_object()) d.fail(key, "expected an object of settings");
        hs.panel_method_json = hj.at(key).dump();
        hs.panel_method = panel_method_settings(hj.at(key), where + ": hydrodynamics.panel_method");
      } else {
        std::filesystem::path p = d.string(key);
        if (p.is_relative()) p = base_dir / p;
        if (!std::filesystem::is_regular_file(p)) d.fail(key, not_a_file(p));
        hs.file = p.string();
      }
    }
    if (kinds != 1)
      d.fail("wamit",
             "give exactly one of 'wamit', 'capytaine', 'bemio', 'strip_theory', 'panel_method'");
    if (d.has("ulen")) {
      if (hs.kind != K::kWamit) d.fail("ulen", "only for 'wamit'");
      hs.ulen_m = positive(d, "ulen", 1.0);
    }
    // the WAMIT files' conventions (docs/formats.md): axes, .1 index order, heading
    if (d.has("axes")) {
      if (hs.kind != K::kWamit) d.fail("axes", "only for 'wamit'");
      const std::string a = d.string("axes");
      if (a == "x_forward_y_port") {
      } else if (a == "x_aft_y_starboard") {
        hs.wamit_x_aft = hs.wamit_y_starboard = true;
      } else if (a == "x_aft_y_port") {
        hs.wamit_x_aft = true;
      } else if (a == "x_forward_y_starboard") {
        hs.wamit_y_starboard = true;
      } else {
        d.fail("axes", "unknown axes '" + a +
                           "' (x_forward_y_port, x_aft_y_starboard, x_aft_y_port, "
                           "x_forward_y_starboard; z is up)");
      }
    }
    if (d.has("index_order")) {
      if (hs.kind != K::kWamit) d.fail("index_order", "only for 'wamit'");
      const std::string a = d.string("index_order");
      if (a == "force_radiating") {
      } else if (a == "radiating_force") {
        hs.wamit_i_radiating = true;
      } else {
        d.fail("index_order", "unknown order '" + a +
                                  "' (force_radiating: WAMIT's, I the force mode; "
                                  "radiating_force: I the radiating mode)");
      }
    }
    if (d.has("heading")) {
      if (hs.kind != K::kWamit) d.fail("heading", "only for 'wamit'");
      const std::string a = d.string("heading");
      if (a == "towards") {
      } else if (a == "from") {
        hs.wamit_heading_from = true;
      } else {
        d.fail("heading", "unknown convention '" + a +
                              "' (towards: WAMIT's, the direction the waves travel to; from)");
      }
    }
    if (d.has("reference_point_m")) hs.reference_point_H = vec3(d, "reference_point_m");
    if (d.has("body")) {
      if (hs.kind != K::kBemio) d.fail("body", "only for 'bemio'");
      hs.body = d.integer("body", 1);
      if (hs.body < 1) d.fail("body", "must be >= 1");
    }
    // "drift_force": the opt-in time-domain drift element (engine/drift_element.h)
    if (d.has("drift_force")) {
      if (!hj.at("drift_force").is_object()) d.fail("drift_force", "expected an object");
      // the panel method computes the database's drift tables; the WAMIT importer reads .8
      if (hs.kind != K::kPanelMethod && hs.kind != K::kWamit)
        d.fail("drift_force",
               "needs drift coefficients in the database: only 'panel_method' (computed) and "
               "'wamit' (.8 beside the .1) have them");
      ObjectReader f(hj.at("drift_force"), where + ": hydrodynamics.drift_force");
      auto& df = hs.drift_force;
      df.enabled = true;
      const std::string body = f.has("body") ? f.string("body") : "auto";
      df.body_auto = body == "auto";
      if (body == "fixed") {
        df.fixed_body = true;
      } else if (body != "free" && body != "auto") {
        f.fail("body", "must be \"auto\", \"free\" or \"fixed\", got \"" + body + "\"");
      }
      const std::string terms = f.has("terms") ? f.string("terms") : "beyond_froude_krylov";
      if (terms == "full") {
        df.full = true;
      } else if (terms != "beyond_froude_krylov") {
        f.fail("terms", "must be \"beyond_froude_krylov\" or \"full\", got \"" + terms + "\"");
      }
      f.finish();
    }
    d.finish();
  }
  // "dis_entity_type": what a DIS receiver is told this hull is (net/, docs/interop.md)
  if (r.has("dis_entity_type")) {
    const auto& a = r.array("dis_entity_type");
    if (a.size() < 2 || a.size() > 4)
      r.fail("dis_entity_type", "expected [country, category, subcategory, specific] (2 to 4)");
    const int limit[] = {65535, 255, 255, 255};
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_number_integer() || a[i].get<long long>() < 0 ||
          a[i].get<long long>() > limit[i])
        r.fail("dis_entity_type", "entry " + std::to_string(i) + " must be a whole number in [0, " +
                                      std::to_string(limit[i]) + "]");
      h.dis_entity_type.push_back(a[i].get<int>());
    }
  }
  r.finish();
  if (hydrodynamics == Hydrodynamics::kResolve) v.database = shared_hydrodynamics(v.hull);
  return v;
}

Hull read_hull(const nlohmann::json& j, const std::string& where,
               const std::filesystem::path& base_dir) {
  return read_vessel(j, where, base_dir, Hydrodynamics::kSpecOnly).hull;
}

engine::VesselDesign load_vessel(const std::string& name_or_path, Hydrodynamics hydrodynamics) {
  std::filesystem::path p = name_or_path;
  const bool is_path = name_or_path.find('/') != std::string::npos || p.extension() == ".json";
  if (!is_path) {
    p = asset_dir() / "hulls" / (name_or_path + ".json");
    if (!std::filesystem::exists(p)) {
      std::string list;
      for (const auto& n : bundled_hulls()) list += (list.empty() ? "" : ", ") + n;
      throw Error("hull '" + name_or_path + "': no bundled hull of that name (bundled: " + list +
                  "; or give a path to a .json file)");
    }
  }
  if (std::filesystem::is_directory(p)) throw Error(p.string() + ": is a directory, not a file");
  if (!std::filesystem::is_regular_file(p)) throw Error(p.string() + ": no such hull file");
  const std::string where = p.string();
  nlohmann::json j;
  try {
    j = config::parse_json(read_file(p), where);
  } catch (const nlohmann::json::exception& e) {  // e.g. a number overflowing a double
    throw Error(where + ": invalid JSON: " + e.what());
  }
  engine::VesselDesign v = read_vessel(j, where, p.parent_path(), Hydrodynamics::kSpecOnly);
  if (!is_path) v.hull.name = name_or_path;
  if (hydrodynamics == Hydrodynamics::kResolve) v.database = shared_hydrodynamics(v.hull);
  return v;
}

Hull load_hull(const std::string& name_or_path) {
  return load_vessel(name_or_path, Hydrodynamics::kSpecOnly).hull;
}

}  // namespace seaway::config
