// The cost of building a RadiationElement (engine/hydro_forces.h) for Wigley III with its
// strip-theory database (40 stations, Fn 0, 0.2, 0.3, 40 frequencies 0.8–30 rad/s) at Fn 0.3:
// the kernels (zero-speed and displacement-driven speed part) and their Hankel-SVD fits, first
// build in the process and memoised rebuild (issue 14/15: `seaway rao` and the regress
// catalogue build the same vessel many times). Baseline: one coupling's kernel K33 sampled
// from B33(ω) (hydro::kernel_from_damping, 600 samples) — the unit the build is made of.
#include <benchmark/benchmark.h>

#include <cmath>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "engine/hydro_forces.h"
#include "hydro/radiation_kernel.h"
#include "hydro/strip_theory.h"

namespace {

using namespace seaway;

struct Setup {
  buoyancy::Hull hull = config::load_hull("wigley3");
  hydro::Database db;
  double U = 0.3 * std::sqrt(9.81 * 3.0);
  Setup() {
    hydro::StripTheoryOptions o;
    o.stations = 40;
    o.froude_numbers = {0.0, 0.2, 0.3};
    o.headings_rad = {M_PI};
    for (int i = 0; i < 40; ++i) o.omegas_rad_s.push_back(0.8 * std::pow(30.0 / 0.8, i / 39.0));
    db = hydro::strip_theory(hull, o);
  }
};
Setup& setup() {
  static Setup s;
  return s;
}

void RadiationElement_baseline_kernel(benchmark::State& st) {
  Setup& s = setup();
  std::vector<double> b, ts;
  for (std::size_t k = 0; k < s.db.omegas_rad_s.size(); ++k)
    b.push_back(s.db.speeds.front().damping[k](2, 2));
  for (int k = 0; k < 600; ++k) ts.push_back(k * 0.013);
  for (auto _ : st)
    benchmark::DoNotOptimize(hydro::kernel_from_damping(s.db.omegas_rad_s, b, 3.0, 600.0, ts));
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(RadiationElement_baseline_kernel)->Name("RadiationElement/baseline_kernel_K33");

void RadiationElement_first_build(benchmark::State& st) {
  Setup& s = setup();
  for (auto _ : st) {
    // a fresh database object each time: the memo is keyed by the database's identity
    auto db = std::make_shared<const hydro::Database>(s.db);
    benchmark::DoNotOptimize(engine::RadiationElement(db, s.U, 1.0 / 200.0));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(RadiationElement_first_build)
    ->Name("RadiationElement/wigley3_fn03_first_build")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void RadiationElement_memoised(benchmark::State& st) {
  Setup& s = setup();
  auto db = std::make_shared<const hydro::Database>(s.db);
  const engine::RadiationElement first(db, s.U, 1.0 / 200.0);
  for (auto _ : st) benchmark::DoNotOptimize(engine::RadiationElement(db, s.U, 1.0 / 200.0));
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(RadiationElement_memoised)->Name("RadiationElement/wigley3_fn03_memoised");

}  // namespace
