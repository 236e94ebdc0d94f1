#pragma once
// The one way from a scenario to a running World. Every command that simulates a scenario —
// `seaway run`, `regress`, `snapshot` (run_scenario), `drive` (its vessels and the ones
// it spawns) and `rao`'s towing tank (sim/towing_tank.h) — builds its World here, so the
// same scenario gives the same physics whoever builds it: the same world options, each vessel
// with the database its design carries (VesselSpec::database, resolved by the reader), its
// initial pose and speed, its restraint (a towing carriage) and its helm, settled.
#include <memory>
#include <string>
#include <vector>

#include "buoyancy/panel_forces.h"
#include "engine/world.h"
#include "ocean/wave_field.h"
#include "sim/helm.h"
#include "sim/scenario.h"

namespace seaway {
class ThreadPool;
}

namespace seaway::sim {

/// The sea of a scenario (calm: an empty field with its depth and density); errors name the
/// scenario file and world.sea.
std::shared_ptr<const ocean::WaveField> scenario_wave_field(const Scenario& s);

/// Initial pose of a vessel: its hull at the free-floating equilibrium (heel and trim held
/// when the scenario gives them), at the given position and compass heading. A vessel with an
/// extra mass starts where its unloaded hull floats (the load comes aboard at t = 0); the pose
/// is that of the loaded hull's G.
Pose initial_pose(const VesselSpec& v, double rho, double g);

/// Fewer substeps than this per period count as not resolving it.
inline constexpr double kMinSubstepsPerPeriod = 20.0;

/// One warning line per vessel whose undamped heave, roll or pitch period
/// 2π √((M + A)_jj / C_jj) (hydrostatic stiffness at the calm-water equilibrium, the hull's
/// constant added mass, so the estimate is a lower bound when the added mass is larger) spans
/// fewer than kMinSubstepsPerPeriod time steps, and one when the sea's shortest wave (its
/// highest component frequency, met at the vessel's initial speed in head seas: ω_e = ω + k U)
/// does. Text: "<file>: time_step_s 0.05 s: only 2.3 steps per heave period 0.116 s of vessel
/// 'ball' (at least 20 resolve it)".
/// field: the scenario's wave field when the caller has built it (scenario_wave_field(s)).
std::vector<std::string> time_step_warnings(const Scenario& s, const ocean::WaveField& field);
std::vector<std::string> time_step_warnings(const Scenario& s);

/// A database counts as for another depth than the sea's when the wave number at its lowest
/// frequency differs by more than this share between the two depths.
inline constexpr double kDepthMismatch = 0.01;

/// The relative difference |k_sea/k_db − 1| of the wave number at the database's lowest
/// frequency ω (of its radiation and excitation axes) between the sea's depth and the
/// database's (ω² = g k tanh kh at each, the database's g; depth ∞, ≤ 0 or absent: deep).
/// 0 for the same depth, and where both are deep for that ω.
double database_depth_mismatch(const hydro::Database& db, double sea_depth_m);

/// One warning line when vessel's database is for another water depth than the sea
/// (database_depth_mismatch > kDepthMismatch), else empty. Text: "vessel 'ship120': its
/// hydrodynamic database (strip theory) is for deep water and the sea is 12 m deep: at the
/// database's lowest frequency, 0.21 rad/s, the wave number differs by 136 %; its radiation,
/// excitation and drift stay those of its own depth (a computed database takes its depth from
/// hydrodynamics.panel_method.depth_m, an imported one from its file)".
std::string database_depth_warning(const hydro::Database& db, double sea_depth_m,
                                   const std::string& vessel);

/// database_depth_warning of every vessel and traffic ship of s with a database, in file order.
std::vector<std::string> database_depth_warnings(const Scenario& s);

/// The world options of a scenario: its time step, added-mass Coriolis and database pressure
/// drag settings; pool: vessels' stages in parallel (nullptr: serial).
engine::WorldOptions scenario_world_options(const Scenario& s, ThreadPool* pool = nullptr);

/// A scenario's World with its helms (sim/helm.h), one per physics vessel.
class ScenarioWorld {
 public:
  /// The World of s: scenario_world_options(s, pool) on field (nullptr: scenario_wave_field(s)),
  /// with every physics vessel of s added (add_vessel), in file order.
  explicit ScenarioWorld(const Scenario& s, std::shared_ptr<const ocean::WaveField> field = nullptr,
                         ThreadPool* pool = nullptr);
  ScenarioWorld(const ScenarioWorld&) = delete;
  ScenarioWorld& operator=(const ScenarioWorld&) = delete;

  /// Adds v at the world's current time: G at initial_pose(v), moving at v.speed_m_s along the
  /// body x, with v's hull, actuators and database; a restrained v is held by a carriage
  /// (sim/restraint.h) pulling with the calm-water resistance; its helm is built from v's
  /// controls, schedule and manoeuvre and the actuators settled at its first command (already
  /// under way). Returns the vessel's index. The spec's hull is kept alive by this object.
  int add_vessel(const VesselSpec& v);

  /// One substep with the helm stage around it: helm_command, World::step, helm_observe.
  void step();

  engine::World& world() { return *world_; }
  const engine::World& world() const { return *world_; }
  std::vector<Helm>& helms() { return helms_; }
  const std::vector<Helm>& helms() const { return helms_; }
  const ocean::WaveField& field() const { return *field_; }
  const std::shared_ptr<const ocean::WaveField>& field_ptr() const { return field_; }
  /// The pose and twist vessel i started from.
  const Pose& start_pose(int i) const { return starts_.at(std::size_t(i)).pose; }
  const Twist& start_twist(int i) const { return starts_.at(std::size_t(i)).twist; }

 private:
  struct Start {
    Pose pose;
    Twist twist;
  };
  std::shared_ptr<const ocean::WaveField> field_;
  // declared before world_: the world goes first, then the hulls its model points to
  std::vector<std::shared_ptr<const buoyancy::Hull>> hulls_;
  std::unique_ptr<engine::World> world_;
  std::vector<Helm> helms_;
  std::vector<Start> starts_;
};

}  // namespace seaway::sim
