// ctest-labels: unit
// Model vs state: an evaluation allocates nothing once the state is bound to the field, and
// the same inputs give bit-identical wrenches (determinism). Bundled hulls float: at their
// hydrostatic equilibrium the panel pressure force is m g upward with no moment about G.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "buoyancy/hull.h"
#include "buoyancy/hydrostatics.h"
#include "buoyancy/panel_forces.h"
#include "config/hull_json.h"
#include "ocean/sea_state.h"

namespace {
std::atomic<long> g_allocations{0};
}

// Counting global allocator (not under AddressSanitizer, which owns operator new).
#if !defined(__SANITIZE_ADDRESS__)
#define SEAWAY_COUNT_ALLOCATIONS 1
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
#endif

namespace seaway::buoyancy {
namespace {

ocean::SeaStateSpec sea_spec() {
  ocean::SeaStateSpec s;
  s.type = ocean::SeaType::kJonswap;
  s.hs_m = 3;
  s.tp_s = 9;
  s.spreading_s = 10;
  s.components = 32;
  s.seed = 5;
  return s;
}
ocean::WaveField sea() { return ocean::build_wave_field(sea_spec()); }

TEST(PanelState, EvaluationAllocatesNothing) {
#ifndef SEAWAY_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#endif
  const Hull h = config::load_hull("ship120");
  const PanelModel m(h);
  const long at_start = g_allocations.load();
  PanelState s(m);
  EXPECT_GT(g_allocations.load(), at_start);  // the counter is live
  const ocean::WaveField f = sea();
  Pose pose;
  pose.p_WB = Eigen::Vector3d(0, 0, h.cg_H.z() - 6.0);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(5, 0.3, 0.1);
  tw.w_WB = Eigen::Vector3d(0.01, 0.02, 0.0);
  evaluate_panels(m, s, f, 0.0, pose, tw);  // binds the field (allocates once)
  for (bool fast : {true, false}) {
    PanelOptions o;
    o.fast_kinematics = fast;
    const long before = g_allocations.load();
    for (int i = 0; i < 10; ++i) evaluate_panels(m, s, f, 0.1 * i, pose, tw, o);
    EXPECT_EQ(g_allocations.load() - before, 0) << "fast=" << fast;
  }
}

TEST(PanelState, Deterministic) {
  const Hull h = config::load_hull("box_barge");
  const PanelModel m(h);
  PanelState a(m), b(m);
  const ocean::WaveField f = sea();
  Pose pose;
  pose.p_WB = Eigen::Vector3d(3, 4, 0.4);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(1, 0, 0);
  const PanelResult ra = evaluate_panels(m, a, f, 12.5, pose, tw);
  const PanelResult rb = evaluate_panels(m, b, f, 12.5, pose, tw);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(ra.total.force_W[i], rb.total.force_W[i]);
    EXPECT_EQ(ra.total.torque_W[i], rb.total.torque_W[i]);
  }
}

TEST(PanelState, BundledHullsFloatUnderPanelForces) {
  for (const auto& name : bundled_hulls()) {
    const Hull h = config::load_hull(name);
    const Equilibrium e =
        solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, h.water_density_kg_m3, 9.81);
    const Eigen::Isometry3d T = attitude_pose(e.hydrostatics.attitude);
    Pose pose;
    pose.R_WB = T.linear();
    pose.p_WB = T * h.cg_H;
    ocean::WaveFieldOptions o;
    o.density_kg_m3 = h.water_density_kg_m3;
    const ocean::WaveField calm({}, o);
    const PanelModel m(h);
    PanelState s(m);
    const PanelResult r = evaluate_panels(m, s, calm, 0.0, pose, {});
    const double W = h.mass_kg * 9.81;
    EXPECT_NEAR(r.total.force_W.z() / W, 1.0, 1e-8) << name;
    EXPECT_NEAR(r.total.torque_W.norm() / (W * h.extent_m().x()), 0.0, 1e-8) << name;
  }
}

}  // namespace
}  // namespace seaway::buoyancy

namespace seaway::buoyancy {
namespace {

// Stage 1 bounds η at each vertex from the state's last sample (η moves by at most
// r (Σak |Δx| + Σaω |Δt|)) and skips the vertices that cannot be wet. The forces must be
// exactly those of a state without a past, which only has the highest crest r Σa to go by:
// the same vertices get wave kinematics, point by point the same numbers. Along a path with
// small steps, large jumps in time and place, a ramp, and a change of sea.
TEST(PanelState, BoundFromTheLastSampleChangesNothing) {
  const Hull hull = config::load_hull("ship120");
  const PanelModel m(hull);
  ocean::SeaStateSpec spec = sea_spec();
  spec.ramp_s = 20;
  const ocean::WaveField ramped = ocean::build_wave_field(spec);
  spec.ramp_s = 0;
  spec.hs_m = 5;
  spec.seed = 9;
  const ocean::WaveField rougher = ocean::build_wave_field(spec);
  PanelState tracked(m);
  std::size_t fewer = 0, samples = 0;
  const double keel = hull.cg_H.z() - 6.0;
  auto pose_at = [&](double t, double jump) {
    Pose p;
    p.p_WB = Eigen::Vector3d(6.0 * t + jump, 0.5 * t, keel + 0.4 * std::sin(0.7 * t));
    p.R_WB = (Eigen::AngleAxisd(0.3 * std::sin(0.5 * t), Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(0.05 * std::sin(0.9 * t), Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(0.15 * std::sin(0.45 * t), Eigen::Vector3d::UnitX()))
                 .toRotationMatrix();
    return p;
  };
  Twist tw;
  tw.v_WB = Eigen::Vector3d(6.0, 0.5, 0.1);
  tw.w_WB = Eigen::Vector3d(0.05, -0.01, 0.02);
  auto run = [&](const ocean::WaveField& f, double t0, double t1, double dt, double jump) {
    tracked.bind(f);
    for (double t = t0; t < t1; t += dt) {
      const Pose p = pose_at(t, jump);
      PanelState fresh(m);
      const PanelResult a = evaluate_panels(m, tracked, f, t, p, tw);
      const PanelResult b = evaluate_panels(m, fresh, f, t, p, tw);
      ASSERT_EQ(a.total.force_W, b.total.force_W) << "t " << t;
      ASSERT_EQ(a.total.torque_W, b.total.torque_W) << "t " << t;
      ASSERT_EQ(a.submerged_volume_m3, b.submerged_volume_m3);
      ASSERT_EQ(a.pieces, b.pieces);
      std::size_t na = 0, nb = 0;
      for (std::size_t i = 0; i < tracked.maybe.size(); ++i) {
        na += tracked.maybe[i];
        nb += fresh.maybe[i];
      }
      ASSERT_LE(na, nb);
      fewer += na < nb;
      ++samples;
    }
  };
  run(ramped, 0.0, 1.0, 0.005, 0.0);         // the ramp's start, small steps
  run(ramped, 18.0, 23.0, 0.05, 0.0);        // through the ramp's end
  run(ramped, 300.0, 310.0, 2.5, 500.0);     // large jumps in time and place
  run(rougher, 310.0, 312.0, 0.005, 500.0);  // another sea: the old bound must not be used
  // the bound is what makes stage 1 cheaper: it leaves vertices out most of the time
  EXPECT_GT(fewer, samples / 2) << fewer << " of " << samples;
}

}  // namespace
}  // namespace seaway::buoyancy
