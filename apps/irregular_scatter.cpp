// `seaway irregular --scatter FILE` (apps/irregular_scatter.h).
#include "apps/irregular_scatter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

#include "apps/gnuplot.h"
#include "apps/irregular_report.h"
#include "apps/progress.h"
#include "config/regress_results.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::apps {

namespace fs = std::filesystem;

namespace {

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

// the statistics of a linear response at Hs from those at Hs 1 m: every amplitude scales with
// Hs, the periods and the bandwidth do not
sim::ResponseStatistics scaled(sim::ResponseStatistics s, double hs) {
  s.sigma *= hs;
  s.significant *= hs;
  s.mpm_record *= hs;
  s.mpm_3h *= hs;
  return s;
}

std::string cell_dir(const ScatterCellResult& c) {
  char b[96];
  std::snprintf(b, sizeof b, "cell%03zu_hs%g_tp%g", c.index + 1, c.cell.hs_m, c.cell.tp_s);
  return b;
}

std::string safe(const std::string& name) {
  std::string n = name;
  for (char& ch : n)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) ch = '_';
  return n;
}

}  // namespace

ScatterStudy run_scatter_study(const ScatterRequest& req) {
  ScatterStudy st;
  // the linear model once per distinct peak period, at Hs 1 m, without the physics
  std::map<double, IrregularStudy> by_tp;
  IrregularRequest lin = req.base;
  lin.physics = false;
  lin.print = false;
  lin.base.sea.hs_m = 1.0;
  for (const auto& c : req.cells) {
    if (by_tp.count(c.tp_s)) continue;
    lin.base.sea.tp_s = c.tp_s;
    by_tp.emplace(c.tp_s, run_irregular_study(lin));
  }
  const IrregularStudy& any = by_tp.begin()->second;
  for (std::size_t i = 0; i < req.cells.size(); ++i) {
    ScatterCellResult r;
    r.cell = req.cells[i];
    r.index = i;
    for (const auto& resp : by_tp.at(r.cell.tp_s).responses)
      r.linear.push_back(scaled(resp.linear, r.cell.hs_m));
    st.cells.push_back(r);
  }
  // the long term, per response
  for (std::size_t d = 0; d < any.responses.size(); ++d) {
    const ResponseComparison& a = any.responses[d];
    LongTermResponse lt;
    lt.name = a.name;
    lt.unit = a.unit;
    lt.scale = a.scale;
    std::vector<ShortTermResponse> cells;
    bool all_zero = true;
    for (const auto& c : st.cells) {
      const sim::ResponseStatistics& s = c.linear[d];
      cells.push_back({c.cell.probability, s.sigma * s.sigma, s.tz_s});
      all_zero = all_zero && by_tp.at(c.cell.tp_s).responses[d].zero_by_symmetry;
    }
    lt.zero_by_symmetry = all_zero;
    lt.cycles_per_year = long_term_upcrossing_rate(cells, 0.0) * kSecondsPerYear;
    for (double y : req.return_years)
      lt.largest.push_back(long_term_level(cells, 1.0 / (y * kSecondsPerYear)));
    for (const auto& [name, level] : req.base.exceed) {
      if (name != lt.name) continue;
      const double x = level / lt.scale, nu0 = long_term_upcrossing_rate(cells, 0.0);
      const double nu = long_term_upcrossing_rate(cells, x);
      lt.levels.push_back(x);
      lt.p_cycle.push_back(nu0 > 0 ? nu / nu0 : 0.0);
      lt.per_year.push_back(nu * kSecondsPerYear);
    }
    st.responses.push_back(lt);
  }
  for (const auto& n : any.notes) st.notes.push_back(n);
  // the physics in the most probable cells (ties: the file's order)
  if (!req.base.physics || req.physics_cells <= 0) return st;
  std::vector<std::size_t> order(st.cells.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return st.cells[a].cell.probability > st.cells[b].cell.probability;
  });
  const std::size_t n = std::min(order.size(), std::size_t(req.physics_cells));
  for (std::size_t k = 0; k < n; ++k) {
    ScatterCellResult& c = st.cells[order[k]];
    IrregularRequest r = req.base;
    r.base.sea.hs_m = c.cell.hs_m;
    r.base.sea.tp_s = c.cell.tp_s;
    r.print = false;
    c.dir = cell_dir(c);
    r.out = req.base.out / c.dir;
    if (!req.base.quiet)
      std::fprintf(stderr, "seaway: irregular: cell %zu of %zu with physics: Hs %g m, Tp %g s\n",
                   k + 1, n, c.cell.hs_m, c.cell.tp_s);
    const IrregularStudy s = run_irregular_study(r);
    write_irregular_report(r, s);
    c.physics = s.seeds_done > 0;
    c.seeds_done = s.seeds_done;
    for (const auto& resp : s.responses) {
      c.physics_sigma.push_back(resp.physics_sigma);
      c.difference_rel.push_back(resp.difference_rel);
      c.band_rel.push_back(resp.band_rel);
      c.agree.push_back(resp.zero_by_symmetry || resp.agree);
      c.in_band.push_back(in_band_text(resp));
    }
    if (c.physics) ++st.physics_done;
    if (s.signal != 0) {
      st.signal = s.signal;
      char b[160];
      std::snprintf(
          b, sizeof b,
          "interrupted in the cell Hs %g m, Tp %g s: the physics of %zu more cells not run",
          c.cell.hs_m, c.cell.tp_s, std::size_t(n - k - 1));
      st.notes.push_back(b);
      break;
    }
  }
  return st;
}

nlohmann::json scatter_json(const ScatterRequest& req, const ScatterStudy& st) {
  const IrregularRequest& b = req.base;
  nlohmann::json j = {{"hull", b.hull_name},
                      {"hydrodynamics", b.hydro_label},
                      {"fn", b.fn},
                      {"speed_m_s", b.base.speed_m_s},
                      {"heading_deg", ocean::rad_to_deg(b.base.mu0_rad)},
                      {"gamma", b.base.sea.gamma},
                      {"spreading_s", b.base.sea.spreading_s},
                      {"scatter_file", req.scatter_file},
                      {"return_years", req.return_years},
                      {"physics_cells_asked", req.physics_cells},
                      {"physics_cells_done", st.physics_done},
                      {"incomplete", st.signal != 0},
                      {"exposure", "all of the time in this climate at this heading and speed"},
                      {"notes", st.notes}};
  nlohmann::json lt = nlohmann::json::array();
  for (const auto& r : st.responses) {
    nlohmann::json x = {{"name", r.name},
                        {"unit", r.unit},
                        {"zero_by_symmetry", r.zero_by_symmetry},
                        {"cycles_per_year", num(r.cycles_per_year)}};
    nlohmann::json l = nlohmann::json::array();
    for (std::size_t k = 0; k < r.largest.size(); ++k)
      l.push_back({{"years", req.return_years[k]}, {"value", num(r.largest[k] * r.scale)}});
    x["largest"] = l;
    nlohmann::json e = nlohmann::json::array();
    for (std::size_t k = 0; k < r.levels.size(); ++k)
      e.push_back({{"level", num(r.levels[k] * r.scale)},
                   {"p_cycle", num(r.p_cycle[k])},
                   {"per_year", num(r.per_year[k])}});
    x["exceed"] = e;
    lt.push_back(x);
  }
  j["long_term"] = lt;
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : st.cells) {
    nlohmann::json x = {{"hs_m", c.cell.hs_m},
                        {"tp_s", c.cell.tp_s},
                        {"probability", c.cell.probability},
                        {"physics", c.physics}};
    nlohmann::json rs = nlohmann::json::array();
    for (std::size_t d = 0; d < c.linear.size(); ++d) {
      const double sc = st.responses[d].scale;
      nlohmann::json y = {{"name", st.responses[d].name},
                          {"linear_sigma", num(c.linear[d].sigma * sc)},
                          {"linear_significant", num(c.linear[d].significant * sc)},
                          {"tz_s", num(c.linear[d].tz_s)},
                          {"mpm_3h", num(c.linear[d].mpm_3h * sc)}};
      if (c.physics) {
        y["physics_sigma"] = num(c.physics_sigma[d] * sc);
        y["difference_rel"] = num(c.difference_rel[d]);
        y["band_rel"] = num(c.band_rel[d]);
        y["agree"] = bool(c.agree[d]);
      }
      rs.push_back(y);
    }
    x["responses"] = rs;
    if (!c.dir.empty()) x["report"] = c.dir + "/report.html";
    cells.push_back(x);
  }
  j["cells"] = cells;
  return j;
}

int write_scatter_report(const ScatterRequest& req, const ScatterStudy& st) {
  const IrregularRequest& b = req.base;
  std::error_code ec;
  fs::create_directories(b.out, ec);
  if (ec) throw Error(b.out.string() + ": cannot create the output directory: " + ec.message());
  const nlohmann::json j = scatter_json(req, st);
  write_file_atomic(b.out / "summary.json", j.dump(2) + "\n");
  // scatter.csv: a row per cell and response
  {
    std::ostringstream s;
    s << "hs_m,tp_s,probability,response,unit,linear_sigma,linear_significant,tz_s,mpm_3h,"
         "physics_sigma,difference_rel,band_rel,agree\n";
    for (const auto& c : st.cells)
      for (std::size_t d = 0; d < c.linear.size(); ++d) {
        const double sc = st.responses[d].scale;
        s << c.cell.hs_m << ',' << c.cell.tp_s << ',' << c.cell.probability << ','
          << st.responses[d].name << ',' << st.responses[d].unit << ',' << c.linear[d].sigma * sc
          << ',' << c.linear[d].significant * sc << ',' << c.linear[d].tz_s << ','
          << c.linear[d].mpm_3h * sc << ',';
        if (c.physics)
          s << c.physics_sigma[d] * sc << ',' << c.difference_rel[d] << ',' << c.band_rel[d] << ','
            << (c.agree[d] ? 1 : 0);
        else
          s << ",,,";
        s << '\n';
      }
    write_file_atomic(b.out / "scatter.csv", s.str());
  }
  // long_term.csv: per response, its return-period values and its levels
  {
    std::ostringstream s;
    s << "response,unit,cycles_per_year,kind,x,value\n";
    for (const auto& r : st.responses) {
      for (std::size_t k = 0; k < r.largest.size(); ++k)
        s << r.name << ',' << r.unit << ',' << r.cycles_per_year << ",largest_in_years,"
          << req.return_years[k] << ',' << r.largest[k] * r.scale << '\n';
      for (std::size_t k = 0; k < r.levels.size(); ++k) {
        s << r.name << ',' << r.unit << ',' << r.cycles_per_year << ",p_cycle_above,"
          << r.levels[k] * r.scale << ',' << r.p_cycle[k] << '\n';
        s << r.name << ',' << r.unit << ',' << r.cycles_per_year << ",per_year_above,"
          << r.levels[k] * r.scale << ',' << r.per_year[k] << '\n';
      }
    }
    write_file_atomic(b.out / "long_term.csv", s.str());
  }
  // the long-term exceedance curves: P(a cycle exceeds x) against x, per response
  std::vector<std::string> plots;
  try {
    for (std::size_t d = 0; d < st.responses.size(); ++d) {
      const LongTermResponse& r = st.responses[d];
      if (r.zero_by_symmetry) continue;
      std::vector<ShortTermResponse> cells;
      double smax = 0.0;
      for (const auto& c : st.cells) {
        cells.push_back(
            {c.cell.probability, c.linear[d].sigma * c.linear[d].sigma, c.linear[d].tz_s});
        smax = std::max(smax, c.linear[d].sigma);
      }
      const double nu0 = long_term_upcrossing_rate(cells, 0.0);
      if (!(nu0 > 0)) continue;
      const double xmax = 1.2 * long_term_level(cells, 1.0 / (100.0 * kSecondsPerYear));
      std::vector<std::vector<double>> rows;
      for (int k = 0; k <= 200; ++k) {
        const double x = xmax * k / 200.0, p = long_term_upcrossing_rate(cells, x) / nu0;
        if (p > 1e-14) rows.push_back({x * r.scale, p});
      }
      GnuplotScript g;
      g.data("lt", rows);
      std::ostringstream s;
      s << "set title '" << b.hull_name << ": " << r.name << ", long term over " << st.cells.size()
        << " sea states, heading " << ocean::rad_to_deg(b.base.mu0_rad) << " deg, Fn " << b.fn
        << "'\nset xlabel '" << r.name << " [" << r.unit
        << "]'\nset ylabel 'P(a cycle exceeds)'\nset logscale y\nset format y '%.0e'\n"
           "set grid\nset key bottom left\n";
      for (std::size_t k = 0; k < r.largest.size(); ++k)
        s << "set arrow from " << r.largest[k] * r.scale << ", graph 0 to "
          << r.largest[k] * r.scale << ", graph 1 nohead dt 2 lc rgb '#808080'\n"
          << "set label '" << req.return_years[k] << " y' at " << r.largest[k] * r.scale
          << ", graph 0.95 offset 0.5,0\n";
      s << "plot $lt using 1:2 with lines lw 2 lc rgb '#1060b0' title 'linear, long term'\n";
      g.cmd(s.str());
      const fs::path png = b.out / ("long_term_" + safe(r.name) + ".png");
      g.render_png(png, 900, 560);
      plots.push_back(png.string());
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "seaway: note: irregular: plots skipped: %s\n", e.what());
  }
  // report.html
  {
    const auto esc = [](const std::string& x) { return config::xml_escape(x); };
    std::ostringstream h;
    char t[512];
    h << irregular_html_head(b.hull_name + " over a scatter diagram");
    std::snprintf(t, sizeof t,
                  "%s over %zu sea states (%s), &gamma; %.3g, %s, heading %.4g&deg;, Fn %.3g",
                  esc(b.hull_name).c_str(), st.cells.size(), esc(req.scatter_file).c_str(),
                  b.base.sea.gamma, b.base.sea.spreading_s > 0 ? "cos-2s spread" : "long-crested",
                  ocean::rad_to_deg(b.base.mu0_rad), b.fn);
    h << "<h1>Irregular seas: " << t << "</h1>\n<p>Hydrodynamics: " << esc(b.hydro_label)
      << ".</p>\n<h2>Summary</h2>\n<ul>\n";
    if (st.signal != 0) h << "<li class='bad'>Interrupted: incomplete.</li>\n";
    h << "<li>Long term: the ship is taken to spend all of the time in this climate at this "
         "heading and speed; each cell's response is Gaussian (the linear model), and the "
         "up-crossing rates are summed over the cells with their probabilities "
         "(docs/physics.md &sect;9).</li>\n";
    for (const auto& r : st.responses) {
      if (r.zero_by_symmetry) continue;
      h << "<li>" << esc(r.name) << ": " << std::llround(r.cycles_per_year) << " cycles a year";
      for (std::size_t k = 0; k < r.largest.size(); ++k) {
        std::snprintf(t, sizeof t, "; largest in %g years %.4g %s", req.return_years[k],
                      r.largest[k] * r.scale, esc(r.unit).c_str());
        h << t;
      }
      h << ".</li>\n";
    }
    for (const auto& c : st.cells) {
      if (!c.physics) continue;
      int differ = 0, judged = 0;
      for (std::size_t d = 0; d < c.agree.size(); ++d) {
        if (st.responses[d].zero_by_symmetry) continue;
        ++judged;
        if (!c.agree[d]) ++differ;
      }
      std::snprintf(t, sizeof t,
                    "The physics in the cell Hs %g m, Tp %g s (probability %.3g, %d seeds): %d of "
                    "%d responses %s with the linear model within their 95 %% band",
                    c.cell.hs_m, c.cell.tp_s, c.cell.probability, c.seeds_done, judged - differ,
                    judged, "agree");
      h << "<li>" << t << " (<a href='" << esc(c.dir) << "/report.html'>its report</a>).</li>\n";
    }
    h << "</ul>\n<h2>Long term</h2>\n<table><tr><th>response</th><th>unit</th><th>cycles a "
         "year</th>";
    for (double y : req.return_years) h << "<th>largest in " << y << " y</th>";
    h << "</tr>\n";
    for (const auto& r : st.responses) {
      std::snprintf(t, sizeof t, "<tr><td>%s</td><td>%s</td><td>%.4g</td>", esc(r.name).c_str(),
                    esc(r.unit).c_str(), r.cycles_per_year);
      h << t;
      for (double v : r.largest) {
        std::snprintf(t, sizeof t, "<td>%.4g</td>", v * r.scale);
        h << t;
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
    bool any = false;
    for (const auto& r : st.responses) any = any || !r.levels.empty();
    if (any) {
      h << "<h2>Levels</h2>\n<table><tr><th>response</th><th>level</th><th>P(a cycle "
           "exceeds)</th><th>per year</th></tr>\n";
      for (const auto& r : st.responses)
        for (std::size_t k = 0; k < r.levels.size(); ++k) {
          std::snprintf(t, sizeof t,
                        "<tr><td>%s</td><td>%.4g %s</td><td>%.3g</td><td>%.4g</td></tr>\n",
                        esc(r.name).c_str(), r.levels[k] * r.scale, esc(r.unit).c_str(),
                        r.p_cycle[k], r.per_year[k]);
          h << t;
        }
      h << "</table>\n";
    }
    h << "<h2>Sea states</h2>\n<table><tr><th>Hs [m]</th><th>Tp [s]</th><th>probability</th>";
    for (const auto& r : st.responses)
      h << "<th>" << esc(r.name) << " 4&radic;m0 [" << esc(r.unit) << "]</th>";
    h << "<th>physics</th></tr>\n";
    for (const auto& c : st.cells) {
      std::snprintf(t, sizeof t, "<tr><td>%g</td><td>%g</td><td>%.4g</td>", c.cell.hs_m,
                    c.cell.tp_s, c.cell.probability);
      h << t;
      for (std::size_t d = 0; d < c.linear.size(); ++d) {
        std::snprintf(t, sizeof t, "<td>%.4g</td>",
                      c.linear[d].significant * st.responses[d].scale);
        h << t;
      }
      h << "<td>";
      if (c.physics) h << "<a href='" << esc(c.dir) << "/report.html'>report</a>";
      h << "</td></tr>\n";
    }
    h << "</table>\n";
    if (!st.notes.empty()) {
      h << "<h2>Notes</h2>\n<ul>\n";
      for (const auto& n : st.notes) h << "<li>" << esc(n) << "</li>\n";
      h << "</ul>\n";
    }
    h << "<h2>Plots</h2>\n";
    for (const auto& p : plots)
      h << "<p><img src='" << esc(fs::path(p).filename().string())
        << "' style='max-width:100%'></p>\n";
    h << "</body></html>\n";
    write_file_atomic(b.out / "report.html", h.str());
  }
  if (b.json) {
    nlohmann::json k = j;
    k["plots"] = plots;
    k["out"] = b.out.string();
    std::printf("%s\n", k.dump(2).c_str());
    return 0;
  }
  std::printf("%s over %zu sea states of %s, gamma %.3g, heading %.4g deg, Fn %.3g\n",
              b.hull_name.c_str(), st.cells.size(), req.scatter_file.c_str(), b.base.sea.gamma,
              ocean::rad_to_deg(b.base.mu0_rad), b.fn);
  std::printf("hydrodynamics: %s\n", b.hydro_label.c_str());
  std::printf("long term (all of the time in this climate at this heading and speed):\n");
  std::printf("%-10s %-5s %12s", "response", "unit", "cycles/year");
  for (double y : req.return_years) {
    char c[32];
    std::snprintf(c, sizeof c, "largest %gy", y);
    std::printf(" %12s", c);
  }
  std::printf("\n");
  for (const auto& r : st.responses) {
    std::printf("%-10s %-5s %12.4g", r.name.c_str(), r.unit.c_str(), r.cycles_per_year);
    for (double v : r.largest) {
      if (r.zero_by_symmetry)
        std::printf(" %12s", "-");
      else
        std::printf(" %12.4g", v * r.scale);
    }
    std::printf("%s\n", r.zero_by_symmetry ? "  (zero by symmetry)" : "");
  }
  for (const auto& r : st.responses)
    for (std::size_t k = 0; k < r.levels.size(); ++k)
      std::printf("level: %s > %.4g %s: P(a cycle) %.3g, %.4g a year\n", r.name.c_str(),
                  r.levels[k] * r.scale, r.unit.c_str(), r.p_cycle[k], r.per_year[k]);
  for (const auto& c : st.cells) {
    if (!c.physics) continue;
    std::printf("physics in Hs %g m, Tp %g s (probability %.3g, %d seeds):", c.cell.hs_m,
                c.cell.tp_s, c.cell.probability, c.seeds_done);
    for (std::size_t d = 0; d < c.agree.size(); ++d) {
      if (st.responses[d].zero_by_symmetry) continue;
      std::printf(" %s %s %+.1f%%%s;", st.responses[d].name.c_str(),
                  c.agree[d] ? "agree" : "DIFFER", 100 * c.difference_rel[d], c.in_band[d].c_str());
    }
    std::printf(" -> %s/report.html\n", c.dir.c_str());
  }
  for (const auto& n : st.notes) std::printf("note: %s\n", n.c_str());
  std::printf("-> %s (summary.json, scatter.csv, long_term.csv, report.html, %zu plots)\n",
              b.out.string().c_str(), plots.size());
  return 0;
}

}  // namespace seaway::apps
