#include "config/hydrodb/bemio.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::config {

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct H5 {
  hid_t id = -1;
  std::string file;
  ~H5() {
    if (id >= 0) H5Fclose(id);
  }
  [[noreturn]] void fail(const std::string& ds, const std::string& what) const {
    throw Error(file + ": " + ds + ": " + what);
  }
  bool exists(const std::string& path) const {
    // every link on the way must exist
    std::size_t p = 1;
    while (true) {
      const std::size_t q = path.find('/', p);
      const std::string part = path.substr(0, q);
      if (H5Lexists(id, part.c_str(), H5P_DEFAULT) <= 0) return false;
      if (q == std::string::npos) return true;
      p = q + 1;
    }
  }
  // dims and data as double
  std::vector<double> read(const std::string& path, std::vector<hsize_t>& dims,
                           bool required = true) const {
    dims.clear();
    if (!exists(path)) {
      if (required) fail(path, "missing dataset");
      return {};
    }
    const hid_t d = H5Dopen2(id, path.c_str(), H5P_DEFAULT);
    if (d < 0) fail(path, "not a dataset");
    const hid_t s = H5Dget_space(d);
    const int nd = H5Sget_simple_extent_ndims(s);
    if (nd < 0 || nd > 8) {
      H5Sclose(s);
      H5Dclose(d);
      fail(path, "bad dataspace");
    }
    dims.resize(nd);
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    // a small file can declare a huge dataset (chunks never written read as the fill value):
    // cap the implied size before allocating
    // (a large real database: 1000 frequencies × 100 headings × 60 dofs = 6e6 values)
    constexpr hsize_t kMaxValues = 10'000'000;  // 80 MB of doubles
    hsize_t n = 1;
    for (hsize_t x : dims) {
      if (x != 0 && n > kMaxValues / x) {
        H5Sclose(s);
        H5Dclose(d);
        fail(path, "more than " + std::to_string(kMaxValues) + " values (the limit of a dataset)");
      }
      n *= x;
    }
    std::vector<double> v(n);
    const herr_t e = n ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : 0;
    H5Sclose(s);
    H5Dclose(d);
    if (e < 0) fail(path, "cannot read as numbers");
    for (double x : v)
      if (!std::isfinite(x)) fail(path, "not finite (NaN or Inf)");
    return v;
  }
  double scalar(const std::string& path, double fallback) const {
    std::vector<hsize_t> d;
    const auto v = read(path, d, false);
    if (v.empty()) return fallback;
    if (v.size() != 1) fail(path, "expected a scalar");
    return v[0];
  }
};

// a MATLAB-ordered 3-D array [a, b, c] read from HDF5: element (i, j, k)
struct Array3 {
  std::vector<double> v;
  std::vector<hsize_t> d;
  bool matlab = true;  // HDF5 dims [c, b, a]
  double at(std::size_t i, std::size_t j, std::size_t k) const {
    return matlab ? v[(k * d[1] + j) * d[2] + i] : v[(i * d[1] + j) * d[2] + k];
  }
};

Array3 array3(const H5& h, const std::string& path, std::size_t a, std::size_t b_min, std::size_t c,
              bool required = true) {
  Array3 x;
  x.v = h.read(path, x.d, required);
  if (x.v.empty() && !required) return x;
  if (x.d.size() == 2 && c == 1) x.d.insert(x.d.begin(), 1);
  if (x.d.size() != 3) h.fail(path, "expected a 3-D array");
  if (x.d[0] == c && x.d[2] == a && x.d[1] >= b_min) {
    x.matlab = true;
  } else if (x.d[0] == a && x.d[2] == c && x.d[1] >= b_min) {
    x.matlab = false;
  } else {
    h.fail(path, "dimensions " + std::to_string(x.d[0]) + "x" + std::to_string(x.d[1]) + "x" +
                     std::to_string(x.d[2]) + " do not match [6, >=" + std::to_string(b_min) +
                     ", " + std::to_string(c) + "] (frequencies/headings missing?)");
  }
  return x;
}

}  // namespace

hydro::Database read_bemio(const std::filesystem::path& path, int body) {
  H5 h;
  h.file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw Error(h.file + ": no such file");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors as messages, not stderr dumps
  if (H5Fis_hdf5(h.file.c_str()) <= 0) throw Error(h.file + ": not an HDF5 file");
  h.id = H5Fopen(h.file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (h.id < 0) throw Error(h.file + ": cannot open");
  hydro::Database db;
  db.method = hydro::Method::kImported;
  db.source = h.file;
  db.label = "BEMIO import (" + path.filename().string() + ")";
  const double rho = h.scalar("/simulation_parameters/rho", 1025.0);
  const double g = h.scalar("/simulation_parameters/g", 9.81);
  if (!(rho > 0) || !(g > 0)) h.fail("/simulation_parameters/rho", "rho and g must be positive");
  db.density_kg_m3 = rho;
  db.gravity_m_s2 = g;
  const double depth = h.scalar("/simulation_parameters/water_depth", INFINITY);
  db.depth_m = depth > 0 ? depth : INFINITY;
  std::vector<hsize_t> d;
  const std::vector<double> w = h.read("/simulation_parameters/w", d);
  for (std::size_t k = 1; k < w.size(); ++k)
    if (!(w[k] > w[k - 1])) h.fail("/simulation_parameters/w", "frequencies not ascending");
  const std::size_t nw = w.size();
  if (nw == 0) h.fail("/simulation_parameters/w", "empty");
  db.omegas_rad_s = w;
  const std::string b = "/body" + std::to_string(body) + "/hydro_coeffs/";
  if (!h.exists("/body" + std::to_string(body)))
    h.fail("/body" + std::to_string(body), "missing body");
  const std::size_t c0 = 6 * static_cast<std::size_t>(body - 1);
  const Array3 A = array3(h, b + "added_mass/all", 6, c0 + 6, nw);
  const Array3 B = array3(h, b + "radiation_damping/all", 6, c0 + 6, nw);
  hydro::SpeedData sd;
  for (std::size_t k = 0; k < nw; ++k) {
    Matrix6d a, bb;
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) {
        a(i, j) = rho * A.at(i, c0 + j, k);          // stored A/ρ
        bb(i, j) = rho * w[k] * B.at(i, c0 + j, k);  // stored B/(ρω)
      }
    sd.added_mass.push_back(a);
    sd.damping.push_back(bb);
  }
  {
    const Array3 Ai = array3(h, b + "added_mass/inf_freq", 6, c0 + 6, 1, false);
    if (Ai.v.empty()) {
      sd.added_mass_inf = sd.added_mass.back();
      db.warnings.push_back(h.file +
                            ": no added_mass/inf_freq: A(inf) taken as A at the highest frequency");
    } else {
      for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t j = 0; j < 6; ++j) sd.added_mass_inf(i, j) = rho * Ai.at(i, c0 + j, 0);
    }
  }
  const bool has_fk = h.exists(b + "excitation/froude-krylov/re");
  const bool has_sc = h.exists(b + "excitation/scattering/re");
  const bool has_ex = h.exists(b + "excitation/re");
  if (has_fk || has_sc) {
    const std::vector<double> dir = h.read("/simulation_parameters/wave_dir", d);
    std::vector<double> be(dir.size());
    for (std::size_t k = 0; k < dir.size(); ++k) {
      be[k] = std::fmod(ocean::deg_to_rad(dir[k]), kTwoPi);
      if (be[k] < 0) be[k] += kTwoPi;
    }
    std::vector<std::size_t> pb(be.size());
    std::iota(pb.begin(), pb.end(), 0);
    std::sort(pb.begin(), pb.end(), [&](std::size_t x, std::size_t y) { return be[x] < be[y]; });
    for (std::size_t k : pb) db.headings_rad.push_back(be[k]);
    db.excitation_omegas_rad_s = w;
    auto read_x = [&](const std::string& p) {
      const Array3 re = array3(h, p + "/re", 6, be.size(), nw);
      const Array3 im = array3(h, p + "/im", 6, be.size(), nw);
      std::vector<std::vector<Vector6c>> t(be.size(), std::vector<Vector6c>(nw));
      for (std::size_t q = 0; q < be.size(); ++q)
        for (std::size_t k = 0; k < nw; ++k)
          for (std::size_t i = 0; i < 6; ++i)
            t[q][k][i] = rho * g * std::complex<double>(re.at(i, pb[q], k), im.at(i, pb[q], k));
      return t;
    };
    std::vector<std::vector<Vector6c>> tot;
    if (has_ex) tot = read_x(b + "excitation");
    if (has_fk) sd.froude_krylov = read_x(b + "excitation/froude-krylov");
    if (has_sc) sd.scattered = read_x(b + "excitation/scattering");
    auto diff = [](auto a, const auto& c) {
      for (std::size_t q = 0; q < a.size(); ++q)
        for (std::size_t k = 0; k < a[q].size(); ++k) a[q][k] -= c[q][k];
      return a;
    };
    if (!has_sc) {
      if (!has_ex)
        h.fail(b + "excitation/scattering", "missing (and no total excitation to split)");
      sd.scattered = diff(tot, sd.froude_krylov);
    }
    if (!has_fk) {
      if (!has_ex)
        h.fail(b + "excitation/froude-krylov", "missing (and no total excitation to split)");
      sd.froude_krylov = diff(tot, sd.scattered);
    }
  }
  std::vector<hsize_t> dc;
  const std::vector<double> C = h.read(b + "linear_restoring_stiffness", dc, false);
  if (!C.empty()) {
    if (C.size() != 36) h.fail(b + "linear_restoring_stiffness", "expected 6x6");
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) db.hydrostatic_stiffness(i, j) = rho * g * C[j * 6 + i];
    db.has_hydrostatic_stiffness = true;
  }
  db.speeds.push_back(sd);
  hydro::validate(db, h.file);
  return db;
}

}  // namespace seaway::config
