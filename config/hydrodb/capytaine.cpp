#include "config/hydrodb/capytaine.h"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>

#include "core/error.h"

namespace seaway::config {

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct Nc {
  int id = -1;
  std::string file;
  ~Nc() {
    if (id >= 0) nc_close(id);
  }
  [[noreturn]] void fail(const std::string& var, const std::string& what) const {
    throw Error(file + ": " + var + ": " + what);
  }
  int var(const char* name, bool required = true) const {
    int v = -1;
    if (nc_inq_varid(id, name, &v) != NC_NOERR) {
      if (required) fail(name, "missing variable");
      return -1;
    }
    return v;
  }
  // dims of a variable by name
  std::vector<std::pair<std::string, std::size_t>> dims(int v, const char* name) const {
    int nd = 0;
    if (nc_inq_varndims(id, v, &nd) != NC_NOERR || nd < 0 || nd > 8) fail(name, "bad dimensions");
    std::vector<int> d(nd);
    nc_inq_vardimid(id, v, d.data());
    std::vector<std::pair<std::string, std::size_t>> out;
    for (int k : d) {
      char n[NC_MAX_NAME + 1] = {0};
      std::size_t len = 0;
      nc_inq_dim(id, k, n, &len);
      out.push_back({n, len});
    }
    return out;
  }
  std::vector<double> values(int v, const char* name, std::size_t expect) const {
    // a small file can declare a huge variable (unwritten data reads as the fill value): cap
    // the implied size before allocating
    // (a large real database: 1000 frequencies × 100 headings × 60 dofs = 6e6 values)
    constexpr std::size_t kMaxValues = 10'000'000;  // 80 MB of doubles
    if (expect > kMaxValues)
      fail(name, "more than " + std::to_string(kMaxValues) + " values (the limit of a variable)");
    if (expect == 0) fail(name, "empty");
    std::vector<double> x(expect);
    if (nc_get_var_double(id, v, x.data()) != NC_NOERR) fail(name, "cannot read as numbers");
    for (double d : x)
      if (!std::isfinite(d)) fail(name, "not finite (NaN or Inf)");
    return x;
  }
  double scalar(const char* name, double fallback) const {
    const int v = var(name, false);
    double x = fallback;
    if (v >= 0) {
      if (!dims(v, name).empty()) fail(name, "expected a scalar");
      if (nc_get_var_double(id, v, &x) != NC_NOERR) fail(name, "cannot read");
    } else if (nc_get_att_double(id, NC_GLOBAL, name, &x) != NC_NOERR) {
      x = fallback;
    }
    return x;
  }
};

// index into a variable's flat data for named dimension indices
struct Indexer {
  std::vector<std::size_t> stride;
  std::map<std::string, int> pos;
  Indexer(const std::vector<std::pair<std::string, std::size_t>>& d) {
    stride.assign(d.size(), 1);
    for (int k = static_cast<int>(d.size()) - 2; k >= 0; --k)
      stride[k] = stride[k + 1] * d[k + 1].second;
    for (std::size_t k = 0; k < d.size(); ++k) pos[d[k].first] = static_cast<int>(k);
  }
  std::size_t at(const std::map<std::string, std::size_t>& idx) const {
    std::size_t o = 0;
    for (const auto& [n, i] : idx) o += stride[pos.at(n)] * i;
    return o;
  }
};

std::vector<int> dof_order(const Nc& nc, const char* name, std::size_t n) {
  if (n != 6)
    nc.fail(name, "expected 6 degrees of freedom (one rigid body), got " + std::to_string(n));
  std::vector<int> order(6);
  std::iota(order.begin(), order.end(), 0);
  const int v = nc.var(name, false);
  if (v < 0) return order;
  nc_type t;
  nc_inq_vartype(nc.id, v, &t);
  if (t != NC_STRING) return order;
  // nc_get_var_string writes the whole variable: it must be exactly the 6 names
  const auto d = nc.dims(v, name);
  if (d.size() != 1 || d[0].second != 6)
    nc.fail(name, "expected 6 names (one per degree of freedom)");
  std::array<char*, 6> s{};
  if (nc_get_var_string(nc.id, v, s.data()) != NC_NOERR) {
    nc_free_string(6, s.data());  // a read that fails part way may have allocated some
    nc.fail(name, "cannot read the names");
  }
  static const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) {
    std::string x = s[k] ? s[k] : "";
    std::transform(x.begin(), x.end(), x.begin(), [](unsigned char c) { return std::tolower(c); });
    int m = -1;
    for (int q = 0; q < 6; ++q)
      if (x == names[q]) m = q;
    if (m < 0) {
      nc_free_string(6, s.data());
      nc.fail(name, "unknown degree of freedom '" + x + "' (Surge, Sway, Heave, Roll, Pitch, Yaw)");
    }
    order[k] = m;
  }
  nc_free_string(6, s.data());
  return order;
}

}  // namespace

hydro::Database read_capytaine(const std::filesystem::path& path) {
  Nc nc;
  nc.file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw Error(nc.file + ": no such file");
  if (nc_open(nc.file.c_str(), NC_NOWRITE, &nc.id) != NC_NOERR) {
    nc.id = -1;
    throw Error(nc.file + ": not a NetCDF file");
  }
  hydro::Database db;
  db.method = hydro::Method::kImported;
  db.source = nc.file;
  db.label = "Capytaine import (" + path.filename().string() + ")";
  db.density_kg_m3 = nc.scalar("rho", 1025.0);
  db.gravity_m_s2 = nc.scalar("g", 9.81);
  const double depth = nc.scalar("water_depth", INFINITY);
  db.depth_m = depth > 0 ? depth : INFINITY;
  const int vw = nc.var("omega");
  const auto dw = nc.dims(vw, "omega");
  if (dw.size() != 1) nc.fail("omega", "expected one dimension");
  const std::vector<double> om = nc.values(vw, "omega", dw[0].second);
  std::vector<std::size_t> pw(om.size());
  std::iota(pw.begin(), pw.end(), 0);
  std::sort(pw.begin(), pw.end(), [&](std::size_t a, std::size_t b) { return om[a] < om[b]; });
  for (std::size_t k : pw) db.omegas_rad_s.push_back(om[k]);
  hydro::SpeedData sd;
  sd.added_mass.assign(om.size(), Matrix6d::Zero());
  sd.damping.assign(om.size(), Matrix6d::Zero());
  for (const char* name : {"added_mass", "radiation_damping"}) {
    const int v = nc.var(name);
    const auto d = nc.dims(v, name);
    Indexer ix(d);
    std::size_t total = 1;
    for (const auto& [n, l] : d)  // saturating: values() rejects anything past its cap
      total = (l != 0 && total > SIZE_MAX / l) ? SIZE_MAX : total * l;
    for (const char* need : {"omega", "radiating_dof", "influenced_dof"})
      if (!ix.pos.count(need) || d.size() != 3)
        nc.fail(name, std::string("expected dimensions omega, radiating_dof, influenced_dof"));
    if (d[ix.pos.at("omega")].second != om.size())
      nc.fail(name, "omega dimension differs from omega");
    const auto ro = dof_order(nc, "radiating_dof", d[ix.pos.at("radiating_dof")].second);
    const auto io = dof_order(nc, "influenced_dof", d[ix.pos.at("influenced_dof")].second);
    const std::vector<double> x = nc.values(v, name, total);
    for (std::size_t k = 0; k < om.size(); ++k)
      for (std::size_t r = 0; r < 6; ++r)
        for (std::size_t c = 0; c < 6; ++c) {
          const double val =
              x[ix.at({{"omega", pw[k]}, {"radiating_dof", r}, {"influenced_dof", c}})];
          auto& m = (name[0] == 'a') ? sd.added_mass[k] : sd.damping[k];
          m(io[c], ro[r]) = val;
        }
  }
  sd.added_mass_inf = sd.added_mass.back();
  db.warnings.push_back(nc.file +
                        ": no infinite-frequency added mass in Capytaine output: A(inf) taken as A "
                        "at the highest frequency");
  // excitation
  const int vd = nc.var("diffraction_force", false), vf = nc.var("Froude_Krylov_force", false);
  if (vd >= 0 && vf >= 0) {
    const int vb = nc.var("wave_direction");
    const auto db_ = nc.dims(vb, "wave_direction");
    if (db_.size() != 1) nc.fail("wave_direction", "expected one dimension");
    std::vector<double> be = nc.values(vb, "wave_direction", db_[0].second);
    for (double& b : be) {
      b = std::fmod(b, kTwoPi);
      if (b < 0) b += kTwoPi;
    }
    std::vector<std::size_t> pb(be.size());
    std::iota(pb.begin(), pb.end(), 0);
    std::sort(pb.begin(), pb.end(), [&](std::size_t a, std::size_t b) { return be[a] < be[b]; });
    for (std::size_t k : pb) db.headings_rad.push_back(be[k]);
    db.excitation_omegas_rad_s = db.omegas_rad_s;
    for (const auto& [name, v] :
         {std::pair{"diffraction_force", vd}, {"Froude_Krylov_force", vf}}) {
      const auto d = nc.dims(v, name);
      Indexer ix(d);
      std::size_t total = 1;
      for (const auto& [n, l] : d)  // saturating: values() rejects anything past its cap
        total = (l != 0 && total > SIZE_MAX / l) ? SIZE_MAX : total * l;
      if (d.size() != 4)
        nc.fail(name, "expected dimensions complex, omega, wave_direction, influenced_dof");
      for (const char* need : {"complex", "omega", "wave_direction", "influenced_dof"})
        if (!ix.pos.count(need)) nc.fail(name, std::string("missing dimension ") + need);
      if (d[ix.pos.at("complex")].second != 2)
        nc.fail(name, "complex dimension must have 2 entries (re, im)");
      if (d[ix.pos.at("omega")].second != om.size())
        nc.fail(name, "omega dimension differs from omega");
      if (d[ix.pos.at("wave_direction")].second != be.size())
        nc.fail(name, "wave_direction dimension differs");
      const auto io = dof_order(nc, "influenced_dof", d[ix.pos.at("influenced_dof")].second);
      const std::vector<double> x = nc.values(v, name, total);
      std::vector<std::vector<Vector6c>> t(be.size(),
                                           std::vector<Vector6c>(om.size(), Vector6c::Zero()));
      for (std::size_t h = 0; h < be.size(); ++h)
        for (std::size_t k = 0; k < om.size(); ++k)
          for (std::size_t c = 0; c < 6; ++c) {
            std::map<std::string, std::size_t> idx{
                {"omega", pw[k]}, {"wave_direction", pb[h]}, {"influenced_dof", c}, {"complex", 0}};
            const double re = x[ix.at(idx)];
            idx["complex"] = 1;
            const double im = x[ix.at(idx)];
            t[h][k][io[c]] = std::complex<double>(re, -im);  // e^{−iωt} → e^{iωt}: conjugate
          }
      (name[0] == 'd' ? sd.scattered : sd.froude_krylov) = t;
    }
  }
  db.speeds.push_back(sd);
  hydro::validate(db, nc.file);
  return db;
}

}  // namespace seaway::config
