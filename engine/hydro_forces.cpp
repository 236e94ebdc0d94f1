#include "engine/hydro_forces.h"

#include <algorithm>
#include <optional>

#include "engine/step.h"
#include "hydro/scattered_excitation.h"

namespace seaway::engine {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

hydro::InterpolationOptions hold_speed() {
  hydro::InterpolationOptions o;
  o.hold_speed = true;
  return o;
}

// The speed inside the data's range (the database's nearest speed outside it).
double clamp_speed(const hydro::Database& db, double U) {
  if (db.speeds.empty()) return U;
  return std::clamp(U, db.speeds.front().speed_m_s, db.speeds.back().speed_m_s);
}

struct RadiationState final : ElementState {
  std::optional<hydro::RadiationMemory> memory;
  std::optional<hydro::RadiationConvolution> convolution;
  Vector6d mu = Vector6d::Zero();  // the memory wrench at the current time
  bool started = false;
  Vector6d step(const Vector6d& nu) { return memory ? memory->step(nu) : convolution->step(nu); }
};

struct DiffractionState final : ElementState {
  std::optional<hydro::ScatteredExcitation> excitation;
};

}  // namespace

RadiationElement::RadiationElement(std::shared_ptr<const hydro::Database> db, double U,
                                   double substep_s, bool convolution)
    : db_(std::move(db)), h_(substep_s), convolution_(convolution) {
  const double u = clamp_speed(*db_, U);
  kernel_ = hydro::radiation_kernel(*db_, u);
  if (!convolution_) ss_ = hydro::fit_state_space(kernel_, {}, db_.get(), u);
  a_inf_ = hydro::added_mass_inf_at(*db_, u, hold_speed());
  b_inf_ = hydro::damping_inf_at(*db_, u, hold_speed());
}

void RadiationElement::contribute_added_mass(Matrix6d& A) const {
  A = a_inf_;  // A(∞) replaces the hull's constant estimate
}

std::unique_ptr<ElementState> RadiationElement::make_state(const VesselDef&) const {
  auto s = std::make_unique<RadiationState>();
  if (convolution_)
    s->convolution.emplace(kernel_, h_);
  else
    s->memory.emplace(ss_, h_);
  return s;
}

void RadiationElement::add_wrench(const ForceInput& in, VesselData&, ElementState* state,
                                  BodyWrench& acc) const {
  auto& s = *static_cast<RadiationState*>(state);
  Vector6d nu;
  nu << in.v_B, in.w_B;
  if (!s.started) {  // the memory starts from rest at the first substep: record ν(t₀)
    s.mu = s.step(nu);
    s.started = true;
  }
  // −B(∞) ν + μ(t), μ = −∫K ν dτ (the memory's wrench carries its sign)
  const Vector6d f = -b_inf_ * nu + s.mu;
  acc.force_B += f.head<3>();
  acc.torque_B += f.tail<3>();
}

void RadiationElement::advance(const ForceInput& in, ElementState* state) const {
  auto& s = *static_cast<RadiationState*>(state);
  if (!s.started) return;
  Vector6d nu;
  nu << in.v_B, in.w_B;
  s.mu = s.step(nu);
}

bool has_scattered_excitation(const hydro::Database& db) {
  return !db.speeds.empty() && !db.speeds.front().scattered.empty();
}

DiffractionElement::DiffractionElement(std::shared_ptr<const hydro::Database> db, double U)
    : db_(std::move(db)), U_(clamp_speed(*db_, U)) {}

std::unique_ptr<ElementState> DiffractionElement::make_state(const VesselDef&) const {
  return std::make_unique<DiffractionState>();
}

void DiffractionElement::rebind(const ocean::WaveField& field, ElementState* state) const {
  auto& s = *static_cast<DiffractionState*>(state);
  hydro::InterpolationOptions o = hold_speed();
  o.frequency_tail = true;  // components outside the data's range: the documented tail
  s.excitation.emplace(*db_, field, U_, o);
}

void DiffractionElement::add_wrench(const ForceInput& in, VesselData&, ElementState* state,
                                    BodyWrench& acc) const {
  const auto& s = *static_cast<const DiffractionState*>(state);
  if (!s.excitation || s.excitation->components() == 0) return;
  const Vector6d f = s.excitation->wrench(in.pose.p_WB, in.pose.R_WB, in.t);
  acc.force_B += f.head<3>();
  acc.torque_B += f.tail<3>();
}

}  // namespace seaway::engine
