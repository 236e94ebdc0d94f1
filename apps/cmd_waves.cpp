// seaway waves: build a sea state, print its components and summary, optionally write a time
// series of η (and velocity, pressure) at given points. This file holds the flags; the study is
// apps/waves_study.cpp, the report apps/waves_report.cpp.
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/waves_report.h"
#include "apps/waves_study.h"
#include "config/sea_state_json.h"
#include "core/error.h"

namespace seaway::apps {

namespace {

std::vector<SeriesPoint> parse_points(const std::string& text) {
  std::vector<SeriesPoint> pts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) {
    if (item.empty()) continue;
    std::vector<double> v;
    std::stringstream is(item);
    std::string f;
    while (std::getline(is, f, ',')) v.push_back(parse_number(f, "--points '" + item + "'"));
    if (v.size() < 2 || v.size() > 3)
      throw UsageError("--points: each point is x,y or x,y,z (metres), got '" + item + "'");
    pts.push_back({v[0], v[1], v.size() == 3 ? v[2] : 0.0});
  }
  if (pts.empty()) throw UsageError("--points: no points given");
  return pts;
}

// (JSON key, CLI flag) pairs: the sea flags are turned into a sea-state object and read by the
// same reader as files, so both are validated alike.
const std::vector<std::pair<const char*, const char*>> kSeaFlags = {
    {"height_m", "height"},
    {"amplitude_m", "amplitude"},
    {"period_s", "period"},
    {"wavelength_m", "wavelength"},
    {"phase_deg", "phase-deg"},
    {"hs_m", "hs"},
    {"tp_s", "tp"},
    {"gamma", "gamma"},
    {"direction_deg", "direction"},
    {"spreading_s", "spreading"},
    {"depth_m", "depth"},
    {"density_kg_m3", "density"},
    {"gerstner_steepness", "gerstner"}};

ocean::SeaStateSpec sea_from_flags(const ArgParser& a) {
  if (a.str("sea") == "list")
    throw UsageError(
        "waves: --sea list: a list sea is its components, given in a file: use --sea-file FILE "
        "(docs/formats.md, \"Sea state\")");
  nlohmann::json j;
  j["type"] = a.str("sea");
  for (const auto& [key, flag] : kSeaFlags) {
    if (a.given(flag)) j[key] = a.number(flag);
  }
  if (a.given("components")) j["components"] = a.integer("components");
  if (a.given("seed")) j["seed"] = a.integer("seed");
  if (a.flag_set("random-phases")) j["random_phases"] = true;
  try {
    return config::read_sea_state(j, "command line");
  } catch (const Error& e) {
    // name the flag the user typed, not the JSON key
    std::string msg = e.what();
    const std::string prefix = "command line: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    for (const auto& [key, flag] : kSeaFlags) {
      const std::string k = std::string(key) + ":";
      if (msg.rfind(k, 0) == 0) msg = "--" + std::string(flag) + msg.substr(std::strlen(key));
    }
    if (msg.rfind("type:", 0) == 0) msg = "--sea" + msg.substr(4);
    if (msg.rfind("components:", 0) == 0) msg = "--components" + msg.substr(10);
    if (msg.rfind("waves: ", 0) == 0) msg = msg.substr(7);  // one prefix, not "waves: waves:"
    throw UsageError("waves: " + msg);
  }
}

// the sea state: from --sea-file, or the sea flags
void sea_request(const ArgParser& a, WavesRequest& req) {
  if (a.given("sea") == a.given("sea-file"))
    throw UsageError("waves: give exactly one of --sea TYPE and --sea-file FILE");
  if (a.given("sea-file")) {
    for (const auto& [key, flag] : kSeaFlags)
      if (a.given(flag))
        throw UsageError("waves: --" + std::string(flag) + " cannot be combined with --sea-file");
    req.where = a.str("sea-file");
    check_input_file(req.where, "waves: --sea-file");
    req.spec = config::load_sea_state_file(req.where);
  } else {
    req.where = "command line";
    req.spec = sea_from_flags(a);
  }
}

// the time series: quantities, times, points and the output files
void series_request(const ArgParser& a, WavesRequest& req) {
  std::stringstream ss(a.str("quantities"));
  std::string q;
  while (std::getline(ss, q, ',')) {
    if (q == "eta")
      req.eta = true;
    else if (q == "velocity")
      req.velocity = true;
    else if (q == "pressure")
      req.pressure = true;
    else
      throw UsageError("waves: --quantities: unknown quantity '" + q +
                       "' (eta, velocity, pressure)");
  }
  req.duration_s = a.number("duration");
  req.dt_s = a.number("dt");
  req.t0_s = a.number("t0");
  if (!(req.duration_s > 0.0)) throw UsageError("waves: --duration: must be > 0");
  if (a.given("out")) check_output_file(a.str("out"), "waves: --out");
  if (a.given("plot")) check_output_png(a.str("plot"), "waves: --plot");
  if (!(req.dt_s > 0.0)) throw UsageError("waves: --dt: must be > 0");
  if (req.duration_s / req.dt_s > 5e7)
    throw UsageError("waves: --duration/--dt: more than 5e7 samples");
  req.points = parse_points(a.str("points"));
  if (a.given("out")) req.out = a.str("out");
  if (a.given("plot")) req.plot = a.str("plot");
}

}  // namespace

int cmd_waves(const std::vector<std::string>& args) {
  ArgParser a("waves",
              "(--sea TYPE [sea options] | --sea-file FILE) [--points P --duration S --dt S --out "
              "FILE] [--json]",
              "Builds a sea state and prints its component table and summary (Hs, Tp, Tz of the\n"
              "realised components). With --out, writes a CSV time series at --points.\n"
              "Directions are compass degrees (clockwise from north) the waves travel to.");
  a.option("sea", "TYPE", "regular | seed | jonswap | pm | list (list only from --sea-file)")
      .option("sea-file", "FILE", "sea state JSON file (docs/formats.md)")
      .option("height", "M", "regular: wave height H [m]")
      .option("amplitude", "M", "regular: amplitude [m]; seed: overall amplitude A [m]")
      .option("period", "S", "regular: period [s]")
      .option("wavelength", "M", "regular / seed: wavelength [m]")
      .option("phase-deg", "DEG", "regular: phase [deg]")
      .option("hs", "M", "spectral: significant wave height [m]")
      .option("tp", "S", "spectral: peak period [s]")
      .option("gamma", "G", "jonswap: peak enhancement (absent: DNV-RP-C205 from Hs, Tp)")
      .option("direction", "DEG", "mean direction of travel [compass deg]")
      .option("spreading", "S", "spectral: cos-2s spreading exponent (0 = long-crested)")
      .option("components", "N", "seed / spectral: number of components")
      .option("seed", "N", "random seed (spectral; seed generator with --random-phases)")
      .flag("random-phases", "seed generator: random phases instead of 0")
      .option("depth", "M", "water depth [m] (absent: deep water)")
      .option("density", "KG_M3", "water density [kg/m³]")
      .option("gerstner", "Q", "Gerstner steepness Q in [0, 1] (rendering mode)")
      .option("points", "P", "points 'x,y[,z];x,y[,z]' [m] for the time series (z default 0)",
              std::string("0,0"))
      .option("duration", "S", "time series length [s]", std::string("600"))
      .option("dt", "S", "time step of the series [s]", std::string("0.1"))
      .option("t0", "S", "start time [s]", std::string("0"))
      .option("quantities", "LIST", "comma list of eta, velocity, pressure", std::string("eta"))
      .option("out", "FILE", "write the time series CSV here")
      .option("plot", "PNG", "plot the spectrum (target and realised) and η(t) at the first point")
      .flag("json", "print one JSON document on stdout");
  if (!a.parse(args)) return 0;

  WavesRequest req;
  sea_request(a, req);
  ocean::WaveField field = config::build_wave_field(req.spec, req.where);
  series_request(a, req);
  req.json = a.flag_set("json");

  const WavesStudy study = run_waves_study(req, std::move(field));

  return write_waves_report(req, study);
}

}  // namespace seaway::apps
