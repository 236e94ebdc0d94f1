#include "engine/step.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/thread_pool.h"
#include "engine/force_elements.h"
#include "engine/hydro_forces.h"

namespace seaway::engine {

namespace {

using clock = std::chrono::steady_clock;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 bt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  return R;
}

double seconds_since(clock::time_point t0) {
  return std::chrono::duration<double>(clock::now() - t0).count();
}

}  // namespace

StepProfile& StepProfile::operator+=(const StepProfile& o) {
  sample_waves_s += o.sample_waves_s;
  clip_panels_s += o.clip_panels_s;
  force_elements_s += o.force_elements_s;
  added_mass_s += o.added_mass_s;
  bullet_s += o.bullet_s;
  check_state_s += o.check_state_s;
  step_s += o.step_s;
  return *this;
}

// ---------------------------------------------------------------------------------------------
// model

VesselDef::VesselDef(const buoyancy::Hull& h, ActuatorSpecs a, std::string n,
                     const WorldOptions& opts,
                     std::vector<std::unique_ptr<const ForceElement>> extra)
    : VesselDef(h, std::move(a), std::move(n), opts, nullptr, 0.0, std::move(extra)) {}

VesselDef::VesselDef(const buoyancy::Hull& h, ActuatorSpecs a, std::string n,
                     const WorldOptions& opts, std::shared_ptr<const hydro::Database> db,
                     double speed_m_s, std::vector<std::unique_ptr<const ForceElement>> extra)
    : name(std::move(n)), hull(&h), actuators(std::move(a)), panels(h) {
  database = std::move(db);
  auto add = [&](std::unique_ptr<const ForceElement> e) {
    elements.push_back(std::move(e));
    return int(elements.size()) - 1;
  };
  const bool with_db = database != nullptr;
  // with a database the per-panel pressure drag sees the steady forward flow only (the
  // resistance); the oscillations it used to damp are the radiation's
  panels.steady_pressure_drag = with_db && !opts.database_pressure_drag;
  pressure = add(std::make_unique<PressureElement>());
  if (opts.panels.panel_drag) panel_drag = add(std::make_unique<PanelDragElement>());
  if (opts.panels.hull_damping) hull_damping = add(std::make_unique<HullDampingElement>(!with_db));
  if (!actuators.propellers.empty()) add(std::make_unique<PropellerElement>());
  if (!actuators.rudders.empty()) add(std::make_unique<RudderElement>());
  add(std::make_unique<ExternalElement>());
  if (opts.added_mass_coriolis) add(std::make_unique<AddedMassCoriolisElement>());
  add(std::make_unique<GravityElement>(opts.gravity_m_s2));
  if (with_db) {
    const Matrix6d m_rb = h.mass_matrix();
    radiation = add(std::make_unique<RadiationElement>(database, speed_m_s, opts.substep_s,
                                                       opts.radiation_convolution, &m_rb));
    if (has_scattered_excitation(*database))
      diffraction = add(std::make_unique<DiffractionElement>(database, speed_m_s));
    if (!h.manoeuvring_damping.isZero())
      add(std::make_unique<ManoeuvringElement>(*database, speed_m_s, h.manoeuvring_damping));
  }
  for (auto& e : extra) add(std::move(e));
  mass = h.mass_matrix();
  added_mass = h.added_mass;
  for (const auto& e : elements) e->contribute_added_mass(added_mass);
  // M (M + A)⁻¹: symmetric positive definite M + A assumed (checked at hull load)
  precondition = mass * (mass + added_mass).inverse();
}

// ---------------------------------------------------------------------------------------------
// data

struct Data::Bullet {
  struct Body {
    std::unique_ptr<btConvexHullShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<Body> bodies;

  Bullet() { world.setGravity(btVector3(0, 0, 0)); }  // the weight is a force element
  ~Bullet() {
    for (auto& b : bodies) world.removeRigidBody(b.body.get());
  }
};

VesselData::VesselData(const VesselDef& m)
    : panel_state(m.panels), actuators(*m.hull, m.actuators) {
  element_state.resize(m.elements.size());
  element_wrench.resize(m.elements.size());
  for (std::size_t k = 0; k < m.elements.size(); ++k)
    element_state[k] = m.elements[k]->make_state(m);
}

Data::Data() : bullet_(std::make_unique<Bullet>()) {}
Data::~Data() = default;

void Data::add_vessel(const Model& m, std::size_t i, const buoyancy::Pose& pose,
                      const buoyancy::Twist& twist) {
  SEAWAY_CHECK(i == vessels_.size() && i < m.vessels.size(), "vessels bound in model order");
  const VesselDef& vm = *m.vessels[i];
  auto v = std::make_unique<VesselData>(vm);
  v->panel_state.bind(*m.field);
  v->reference_speed_m_s = twist.v_WB.norm();
  v->bounds =
      plausibility_bounds(*m.field, *vm.hull, v->reference_speed_m_s, m.options.gravity_m_s2);
  for (std::size_t k = 0; k < vm.elements.size(); ++k)
    vm.elements[k]->rebind(*m.field, v->element_state[k].get());
  Bullet::Body b;
  b.shape = std::make_unique<btConvexHullShape>();
  for (const auto& p : vm.panels.vertices_B) b.shape->addPoint(bt(p), false);
  b.shape->recalcLocalAabb();
  b.shape->optimizeConvexHull();
  const Eigen::Vector3d inertia = vm.mass.diagonal().tail<3>();
  btTransform start;
  start.setIdentity();
  start.setOrigin(bt(pose.p_WB));
  start.setBasis(bt(pose.R_WB));
  b.motion = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(vm.hull->mass_kg, b.motion.get(), b.shape.get(),
                                                bt(inertia));
  info.m_linearDamping = info.m_angularDamping = 0.0;
  info.m_friction = 0.3;
  info.m_restitution = 0.1;
  b.body = std::make_unique<btRigidBody>(info);
  b.body->setActivationState(DISABLE_DEACTIVATION);
  b.body->setUserIndex(static_cast<int>(i));
  b.body->setLinearVelocity(bt(twist.v_WB));
  b.body->setAngularVelocity(bt(twist.w_WB));
  v->v0 = twist.v_WB;
  v->last.pose = pose;
  v->last.twist = twist;
  bullet_->world.addRigidBody(b.body.get());
  bullet_->bodies.push_back(std::move(b));
  vessels_.push_back(std::move(v));
}

void Data::bind_wave_field(const Model& m) {
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    VesselData& v = *vessels_[i];
    v.panel_state.bind(*m.field);
    const VesselDef& vm = *m.vessels[i];
    v.bounds =
        plausibility_bounds(*m.field, *vm.hull, v.reference_speed_m_s, m.options.gravity_m_s2);
    for (std::size_t k = 0; k < vm.elements.size(); ++k)
      vm.elements[k]->rebind(*m.field, v.element_state[k].get());
  }
}

buoyancy::Pose Data::pose(std::size_t i) const {
  const btTransform& tr = bullet_->bodies[i].body->getCenterOfMassTransform();
  buoyancy::Pose p;
  p.p_WB = eig(tr.getOrigin());
  p.R_WB = eig(tr.getBasis());
  return p;
}

buoyancy::Twist Data::twist(std::size_t i) const {
  const btRigidBody& b = *bullet_->bodies[i].body;
  buoyancy::Twist t;
  t.v_WB = eig(b.getLinearVelocity());
  t.w_WB = eig(b.getAngularVelocity());
  return t;
}

void Data::set_pose(std::size_t i, const buoyancy::Pose& pose, const buoyancy::Twist& twist) {
  VesselData& vs = *vessels_.at(i);
  vs.v0 = twist.v_WB;
  if (twist.v_WB.norm() > vs.reference_speed_m_s) {  // the speed bound's 2 U₀ term grows
    vs.bounds.max_speed_m_s += 2.0 * (twist.v_WB.norm() - vs.reference_speed_m_s);
    vs.reference_speed_m_s = twist.v_WB.norm();
  }
  vs.applied_impulse.setZero();
  vs.max_penetration = 0.0;
  vs.contact_substeps = 0;
  vs.last_contact_step = -1;
  btRigidBody& b = *bullet_->bodies[i].body;
  btTransform tr;
  tr.setIdentity();
  tr.setOrigin(bt(pose.p_WB));
  tr.setBasis(bt(pose.R_WB));
  b.setCenterOfMassTransform(tr);
  b.getMotionState()->setWorldTransform(tr);
  b.setLinearVelocity(bt(twist.v_WB));
  b.setAngularVelocity(bt(twist.w_WB));
  b.clearForces();
}

ContactStats Data::contact_stats(const Model& m, std::size_t i) const {
  const VesselData& v = *vessels_.at(i);
  ContactStats c;
  c.max_penetration_m = v.max_penetration;
  c.contact_substeps = v.contact_substeps;
  c.impulse_W = m.vessels[i]->hull->mass_kg * (twist(i).v_WB - v.v0) - v.applied_impulse;
  return c;
}

// ---------------------------------------------------------------------------------------------
// stages

void read_bodies(const Model& m, Data& d) {
  for (std::size_t i = 0; i < d.vessels_.size(); ++i) {
    VesselData& v = *d.vessels_[i];
    ForceInput& in = v.input;
    in.t = d.time_;
    in.dt = m.options.substep_s;
    in.field = m.field.get();
    in.vessel = m.vessels[i].get();
    in.pose = d.pose(i);
    in.twist = d.twist(i);
    in.v_B = in.pose.R_WB.transpose() * in.twist.v_WB;
    in.w_B = in.pose.R_WB.transpose() * in.twist.w_WB;
  }
}

void sample_waves(const Model& m, VesselData& v, std::size_t i) {
  const auto t0 = clock::now();
  const ForceInput& in = v.input;
  buoyancy::sample_waves(m.vessels[i]->panels, v.panel_state, *m.field, in.t, in.pose,
                         m.options.panels);
  v.last.eta_at_cg_m = m.field->elevation(in.pose.p_WB.x(), in.pose.p_WB.y(), in.t);
  v.profile.sample_waves_s = seconds_since(t0);
}

void clip_panels(const Model& m, VesselData& v, std::size_t i) {
  const auto t0 = clock::now();
  buoyancy::clip_panels(m.vessels[i]->panels, v.panel_state);
  v.profile.clip_panels_s = seconds_since(t0);
}

void apply_force_elements(const Model& m, VesselData& v, std::size_t i) {
  const auto t0 = clock::now();
  const VesselDef& vm = *m.vessels[i];
  const ForceInput& in = v.input;
  // actuator dynamics first: the shaft and the rudder move toward the commands over dt
  v.actuators.update(v.controls, in.dt);
  v.last.hydro = buoyancy::PanelResult{};
  v.last.actuators = ActuatorForces{};
  v.total_B = BodyWrench{};
  for (std::size_t k = 0; k < vm.elements.size(); ++k) {
    BodyWrench w;
    vm.elements[k]->add_wrench(in, v, v.element_state[k].get(), w);
    v.element_wrench[k] = w;
    v.total_B += w;
  }
  // telemetry sums, world axes
  buoyancy::PanelResult& h = v.last.hydro;
  h.total = h.pressure;
  h.total += h.pressure_drag;
  h.total += h.friction;
  h.total += h.hull_damping;
  ActuatorForces& a = v.last.actuators;
  a.force_B = a.propeller_force_B + a.rudder_force_B;
  a.torque_B = a.propeller_torque_B + a.rudder_torque_B;
  v.last.controls = v.controls;
  v.profile.force_elements_s = seconds_since(t0);
}

void precondition_added_mass(const Model& m, VesselData& v, std::size_t i) {
  const auto t0 = clock::now();
  // added mass: F_applied = M (M + A)⁻¹ F in body axes (DESIGN.md, physics model 4), so that
  // Bullet, integrating M a = F_applied, solves (M + A) a = F
  Eigen::Matrix<double, 6, 1> f_B;
  f_B << v.total_B.force_B, v.total_B.torque_B;
  const Eigen::Matrix<double, 6, 1> fa = m.vessels[i]->precondition * f_B;
  const Eigen::Matrix3d& R = v.input.pose.R_WB;
  v.applied_force_W = R * fa.head<3>();
  v.applied_torque_W = R * fa.tail<3>();
  v.profile.added_mass_s = seconds_since(t0);
}

void bullet_substep(const Model& m, Data& d) {
  const auto t0 = clock::now();
  Data::Bullet& B = *d.bullet_;
  const double dt = m.options.substep_s;
  for (std::size_t i = 0; i < d.vessels_.size(); ++i) {
    VesselData& v = *d.vessels_[i];
    btRigidBody& b = *B.bodies[i].body;
    b.clearForces();
    v.applied_impulse += v.applied_force_W * dt;  // Bullet: v += F dt / m (before contacts)
    b.applyCentralForce(bt(v.applied_force_W));
    b.applyTorque(bt(v.applied_torque_W));
  }
  // maxSubSteps = 0: one internal step of exactly substep_s; our own counter keeps time exact
  B.world.stepSimulation(dt, 0);
  // deepest penetration per vessel from the contact manifolds of the substep just taken
  const int n = B.dispatcher.getNumManifolds();
  for (int k = 0; k < n; ++k) {
    const btPersistentManifold* mf = B.dispatcher.getManifoldByIndexInternal(k);
    double deepest = 0.0;
    for (int c = 0; c < mf->getNumContacts(); ++c)
      deepest = std::max(deepest, -double(mf->getContactPoint(c).getDistance()));
    if (!(deepest > 0.0)) continue;
    for (const btCollisionObject* o : {mf->getBody0(), mf->getBody1()}) {
      const int i = o->getUserIndex();
      if (i < 0 || i >= int(d.vessels_.size())) continue;
      VesselData& v = *d.vessels_[std::size_t(i)];
      v.max_penetration = std::max(v.max_penetration, deepest);
      if (v.last_contact_step != d.steps_) ++v.contact_substeps;
      v.last_contact_step = d.steps_;
    }
  }
  d.profile_.bullet_s = seconds_since(t0);
}

void check_state(const Model& m, Data& d) {
  const auto t0 = clock::now();
  for (std::size_t i = 0; i < d.vessels_.size(); ++i) {
    VesselData& v = *d.vessels_[i];
    const ForceInput& in = v.input;
    const Eigen::Vector3d& F = v.applied_force_W;
    const Eigen::Vector3d& M = v.applied_torque_W;
    if (!F.allFinite() || !M.allFinite() || !in.pose.p_WB.allFinite() ||
        !in.twist.v_WB.allFinite()) {
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "non-finite state at t = %.4f s, vessel '%s': position (%g, %g, %g), "
                    "velocity (%g, %g, %g), last force (%g, %g, %g) N, moment (%g, %g, %g) N m",
                    in.t, m.vessels[i]->name.c_str(), in.pose.p_WB.x(), in.pose.p_WB.y(),
                    in.pose.p_WB.z(), in.twist.v_WB.x(), in.twist.v_WB.y(), in.twist.v_WB.z(),
                    F.x(), F.y(), F.z(), M.x(), M.y(), M.z());
      throw NonFiniteState(msg);
    }
    // a finite blow-up: G far above the water or moving faster than the sea and hull allow
    const double height = in.pose.p_WB.z(), speed = in.twist.v_WB.norm();
    if (height > v.bounds.max_height_m || speed > v.bounds.max_speed_m_s) {
      char msg[640];
      std::snprintf(msg, sizeof msg,
                    "implausible state at t = %.4f s, vessel '%s': %s (bound %.4g %s; "
                    "docs/engine.md, \"Plausibility guard\"): position (%g, %g, %g), "
                    "velocity (%g, %g, %g), last force (%g, %g, %g) N, moment (%g, %g, %g) N m",
                    in.t, m.vessels[i]->name.c_str(),
                    height > v.bounds.max_height_m ? "G is too high above the still water"
                                                   : "G moves too fast",
                    height > v.bounds.max_height_m ? v.bounds.max_height_m : v.bounds.max_speed_m_s,
                    height > v.bounds.max_height_m ? "m" : "m/s", in.pose.p_WB.x(),
                    in.pose.p_WB.y(), in.pose.p_WB.z(), in.twist.v_WB.x(), in.twist.v_WB.y(),
                    in.twist.v_WB.z(), F.x(), F.y(), F.z(), M.x(), M.y(), M.z());
      throw ImplausibleState(msg);
    }
    v.last.pose = in.pose;
    v.last.twist = in.twist;
  }
  ++d.steps_;
  d.time_ = double(d.steps_) * m.options.substep_s;
  // stateful elements advance once per substep from the new kinematics
  for (std::size_t i = 0; i < d.vessels_.size(); ++i) {
    VesselData& v = *d.vessels_[i];
    const VesselDef& vm = *m.vessels[i];
    bool any = false;
    for (const auto& s : v.element_state) any = any || s != nullptr;
    if (!any) continue;
    ForceInput in = v.input;
    in.t = d.time_;
    in.pose = d.pose(i);
    in.twist = d.twist(i);
    in.v_B = in.pose.R_WB.transpose() * in.twist.v_WB;
    in.w_B = in.pose.R_WB.transpose() * in.twist.w_WB;
    for (std::size_t k = 0; k < vm.elements.size(); ++k)
      if (v.element_state[k]) vm.elements[k]->advance(in, v.element_state[k].get());
  }
  d.profile_.check_state_s = seconds_since(t0);
}

namespace {
// stages 1–4 of vessels [b, e)
struct VesselStages {
  const Model* m;
  Data* d;
  void operator()(std::size_t b, std::size_t e) const {
    for (std::size_t i = b; i < e; ++i) {
      VesselData& v = d->vessel(i);
      sample_waves(*m, v, i);
      clip_panels(*m, v, i);
      apply_force_elements(*m, v, i);
      precondition_added_mass(*m, v, i);
    }
  }
};
}  // namespace

void step(const Model& m, Data& d) {
  const auto t0 = clock::now();
  read_bodies(m, d);
  const VesselStages stages{&m, &d};
  const std::size_t n = d.vessels_.size();
  if (m.options.pool && n > 1 && m.options.pool->size() > 1) {
    // a reference wrapper: two pointers fit std::function's local storage (no allocation)
    m.options.pool->parallel_for(n, std::cref(stages));
  } else {
    stages(0, n);
  }
  StepProfile p;
  for (std::size_t i = 0; i < n; ++i) p += d.vessels_[i]->profile;
  bullet_substep(m, d);
  p.bullet_s = d.profile_.bullet_s;
  check_state(m, d);
  p.check_state_s = d.profile_.check_state_s;
  p.step_s = seconds_since(t0);
  d.profile_ = p;
}

}  // namespace seaway::engine
