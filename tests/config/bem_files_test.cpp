// ctest-labels: unit
// Capytaine NetCDF and WEC-Sim BEMIO HDF5 importers, on fixtures written here with libnetcdf
// and libhdf5 from known coefficients: the same SI values come back (Capytaine conjugated,
// BEMIO scaled by ρ, ρω, ρg, MATLAB order); malformed files give one clear line.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <netcdf.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <csignal>
#include <cstdio>
#include <fstream>

#include "config/hydrodb/bemio.h"
#include "config/hydrodb/cache.h"
#include "config/hydrodb/capytaine.h"
#include "config/hydrodb/isolated_read.h"
#include "core/error.h"
#include "tests/support/scratch.h"

namespace seaway::config {
namespace {

constexpr int NW = 4, NB = 3;
const double kW[NW] = {0.5, 1.0, 1.5, 2.0};
const double kB[NB] = {0.0, M_PI / 2, M_PI};
const double rho = 1000.0, g = 9.8;

// known SI coefficients
double A(int i, int j, int k) { return 1000.0 * (i + 1) + 10.0 * (j + 1) + k + (i == j ? 5e3 : 0); }
double B(int i, int j, int k) { return 200.0 * (i + 1) + 3.0 * (j + 1) + 7.0 * k; }
std::complex<double> Xfk(int i, int b, int k) { return {100.0 * (i + 1) + b, 10.0 * k + 1.0}; }
std::complex<double> Xsc(int i, int b, int k) { return {-5.0 * (i + 1) + b, 2.0 * k - 3.0}; }

void nc(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

void write_capytaine(const std::filesystem::path& p, bool nan = false, bool drop_fk_omega = false) {
  int id, dw, db, dr, di, dc;
  nc(nc_create(p.c_str(), NC_NETCDF4 | NC_CLOBBER, &id));
  nc(nc_def_dim(id, "omega", NW, &dw));
  nc(nc_def_dim(id, "wave_direction", NB, &db));
  nc(nc_def_dim(id, "radiating_dof", 6, &dr));
  nc(nc_def_dim(id, "influenced_dof", 6, &di));
  nc(nc_def_dim(id, "complex", 2, &dc));
  int vw, vb, vr, vi, va, vd, vdf, vfk, vrho, vg;
  nc(nc_def_var(id, "omega", NC_DOUBLE, 1, &dw, &vw));
  nc(nc_def_var(id, "wave_direction", NC_DOUBLE, 1, &db, &vb));
  nc(nc_def_var(id, "radiating_dof", NC_STRING, 1, &dr, &vr));
  nc(nc_def_var(id, "influenced_dof", NC_STRING, 1, &di, &vi));
  nc(nc_def_var(id, "rho", NC_DOUBLE, 0, nullptr, &vrho));
  nc(nc_def_var(id, "g", NC_DOUBLE, 0, nullptr, &vg));
  const int d3[3] = {dw, dr, di};
  nc(nc_def_var(id, "added_mass", NC_DOUBLE, 3, d3, &va));
  nc(nc_def_var(id, "radiation_damping", NC_DOUBLE, 3, d3, &vd));
  const int d4[4] = {dc, dw, db, di};  // Capytaine's separate_complex_values layout
  nc(nc_def_var(id, "diffraction_force", NC_DOUBLE, 4, d4, &vdf));
  nc(nc_def_var(id, "Froude_Krylov_force", NC_DOUBLE, 4, d4, &vfk));
  nc(nc_enddef(id));
  nc(nc_put_var_double(id, vw, kW));
  nc(nc_put_var_double(id, vb, kB));
  const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  nc(nc_put_var_string(id, vr, names));
  nc(nc_put_var_string(id, vi, names));
  nc(nc_put_var_double(id, vrho, &rho));
  nc(nc_put_var_double(id, vg, &g));
  std::vector<double> a(NW * 36), b(NW * 36), xf(2 * NW * NB * 6), xs(2 * NW * NB * 6);
  for (int k = 0; k < NW; ++k)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        // [omega][radiating r][influenced c] = coefficient (force c, motion r)
        a[(k * 6 + r) * 6 + c] = A(c, r, k);
        b[(k * 6 + r) * 6 + c] = B(c, r, k);
      }
  if (nan) a[7] = std::nan("");
  for (int part = 0; part < 2; ++part)
    for (int k = 0; k < NW; ++k)
      for (int h = 0; h < NB; ++h)
        for (int i = 0; i < 6; ++i) {
          // e^{−iωt}: the conjugate of the project's value
          const std::complex<double> f = std::conj(Xfk(i, h, k)), s = std::conj(Xsc(i, h, k));
          const std::size_t o = ((part * NW + k) * NB + h) * 6 + i;
          xf[o] = part ? f.imag() : f.real();
          xs[o] = part ? s.imag() : s.real();
        }
  nc(nc_put_var_double(id, va, a.data()));
  nc(nc_put_var_double(id, vd, b.data()));
  nc(nc_put_var_double(id, vdf, xs.data()));
  nc(nc_put_var_double(id, vfk, xf.data()));
  nc(nc_close(id));
  (void)drop_fk_omega;
}

void check_values(const hydro::Database& db) {
  ASSERT_EQ(db.omegas_rad_s.size(), std::size_t(NW));
  ASSERT_EQ(db.headings_rad.size(), std::size_t(NB));
  EXPECT_DOUBLE_EQ(db.density_kg_m3, rho);
  EXPECT_DOUBLE_EQ(db.gravity_m_s2, g);
  const auto& s = db.speeds[0];
  for (int k = 0; k < NW; ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(s.added_mass[k](i, j), A(i, j, k), 1e-9 * A(i, j, k));
        EXPECT_NEAR(s.damping[k](i, j), B(i, j, k), 1e-9 * B(i, j, k));
      }
  for (int h = 0; h < NB; ++h)
    for (int k = 0; k < NW; ++k)
      for (int i = 0; i < 6; ++i) {
        EXPECT_LT(std::abs(s.froude_krylov[h][k][i] - Xfk(i, h, k)), 1e-9 * std::abs(Xfk(i, h, k)));
        EXPECT_LT(std::abs(s.scattered[h][k][i] - Xsc(i, h, k)), 1e-9 * std::abs(Xsc(i, h, k)));
      }
}

TEST(Capytaine, ReadsHandWrittenNetcdf) {
  const auto dir = testing::scratch_dir("capy");
  write_capytaine(dir / "c.nc");
  const hydro::Database db = read_capytaine(dir / "c.nc");
  check_values(db);
  EXPECT_EQ(db.method, hydro::Method::kImported);
}

TEST(Capytaine, RejectsNanAndMissingVariables) {
  const auto dir = testing::scratch_dir("capy_bad");
  write_capytaine(dir / "n.nc", true);
  try {
    read_capytaine(dir / "n.nc");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("n.nc: added_mass: not finite"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "x.nc") << "not netcdf";
  EXPECT_THROW(read_capytaine(dir / "x.nc"), Error);
}

void h5(herr_t s) { ASSERT_GE(s, 0); }

void put(hid_t f, const std::string& path, const std::vector<hsize_t>& dims,
         const std::vector<double>& v) {
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d =
      H5Dcreate2(f, path.c_str(), H5T_NATIVE_DOUBLE, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  h5(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()));
  H5Dclose(d);
  H5Sclose(sp);
  H5Pclose(lcpl);
}

void write_bemio(const std::filesystem::path& p, bool truncate_w = false) {
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  put(f, "/simulation_parameters/rho", {1}, {rho});
  put(f, "/simulation_parameters/g", {1}, {g});
  put(f, "/simulation_parameters/w", {truncate_w ? hsize_t(NW - 1) : hsize_t(NW)},
      std::vector<double>(kW, kW + (truncate_w ? NW - 1 : NW)));
  put(f, "/simulation_parameters/wave_dir", {NB}, {0.0, 90.0, 180.0});
  // MATLAB [6, 6, NW] → HDF5 dims [NW, 6, 6], element (i, j, k) at (k*6 + j)*6 + i
  std::vector<double> a(NW * 36), b(NW * 36);
  for (int k = 0; k < NW; ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a[(k * 6 + j) * 6 + i] = A(i, j, k) / rho;
        b[(k * 6 + j) * 6 + i] = B(i, j, k) / (rho * kW[k]);
      }
  put(f, "/body1/hydro_coeffs/added_mass/all", {NW, 6, 6}, a);
  put(f, "/body1/hydro_coeffs/radiation_damping/all", {NW, 6, 6}, b);
  for (int part = 0; part < 2; ++part) {
    std::vector<double> re(NW * NB * 6), im(NW * NB * 6);
    for (int k = 0; k < NW; ++k)
      for (int h = 0; h < NB; ++h)
        for (int i = 0; i < 6; ++i) {
          const std::complex<double> x = (part ? Xsc(i, h, k) : Xfk(i, h, k)) / (rho * g);
          re[(k * NB + h) * 6 + i] = x.real();
          im[(k * NB + h) * 6 + i] = x.imag();
        }
    const std::string base =
        std::string("/body1/hydro_coeffs/excitation/") + (part ? "scattering" : "froude-krylov");
    put(f, base + "/re", {NW, NB, 6}, re);
    put(f, base + "/im", {NW, NB, 6}, im);
  }
  H5Fclose(f);
}

TEST(Bemio, ReadsHandWrittenHdf5InMatlabOrder) {
  const auto dir = testing::scratch_dir("bemio");
  write_bemio(dir / "b.h5");
  check_values(read_bemio(dir / "b.h5"));
}

TEST(Bemio, RejectsMissingFrequenciesAndBodies) {
  const auto dir = testing::scratch_dir("bemio_bad");
  write_bemio(dir / "t.h5", true);
  try {
    read_bemio(dir / "t.h5");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.h5: /body1/hydro_coeffs/added_mass/all: dimensions"),
              std::string::npos)
        << e.what();
  }
  write_bemio(dir / "b.h5");
  EXPECT_THROW(read_bemio(dir / "b.h5", 2), Error);
}

// --- the loader's way: in a child process (config/hydrodb/isolated_read.h) -------------------

TEST(IsolatedRead, GivesTheSameDatabaseBitForBit) {
  const auto dir = testing::scratch_dir("isolated_ok");
  write_capytaine(dir / "c.nc");
  write_bemio(dir / "b.h5");
  const auto c = read_isolated(dir / "c.nc", "libnetcdf", "Capytaine NetCDF",
                               [&] { return read_capytaine(dir / "c.nc"); });
  EXPECT_EQ(database_to_json(c, ""), database_to_json(read_capytaine(dir / "c.nc"), ""));
  check_values(c);
  const auto b = read_isolated(dir / "b.h5", "libhdf5", "BEMIO HDF5",
                               [&] { return read_bemio(dir / "b.h5"); });
  EXPECT_EQ(database_to_json(b, ""), database_to_json(read_bemio(dir / "b.h5"), ""));
}

TEST(IsolatedRead, KeepsTheImportersMessage) {
  const auto dir = testing::scratch_dir("isolated_bad");
  write_capytaine(dir / "n.nc", true);
  std::string in_process, isolated;
  try {
    read_capytaine(dir / "n.nc");
  } catch (const Error& e) {
    in_process = e.what();
  }
  try {
    read_isolated(dir / "n.nc", "libnetcdf", "Capytaine NetCDF",
                  [&] { return read_capytaine(dir / "n.nc"); });
  } catch (const Error& e) {
    isolated = e.what();
  }
  EXPECT_FALSE(in_process.empty());
  EXPECT_EQ(isolated, in_process);
}

// An 18 KB corrupted NetCDF-4 file found by fuzzing: inside nc_open, libnetcdf/libhdf5 free an
// invalid pointer or read through one, and the process dies ("munmap_chunk(): invalid pointer"
// and SIGABRT, or SIGSEGV; under ASan a SEGV in H5G__link_release_table). Which of those, or a
// plain "not a NetCDF file", depends on what garbage the library reads (the heap's layout), so
// the tests below accept any of them and require one line and a living process.
const std::filesystem::path kCrasher =
    std::filesystem::path(SEAWAY_SOURCE_DIR) / "fuzz/corpus/bem_file/libc_free_abort.nc";

bool crashed_or_refused(const std::string& m) {
  return m.find("libnetcdf crashed reading it (") != std::string::npos ||
         m.find("not a NetCDF file") != std::string::npos;
}

TEST(IsolatedRead, ACorruptedFileIsOneLineWhateverTheLibraryDoes) {
  try {
    read_isolated(kCrasher, "libnetcdf", "Capytaine NetCDF",
                  [&] { return read_capytaine(kCrasher); });
    FAIL() << "the corrupted file was read";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(kCrasher.string() + ": ", 0), 0u) << m;
    EXPECT_TRUE(crashed_or_refused(m)) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  // and the library still works in this process's next child
  const auto dir = testing::scratch_dir("isolated_after");
  write_capytaine(dir / "c.nc");
  check_values(read_isolated(dir / "c.nc", "libnetcdf", "Capytaine NetCDF",
                             [&] { return read_capytaine(dir / "c.nc"); }));
}

TEST(IsolatedRead, ALibraryCrashSaysWhatDiedAndItsLastWords) {
  const auto dir = testing::scratch_dir("isolated_abort");
  write_capytaine(dir / "c.nc");
  try {
    read_isolated(dir / "c.nc", "libnetcdf", "Capytaine NetCDF", []() -> hydro::Database {
      std::fprintf(stderr, "HDF5-DIAG: something\nfree(): invalid pointer\n");
      std::abort();  // what glibc does after that message
    });
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "c.nc").string() +
                  ": libnetcdf crashed reading it (Aborted: free(): invalid pointer); the file "
                  "is corrupted or not a Capytaine NetCDF file");
  }
  try {  // Ctrl-C reaching the reader: interrupted, not "crashed"
    read_isolated(dir / "c.nc", "libnetcdf", "Capytaine NetCDF", []() -> hydro::Database {
      std::raise(SIGINT);
      return {};
    });
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "c.nc").string() + ": reading it was interrupted (Interrupt)");
  }
  try {  // the memory limit
    core::IsolationLimits l;
    l.memory_bytes = std::size_t(64) << 20;
    read_isolated(
        dir / "c.nc", "libhdf5", "BEMIO HDF5", []() -> hydro::Database { throw std::bad_alloc(); },
        l);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "c.nc").string() +
                                         ": reading it needed more than 64 MiB; the file is "
                                         "corrupted or not a BEMIO HDF5 file");
  }
}

TEST(IsolatedRead, TheCliSaysOneLineAndExitsOne) {
  const auto dir = testing::scratch_dir("isolated_cli");
  {
    std::ofstream h(dir / "crash.json");
    h << R"({"name": "crash", "geometry": {"generator": "hemisphere", "radius_m": 5.0,
                                                "deck_above_m": 1.0},
             "float_at_draft_m": 4.0, "kg_m": 3.0, "gyradii_m": [2.5, 2.5, 2.5],
             "hydrodynamics": {"capytaine": ")"
      << kCrasher.string() << R"("}})";
  }
  const std::string cmd = std::string(SEAWAY_BINARY) + " hydro --hull " +
                          (dir / "crash.json").string() + " --out " + (dir / "out").string() +
                          " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  EXPECT_EQ(WEXITSTATUS(st), 1) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(
      out.find("seaway: error: " + (dir / "crash.json").string() + ": " + kCrasher.string() + ": "),
      std::string::npos)
      << out;
  EXPECT_TRUE(crashed_or_refused(out)) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "crash.1"));
}

}  // namespace
}  // namespace seaway::config
