#include "config/scenario_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "config/json_reader.h"
#include "config/sea_state_json.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"
#include "sim/linear_metrics.h"
#include "sim/metrics.h"
#include "sim/recorder.h"
#include "sim/scenario_world.h"

namespace seaway::config {

using namespace engine;
using namespace sim;

namespace {

using config::ObjectReader;
using ocean::deg_to_rad;

std::string index_path(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

// rudder keys: exactly one of rudder_port_deg / rudder_starboard_deg (≥ 0) or neither
std::optional<double> read_rudder(const ObjectReader& r) {
  const bool port = r.has("rudder_port_deg"), stbd = r.has("rudder_starboard_deg");
  if (port && stbd)
    r.fail("rudder_starboard_deg", "give either rudder_port_deg or rudder_starboard_deg, not both");
  if (r.has("rudder_deg"))
    r.fail("rudder_deg",
           "ambiguous sign: use rudder_port_deg or rudder_starboard_deg (angles >= 0)");
  if (!port && !stbd) return std::nullopt;
  const char* key = port ? "rudder_port_deg" : "rudder_starboard_deg";
  const double deg = r.number(key);
  if (deg < 0.0 || deg > 90.0)
    r.fail(key,
           "must lie in [0, 90] degrees (use the other side's key), got " + std::to_string(deg));
  return port ? rudder_port_rad(deg) : rudder_starboard_rad(deg);
}

void read_control_fields(const ObjectReader& r, ControlCommand& c) {
  if (r.has("shaft_rpm")) c.shaft_rpm = r.number("shaft_rpm");
  if (r.has("pitch_ratio")) {
    c.pitch_ratio = r.number("pitch_ratio");
    if (!(*c.pitch_ratio > 0.0 && *c.pitch_ratio <= 2.0))
      r.fail("pitch_ratio", "must lie in (0, 2]");
  }
  c.rudder_rad = read_rudder(r);
}

bool read_side(const ObjectReader& r, const std::string& key, bool fallback_starboard) {
  if (!r.has(key)) return fallback_starboard;
  const std::string s = r.string(key);
  if (s == "starboard") return true;
  if (s == "port") return false;
  r.fail(key, "expected \"starboard\" or \"port\", got \"" + s + "\"");
}

Manoeuvre read_manoeuvre(const nlohmann::json& j, const std::string& file, const std::string& path,
                         const buoyancy::Hull& hull, const ActuatorSpecs& actuators) {
  ObjectReader r(j, file, path);
  Manoeuvre m;
  const std::string type = r.string("type");
  m.start_s = r.number("start_s", 0.0);
  if (m.start_s < 0.0) r.fail("start_s", "must be >= 0");
  if (type == "turning_circle") {
    m.type = ManoeuvreType::kTurningCircle;
    m.rudder_rad = deg_to_rad(r.number("rudder_deg", 35.0));
    m.to_starboard = read_side(r, "side", true);
  } else if (type == "zigzag") {
    m.type = ManoeuvreType::kZigZag;
    const double rudder_deg = r.number("rudder_deg", 10.0);
    m.rudder_rad = deg_to_rad(rudder_deg);
    m.switch_rad = deg_to_rad(r.number("switch_deg", rudder_deg));
    m.to_starboard = read_side(r, "first_side", true);
    if (!(m.switch_rad > 0.0 && m.switch_rad < deg_to_rad(90)))
      r.fail("switch_deg", "must lie in (0, 90)");
  } else if (type == "stopping") {
    m.type = ManoeuvreType::kStopping;
    const double max_rpm = actuators.propellers.empty() ? 0.0 : actuators.propellers[0].max_rpm;
    m.astern_rpm = r.number("astern_rpm", -max_rpm);
    if (!(m.astern_rpm <= 0.0)) r.fail("astern_rpm", "must be <= 0 (astern)");
  } else {
    r.fail("type", "unknown manoeuvre '" + type + "' (turning_circle, zigzag, stopping)");
  }
  if (m.type != ManoeuvreType::kStopping && !(m.rudder_rad > 0.0 && m.rudder_rad <= deg_to_rad(90)))
    r.fail("rudder_deg", "must lie in (0, 90]");
  if (m.type != ManoeuvreType::kStopping && actuators.rudders.empty())
    r.fail("type", "the hull '" + hull.name + "' has no rudder");
  r.finish();
  return m;
}

// a vessel's "hull": a bundled name, a file, or a definition — the hull and its actuators
VesselDesign read_hull_ref(const nlohmann::json& j, const std::string& file,
                           const std::string& path, const std::filesystem::path& base_dir) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    const bool is_path = s.find('/') != std::string::npos ||
                         (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0);
    try {
      return load_vessel(is_path ? (base_dir / s).string() : s, Hydrodynamics::kSpecOnly);
    } catch (const Error& e) {
      throw Error(file + ": " + path + ": " + e.what());
    }
  }
  ObjectReader r(j, file, path);
  const int given = int(r.has("name")) + int(r.has("file")) + int(r.has("definition"));
  if (given != 1) r.fail("name", "give exactly one of name, file or definition");
  VesselDesign vessel;
  if (r.has("definition")) {
    vessel = read_vessel(j.at("definition"), file + ": " + r.path_of("definition"), base_dir,
                         Hydrodynamics::kSpecOnly);
  } else {
    const std::string key = r.has("name") ? "name" : "file";
    const std::string s = r.string(key);
    try {
      vessel = load_vessel(key == "file" ? (base_dir / s).string() : s, Hydrodynamics::kSpecOnly);
    } catch (const Error& e) {
      throw Error(file + ": " + r.path_of(key) + ": " + e.what());
    }
  }
  r.finish();
  return vessel;
}

// The hull with a point load m_L at r_L = (x_G, y_G, z_L) (hull frame) aboard: parallel-axis
// theorem about the combined centre of gravity G' = (m G + m_L r_L)/(m + m_L). The offsets of
// G and of the load from G' are vertical, so I'xx = m k_xx² + m d_G² + m_L d_L², likewise I'yy,
// I'zz = m k_zz², and no products of inertia appear (the body axes stay principal, as Bullet
// needs); k'_i = √(I'_ii / (m + m_L)).
buoyancy::Hull loaded_hull(const buoyancy::Hull& h, double m_load, double z_load) {
  buoyancy::Hull out = h;
  const double m = h.mass_kg, mt = m + m_load;
  const double zg = (m * h.cg_H.z() + m_load * z_load) / mt;
  const double d_g = h.cg_H.z() - zg, d_l = z_load - zg;
  const double vertical = m * d_g * d_g + m_load * d_l * d_l;
  const Eigen::Vector3d k = h.gyradius_m;
  out.gyradius_m = Eigen::Vector3d(std::sqrt((m * k.x() * k.x() + vertical) / mt),
                                   std::sqrt((m * k.y() * k.y() + vertical) / mt),
                                   std::sqrt(m * k.z() * k.z() / mt));
  out.mass_kg = mt;
  out.cg_H.z() = zg;
  return out;
}

VesselSpec read_vessel_spec(const nlohmann::json& j, const std::string& file,
                            const std::string& path, const std::filesystem::path& base_dir) {
  ObjectReader r(j, file, path);
  VesselSpec v;
  v.name = r.string("name");
  if (v.name.empty() || v.name.find_first_of(" ,\"\n") != std::string::npos)
    r.fail("name", "must be non-empty without spaces, commas or quotes (it prefixes CSV columns)");
  if (r.has("model")) {
    const std::string m = r.string("model");
    if (m == "rao") {
      v.model = MotionModel::kRao;
    } else if (m != "physics") {
      r.fail("model", "expected \"physics\" or \"rao\" (RAO-driven traffic), got \"" + m + "\"");
    }
  }
  if (v.model == MotionModel::kRao)
    for (const char* key : {"controls", "schedule", "manoeuvre", "heave_m", "heel_deg", "trim_deg",
                            "extra_mass_kg", "extra_mass_z_m", "fixed"})
      if (r.has(key))
        r.fail(key,
               "not for a RAO-driven vessel (model \"rao\": a straight course at constant speed)");
  if (!r.has("hull")) r.fail("hull", "missing");
  {
    VesselDesign d = read_hull_ref(j.at("hull"), file, r.path_of("hull"), base_dir);
    v.hull = std::make_shared<buoyancy::Hull>(std::move(d.hull));
    v.actuators = std::move(d.actuators);
  }
  if (r.has("position_m")) {
    const auto& p = r.array("position_m");
    if (p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      r.fail("position_m", "expected [east, north] in metres");
    v.x_m = p[0].get<double>();
    v.y_m = p[1].get<double>();
    if (!std::isfinite(v.x_m) || !std::isfinite(v.y_m)) r.fail("position_m", "must be finite");
  }
  v.heading_rad = deg_to_rad(r.number("heading_deg", 0.0));
  v.heel_rad = deg_to_rad(r.number("heel_deg", 0.0));
  v.trim_rad = deg_to_rad(r.number("trim_deg", 0.0));
  if (std::abs(v.heel_rad) >= deg_to_rad(80)) r.fail("heel_deg", "must lie within (-80, 80)");
  if (std::abs(v.trim_rad) >= deg_to_rad(45)) r.fail("trim_deg", "must lie within (-45, 45)");
  v.heave_m = r.number("heave_m", 0.0);
  if (!std::isfinite(v.heave_m) || std::abs(v.heave_m) > 0.5 * v.hull->extent_m().z())
    r.fail("heave_m", "must lie within half the hull's depth of the equilibrium");
  v.speed_m_s = r.number("speed_m_s", 0.0);
  if (std::abs(v.speed_m_s) > 30.0) r.fail("speed_m_s", "must lie within [-30, 30] m/s");
  if (v.model == MotionModel::kRao && v.speed_m_s < 0.0)
    r.fail("speed_m_s", "must be >= 0 for a RAO-driven vessel (the RAOs are for headway)");
  if (r.has("extra_mass_kg")) {
    v.extra_mass_kg = r.number("extra_mass_kg");
    if (!(v.extra_mass_kg > 0.0)) {
      char got[64];
      std::snprintf(got, sizeof got, "%g", v.extra_mass_kg);
      r.fail("extra_mass_kg", std::string("must be > 0 kg, got ") + got);
    }
    const double zmin = v.hull->mesh_H.vertices.empty() ? 0.0 : v.hull->mesh_H.vertices[0].z();
    double lo = zmin, hi = zmin;
    for (const auto& p : v.hull->mesh_H.vertices) {
      lo = std::min(lo, p.z());
      hi = std::max(hi, p.z());
    }
    v.extra_mass_z_m = r.number("extra_mass_z_m", v.hull->cg_H.z());
    if (!(v.extra_mass_z_m >= lo && v.extra_mass_z_m <= hi))
      r.fail("extra_mass_z_m", "must lie between the keel and the deck (" + std::to_string(lo) +
                                   " to " + std::to_string(hi) + " m)");
    v.unloaded_hull = v.hull;
    v.hull = std::make_shared<buoyancy::Hull>(
        loaded_hull(*v.unloaded_hull, v.extra_mass_kg, v.extra_mass_z_m));
  } else if (r.has("extra_mass_z_m")) {
    r.fail("extra_mass_z_m", "needs extra_mass_kg");
  }
  if (r.has("controls")) {
    ObjectReader c(j.at("controls"), file, r.path_of("controls"));
    ControlCommand cmd;
    read_control_fields(c, cmd);
    c.finish();
    cmd.apply(v.controls);
  }
  if (r.has("schedule")) {
    const auto& arr = r.array("schedule");
    for (std::size_t i = 0; i < arr.size(); ++i) {
      ObjectReader c(arr[i], file, index_path(r.path_of("schedule"), i));
      ControlCommand cmd;
      cmd.t_s = c.number("t_s");
      if (cmd.t_s < 0.0) c.fail("t_s", "must be >= 0");
      read_control_fields(c, cmd);
      c.finish();
      if (!cmd.shaft_rpm && !cmd.pitch_ratio && !cmd.rudder_rad)
        c.fail("t_s", "a command needs shaft_rpm, pitch_ratio or a rudder angle");
      v.schedule.push_back(cmd);
    }
  }
  if (r.has("restraint")) {
    ObjectReader c(j.at("restraint"), file, r.path_of("restraint"));
    v.restraint.enabled = true;
    v.restraint.period_s = c.number("period_s");
    if (!(v.restraint.period_s > 0.0 && v.restraint.period_s <= 3600.0))
      c.fail("period_s", "must lie in (0, 3600] s");
    v.restraint.damping_ratio = c.number("damping_ratio", 0.7);
    if (!(v.restraint.damping_ratio >= 0.0 && v.restraint.damping_ratio <= 10.0))
      c.fail("damping_ratio", "must lie in [0, 10]");
    c.finish();
  }
  v.fixed = r.boolean("fixed", false);
  if (v.fixed && v.restraint.enabled)
    r.fail("fixed", "a fixed vessel is held in all six degrees of freedom: drop its restraint");
  if (v.fixed && std::abs(v.speed_m_s) > 0.0)
    r.fail("fixed", "a fixed vessel cannot have a speed_m_s");
  // a held vessel's drift force (body "auto") is the fixed body's (docs/formats.md)
  if (v.fixed && v.hull->hydrodynamics.drift_force.enabled &&
      v.hull->hydrodynamics.drift_force.body_auto) {
    auto h = std::make_shared<buoyancy::Hull>(*v.hull);
    h->hydrodynamics.drift_force.fixed_body = true;
    v.hull = std::move(h);
  }
  // a P/D command needs a controllable-pitch propeller, and must lie in its pitch_range
  {
    const PropellerSpec* cpp = nullptr;
    for (const auto& p : v.actuators.propellers)
      if (p.controllable_pitch) cpp = &p;
    auto check_pitch = [&](const std::string& where, double pd) {
      if (!cpp)
        throw Error(file + ": " + where + ": the hull '" + v.hull->name +
                    "' has no controllable-pitch propeller");
      if (pd < cpp->min_pitch_ratio || pd > cpp->max_pitch_ratio)
        throw Error(file + ": " + where + ": " + std::to_string(pd) +
                    " is outside the propeller's pitch_range [" +
                    std::to_string(cpp->min_pitch_ratio) + ", " +
                    std::to_string(cpp->max_pitch_ratio) + "]");
    };
    if (!std::isnan(v.controls.pitch_ratio))
      check_pitch(r.path_of("controls") + ".pitch_ratio", v.controls.pitch_ratio);
    for (std::size_t i = 0; i < v.schedule.size(); ++i)
      if (v.schedule[i].pitch_ratio)
        check_pitch(index_path(r.path_of("schedule"), i) + ".pitch_ratio",
                    *v.schedule[i].pitch_ratio);
  }
  if (r.has("manoeuvre")) {
    v.manoeuvre =
        read_manoeuvre(j.at("manoeuvre"), file, r.path_of("manoeuvre"), *v.hull, v.actuators);
    ControlCommand cmd;
    cmd.t_s = v.manoeuvre.start_s;
    if (v.manoeuvre.type == ManoeuvreType::kTurningCircle)
      cmd.rudder_rad = v.manoeuvre.to_starboard ? -v.manoeuvre.rudder_rad : v.manoeuvre.rudder_rad;
    if (v.manoeuvre.type == ManoeuvreType::kStopping) cmd.shaft_rpm = v.manoeuvre.astern_rpm;
    if (cmd.rudder_rad || cmd.shaft_rpm) v.schedule.push_back(cmd);
  }
  if (r.has("dis_entity_id")) {
    const auto& a = r.array("dis_entity_id");
    if (a.size() != 3) r.fail("dis_entity_id", "expected [site, application, entity]");
    for (std::size_t i = 0; i < 3; ++i) {
      const long long lo = i == 2 ? 1 : 0, hi = i == 2 ? 65534 : 65535;
      if (!a[i].is_number_integer() || a[i].get<long long>() < lo || a[i].get<long long>() > hi)
        r.fail("dis_entity_id", "entry " + std::to_string(i) + " must be a whole number in [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
      v.dis_entity_id.push_back(a[i].get<int>());
    }
  }
  r.finish();
  return v;
}

GoldenSpec read_golden(const nlohmann::json& j, const std::string& file,
                       const std::filesystem::path& base_dir, const Scenario& s) {
  ObjectReader r(j, file, "golden");
  GoldenSpec g;
  g.file_as_given = r.string("file");
  if (g.file_as_given.empty()) r.fail("file", "must not be empty");
  g.file = base_dir / g.file_as_given;
  if (!r.has("channels") || !j.at("channels").is_object() || j.at("channels").empty())
    r.fail("channels", "expected an object {\"<vessel>.<column>\": {\"l2\": …, \"linf\": …}}");
  const std::vector<std::string> columns = recording_columns();
  for (const auto& [name, tol] : j.at("channels").items()) {
    const std::string path = "golden.channels." + name;
    const auto dot = name.find('.');
    bool known_vessel = false;
    if (dot != std::string::npos)
      for (const auto& v : s.vessels) known_vessel |= v.name == name.substr(0, dot);
    if (!known_vessel)
      throw Error(file + ": " + path + ": expected \"<vessel>.<column>\" naming a vessel");
    if (std::find(columns.begin(), columns.end(), name.substr(dot + 1)) == columns.end())
      throw Error(file + ": " + path + ": unknown recording column '" + name.substr(dot + 1) +
                  "' (docs/engine.md, \"Recording\")");
    ObjectReader c(tol, file, path);
    GoldenChannel ch;
    ch.name = name;
    if (c.has("l2")) ch.l2 = c.number("l2");
    if (c.has("linf")) ch.linf = c.number("linf");
    if (!ch.l2 && !ch.linf) c.fail("l2", "missing (give l2 and/or linf)");
    if (ch.l2 && !(*ch.l2 > 0.0)) c.fail("l2", "must be > 0");
    if (ch.linf && !(*ch.linf > 0.0)) c.fail("linf", "must be > 0");
    c.finish();
    g.channels.push_back(ch);
  }
  r.finish();
  return g;
}

}  // namespace

Scenario read_scenario(const nlohmann::json& j, const std::string& file,
                       const std::filesystem::path& base_dir, Hydrodynamics hydrodynamics) {
  ObjectReader r(j, file, "");
  Scenario s;
  s.file = file;
  s.name = r.has("name") ? r.string("name") : std::filesystem::path(file).stem().string();
  s.description = r.has("description") ? r.string("description") : "";

  // world
  if (!r.has("world")) r.fail("world", "missing");
  {
    const nlohmann::json& wj = j.at("world");
    ObjectReader w(wj, file, "world");
    s.duration_s = w.number("duration_s");
    if (!(s.duration_s > 0.0 && s.duration_s <= 86400.0))
      w.fail("duration_s", "must lie in (0, 86400] s");
    s.time_step_s = w.number("time_step_s", 1.0 / 200.0);
    if (!(s.time_step_s >= 1e-4 && s.time_step_s <= 0.05))
      w.fail("time_step_s", "must lie in [0.0001, 0.05] s");
    s.seed = w.unsigned_integer("seed", 1);
    s.added_mass_coriolis = w.boolean("added_mass_coriolis", false);
    s.database_pressure_drag = w.boolean("database_pressure_drag", false);
    if (w.has("current")) {  // a uniform current (docs/engine.md, "Current")
      ObjectReader c(wj.at("current"), file, "world.current");
      const double speed = c.number("speed_m_s");
      if (!(std::isfinite(speed) && speed >= 0.0 && speed <= 10.0))
        c.fail("speed_m_s", "must lie in [0, 10] m/s");
      const double dir = c.number("direction_deg");
      if (!std::isfinite(dir)) c.fail("direction_deg", "must be finite");
      c.finish();
      const double a = dir * M_PI / 180.0;  // compass, where it flows to: east = sin, north = cos
      s.current_W = Eigen::Vector3d(speed * std::sin(a), speed * std::cos(a), 0.0);
    }
    if (w.has("wind")) {  // the wind (docs/engine.md, "Wind"; ocean/wind.h)
      ObjectReader c(wj.at("wind"), file, "world.wind");
      ocean::WindSpec ws;
      ws.speed_m_s = c.number("speed_m_s");
      if (!(std::isfinite(ws.speed_m_s) && ws.speed_m_s >= 0.0 && ws.speed_m_s <= 80.0))
        c.fail("speed_m_s", "must lie in [0, 80] m/s");
      const double from = c.number("from_deg");
      if (!std::isfinite(from)) c.fail("from_deg", "must be finite");
      ws.from_rad = from * M_PI / 180.0;  // compass, where it comes FROM
      ws.air_density_kg_m3 = c.number("air_density_kg_m3", ws.air_density_kg_m3);
      if (!(ws.air_density_kg_m3 > 0.5 && ws.air_density_kg_m3 < 2.0))
        c.fail("air_density_kg_m3", "must lie in (0.5, 2) kg/m3");
      if (c.has("gusts")) {
        ObjectReader g(wj.at("wind").at("gusts"), file, "world.wind.gusts");
        ocean::WindGustSpec& gs = ws.gusts;
        gs.enabled = true;
        const std::string spectrum = g.string("spectrum");
        if (spectrum != "npd") g.fail("spectrum", "unknown spectrum '" + spectrum + "' (npd)");
        gs.seed = g.unsigned_integer("seed", s.seed);
        gs.components = g.integer("components", gs.components);
        if (gs.components < 1 || gs.components > 5000)
          g.fail("components", "must lie in [1, 5000]");
        gs.f_min_hz = g.number("f_min_hz", gs.f_min_hz);
        gs.f_max_hz = g.number("f_max_hz", gs.f_max_hz);
        if (!(gs.f_min_hz > 0.0)) g.fail("f_min_hz", "must be > 0");
        if (!(gs.f_max_hz > gs.f_min_hz && gs.f_max_hz <= 10.0))
          g.fail("f_max_hz", "must lie in (f_min_hz, 10] Hz");
        gs.height_m = g.number("height_m", gs.height_m);
        if (!(gs.height_m > 0.0)) g.fail("height_m", "must be > 0");
        g.finish();
      }
      c.finish();
      s.wind = ws;
    }
    if (w.has("transient_s")) {
      s.transient_s = w.number("transient_s");
      if (!(s.transient_s >= 0.0 && s.transient_s < s.duration_s))
        w.fail("transient_s", "must lie in [0, duration_s)");
    }
    const double depth = w.number("depth_m", ocean::kDeepWater);
    if (w.has("depth_m") && !(depth > 0.0)) w.fail("depth_m", "must be > 0");
    if (w.has("sea")) {
      // the world's seed and depth apply unless the sea state gives its own
      nlohmann::json sea = wj.at("sea");
      if (sea.is_object()) {
        if (!sea.contains("seed") && sea.value("type", "") != "regular" &&
            sea.value("type", "") != "list")
          sea["seed"] = s.seed;
        if (w.has("depth_m")) {
          if (sea.contains("depth_m") && sea["depth_m"].is_number() &&
              sea["depth_m"].get<double>() != depth)
            w.fail("sea.depth_m", "differs from world.depth_m (give one)");
          if (sea.value("type", "") != "list") sea["depth_m"] = depth;
        }
      }
      s.sea = config::read_sea_state(sea, file + ": world.sea");
      try {
        s.sea_components = static_cast<int>(ocean::build_components(s.sea).size());
      } catch (const Error& e) {
        throw Error(file + ": world.sea: " + e.what());
      }
    } else {
      s.sea.type = ocean::SeaType::kList;  // calm: no components
      s.sea.depth_m = depth;
    }
    w.finish();
  }

  // vessels
  const auto& arr = r.array("vessels");
  if (arr.empty()) r.fail("vessels", "needs at least one vessel");
  std::set<std::string> names;
  std::vector<std::string> hull_paths[2];  // "vessels[i].hull" of the physics vessels, traffic
  for (std::size_t i = 0; i < arr.size(); ++i) {
    VesselSpec v = read_vessel_spec(arr[i], file, index_path("vessels", i), base_dir);
    hull_paths[v.model == MotionModel::kRao].push_back(index_path("vessels", i) + ".hull");
    if (!names.insert(v.name).second)
      throw Error(file + ": " + index_path("vessels", i) + ".name: duplicate vessel name '" +
                  v.name + "'");
    for (const auto& c : v.schedule)
      if (c.t_s > s.duration_s)
        throw Error(file + ": " + index_path("vessels", i) + ".schedule: a command at t_s = " +
                    std::to_string(c.t_s) + " s is after world.duration_s");
    (v.model == MotionModel::kRao ? s.traffic : s.vessels).push_back(std::move(v));
  }
  if (s.vessels.empty())
    r.fail("vessels", "needs at least one physics vessel (all are model \"rao\")");

  // geo: the world frame on the Earth, and the UTC of t = 0 (network outputs)
  if (r.has("geo")) {
    ObjectReader g(j.at("geo"), file, "geo");
    s.geo.given = true;
    s.geo.origin_lat_deg = g.number("origin_lat_deg");
    s.geo.origin_lon_deg = g.number("origin_lon_deg");
    s.geo.origin_height_m = g.number("origin_height_m", 0.0);
    if (!(std::abs(s.geo.origin_lat_deg) <= 90.0))
      g.fail("origin_lat_deg", "must lie in [-90, 90]");
    if (!(std::abs(s.geo.origin_lon_deg) <= 180.0))
      g.fail("origin_lon_deg", "must lie in [-180, 180]");
    if (!(std::abs(s.geo.origin_height_m) <= 1e4))
      g.fail("origin_height_m", "must lie within 10 km of the ellipsoid");
    if (g.has("start_utc")) s.geo.start_utc = g.string("start_utc");
    g.finish();
  }

  // outputs
  if (r.has("outputs")) {
    ObjectReader o(j.at("outputs"), file, "outputs");
    if (o.has("recording")) s.outputs.recording = o.string("recording");
    if (o.has("summary")) s.outputs.summary = o.string("summary");
    s.outputs.interval_s = o.number("interval_s", s.outputs.interval_s);
    for (const char* key : {"recording", "summary"}) {
      const std::string& v =
          std::string(key) == "recording" ? s.outputs.recording : s.outputs.summary;
      if (v.find('/') != std::string::npos || v == "." || v == "..")
        o.fail(key, "must be a plain file name (it is written in the --out directory)");
    }
    o.finish();
  }
  if (!(s.outputs.interval_s >= s.time_step_s))
    throw Error(file + ": outputs.interval_s: must be >= world.time_step_s");

  // expect
  if (r.has("expect")) {
    const auto& ex = r.array("expect");
    for (std::size_t i = 0; i < ex.size(); ++i) {
      ObjectReader e(ex[i], file, index_path("expect", i));
      Expectation x;
      x.metric = e.string("metric");
      if (e.has("vessel")) {
        x.vessel = e.string("vessel");
      } else if (s.vessels.size() == 1) {
        x.vessel = s.vessels[0].name;
      } else {
        e.fail("vessel", "missing (the scenario has several vessels)");
      }
      const VesselSpec* vs = nullptr;
      for (const auto& v : s.vessels)
        if (v.name == x.vessel) vs = &v;
      if (!vs)
        for (const auto& v : s.traffic)
          if (v.name == x.vessel)
            e.fail("vessel",
                   "'" + x.vessel + "' is RAO-driven traffic (model \"rao\"): it has no metrics");
      if (!vs) e.fail("vessel", "no vessel named '" + x.vessel + "'");
      const std::string why = linear_metric_requirement(x.metric, *vs, s.sea_components);
      if (!why.empty()) e.fail("metric", why);
      const auto known = scenario_metric_names(*vs, s.sea_components);
      if (std::find(known.begin(), known.end(), x.metric) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        e.fail("metric", "unknown metric '" + x.metric + "' for vessel '" + x.vessel +
                             "' (known: " + list + ")");
      }
      const bool two = e.has("value") || e.has("tolerance");
      const bool one = e.has("min") || e.has("max");
      if (two && one)
        e.fail(e.has("value") ? "value" : "tolerance",
               "give either value and tolerance, or min and/or max, not both");
      if (!two && !one) e.fail("value", "missing (give value and tolerance, or min and/or max)");
      if (two) {
        x.value = e.number("value");
        x.tolerance = e.number("tolerance");
        if (!(x.tolerance > 0.0)) e.fail("tolerance", "must be > 0");
      } else {
        x.one_sided = true;
        if (e.has("min")) x.min = e.number("min");
        if (e.has("max")) x.max = e.number("max");
        if (x.min && x.max && !(*x.min < *x.max)) e.fail("max", "must be > min");
      }
      e.finish();
      s.expect.push_back(x);
    }
  }
  if (r.has("golden")) s.golden = read_golden(j.at("golden"), file, base_dir, s);
  r.finish();
  // the vessels' hydrodynamic databases, once everything else is known to be valid: each for
  // the hull as it sails (a load aboard moves G, the database's reference point)
  if (hydrodynamics == Hydrodynamics::kResolve) {
    for (int list = 0; list < 2; ++list) {
      std::vector<VesselSpec>& vs = list == 0 ? s.vessels : s.traffic;
      for (std::size_t k = 0; k < vs.size(); ++k) {
        try {
          vs[k].database = shared_hydrodynamics(*vs[k].hull);
        } catch (const Error& e) {
          throw Error(file + ": " + hull_paths[list][k] + ": " + e.what());
        }
      }
    }
    // a database for another water depth than the sea's is used as it is: said, once here
    for (const std::string& w : sim::database_depth_warnings(s))
      std::fprintf(stderr, "seaway: warning: %s: %s\n", file.c_str(), w.c_str());
  }
  return s;
}

Scenario load_scenario(const std::string& name_or_path, Hydrodynamics hydrodynamics) {
  std::filesystem::path path = name_or_path;
  const bool is_path = name_or_path.find('/') != std::string::npos || path.extension() == ".json" ||
                       std::filesystem::exists(path);
  if (!is_path) {
    // a bundled name: assets/scenarios/<name>.json, or one of the regression catalogue's
    // (assets/scenarios/regress/<name>.json, e.g. the ship120 IMO manoeuvres)
    path = buoyancy::asset_dir() / "scenarios" / (name_or_path + ".json");
    const std::filesystem::path in_catalogue =
        buoyancy::asset_dir() / "scenarios" / "regress" / (name_or_path + ".json");
    if (!std::filesystem::exists(path) && std::filesystem::exists(in_catalogue))
      path = in_catalogue;
  }
  const std::string file = path.string();
  if (!std::filesystem::exists(path))
    throw Error(file + ": no such scenario file" +
                (is_path ? std::string() : " (not a bundled scenario name either)"));
  return read_scenario(config::parse_json(read_file(path), file), file, path.parent_path(),
                       hydrodynamics);
}

}  // namespace seaway::config
