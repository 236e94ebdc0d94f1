// seaway hydro: a hull's hydrodynamic database — WAMIT files, a CSV and plots of A(ω), B(ω),
// |X(ω)| and the radiation kernel K(t) with its state-space fit, and the fit quality. Also
// --make-hulme DIR: writes the Hulme (1982) hemisphere database (assets/hydro/) from the
// published tables (config/hydro/hulme.h documents how).
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/gnuplot.h"
#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydro/hulme.h"
#include "config/hydro/loader.h"
#include "config/hydro/wamit.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "hydro/radiation_kernel.h"
#include "hydro/state_space.h"

namespace seaway::apps {

namespace {

const char* kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// units of a diagonal coefficient of mode i
std::string unit_A(int i) { return i < 3 ? "kg" : "kg m^2"; }
std::string unit_B(int i) { return i < 3 ? "N s/m" : "N m s/rad"; }
std::string unit_X(int i) { return i < 3 ? "N/m" : "N m/m"; }
std::string unit_K(int i) { return i < 3 ? "N/m" : "N m/rad"; }

void six_panel(GnuplotScript& g, const std::string& title, const std::string& xlabel,
               const std::function<std::string(int)>& ylabel, const std::string& block, bool fit) {
  std::ostringstream s;
  s << "set multiplot layout 2,3 title '" << title << "'\nset grid\nset key top right\n";
  for (int i = 0; i < 6; ++i) {
    s << "set title '" << kModes[i] << "'\nset xlabel '" << xlabel << "'\nset ylabel '" << ylabel(i)
      << "'\n";
    s << "plot " << block << " using 1:" << 2 + i << " with lines lw 2 title 'database'";
    if (fit)
      s << ", " << block << " using 1:" << 8 + i << " with lines dt 2 lw 2 title 'state-space fit'";
    s << "\n";
  }
  s << "unset multiplot\n";
  g.cmd(s.str());
}

int make_hulme(const std::string& out_dir, double radius) {
  const std::filesystem::path ref = buoyancy::asset_dir() / "reference";
  config::HulmeOptions o;
  o.radius_m = radius;
  const hydro::Database db =
      config::hulme_hemisphere(ref / "hulme1982_hemisphere_heave_coefficients.csv",
                               ref / "hulme1982_hemisphere_surge_coefficients.csv", o);
  std::filesystem::create_directories(out_dir);
  const auto files = config::write_wamit(db, std::filesystem::path(out_dir) / "hemisphere", 1.0);
  for (const auto& f : files) std::printf("wrote %s\n", f.string().c_str());
  return 0;
}

}  // namespace

int cmd_hydro(const std::vector<std::string>& args) {
  ArgParser a("hydro", "--hull NAME|FILE --out DIR [--json] | --make-hulme DIR [--radius M]",
              "Writes a hull's hydrodynamic database (about G, body axes, ULEN 1) as WAMIT\n"
              ".1/.3/.3fk/.3sc/.hst files, a CSV of the diagonal A(w), B(w), |X(w)| (head\n"
              "seas) and K(t), and PNG plots of them with the state-space fit of K(t);\n"
              "prints the fit quality (R2 per coupling, max error of the fitted A, B).\n"
              "--make-hulme DIR writes the Hulme (1982) hemisphere database (WAMIT files, ULEN 1,\n"
              "about the waterplane centre) from assets/reference (docs/physics.md).");
  a.option("hull", "NAME|FILE", "bundled hull name or a hull JSON file with 'hydrodynamics'")
      .option("out", "DIR", "output directory")
      .option("make-hulme", "DIR", "write the Hulme hemisphere WAMIT files into DIR")
      .option("radius", "M", "hemisphere radius for --make-hulme [m]", "5")
      .flag("no-plots", "skip the PNGs")
      .flag("json", "print one JSON document on stdout");
  if (!a.parse(args)) return 0;
  if (!a.positionals().empty()) throw UsageError("hydro: unexpected argument");
  if (a.given("make-hulme")) {
    const double r = a.number("radius");
    if (!(r > 0)) throw UsageError("hydro: --radius: must be > 0");
    return make_hulme(a.str("make-hulme"), r);
  }
  if (!a.given("hull")) throw UsageError("hydro: --hull is required (e.g. --hull hemisphere)");
  if (!a.given("out")) throw UsageError("hydro: --out DIR is required");
  const buoyancy::Hull hull = config::load_hull(a.str("hull"));
  const std::optional<hydro::Database> odb = config::load_hydrodynamics(hull);
  if (!odb)
    throw Error(hull.source +
                ": hydrodynamics: the hull has no database (constant estimates only); name one "
                "with \"hydrodynamics\": {\"wamit\": ...}");
  const hydro::Database& db = *odb;
  // compute everything before writing anything
  const hydro::RadiationKernel rk = hydro::radiation_kernel(db, 0.0);
  const hydro::StateSpaceRadiation ss = hydro::fit_state_space(rk, {}, &db, 0.0);
  const hydro::SpeedData& sd = db.speeds.front();
  std::vector<std::vector<double>> coef, kern, exc;
  std::ostringstream csv;
  csv << "# " << db.label << " (" << hydro::method_name(db.method)
      << "); about G, body axes; A [kg, kg m^2], B [N s/m, N m s/rad], |X| head seas [N/m, N m/m]\n"
      << "omega_rad_s";
  for (int i = 0; i < 6; ++i) csv << ",A" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) csv << ",B" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) csv << ",absX" << i + 1;
  csv << "\n";
  const bool has_x = !sd.scattered.empty() && !sd.froude_krylov.empty();
  for (std::size_t k = 0; k < db.omegas_rad_s.size(); ++k) {
    const double w = db.omegas_rad_s[k];
    const hydro::Matrix6d Af = ss.added_mass(w), Bf = ss.damping(w);
    std::vector<double> rowA{w}, rowB{w};
    for (int i = 0; i < 6; ++i) rowA.push_back(sd.added_mass[k](i, i));
    for (int i = 0; i < 6; ++i) rowA.push_back(Af(i, i));
    for (int i = 0; i < 6; ++i) rowB.push_back(sd.damping[k](i, i));
    for (int i = 0; i < 6; ++i) rowB.push_back(Bf(i, i));
    coef.push_back(rowA);
    kern.push_back(rowB);  // reused below as the damping block
    hydro::Vector6c X = hydro::Vector6c::Zero();
    if (has_x && w >= db.excitation_omegas_rad_s.front() && w <= db.excitation_omegas_rad_s.back())
      X = hydro::excitation_at(db, hydro::Excitation::kTotal, w, M_PI, 0.0);
    std::vector<double> rowX{w};
    for (int i = 0; i < 6; ++i) rowX.push_back(std::abs(X[i]));
    exc.push_back(rowX);
    csv << w;
    for (int i = 0; i < 6; ++i) csv << "," << sd.added_mass[k](i, i);
    for (int i = 0; i < 6; ++i) csv << "," << sd.damping[k](i, i);
    for (int i = 0; i < 6; ++i) csv << "," << std::abs(X[i]);
    csv << "\n";
  }
  std::vector<std::vector<double>> kt;
  std::ostringstream kcsv;
  kcsv << "# radiation kernel K(t) = (2/pi) int (B - Binf) cos wt dw and its state-space fit\n"
       << "t_s";
  for (int i = 0; i < 6; ++i) kcsv << ",K" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) kcsv << ",K" << i + 1 << i + 1 << "_fit";
  kcsv << "\n";
  for (std::size_t k = 0; k < rk.K.size(); ++k) {
    const double t = k * rk.dt_s;
    std::vector<double> row{t};
    for (int i = 0; i < 6; ++i) row.push_back(rk.K[k](i, i));
    for (int i = 0; i < 6; ++i) row.push_back(ss.kernel(i, i, t));
    kt.push_back(row);
    kcsv << t;
    for (std::size_t c = 1; c < row.size(); ++c) kcsv << "," << row[c];
    kcsv << "\n";
  }
  std::vector<GnuplotScript> plots(4);
  const std::string head = hull.name + ": " + db.label;
  plots[0].data("A", coef);
  six_panel(
      plots[0], head + " - added mass A(w)", "w [rad/s]",
      [](int i) {
        return "A" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_A(i) + "]";
      },
      "$A", true);
  plots[1].data("B", kern);
  six_panel(
      plots[1], head + " - radiation damping B(w)", "w [rad/s]",
      [](int i) {
        return "B" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_B(i) + "]";
      },
      "$B", true);
  plots[2].data("X", exc);
  six_panel(
      plots[2], head + " - excitation |X(w)|, head seas (FK + scattered)", "w [rad/s]",
      [](int i) { return "|X" + std::to_string(i + 1) + "| [" + unit_X(i) + "]"; }, "$X", false);
  plots[3].data("K", kt);
  six_panel(
      plots[3], head + " - retardation kernel K(t)", "t [s]",
      [](int i) {
        return "K" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_K(i) + "]";
      },
      "$K", true);
  // write
  const std::filesystem::path out = a.str("out");
  std::filesystem::create_directories(out);
  std::vector<std::string> files;
  for (const auto& f : config::write_wamit(db, out / hull.name, 1.0)) files.push_back(f.string());
  write_file_atomic(out / (hull.name + "_coefficients.csv"), csv.str());
  files.push_back((out / (hull.name + "_coefficients.csv")).string());
  write_file_atomic(out / (hull.name + "_kernel.csv"), kcsv.str());
  files.push_back((out / (hull.name + "_kernel.csv")).string());
  if (!a.flag_set("no-plots")) {
    const char* names[4] = {"_added_mass.png", "_damping.png", "_excitation.png", "_kernel.png"};
    for (int p = 0; p < 4; ++p) {
      plots[p].render_png(out / (hull.name + names[p]), 1500, 900);
      files.push_back((out / (hull.name + names[p])).string());
    }
  }
  if (a.flag_set("json")) {
    nlohmann::json j;
    j["hull"] = hull.name;
    j["method"] = hydro::method_name(db.method);
    j["label"] = db.label;
    j["source"] = db.source;
    j["frequencies"] = db.omegas_rad_s.size();
    j["omega_range_rad_s"] = {db.omegas_rad_s.front(), db.omegas_rad_s.back()};
    j["kernel"] = {{"dt_s", rk.dt_s}, {"duration_s", rk.duration_s()}};
    j["state_space_order"] = ss.total_order();
    for (const auto& c : ss.couplings)
      j["fit"].push_back({{"coupling", "K" + std::to_string(c.i + 1) + std::to_string(c.j + 1)},
                          {"order", c.order()},
                          {"r2", c.r2},
                          {"l2_error", c.l2_error},
                          {"max_added_mass_error", c.max_added_mass_error},
                          {"max_damping_error", c.max_damping_error}});
    j["files"] = files;
    j["warnings"] = db.warnings;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %s (%s), %zu frequencies %.3f-%.3f rad/s\n", hull.name.c_str(), db.label.c_str(),
              hydro::method_name(db.method), db.omegas_rad_s.size(), db.omegas_rad_s.front(),
              db.omegas_rad_s.back());
  for (const auto& w : db.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("radiation kernel: dt %.4f s, %.1f s; state-space order %d in total\n", rk.dt_s,
              rk.duration_s(), ss.total_order());
  std::printf("%s", hydro::fit_report(ss).c_str());
  for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  return 0;
}

}  // namespace seaway::apps
