#include "sim/scenario_world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "buoyancy/hydrostatics.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "ocean/constants.h"
#include "ocean/dispersion.h"
#include "sim/restraint.h"

namespace seaway::sim {

std::shared_ptr<const ocean::WaveField> scenario_wave_field(const Scenario& s) {
  if (s.sea.type == ocean::SeaType::kList && s.sea.waves.empty()) {
    ocean::WaveFieldOptions o;
    o.depth_m = s.sea.depth_m;
    o.density_kg_m3 = s.sea.density_kg_m3;
    return std::make_shared<ocean::WaveField>(std::vector<ocean::WaveComponent>{}, o);
  }
  try {
    return std::make_shared<ocean::WaveField>(ocean::build_wave_field(s.sea));
  } catch (const Error& e) {
    throw Error(s.file + ": world.sea: " + e.what());
  }
}

Pose initial_pose(const VesselSpec& v, double rho, double g) {
  const buoyancy::Hull& h = v.unloaded_hull ? *v.unloaded_hull : *v.hull;
  buoyancy::EquilibriumOptions eo;
  eo.free_heel = v.heel_rad == 0.0;
  eo.free_trim = v.trim_rad == 0.0;
  buoyancy::FloatingAttitude a0;
  a0.heel_rad = v.heel_rad;
  a0.trim_rad = v.trim_rad;
  a0.draft_m = h.design_draft_m.value_or(0.5 * h.extent_m().z());
  const auto eq = buoyancy::solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, rho, g, eo, a0);
  const Eigen::Isometry3d T = buoyancy::attitude_pose(eq.hydrostatics.attitude);
  // compass heading ψ (clockwise from north) → yaw about z up from east: π/2 − ψ
  const Eigen::Matrix3d Rz = ocean::heading_rotation(v.heading_rad);
  Pose p;
  p.R_WB = Rz * T.linear();
  const Eigen::Vector3d g_W = T * h.cg_H;  // G with the hull heading east at the origin
  p.p_WB = Rz * Eigen::Vector3d(0, 0, g_W.z() + v.heave_m) + Eigen::Vector3d(v.x_m, v.y_m, 0.0);
  // loaded: G' = G + R_WB (G'_H − G_H)
  if (v.unloaded_hull) p.p_WB += p.R_WB * (v.hull->cg_H - h.cg_H);
  return p;
}

std::vector<std::string> time_step_warnings(const Scenario& s) {
  return time_step_warnings(s, *scenario_wave_field(s));
}

std::vector<std::string> time_step_warnings(const Scenario& s, const ocean::WaveField& sea) {
  std::vector<std::string> out;
  const double dt = s.time_step_s;
  const ocean::WaveField* const field = &sea;
  const double rho = field->options().density_kg_m3, g = 9.81;
  char line[512];
  for (const auto& v : s.vessels) {
    const buoyancy::Hull& h = *v.hull;
    // undamped natural periods at the calm-water equilibrium (none if the hull sinks)
    try {
      buoyancy::FloatingAttitude a0;
      a0.draft_m = h.design_draft_m.value_or(0.5 * h.extent_m().z());
      const auto eq = buoyancy::solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, rho, g, {}, a0);
      const Eigen::Matrix<double, 6, 6> M = h.mass_matrix() + h.added_mass;
      const Eigen::Matrix<double, 6, 6>& C = eq.hydrostatics.stiffness;
      const char* names[6] = {"", "", "heave", "roll", "pitch", ""};
      for (int j : {2, 3, 4}) {
        if (!(C(j, j) > 0.0) || !(M(j, j) > 0.0)) continue;  // unstable or free: no period
        const double T = ocean::kTwoPi * std::sqrt(M(j, j) / C(j, j));
        if (T / dt >= kMinSubstepsPerPeriod) continue;
        std::snprintf(line, sizeof line,
                      "%s: time_step_s %g s: only %.1f steps per %s period %.3g s of vessel '%s' "
                      "(at least %.0f resolve it)",
                      s.file.c_str(), dt, T / dt, names[j], T, v.name.c_str(),
                      kMinSubstepsPerPeriod);
        out.emplace_back(line);
      }
    } catch (const std::exception&) {
      // a hull that cannot float has no natural periods; the run reports its sinking
    }
    // the shortest wave, met head on at the initial speed: ω_e = ω + k U
    double we_max = 0.0;
    for (const auto& c : field->components())
      if (c.amplitude_m > 0.0)
        we_max = std::max(we_max, c.omega_rad_s + c.k_rad_m * std::abs(v.speed_m_s));
    if (we_max > 0.0) {
      const double T = ocean::kTwoPi / we_max;
      if (T / dt < kMinSubstepsPerPeriod) {
        std::snprintf(line, sizeof line,
                      "%s: time_step_s %g s: only %.1f steps per period %.3g s of the sea's "
                      "shortest wave as vessel '%s' meets it (at least %.0f resolve it)",
                      s.file.c_str(), dt, T / dt, T, v.name.c_str(), kMinSubstepsPerPeriod);
        out.emplace_back(line);
      }
    }
  }
  return out;
}

namespace {
bool is_deep(double depth_m) { return !(depth_m > 0.0) || !std::isfinite(depth_m); }
// the lowest frequency of a database's axes (where the depth matters most: kh smallest); ∞ none
double lowest_omega(const hydro::Database& db) {
  double w = std::numeric_limits<double>::infinity();
  if (!db.omegas_rad_s.empty()) w = std::min(w, db.omegas_rad_s.front());
  if (!db.excitation_omegas_rad_s.empty()) w = std::min(w, db.excitation_omegas_rad_s.front());
  return w;
}
}  // namespace

double database_depth_mismatch(const hydro::Database& db, double sea_depth_m) {
  const double w = lowest_omega(db);
  if (!(w > 0.0) || !std::isfinite(w)) return 0.0;
  const double g = db.gravity_m_s2;
  const double h_db = is_deep(db.depth_m) ? ocean::kDeepWater : db.depth_m;
  const double h_sea = is_deep(sea_depth_m) ? ocean::kDeepWater : sea_depth_m;
  if (h_db == h_sea) return 0.0;
  // ω² = g k tanh kh (ocean/dispersion.h) at each depth
  return std::abs(ocean::wavenumber(w, h_sea, g) / ocean::wavenumber(w, h_db, g) - 1.0);
}

std::string database_depth_warning(const hydro::Database& db, double sea_depth_m,
                                   const std::string& vessel) {
  const double d = database_depth_mismatch(db, sea_depth_m);
  if (!(d > kDepthMismatch)) return {};
  auto depth = [](double h) {
    if (is_deep(h)) return std::string("deep water");
    char b[64];
    std::snprintf(b, sizeof b, "%g m deep", h);
    return std::string(b);
  };
  char line[768];
  std::snprintf(line, sizeof line,
                "vessel '%s': its hydrodynamic database (%s) is for %s and the sea is %s: at the "
                "database's lowest frequency, %.3g rad/s, the wave number differs by %.0f %%; its "
                "radiation, excitation and drift stay those of its own depth (a computed database "
                "takes its depth from hydrodynamics.panel_method.depth_m, an imported one from its "
                "file)",
                vessel.c_str(), db.label.c_str(), depth(db.depth_m).c_str(),
                depth(sea_depth_m).c_str(), lowest_omega(db), 100.0 * d);
  return line;
}

std::vector<std::string> database_depth_warnings(const Scenario& s) {
  std::vector<std::string> out;
  for (const auto* list : {&s.vessels, &s.traffic})
    for (const VesselSpec& v : *list) {
      if (!v.database) continue;
      std::string w = database_depth_warning(*v.database, s.sea.depth_m, v.name);
      if (!w.empty()) out.push_back(std::move(w));
    }
  return out;
}

engine::WorldOptions scenario_world_options(const Scenario& s, ThreadPool* pool) {
  engine::WorldOptions wo;
  wo.substep_s = s.time_step_s;
  wo.added_mass_coriolis = s.added_mass_coriolis;
  wo.current_W = s.current_W;
  if (s.wind) wo.wind = std::make_shared<const ocean::WindField>(*s.wind);
  wo.database_pressure_drag = s.database_pressure_drag;
  wo.pool = pool;
  return wo;
}

ScenarioWorld::ScenarioWorld(const Scenario& s, std::shared_ptr<const ocean::WaveField> field,
                             ThreadPool* pool)
    : field_(field ? std::move(field) : scenario_wave_field(s)),
      world_(std::make_unique<engine::World>(field_, scenario_world_options(s, pool))) {
  helms_.reserve(s.vessels.size());
  for (const VesselSpec& v : s.vessels) add_vessel(v);
}

int ScenarioWorld::add_vessel(const VesselSpec& v) {
  SEAWAY_CHECK(v.hull != nullptr, "a vessel spec has a hull");
  const double rho = field_->options().density_kg_m3, g = world_->model().options.gravity_m_s2;
  Start st;
  st.pose = initial_pose(v, rho, g);
  // speed_m_s is through the water: over ground the vessel also moves with the current
  st.twist.v_WB =
      st.pose.R_WB * Eigen::Vector3d(v.speed_m_s, 0, 0) + world_->model().options.current_W;
  hulls_.push_back(v.hull);
  const int vi = world_->add_vessel(*v.hull, v.actuators, v.database, v.name, st.pose, st.twist);
  if (v.restraint.enabled) {
    // a carriage at the initial pose and speed along the initial heading, pulling with the
    // calm-water resistance at that speed (sim/restraint.h)
    Carriage car;
    car.p0_W = st.pose.p_WB;
    car.yaw_rad = ocean::compass_to_yaw(v.heading_rad);
    car.speed_m_s = v.speed_m_s;
    car.tow_force_N = calm_water_tow_force(*v.hull, st.pose, v.speed_m_s, field_->options());
    // with a database at speed the yaw spring also holds the radiation's destabilising yaw
    // moment (sim/towing_tank.h, speed_yaw_stiffness); the linear metrics add the same
    Restraint rs = soft_restraint(*v.hull, v.restraint.period_s, v.restraint.damping_ratio);
    rs.stiffness(5) += speed_yaw_stiffness(v.database.get(), v.speed_m_s);
    world_->set_external_wrench(vi, restraint_wrench(rs, car));
  }
  if (v.fixed) world_->set_fixed(vi, true);
  helms_.emplace_back(v.controls, v.schedule, v.manoeuvre, ocean::compass_heading_of(st.pose.R_WB));
  // already under way: the actuators at the helm's first command
  world_->set_controls_settled(vi, helms_.back().settle(world_->time()));
  starts_.push_back(st);
  return vi;
}

void ScenarioWorld::step() {
  helm_command(*world_, helms_);  // schedule, pilot or the person at the helm → controls
  world_->step();
  helm_observe(*world_, helms_);
}

}  // namespace seaway::sim
