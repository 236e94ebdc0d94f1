#include "config/hydrodb/loader.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>

#include "buoyancy/hydrostatics.h"
#include "config/hydrodb/cache.h"
#include "config/hydrodb/isolated_read.h"
#include "config/hydrodb/wamit.h"
#include "core/error.h"
#include "hydro/strip_theory.h"
#include "ocean/constants.h"

namespace seaway::config {

Eigen::Vector3d reference_offset(const buoyancy::Hull& hull) {
  const auto& hs = hull.hydrodynamics;
  Eigen::Vector3d p_H = hull.cg_H;
  if (hs.reference_point_H) {
    p_H = *hs.reference_point_H;
  } else if (hull.design_draft_m) {
    p_H.z() = *hull.design_draft_m;
  }
  Eigen::Vector3d d = p_H - hull.cg_H;
  // below a micrometre is round-off of the mesh centroid (G under B at the level draft)
  for (int i = 0; i < 3; ++i)
    if (std::abs(d[i]) < 1e-6) d[i] = 0.0;
  return d;
}

void check_against_hull(hydro::Database& db, const buoyancy::Hull& hull) {
  if (!db.has_hydrostatic_stiffness || !(hull.mass_kg > 0)) return;
  buoyancy::Hydrostatics h;
  try {
    h = buoyancy::solve_equilibrium(hull.mesh_H, hull.mass_kg, hull.cg_H, hull.water_density_kg_m3,
                                    db.gravity_m_s2)
            .hydrostatics;
  } catch (const Error&) {
    return;  // a hull that does not float gets its own message where it is used
  }
  const double rg = hull.water_density_kg_m3 * db.gravity_m_s2;
  const Matrix6d& c = db.hydrostatic_stiffness;
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  // C33 = ρ g A_wp (WAMIT User Manual v7 eq. 3.3): the waterplane the data were computed for
  const double awp_db = c(2, 2) / rg, awp = h.waterplane_area_m2;
  if (c(2, 2) != 0.0 && std::abs(awp_db - awp) > kHullCheckTolerance * awp)
    db.warnings.push_back(db.source + ": does not match the hull " + hull.source +
                          ": its heave stiffness C33 implies a waterplane area of " + num(awp_db) +
                          " m2, the hull floats with " + num(awp) + " m2 (more than " +
                          num(100 * kHullCheckTolerance) +
                          "% apart): a database for another hull, draft or ULEN?");
  // C44, C55 about G = ρ g ∇ GM_T, ρ g ∇ GM_L (the displacement times the metacentric
  // height), compared on the scale of ρ g I_T, ρ g I_L so that a small GM does not mislead
  const char* name[2] = {"roll", "pitch"};
  const double hull_c[2] = {h.stiffness(3, 3), h.stiffness(4, 4)};
  const double scale[2] = {rg * h.i_t_m4, rg * h.i_l_m4};
  for (int k = 0; k < 2; ++k) {
    const double cdb = c(3 + k, 3 + k);
    if (cdb == 0.0) continue;  // not in the file (e.g. a heave-only .hst)
    if (std::abs(cdb - hull_c[k]) > kHullCheckTolerance * scale[k])
      db.warnings.push_back(
          db.source + ": does not match the hull " + hull.source + ": its " + name[k] +
          " stiffness C" + std::to_string(44 + 11 * k) + " about G is " + num(cdb) +
          " N m/rad, the hull's (displacement " + num(h.displacement_kg) + " kg) " +
          num(hull_c[k]) +
          " N m/rad: a database for another hull, draft, ULEN or reference point?");
  }
}

hydro::StripTheoryOptions strip_theory_options(const buoyancy::Hull& hull, double g) {
  const buoyancy::StripTheorySettings& s = hull.hydrodynamics.strip_theory;
  hydro::StripTheoryOptions o;
  o.stations = s.stations;
  o.panels = s.panels;
  o.gravity_m_s2 = g;
  o.viscous_roll_damping = s.viscous_roll_damping;
  o.roll_amplitude_rad = ocean::deg_to_rad(s.roll_amplitude_deg);
  if (!s.speeds_m_s.empty()) {
    o.speeds_m_s = s.speeds_m_s;
    o.froude_numbers.clear();
  } else {
    o.froude_numbers =
        s.froude_numbers.empty() ? std::vector<double>{0.0, 0.1, 0.2, 0.3} : s.froude_numbers;
  }
  if (s.headings_deg.empty()) {
    for (int i = 0; i <= 12; ++i) o.headings_rad.push_back(M_PI * i / 12.0);
  } else {
    for (double h : s.headings_deg) o.headings_rad.push_back(ocean::deg_to_rad(h));
  }
  // the length that sets the frequencies: the hull's length overall (bounding box)
  const double L = hull.extent_m().x();
  const int n = s.wave_omegas_rad_s.empty() ? s.frequencies : int(s.wave_omegas_rad_s.size());
  double w_lo = 0.0, w_hi = 0.0;
  if (!s.wave_omegas_rad_s.empty()) {
    w_lo = s.wave_omegas_rad_s.front();
    w_hi = s.wave_omegas_rad_s.back();
  } else if (s.omega_range_rad_s) {
    w_lo = s.omega_range_rad_s->first;
    w_hi = s.omega_range_rad_s->second;
  } else {
    // deep water ω = √(2π g / λ): λ/L 6 to 0.25 covers the RAO range λ/L 0.3–5 with margin
    w_lo = std::sqrt(2.0 * M_PI * g / (6.0 * L));
    w_hi = std::sqrt(2.0 * M_PI * g / (0.25 * L));
    // and the natural periods of heave, roll and pitch, ω_n = √(C / (M + A)) with the usual
    // added-mass orders A33 ≈ m, A44 ≈ 0.2 I44, A55 ≈ I55 (Journée & Massie 2001 ch. 6), from
    // the hydrostatics at the calm-water equilibrium; a hull that does not float is left to
    // strip theory's own message
    try {
      const auto eq = buoyancy::solve_equilibrium(hull.mesh_H, hull.mass_kg, hull.cg_H,
                                                  hull.water_density_kg_m3, g);
      const auto& h = eq.hydrostatics;
      const double m = hull.mass_kg, rg = hull.water_density_kg_m3 * g;
      const double c33 = rg * h.waterplane_area_m2;
      const double c44 = rg * h.volume_m3 * h.gm_t_m, c55 = rg * h.volume_m3 * h.gm_l_m;
      const double i44 = m * hull.gyradius_m.x() * hull.gyradius_m.x();
      const double i55 = m * hull.gyradius_m.y() * hull.gyradius_m.y();
      for (double wn : {std::sqrt(c33 / (2.0 * m)), c44 > 0 ? std::sqrt(c44 / (1.2 * i44)) : 0.0,
                        std::sqrt(c55 / (2.0 * i55))}) {
        if (!(wn > 0.0) || !std::isfinite(wn)) continue;
        w_lo = std::min(w_lo, 0.7 * wn);
        w_hi = std::max(w_hi, 1.5 * wn);
      }
    } catch (const Error&) {
    }
  }
  if (!(w_hi > w_lo))
    throw Error(hull.source +
                ": hydrodynamics.strip_theory.omega_range_rad_s: max must exceed min");
  // wave-frequency axis (excitation) uniform in ω; the radiation axis ω_e spans what the
  // encounter reaches: down to half the lowest wave frequency (following seas, the kernel's
  // low end) and up to ω + ω² U/g in head seas at the highest speed
  double u_max = 0.0;
  for (double u : o.speeds_m_s) u_max = std::max(u_max, u);
  for (double fn : o.froude_numbers) u_max = std::max(u_max, fn * std::sqrt(g * L));
  const double we_lo = 0.5 * w_lo, we_hi = w_hi + w_hi * w_hi * u_max / g;
  for (int i = 0; i < n; ++i) {
    o.wave_omegas_rad_s.push_back(s.wave_omegas_rad_s.empty() ? w_lo + (w_hi - w_lo) * i / (n - 1)
                                                              : s.wave_omegas_rad_s[i]);
    o.omegas_rad_s.push_back(we_lo + (we_hi - we_lo) * i / (n - 1));
  }
  return o;
}

hydro::PanelMethodOptions panel_method_options(const buoyancy::Hull& hull, double g) {
  const buoyancy::PanelMethodSettings& s = hull.hydrodynamics.panel_method;
  hydro::PanelMethodOptions o;
  o.gravity_m_s2 = g;
  o.density_kg_m3 = hull.water_density_kg_m3;
  o.max_panel_m = s.max_panel_m;
  o.lid = s.lid;
  o.lid_panel_m = s.lid_panel_m;
  // finite depth: the seabed in the Green function, the incident wave and the mean drift
  o.depth_m = s.depth_m > 0.0 ? s.depth_m : 0.0;
  o.symmetry = s.symmetry == "none"             ? hydro::PanelSymmetry::kNone
               : s.symmetry == "port_starboard" ? hydro::PanelSymmetry::kPortStarboard
               : s.symmetry == "fore_aft"       ? hydro::PanelSymmetry::kForeAft
               : s.symmetry == "both"           ? hydro::PanelSymmetry::kBoth
                                                : hydro::PanelSymmetry::kAuto;
  if (s.headings_deg.empty()) {
    for (int i = 0; i <= 12; ++i) o.headings_rad.push_back(M_PI * i / 12.0);
  } else {
    for (double h : s.headings_deg) o.headings_rad.push_back(ocean::deg_to_rad(h));
  }
  double w_lo = 0.0, w_hi = 0.0;
  if (s.omega_range_rad_s) {
    w_lo = s.omega_range_rad_s->first;
    w_hi = s.omega_range_rad_s->second;
  } else {
    // the same range as strip_theory_options at zero speed (λ/L 6 to 0.25 and 0.7–1.5× the
    // natural frequencies with the usual added-mass orders)
    buoyancy::Hull h0 = hull;
    h0.hydrodynamics.strip_theory = {};
    h0.hydrodynamics.strip_theory.froude_numbers = {0.0};
    h0.hydrodynamics.strip_theory.frequencies = 2;
    const hydro::StripTheoryOptions so = strip_theory_options(h0, g);
    w_lo = so.wave_omegas_rad_s.front();
    w_hi = so.wave_omegas_rad_s.back();
  }
  const int n = s.frequencies;
  for (int i = 0; i < n; ++i) o.omegas_rad_s.push_back(w_lo + (w_hi - w_lo) * i / (n - 1));
  return o;
}

std::optional<hydro::Database> load_hydrodynamics(const buoyancy::Hull& hull) {
  std::optional<hydro::Database> db = load_hydrodynamics(
      hull, default_cache_dir(),
      [](const std::string& n) { std::fprintf(stderr, "seaway: note: %s\n", n.c_str()); });
  // what the source lacks (no excitation, a missing part, an assumed reference point…) is
  // said by every command that loads the database, on stderr
  if (db)
    for (const auto& w : db->warnings) std::fprintf(stderr, "seaway: warning: %s\n", w.c_str());
  return db;
}

std::shared_ptr<const hydro::Database> shared_hydrodynamics(const buoyancy::Hull& hull) {
  if (hull.hydrodynamics.kind == buoyancy::HydrodynamicsSpec::Kind::kNone) return nullptr;
  // every input of load_hydrodynamics that differs between hulls of one file: the spec, and
  // the mass properties a load aboard changes (G is the database's reference point)
  std::ostringstream key;
  key.precision(17);
  const auto& hs = hull.hydrodynamics;
  key << hull.source << '|' << int(hs.kind) << '|' << hs.body << '|';
  if (hs.reference_point_H)
    key << hs.reference_point_H->x() << ',' << hs.reference_point_H->y() << ','
        << hs.reference_point_H->z();
  key << '|' << hull.hydrodynamics.file << '|' << hull.hydrodynamics.ulen_m << '|' << hs.wamit_x_aft
      << hs.wamit_y_starboard << hs.wamit_i_radiating << hs.wamit_heading_from << '|'
      << hull.hydrodynamics.strip_theory_json << '|' << hull.hydrodynamics.panel_method_json << '|'
      << hull.mass_kg << '|' << hull.cg_H.x() << ',' << hull.cg_H.y() << ',' << hull.cg_H.z() << '|'
      << hull.water_density_kg_m3;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const hydro::Database>> memo;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = memo.find(key.str());
  if (it != memo.end()) return it->second;
  std::optional<hydro::Database> db = load_hydrodynamics(hull);
  std::shared_ptr<const hydro::Database> out =
      db ? std::make_shared<const hydro::Database>(std::move(*db)) : nullptr;
  memo.emplace(key.str(), out);
  return out;
}

std::optional<hydro::Database> load_hydrodynamics(
    const buoyancy::Hull& hull, const std::filesystem::path& cache_dir,
    const std::function<void(const std::string&)>& note) {
  using K = buoyancy::HydrodynamicsSpec::Kind;
  const auto& hs = hull.hydrodynamics;
  if (hs.kind == K::kNone) return std::nullopt;
  hydro::Database db;
  try {
    switch (hs.kind) {
      case K::kWamit: {
        WamitOptions o;
        o.ulen_m = hs.ulen_m;
        o.density_kg_m3 = hull.water_density_kg_m3;
        o.conventions.x_aft = hs.wamit_x_aft;
        o.conventions.y_starboard = hs.wamit_y_starboard;
        o.conventions.i_radiating = hs.wamit_i_radiating;
        o.conventions.heading_from = hs.wamit_heading_from;
        db = read_wamit(hs.file, o);
        break;
      }
      case K::kCapytaine:  // in a child process: libnetcdf/libhdf5 can crash on a corrupted file
        db = read_capytaine_isolated(hs.file);
        break;
      case K::kBemio:
        db = read_bemio_isolated(hs.file, hs.body);
        break;
      case K::kStripTheory: {
        // computed about G in body axes already: no reference-point transform
        const hydro::StripTheoryOptions o = strip_theory_options(hull, 9.81);
        db = cached_database(
            hull, o, cache_dir, [&] { return hydro::strip_theory(hull, o); }, note);
        hydro::validate(db, hull.source + ": hydrodynamics.strip_theory");
        // not stored in the cache: said for the hull as it is now
        for (auto& w : hydro::strip_theory_validity(hull, o)) db.warnings.push_back(std::move(w));
        return db;
      }
      case K::kPanelMethod: {
        // computed about G in body axes already: no reference-point transform
        const hydro::PanelMethodOptions o = panel_method_options(hull, 9.81);
        db = cached_database(
            hull, o, cache_dir, [&] { return hydro::panel_method(hull, o); }, note);
        hydro::validate(db, hull.source + ": hydrodynamics.panel_method");
        return db;
      }
      case K::kNone:
        break;
    }
  } catch (const Error& e) {
    // (the solvers' own errors already name the hull's file: not twice)
    const std::string m = e.what();
    throw Error(m.rfind(hull.source + ":", 0) == 0 ? m : hull.source + ": " + m);
  }
  if (!hs.reference_point_H) {
    // no importer can read the reference point from its files: the default is a guess, and a
    // wrong one moves the coupled and rotational coefficients (A44 by ρ∇·d² and more), so say it
    Eigen::Vector3d p = hull.cg_H + reference_offset(hull);
    for (int i = 0; i < 3; ++i)
      if (std::abs(p[i]) < 1e-6) p[i] = 0.0;  // round-off of the mesh centroid
    char b[160];
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g) m in the hull frame", p.x(), p.y(), p.z());
    db.warnings.push_back(
        hull.source + ": hydrodynamics.reference_point_m: not given, and " + hs.file +
        " does not say the point its data refer to: taken as " + b +
        (hull.design_draft_m ? " (the design waterline above G)" : " (G)") +
        "; give reference_point_m (the WAMIT body origin / rotation centre), or the rotational "
        "and coupled coefficients are wrong by the offset");
  }
  hydro::transform_to_g(db, reference_offset(hull));
  hydro::validate(db, hs.file);
  check_against_hull(db, hull);
  return db;
}

}  // namespace seaway::config
