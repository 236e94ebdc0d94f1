#include "engine/actuators.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "engine/propeller.h"
#include "engine/rudder.h"

namespace seaway::engine {

namespace {
double approach(double x, double target, double max_step) {
  return x + std::clamp(target - x, -max_step, max_step);
}
constexpr double kShaftTimeConstantS = 4.0;  // first-order shaft response [s]
}  // namespace

Actuators::Actuators(const buoyancy::Hull& hull, const ActuatorSpecs& specs)
    : hull_(hull), specs_(specs) {
  props_.resize(specs.propellers.size());
  for (std::size_t i = 0; i < props_.size(); ++i)
    props_[i].pitch_ratio = specs.propellers[i].pitch_ratio;
  rudders_.resize(specs.rudders.size());
}

bool Actuators::controllable_pitch() const {
  for (const auto& p : specs_.propellers)
    if (p.controllable_pitch) return true;
  return false;
}

namespace {
// a P/D command for a propeller: CPP within its range; a fixed-pitch propeller keeps its pitch
double pitch_command(const PropellerSpec& spec, double cmd, double current) {
  if (!spec.controllable_pitch || std::isnan(cmd)) return current;
  return std::clamp(cmd, spec.min_pitch_ratio, spec.max_pitch_ratio);
}
}  // namespace

void Actuators::settle(const Controls& c) {
  for (std::size_t i = 0; i < props_.size(); ++i) {
    const auto& spec = specs_.propellers[i];
    const double max_rpm = spec.max_rpm > 0.0 ? spec.max_rpm : 1e9;
    props_[i].rpm = std::clamp(c.shaft_rpm, -max_rpm, max_rpm);
    props_[i].pitch_ratio = pitch_command(spec, c.pitch_ratio, props_[i].pitch_ratio);
  }
  for (std::size_t i = 0; i < rudders_.size(); ++i) {
    const auto& spec = specs_.rudders[i];
    rudders_[i].angle_rad = std::clamp(c.rudder_rad, -spec.max_angle_rad, spec.max_angle_rad);
  }
}

void Actuators::update(const Controls& c, double dt) {
  for (std::size_t i = 0; i < props_.size(); ++i) {
    const auto& spec = specs_.propellers[i];
    PropellerState& s = props_[i];
    const double max_rpm = spec.max_rpm > 0.0 ? spec.max_rpm : 1e9;
    const double target = std::clamp(c.shaft_rpm, -max_rpm, max_rpm);
    // first-order lag toward the command, limited by the shaft acceleration
    double step = (target - s.rpm) * (1.0 - std::exp(-dt / kShaftTimeConstantS));
    if (spec.rpm_rate > 0.0) step = std::clamp(step, -spec.rpm_rate * dt, spec.rpm_rate * dt);
    s.rpm += step;
    // controllable pitch: P/D toward the command at the propeller's pitch rate
    s.pitch_ratio = approach(s.pitch_ratio, pitch_command(spec, c.pitch_ratio, s.pitch_ratio),
                             spec.pitch_rate_per_s * dt);
  }
  for (std::size_t i = 0; i < rudders_.size(); ++i) {
    const auto& spec = specs_.rudders[i];
    const double target = std::clamp(c.rudder_rad, -spec.max_angle_rad, spec.max_angle_rad);
    rudders_[i].angle_rad = approach(rudders_[i].angle_rad, target, spec.rate_rad_s * dt);
  }
}

ActuatorForces Actuators::forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B,
                                 double rho) {
  ActuatorForces f;
  propeller_forces(v_B, w_B, rho, f);
  rudder_forces(v_B, w_B, rho, f);
  f.force_B = f.propeller_force_B + f.rudder_force_B;
  f.torque_B = f.propeller_torque_B + f.rudder_torque_B;
  return f;
}

void Actuators::propeller_forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double rho,
                                 ActuatorForces& f) {
  f.propeller_force_B.setZero();
  f.propeller_torque_B.setZero();
  const Eigen::Vector3d G = hull_.cg_H;
  for (std::size_t i = 0; i < props_.size(); ++i) {
    const auto& spec = specs_.propellers[i];
    PropellerState& s = props_[i];
    const Eigen::Vector3d r = spec.position_m - G;
    const double u = (v_B + w_B.cross(r)).x();  // speed through the water at the propeller
    const double va = (1.0 - spec.wake_fraction) * u;
    const double n = s.rpm / 60.0;  // [rev/s]
    const double D = spec.diameter_m;
    const BSeries b{s.pitch_ratio, spec.blade_area_ratio, spec.blades};
    if (std::abs(n) < 1e-6) {
      s.thrust_n = s.torque_nm = s.advance_ratio = s.kt = 0.0;
      continue;
    }
    const double J = va / (std::abs(n) * D);
    const OpenWater ow = open_water(b, n > 0 ? J : -J, n < 0);
    const double sign = n > 0 ? 1.0 : -1.0;
    // T = ρ n² D⁴ K_T, Q = ρ n² D⁵ K_Q (shared/reference/README.md, Propeller)
    const double T = sign * rho * n * n * std::pow(D, 4) * ow.kt;
    const double Q = sign * rho * n * n * std::pow(D, 5) * ow.kq;
    s.thrust_n = T * (1.0 - spec.thrust_deduction);
    s.torque_nm = Q;
    s.advance_ratio = J;
    s.kt = ow.kt;
    const Eigen::Vector3d F(s.thrust_n, 0, 0);
    const Eigen::Vector3d M = r.cross(F) + Eigen::Vector3d(-Q, 0, 0);
    f.propeller_force_B += F;
    f.propeller_torque_B += M;
  }
}

void Actuators::rudder_forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double rho,
                              ActuatorForces& f) {
  f.rudder_force_B.setZero();
  f.rudder_torque_B.setZero();
  const Eigen::Vector3d G = hull_.cg_H;
  for (std::size_t i = 0; i < rudders_.size(); ++i) {
    const auto& spec = specs_.rudders[i];
    RudderState& s = rudders_[i];
    const Eigen::Vector3d r = spec.position_m - G;
    const Eigen::Vector3d v = v_B + w_B.cross(r);
    double u_r = v.x();
    // slipstream of the propeller nearest in y, if it is ahead of the rudder
    int best = -1;
    for (std::size_t p = 0; p < props_.size(); ++p) {
      const auto& ps = specs_.propellers[p];
      if (ps.position_m.x() < spec.position_m.x()) continue;
      if (best < 0 || std::abs(ps.position_m.y() - spec.position_m.y()) <
                          std::abs(specs_.propellers[best].position_m.y() - spec.position_m.y()))
        best = static_cast<int>(p);
    }
    if (best >= 0 && props_[best].rpm > 0.0 && u_r > 0.0) {
      const auto& ps = specs_.propellers[best];
      const double up = (1.0 - ps.wake_fraction) * u_r;
      u_r = slipstream_inflow(up, props_[best].kt, props_[best].advance_ratio, ps.diameter_m,
                              spec.span_m);
    } else if (best >= 0 && props_[best].rpm > 0.0) {
      // bollard: the jet alone, from momentum theory with the thrust T = ρ n² D⁴ K_T:
      // jet speed √(8 K_T/π) n D (J → 0 limit of the slipstream formula), half-developed
      const auto& ps = specs_.propellers[best];
      const double n = props_[best].rpm / 60.0;
      u_r = 0.5 * std::sqrt(8.0 * std::max(props_[best].kt, 0.0) / M_PI) * n * ps.diameter_m;
    }
    RudderGeometry g{spec.area_m2, spec.span_m, spec.stall_angle_rad};
    s.force_B = rudder_force(g, s.angle_rad, u_r, v.y(), rho);
    f.rudder_force_B += s.force_B;
    f.rudder_torque_B += r.cross(s.force_B);
  }
}

}  // namespace seaway::engine
