#pragma once
// The helm stage: what sets each vessel's Controls between physics steps — the one used by
// `seaway run` (sim/runner.cpp) and `seaway drive` (apps/drive_sim.cpp):
//   1. the vessel's schedule: timed ControlCommands (sim/schedule.h; the turning-circle and
//      stopping manoeuvres are expanded into schedule commands when the scenario is read);
//   2. its manoeuvre pilot: the closed-loop zig-zag helmsman (sim/manoeuvres.h), which
//      overrides the rudder from its start time on;
//   3. manual override: once a person takes the helm (take()), schedule and pilot stop and
//      the controls are the person's.
// Order within one step (docs/engine.md, "The helm stage"): helm_command() before
// World::step(), helm_observe() after it (the pilot sees the heading the step produced).
#include <optional>
#include <vector>

#include "engine/actuators.h"
#include "sim/manoeuvres.h"
#include "sim/schedule.h"

namespace seaway::engine {
class World;
}

namespace seaway::sim {

struct Manoeuvre;

class Helm {
 public:
  Helm() = default;
  /// initial: the vessel's controls before any command; heading_rad: its compass heading at
  /// the start [rad].
  Helm(const engine::Controls& initial, std::vector<ControlCommand> schedule,
       const Manoeuvre& manoeuvre, double heading_rad);
  /// The controls at the start time t0 (the schedule's commands due by then applied, no
  /// pilot): what World::set_controls_settled() takes for a vessel already under way.
  const engine::Controls& settle(double t0_s);
  /// Before a step at time t: applies the schedule's due commands, then the pilot's rudder.
  /// True when the controls changed (the world must be told). Manual: nothing, false.
  /// Allocation-free.
  bool command(double t_s);
  /// After a step: the vessel's compass heading [rad], unwrapped into heading().
  void observe(double heading_rad);
  /// Manual override: from now on the controls are c; schedule and pilot no longer apply.
  void take(const engine::Controls& c);
  bool manual() const { return manual_; }
  const engine::Controls& controls() const { return controls_; }
  /// Compass heading, unwrapped (continuous through north) [rad].
  double heading() const { return heading_; }
  bool has_pilot() const { return pilot_.has_value(); }

 private:
  engine::Controls controls_;
  Schedule schedule_;
  std::optional<ZigZagPilot> pilot_;
  double heading_ = 0.0;
  bool manual_ = false;
};

/// The helm stage before World::step(): each vessel's helm (helms[i] drives vessel i)
/// commands; changed controls go to the world (World::set_controls).
void helm_command(engine::World& world, std::vector<Helm>& helms);
/// After World::step(): each helm observes its vessel's compass heading.
void helm_observe(const engine::World& world, std::vector<Helm>& helms);

}  // namespace seaway::sim
