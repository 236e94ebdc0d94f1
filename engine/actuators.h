#pragma once
// Propulsion and steering of one vessel: commands, rate-limited actuator state, and the forces
// they produce (body axes). No Bullet types.
//   Propeller (engine/propeller.h): fixed pitch with a shaft-speed command — the shaft
//   follows the command as a first-order lag (time constant shaft_time_constant_s) limited
//   by rpm_rate — or controllable pitch at constant shaft speed with a rate-limited P/D.
//   Thrust T(1 − t) acts along body x at the propeller; the shaft torque Q reacts on the hull
//   about body x (a right-handed propeller turning clockwise seen from astern heels the ship
//   to port when going ahead).
//   Rudder (engine/rudder.h): angle rate-limited to rate_rad_s and clamped to max_angle_rad,
//   inflow from the vessel's velocity at the rudder plus the slipstream of the propeller
//   ahead of it (the nearest one in y).
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "buoyancy/hull.h"
#include "engine/actuator_specs.h"

namespace seaway::engine {

/// What the helm asks for (the one command interface of the app and scenario schedules).
struct Controls {
  double shaft_rpm = 0.0;    ///< fixed-pitch propellers: shaft speed [rev/min], < 0 astern
  double pitch_ratio = NAN;  ///< controllable pitch: P/D command [-]; NaN = hold the present P/D
  double rudder_rad = 0.0;   ///< rudder angle [rad], > 0 to port (turns to port)
};

struct PropellerState {
  double rpm = 0.0;          ///< shaft speed [rev/min]
  double pitch_ratio = 1.0;  ///< current P/D
  double thrust_n = 0.0;     ///< effective thrust T(1 − t) along body x [N]
  double torque_nm = 0.0;    ///< shaft torque [N m]
  double advance_ratio = 0.0;
  double kt = 0.0;
};

struct RudderState {
  double angle_rad = 0.0;
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();  ///< [N]
};

struct ActuatorForces {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();   ///< sum, body axes [N]
  Eigen::Vector3d torque_B = Eigen::Vector3d::Zero();  ///< about G, body axes [N m]
  Eigen::Vector3d propeller_force_B = Eigen::Vector3d::Zero(),
                  propeller_torque_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d rudder_force_B = Eigen::Vector3d::Zero(),
                  rudder_torque_B = Eigen::Vector3d::Zero();
};

class Actuators {
 public:
  /// The actuators of specs on hull (its G is the moment centre); both must outlive this.
  Actuators(const buoyancy::Hull& hull, const ActuatorSpecs& specs);
  /// Advances the actuator states by dt toward the commands.
  void update(const Controls& c, double dt);
  /// Puts the actuator states at the commands at once (within their limits).
  void settle(const Controls& c);
  /// Forces for the vessel's velocity through the water in body axes (v_B of G, w_B).
  ActuatorForces forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double rho);
  /// The propellers' part of forces() (sets f.propeller_*; updates the propeller states, which
  /// the rudders' slipstream reads: call before rudder_forces).
  void propeller_forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double rho,
                        ActuatorForces& f);
  /// The rudders' part of forces() (sets f.rudder_*).
  void rudder_forces(const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double rho,
                     ActuatorForces& f);
  const std::vector<PropellerState>& propellers() const { return props_; }
  const std::vector<RudderState>& rudders() const { return rudders_; }
  bool controllable_pitch() const;
  const ActuatorSpecs& specs() const { return specs_; }

 private:
  const buoyancy::Hull& hull_;
  const ActuatorSpecs& specs_;
  std::vector<PropellerState> props_;
  std::vector<RudderState> rudders_;
};

}  // namespace seaway::engine
