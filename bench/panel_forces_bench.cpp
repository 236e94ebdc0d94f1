// Panel forces of a ~4,000-triangle hull (assets/hulls/ship120, 4198 triangles) in a
// 32-component JONSWAP sea, one core, by stage: wave sampling (η at every vertex, incident
// pressure and orbital velocity at the vertices of wet triangles), clipping, integration.
// Goal (issues 4, 13): ≤ 150 µs per evaluation. Baseline: the same forces with the vertex pressures
// from the scalar WaveField::pressure() (which recomputes η) — the naive way.
#include <benchmark/benchmark.h>

#include "bench/ship120_fixture.h"
#include "buoyancy/hull.h"
#include "buoyancy/panel_forces.h"
#include "config/hull_json.h"
#include "ocean/sea_state.h"

namespace {

using namespace seaway;
using namespace seaway::buoyancy;

struct Setup {
  Hull hull;
  ocean::WaveField field;
  PanelModel* model = nullptr;
  PanelState* state = nullptr;
  Pose pose;
  Twist twist;
  Setup() {
    hull = bench::ship120();
    field = *bench::jonswap32();
    model = new PanelModel(hull);
    state = new PanelState(*model);
    // floating at its design draft (keel at −6 m), heading east, 6 m/s
    pose.p_WB = Eigen::Vector3d(0, 0, hull.cg_H.z() - 6.0);
    pose.R_WB = Eigen::Matrix3d::Identity();
    twist.v_WB = Eigen::Vector3d(6.0, 0, 0);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void PanelForces_baseline(benchmark::State& st) {
  Setup& s = setup();
  PanelOptions o;
  double t = 0;
  for (auto _ : st) {
    sample_waves(*s.model, *s.state, s.field, t, s.pose, o);
    for (std::size_t i = 0; i < s.state->x.size(); ++i)
      if (s.state->depth[i] > 0.0)
        s.state->p[i] = s.field.pressure({s.state->x[i], s.state->y[i], s.state->z[i]}, t);
    clip_panels(*s.model, *s.state);
    benchmark::DoNotOptimize(integrate_panels(*s.model, *s.state, s.field, t, s.pose, s.twist, o));
    t += 0.01;
  }
  st.SetItemsProcessed(st.iterations());
}

void PanelForces_total(benchmark::State& st) {
  Setup& s = setup();
  double t = 0;
  PanelResult r;
  for (auto _ : st) {
    r = evaluate_panels(*s.model, *s.state, s.field, t, s.pose, s.twist);
    benchmark::DoNotOptimize(r);
    t += 0.01;
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["pieces"] = double(r.pieces);
  st.counters["triangles"] = double(s.model->triangles.size());
  // vertices; those given pressure and velocity in the kinematics query (can be wet); wet ones
  double maybe = 0, wet = 0;
  for (std::size_t i = 0; i < s.state->x.size(); ++i) {
    maybe += s.state->maybe[i];
    wet += s.state->wet[i];
  }
  st.counters["vertices"] = double(s.state->x.size());
  st.counters["kin_points"] = maybe;
  st.counters["wet_vertices"] = wet;
}

void PanelForces_stage(benchmark::State& st, int stage) {
  Setup& s = setup();
  PanelOptions o;
  double t = 0;
  evaluate_panels(*s.model, *s.state, s.field, t, s.pose, s.twist);
  for (auto _ : st) {
    if (stage == 0) sample_waves(*s.model, *s.state, s.field, t, s.pose, o);
    if (stage == 1) clip_panels(*s.model, *s.state);
    s.state->integrals_fresh = false;  // integrate again (stage 3 keeps its result per sample)
    if (stage == 2)
      benchmark::DoNotOptimize(
          integrate_panels(*s.model, *s.state, s.field, t, s.pose, s.twist, o));
  }
  st.SetItemsProcessed(st.iterations());
}

void PanelForces_pressure_only(benchmark::State& st) {
  Setup& s = setup();
  PanelOptions o;
  o.panel_drag = false;
  o.hull_damping = false;
  double t = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(evaluate_panels(*s.model, *s.state, s.field, t, s.pose, s.twist, o));
    t += 0.01;
  }
  st.SetItemsProcessed(st.iterations());
}

const bool registered = [] {
  benchmark::RegisterBenchmark("PanelForces/baseline_scalar_field_pressure", PanelForces_baseline)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("PanelForces/total", PanelForces_total)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("PanelForces/pressure_only", PanelForces_pressure_only)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("PanelForces/stage1_sample_waves", PanelForces_stage, 0)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("PanelForces/stage2_clip", PanelForces_stage, 1)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("PanelForces/stage3_integrate", PanelForces_stage, 2)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  return true;
}();

}  // namespace
