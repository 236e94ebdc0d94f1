// seaway hydro: a hull's hydrodynamic database — WAMIT files, a CSV and plots of A(ω), B(ω),
// |X(ω)| and the radiation kernel K(t) with its state-space fit, and the fit quality. Also
// --make-hulme DIR: writes the Hulme (1982) hemisphere database (assets/hydro/) from the
// published tables (config/hydrodb/hulme.h documents how). This file holds the flags; the
// study is apps/hydro_study.cpp, the report apps/hydro_report.cpp.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/hydro_report.h"
#include "apps/hydro_study.h"
#include "apps/sweep.h"
#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/hydrodb/hulme.h"
#include "config/hydrodb/wamit.h"
#include "core/error.h"

namespace seaway::apps {

namespace {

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

// bounds on the sweeps, so that a typo (--fn 0:0.3:10000) cannot run for hours and fill memory
constexpr std::size_t kMaxSpeeds = 20, kMaxHeadings = 73;

// strip-theory flags: over the hull's own strip_theory settings (or the defaults)
void apply_strip_flags(const ArgParser& a, buoyancy::Hull& hull) {
  const bool strip_flags =
      a.given("fn") || a.given("heading") || a.given("omega") || a.given("stations");
  if (!strip_flags) return;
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
    // each speed is a whole database (seconds of strip theory and its share of every output)
    if (st.froude_numbers.size() > kMaxSpeeds)
      throw UsageError("hydro: --fn: at most " + std::to_string(kMaxSpeeds) + " speeds, got " +
                       std::to_string(st.froude_numbers.size()));
    st.speeds_m_s.clear();
    for (double v : st.froude_numbers)
      if (!(v >= 0 && v < 1)) throw UsageError("hydro: --fn: each must be in [0, 1)");
  }
  if (a.given("heading")) {
    st.headings_deg = ascending(parse_sweep(a.str("heading"), "--heading"), "--heading");
    if (st.headings_deg.size() > kMaxHeadings)
      throw UsageError("hydro: --heading: at most " + std::to_string(kMaxHeadings) +
                       " headings (every 2.5 deg), got " + std::to_string(st.headings_deg.size()));
    for (double v : st.headings_deg)
      if (!(v >= 0 && v <= 180)) throw UsageError("hydro: --heading: each must be in [0, 180]");
  }
  if (a.given("omega")) {
    const auto w = ascending(parse_sweep(a.str("omega"), "--omega"), "--omega");
    if (w.size() < 4) throw UsageError("hydro: --omega: give at least 4 frequencies (a:b:n)");
    if (!(w.front() > 0)) throw UsageError("hydro: --omega: must be > 0");
    if (w.size() > 400) throw UsageError("hydro: --omega: at most 400 frequencies");
    // the list (or the a:b:n range's values) exactly as given
    st.wave_omegas_rad_s = w;
    st.omega_range_rad_s.reset();
    st.frequencies = int(w.size());
  }
  if (a.given("stations")) {
    const int n = a.integer("stations");
    if (n < 4 || n > 400) throw UsageError("hydro: --stations: must be 4 to 400");
    st.stations = n;
  }
  hs.strip_theory_json.clear();
}

}  // namespace

int cmd_hydro(const std::vector<std::string>& args) {
  ArgParser a("hydro",
              "--hull NAME|FILE --out DIR [--fn LIST] [--heading LIST] [--omega a:b:n] "
              "[--stations N] [--method hull|strip|panel] [--json] | --make-hulme DIR [--radius M]",
              "Writes a hull's hydrodynamic database (about G, body axes, ULEN 1) as WAMIT\n"
              ".1/.3/.3fk/.3sc/.hst files (one set per forward speed), a CSV of the diagonal\n"
              "A(w), B(w), |X(w)| (head seas) per speed and K(t), and PNG plots of them with the\n"
              "state-space fit of K(t) at the first speed; prints the fit quality (R2 per\n"
              "coupling, max error of the fitted A, B). --fn, --heading, --omega, --stations run\n"
              "strip theory with those settings over the hull's own (docs/hulls.md).\n"
              "--method panel computes the database with seaway's 3D panel method (zero speed,\n"
              "deep water, or the settings' depth_m) from the hull's \"panel_method\" settings or\n"
              "their defaults (the depth goes into <out>/<stem>.pot as WAMIT's HBOT); strip\n"
              "likewise with strip theory; hull (default) uses what the hull file names.\n"
              "--make-hulme DIR writes the Hulme (1982) hemisphere database (WAMIT files, ULEN 1,\n"
              "about the waterplane centre) from assets/reference (docs/physics.md).");
  a.option("hull", "NAME|FILE", "bundled hull name or a hull JSON file with 'hydrodynamics'")
      .option("out", "DIR", "output directory")
      .option("fn", "LIST", "strip theory: Froude numbers (list a,b or range a:b:n)")
      .option("heading", "LIST", "strip theory: headings beta [deg] in [0, 180] (180 head seas)")
      .option("omega", "a:b:n",
              "strip theory: wave frequencies [rad/s], used as given (range or list)")
      .option("stations", "N", "strip theory: stations along the hull")
      .option("method", "hull|strip|panel", "where the database comes from", "hull")
      .option("make-hulme", "DIR", "write the Hulme hemisphere WAMIT files into DIR")
      .option("radius", "M", "hemisphere radius for --make-hulme [m]", "5")
      .option("compare", "NAME|FILE",
              "another hull's database drawn on the same plots (points) with the largest "
              "differences per mode (e.g. --hull hemisphere_panel --compare hemisphere: Hulme)")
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
  const std::string method = a.str("method");
  using K = buoyancy::HydrodynamicsSpec::Kind;
  if (method == "panel") {
    if (a.given("fn") || a.given("stations"))
      throw UsageError("hydro: --fn/--stations: strip-theory flags, not for --method panel");
    if (hull.hydrodynamics.kind != K::kPanelMethod) {
      hull.hydrodynamics.kind = K::kPanelMethod;
      hull.hydrodynamics.panel_method_json = "{}";
    }
  } else if (method == "strip") {
    if (hull.hydrodynamics.kind != K::kStripTheory) {
      hull.hydrodynamics.kind = K::kStripTheory;
      hull.hydrodynamics.strip_theory_json = "{}";
    }
  } else if (method != "hull") {
    throw UsageError("hydro: --method: expected hull, strip or panel, got '" + method + "'");
  }
  if (method != "panel") apply_strip_flags(a, hull);

  std::optional<buoyancy::Hull> other;
  if (a.given("compare")) other = config::load_hull(a.str("compare"));
  HydroStudy study = run_hydro_study(hull);
  if (other) study.compare = compare_hydro(study, *other);

  return write_hydro_report(study, hull.name, a.str("out"), !a.flag_set("no-plots"),
                            a.flag_set("json"));
}

}  // namespace seaway::apps
