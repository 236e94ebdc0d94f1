#pragma once
// The one command interface of a vessel: Controls (engine/actuators.h) changed by timed
// commands. Scenario schedules ("at t = 60 s, rudder 35° starboard") and the interactive app
// both produce ControlCommands; a command sets only the fields it names.
//
// Rudder sign: inside seaway rudder_rad > 0 is to PORT (the ship turns to port, positive yaw
// about body z up). Files never use a bare signed rudder angle: they say rudder_port_deg or
// rudder_starboard_deg (docs/engine.md, "Controls").
#include <optional>
#include <vector>

#include "engine/actuators.h"

namespace seaway::sim {

struct ControlCommand {
  double t_s = 0.0;                   ///< simulation time at which it applies [s]
  std::optional<double> shaft_rpm;    ///< [rev/min], < 0 astern
  std::optional<double> pitch_ratio;  ///< P/D [-]
  std::optional<double> rudder_rad;   ///< [rad], > 0 to port
  /// Applies the fields it names.
  void apply(engine::Controls& c) const;
};

/// Rudder angle from a helm order: port angles are positive, starboard negative [rad].
double rudder_port_rad(double port_deg);
double rudder_starboard_rad(double starboard_deg);

/// Timed commands, applied in time order (ties in the order given).
class Schedule {
 public:
  Schedule() = default;
  explicit Schedule(std::vector<ControlCommand> commands);
  /// Applies every command with t_s ≤ t not yet applied; returns true when any was.
  /// Allocation-free (a cursor into the sorted list).
  bool advance(double t, engine::Controls& c);
  void reset() { next_ = 0; }
  const std::vector<ControlCommand>& commands() const { return commands_; }

 private:
  std::vector<ControlCommand> commands_;
  std::size_t next_ = 0;
};

}  // namespace seaway::sim
