#include "hydro/linear_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <memory>
#include <mutex>

#include "buoyancy/encounter.h"
#include "buoyancy/rao_vessel.h"
#include "core/error.h"
#include "hydro/radiation_kernel.h"

namespace seaway::hydro {

namespace {

// The panel forces the time domain applies to a hull WITH a database (engine/step.cpp:
// VesselModel): pressure (Froude–Krylov + hydrostatics), skin friction, the per-panel pressure
// drag of the steady forward flow only (the resistance) and the quadratic part of the hull
// damping — the oscillatory per-panel pressure drag and the hull file's linear damping stood
// in for radiation and are off (WorldOptions::database_pressure_drag = false, the default).
// The linearisation must be of the same forces, or the linear model would count
// the hull file's damping estimates on top of the database's radiation damping.
buoyancy::Hull panel_hull(const buoyancy::Hull& hull, const Database* db) {
  buoyancy::Hull h = hull;
  if (!db) return h;
  h.linear_damping.setZero();
  h.manoeuvring_damping.setZero();  // applied as hydro::manoeuvring_residual (response)
  return h;
}

// ... and the per-panel pressure drag on the steady forward flow only (the time domain's
// PanelModel::steady_pressure_drag for such a hull)
buoyancy::PanelLinearModelOptions panel_options(buoyancy::PanelLinearModelOptions o,
                                                const Database* db) {
  if (db) o.steady_pressure_drag = true;
  return o;
}

}  // namespace

LinearModel::LinearModel(const buoyancy::Hull& hull, const Database* db, double U,
                         const LinearModelOptions& opts)
    : hull_(panel_hull(hull, db)),
      panel_(hull_, U, panel_options(opts.panel, db)),
      db_(db),
      U_(U),
      opts_(opts) {
  if (db_) {
    validate(*db_, db_->source.empty() ? db_->label : db_->source);
    viscous_ = equivalent_viscous_damping(*db_, U_, panel_.mass());
    if (!hull.manoeuvring_damping.isZero()) {
      const double u = std::clamp(U_, db_->speeds.front().speed_m_s, db_->speeds.back().speed_m_s);
      manoeuvring_ = manoeuvring_residual(*db_, u, U_, hull.manoeuvring_damping);
    }
  }
}

double LinearModel::encounter_frequency(double omega, double mu) const {
  return panel_.encounter_frequency(omega, mu);
}

std::string LinearModel::label() const {
  if (!db_) return "constant estimates (hull file)";
  return std::string(method_name(db_->method)) + ": " + db_->label;
}

Vector6c LinearModel::excitation(double omega, double mu) const {
  Vector6c f = panel_.excitation(omega, mu);  // F_FK (+ orbital drag) from the panels
  if (db_ && !db_->speeds.front().scattered.empty())
    f += excitation_at(*db_, Excitation::kScattered, omega, mu, U_, opts_.interpolation);
  return f;
}

Eigen::Matrix<std::complex<double>, 6, 6> LinearModel::impedance(double we) const {
  SEAWAY_CHECK(db_ != nullptr, "LinearModel::impedance needs a database");
  we = std::abs(we);
  const Radiation r = radiation_at(*db_, we, U_, opts_.interpolation);
  const Matrix6d& M = panel_.mass();
  const Matrix6d& C = panel_.stiffness();
  // B_visc: the linearised panel/hull damping; the constant added mass of the hull file is
  // replaced by A(ω_e)
  // the database's viscous damping as the time domain applies it: one equivalent linear value,
  // at the roll natural frequency (hydro::equivalent_viscous_damping)
  const Matrix6d B = r.damping + viscous_ + panel_.damping();
  // the hull file's added mass beside A(ω_e) (what the database lacks, as in the time domain)
  const Matrix6d A = r.added_mass + panel_.added_mass();
  Eigen::Matrix<std::complex<double>, 6, 6> H;
  const std::complex<double> i(0.0, 1.0);
  for (int a = 0; a < 6; ++a)
    for (int c = 0; c < 6; ++c)
      H(a, c) = -we * we * (M(a, c) + A(a, c)) + i * we * B(a, c) + C(a, c);
  // the manoeuvring residual acts on the body-axes ν' = V ξ, V = iω I + U (e₃e₅ᵀ − e₂e₆ᵀ)
  // (w_B = ż + Uθ, v_B = ẏ − Uψ), as in the time domain
  for (int a = 0; a < 6; ++a) {
    for (int c = 0; c < 6; ++c) H(a, c) += i * we * manoeuvring_(a, c);
    H(a, 4) += U_ * manoeuvring_(a, 2);
    H(a, 5) -= U_ * manoeuvring_(a, 1);
  }
  return H;
}

Vector6c LinearModel::response(double omega, double mu) const {
  if (!db_) return panel_.response(omega, mu);
  return impedance(encounter_frequency(omega, mu)).fullPivLu().solve(excitation(omega, mu));
}

buoyancy::RaoTable linear_model_table(const buoyancy::Hull& hull, const Database* db,
                                      const std::vector<double>& speeds,
                                      const std::vector<double>& mus,
                                      const std::vector<double>& omegas,
                                      const LinearModelOptions& opts, bool parallel) {
  LinearModelOptions o = opts;
  o.interpolation.hold_speed = true;
  o.interpolation.frequency_tail = true;
  return buoyancy::tabulate_responses(
      speeds, mus, omegas,
      [&](double U) {
        auto model = std::make_shared<const LinearModel>(hull, db, U, o);
        return [model](double w, double mu) { return model->response(w, mu); };
      },
      db ? "linear model (" + std::string(method_name(db->method)) + ")" : "linear model",
      parallel);
}

}  // namespace seaway::hydro

namespace seaway::hydro {

LinearResponder::LinearResponder(const buoyancy::Hull& hull, const Database& db,
                                 const std::vector<double>& speeds, const std::vector<double>& mus,
                                 const std::vector<double>& omegas, const LinearModelOptions& opts,
                                 bool parallel)
    : speeds_(speeds), models_(speeds.size()) {
  SEAWAY_CHECK(!speeds.empty() && std::is_sorted(speeds.begin(), speeds.end()),
               "LinearResponder: speeds must be ascending and not empty");
  LinearModelOptions o = opts;
  o.interpolation.hold_speed = true;
  o.interpolation.frequency_tail = true;
  // the models are built on the table's threads (one per speed) and kept
  std::mutex mu_models;
  excitation_ = buoyancy::tabulate_responses(
      speeds, mus, omegas,
      [&](double U) {
        auto model = std::make_shared<const LinearModel>(hull, &db, U, o);
        {
          const std::lock_guard<std::mutex> lock(mu_models);
          const auto at = std::find(speeds_.begin(), speeds_.end(), U) - speeds_.begin();
          models_[static_cast<std::size_t>(at)] = model;
        }
        return [model](double w, double m) { return model->excitation(w, m); };
      },
      "excitation (" + std::string(method_name(db.method)) + ")", parallel,
      {buoyancy::Dof::kSurge, buoyancy::Dof::kSway, buoyancy::Dof::kHeave, buoyancy::Dof::kRoll,
       buoyancy::Dof::kPitch, buoyancy::Dof::kYaw});
  label_ = "linear model (" + std::string(method_name(db.method)) + ")";
}

Vector6c LinearResponder::response(double U, double mu, double w, double k) const {
  // the bracketing speeds and the weight of the upper one
  std::size_t s = 0;
  double t = 0.0;
  if (speeds_.size() > 1 && U > speeds_.front()) {
    if (U >= speeds_.back()) {
      s = speeds_.size() - 2;
      t = 1.0;
    } else {
      s = static_cast<std::size_t>(std::upper_bound(speeds_.begin(), speeds_.end(), U) -
                                   speeds_.begin() - 1);
      t = (U - speeds_[s]) / (speeds_[s + 1] - speeds_[s]);
    }
  }
  const double Uc = std::clamp(U, speeds_.front(), speeds_.back());
  const double we = buoyancy::encounter_frequency(w, k, Uc, mu);
  Eigen::Matrix<std::complex<double>, 6, 6> Z = models_[s]->impedance(we);
  if (t > 0.0) Z = (1.0 - t) * Z + t * models_[s + 1]->impedance(we);
  Vector6c F;
  for (int d = 0; d < buoyancy::kDofCount; ++d)
    F[d] = excitation_.at(static_cast<buoyancy::Dof>(d), Uc, mu, w);
  return Z.fullPivLu().solve(F);
}

}  // namespace seaway::hydro
