// seaway rao: sweep wave frequencies, headings, speeds and steepness; compare the physics
// (towing tank) with the linear frequency-domain model, the closed form and a reference table;
// write cases.csv, plots, an HTML report and print a summary.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "apps/cli.h"
#include "apps/commands.h"
#include "apps/progress.h"
#include "apps/rao_results.h"
#include "apps/sweep.h"
#include "buoyancy/hull.h"
#include "buoyancy/panel_linear_model.h"
#include "buoyancy/rao_closed_form.h"
#include "buoyancy/rao_table.h"
#include "config/hull_json.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/towing_tank.h"
#include "hydro/linear_model.h"
#include "ocean/constants.h"

#ifndef SEAWAY_VERSION
#define SEAWAY_VERSION "unknown"
#endif

namespace seaway::apps {

namespace {

namespace fs = std::filesystem;
using buoyancy::Dof;
using ocean::deg_to_rad;
using ocean::kGravity;
using ocean::kTwoPi;

buoyancy::MainParticulars parse_particulars(const std::string& text) {
  buoyancy::MainParticulars p{NAN, NAN, NAN, NAN};
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw UsageError("rao: --particulars: expected L=..,B=..,T=..,CB=.., got '" + item + "'");
    const std::string k = item.substr(0, eq);
    const double v = parse_number(item.substr(eq + 1), "--particulars " + k);
    if (k == "L")
      p.length_m = v;
    else if (k == "B")
      p.breadth_m = v;
    else if (k == "T")
      p.draught_m = v;
    else if (k == "CB")
      p.block_coefficient = v;
    else
      throw UsageError("rao: --particulars: unknown key '" + k + "' (L, B, T, CB)");
  }
  for (auto [name, v] : {std::pair{"L", p.length_m},
                         {"B", p.breadth_m},
                         {"T", p.draught_m},
                         {"CB", p.block_coefficient}})
    if (std::isnan(v)) throw UsageError(std::string("rao: --particulars: ") + name + " missing");
  try {
    buoyancy::validate(p);
  } catch (const Error& e) {
    throw UsageError(std::string("rao: --particulars: ") + e.what());
  }
  return p;
}

nlohmann::json read_json_file(const fs::path& p) {
  try {
    return nlohmann::json::parse(read_file(p));
  } catch (const nlohmann::json::exception& e) {
    throw Error(p.string() + ": invalid JSON: " + e.what());
  }
}

struct Shard {
  int k = 1, n = 1;
};

Shard parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  Shard sh;
  try {
    if (slash == std::string::npos) throw 0;
    std::size_t p1 = 0, p2 = 0;
    sh.k = std::stoi(s.substr(0, slash), &p1);
    sh.n = std::stoi(s.substr(slash + 1), &p2);
    if (p1 != slash || p2 != s.size() - slash - 1) throw 0;
  } catch (...) {
    throw UsageError("rao: --shard: expected K/N (e.g. 2/8), got '" + s + "'");
  }
  if (sh.n < 1 || sh.k < 1 || sh.k > sh.n)
    throw UsageError("rao: --shard: need 1 ≤ K ≤ N, got '" + s + "'");
  return sh;
}

// The reference at a case, where the table covers its frequency: a table is never
// extrapolated (RaoTable::at clamps), so outside its ω range a case gets no reference value.
// Returns false when some tabulated dof did not cover the case.
bool fill_reference(RaoCaseResult& r, const buoyancy::RaoTable& t) {
  const Dof dofs[3] = {Dof::kHeave, Dof::kPitch, Dof::kRoll};
  bool covered = true;
  for (int d = 0; d < 3; ++d) {
    if (!t.has(dofs[d])) continue;
    if (!t.covers_omega(dofs[d], r.c.omega_rad_s)) {
      covered = false;
      continue;
    }
    const auto x = t.at(dofs[d], r.c.speed_m_s, deg_to_rad(r.c.heading_deg), r.c.omega_rad_s);
    r.reference.amp[d] = std::abs(x);
    r.reference.phase_deg[d] = ocean::rad_to_deg(std::arg(x));
  }
  return covered;
}

int finish(const fs::path& out, std::vector<RaoCaseResult>& results, nlohmann::json run, bool json,
           double tolerance, double wall_s, const std::vector<ExperimentPoint>& exp = {}) {
  std::sort(results.begin(), results.end(),
            [](const RaoCaseResult& a, const RaoCaseResult& b) { return a.c.index < b.c.index; });
  const bool incomplete = run.value("incomplete", false);
  fs::create_directories(out);
  write_cases_csv(out / "cases.csv", results);
  write_file_atomic(out / "run.json", run.dump(2) + "\n");
  const auto plots = write_plots(out, results, run.value("hull", std::string("hull")), exp);
  write_html_report(out / "report.html", results, run, plots, exp);
  // tolerance: physics against the linear model
  int outside = 0;
  if (tolerance > 0.0) {
    for (const auto& r : results)
      for (int d = 0; d < 3; ++d) {
        if (!r.physics.amp[d] || !r.linear.amp[d]) continue;
        const double lin = *r.linear.amp[d], phys = *r.physics.amp[d];
        const double scale = d == kHeave ? 1.0 : r.c.k_rad_m;
        if (std::abs(phys - lin) / scale > tolerance * std::max(lin / scale, 0.1)) ++outside;
      }
  }
  if (json) {
    nlohmann::json j = {
        {"run", run}, {"cases", cases_json(results)}, {"out", out.string()}, {"wall_s", wall_s}};
    if (tolerance > 0.0) j["outside_tolerance"] = outside;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s", summary_table(results).c_str());
    std::printf("%zu cases in %.2f s -> %s (cases.csv, report.html, %zu plots)\n", results.size(),
                wall_s, out.c_str(), plots.size());
    if (incomplete)
      std::printf("INCOMPLETE: interrupted after %zu of %d cases; the report holds those done\n",
                  results.size(), run.value("cases_planned", -1));
    if (tolerance > 0.0)
      std::printf("%d values outside tolerance %.3g of the linear model\n", outside, tolerance);
  }
  return outside > 0 ? 3 : 0;
}

int cmd_rao_merge(const std::vector<std::string>& args) {
  ArgParser a("rao merge", "DIR... --out DIR [--json]",
              "Joins the shards of a sweep (each run with --shard K/N) into one result.");
  a.positional("DIR...", "shard output directories")
      .option("out", "DIR", "merged output")
      .flag("json", "print one JSON document on stdout");
  if (!a.parse(args)) return 0;
  if (a.positionals().empty()) throw UsageError("rao merge: give the shard directories");
  check_output_dir(a.str("out"), "rao merge: --out");
  std::vector<RaoCaseResult> all;
  nlohmann::json run;
  std::set<int> seen;
  int total = -1;
  for (const auto& d : a.positionals()) {
    const auto rj = read_json_file(fs::path(d) / "run.json");
    auto part = read_cases_csv(fs::path(d) / "cases.csv");
    if (!rj.is_object()) throw Error(d + "/run.json: not a seaway rao run file");
    if (rj.value("incomplete", false))
      throw Error(d + "/run.json: this shard was interrupted (incomplete); run it again");
    nlohmann::json key = rj;
    for (const char* k : {"shard", "cases_in_shard", "cases_planned", "notes"}) key.erase(k);
    if (run.is_null()) {
      run = key;
    } else if (key != run) {
      throw Error(d + "/run.json: parameters differ from the first shard's; not one sweep");
    }
    total = rj.value("cases_total", -1);
    for (auto& r : part) {
      if (!seen.insert(r.c.index).second)
        throw Error(d + "/cases.csv: case " + std::to_string(r.c.index) + " appears in two shards");
      all.push_back(r);
    }
  }
  if (total >= 0 && int(all.size()) != total)
    throw Error("rao merge: " + std::to_string(all.size()) + " of " + std::to_string(total) +
                " cases present; a shard is missing");
  return finish(a.str("out"), all, run, a.flag_set("json"), 0.0, 0.0);
}

}  // namespace

int cmd_rao(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") return cmd_rao_merge({args.begin() + 1, args.end()});
  ArgParser a("rao", "[--hull NAME|FILE | --particulars L=..,B=..,T=..,CB=..] [sweep] [--out DIR]",
              "RAO check: physics against the linear model, the closed form of Jensen, Mansour &\n"
              "Olsen (2004) and a reference table, over a sweep of λ/L, headings, Froude numbers\n"
              "and steepness. `seaway rao merge DIR... --out DIR` joins shards.");
  a.option("hull", "NAME|FILE", "bundled hull name or hull file")
      .option("particulars", "L=..,B=..,T=..,CB=..", "main particulars (closed form only)")
      .option("fn", "LIST", "Froude numbers (list a,b or range a:b:n)", std::string("0,0.2,0.3"))
      .option("heading", "LIST", "encounter angles μ [deg] (180 head seas)", std::string("180"))
      .option("lambda-over-l", "LIST", "wavelength / hull length", std::string("0.5:3.0:20"))
      .option("omega", "LIST", "wave frequencies [rad/s] (instead of --lambda-over-l)")
      .option("steepness", "LIST", "wave steepness H/λ", std::string("0.01"))
      .option("reference", "FILE",
              "experiment CSV (points), RAO table CSV or WAMIT .4 (with --ulen) to compare")
      .option("ulen", "M", "WAMIT length scale ULEN for a .4 reference", std::string("1"))
      .option("shard", "K/N", "run the K-th of N shares of the sweep")
      .option("tolerance", "X", "exit 3 when physics leaves the linear model by more than X")
      .option("jobs", "N", "parallel cases (default: all cores)")
      .option("out", "DIR", "output directory", std::string("out/rao"))
      .flag("no-physics", "evaluate only the analytic models (instant)")
      .flag("quiet", "no progress on stderr")
      .flag("json", "print one JSON document on stdout");
  if (!a.parse(args)) return 0;
  std::vector<std::string> notes;  // said on stderr, kept in run.json and the report
  auto note = [&](const std::string& n) {
    std::fprintf(stderr, "seaway: note: rao: %s\n", n.c_str());
    notes.push_back(n);
  };

  const auto t0 = std::chrono::steady_clock::now();
  if (a.given("hull") && a.given("particulars"))
    throw UsageError("rao: give --hull or --particulars, not both");
  std::optional<buoyancy::MainParticulars> particulars;
  std::string hull_name;
  if (a.given("particulars")) {
    particulars = parse_particulars(a.str("particulars"));
    hull_name = "particulars " + a.str("particulars");
    if (!a.flag_set("no-physics"))
      throw UsageError(
          "rao: --particulars describe no hull to simulate: add --no-physics, or give --hull");
  }
  // the towed vessel: its hull, its actuators (aboard, at rest) and its hydrodynamic database
  std::optional<engine::VesselDesign> vessel;
  const buoyancy::Hull* hull = nullptr;
  if (!particulars) {
    const std::string name = a.given("hull") ? a.str("hull") : "wigley3";
    vessel = config::load_vessel(name);
    hull = &vessel->hull;
    hull_name = hull->name;
    // main particulars of the floating hull for the closed form: L, B of the mesh, T the
    // equilibrium draft, C_B = ∇/(L B T)
    const auto eq = buoyancy::solve_equilibrium(hull->mesh_H, hull->mass_kg, hull->cg_H,
                                                hull->water_density_kg_m3, kGravity);
    const Eigen::Vector3d ext = hull->extent_m();
    const double T = eq.hydrostatics.attitude.draft_m;
    particulars = buoyancy::MainParticulars{ext.x(), ext.y(), T,
                                            eq.hydrostatics.volume_m3 / (ext.x() * ext.y() * T)};
  }
  const double L = particulars->length_m;
  // the hull's hydrodynamic database (resolved with the vessel): the physics (engine
  // radiation/diffraction elements) and the linear model (hydro::LinearModel) both use it;
  // without one, both use the hull file's constant estimates
  const std::shared_ptr<const hydro::Database> db = vessel ? vessel->database : nullptr;
  const std::string hydro_label =
      !hull ? std::string()
            : (db ? std::string(hydro::method_name(db->method)) + ": " + db->label
                  : std::string("constant estimates (hull file)"));

  const auto fns = parse_sweep(a.str("fn"), "--fn");
  auto headings = parse_sweep(a.str("heading"), "--heading");
  for (double& h : headings) h = normalise_degrees(h, "rao: --heading");
  const auto steep = parse_sweep(a.str("steepness"), "--steepness");
  std::vector<double> lols;
  if (a.given("omega")) {
    if (a.given("lambda-over-l"))
      throw UsageError("rao: give --lambda-over-l or --omega, not both");
    for (double w : parse_sweep(a.str("omega"), "--omega")) {
      if (!(w > 0)) throw UsageError("rao: --omega: must be > 0, got " + std::to_string(w));
      lols.push_back(kTwoPi * kGravity / (w * w) / L);
    }
  } else {
    lols = parse_sweep(a.str("lambda-over-l"), "--lambda-over-l");
  }
  for (double v : lols)
    if (!(v > 0)) throw UsageError("rao: --lambda-over-l: must be > 0, got " + std::to_string(v));
  for (double v : fns)
    if (!(v >= 0 && v < 1))
      throw UsageError("rao: --fn: must be in [0, 1), got " + std::to_string(v));
  for (double v : steep) {
    if (!(v > 0)) throw UsageError("rao: --steepness: must be > 0, got " + std::to_string(v));
    if (v > ocean::kBreakingSteepness)
      throw UsageError("rao: --steepness: " + std::to_string(v) +
                       " is steeper than breaking (H/λ > 1/7)");
  }
  std::optional<buoyancy::RaoTable> reference;
  std::vector<ExperimentPoint> experiment;  // --reference in the experiment format: points
  if (a.given("reference")) {
    const std::string f = a.str("reference");
    check_input_file(f, "rao: --reference");
    if (f.size() > 2 && f.substr(f.size() - 2) == ".4") {
      // WAMIT non-dimensionalises rotations by its length ULEN: without --ulen a .4 with
      // rotational modes would be read wrongly, so the hull's length stands in and is said
      double ulen = a.number("ulen");
      if (!a.given("ulen")) {
        const auto probe = buoyancy::RaoTable::read_wamit4(f, 1.0);
        bool rot = false;
        for (Dof d : {Dof::kRoll, Dof::kPitch, Dof::kYaw}) rot = rot || probe.has(d);
        if (rot) {
          ulen = L;
          char b[256];
          std::snprintf(b, sizeof b,
                        "--reference %s has rotational modes and no --ulen was given: ULEN is "
                        "taken as the hull length %.6g m",
                        f.c_str(), L);
          note(b);
        }
      }
      reference = buoyancy::RaoTable::read_wamit4(f, ulen);
    } else if (is_experiment_csv(f)) {
      experiment = read_experiment_csv(f, L);
    } else {
      reference = buoyancy::RaoTable::read_csv(f);
    }
  }
  const Shard shard = a.given("shard") ? parse_shard(a.str("shard")) : Shard{};
  const fs::path out = a.str("out");
  check_output_dir(out.string(), "rao: --out");  // before any computing
  // the closed form holds for ship-like hulls (C_B ≤ 1, …): where it does not apply it is
  // left out with a note, and the other models go on
  bool closed_form = true;
  try {
    buoyancy::validate(*particulars);
  } catch (const Error& e) {
    closed_form = false;
    note(std::string("closed form of Jensen, Mansour & Olsen (2004) skipped: it does not apply "
                     "to this hull (") +
         e.what() + ")");
  }
  const double tolerance = a.given("tolerance") ? a.number("tolerance") : 0.0;
  if (a.given("tolerance") && !(tolerance > 0)) throw UsageError("rao: --tolerance: must be > 0");

  // the cases, in a fixed order (shards keep their indices)
  std::vector<RaoCaseResult> results;
  int index = 0;
  for (double fn : fns)
    for (double hd : headings)
      for (double s : steep)
        for (double lol : lols) {
          RaoCase c;
          c.index = index++;
          c.fn = fn;
          c.heading_deg = hd;
          c.steepness = s;
          c.lambda_over_l = lol;
          c.k_rad_m = kTwoPi / (lol * L);
          c.omega_rad_s = std::sqrt(kGravity * c.k_rad_m);
          c.speed_m_s = fn * std::sqrt(kGravity * L);
          c.omega_e_rad_s = c.omega_rad_s - c.k_rad_m * c.speed_m_s * std::cos(deg_to_rad(hd));
          if (!(c.omega_e_rad_s > 1e-6)) {
            char b[200];
            std::snprintf(
                b, sizeof b,
                "rao: Fn %.3g, heading %.4g deg, λ/L %.4g: encounter frequency %.3g rad/s "
                "≤ 0 (the ship outruns the waves)",
                fn, hd, lol, c.omega_e_rad_s);
            throw UsageError(b);
          }
          if ((c.index % shard.n) != shard.k - 1) continue;
          RaoCaseResult r;
          r.c = c;
          r.hydrodynamics = hydro_label;
          results.push_back(r);
        }

  // every case: the closed form and reference (instant), the linear model with the towing
  // tank's restraint, and the physics; cases run in parallel on --jobs threads
  const bool physics = hull && !a.flag_set("no-physics");
  const int jobs = a.given("jobs")
                       ? a.integer("jobs")
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (jobs < 1 || jobs > 256) throw UsageError("rao: --jobs: must be 1 to 256");
  std::mutex err_mutex;
  std::string first_error;
  auto work = [&](std::size_t i) {
    {
      RaoCaseResult& r = results[i];
      try {
        const double mu = deg_to_rad(r.c.heading_deg);
        if (hull) {
          const sim::Restraint rs = sim::towing_restraint(*hull, r.c.omega_e_rad_s, {},
                                                                r.c.speed_m_s, db.get());
          buoyancy::PanelLinearModelOptions lo;
          lo.extra_stiffness = rs.stiffness;
          lo.extra_damping = rs.damping;
          hydro::LinearModelOptions ho;
          ho.panel = lo;
          ho.interpolation.frequency_tail = true;  // the documented tail outside the data
          ho.interpolation.hold_speed = true;
          const hydro::LinearModel lm(*hull, db.get(), r.c.speed_m_s, ho);
          const auto x = lm.response(r.c.omega_rad_s, mu);
          const int idx[3] = {2, 4, 3};  // heave, pitch, roll
          for (int d = 0; d < 3; ++d) {
            r.linear.amp[d] = std::abs(x(idx[d]));
            r.linear.phase_deg[d] = ocean::rad_to_deg(std::arg(x(idx[d])));
          }
        }
        if (physics) {
          const auto t0c = std::chrono::steady_clock::now();
          sim::TowingCase tc;
          tc.speed_m_s = r.c.speed_m_s;
          tc.mu_rad = mu;
          tc.omega_rad_s = r.c.omega_rad_s;
          tc.steepness = r.c.steepness;
          const sim::TowingResult tr = sim::run_towing_case(*vessel, tc);
          for (int d = 0; d < 3; ++d) {
            r.physics.amp[d] = tr.amp[d];
            r.physics.phase_deg[d] = ocean::rad_to_deg(tr.phase_rad[d]);
          }
          r.diag.converged = tr.converged;
          r.diag.residual = tr.residual;
          r.diag.second_harmonic = tr.second_harmonic;
          r.diag.wall_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0c).count();
        }
        if (closed_form) {
          const auto cf =
              buoyancy::jensen_mansour_olsen(*particulars, r.c.omega_rad_s, r.c.speed_m_s, mu);
          r.closed_form.amp[kHeave] = cf.heave_m_per_m;
          r.closed_form.amp[kPitch] = cf.pitch_rad_per_m;
        }
        if (reference) fill_reference(r, *reference);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_mutex);
        if (first_error.empty()) first_error = e.what();
      }
    }
  };
  // cases.csv is rewritten (atomically) as each case finishes, so an interrupted or killed
  // sweep keeps what it computed; SIGINT/SIGTERM finish the report with the cases done
  install_interrupt_handlers();
  Progress progress("rao", "cases", results.size(), a.flag_set("quiet") || !physics);
  std::vector<RaoCaseResult> done;
  auto on_done = [&](std::size_t i) {
    done.push_back(results[i]);
    const RaoCase& c = results[i].c;
    char label[160];
    std::snprintf(label, sizeof label, "case %d: Fn %.3g, %.4g deg, lambda/L %.4g", c.index, c.fn,
                  c.heading_deg, c.lambda_over_l);
    progress.done(label);
    if (physics) {
      auto sorted = done;
      std::sort(sorted.begin(), sorted.end(), [](const RaoCaseResult& x, const RaoCaseResult& y) {
        return x.c.index < y.c.index;
      });
      write_cases_csv(out / "cases.csv", sorted);
    }
  };
  const int sig = run_items(results.size(), static_cast<unsigned>(jobs), work, on_done);
  progress.finish();
  if (!first_error.empty()) throw Error("rao: " + first_error);
  if (reference) {
    std::string list;
    int n_out = 0;
    std::sort(done.begin(), done.end(),
              [](const RaoCaseResult& x, const RaoCaseResult& y) { return x.c.index < y.c.index; });
    for (const auto& r : done) {
      bool missing = false;
      const Dof dofs[3] = {Dof::kHeave, Dof::kPitch, Dof::kRoll};
      for (int d = 0; d < 3; ++d)
        missing = missing || (reference->has(dofs[d]) && !r.reference.amp[d]);
      if (!missing) continue;
      if (n_out < 12) list += (n_out ? ", " : "") + std::to_string(r.c.index);
      ++n_out;
    }
    if (n_out > 0) {
      const auto range = reference->omega_range(reference->has(Dof::kHeave)   ? Dof::kHeave
                                                : reference->has(Dof::kPitch) ? Dof::kPitch
                                                                              : Dof::kRoll);
      char b[200];
      std::snprintf(b, sizeof b,
                    "%d case(s) outside the reference table's ω range (%.4g to %.4g rad/s) get no "
                    "reference value (never extrapolated): case ",
                    n_out, range.first, range.second);
      note(b + list + (n_out > 12 ? ", …" : ""));
    }
  }

  if (!experiment.empty()) {
    // points are drawn only where they are; say which fall outside every case of the sweep
    int outside = 0;
    for (const auto& p : experiment) {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& r : results)
        if (std::abs(r.c.fn - p.fn) < 1e-6 && std::abs(r.c.heading_deg - p.heading_deg) < 1e-6) {
          lo = std::min(lo, r.c.lambda_over_l);
          hi = std::max(hi, r.c.lambda_over_l);
        }
      if (!(p.lambda_over_l >= lo && p.lambda_over_l <= hi)) ++outside;
    }
    if (outside > 0)
      note(std::to_string(outside) + " of " + std::to_string(experiment.size()) +
           " points of --reference " + a.str("reference") +
           " lie outside the sweep's Fn, heading and λ/L: drawn where a case exists, never "
           "compared by extrapolation");
  }
  nlohmann::json run = {{"seaway_version", SEAWAY_VERSION},
                        {"hull", hull_name},
                        {"length_m", L},
                        {"particulars",
                         {{"L_m", particulars->length_m},
                          {"B_m", particulars->breadth_m},
                          {"T_m", particulars->draught_m},
                          {"CB", particulars->block_coefficient}}},
                        {"fn", fns},
                        {"heading_deg", headings},
                        {"lambda_over_l", lols},
                        {"steepness", steep},
                        {"physics", !a.flag_set("no-physics")},
                        {"reference", a.given("reference") ? a.str("reference") : ""},
                        {"cases_total", index},
                        {"hydrodynamics", hydro_label}};
  if (a.given("shard")) {
    run["shard"] = a.str("shard");
    run["cases_in_shard"] = results.size();
  }
  if (!notes.empty()) run["notes"] = notes;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sig != 0) {
    run["incomplete"] = true;
    run["cases_planned"] = results.size();
    std::fprintf(stderr, "seaway: rao: interrupted (signal %d): writing the %zu cases done\n", sig,
                 done.size());
    finish(out, done, run, a.flag_set("json"), tolerance, wall, experiment);
    exit_interrupted(sig);
  }
  return finish(out, results, run, a.flag_set("json"), tolerance, wall, experiment);
}

}  // namespace seaway::apps
