// Strip theory for Wigley III (hydro/strip_theory.h): 40 stations, 3 speeds (Fn 0, 0.2, 0.3),
// 13 headings (0…180°), 40 frequencies, one core. Goal (issue 15): ≤ 2 s for the whole
// database. Baseline: one section solve (20 panels per half, the Wigley midship section, one
// frequency) — the unit of work; the ratio says how many section solves the whole run costs,
// and SectionSolve/per_section_frequency reports that unit's own rate.
#include <benchmark/benchmark.h>

#include <numbers>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "hydro/hull_sections.h"
#include "hydro/section_solver.h"
#include "hydro/strip_theory.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;

struct Setup {
  buoyancy::Hull hull = config::load_hull("wigley3");
  HullStations hs = cut_stations(hull, 40, 20, 9.81);
  StripTheoryOptions opts;
  Setup() {
    opts.stations = 40;
    opts.panels = 20;
    opts.froude_numbers = {0.0, 0.2, 0.3};
    for (int i = 0; i < 13; ++i) opts.headings_rad.push_back(std::numbers::pi * i / 12.0);
    for (int i = 0; i < 40; ++i) opts.omegas_rad_s.push_back(1.5 + 13.5 * i / 39.0);
  }
};
Setup& setup() {
  static Setup s;
  return s;
}

void StripTheory_baseline_section_solve(benchmark::State& st) {
  Setup& s = setup();
  const Section& mid = s.hs.sections[20];
  double w = 5.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(section_coefficients(mid, w, 1000.0, 9.81));
    w = w == 5.0 ? 5.001 : 5.0;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(StripTheory_baseline_section_solve)->Name("StripTheory/baseline_section_solve");

void StripTheory_wigley3_full(benchmark::State& st) {
  Setup& s = setup();
  for (auto _ : st) benchmark::DoNotOptimize(strip_theory(s.hull, s.opts));
  st.SetItemsProcessed(st.iterations());
  // the section solves it makes: 40 stations × (40 radiation + 1 infinite + 40 excitation)
  st.counters["section_solves"] = 40.0 * (40 + 1 + s.opts.excitation_grid);
}
BENCHMARK(StripTheory_wigley3_full)
    ->Name("StripTheory/wigley3_40st_3U_13beta_40w")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
