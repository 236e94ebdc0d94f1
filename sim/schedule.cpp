#include "sim/schedule.h"

#include <algorithm>
#include <cmath>

#include "ocean/constants.h"

namespace seaway::sim {

void ControlCommand::apply(engine::Controls& c) const {
  if (shaft_rpm) c.shaft_rpm = *shaft_rpm;
  if (pitch_ratio) c.pitch_ratio = *pitch_ratio;
  if (rudder_rad) c.rudder_rad = *rudder_rad;
}

double rudder_port_rad(double port_deg) { return ocean::deg_to_rad(port_deg); }
double rudder_starboard_rad(double starboard_deg) { return ocean::deg_to_rad(-starboard_deg); }

Schedule::Schedule(std::vector<ControlCommand> commands) : commands_(std::move(commands)) {
  std::stable_sort(commands_.begin(), commands_.end(),
                   [](const ControlCommand& a, const ControlCommand& b) { return a.t_s < b.t_s; });
}

bool Schedule::advance(double t, engine::Controls& c) {
  bool any = false;
  // a command at t_s applies from the first step whose time reaches it (1e-9 s slack for
  // the step counter's rounding)
  while (next_ < commands_.size() && commands_[next_].t_s <= t + 1e-9) {
    commands_[next_++].apply(c);
    any = true;
  }
  return any;
}

}  // namespace seaway::sim
