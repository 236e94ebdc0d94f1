#pragma once
// A vessel's actuators as the engine needs them: propellers (engine/propeller.h) and rudders
// (engine/rudder.h), read from the hull file's "actuators" array (docs/hulls.md, "Actuators")
// by config/hull_json.h beside the buoyancy::Hull, and driven by engine::Actuators. Positions
// are in the hull frame H (buoyancy/hull.h).
#include <Eigen/Core>
#include <vector>

namespace seaway::engine {

/// A propeller as the engine needs it (Wageningen B-series).
struct PropellerSpec {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< hull frame [m]
  double diameter_m = 0.0;
  double pitch_ratio = 1.0;       ///< P/D [-]
  double blade_area_ratio = 0.7;  ///< A_E/A_0 [-]
  int blades = 4;
  double max_rpm = 0.0;           ///< shaft speed limit [rev/min]
  double rpm_rate = 0.0;          ///< shaft acceleration limit [rev/min per s]; 0 = none
  double wake_fraction = 0.0;     ///< w [-]
  double thrust_deduction = 0.0;  ///< t [-]
  /// Controllable pitch (CPP): the helm sets P/D at constant shaft speed (file:
  /// controllable_pitch, pitch_range, pitch_rate_per_s). pitch_ratio is then the initial P/D.
  bool controllable_pitch = false;
  double min_pitch_ratio = 0.5, max_pitch_ratio = 1.4;  ///< CPP command range [-] (B-series)
  double pitch_rate_per_s = 0.05;                       ///< CPP pitch change rate [P/D per s]
};

/// A rudder as the engine needs it.
struct RudderSpec {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< centre of pressure, hull frame [m]
  double area_m2 = 0.0;
  double span_m = 0.0;            ///< for the aspect ratio span²/area
  double max_angle_rad = 0.61;    ///< [rad] (file: max_angle_deg, default 35)
  double rate_rad_s = 0.0407;     ///< [rad/s] (file: rate_deg_s, default 2.33 = IMO 65° in 28 s)
  double stall_angle_rad = 0.61;  ///< [rad] (file: stall_angle_deg, default 35)
};

/// Every actuator of one vessel, in the hull file's order (none: a vessel that only floats).
struct ActuatorSpecs {
  std::vector<PropellerSpec> propellers;
  std::vector<RudderSpec> rudders;
  bool empty() const { return propellers.empty() && rudders.empty(); }
};

}  // namespace seaway::engine
