#include "config/hydrodb/cache.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "config/json_reader.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace seaway::config {

namespace {

// Bump when strip theory's algorithm or this file format changes: old entries then miss.
constexpr const char* kFormat = "seaway-hydro-cache 1";
constexpr const char* kAlgorithm = "strip_theory STF1970 rev 2";  // rev 2: Ikeda eddy making

// FNV-1a, 64 bit (Fowler, Noll, Vo): a content hash for cache names, not for security
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void d(double v) {
    if (v == 0.0) v = 0.0;  // −0 and +0 hash alike
    bytes(&v, sizeof v);
  }
  void i(std::int64_t v) { bytes(&v, sizeof v); }
  void s(const std::string& v) {
    i(static_cast<std::int64_t>(v.size()));
    bytes(v.data(), v.size());
  }
  void list(const std::vector<double>& v) {
    i(static_cast<std::int64_t>(v.size()));
    for (double x : v) d(x);
  }
};

nlohmann::json mat(const Matrix6d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) a.push_back(m(r, c));
  return a;
}
nlohmann::json mats(const std::vector<Matrix6d>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : v) a.push_back(mat(m));
  return a;
}
nlohmann::json vecc(const Vector6c& x) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) a.push_back({x[i].real(), x[i].imag()});
  return a;
}
nlohmann::json table(const std::vector<std::vector<Vector6c>>& t) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : t) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& x : row) r.push_back(vecc(x));
    a.push_back(r);
  }
  return a;
}

Matrix6d get_mat(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 36) throw std::runtime_error("expected 36 numbers");
  Matrix6d m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = j.at(6 * r + c).get<double>();
  return m;
}
std::vector<Matrix6d> get_mats(const nlohmann::json& j) {
  std::vector<Matrix6d> v;
  for (const auto& m : j) v.push_back(get_mat(m));
  return v;
}
Vector6c get_vecc(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 6) throw std::runtime_error("expected 6 complex numbers");
  Vector6c x;
  for (int i = 0; i < 6; ++i) {
    if (!j[i].is_array() || j[i].size() != 2) throw std::runtime_error("expected [re, im]");
    x[i] = {j[i][0].get<double>(), j[i][1].get<double>()};
  }
  return x;
}
// a real [heading][ω] table (the mean drift): 6 numbers per entry
nlohmann::json table_d(const std::vector<std::vector<Vector6d>>& t) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : t) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& x : row) r.push_back(std::vector<double>(x.data(), x.data() + 6));
    a.push_back(r);
  }
  return a;
}

std::vector<std::vector<Vector6d>> get_table_d(const nlohmann::json& j) {
  std::vector<std::vector<Vector6d>> t;
  for (const auto& row : j) {
    std::vector<Vector6d> r;
    for (const auto& x : row) {
      const auto v = x.get<std::vector<double>>();
      if (v.size() != 6) throw std::runtime_error("expected 6 numbers");
      r.push_back(Eigen::Map<const Vector6d>(v.data()));
    }
    t.push_back(std::move(r));
  }
  return t;
}

std::vector<std::vector<Vector6c>> get_table(const nlohmann::json& j) {
  std::vector<std::vector<Vector6c>> t;
  for (const auto& row : j) {
    std::vector<Vector6c> r;
    for (const auto& x : row) r.push_back(get_vecc(x));
    t.push_back(std::move(r));
  }
  return t;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string safe_name(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '-';
  return o.empty() ? "hull" : o.substr(0, 40);
}

}  // namespace

std::filesystem::path default_cache_dir() {
  const std::string dir = env("SEAWAY_CACHE_DIR");
  if (dir == "off") return {};
  if (!dir.empty()) return dir;
  if (const std::string x = env("XDG_CACHE_HOME"); !x.empty())
    return std::filesystem::path(x) / "seaway";
  if (const std::string h = env("HOME"); !h.empty())
    return std::filesystem::path(h) / ".cache" / "seaway";
  return {};
}

std::string strip_theory_cache_key(const buoyancy::Hull& hull, const hydro::StripTheoryOptions& o) {
  Fnv f;
  f.s(kFormat);
  f.s(kAlgorithm);
  // the mesh as the physics uses it (after the hull file's scale/offset/transform)
  f.i(static_cast<std::int64_t>(hull.mesh_H.vertices.size()));
  for (const auto& v : hull.mesh_H.vertices)
    for (int k = 0; k < 3; ++k) f.d(v[k]);
  f.i(static_cast<std::int64_t>(hull.mesh_H.triangles.size()));
  for (const auto& t : hull.mesh_H.triangles)
    for (auto k : t) f.i(k);
  // mass properties and water
  f.d(hull.mass_kg);
  for (int k = 0; k < 3; ++k) f.d(hull.cg_H[k]);
  for (int k = 0; k < 3; ++k) f.d(hull.gyradius_m[k]);
  f.d(hull.water_density_kg_m3);
  f.d(hull.design_draft_m.value_or(-1.0));
  f.d(hull.drag.kinematic_viscosity_m2_s);  // Ikeda's friction component
  // the resolved options
  f.i(o.stations);
  f.i(o.panels);
  f.list(o.speeds_m_s);
  f.list(o.froude_numbers);
  f.list(o.headings_rad);
  f.list(o.omegas_rad_s);
  f.list(o.wave_omegas_rad_s);
  f.d(o.gravity_m_s2);
  f.i(o.excitation_grid);
  f.d(o.min_encounter_fraction);
  f.i(o.viscous_roll_damping ? 1 : 0);
  f.d(o.roll_amplitude_rad);
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(f.h));
  return b;
}

std::string database_to_json(const hydro::Database& db, const std::string& key) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["key"] = key;
  j["method"] = static_cast<int>(db.method);
  j["label"] = db.label;
  j["source"] = db.source;
  j["density_kg_m3"] = db.density_kg_m3;
  j["gravity_m_s2"] = db.gravity_m_s2;
  j["depth_m"] = std::isfinite(db.depth_m) ? nlohmann::json(db.depth_m) : nlohmann::json("inf");
  j["omegas_rad_s"] = db.omegas_rad_s;
  j["excitation_omegas_rad_s"] = db.excitation_omegas_rad_s;
  j["headings_rad"] = db.headings_rad;
  j["has_hydrostatic_stiffness"] = db.has_hydrostatic_stiffness;
  j["hydrostatic_stiffness"] = mat(db.hydrostatic_stiffness);
  j["warnings"] = db.warnings;
  for (const auto& s : db.speeds) {
    nlohmann::json sj;
    sj["speed_m_s"] = s.speed_m_s;
    sj["added_mass"] = mats(s.added_mass);
    sj["damping"] = mats(s.damping);
    sj["added_mass_inf"] = mat(s.added_mass_inf);
    sj["damping_inf"] = mat(s.damping_inf);
    sj["has_added_mass_zero"] = s.has_added_mass_zero;
    sj["added_mass_zero"] = mat(s.added_mass_zero);
    {
      nlohmann::json u = nlohmann::json::array();
      for (const auto& p : s.added_mass_zero_undefined) u.push_back({p[0], p[1]});
      sj["added_mass_zero_undefined"] = u;
    }
    sj["viscous_damping"] = mats(s.viscous_damping);
    sj["froude_krylov"] = table(s.froude_krylov);
    sj["scattered"] = table(s.scattered);
    sj["drift_far_field"] = table_d(s.drift_far_field);
    sj["drift_near_field"] = table_d(s.drift_near_field);
    sj["drift_far_field_fixed"] = table_d(s.drift_far_field_fixed);
    sj["drift_near_field_fixed"] = table_d(s.drift_near_field_fixed);
    j["speeds"].push_back(sj);
  }
  return j.dump() + "\n";
}

hydro::Database database_from_json(const std::string& text, const std::string& key,
                                   const std::string& where) {
  hydro::Database db;
  // the field being read, for the message of a malformed entry ("speeds[0].damping: …")
  std::string field, prefix;
  const auto at = [&](const nlohmann::json& o, const char* k) -> const nlohmann::json& {
    field = prefix + k;
    if (!o.is_object() || !o.contains(k)) throw std::runtime_error("missing");
    return o.at(k);
  };
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (at(j, "format").get<std::string>() != kFormat)
      throw std::runtime_error("is not '" + std::string(kFormat) + "'");
    if (at(j, "key").get<std::string>() != key)
      throw std::runtime_error("does not match the file name");
    const int m = at(j, "method").get<int>();
    if (m < 0 || m > 4) throw std::runtime_error("out of range");
    db.method = static_cast<hydro::Method>(m);
    db.label = at(j, "label").get<std::string>();
    db.source = at(j, "source").get<std::string>();
    db.density_kg_m3 = at(j, "density_kg_m3").get<double>();
    db.gravity_m_s2 = at(j, "gravity_m_s2").get<double>();
    db.depth_m = at(j, "depth_m").is_string() ? std::numeric_limits<double>::infinity()
                                              : at(j, "depth_m").get<double>();
    db.omegas_rad_s = at(j, "omegas_rad_s").get<std::vector<double>>();
    db.excitation_omegas_rad_s = at(j, "excitation_omegas_rad_s").get<std::vector<double>>();
    db.headings_rad = at(j, "headings_rad").get<std::vector<double>>();
    db.has_hydrostatic_stiffness = at(j, "has_hydrostatic_stiffness").get<bool>();
    db.hydrostatic_stiffness = get_mat(at(j, "hydrostatic_stiffness"));
    db.warnings = at(j, "warnings").get<std::vector<std::string>>();
    for (const auto& sj : at(j, "speeds")) {
      prefix = "speeds[" + std::to_string(db.speeds.size()) + "].";
      hydro::SpeedData s;
      s.speed_m_s = at(sj, "speed_m_s").get<double>();
      s.added_mass = get_mats(at(sj, "added_mass"));
      s.damping = get_mats(at(sj, "damping"));
      s.added_mass_inf = get_mat(at(sj, "added_mass_inf"));
      s.damping_inf = get_mat(at(sj, "damping_inf"));
      s.has_added_mass_zero = at(sj, "has_added_mass_zero").get<bool>();
      s.added_mass_zero = get_mat(at(sj, "added_mass_zero"));
      if (sj.contains("added_mass_zero_undefined"))
        for (const auto& p : sj.at("added_mass_zero_undefined"))
          s.added_mass_zero_undefined.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
      s.viscous_damping = get_mats(at(sj, "viscous_damping"));
      s.froude_krylov = get_table(at(sj, "froude_krylov"));
      s.scattered = get_table(at(sj, "scattered"));
      // mean drift (absent from entries of other methods written before it: then empty)
      if (sj.contains("drift_far_field")) {
        s.drift_far_field = get_table_d(at(sj, "drift_far_field"));
        s.drift_near_field = get_table_d(at(sj, "drift_near_field"));
        s.drift_far_field_fixed = get_table_d(at(sj, "drift_far_field_fixed"));
        s.drift_near_field_fixed = get_table_d(at(sj, "drift_near_field_fixed"));
      }
      db.speeds.push_back(std::move(s));
    }
  } catch (const std::exception& e) {
    throw Error(where + ": not a sound cache entry: " + (field.empty() ? "" : field + ": ") +
                describe(e));
  }
  if (db.speeds.empty()) throw Error(where + ": not a sound cache entry: no speeds");
  hydro::validate(db, where);
  return db;
}

namespace {
hydro::Database cached_by_key(const std::string& prefix, const std::string& key,
                              const buoyancy::Hull& hull, const std::filesystem::path& dir,
                              const std::function<hydro::Database()>& compute,
                              const std::function<void(const std::string&)>& note,
                              CacheOutcome* outcome) {
  CacheOutcome out;
  if (dir.empty()) {
    if (outcome) *outcome = out;
    return compute();
  }
  out.file = dir / (prefix + "-" + safe_name(hull.name) + "-" + key + ".json");
  out.state = CacheOutcome::State::kMiss;
  std::error_code ec;
  if (std::filesystem::exists(out.file, ec)) {
    try {
      hydro::Database db = database_from_json(read_file(out.file), key, out.file.string());
      out.state = CacheOutcome::State::kHit;
      if (outcome) *outcome = out;
      return db;
    } catch (const std::exception& e) {
      note(std::string("hydro cache: ") + describe(e) + "; recomputing");
      out.state = CacheOutcome::State::kRecomputed;
    }
  }
  hydro::Database db = compute();
  // a cache that cannot take the entry (a file where its directory should be, a read-only or
  // full disk) costs only the time: one note in seaway's words, naming the file once
  const std::string file = out.file.string();
  std::string why;
  std::error_code dir_ec;
  std::filesystem::create_directories(dir, dir_ec);
  if (dir_ec) {
    why = "cannot create the directory " + dir.string() + ": " + dir_ec.message();
  } else {
    try {
      write_file_atomic(out.file, database_to_json(db, key));
    } catch (const std::exception& e) {
      why = describe(e);
      if (why.rfind(file + ": ", 0) == 0) why.erase(0, file.size() + 2);
    }
  }
  if (!why.empty())
    note("hydro cache: cannot store " + file + ": " + why + " (computed again next time)");
  if (outcome) *outcome = out;
  return db;
}
}  // namespace

hydro::Database cached_database(const buoyancy::Hull& hull, const hydro::StripTheoryOptions& opts,
                                const std::filesystem::path& dir,
                                const std::function<hydro::Database()>& compute,
                                const std::function<void(const std::string&)>& note,
                                CacheOutcome* outcome) {
  if (dir.empty()) return cached_by_key("strip", "", hull, dir, compute, note, outcome);
  return cached_by_key("strip", strip_theory_cache_key(hull, opts), hull, dir, compute, note,
                       outcome);
}

std::string panel_method_cache_key(const buoyancy::Hull& hull, const hydro::PanelMethodOptions& o) {
  Fnv f;
  f.s(kFormat);
  f.s("panel-method-7");  // 2: the irregular-frequency lid; 3: the mirrored lid of symmetric
                          // hulls; 4: mean drift; 5: the drift's Kochin quadrature and the free
                          // body's near field (valid25); 6: Pinkster's term V in the free near
                          // field, the mean drift in finite depth (drift25); 7: A(0) in finite
                          // depth (drift25; 6 was also written by its intermediate builds)
  f.i(static_cast<std::int64_t>(hull.mesh_H.vertices.size()));
  for (const auto& v : hull.mesh_H.vertices)
    for (int k = 0; k < 3; ++k) f.d(v[k]);
  f.i(static_cast<std::int64_t>(hull.mesh_H.triangles.size()));
  for (const auto& t : hull.mesh_H.triangles)
    for (auto k : t) f.i(k);
  f.d(hull.mass_kg);
  for (int k = 0; k < 3; ++k) f.d(hull.cg_H[k]);
  f.d(hull.water_density_kg_m3);
  f.list(o.omegas_rad_s);
  f.list(o.headings_rad);
  f.d(o.gravity_m_s2);
  f.d(o.near_factor);
  f.d(o.max_panel_m);
  f.i(o.lid ? 1 : 0);
  f.d(o.lid_panel_m);
  f.i(o.potential_formulation ? 1 : 0);
  f.i(o.infinite_frequency ? 1 : 0);
  f.i(o.zero_frequency ? 1 : 0);
  f.i(static_cast<std::int64_t>(o.symmetry));
  // (finite depth only, so the deep-water keys of existing caches stay valid)
  if (o.depth_m > 0.0 && std::isfinite(o.depth_m)) f.d(o.depth_m);
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(f.h));
  return b;
}

hydro::Database cached_database(const buoyancy::Hull& hull, const hydro::PanelMethodOptions& opts,
                                const std::filesystem::path& dir,
                                const std::function<hydro::Database()>& compute,
                                const std::function<void(const std::string&)>& note,
                                CacheOutcome* outcome) {
  if (dir.empty()) return cached_by_key("panel", "", hull, dir, compute, note, outcome);
  return cached_by_key("panel", panel_method_cache_key(hull, opts), hull, dir, compute, note,
                       outcome);
}

}  // namespace seaway::config
