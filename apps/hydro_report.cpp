// The report of `seaway hydro` (apps/hydro_report.h).
#include "apps/hydro_report.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "apps/cli.h"
#include "apps/gnuplot.h"
#include "buoyancy/mesh_io.h"
#include "config/hydrodb/wamit.h"
#include "core/atomic_file.h"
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
// with extra_block, another database's columns 2..7 as points titled extra_title
void six_panel(GnuplotScript& g, const std::string& title, const std::string& xlabel,
               const std::function<std::string(int)>& ylabel, const std::string& block,
               const std::vector<std::string>& titles, bool fit,
               const std::string& extra_block = {}, const std::string& extra_title = {}) {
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
    if (!extra_block.empty())
      s << ", " << extra_block << " using 1:" << 2 + i
        << " with points pt 7 ps 0.8 lc rgb '#202020' title '" << extra_title << "'";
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

// the diagonal A, B, viscous B and head-seas |X| per speed and frequency
std::string coefficients_csv(const HydroStudy& st) {
  const hydro::Database& db = st.db;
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
  for (std::size_t s = 0; s < db.speeds.size(); ++s) {
    const hydro::SpeedData& sd = db.speeds[s];
    for (std::size_t k = 0; k < std::max(db.omegas_rad_s.size(), db.excitation_omegas_rad_s.size());
         ++k) {
      const bool have_r = k < db.omegas_rad_s.size();
      csv << sd.speed_m_s << "," << (have_r ? db.omegas_rad_s[k] : NAN);
      for (int i = 0; i < 6; ++i) csv << "," << (have_r ? sd.added_mass[k](i, i) : NAN);
      for (int i = 0; i < 6; ++i) csv << "," << (have_r ? sd.damping[k](i, i) : NAN);
      for (int i = 0; i < 6; ++i)
        csv << "," << (have_r && !sd.viscous_damping.empty() ? sd.viscous_damping[k](i, i) : 0.0);
      // |X| of the excitation table (zero where the database has none in head seas)
      const bool have_x = k < st.excitation.size();
      for (int i = 0; i < 6; ++i) csv << "," << (have_x ? st.excitation[k][1 + 6 * s + i] : 0.0);
      csv << "\n";
    }
  }
  return csv.str();
}

std::string kernel_csv(const HydroStudy& st) {
  std::ostringstream kcsv;
  kcsv << "# radiation kernel K(t) = (2/pi) int (B - Binf) cos wt dw and its state-space fit, "
       << fn_label(st.first_speed_m_s, st.length_m, st.db.gravity_m_s2) << "\nt_s";
  for (int i = 0; i < 6; ++i) kcsv << ",K" << i + 1 << i + 1;
  for (int i = 0; i < 6; ++i) kcsv << ",K" << i + 1 << i + 1 << "_fit";
  kcsv << "\n";
  for (const auto& row : st.kernel_rows) {
    kcsv << row[0];
    for (std::size_t c = 1; c < row.size(); ++c) kcsv << "," << row[c];
    kcsv << "\n";
  }
  return kcsv.str();
}

// the five figures: A, B, |X| (empty without excitation), K(t) and the mean drift (empty
// without drift)
std::vector<GnuplotScript> hydro_plots(const HydroStudy& st, const std::string& hull_name) {
  const hydro::Database& db = st.db;
  const double L = st.length_m, g = db.gravity_m_s2, U0 = st.first_speed_m_s;
  std::vector<std::string> speed_titles, fit_titles;
  for (const auto& sd : db.speeds) speed_titles.push_back(fn_label(sd.speed_m_s, L, g));
  fit_titles = speed_titles;
  fit_titles.push_back("state-space fit, " + fn_label(U0, L, g));
  std::vector<GnuplotScript> plots(4);
  const std::string title = hull_name + ": " + db.label;
  std::string cmp_title;
  if (st.compare) {
    cmp_title = st.compare->name + ": " + st.compare->label;
    for (char& ch : cmp_title)
      if (ch == '\'') ch = ' ';
    plots[0].data("CA", st.compare->added_mass);
    plots[1].data("CB", st.compare->damping);
    if (!st.compare->excitation.empty()) plots[2].data("CX", st.compare->excitation);
  }
  const bool cmp = st.compare.has_value();
  plots[0].data("A", st.added_mass);
  six_panel(
      plots[0], title + " - added mass A(w_e)", "encounter frequency w_e [rad/s]",
      [](int i) {
        return "A" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_A(i) + "]";
      },
      "$A", fit_titles, true, cmp ? "$CA" : "", cmp_title);
  plots[1].data("B", st.damping);
  six_panel(
      plots[1], title + " - radiation damping B(w_e)", "encounter frequency w_e [rad/s]",
      [](int i) {
        return "B" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_B(i) + "]";
      },
      "$B", fit_titles, true, cmp ? "$CB" : "", cmp_title);
  if (!st.excitation.empty()) {
    plots[2].data("X", st.excitation);
    six_panel(
        plots[2], title + " - excitation |X(w)|, head seas (FK + scattered)",
        "wave frequency w [rad/s]",
        [](int i) { return "|X" + std::to_string(i + 1) + "| [" + unit_X(i) + "]"; }, "$X",
        speed_titles, false, cmp && !st.compare->excitation.empty() ? "$CX" : "", cmp_title);
  }
  // mean drift vs ω (the database's first speed), at the heading nearest head seas: far field
  // (momentum) and near field (pressure), body free and fixed; empty without drift
  plots.emplace_back();
  if (const auto& sd = db.speeds.front(); !sd.drift_far_field.empty()) {
    std::size_t hh = 0;
    for (std::size_t h = 0; h < db.headings_rad.size(); ++h)
      if (std::abs(db.headings_rad[h] - M_PI) < std::abs(db.headings_rad[hh] - M_PI)) hh = h;
    std::vector<std::vector<double>> rows;
    // the free body's near field in all six (with Pinkster's term V, docs/physics.md)
    const std::vector<std::vector<std::vector<Vector6d>>> tabs = {
        sd.drift_far_field, sd.drift_far_field_fixed, sd.drift_near_field_fixed,
        sd.drift_near_field};
    for (std::size_t k = 0; k < db.excitation_omegas_rad_s.size(); ++k) {
      std::vector<double> row{db.excitation_omegas_rad_s[k]};
      for (std::size_t j = 0; j < tabs.size(); ++j)
        for (int i = 0; i < 6; ++i) row.push_back(tabs[j].empty() ? 0.0 : tabs[j][hh][k][i]);
      rows.push_back(row);
    }
    char b[96];
    std::snprintf(b, sizeof b, " - mean drift per unit amplitude^2, heading %.0f deg",
                  ocean::rad_to_deg(db.headings_rad[hh]));
    plots[4].data("D", rows);
    six_panel(
        plots[4], title + b, "wave frequency w [rad/s]",
        [](int i) { return "F" + std::to_string(i + 1) + (i < 3 ? " [N/m^2]" : " [N m/m^2]"); },
        "$D", {"far field, free", "far field, fixed", "near field, fixed", "near field, free"},
        false);
  }
  plots[3].data("K", st.kernel_rows);
  six_panel(
      plots[3], title + " - retardation kernel K(t), " + fn_label(U0, L, g), "t [s]",
      [](int i) {
        return "K" + std::to_string(i + 1) + std::to_string(i + 1) + " [" + unit_K(i) + "]";
      },
      "$K", {"kernel", "state-space fit"}, true);
  return plots;
}

void print_json(const HydroStudy& st, const std::string& hull_name,
                const std::vector<std::string>& files) {
  const hydro::Database& db = st.db;
  const hydro::StateSpaceRadiation& ss = st.fit;
  nlohmann::json j;
  j["hull"] = hull_name;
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
  j["kernel"] = {{"dt_s", st.kernel.dt_s}, {"duration_s", st.kernel.duration_s()}};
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
  if (st.compare) {
    const auto num = [](double x) {
      return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
    };
    nlohmann::json c = {{"hull", st.compare->name},
                        {"label", st.compare->label},
                        {"common_frequencies", st.compare->common_points}};
    for (int i = 0; i < 6; ++i) {
      c["added_mass_rel"].push_back(num(st.compare->a_diff[i]));
      c["damping_rel"].push_back(num(st.compare->b_diff[i]));
      c["excitation_rel"].push_back(num(st.compare->x_diff[i]));
    }
    j["compare"] = c;
  }
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

int write_hydro_report(const HydroStudy& st, const std::string& hull_name,
                       const std::filesystem::path& out, bool with_plots, bool json) {
  const hydro::Database& db = st.db;
  const double L = st.length_m, g = db.gravity_m_s2;
  const std::size_t ns = db.speeds.size();
  // the texts and figures before writing anything
  const std::string csv = coefficients_csv(st), kcsv = kernel_csv(st);
  std::vector<GnuplotScript> plots = hydro_plots(st, hull_name);
  // write
  std::filesystem::create_directories(out);
  std::vector<std::string> files;
  for (std::size_t s = 0; s < ns; ++s) {
    // WAMIT files hold one speed: the first under the hull's name, the others with _fn<Fn>
    hydro::Database one = db;
    one.speeds = {db.speeds[s]};
    std::string stem = hull_name;
    if (s > 0) {
      char b[32];
      std::snprintf(b, sizeof b, "_fn%.3f", db.speeds[s].speed_m_s / std::sqrt(g * L));
      stem += b;
    }
    for (const auto& f : config::write_wamit(one, out / stem, 1.0)) files.push_back(f.string());
  }
  {
    char title[256];
    std::snprintf(title, sizeof title,
                  "%s: wetted panels at rest (seaway hydro); origin on the free surface below G, "
                  "x forward, y port, z up [m]",
                  hull_name.c_str());
    write_file_atomic(out / (hull_name + ".gdf"), buoyancy::gdf_text(st.wetted, title, 1.0, g));
    files.push_back((out / (hull_name + ".gdf")).string());
  }
  write_file_atomic(out / (hull_name + "_coefficients.csv"), csv);
  files.push_back((out / (hull_name + "_coefficients.csv")).string());
  write_file_atomic(out / (hull_name + "_kernel.csv"), kcsv);
  files.push_back((out / (hull_name + "_kernel.csv")).string());
  if (with_plots) {
    const char* names[5] = {"_added_mass.png", "_damping.png", "_excitation.png", "_kernel.png",
                            "_drift.png"};
    for (int p = 0; p < 5; ++p) {
      if (p == 2 && st.excitation.empty()) continue;
      if (p == 4 && db.speeds.front().drift_far_field.empty()) continue;
      plots[p].render_png(out / (hull_name + names[p]), 1500, 900);
      files.push_back((out / (hull_name + names[p])).string());
    }
  }
  {
    // a reused --out: the per-speed files and plots of an earlier run of this hull that this
    // run did not write (fewer speeds, --no-plots) are removed (issue 28, item 15)
    std::vector<std::filesystem::path> written(files.begin(), files.end());
    const std::string stem = hull_name + "_fn";
    remove_stale_outputs(
        out,
        [&](const std::string& n) {
          if (n.rfind(hull_name + "_", 0) != 0) return false;
          for (const char* sfx :
               {"_added_mass.png", "_damping.png", "_excitation.png", "_kernel.png", "_drift.png"})
            if (n == hull_name + sfx) return true;
          if (n.rfind(stem, 0) != 0) return false;
          const std::string ext = std::filesystem::path(n).extension().string();
          return ext == ".1" || ext == ".3" || ext == ".3fk" || ext == ".3sc" || ext == ".hst" ||
                 ext == ".8" || ext == ".9";
        },
        written, "hydro");
  }
  if (json) {
    print_json(st, hull_name, files);
    return 0;
  }
  // both frequency axes, each named: radiation against the encounter frequency ω_e, excitation
  // against the wave frequency ω (hydro/database.h)
  std::printf(
      "%s: %s (%s), %zu speeds, %zu headings; radiation: %zu encounter frequencies "
      "%.3f-%.3f rad/s",
      hull_name.c_str(), db.label.c_str(), hydro::method_name(db.method), ns,
      db.headings_rad.size(), db.omegas_rad_s.size(), db.omegas_rad_s.front(),
      db.omegas_rad_s.back());
  if (db.excitation_omegas_rad_s.empty())
    std::printf("; no excitation\n");
  else
    std::printf("; excitation: %zu wave frequencies %.3f-%.3f rad/s\n",
                db.excitation_omegas_rad_s.size(), db.excitation_omegas_rad_s.front(),
                db.excitation_omegas_rad_s.back());
  // db.warnings went to stderr when the database was loaded (config/hydrodb/loader.h)
  std::printf("radiation kernel (%s): dt %.4f s, %.1f s; state-space order %d in total\n",
              fn_label(st.first_speed_m_s, L, g).c_str(), st.kernel.dt_s, st.kernel.duration_s(),
              st.fit.total_order());
  std::printf("%s", hydro::fit_report(st.fit).c_str());
  if (st.compare) {
    const HydroComparison& c = *st.compare;
    std::printf(
        "compared with %s (%s) at this database's %d frequencies in its range: the largest "
        "difference, relative to its largest |value|, first speed:\n",
        c.name.c_str(), c.label.c_str(), c.common_points);
    std::printf("%-6s %10s %10s %10s\n", "mode", "A_ii", "B_ii", "|X_i| head");
    for (int i = 0; i < 6; ++i) {
      std::printf("%-6s", kModes[i]);
      for (double v : {c.a_diff[i], c.b_diff[i], c.x_diff[i]})
        if (std::isfinite(v))
          std::printf(" %9.2f%%", 100 * v);
        else
          std::printf(" %10s", "-");
      std::printf("\n");
    }
  }
  for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  return 0;
}

}  // namespace seaway::apps
