// seaway hydro: a hull's hydrodynamic database — WAMIT files, a CSV and plots of A(ω), B(ω),
// |X(ω)| and the radiation kernel K(t) with its state-space fit, and the fit quality. Also
// --make-hulme DIR: writes the Hulme (1982) hemisphere database (assets/hydro/) from the
// published tables (config/hydrodb/hulme.h documents how).
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/gnuplot.h"
#include "apps/sweep.h"
#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/hulme.h"
#include "config/hydrodb/loader.h"
#include "config/hydrodb/wamit.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "hydro/radiation_kernel.h"
#include "hydro/state_space.h"
#include "ocean/constants.h"

namespace seaway::apps {

namespace {

const char* kModes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// units of a diagonal coefficient of mode i
std::string unit_A(int i) { return i < 3 ? "kg" : "kg m^2"; }
std::string unit_B(int i) { return i < 3 ? "N s/m" : "N m s/rad"; }
std::string unit_X(int i) { return i < 3 ? "N/m" : "N m/m"; }
std::string unit_K(int i) { return i < 3 ? "N/m" : "N m/rad"; }

// one panel per mode; `series` data columns per mode (column 2 + i + 6 s for series s), titled
// by `titles`; with fit, the state-space fit in the last series' columns, dashed
void six_panel(GnuplotScript& g, const std::string& title, const std::string& xlabel,
               const std::function<std::string(int)>& ylabel, const std::string& block,
               const std::vector<std::string>& titles, bool fit) {
  std::ostringstream s;
  s << "set multiplot layout 2,3 title '" << title << "'\nset grid\nset key top right\n";
  const int n = int(titles.size());
  for (int i = 0; i < 6; ++i) {
    s << "set title '" << kModes[i] << "'\nset xlabel '" << xlabel << "'\nset ylabel '" << ylabel(i)
      << "'\n";
    s << "plot ";
    for (int k = 0; k < n; ++k) {
      const bool is_fit = fit && k == n - 1;
      s << (k ? ", " : "") << block << " using 1:" << 2 + i + 6 * k << " with lines "
        << (is_fit ? "dt 2 " : "") << "lw 2 title '" << titles[k] << "'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  g.cmd(s.str());
}

std::string fn_label(double U, double L, double g) {
  char b[64];
  std::snprintf(b, sizeof b, "Fn %.3g (U %.3g m/s)", U / std::sqrt(g * L), U);
  return b;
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
  ArgParser a("hydro",
              "--hull NAME|FILE --out DIR [--fn LIST] [--heading LIST] [--omega a:b:n] "
              "[--stations N] [--json] | --make-hulme DIR [--radius M]",
              "Writes a hull's hydrodynamic database (about G, body axes, ULEN 1) as WAMIT\n"
              ".1/.3/.3fk/.3sc/.hst files (one set per forward speed), a CSV of the diagonal\n"
              "A(w), B(w), |X(w)| (head seas) per speed and K(t), and PNG plots of them with the\n"
              "state-space fit of K(t) at the first speed; prints the fit quality (R2 per\n"
              "coupling, max error of the fitted A, B). --fn, --heading, --omega, --stations run\n"
              "strip theory with those settings over the hull's own (docs/hulls.md).\n"
              "--make-hulme DIR writes the Hulme (1982) hemisphere database (WAMIT files, ULEN 1,\n"
              "about the waterplane centre) from assets/reference (docs/physics.md).");
  a.option("hull", "NAME|FILE", "bundled hull name or a hull JSON file with 'hydrodynamics'")
      .option("out", "DIR", "output directory")
      .option("fn", "LIST", "strip theory: Froude numbers (list a,b or range a:b:n)")
      .option("heading", "LIST", "strip theory: headings beta [deg] in [0, 180] (180 head seas)")
      .option("omega", "a:b:n", "strip theory: wave frequencies [rad/s] (range or list)")
      .option("stations", "N", "strip theory: stations along the hull")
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
  buoyancy::Hull hull = config::load_hull(a.str("hull"));
  // strip-theory flags: over the hull's own strip_theory settings (or the defaults)
  const bool strip_flags =
      a.given("fn") || a.given("heading") || a.given("omega") || a.given("stations");
  if (strip_flags) {
    auto& hs = hull.hydrodynamics;
    using K = buoyancy::HydrodynamicsSpec::Kind;
    if (hs.kind != K::kStripTheory && hs.kind != K::kNone)
      throw UsageError("hydro: --fn/--heading/--omega/--stations: " + hull.source +
                       " names an imported database; these flags set strip theory");
    hs.kind = K::kStripTheory;
    buoyancy::StripTheorySettings& st = hs.strip_theory;
    auto ascending = [](std::vector<double> v, const char* flag) {
      for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1]))
          throw UsageError(std::string("hydro: ") + flag + ": values must be strictly ascending");
      return v;
    };
    if (a.given("fn")) {
      st.froude_numbers = ascending(parse_sweep(a.str("fn"), "--fn"), "--fn");
      st.speeds_m_s.clear();
      for (double v : st.froude_numbers)
        if (!(v >= 0 && v < 1)) throw UsageError("hydro: --fn: each must be in [0, 1)");
    }
    if (a.given("heading")) {
      st.headings_deg = ascending(parse_sweep(a.str("heading"), "--heading"), "--heading");
      for (double v : st.headings_deg)
        if (!(v >= 0 && v <= 180)) throw UsageError("hydro: --heading: each must be in [0, 180]");
    }
    if (a.given("omega")) {
      const auto w = ascending(parse_sweep(a.str("omega"), "--omega"), "--omega");
      if (w.size() < 4) throw UsageError("hydro: --omega: give at least 4 frequencies (a:b:n)");
      if (!(w.front() > 0)) throw UsageError("hydro: --omega: must be > 0");
      st.omega_range_rad_s = std::pair{w.front(), w.back()};
      st.frequencies = int(w.size());
    }
    if (a.given("stations")) {
      const int n = a.integer("stations");
      if (n < 4 || n > 400) throw UsageError("hydro: --stations: must be 4 to 400");
      st.stations = n;
    }
    hs.strip_theory_json.clear();
  }
  const std::optional<hydro::Database> odb = config::load_hydrodynamics(hull);
  if (!odb)
    throw Error(hull.source +
                ": hydrodynamics: the hull has no database (constant estimates only); name one "
                "with \"hydrodynamics\": {\"wamit\": ...} or {\"strip_theory\": {}}, or give --fn");
  const hydro::Database& db = *odb;
  const double L = hull.extent_m().x(), g = db.gravity_m_s2;
  // compute everything before writing anything
  const double U0 = db.speeds.front().speed_m_s;
  const hydro::RadiationKernel rk = hydro::radiation_kernel(db, U0);
  const hydro::StateSpaceRadiation ss = hydro::fit_state_space(rk, {}, &db, U0);
  const std::size_t ns = db.speeds.size();
  std::vector<std::vector<double>> coef, damp, exc;
  std::ostringstream csv;
  csv << "# " << db.label << " (" << hydro::method_name(db.method)
      << "); about G, body axes; A [kg, kg m^2], B [N s/m, N m s/rad] against the encounter "
         "frequency; |X| head seas [N/m, N m/m] against the wave frequency (same column)\n"
      << "speed_m_s,omega_rad_s";
  for (int i = 0; i < 6; ++i) csv << ",A" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) csv << ",B" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) csv << ",Bvisc" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) csv << ",absX" << i + 1;
  csv << "\n";
  const bool has_x =
      !db.speeds.front().scattered.empty() && !db.speeds.front().froude_krylov.empty();
  const bool head = !db.headings_rad.empty() && db.headings_rad.back() >= M_PI - 1e-9;
  for (std::size_t k = 0; k < db.omegas_rad_s.size(); ++k) {
    const double w = db.omegas_rad_s[k];
    const Matrix6d Af = ss.added_mass(w), Bf = ss.damping(w);
    std::vector<double> rowA{w}, rowB{w};
    for (std::size_t s = 0; s < ns; ++s)
      for (int i = 0; i < 6; ++i) rowA.push_back(db.speeds[s].added_mass[k](i, i));
    for (int i = 0; i < 6; ++i) rowA.push_back(Af(i, i));
    for (std::size_t s = 0; s < ns; ++s)
      for (int i = 0; i < 6; ++i) rowB.push_back(db.speeds[s].damping[k](i, i));
    for (int i = 0; i < 6; ++i) rowB.push_back(Bf(i, i));
    coef.push_back(rowA);
    damp.push_back(rowB);
  }
  for (std::size_t s = 0; s < ns; ++s) {
    const hydro::SpeedData& sd = db.speeds[s];
    for (std::size_t k = 0; k < std::max(db.omegas_rad_s.size(), db.excitation_omegas_rad_s.size());
         ++k) {
      const bool have_r = k < db.omegas_rad_s.size();
      csv << sd.speed_m_s << "," << (have_r ? db.omegas_rad_s[k] : NAN);
      for (int i = 0; i < 6; ++i) csv << "," << (have_r ? sd.added_mass[k](i, i) : NAN);
      for (int i = 0; i < 6; ++i) csv << "," << (have_r ? sd.damping[k](i, i) : NAN);
      for (int i = 0; i < 6; ++i)
        csv << "," << (have_r && !sd.viscous_damping.empty() ? sd.viscous_damping[k](i, i) : 0.0);
      Vector6c X = Vector6c::Zero();
      if (has_x && head && k < db.excitation_omegas_rad_s.size())
        X = hydro::excitation_at(db, hydro::Excitation::kTotal, db.excitation_omegas_rad_s[k], M_PI,
                                 sd.speed_m_s);
      for (int i = 0; i < 6; ++i) csv << "," << std::abs(X[i]);
      csv << "\n";
    }
  }
  if (has_x && head)
    for (double w : db.excitation_omegas_rad_s) {
      std::vector<double> rowX{w};
      for (std::size_t s = 0; s < ns; ++s) {
        const auto X =
            hydro::excitation_at(db, hydro::Excitation::kTotal, w, M_PI, db.speeds[s].speed_m_s);
        for (int i = 0; i < 6; ++i) rowX.push_back(std::abs(X[i]));
      }
      exc.push_back(rowX);
    }
  std::vector<std::vector<double>> kt;
  std::ostringstream kcsv;
  kcsv << "# radiation kernel K(t) = (2/pi) int (B - Binf) cos wt dw and its state-space fit, "
       << fn_label(U0, L, g) << "\nt_s";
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
  std::vector<std::string> speed_titles, fit_titles;
  for (const auto& sd : db.speeds) speed_titles.push_back(fn_label(sd.speed_m_s, L, g));
  fit_titles = speed_titles;
  fit_titles.push_back("state-space fit, " + fn_label(U0, L, g));
  std::vector<GnuplotScript> plots(4);
  const std::string title = hull.name + ": " + db.label;
  plots[0].data("A", coef);
  six_panel(
      plots[0], title + " - added mass A(w_e)", "encounter frequency w_e [rad/s]",
      [](int i) {
        return "A" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_A(i) + "]";
      },
      "$A", fit_titles, true);
  plots[1].data("B", damp);
  six_panel(
      plots[1], title + " - radiation damping B(w_e)", "encounter frequency w_e [rad/s]",
      [](int i) {
        return "B" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_B(i) + "]";
      },
      "$B", fit_titles, true);
  if (!exc.empty()) {
    plots[2].data("X", exc);
    six_panel(
        plots[2], title + " - excitation |X(w)|, head seas (FK + scattered)",
        "wave frequency w [rad/s]",
        [](int i) { return "|X" + std::to_string(i + 1) + "| [" + unit_X(i) + "]"; }, "$X",
        speed_titles, false);
  }
  plots[3].data("K", kt);
  six_panel(
      plots[3], title + " - retardation kernel K(t), " + fn_label(U0, L, g), "t [s]",
      [](int i) {
        return "K" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_K(i) + "]";
      },
      "$K", {"kernel", "state-space fit"}, true);
  // write
  const std::filesystem::path out = a.str("out");
  std::filesystem::create_directories(out);
  std::vector<std::string> files;
  for (std::size_t s = 0; s < ns; ++s) {
    // WAMIT files hold one speed: the first under the hull's name, the others with _fn<Fn>
    hydro::Database one = db;
    one.speeds = {db.speeds[s]};
    std::string stem = hull.name;
    if (s > 0) {
      char b[32];
      std::snprintf(b, sizeof b, "_fn%.3f", db.speeds[s].speed_m_s / std::sqrt(g * L));
      stem += b;
    }
    for (const auto& f : config::write_wamit(one, out / stem, 1.0)) files.push_back(f.string());
  }
  write_file_atomic(out / (hull.name + "_coefficients.csv"), csv.str());
  files.push_back((out / (hull.name + "_coefficients.csv")).string());
  write_file_atomic(out / (hull.name + "_kernel.csv"), kcsv.str());
  files.push_back((out / (hull.name + "_kernel.csv")).string());
  if (!a.flag_set("no-plots")) {
    const char* names[4] = {"_added_mass.png", "_damping.png", "_excitation.png", "_kernel.png"};
    for (int p = 0; p < 4; ++p) {
      if (p == 2 && exc.empty()) continue;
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
    j["excitation_omega_range_rad_s"] = nlohmann::json::array();
    if (!db.excitation_omegas_rad_s.empty())
      j["excitation_omega_range_rad_s"] = {db.excitation_omegas_rad_s.front(),
                                           db.excitation_omegas_rad_s.back()};
    for (const auto& sd : db.speeds) j["speeds_m_s"].push_back(sd.speed_m_s);
    j["headings_deg"] = nlohmann::json::array();
    for (double b : db.headings_rad) j["headings_deg"].push_back(ocean::rad_to_deg(b));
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
  std::printf("%s: %s (%s), %zu speeds, %zu headings, %zu frequencies %.3f-%.3f rad/s\n",
              hull.name.c_str(), db.label.c_str(), hydro::method_name(db.method), ns,
              db.headings_rad.size(), db.omegas_rad_s.size(), db.omegas_rad_s.front(),
              db.omegas_rad_s.back());
  for (const auto& w : db.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("radiation kernel (%s): dt %.4f s, %.1f s; state-space order %d in total\n",
              fn_label(U0, L, g).c_str(), rk.dt_s, rk.duration_s(), ss.total_order());
  std::printf("%s", hydro::fit_report(ss).c_str());
  for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  return 0;
}

}  // namespace seaway::apps
