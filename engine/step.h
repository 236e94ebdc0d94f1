#pragma once
// The engine as Model and Data (the MuJoCo split): Model is what a scenario defines and a step
// only reads — the shared wave field, per-vessel models (hull, actuator specs, panel model,
// force elements, added-mass preconditioner, collision shape) and the options; Data is what a step
// changes — time, per-vessel state and scratch, and the Bullet world (kept private, in
// engine/step.cpp).
//
//   step(model, data) runs named stages in order, each timed into data.profile():
//     1. sample_waves   vertices to the world, η, incident pressure, orbital velocity
//     2. clip_panels    submerged pieces of every triangle
//     3. force_elements actuator dynamics, then every force element in the vessel's order,
//                       each adding its wrench about G in body axes to the accumulator
//     4. added_mass     F_applied = M (M + A)⁻¹ F (body axes), rotated to the world once
//     5. bullet         one Bullet substep (contacts, integration), contact scan
//     6. check_state    non-finite wrench or state → NonFiniteState, a state beyond the
//                       plausibility bounds → ImplausibleState; element states advance
//   Stages 1–4 are per vessel and run in parallel over vessels when the options give a
//   thread pool (each vessel's stages run on one thread; nothing is summed across vessels),
//   so the result is bit-identical with 1 or N threads. The step allocates nothing.
// A sea-state change sets a new wave-field member of the model and rebinds the data
// (bind_wave_field) between steps: no per-substep comparison.
#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "buoyancy/hull.h"
#include "buoyancy/panel_forces.h"
#include "engine/actuator_specs.h"
#include "engine/actuators.h"
#include "engine/force_element.h"
#include "engine/plausibility.h"
#include "hydro/database.h"
#include "ocean/wave_field.h"

namespace seaway {
class ThreadPool;
}

namespace seaway::engine {

struct WorldOptions {
  double substep_s = 1.0 / 200.0;  ///< fixed physics step [s]
  double gravity_m_s2 = 9.81;
  buoyancy::PanelOptions panels;  ///< pressure model, damping terms
  /// Include the added-mass Coriolis–centripetal wrench −C_A(ν) ν (Fossen 2011, eq. 6.43,
  /// diagonal A; its yaw part is the Munk moment −(A22 − A11) u v). Off by default: hull files
  /// give linear manoeuvring derivatives (e.g. Clarke et al. 1983) that contain the Munk moment.
  bool added_mass_coriolis = false;
  /// Vessels' stages 1–4 in parallel on this pool (nullptr: serial on the calling thread).
  /// Do not pass a pool whose worker runs the step.
  ThreadPool* pool = nullptr;
  /// Hulls with a hydrodynamic database (VesselDef's database argument): keep the full per-panel
  /// pressure drag (by default it acts on the steady forward flow only — the resistance —
  /// because radiation damps the oscillations; skin friction stays).
  bool database_pressure_drag = false;
  /// Hulls with a database: the radiation memory by direct convolution (the reference)
  /// instead of the state-space realisation.
  bool radiation_convolution = false;
};

/// Everything the recorder and the apps read of a vessel after a step.
struct VesselState {
  buoyancy::Pose pose;                   ///< G in the world
  buoyancy::Twist twist;                 ///< world axes
  buoyancy::PanelResult hydro;           ///< last substep's panel forces (world axes, about G)
  ActuatorForces actuators;              ///< last substep's actuator forces (body axes)
  buoyancy::Wrench external;             ///< last substep's external wrench (world axes, about G)
  buoyancy::Wrench added_mass_coriolis;  ///< last substep's −C_A(ν) ν (world axes, about G)
  Controls controls;
  double eta_at_cg_m = 0.0;  ///< wave elevation under G [m]
};

/// An extra wrench on a vessel (world axes, about G), e.g. a towing carriage's springs. Called
/// from the vessel's stage 3, so on a pool thread when the world runs on a pool.
using ExternalWrench =
    std::function<buoyancy::Wrench(double t, const buoyancy::Pose&, const buoyancy::Twist&)>;

/// Wall time of the stages of one step, summed over vessels for stages 1–4 [s] (as Box2D's
/// b2Profile). step_s is the wall time of the whole step.
struct StepProfile {
  double sample_waves_s = 0.0;
  double clip_panels_s = 0.0;
  double force_elements_s = 0.0;
  double added_mass_s = 0.0;
  double bullet_s = 0.0;
  double check_state_s = 0.0;
  double step_s = 0.0;
  StepProfile& operator+=(const StepProfile& o);
};

/// One vessel's model: immutable once built.
struct VesselDef {
  /// Builds the panel model, the standard force elements for opts (in this order:
  /// pressure, panel_drag, hull_damping, propeller (with propellers in actuators), rudder
  /// (with rudders), external, added_mass_coriolis, gravity — absent ones left out) plus
  /// `extra` (appended), the added mass (the hull's constant A, then each element's
  /// contribute_added_mass in order) and the preconditioner. The actuators are copied.
  VesselDef(const buoyancy::Hull& hull, ActuatorSpecs actuators, std::string name,
            const WorldOptions& opts, std::vector<std::unique_ptr<const ForceElement>> extra = {});
  /// With a hydrodynamic database (nullptr: as above): the radiation and (when the database
  /// has scattered excitation) diffraction elements follow the standard ones
  /// (engine/hydro_forces.h), at the forward speed speed_m_s, then (when the hull has a
  /// manoeuvring damping) the manoeuvring element; A(∞) is added to the hull's added mass
  /// (which should then hold only what the database lacks), the hull's constant linear damping
  /// is dropped (its quadratic part stays) and the per-panel pressure drag acts on the steady
  /// forward flow only (PanelModel::steady_pressure_drag; in full with
  /// opts.database_pressure_drag).
  VesselDef(const buoyancy::Hull& hull, ActuatorSpecs actuators, std::string name,
            const WorldOptions& opts, std::shared_ptr<const hydro::Database> database,
            double speed_m_s, std::vector<std::unique_ptr<const ForceElement>> extra = {});
  std::shared_ptr<const hydro::Database> database;  ///< nullptr: constant estimates
  std::string name;
  const buoyancy::Hull* hull = nullptr;  ///< must outlive the model
  ActuatorSpecs actuators;               ///< its propellers and rudders (none: empty)
  buoyancy::PanelModel panels;
  std::vector<std::unique_ptr<const ForceElement>> elements;
  Matrix6d mass = Matrix6d::Zero();          ///< M_RB about G, body axes
  Matrix6d added_mass = Matrix6d::Zero();    ///< A used by the preconditioner and C_A
  Matrix6d precondition = Matrix6d::Zero();  ///< M (M + A)⁻¹, body axes
  /// Index of the standard element in `elements` (−1: absent).
  int pressure = -1, panel_drag = -1, hull_damping = -1, radiation = -1, diffraction = -1;
};

struct Model {
  std::shared_ptr<const ocean::WaveField> field;  ///< the shared wave field
  WorldOptions options;
  std::vector<std::shared_ptr<const VesselDef>> vessels;
};

/// A vessel's contacts with other vessels (see World::contact_stats).
struct ContactStats {
  double max_penetration_m = 0.0;  ///< deepest contact penetration seen [m] (0: none)
  long long contact_substeps = 0;  ///< substeps with a contact point at distance < 0
  Eigen::Vector3d impulse_W = Eigen::Vector3d::Zero();  ///< J_c, world axes [N s]
};

/// A non-finite state: the run stops with the time, the vessel and its last wrench.
class NonFiniteState : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A finite state beyond the vessel's PlausibilityBounds (engine/plausibility.h): a numerical
/// blow-up, stopped like a non-finite one (and caught as one).
class ImplausibleState : public NonFiniteState {
 public:
  using NonFiniteState::NonFiniteState;
};

/// One vessel's changing state and scratch.
struct VesselData {
  explicit VesselData(const VesselDef& m);
  buoyancy::PanelState panel_state;  ///< stage 1–2 buffers
  Actuators actuators;
  Controls controls;
  ExternalWrench external;
  VesselState last;  ///< telemetry of the last substep
  ForceInput input;  ///< the kinematics the last substep started from
  std::vector<std::unique_ptr<ElementState>> element_state;   ///< one per element (or null)
  std::vector<BodyWrench> element_wrench;                     ///< last substep's, per element
  BodyWrench total_B;                                         ///< Σ element wrenches
  Eigen::Vector3d applied_force_W = Eigen::Vector3d::Zero();  ///< after preconditioning
  Eigen::Vector3d applied_torque_W = Eigen::Vector3d::Zero();
  // contact bookkeeping: v at add/set_pose and Σ F_applied dt since
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_impulse = Eigen::Vector3d::Zero();
  double max_penetration = 0.0;
  long long contact_substeps = 0;
  long long last_contact_step = -1;
  StepProfile profile;  ///< this vessel's stages 1–4 of the last step
  /// check_state's bounds, from the wave field and the largest speed given at add_vessel or
  /// set_pose (recomputed by bind_wave_field)
  PlausibilityBounds bounds;
  double reference_speed_m_s = 0.0;
};

/// The changing half: time, vessels' data, the Bullet world (private).
class Data {
 public:
  Data();
  ~Data();
  Data(const Data&) = delete;
  Data& operator=(const Data&) = delete;

  double time() const { return time_; }
  long long steps() const { return steps_; }
  std::size_t vessel_count() const { return vessels_.size(); }
  VesselData& vessel(std::size_t i) { return *vessels_.at(i); }
  const VesselData& vessel(std::size_t i) const { return *vessels_.at(i); }
  /// The stage times of the last step.
  const StepProfile& profile() const { return profile_; }

  /// Binds the data to vessel i of the model (i == vessel_count()): allocates its state, its
  /// elements' states and its Bullet body at pose, moving with twist.
  void add_vessel(const Model& m, std::size_t i, const buoyancy::Pose& pose,
                  const buoyancy::Twist& twist);
  /// The model's wave field changed: rebinds every vessel's panel state and element states.
  void bind_wave_field(const Model& m);
  /// Current pose and twist of vessel i (from the rigid body).
  buoyancy::Pose pose(std::size_t i) const;
  buoyancy::Twist twist(std::size_t i) const;
  void set_pose(std::size_t i, const buoyancy::Pose& pose, const buoyancy::Twist& twist);
  ContactStats contact_stats(const Model& m, std::size_t i) const;

 private:
  friend void step(const Model&, Data&);
  friend void read_bodies(const Model&, Data&);
  friend void bullet_substep(const Model&, Data&);
  friend void check_state(const Model&, Data&);
  struct Bullet;
  std::unique_ptr<Bullet> bullet_;
  std::vector<std::unique_ptr<VesselData>> vessels_;
  double time_ = 0.0;
  long long steps_ = 0;
  StepProfile profile_;
};

/// One substep of the model's substep_s: the stages below, in order.
void step(const Model& m, Data& d);

// --- the stages (public for tests and profiling; step() is the way to call them) -----------
/// 0. Kinematics of every vessel at the start of the substep from its rigid body.
void read_bodies(const Model& m, Data& d);
/// 1–4 for vessel i.
void sample_waves(const Model& m, VesselData& v, std::size_t i);
void clip_panels(const Model& m, VesselData& v, std::size_t i);
void apply_force_elements(const Model& m, VesselData& v, std::size_t i);
void precondition_added_mass(const Model& m, VesselData& v, std::size_t i);
/// 5. The applied wrenches to the bodies, one Bullet substep, the contact scan.
void bullet_substep(const Model& m, Data& d);
/// 6. Non-finite check (throws NonFiniteState) and plausibility check (throws
/// ImplausibleState), element states advance, time moves on.
void check_state(const Model& m, Data& d);

}  // namespace seaway::engine
