#include "sim/helm.h"

#include <cmath>

#include "core/error.h"
#include "engine/world.h"
#include "ocean/angles.h"
#include "sim/scenario.h"

namespace seaway::sim {

Helm::Helm(const engine::Controls& initial, std::vector<ControlCommand> schedule,
           const Manoeuvre& manoeuvre, double heading_rad)
    : controls_(initial), schedule_(std::move(schedule)), heading_(heading_rad) {
  if (manoeuvre.type == ManoeuvreType::kZigZag)
    pilot_.emplace(manoeuvre.start_s, manoeuvre.rudder_rad, manoeuvre.switch_rad,
                   manoeuvre.to_starboard);
}

const engine::Controls& Helm::settle(double t0_s) {
  if (!manual_) schedule_.advance(t0_s, controls_);
  return controls_;
}

bool Helm::command(double t_s) {
  if (manual_) return false;
  bool changed = schedule_.advance(t_s, controls_);
  if (pilot_) {
    const double r = pilot_->rudder(t_s, heading_);
    if (!std::isnan(r) && r != controls_.rudder_rad) {
      controls_.rudder_rad = r;
      changed = true;
    }
  }
  return changed;
}

void Helm::observe(double heading_rad) { heading_ = unwrap_heading(heading_, heading_rad); }

void Helm::take(const engine::Controls& c) {
  manual_ = true;
  controls_ = c;
}

void helm_command(engine::World& world, std::vector<Helm>& helms) {
  SEAWAY_CHECK(helms.size() == world.vessel_count(), "helm_command: one helm per vessel");
  const double t = world.time();
  for (std::size_t i = 0; i < helms.size(); ++i)
    if (helms[i].command(t)) world.set_controls(static_cast<int>(i), helms[i].controls());
}

void helm_observe(const engine::World& world, std::vector<Helm>& helms) {
  SEAWAY_CHECK(helms.size() == world.vessel_count(), "helm_observe: one helm per vessel");
  for (std::size_t i = 0; i < helms.size(); ++i)
    helms[i].observe(ocean::compass_heading_of(world.state(static_cast<int>(i)).pose.R_WB));
}

}  // namespace seaway::sim
