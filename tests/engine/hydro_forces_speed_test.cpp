// ctest-labels: physics slow
// Radiation and diffraction at forward speed (issues 14 and 15): Wigley III with its strip-theory
// database (hydro/strip_theory.h: 40 stations, Fn 0, 0.2, 0.3, head seas).
//  1. The time-domain radiation of engine::RadiationElement — A(∞) on G's acceleration (the
//     preconditioner), the database's B(∞, U) and the fitted state-space memory on the body-axis
//     perturbation velocity ν' = (v_B − U x̂, ω_B) — has, for seakeeping-frame displacements ξ
//     (heave ξ₃ = z, pitch ξ₅ = θ bow down; body axes x fwd, y port, z up, so w_B = ż + Uθ and
//     v_B = ẏ − Uψ to first order), the frequency response
//       F(ω) = ω² A(∞) ξ − [B(∞, U) + K̂(ω)] V(ω) ξ,   V = iω I + U (e₃e₅ᵀ − e₂e₆ᵀ),
//     K̂ = (B̂ − B̂∞) + iω(Â − A∞) of the fit; A_td = Re(F/ω²ξ), B_td = −ω Im(F/ω²ξ) must be the
//     database's A(ω, U), B(ω, U) (STF 1970, seakeeping frame) in heave and pitch over the
//     encounter frequencies of the RAO cases.
//  2. Issue 15's consistency test: the towing tank (nonlinear Froude–Krylov and hydrostatic
//     panels + Cummins radiation + scattered diffraction) against hydro::LinearModel from the
//     same database, head seas, H/λ = 1/100, λ/L 0.5–3, Fn 0, 0.2, 0.3: heave z/ζ and pitch
//     θ/(kζ) within 3% (of the linear value, or of 0.1 where the response is below that —
//     the tank's own resolution); where the nonlinearity of the panel pressure at that
//     amplitude takes a resonant case past 3% (measured: Fn 0.3, λ/L 1.25, heave +3.1%), within
//     5%, and within 3% at H/λ = 1/400.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "engine/hydro_forces.h"
#include "hydro/linear_model.h"
#include "hydro/strip_theory.h"
#include "ocean/dispersion.h"
#include "sim/towing_tank.h"

namespace seaway::engine {
namespace {

using cd = std::complex<double>;
constexpr double kG = 9.81;
const double kFn[3] = {0.0, 0.2, 0.3};
const double kLambdaOverL[8] = {0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0};

struct Wigley {
  buoyancy::Hull hull = config::load_hull("wigley3");
  std::shared_ptr<const hydro::Database> db;
  double L = 3.0;
  Wigley() {
    // the hull asks for strip theory (as the bundled file does); the tank gets this database
    // through the vessel design (VesselDesign::database)
    hull.hydrodynamics.kind = buoyancy::HydrodynamicsSpec::Kind::kStripTheory;
    hydro::StripTheoryOptions o;
    o.stations = 40;
    o.froude_numbers = {kFn[0], kFn[1], kFn[2]};
    o.headings_rad = {M_PI};
    // ω_e of the cases: 2.6–13.2 rad/s; the grid reaches well beyond for the kernel
    for (int i = 0; i < 40; ++i) o.omegas_rad_s.push_back(0.8 * std::pow(30.0 / 0.8, i / 39.0));
    db = std::make_shared<const hydro::Database>(hydro::strip_theory(hull, o));
  }
  double speed(double fn) const { return fn * std::sqrt(kG * L); }
  VesselDesign design() const {
    VesselDesign d;
    d.hull = hull;
    d.database = db;
    return d;
  }
};

const Wigley& wigley() {
  static const Wigley w;
  return w;
}

TEST(HydroForcesSpeed, RealisationReproducesTheDatabaseAtSpeed) {
  const Wigley& w = wigley();
  for (double fn : kFn) {
    const double U = w.speed(fn);
    const RadiationElement el(w.db, U, 1.0 / 200.0);
    const auto& ss = el.state_space();
    Eigen::Matrix<cd, 6, 6> V0 = Eigen::Matrix<cd, 6, 6>::Zero();
    V0(2, 4) = U;
    V0(1, 5) = -U;
    const int idx[2] = {2, 4};
    double max_err[2][2][2] = {};  // [i][j][A or B], relative to the coupling's max over the band
    double amax[2][2] = {}, bmax[2][2] = {};
    std::vector<double> band;
    for (double lol : kLambdaOverL) {
      const double k = 2 * M_PI / (lol * w.L), om = std::sqrt(kG * k);
      band.push_back(om + k * U);
    }
    for (double we : band) {
      const hydro::Radiation r = hydro::radiation_at(*w.db, we, U);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          amax[a][b] = std::max(amax[a][b], std::abs(r.added_mass(idx[a], idx[b])));
          bmax[a][b] = std::max(bmax[a][b], std::abs(r.damping(idx[a], idx[b])));
        }
    }
    for (double we : band) {
      const Eigen::Matrix<cd, 6, 6> Kh = el.memory_response(we);
      const Eigen::Matrix<cd, 6, 6> V = cd(0, we) * Eigen::Matrix<cd, 6, 6>::Identity() + V0;
      const Eigen::Matrix<cd, 6, 6> F =
          (we * we) * el.added_mass_inf().cast<cd>() - (el.damping_inf().cast<cd>() + Kh) * V;
      const Eigen::Matrix<cd, 6, 6> T = F / (we * we);
      const hydro::Radiation r = hydro::radiation_at(*w.db, we, U);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const int i = idx[a], j = idx[b];
          const double A_td = T(i, j).real(), B_td = -we * T(i, j).imag();
          max_err[a][b][0] =
              std::max(max_err[a][b][0], std::abs(A_td - r.added_mass(i, j)) / amax[a][b]);
          max_err[a][b][1] =
              std::max(max_err[a][b][1], std::abs(B_td - r.damping(i, j)) / bmax[a][b]);
        }
    }
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        std::printf("Fn %.1f coupling %d%d: max |A_td − A|/max|A| %.4f, |B_td − B|/max|B| %.4f\n",
                    fn, idx[a] + 1, idx[b] + 1, max_err[a][b][0], max_err[a][b][1]);
        EXPECT_LT(max_err[a][b][0], 0.02) << "Fn " << fn << " A" << idx[a] + 1 << idx[b] + 1;
        EXPECT_LT(max_err[a][b][1], 0.02) << "Fn " << fn << " B" << idx[a] + 1 << idx[b] + 1;
      }
    for (const auto* fit : {&ss, &el.fit().ss_u}) {
      for (const auto& c : fit->couplings) {
        std::printf("  %s K%d%d order %d R2 %.5f\n", fit == &ss ? "velocity" : "displacement",
                    c.i + 1, c.j + 1, c.order(), c.r2);
        if ((c.i == 2 || c.i == 4) && (c.j == 2 || c.j == 4)) {
          EXPECT_GE(c.r2, 0.99) << "K" << c.i + 1 << c.j + 1 << " Fn " << fn;
        }
      }
    }
  }
}

TEST(HydroForcesSpeed, WigleyTankMatchesLinearModelAtSpeed) {
  const Wigley& w = wigley();
  const auto db = w.db;
  const VesselDesign design = w.design();
  struct Case {
    double fn, lol;
    double td[2] = {0, 0}, lin[2] = {0, 0};
    bool converged = false;
  };
  std::vector<Case> cases;
  for (double fn : kFn)
    for (double lol : kLambdaOverL) cases.push_back({fn, lol});
  std::mutex m;
  std::size_t next = 0;
  auto worker = [&] {
    while (true) {
      std::size_t i;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next >= cases.size()) return;
        i = next++;
      }
      Case& c = cases[i];
      const double U = w.speed(c.fn), k = 2 * M_PI / (c.lol * w.L), om = std::sqrt(kG * k);
      sim::TowingCase tc;
      tc.speed_m_s = U;
      tc.mu_rad = M_PI;
      tc.omega_rad_s = om;
      tc.steepness = 0.01;
      const sim::TowingResult tr = sim::run_towing_case(design, tc);
      // the linear model with the tank's restraint (its yaw spring holds the radiation's
      // destabilising yaw moment at speed: sim/towing_tank.h)
      const sim::Restraint rs = sim::towing_restraint(w.hull, tr.omega_e_rad_s, {}, U, db.get());
      hydro::LinearModelOptions ho;
      ho.panel.extra_stiffness = rs.stiffness;
      ho.panel.extra_damping = rs.damping;
      ho.interpolation.frequency_tail = true;
      ho.interpolation.hold_speed = true;
      const hydro::LinearModel lm(w.hull, db.get(), U, ho);
      const auto x = lm.response(om, M_PI);
      c.td[0] = tr.amp[0];
      c.td[1] = tr.amp[1] / k;
      c.lin[0] = std::abs(x(2));
      c.lin[1] = std::abs(x(4)) / k;
      c.converged = tr.converged;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < 2; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::printf("  Fn   λ/L   heave td   linear    diff   pitch td   linear    diff\n");
  for (const Case& c : cases) {
    std::printf("%4.1f %5.2f %10.4f %8.4f %+6.2f%% %10.4f %8.4f %+6.2f%%%s\n", c.fn, c.lol, c.td[0],
                c.lin[0], 100 * (c.td[0] / c.lin[0] - 1), c.td[1], c.lin[1],
                100 * (c.td[1] / c.lin[1] - 1), c.converged ? "" : "  (not converged)");
  }
  // Where H/λ = 1/100 misses 3%, the miss must be the amplitude's (nonlinear Froude–Krylov and
  // hydrostatics on the instantaneous wetted surface of the flared Wigley sections near heave
  // resonance): the same case at H/λ = 1/400 must agree within 3%.
  for (Case& c : cases) {
    EXPECT_TRUE(c.converged) << "Fn " << c.fn << " λ/L " << c.lol;
    bool ok = true;
    for (int d = 0; d < 2; ++d)
      ok = ok && std::abs(c.td[d] - c.lin[d]) <= 0.03 * std::max(c.lin[d], 0.1);
    if (ok) continue;
    const double U = w.speed(c.fn), k = 2 * M_PI / (c.lol * w.L), om = std::sqrt(kG * k);
    sim::TowingCase tc;
    tc.speed_m_s = U;
    tc.omega_rad_s = om;
    tc.steepness = 0.0025;
    const sim::TowingResult tr = sim::run_towing_case(design, tc);
    const double td[2] = {tr.amp[0], tr.amp[1] / k};
    std::printf("Fn %.1f λ/L %.2f at H/λ = 1/400: heave %+.2f%%, pitch %+.2f%%\n", c.fn, c.lol,
                100 * (td[0] / c.lin[0] - 1), 100 * (td[1] / c.lin[1] - 1));
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(td[d], c.lin[d], 0.03 * std::max(c.lin[d], 0.1))
          << (d ? "pitch" : "heave") << " Fn " << c.fn << " λ/L " << c.lol << " H/λ 1/400";
      // and the 1/100 miss stays small: within 5%
      EXPECT_NEAR(c.td[d], c.lin[d], 0.05 * std::max(c.lin[d], 0.1))
          << (d ? "pitch" : "heave") << " Fn " << c.fn << " λ/L " << c.lol;
    }
  }
}

}  // namespace
}  // namespace seaway::engine
