#include "buoyancy/rao_vessel.h"

#include <cmath>
#include <exception>
#include <memory>

#include "buoyancy/encounter.h"
#include "core/thread_pool.h"

namespace seaway::buoyancy {

RaoMotion RaoVessel::motion(double x, double y, double heading, double speed, double t) const {
  RaoMotion m;
  bool present[kDofCount];
  for (int d = 0; d < kDofCount; ++d) present[d] = table_.has(static_cast<Dof>(d));
  for (const auto& c : field_.components()) {
    const std::complex<double> e = wave_factor(c, x, y, t);
    const double mu = encounter_angle(heading, c.direction_rad);
    for (int d = 0; d < kDofCount; ++d) {
      if (!present[d]) continue;
      m.x[d] += (table_.at(static_cast<Dof>(d), speed, mu, c.omega_rad_s) * e).real();
    }
  }
  return m;
}

RaoTable closed_form_table(const MainParticulars& p, const std::vector<double>& speeds,
                           const std::vector<double>& mus, const std::vector<double>& omegas) {
  std::vector<RaoTable::Entry> entries;
  for (double U : speeds)
    for (double mu : mus)
      for (double w : omegas) {
        const ClosedFormRao r = jensen_mansour_olsen(p, w, U, mu);
        const double c = std::cos(mu);
        const double pitch_phase = c < 0.0 ? -M_PI / 2 : (c > 0.0 ? M_PI / 2 : 0.0);
        entries.push_back({Dof::kHeave, U, mu, w, {r.heave_m_per_m, 0.0}});
        entries.push_back({Dof::kPitch, U, mu, w, std::polar(r.pitch_rad_per_m, pitch_phase)});
      }
  return RaoTable::from_entries(entries, "closed form");
}

RaoTable tabulate_responses(const std::vector<double>& speeds, const std::vector<double>& mus,
                            const std::vector<double>& omegas, const ResponseAtSpeed& make,
                            const std::string& label, bool parallel, const std::vector<Dof>& dofs) {
  // one model per speed, the speeds shared out over the process-wide pool; each speed's
  // entries land in their own slot, so the table does not depend on the thread count
  std::vector<std::vector<RaoTable::Entry>> per_speed(speeds.size());
  std::vector<std::exception_ptr> failed(speeds.size());
  auto build = [&](std::size_t b, std::size_t e) {
    for (std::size_t si = b; si < e; ++si) try {
        const double U = speeds[si];
        const std::function<Vector6c(double, double)> response = make(U);
        std::vector<RaoTable::Entry>& out = per_speed[si];
        out.reserve(dofs.size() * mus.size() * omegas.size());
        for (double mu : mus)
          for (double w : omegas) {
            const Vector6c x = response(w, mu);
            for (Dof d : dofs) out.push_back({d, U, mu, w, x(static_cast<int>(d))});
          }
      } catch (...) {
        failed[si] = std::current_exception();  // rethrown on the calling thread below
      }
  };
  if (parallel)
    ThreadPool::shared().parallel_for(speeds.size(), build);
  else
    build(0, speeds.size());
  for (const std::exception_ptr& f : failed)
    if (f) std::rethrow_exception(f);
  std::vector<RaoTable::Entry> entries;
  for (const auto& v : per_speed) entries.insert(entries.end(), v.begin(), v.end());
  return RaoTable::from_entries(entries, label);
}

RaoTable linear_model_table(const Hull& hull, const std::vector<double>& speeds,
                            const std::vector<double>& mus, const std::vector<double>& omegas,
                            const PanelLinearModelOptions& opts, bool parallel) {
  return tabulate_responses(
      speeds, mus, omegas,
      [&](double U) {
        auto model = std::make_shared<const PanelLinearModel>(hull, U, opts);
        return [model](double w, double mu) { return model->response(w, mu); };
      },
      "linear model", parallel);
}

}  // namespace seaway::buoyancy
