// ctest-labels: physics
// The Bullet world against analytic results (shared/reference/README.md, "Ship motion
// basics"): free-floating equilibrium, heave decay period T3 = 2π √((m + A33)/(ρ g A_wp)) and
// damping ratio from the logarithmic decrement, stability with A33/m = 2 over 10 minutes, and
// the roll period T4 = 2π k44/√(g GM_T) with k44 including the added inertia.
#include "engine/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/hydrostatics.h"
#include "config/hull_json.h"

namespace seaway::engine {
namespace {

constexpr double kRho = 1025, kG = 9.81;
constexpr double kL = 30, kB = 10, kT = 2;

buoyancy::Hull box(const std::string& extra) {
  const std::string j =
      R"({"name": "box", "geometry": {"generator": "box", "length_m": 30, "beam_m": 10,
      "depth_m": 4, "nx": 15, "ny": 5, "nz": 4}, "water_density_kg_m3": 1025, "float_at_draft_m": 2,
      "kg_m": 2.0, "gyradii_m": [3.5, 7.5, 7.5],
      "panel_drag": {"cd_pressure": 0, "cd_suction": 0, "skin_friction": false})" +
      extra + "}";
  return config::read_hull(nlohmann::json::parse(j), "box.json", ".");
}

std::shared_ptr<const ocean::WaveField> calm() {
  ocean::WaveFieldOptions o;
  o.density_kg_m3 = kRho;
  return std::make_shared<ocean::WaveField>(std::vector<ocean::WaveComponent>{}, o);
}

Pose at_draft(const buoyancy::Hull& h, double draft, double heel = 0) {
  Pose p;
  p.p_WB = Eigen::Vector3d(0, 0, h.cg_H.z() - draft);
  p.R_WB = Eigen::AngleAxisd(heel, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return p;
}

struct Decay {
  double period = 0, zeta = 0;
  int crossings = 0;
};

// period from mean-level crossings, damping ratio from successive peak ratios
Decay analyse(const std::vector<double>& x, double dt, double mean) {
  Decay d;
  std::vector<double> ups, peaks;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if (a < 0 && b >= 0) ups.push_back((i - 1 + a / (a - b)) * dt);
    if (x[i] - mean > 0 && x[i] >= x[i - 1] && x[i] > x[i + 1]) peaks.push_back(x[i] - mean);
  }
  d.crossings = static_cast<int>(ups.size());
  if (ups.size() > 2) d.period = (ups.back() - ups.front()) / (ups.size() - 1);
  if (peaks.size() > 3) {
    const double delta = std::log(peaks[0] / peaks[3]) / 3.0;  // logarithmic decrement
    d.zeta = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  }
  return d;
}

TEST(World, ReleasedHullSettlesAtItsHydrostaticDraft) {
  const auto h = box(R"(, "damping": {"linear": [0, 0, 4e5, 1e7, 1e8, 0]})");
  World w(calm());
  w.add_vessel(h, "box", at_draft(h, 1.8));  // released 0.2 m high
  w.run_until(60.0);
  const auto eq = buoyancy::solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, kRho, kG);
  const double draft = h.cg_H.z() - w.state(0).pose.p_WB.z();
  EXPECT_NEAR(draft, eq.hydrostatics.attitude.draft_m, 0.005 * eq.hydrostatics.attitude.draft_m);
  EXPECT_NEAR(draft, kT, 0.005 * kT);
}

TEST(World, HeaveDecayPeriodAndDampingWithAddedMass) {
  const double m = kRho * kL * kB * kT, a33 = 2.0 * m;  // A33/m = 2
  const double c33 = kRho * kG * kL * kB;
  const double zeta = 0.05, b33 = 2 * zeta * std::sqrt((m + a33) * c33);
  char extra[256];
  std::snprintf(
      extra, sizeof extra,
      R"(, "added_mass": [0, 0, %.9g, 0, 0, 0], "damping": {"linear": [0, 0, %.9g, 0, 0, 0]})", a33,
      b33);
  const auto h = box(extra);
  World w(calm());
  w.add_vessel(h, "box", at_draft(h, kT - 0.1));
  std::vector<double> z;
  const int n = static_cast<int>(600.0 / w.substep());  // 10 minutes
  for (int i = 0; i < n; ++i) {
    w.step();
    z.push_back(w.state(0).pose.p_WB.z());
    ASSERT_TRUE(std::isfinite(z.back()));
  }
  const double t3 = 2 * M_PI * std::sqrt((m + a33) / c33);
  const std::vector<double> first(z.begin(), z.begin() + static_cast<long>(6 * t3 / w.substep()));
  const Decay d = analyse(first, w.substep(), h.cg_H.z() - kT);
  EXPECT_NEAR(d.period, t3 * std::sqrt(1 - zeta * zeta), 0.02 * t3) << "crossings " << d.crossings;
  EXPECT_NEAR(d.zeta, zeta, 0.05 * zeta);
  // stable over 10 minutes: decayed, not grown
  EXPECT_LT(std::abs(z.back() - (h.cg_H.z() - kT)), 1e-4);
}

TEST(World, RollDecayPeriodWithAddedInertia) {
  const double m = kRho * kL * kB * kT, kxx = 3.5, a44 = 0.3 * m * kxx * kxx;
  char extra[256];
  std::snprintf(
      extra, sizeof extra,
      R"(, "added_mass": [0, 0, 0, %.9g, 0, 0], "damping": {"linear": [0, 0, 0, 0, 0, 0]})", a44);
  const auto h = box(extra);
  World w(calm());
  w.add_vessel(h, "box", at_draft(h, kT, 3.0 * M_PI / 180));
  std::vector<double> roll;
  for (int i = 0; i < static_cast<int>(60.0 / w.substep()); ++i) {
    w.step();
    const Eigen::Matrix3d R = w.state(0).pose.R_WB;
    roll.push_back(std::atan2(R(2, 1), R(2, 2)));
  }
  const auto eq = buoyancy::solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, kRho, kG);
  const double gm = eq.hydrostatics.gm_t_m;  // KB + BM − KG = 1 + 4.1667 − 2
  EXPECT_NEAR(gm, 1 + 100.0 / 24.0 - 2.0, 1e-6);
  const double k44 = std::sqrt(kxx * kxx + a44 / m);
  const double t4 = 2 * M_PI * k44 / std::sqrt(kG * gm);
  const Decay d = analyse(roll, w.substep(), 0.0);
  EXPECT_NEAR(d.period, t4, 0.03 * t4) << "crossings " << d.crossings;
}

}  // namespace
}  // namespace seaway::engine
