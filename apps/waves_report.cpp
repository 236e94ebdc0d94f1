// The report of `seaway waves` (apps/waves_report.h): the warning, the plot and the summary.
#include "apps/waves_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/gnuplot.h"
#include "config/sea_state_json.h"
#include "ocean/constants.h"
#include "ocean/spectrum.h"

namespace seaway::apps {

namespace {

using ocean::rad_to_deg;

void plot_sea(const std::string& out, const ocean::SeaStateSpec& spec, const ocean::WaveField& f,
              const SeriesPoint& p, double t0, double dt, double span) {
  GnuplotScript g;
  const bool spectral =
      spec.type == ocean::SeaType::kJonswap || spec.type == ocean::SeaType::kPiersonMoskowitz;
  std::vector<std::vector<double>> comp, target, series;
  double wmax = 0.0;
  for (const auto& c : f.components()) {
    const double e = 0.5 * c.amplitude_m * c.amplitude_m;
    comp.push_back({c.omega_rad_s, spectral ? e / c.bandwidth_rad_s : e});
    wmax = std::max(wmax, c.omega_rad_s);
  }
  if (spectral) {
    const double gamma = spec.type == ocean::SeaType::kPiersonMoskowitz ? 1.0
                         : std::isnan(spec.gamma) ? ocean::dnv_gamma(spec.hs_m, spec.tp_s)
                                                  : spec.gamma;
    for (int i = 1; i <= 600; ++i) {
      const double w = 1.15 * wmax * i / 600.0;
      target.push_back({w, ocean::jonswap(w, spec.hs_m, spec.tp_s, gamma)});
    }
    g.data("target", target);
  }
  for (double t = t0; t <= t0 + span + 1e-9; t += std::min(dt, 0.25))
    series.push_back({t, f.elevation(p.x, p.y, t)});
  g.data("comp", comp);
  g.data("series", series);
  const ocean::SeaSummary s = f.summary();
  char title[256];
  std::snprintf(title, sizeof title,
                "%s sea: %zu components, realised Hs %.3f m, Tp %.2f s, Tz %.2f s",
                ocean::sea_type_name(spec.type), f.components().size(), s.hs_m, s.tp_s, s.tz_s);
  g.cmd("set multiplot layout 2,1 title '" + std::string(title) + "'");
  g.cmd("set grid; set key top right");
  g.cmd("set xlabel 'ω [rad/s]'");
  if (spectral) {
    g.cmd("set ylabel 'S(ω) [m²s/rad]'");
    g.cmd(
        "plot $comp using 1:2 with impulses lw 2 lc rgb '#3070b0' title 'realised a²/(2Δω)', "
        "$target using 1:2 with lines lw 2 lc rgb '#c03030' title 'target spectrum'");
  } else {
    g.cmd("set ylabel 'a²/2 [m²]'; set yrange [0:*]");
    g.cmd("plot $comp using 1:2 with impulses lw 3 lc rgb '#3070b0' title 'components'");
    g.cmd("set autoscale y");
  }
  char lab[128];
  std::snprintf(lab, sizeof lab, "set xlabel 't [s]'; set ylabel 'η [m] at (%g, %g)'", p.x, p.y);
  g.cmd(lab);
  g.cmd("plot $series using 1:2 with lines lw 1.5 lc rgb '#205080' title 'η(t)'");
  g.cmd("unset multiplot");
  g.render_png(out, 1000, 700);
}

}  // namespace

int write_waves_report(const WavesRequest& req, const WavesStudy& st) {
  if (st.short_record)
    std::fprintf(stderr,
                 "seaway: warning: waves: the record (%g s) is too short for any up-crossing "
                 "period (%d up-crossing%s): Tz of the record not computed\n",
                 req.duration_s, st.record.upcrossings, st.record.upcrossings == 1 ? "" : "s");

  if (!req.plot.empty())
    plot_sea(req.plot, req.spec, st.field, req.points[0], req.t0_s, req.dt_s,
             std::min(req.duration_s, 300.0));

  if (req.json) {
    nlohmann::json j;
    j["sea"] = config::to_json(req.spec);
    j["components"] = nlohmann::json::array();
    for (const auto& c : st.field.components()) {
      j["components"].push_back({{"amplitude_m", c.amplitude_m},
                                 {"omega_rad_s", c.omega_rad_s},
                                 {"period_s", c.period_s()},
                                 {"k_rad_m", c.k_rad_m},
                                 {"wavelength_m", c.wavelength_m()},
                                 {"direction_deg", rad_to_deg(c.direction_rad)},
                                 {"phase_rad", c.phase_rad}});
    }
    j["summary"] = {{"hs_m", st.summary.hs_m},
                    {"tp_s", st.summary.tp_s},
                    {"tz_s", st.summary.tz_s},
                    {"tm01_s", st.summary.tm01_s},
                    {"m0_m2", st.summary.m0_m2},
                    {"crest_bound_m", st.summary.max_crest_m},
                    {"expected_max_crest_m", st.expected_crest_m},
                    {"expected_max_crest_duration_s", req.duration_s},
                    {"components", st.field.components().size()}};
    if (!req.out.empty()) {
      j["record"] = {{"file", req.out},
                     {"point", {req.points[0].x, req.points[0].y, req.points[0].z}},
                     {"duration_s", req.duration_s},
                     {"dt_s", req.dt_s},
                     {"hs_m", st.record.hs_m},
                     {"tz_s", st.short_record ? nlohmann::json() : nlohmann::json(st.record.tz_s)},
                     {"upcrossings", st.record.upcrossings},
                     {"max_m", st.record.max_m},
                     {"min_m", st.record.min_m}};
    }
    if (!req.plot.empty()) j["plot"] = req.plot;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  std::printf("sea: %s%s, %zu components, depth %s\n", ocean::sea_type_name(req.spec.type),
              req.spec.gerstner_steepness > 0.0 ? " (Gerstner)" : "", st.field.components().size(),
              st.field.deep() ? "deep" : (std::to_string(st.field.depth_m()) + " m").c_str());
  std::printf("%5s %11s %11s %10s %12s %10s %10s\n", "#", "amplitude_m", "omega_rad_s", "period_s",
              "wavelength_m", "dir_deg", "phase_rad");
  const std::size_t shown = std::min<std::size_t>(st.field.components().size(), 24);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto& c = st.field.components()[i];
    std::printf("%5zu %11.4f %11.4f %10.3f %12.3f %10.2f %10.4f\n", i, c.amplitude_m, c.omega_rad_s,
                c.period_s(), c.wavelength_m(), rad_to_deg(c.direction_rad), c.phase_rad);
  }
  if (shown < st.field.components().size())
    std::printf("  ... %zu more (use --json for all)\n", st.field.components().size() - shown);
  std::printf("summary: Hs %.4f m  Tp %.3f s  Tz %.3f s  Tm01 %.3f s  m0 %.5f m²\n",
              st.summary.hs_m, st.summary.tp_s, st.summary.tz_s, st.summary.tm01_s,
              st.summary.m0_m2);
  std::printf(
      "crests: expected largest in %g s %.3f m (Rayleigh); bound Σa %.3f m (all in phase)\n",
      req.duration_s, st.expected_crest_m, st.summary.max_crest_m);
  if (!req.out.empty()) {
    char tz[32];
    if (st.short_record)
      std::snprintf(tz, sizeof tz, "-");
    else
      std::snprintf(tz, sizeof tz, "%.3f s", st.record.tz_s);
    std::printf("record at (%g, %g, %g) over %g s: Hs %.4f m  Tz %s  (%d up-crossings) -> %s\n",
                req.points[0].x, req.points[0].y, req.points[0].z, req.duration_s, st.record.hs_m,
                tz, st.record.upcrossings, req.out.c_str());
  }
  return 0;
}

}  // namespace seaway::apps
