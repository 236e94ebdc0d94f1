#include "apps/drive_sim.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "buoyancy/encounter.h"
#include "config/hull_json.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "ocean/constants.h"
#include "sim/runner.h"

namespace seaway::apps {

namespace {

std::string hull_key(const buoyancy::Hull& h) { return h.name + "|" + h.source; }

// radius of the horizontal bounding circle of a hull about G [m]
double plan_radius(const buoyancy::Hull& h) {
  const Eigen::Vector3d e = h.extent_m();
  return 0.5 * std::hypot(e.x(), e.y());
}

}  // namespace

std::string telemetry_csv_header() {
  return "t_s,x_m,y_m,speed_m_s,heading_deg,rudder_cmd_deg,rudder_deg,shaft_rpm_cmd,shaft_rpm,"
         "encounter_rad_s,heave_m,roll_deg,pitch_deg,ghost_heave_m,ghost_roll_deg,"
         "ghost_pitch_deg,vessel,pitch_ratio_cmd,pitch_ratio,thrust_kN,wind_m_s,wind_from_deg,"
         "current_m_s,current_to_deg\n";
}

std::string telemetry_csv_row(const TelemetrySample& s) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%.4f,%.3f,%.3f,%.4f,%.3f,%.3f,%.3f,%.2f,%.2f,%.5f,%.5f,%.4f,%.4f,%.5f,%.4f,%.4f,"
                "%s,%.4f,%.4f,%.3f,%.3f,%.2f,%.4f,%.2f\n",
                s.t_s, s.x_m, s.y_m, s.speed_m_s, s.heading_deg, s.rudder_cmd_deg, s.rudder_deg,
                s.shaft_rpm_cmd, s.shaft_rpm, s.encounter_rad_s, s.heave_m, s.roll_deg, s.pitch_deg,
                s.ghost_heave_m, s.ghost_roll_deg, s.ghost_pitch_deg, s.vessel.c_str(),
                s.pitch_ratio_cmd, s.pitch_ratio, s.thrust_kn, s.wind_m_s, s.wind_from_deg,
                s.current_m_s, s.current_to_deg);
  return buf;
}

DriveSim::DriveSim(const DriveOptions& opts)
    : DriveSim(load_app_scenario(opts.scenario, opts.sea_file, opts.heading_deg)) {}

DriveSim::DriveSim(const sim::Scenario& scenario) : scenario_(scenario) {
  spec_ = scenario_.sea;
  field_ = sim::scenario_wave_field(scenario_);
  rho_ = field_->options().density_kg_m3;
  g_ = engine::WorldOptions{}.gravity_m_s2;
  for (const sim::VesselSpec& v : scenario_.traffic)
    traffic_.push_back(
        {v.name, v.hull, v.database, Eigen::Vector2d(v.x_m, v.y_m), v.heading_rad, v.speed_m_s});
  reset();
}

void DriveSim::add_vessel(const sim::VesselSpec& spec, bool spawned) {
  sw_->add_vessel(spec);  // pose, speed, database, restraint, helm settled: as seaway run
  Vessel v;
  v.name = spec.name;
  v.hull = spec.hull;
  v.actuators = spec.actuators;
  v.database = spec.database;
  v.spawned = spawned;
  v.rest = rest_pose(*spec.hull, rho_, g_);
  const ocean::Attitude a_rest =
      ocean::attitude_of(ocean::heading_rotation(spec.heading_rad) * v.rest.R_att);
  v.rest_roll = a_rest.roll_rad;
  v.rest_pitch = a_rest.pitch_rad;
  vessels_.push_back(std::move(v));
}

void DriveSim::reset() {
  // the one scenario → World builder, on the sea drive shows (the scenario's, or the one set
  // live); the physics vessels of the scenario, spawned ones dropped
  sim::Scenario s = scenario_;
  s.vessels.clear();
  auto sw = std::make_unique<sim::ScenarioWorld>(s, field_);
  sw_.swap(sw);  // the old world goes before the spawned hulls it refers to
  sw.reset();
  vessels_.clear();
  for (auto& [key, e] : rao_) e.linear_since_s = -1e300;  // time restarts: no blend across it
  spawn_count_ = 0;
  for (const sim::VesselSpec& v : scenario_.vessels) add_vessel(v, false);
  selected_ = 0;
}

void DriveSim::step(int n) {
  for (int k = 0; k < n; ++k) sw_->step();  // the helm stage around the step, as in seaway run
  for (auto& [key, e] : rao_)
    (void)rao_for(e.hull, e.database);  // a linear model that arrived blends in now
}

double DriveSim::time() const { return sw_->world().time(); }

void DriveSim::select(std::size_t i) {
  if (i >= vessels_.size()) throw Error("drive: no vessel " + std::to_string(i));
  selected_ = i;
}

void DriveSim::select_next(int direction) {
  const long n = static_cast<long>(vessels_.size());
  selected_ = static_cast<std::size_t>(((long(selected_) + direction) % n + n) % n);
}

std::size_t DriveSim::spawn(const std::string& hull_name) {
  // the design as every reader gives it: hull, actuators and hydrodynamic database
  engine::VesselDesign design = config::load_vessel(hull_name);
  auto hull = std::make_shared<const buoyancy::Hull>(std::move(design.hull));
  const engine::VesselTelemetry s = sw_->world().state(int(selected_));
  const double psi = ocean::compass_heading_of(s.pose.R_WB);
  const double r_new = plan_radius(*hull), r_sel = plan_radius(*sel().hull);
  const double gap =
      std::max(20.0, 0.25 * std::max(hull->extent_m().x(), sel().hull->extent_m().x()));
  // what occupies the sea now: physics vessels and traffic, as circles (centre, radius)
  std::vector<std::pair<Eigen::Vector2d, double>> taken;
  for (std::size_t i = 0; i < vessels_.size(); ++i)
    taken.push_back(
        {sw_->world().state(int(i)).pose.p_WB.head<2>(), plan_radius(*vessels_[i].hull)});
  for (const HullPose& p : traffic_poses()) taken.push_back({p.p_WH.head<2>(), 0.0});
  for (std::size_t i = 0; i < traffic_.size(); ++i)
    taken[vessels_.size() + i].second = plan_radius(*traffic_[i].hull);
  // candidates: abeam to starboard, to port, astern, ahead, then the quarters and bows, on
  // rings of growing range; the first whose circle keeps half a gap from everything wins
  const double rel[] = {-0.5 * M_PI,  0.5 * M_PI,  M_PI,         0.0,
                        -0.75 * M_PI, 0.75 * M_PI, -0.25 * M_PI, 0.25 * M_PI};
  std::optional<Eigen::Vector2d> spot;
  for (int ring = 0; ring < 8 && !spot; ++ring) {
    const double d = (r_sel + r_new + gap) * (1 + ring);
    for (double a : rel) {
      const double b = psi - a;  // body angle a (port +) → compass bearing psi − a
      const Eigen::Vector2d c =
          s.pose.p_WB.head<2>() + d * Eigen::Vector2d(std::sin(b), std::cos(b));
      bool clear = true;
      for (const auto& [p, r] : taken)
        if ((c - p).norm() < r + r_new + 0.5 * gap) clear = false;
      if (clear) {
        spot = c;
        break;
      }
    }
  }
  if (!spot) throw Error("drive: spawn: no clear spot near '" + sel().name + "'");
  sim::VesselSpec spec;
  std::string name;
  do {
    name = hull->name + "_" + std::to_string(++spawn_count_);
  } while (std::any_of(vessels_.begin(), vessels_.end(),
                       [&](const Vessel& v) { return v.name == name; }));
  spec.name = name;
  spec.hull = hull;
  spec.actuators = std::move(design.actuators);
  spec.database = std::move(design.database);
  if (spec.database) {  // said as the scenario reader says it of the scenario's own vessels
    const std::string w = sim::database_depth_warning(*spec.database, sw_->field().depth_m(), name);
    if (!w.empty()) std::fprintf(stderr, "seaway: warning: drive: spawn: %s\n", w.c_str());
  }
  spec.x_m = spot->x();
  spec.y_m = spot->y();
  spec.heading_rad = psi;
  add_vessel(spec, true);
  return vessels_.size() - 1;
}

void DriveSim::take_helm(const engine::Controls& c) {
  sw_->helms().at(selected_).take(c);
  sw_->world().set_controls(int(selected_), c);
}

double DriveSim::max_rpm() const {
  const auto& props = sel().actuators.propellers;
  return props.empty() ? 0.0 : props.front().max_rpm;
}
double DriveSim::max_rudder_rad() const {
  const auto& rudders = sel().actuators.rudders;
  return rudders.empty() ? 0.0 : rudders.front().max_angle_rad;
}
bool DriveSim::controllable_pitch() const {
  return sw_->world().actuators(int(selected_)).controllable_pitch();
}
double DriveSim::min_pitch_ratio() const {
  for (const auto& p : sel().actuators.propellers)
    if (p.controllable_pitch) return p.min_pitch_ratio;
  return 0.0;
}
double DriveSim::max_pitch_ratio() const {
  for (const auto& p : sel().actuators.propellers)
    if (p.controllable_pitch) return p.max_pitch_ratio;
  return 0.0;
}
double DriveSim::pitch_ratio_cmd() const {
  const double cmd = helm().controls().pitch_ratio;
  if (!std::isnan(cmd)) return cmd;
  const auto& props = sel().actuators.propellers;
  return props.empty() ? 0.0 : props.front().pitch_ratio;
}

void DriveSim::set_shaft_rpm(double rpm) {
  engine::Controls c = helm().controls();
  c.shaft_rpm = std::clamp(rpm, -0.5 * max_rpm(), max_rpm());
  take_helm(c);
}

void DriveSim::set_rudder_rad(double rad) {
  engine::Controls c = helm().controls();
  c.rudder_rad = std::clamp(rad, -max_rudder_rad(), max_rudder_rad());
  take_helm(c);
}

void DriveSim::set_pitch_ratio(double p_d) {
  if (!controllable_pitch()) return;
  engine::Controls c = helm().controls();
  c.pitch_ratio = std::clamp(p_d, min_pitch_ratio(), max_pitch_ratio());
  take_helm(c);
}

void DriveSim::set_sea(const ocean::SeaStateSpec& spec) {
  auto f = std::make_shared<const ocean::WaveField>(ocean::build_wave_field(spec));
  spec_ = spec;
  field_ = std::move(f);
  sw_->world().set_wave_field(field_);
  for (auto& [key, e] : rao_) {
    if (e.closed) e.closed->bind(*field_);
    if (e.linear) e.linear->bind(*field_);
  }
}

void DriveSim::set_wind(const ocean::WindSpec& wind) {
  if (!(std::isfinite(wind.speed_m_s) && wind.speed_m_s >= 0.0 && wind.speed_m_s <= 80.0) ||
      !std::isfinite(wind.from_rad))
    throw Error("drive: wind: speed must lie in [0, 80] m/s and the direction be finite");
  ocean::WindSpec w = wind;
  w.from_rad = std::fmod(std::fmod(w.from_rad, ocean::kTwoPi) + ocean::kTwoPi, ocean::kTwoPi);
  if (w.speed_m_s > 0.0) {
    scenario_.wind = w;
    sw_->world().set_wind(std::make_shared<const ocean::WindField>(w));
  } else {
    scenario_.wind.reset();
    sw_->world().set_wind(nullptr);
  }
}

void DriveSim::set_current(double speed_m_s, double to_rad) {
  if (!(std::isfinite(speed_m_s) && speed_m_s >= 0.0 && speed_m_s <= 10.0) ||
      !std::isfinite(to_rad))
    throw Error("drive: current: speed must lie in [0, 10] m/s and the direction be finite");
  // compass, where it flows to: east = sin, north = cos (as the scenario's world.current)
  scenario_.current_W =
      Eigen::Vector3d(speed_m_s * std::sin(to_rad), speed_m_s * std::cos(to_rad), 0);
  sw_->world().set_current(scenario_.current_W);
}

const RaoShip* DriveSim::rao_for(const std::shared_ptr<const buoyancy::Hull>& h,
                                 const std::shared_ptr<const hydro::Database>& db) const {
  const std::string key = hull_key(*h);
  auto it = rao_.find(key);
  if (it == rao_.end()) {
    RaoEntry e;
    e.hull = h;
    e.database = db;
    try {
      e.closed = std::make_unique<RaoShip>(*h, nullptr, rho_, g_, RaoModel::kClosedForm);
      e.closed->bind(*field_);
    } catch (const Error&) {
      e.closed.reset();  // the closed form does not fit this hull
    }
    // the linear model (heave, roll, pitch) takes about a second: built on its own thread,
    // serially, so neither the frame loop nor the ocean's use of the shared pool waits for it
    const double rho = rho_, g = g_;
    e.pending = std::async(std::launch::async, [h, db, rho, g]() -> std::unique_ptr<RaoShip> {
      try {
        return std::make_unique<RaoShip>(*h, db, rho, g, RaoModel::kLinear, false);
      } catch (const Error&) {
        return nullptr;  // keep the closed form
      }
    });
    it = rao_.emplace(key, std::move(e)).first;
  }
  RaoEntry& e = it->second;
  if (e.pending.valid() &&
      e.pending.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    e.linear = e.pending.get();
    if (e.linear) {
      e.linear->bind(*field_);
      e.linear_since_s = sw_->world().time();
    }
  }
  return e.linear ? e.linear.get() : e.closed.get();
}

engine::VesselTelemetry DriveSim::vessel_state(std::size_t i) const {
  return sw_->world().state(static_cast<int>(i));
}

HullPose DriveSim::vessel_pose(std::size_t i) const {
  const engine::VesselTelemetry s = sw_->world().state(static_cast<int>(i));
  return hull_pose(*vessels_.at(i).hull, s.pose.R_WB, s.pose.p_WB);
}

bool DriveSim::has_ghost() const { return rao_for(sel().hull, sel().database) != nullptr; }

RaoModel DriveSim::ghost_model() const {
  const RaoShip* r = rao_for(sel().hull, sel().database);
  return r ? r->model() : RaoModel::kClosedForm;
}

std::optional<buoyancy::RaoMotion> DriveSim::rao_motion(
    const std::shared_ptr<const buoyancy::Hull>& h,
    const std::shared_ptr<const hydro::Database>& db, const Eigen::Vector2d& xy, double heading_rad,
    double speed_m_s, double t) const {
  const RaoShip* r = rao_for(h, db);
  if (!r) return std::nullopt;
  buoyancy::RaoMotion m = r->motion(xy, heading_rad, speed_m_s, t);
  const RaoEntry& e = rao_.at(hull_key(*h));
  const double since = t - e.linear_since_s;
  if (r == e.linear.get() && e.closed && since < kGhostBlendSeconds) {
    // crossfade x = (1 − w) x_closed + w x_linear, w = 3s² − 2s³ (s = since / T_blend):
    // continuous, with zero slope at both ends, so the ghost neither steps nor kinks
    const double s = std::clamp(since / kGhostBlendSeconds, 0.0, 1.0), w = s * s * (3 - 2 * s);
    const buoyancy::RaoMotion c = e.closed->motion(xy, heading_rad, speed_m_s, t);
    for (std::size_t k = 0; k < m.x.size(); ++k) m.x[k] = (1 - w) * c.x[k] + w * m.x[k];
  }
  return m;
}

HullPose DriveSim::ghost_pose() const {
  const engine::VesselTelemetry s = ship_state();
  const double hdg = ocean::compass_heading_of(s.pose.R_WB);
  const double u = s.twist.v_WB.dot(s.pose.R_WB.col(0));
  const auto m =
      rao_motion(sel().hull, sel().database, s.pose.p_WB.head<2>(), hdg, u, world().time());
  if (!m) return hull_pose(*sel().hull, s.pose.R_WB, s.pose.p_WB);
  return rao_for(sel().hull, sel().database)->pose(*m, s.pose.p_WB.head<2>(), hdg);
}

std::vector<HullPose> DriveSim::traffic_poses() const {
  std::vector<HullPose> out;
  const double t = sw_->world().time();
  for (const TrafficShip& s : traffic_) {
    const Eigen::Vector2d d(std::sin(s.heading_rad), std::cos(s.heading_rad));
    const Eigen::Vector2d p = s.p0_m + s.speed_m_s * t * d;
    if (const auto m = rao_motion(s.hull, s.database, p, s.heading_rad, s.speed_m_s, t)) {
      out.push_back(rao_for(s.hull, s.database)->pose(*m, p, s.heading_rad));
    } else {  // no closed form: at rest, level
      const RestPose rp = rest_pose(*s.hull, rho_, g_);
      const Eigen::Matrix3d R = ocean::heading_rotation(s.heading_rad) * rp.R_att;
      out.push_back(hull_pose(*s.hull, R, Eigen::Vector3d(p.x(), p.y(), rp.z_G_m)));
    }
  }
  return out;
}

TelemetrySample DriveSim::sample(std::size_t i) const {
  const Vessel& v = vessels_.at(i);
  const engine::VesselTelemetry s = sw_->world().state(static_cast<int>(i));
  TelemetrySample o;
  o.t_s = sw_->world().time();
  o.vessel = v.name;
  o.x_m = s.pose.p_WB.x();
  o.y_m = s.pose.p_WB.y();
  o.speed_m_s = s.twist.v_WB.head<2>().norm();
  const double hdg = ocean::compass_heading_of(s.pose.R_WB);
  o.heading_deg = ocean::rad_to_deg(hdg);  // [0, 360)
  const engine::Controls& ctl = sw_->helms().at(i).controls();
  o.rudder_cmd_deg = ocean::rad_to_deg(ctl.rudder_rad);
  const engine::Actuators& act = sw_->world().actuators(static_cast<int>(i));
  if (!act.rudders().empty()) o.rudder_deg = ocean::rad_to_deg(act.rudders().front().angle_rad);
  o.shaft_rpm_cmd = ctl.shaft_rpm;
  if (!act.propellers().empty()) {
    o.shaft_rpm = act.propellers().front().rpm;
    o.pitch_ratio = act.propellers().front().pitch_ratio;
  }
  o.pitch_ratio_cmd = std::isnan(ctl.pitch_ratio) ? o.pitch_ratio : ctl.pitch_ratio;
  for (const auto& p : act.propellers()) o.thrust_kn += p.thrust_n / 1000.0;
  // ω_e = ω − k U cos μ of the largest component (buoyancy/encounter.h)
  const double u = s.twist.v_WB.dot(s.pose.R_WB.col(0));
  const ocean::WaveComponent* dom = nullptr;
  for (const ocean::WaveComponent& c : field_->components())
    if (!dom || c.amplitude_m > dom->amplitude_m) dom = &c;
  if (dom)
    o.encounter_rad_s = std::abs(buoyancy::encounter_frequency(
        dom->omega_rad_s, dom->k_rad_m, u, buoyancy::encounter_angle(hdg, dom->direction_rad)));
  if (const auto& w = sw_->world().model().options.wind) {
    o.wind_m_s = w->speed(o.t_s);
    o.wind_from_deg = ocean::rad_to_deg(w->spec().from_rad);
  }
  const Eigen::Vector3d& vc = sw_->world().model().options.current_W;
  o.current_m_s = vc.head<2>().norm();
  o.current_to_deg = o.current_m_s > 0.0 ? ocean::rad_to_deg(std::atan2(vc.x(), vc.y())) : 0.0;
  if (o.current_to_deg < 0.0) o.current_to_deg += 360.0;
  o.heave_m = s.pose.p_WB.z() - v.rest.z_G_m;
  const ocean::Attitude att = ocean::attitude_of(s.pose.R_WB);
  o.roll_deg = ocean::rad_to_deg(att.roll_rad - v.rest_roll);
  o.pitch_deg = ocean::rad_to_deg(att.pitch_rad - v.rest_pitch);
  if (const auto m = rao_motion(v.hull, v.database, s.pose.p_WB.head<2>(), hdg, u, o.t_s)) {
    o.ghost_heave_m = m->heave();
    o.ghost_roll_deg = ocean::rad_to_deg(m->roll());
    o.ghost_pitch_deg = ocean::rad_to_deg(m->pitch());
  }
  return o;
}

}  // namespace seaway::apps
