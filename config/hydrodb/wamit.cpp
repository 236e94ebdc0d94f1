#include "config/hydrodb/wamit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::config {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// one whitespace-separated line's numbers, with the line number for messages
struct Line {
  int number = 0;
  std::vector<double> v;
};

std::vector<Line> tokenize(std::string_view text, const std::string& file,
                           const std::vector<const char*>& fields, std::size_t min_fields,
                           std::size_t max_fields) {
  std::vector<Line> out;
  std::size_t pos = 0;
  int ln = 0;
  while (pos < text.size()) {
    std::size_t e = text.find('\n', pos);
    if (e == std::string_view::npos) e = text.size();
    std::string line(text.substr(pos, e - pos));
    pos = e + 1;
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream is(line);
    std::vector<std::string> tok;
    for (std::string s; is >> s;) tok.push_back(s);
    if (tok.empty()) continue;
    const std::string where = file + ": line " + std::to_string(ln);
    if (tok.size() < min_fields || tok.size() > max_fields)
      throw Error(where + ": expected " + std::to_string(min_fields) +
                  (min_fields == max_fields ? "" : "-" + std::to_string(max_fields)) +
                  " numbers (" +
                  [&] {
                    std::string f;
                    for (std::size_t i = 0; i < fields.size(); ++i)
                      f += (i ? " " : "") + std::string(fields[i]);
                    return f;
                  }() +
                  "), got " + std::to_string(tok.size()) + " (truncated or malformed)");
    Line l;
    l.number = ln;
    for (std::size_t i = 0; i < tok.size(); ++i) {
      const char* s = tok[i].c_str();
      char* end = nullptr;
      const double d = std::strtod(s, &end);
      const char* fname = i < fields.size() ? fields[i] : "value";
      if (end == s || *end != '\0')
        throw Error(where + ": " + fname + ": not a number '" + tok[i] + "'");
      if (!std::isfinite(d)) throw Error(where + ": " + fname + ": not finite (" + tok[i] + ")");
      l.v.push_back(d);
    }
    out.push_back(std::move(l));
  }
  return out;
}

int mode(double v, const std::string& where, const char* field) {
  if (v != std::floor(v) || v < 1 || v > 6)
    throw Error(where + ": " + field + ": mode " + std::to_string(v) +
                " outside 1-6 (one body, modes surge..yaw)");
  return static_cast<int>(v) - 1;
}

int kexp(int i, int j) { return (i < 3 && j < 3) ? 3 : (i >= 3 && j >= 3) ? 5 : 4; }

// frequency key: ω rounded so that equal periods compare equal
long long key(double w) { return std::llround(w * 1e9); }

// the axis map of WamitConventions (its own inverse): signs per mode
Vector6d axis_signs(const WamitConventions& c) {
  const double sx = c.x_aft ? -1.0 : 1.0, sy = c.y_starboard ? -1.0 : 1.0, d = sx * sy;
  Vector6d t;
  t << sx, sy, 1.0, d * sx, d * sy, d;
  return t;
}

Matrix6d map_matrix(const Matrix6d& m, const Vector6d& t) {
  return t.asDiagonal() * m * t.asDiagonal();
}

// a heading β [rad] between file and body axes (the same map both ways), and the "from"
// convention; result in [0, 2π)
double map_heading(double beta, const WamitConventions& c, bool to_file) {
  const double sx = c.x_aft ? -1.0 : 1.0, sy = c.y_starboard ? -1.0 : 1.0;
  if (!to_file && c.heading_from) beta += M_PI;
  double b = std::atan2(sy * std::sin(beta), sx * std::cos(beta));
  if (to_file && c.heading_from) b -= M_PI;
  b = std::fmod(b, kTwoPi);
  if (b < 0) b += kTwoPi;
  if (b >= kTwoPi - 1e-12 || std::abs(b) < 1e-12) b = 0;
  return b;
}

struct Exc {
  // (ω key, β key) → mode → value
  std::map<std::pair<long long, long long>, std::map<int, std::complex<double>>> v;
  std::map<long long, double> omegas;
  std::map<long long, double> betas;
};

Exc parse_exc(std::string_view text, const std::string& file, const WamitOptions& o) {
  Exc x;
  const auto lines = tokenize(text, file, {"PER", "BETA", "I", "MOD", "PHA", "RE", "IM"}, 7, 7);
  if (lines.empty()) throw Error(file + ": no data");
  std::map<std::pair<long long, long long>, int> first_line;
  for (const Line& l : lines) {
    const std::string where = file + ": line " + std::to_string(l.number);
    if (!(l.v[0] > 0))
      throw Error(where + ": PER: must be a positive period, got " + std::to_string(l.v[0]));
    const double w = kTwoPi / l.v[0];
    const double b = map_heading(ocean::deg_to_rad(l.v[1]), o.conventions, false);
    const int i = mode(l.v[2], where, "I");
    const double scale = o.density_kg_m3 * o.gravity_m_s2 * std::pow(o.ulen_m, i < 3 ? 2 : 3);
    const auto k = std::make_pair(key(w), key(b));
    auto& m = x.v[k];
    if (m.count(i))
      throw Error(where + ": I: mode " + std::to_string(i + 1) +
                  " listed twice at this period and heading");
    m[i] = std::complex<double>(l.v[5], l.v[6]) * (scale * axis_signs(o.conventions)[i]);
    x.omegas[key(w)] = w;
    x.betas[key(b)] = b;
  }
  // complete grid, same modes everywhere
  std::set<int> modes;
  for (const auto& [k, m] : x.v)
    for (const auto& [i, c] : m) modes.insert(i);
  for (const auto& [kw, w] : x.omegas)
    for (const auto& [kb, b] : x.betas) {
      const auto it = x.v.find({kw, kb});
      if (it == x.v.end())
        throw Error(file + ": PER: missing frequency/heading: no data at period " +
                    std::to_string(kTwoPi / w) + " s, heading " +
                    std::to_string(ocean::rad_to_deg(b)) + " deg");
      for (int i : modes)
        if (!it->second.count(i))
          throw Error(file + ": I: mode " + std::to_string(i + 1) + " missing at period " +
                      std::to_string(kTwoPi / w) + " s, heading " +
                      std::to_string(ocean::rad_to_deg(b)) + " deg");
    }
  return x;
}

void fill_exc(const Exc& x, hydro::Database& db, std::vector<std::vector<Vector6c>>& out,
              const std::string& file) {
  std::vector<double> ws, bs;
  for (const auto& [k, w] : x.omegas) ws.push_back(w);
  for (const auto& [k, b] : x.betas) bs.push_back(b);
  if (db.excitation_omegas_rad_s.empty()) {
    db.excitation_omegas_rad_s = ws;
    db.headings_rad = bs;
  } else if (ws.size() != db.excitation_omegas_rad_s.size() ||
             bs.size() != db.headings_rad.size()) {
    throw Error(file + ": PER/BETA: frequencies or headings differ from the other excitation file");
  }
  out.assign(bs.size(), std::vector<Vector6c>(ws.size(), Vector6c::Zero()));
  std::size_t ih = 0;
  for (const auto& [kb, b] : x.betas) {
    std::size_t iw = 0;
    for (const auto& [kw, w] : x.omegas) {
      const auto& m = x.v.at({kw, kb});
      for (const auto& [i, c] : m) out[ih][iw][i] = c;
      ++iw;
    }
    ++ih;
  }
}

// A far-field mean drift file (.8) on the database's excitation grid, per unit amplitude
// squared, body axes (the conventions' signs), about the file's origin.
std::vector<std::vector<Vector6d>> parse_drift(std::string_view text, const std::string& file,
                                               const WamitOptions& o, const hydro::Database& db) {
  const auto lines =
      tokenize(text, file, {"PER", "BETA1", "BETA2", "I", "MOD", "PHA", "RE", "IM"}, 8, 8);
  if (lines.empty()) throw Error(file + ": no data");
  if (db.excitation_omegas_rad_s.empty())
    throw Error(file +
                ": PER: a drift file needs the excitation files' frequencies and headings "
                "(no .3, .3fk or .3sc beside it)");
  std::map<long long, std::size_t> wi, bi;
  for (std::size_t i = 0; i < db.excitation_omegas_rad_s.size(); ++i)
    wi[key(db.excitation_omegas_rad_s[i])] = i;
  for (std::size_t i = 0; i < db.headings_rad.size(); ++i) bi[key(db.headings_rad[i])] = i;
  const Vector6d ts = axis_signs(o.conventions);
  std::vector<std::vector<Vector6d>> out(
      db.headings_rad.size(),
      std::vector<Vector6d>(db.excitation_omegas_rad_s.size(), Vector6d::Zero()));
  std::set<std::tuple<std::size_t, std::size_t, int>> seen;
  for (const Line& l : lines) {
    const std::string where = file + ": line " + std::to_string(l.number);
    if (!(l.v[0] > 0))
      throw Error(where + ": PER: must be a positive period, got " + std::to_string(l.v[0]));
    if (l.v[1] != l.v[2])
      throw Error(where + ": BETA2: bidirectional drift (BETA1 != BETA2) is not supported");
    const int i = mode(l.v[3], where, "I");
    if (!(i == 0 || i == 1 || i == 5))
      throw Error(where + ": I: mode " + std::to_string(i + 1) +
                  ": a far-field .8 has surge, sway and yaw (1, 2, 6)");
    const auto w = wi.find(key(kTwoPi / l.v[0]));
    const auto b = bi.find(key(map_heading(ocean::deg_to_rad(l.v[1]), o.conventions, false)));
    if (w == wi.end() || b == bi.end())
      throw Error(where + ": PER/BETA1: period " + std::to_string(l.v[0]) + " s, heading " +
                  std::to_string(l.v[1]) + " deg is not on the excitation files' grid");
    if (!seen.insert({b->second, w->second, i}).second)
      throw Error(where + ": I: mode " + std::to_string(i + 1) +
                  " listed twice at this period and heading");
    out[b->second][w->second][i] =
        l.v[6] * o.density_kg_m3 * o.gravity_m_s2 * std::pow(o.ulen_m, i < 3 ? 1 : 2) * ts[i];
  }
  const std::size_t need = 3 * db.headings_rad.size() * db.excitation_omegas_rad_s.size();
  if (seen.size() != need)
    throw Error(file + ": PER: " + std::to_string(need - seen.size()) +
                " of the surge/sway/yaw entries of the excitation grid are missing");
  return out;
}

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10e", v);
  return b;
}

}  // namespace

hydro::Database parse_wamit(const WamitTexts& t, const WamitOptions& o) {
  if (!(o.ulen_m > 0) || !std::isfinite(o.ulen_m))
    throw Error(t.name_one + ": ulen: must be positive");
  hydro::Database db;
  db.method = hydro::Method::kImported;
  db.density_kg_m3 = o.density_kg_m3;
  db.gravity_m_s2 = o.gravity_m_s2;
  db.depth_m = o.depth_m;
  db.source = t.name_one;
  db.label = "WAMIT import (" + std::filesystem::path(t.name_one).filename().string() + ")";
  const double rho = o.density_kg_m3, L = o.ulen_m;
  // --- .1 ---
  const auto lines = tokenize(t.one, t.name_one, {"PER", "I", "J", "A", "B"}, 4, 5);
  if (lines.empty()) throw Error(t.name_one + ": no data");
  std::map<long long, std::pair<double, std::map<std::pair<int, int>, std::pair<double, double>>>>
      rows;
  std::map<int, std::map<std::pair<int, int>, double>> special;  // −1: PER < 0, 0: PER = 0
  for (const Line& l : lines) {
    const std::string where = t.name_one + ": line " + std::to_string(l.number);
    const double per = l.v[0];
    int i = mode(l.v[1], where, "I"), j = mode(l.v[2], where, "J");
    if (o.conventions.i_radiating) std::swap(i, j);  // stored as (force mode, radiating mode)
    const double s = rho * std::pow(L, kexp(i, j));
    if (per <= 0.0) {
      auto& m = special[per == 0.0 ? 0 : -1];
      if (m.count({i, j}))
        throw Error(where + ": I J: listed twice at PER " +
                    std::string(per == 0.0 ? "= 0" : "< 0"));
      m[{i, j}] = l.v[3] * s;
      continue;
    }
    if (l.v.size() < 5) throw Error(where + ": B: missing (truncated line)");
    const double w = kTwoPi / per;
    auto& r = rows[key(w)];
    r.first = w;
    if (r.second.count({i, j}))
      throw Error(where + ": I J: (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                  ") listed twice at this period");
    r.second[{i, j}] = {l.v[3] * s, l.v[4] * s * w};
  }
  if (rows.empty()) throw Error(t.name_one + ": PER: no positive periods");
  std::set<std::pair<int, int>> pairs;
  for (const auto& [k, r] : rows)
    for (const auto& [p, v] : r.second) pairs.insert(p);
  hydro::SpeedData sd;
  for (const auto& [k, r] : rows) {
    for (const auto& p : pairs)
      if (!r.second.count(p))
        throw Error(t.name_one + ": PER: missing frequency: coupling (" +
                    std::to_string(p.first + 1) + "," + std::to_string(p.second + 1) +
                    ") absent at period " + std::to_string(kTwoPi / r.first) + " s");
    db.omegas_rad_s.push_back(r.first);
    Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
    for (const auto& [p, v] : r.second) {
      a(p.first, p.second) = v.first;
      b(p.first, p.second) = v.second;
    }
    sd.added_mass.push_back(a);
    sd.damping.push_back(b);
  }
  // PER = 0 / PER < 0 (WAMIT User Manual v7, 4.2: "PER = 0" is the zero period, i.e. ω = ∞;
  // "PER < 0" the infinite period, ω = 0): assigned by the convention, never guessed; a file
  // whose trend says the opposite (an exporter that swapped them) gets a warning
  auto to_mat = [](const std::map<std::pair<int, int>, double>& m) {
    Matrix6d a = Matrix6d::Zero();
    for (const auto& [p, v] : m) a(p.first, p.second) = v;
    return a;
  };
  const Matrix6d& a_hi = sd.added_mass.back();
  const Matrix6d& a_lo = sd.added_mass.front();
  const bool has_inf = special.count(0) > 0, has_zero = special.count(-1) > 0;
  if (has_inf) {
    sd.added_mass_inf = to_mat(special.at(0));
  } else {
    sd.added_mass_inf = a_hi;
    db.warnings.push_back(
        t.name_one +
        ": no infinite-frequency row (PER = 0): A(inf) taken as A at the highest frequency");
  }
  if (has_zero) {
    sd.added_mass_zero = to_mat(special.at(-1));
    sd.has_added_mass_zero = true;
  }
  if (has_inf && has_zero && rows.size() >= 2) {
    const Matrix6d& ai = sd.added_mass_inf;
    const Matrix6d& a0 = sd.added_mass_zero;
    const double as_given = (ai - a_hi).norm() + (a0 - a_lo).norm();
    const double swapped = (a0 - a_hi).norm() + (ai - a_lo).norm();
    if (swapped < 0.5 * as_given)
      db.warnings.push_back(
          t.name_one +
          ": PER: the PER = 0 row (A(inf) by WAMIT's convention) is closer to A at the lowest "
          "frequency and the PER < 0 row (A(0)) to A at the highest: the exporter may have "
          "swapped the two limits; read as WAMIT defines them");
  }
  // --- excitation ---
  const bool has3 = !t.three.empty(), hasfk = !t.three_fk.empty(), hassc = !t.three_sc.empty();
  if (hasfk || hassc || has3) {
    Exc tot, fk, sc;
    if (has3) tot = parse_exc(t.three, t.name_three, o);
    if (hasfk) fk = parse_exc(t.three_fk, t.name_three_fk, o);
    if (hassc) sc = parse_exc(t.three_sc, t.name_three_sc, o);
    std::vector<std::vector<Vector6c>> T, F, S;
    if (hasfk) fill_exc(fk, db, F, t.name_three_fk);
    if (hassc) fill_exc(sc, db, S, t.name_three_sc);
    if (has3) fill_exc(tot, db, T, t.name_three);
    auto zeros = [&] {
      return std::vector<std::vector<Vector6c>>(
          db.headings_rad.size(),
          std::vector<Vector6c>(db.excitation_omegas_rad_s.size(), Vector6c::Zero()));
    };
    if (hasfk && hassc) {
      sd.froude_krylov = F;
      sd.scattered = S;
    } else if (has3 && hasfk) {
      sd.froude_krylov = F;
      S = T;
      for (std::size_t h = 0; h < S.size(); ++h)
        for (std::size_t k = 0; k < S[h].size(); ++k) S[h][k] -= F[h][k];
      sd.scattered = S;
    } else if (has3 && hassc) {
      sd.scattered = S;
      F = T;
      for (std::size_t h = 0; h < F.size(); ++h)
        for (std::size_t k = 0; k < F[h].size(); ++k) F[h][k] -= S[h][k];
      sd.froude_krylov = F;
    } else if (hasfk) {
      sd.froude_krylov = F;
      sd.scattered = zeros();
      db.warnings.push_back(
          t.name_three_fk +
          ": Froude-Krylov part only (no .3sc or .3 beside it): the scattered (diffraction) part "
          "is missing and taken as zero: no diffraction force in the time domain, and the "
          "linear model's excitation is Froude-Krylov only");
    } else if (hassc) {
      sd.scattered = S;
      sd.froude_krylov = zeros();
      db.warnings.push_back(
          t.name_three_sc +
          ": scattered part only (no .3fk or .3 beside it): the Froude-Krylov part is missing "
          "and taken as zero in the linear model (the time domain computes it from the panels)");
    } else {
      db.excitation_omegas_rad_s.clear();
      db.headings_rad.clear();
      db.warnings.push_back(t.name_three +
                            ": total excitation only (no .3fk or .3sc to split it into "
                            "Froude-Krylov and scattered parts): not used, so the database has "
                            "no wave excitation");
    }
  } else {
    db.warnings.push_back(t.name_one +
                          ": no excitation file (.3, .3fk, .3sc) beside it: the database has no "
                          "wave excitation: no diffraction force in the time domain and none "
                          "from the database in the linear model");
  }
  db.speeds.push_back(std::move(sd));
  // --- .hst ---
  if (!t.hst.empty()) {
    const auto hl = tokenize(t.hst, t.name_hst, {"I", "J", "C"}, 3, 3);
    std::set<std::pair<int, int>> seen;
    for (const Line& l : hl) {
      const std::string where = t.name_hst + ": line " + std::to_string(l.number);
      const int i = mode(l.v[0], where, "I"), j = mode(l.v[1], where, "J");
      if (!seen.insert({i, j}).second) throw Error(where + ": I J: listed twice");
      db.hydrostatic_stiffness(i, j) = l.v[2] * rho * o.gravity_m_s2 * std::pow(L, kexp(i, j) - 1);
    }
    db.has_hydrostatic_stiffness = true;
  }
  // --- .8, _fixed.8: far-field mean drift on the excitation grid ---
  if (!t.eight.empty())
    db.speeds.front().drift_far_field = parse_drift(t.eight, t.name_eight, o, db);
  if (!t.eight_fixed.empty())
    db.speeds.front().drift_far_field_fixed = parse_drift(t.eight_fixed, t.name_eight_fixed, o, db);
  // file axes → body axes (WamitConventions; the excitation was mapped as it was read)
  const Vector6d ts = axis_signs(o.conventions);
  if (o.conventions.x_aft || o.conventions.y_starboard) {
    hydro::SpeedData& s0 = db.speeds.front();
    for (auto& m : s0.added_mass) m = map_matrix(m, ts);
    for (auto& m : s0.damping) m = map_matrix(m, ts);
    s0.added_mass_inf = map_matrix(s0.added_mass_inf, ts);
    s0.added_mass_zero = map_matrix(s0.added_mass_zero, ts);
    db.hydrostatic_stiffness = map_matrix(db.hydrostatic_stiffness, ts);
  }
  hydro::validate(db, t.name_one);
  return db;
}

hydro::Database read_wamit(const std::filesystem::path& f1, const WamitOptions& o) {
  WamitTexts t;
  if (!std::filesystem::is_regular_file(f1)) throw Error(f1.string() + ": no such file");
  t.one = read_file(f1);
  t.name_one = f1.string();
  auto opt = [&](const char* ext, std::string& text, std::string& name) {
    std::filesystem::path p = f1;
    p.replace_extension(ext);
    name = p.string();
    if (std::filesystem::is_regular_file(p)) text = read_file(p);
  };
  opt(".3", t.three, t.name_three);
  opt(".3fk", t.three_fk, t.name_three_fk);
  opt(".3sc", t.three_sc, t.name_three_sc);
  opt(".hst", t.hst, t.name_hst);
  opt(".8", t.eight, t.name_eight);
  {
    std::filesystem::path p = f1;
    p.replace_extension("");
    p += "_fixed.8";
    t.name_eight_fixed = p.string();
    if (std::filesystem::is_regular_file(p)) t.eight_fixed = read_file(p);
  }
  hydro::Database db = parse_wamit(t, o);
  // the water depth: HBOT, the first number of the second line of <stem>.pot when present
  // (WAMIT's potential control file, as write_wamit writes it; ≤ 0 infinite), in ULEN
  std::filesystem::path pot = f1;
  pot.replace_extension(".pot");
  if (std::filesystem::is_regular_file(pot)) {
    std::istringstream in(read_file(pot));
    std::string header, line2;
    std::getline(in, header);
    std::getline(in, line2);
    std::istringstream l2(line2);
    double hbot = 0.0;
    if (!(l2 >> hbot) || !std::isfinite(hbot))
      throw Error(pot.string() +
                  ": line 2: HBOT: expected the water depth (a number, <= 0 "
                  "infinite), got '" +
                  line2 + "'");
    if (hbot > 0.0) db.depth_m = hbot * o.ulen_m;
  }
  return db;
}

std::vector<std::filesystem::path> write_wamit(const hydro::Database& db,
                                               const std::filesystem::path& stem, double L,
                                               const WamitConventions& cv) {
  hydro::validate(db, stem.string());
  // body axes → the file's axes (the same map: T is its own inverse)
  const Vector6d ts = axis_signs(cv);
  hydro::SpeedData s = db.speeds.front();
  for (auto& m : s.added_mass) m = map_matrix(m, ts);
  for (auto& m : s.damping) m = map_matrix(m, ts);
  s.added_mass_inf = map_matrix(s.added_mass_inf, ts);
  s.added_mass_zero = map_matrix(s.added_mass_zero, ts);
  for (auto* tab : {&s.froude_krylov, &s.scattered})
    for (auto& row : *tab)
      for (auto& x : row)
        for (int i = 0; i < 6; ++i) x[i] *= ts[i];
  const Matrix6d c_file = map_matrix(db.hydrostatic_stiffness, ts);
  // .1 indices as the convention orders them: (I, J) of element (i, j) = (force, radiating)
  auto ij = [&](int i, int j) {
    return cv.i_radiating ? std::to_string(j + 1) + ' ' + std::to_string(i + 1)
                          : std::to_string(i + 1) + ' ' + std::to_string(j + 1);
  };
  const double rho = db.density_kg_m3, g = db.gravity_m_s2;
  std::vector<std::filesystem::path> out;
  auto path = [&](const char* ext) {
    std::filesystem::path p = stem;
    p += ext;
    return p;
  };
  // couplings present: nonzero anywhere
  auto present = [&](int i, int j) {
    if (s.added_mass_inf(i, j) != 0) return true;
    for (std::size_t k = 0; k < s.added_mass.size(); ++k)
      if (s.added_mass[k](i, j) != 0 || s.damping[k](i, j) != 0) return true;
    return false;
  };
  {
    std::ostringstream os;
    auto special = [&](double per, const Matrix6d& a) {
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (present(i, j))
            os << fmt(per) << ' ' << ij(i, j) << ' '
               << fmt(a(i, j) / (rho * std::pow(L, kexp(i, j)))) << '\n';
    };
    // WAMIT's convention: PER = 0 is ω = ∞ (A(∞)), PER = −1 is ω = 0 (A(0))
    special(0.0, s.added_mass_inf);
    // (not when entries of A(0) do not exist, finite depth: a .1 reader would take the missing
    // ones for zeros; the .pot header says so)
    if (s.has_added_mass_zero && s.added_mass_zero_undefined.empty())
      special(-1.0, s.added_mass_zero);
    for (std::size_t k = 0; k < db.omegas_rad_s.size(); ++k) {
      const double w = db.omegas_rad_s[k];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (present(i, j)) {
            const double sc = rho * std::pow(L, kexp(i, j));
            os << fmt(kTwoPi / w) << ' ' << ij(i, j) << ' ' << fmt(s.added_mass[k](i, j) / sc)
               << ' ' << fmt(s.damping[k](i, j) / (sc * w)) << '\n';
          }
    }
    write_file_atomic(path(".1"), os.str());
    out.push_back(path(".1"));
  }
  auto write_exc = [&](const char* ext, const std::vector<std::vector<Vector6c>>& x) {
    std::ostringstream os;
    for (std::size_t k = 0; k < db.excitation_omegas_rad_s.size(); ++k)
      for (std::size_t h = 0; h < db.headings_rad.size(); ++h)
        for (int i = 0; i < 6; ++i) {
          const std::complex<double> c = x[h][k][i] / (rho * g * std::pow(L, i < 3 ? 2 : 3));
          os << fmt(kTwoPi / db.excitation_omegas_rad_s[k]) << ' '
             << fmt(ocean::rad_to_deg(map_heading(db.headings_rad[h], cv, true))) << ' ' << i + 1
             << ' ' << fmt(std::abs(c)) << ' ' << fmt(ocean::rad_to_deg(std::arg(c))) << ' '
             << fmt(c.real()) << ' ' << fmt(c.imag()) << '\n';
        }
    write_file_atomic(path(ext), os.str());
    out.push_back(path(ext));
  };
  if (!s.froude_krylov.empty() && !s.scattered.empty()) {
    std::vector<std::vector<Vector6c>> tot = s.froude_krylov;
    for (std::size_t h = 0; h < tot.size(); ++h)
      for (std::size_t k = 0; k < tot[h].size(); ++k) tot[h][k] += s.scattered[h][k];
    write_exc(".3", tot);
    write_exc(".3fk", s.froude_krylov);
    write_exc(".3sc", s.scattered);
  }
  if (db.has_hydrostatic_stiffness) {
    std::ostringstream os;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        os << i + 1 << ' ' << j + 1 << ' '
           << fmt(c_file(i, j) / (rho * g * std::pow(L, kexp(i, j) - 1))) << '\n';
    write_file_atomic(path(".hst"), os.str());
    out.push_back(path(".hst"));
  }
  // mean drift (WAMIT .8 momentum / far field: modes 1, 2, 6; .9 pressure / near field: 1–6):
  // PER β₁ β₂ I |F̄| φ Re Im with F̄ = F / (ρ g A² Lᵏ), k = 1 forces, 2 moments; unidirectional
  // (β₁ = β₂), real. The freely floating body as <stem>.8, the fixed body <stem>_fixed.8/.9.
  auto write_drift = [&](const std::string& suffix, const std::vector<std::vector<Vector6d>>& x,
                         bool far) {
    if (x.empty()) return;
    std::ostringstream os;
    for (std::size_t k = 0; k < db.excitation_omegas_rad_s.size(); ++k)
      for (std::size_t h = 0; h < db.headings_rad.size(); ++h)
        for (int i = 0; i < 6; ++i) {
          if (far && !(i == 0 || i == 1 || i == 5)) continue;
          const double f = x[h][k][i] * ts[i] / (rho * g * std::pow(L, i < 3 ? 1 : 2));
          const std::string b = fmt(ocean::rad_to_deg(map_heading(db.headings_rad[h], cv, true)));
          os << fmt(kTwoPi / db.excitation_omegas_rad_s[k]) << ' ' << b << ' ' << b << ' ' << i + 1
             << ' ' << fmt(std::abs(f)) << ' ' << fmt(f < 0 ? 180.0 : 0.0) << ' ' << fmt(f) << ' '
             << fmt(0.0) << '\n';
        }
    std::filesystem::path p = stem;
    p += suffix;
    write_file_atomic(p, os.str());
    out.push_back(p);
  };
  // the run's water depth as WAMIT carries it: HBOT, the second line of its potential control
  // file <stem>.pot (WAMIT User Manual, "POTEN control file": header, HBOT, IRAD IDIFF, NPER,
  // PER(1..NPER), NBETA, BETA(1..NBETA), NBODY, GDF, XBODY(1..4), IMODE(1..6)); −1 (≤ 0) is
  // infinite depth; HBOT in metres / ULEN like every length, periods [s], β [deg] as in .3.
  // Written for the record (the .gdf it names is `seaway hydro`'s mesh export, when written):
  // readers that look for the depth there (BEMRosetta's .pot loader) find it.
  {
    // the modes (1-based, WAMIT's numbering) of A(0)'s entries that do not exist
    auto undefined_modes = [&] {
      std::string m;
      std::array<bool, 6> seen{};
      for (const auto& p : s.added_mass_zero_undefined) seen[std::size_t(p[0])] = true;
      for (int i = 0; i < 6; ++i)
        if (seen[std::size_t(i)]) m += (m.empty() ? "" : ",") + std::to_string(i + 1);
      return m;
    };
    std::ostringstream os;
    os << "seaway " << (db.label.empty() ? std::string("database") : db.label)
       << " (POTEN control file: the run's depth, periods and headings)"
       << (s.has_added_mass_zero && !s.added_mass_zero_undefined.empty()
               ? "; A(0) (PER = -1) not written: in finite depth its entries of modes " +
                     undefined_modes() + " do not exist (ln(1/w) growth), docs/formats.md"
               : std::string())
       << "\n";
    os << fmt(std::isfinite(db.depth_m) ? db.depth_m / L : -1.0) << "  HBOT\n";
    os << "1 1  IRAD, IDIFF\n" << db.excitation_omegas_rad_s.size() << "  NPER\n";
    for (double w : db.excitation_omegas_rad_s) os << fmt(kTwoPi / w) << '\n';
    os << db.headings_rad.size() << "  NBETA\n";
    for (double b : db.headings_rad) os << fmt(ocean::rad_to_deg(map_heading(b, cv, true))) << '\n';
    os << "1  NBODY\n" << stem.filename().string() << ".gdf\n0 0 0 0  XBODY\n1 1 1 1 1 1  IMODE\n";
    write_file_atomic(path(".pot"), os.str());
    out.push_back(path(".pot"));
  }
  // (<stem>.9, the free body's near field, complete in all six since Pinkster's term V is in
  // it: docs/physics.md "Pinkster's term V")
  write_drift(".8", s.drift_far_field, true);
  write_drift(".9", s.drift_near_field, false);
  write_drift("_fixed.8", s.drift_far_field_fixed, true);
  write_drift("_fixed.9", s.drift_near_field_fixed, false);
  return out;
}

}  // namespace seaway::config
