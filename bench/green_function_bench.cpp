// The deep-water free-surface Green function (hydro/green_function.h): evaluations per second
// on one core over the (X, Y) range of the hemisphere panel method (X = KR ≤ 6, Y ≤ 6), against
// the plain baseline of one std::cyl_bessel_j(0, x) call — the ratio says how many Bessel J₀
// calls one G, ∇G evaluation costs (issue 25 asks for Green-function evaluations per second).
// The finite-depth wave part (hydro/green_function_depth.h) on the same footing, both of its
// evaluations. Also one complex dense LU at N = 1000 (the solve of a 1000-panel body at one
// frequency).
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "hydro/green_function.h"
#include "hydro/green_function_depth.h"

namespace {

using namespace seaway::hydro;

std::vector<std::pair<double, double>> points() {
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 16; ++j) p.push_back({0.1 * i, -0.05 - 0.4 * j});
  return p;
}

void GreenFunction_baseline_bessel_j0(benchmark::State& st) {
  const auto p = points();
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(std::cyl_bessel_j(0.0, p[k].first));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_baseline_bessel_j0)->Name("GreenFunction/baseline_bessel_j0");

void GreenFunction_deep_wave_green(benchmark::State& st) {
  const auto p = points();
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(deep_wave_green(1.0, p[k].first, p[k].second));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_deep_wave_green)->Name("GreenFunction/deep_wave_green_X0-6_Y0-6");

// The goal case's range (bench/panel_method_bench.cpp: a Wigley-form ship L 100 m, B 10 m,
// T 6.25 m at ω 0.2–2 rad/s): pairs of points on its wetted box, X = KR to 41, Y = −K(z+ζ) to
// 5; the formulas as first written (deep_pv_reference) are the baseline of the fast path here.
std::vector<std::array<double, 3>> ship_points() {
  std::vector<std::array<double, 3>> p;  // K, R, v
  unsigned h = 12345u;
  const auto u = [&h]() {
    h = h * 1664525u + 1013904223u;
    return double(h >> 8) / 16777216.0;
  };
  for (int f = 0; f < 26; ++f) {
    const double w = 0.2 + 1.8 * f / 25.0, K = w * w / 9.81;
    for (int i = 0; i < 256; ++i) {
      const double dx = 100.0 * (u() - u()), dy = 10.0 * (u() - u());
      p.push_back({K, std::sqrt(dx * dx + dy * dy), -6.25 * (u() + u())});
    }
  }
  return p;
}

void GreenFunction_ship_reference(benchmark::State& st) {
  const auto p = ship_points();
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& q = p[k];
    benchmark::DoNotOptimize(deep_pv_reference(q[0] * q[1], -q[0] * q[2]));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_ship_reference)->Name("GreenFunctionShip/baseline_deep_pv_reference");

void GreenFunction_ship_fast(benchmark::State& st) {
  const auto p = ship_points();
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& q = p[k];
    benchmark::DoNotOptimize(deep_pv(q[0] * q[1], -q[0] * q[2]));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_ship_fast)->Name("GreenFunctionShip/deep_pv");

void GreenFunction_ship_wave_green(benchmark::State& st) {
  const auto p = ship_points();
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& q = p[k];
    benchmark::DoNotOptimize(deep_wave_green(q[0], q[1], q[2]));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_ship_wave_green)->Name("GreenFunctionShip/deep_wave_green");

// The finite-depth wave part (hydro/green_function_depth.h) at Kh = 2 (h = 2, K = 1), source at
// mid-depth, field points over −h < z < 0 at R/h < 1/2 (the integral form: the deep-water
// function plus the smooth remainder by quadrature) and 1/2 ≤ R/h < 4 (John's series): both
// against the deep-water function on the same (R, z + ζ) points (the ratio is the cost of depth).
std::vector<std::array<double, 2>> depth_points(double r0, double r1) {
  std::vector<std::array<double, 2>> p;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 16; ++j) p.push_back({r0 + (r1 - r0) * i / 64.0, -0.02 - 1.95 * j / 16.0});
  return p;
}
void GreenFunction_depth(benchmark::State& st, double r0, double r1) {
  const FiniteDepthGreen g(1.0, 2.0);
  const auto p = depth_points(r0, r1);
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(g.wave(p[k][0], p[k][1], -1.0));
    k = (k + 1) % p.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK_CAPTURE(GreenFunction_depth, integral, 0.0, 1.0)
    ->Name("GreenFunction/finite_depth_Kh2_R0-0.5h");
BENCHMARK_CAPTURE(GreenFunction_depth, series, 1.0, 8.0)
    ->Name("GreenFunction/finite_depth_Kh2_R0.5h-4h");
void GreenFunction_depth_setup(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(FiniteDepthGreen(1.0, 2.0).k0());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(GreenFunction_depth_setup)->Name("GreenFunction/finite_depth_setup_per_frequency");

void PanelLU_baseline_complex_gemm_1000(benchmark::State& st) {
  using M = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic>;
  const M a = M::Random(1000, 1000), b = M::Random(1000, 1000);
  for (auto _ : st) {
    M c = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["GFLOP"] = 8.0 * 1e9 / 1e9;  // 8 N³ real flops for a complex product
}
BENCHMARK(PanelLU_baseline_complex_gemm_1000)
    ->Name("PanelLU/baseline_complex_gemm_1000")
    ->Unit(benchmark::kMillisecond);

void PanelLU_complex_lu_1000(benchmark::State& st) {
  using M = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic>;
  M a = M::Random(1000, 1000);
  a.diagonal().array() += 50.0;
  for (auto _ : st) {
    Eigen::PartialPivLU<M> lu(a);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["GFLOP"] = 8.0 / 3.0;  // (8/3) N³ real flops for a complex LU
}
BENCHMARK(PanelLU_complex_lu_1000)->Name("PanelLU/complex_lu_1000")->Unit(benchmark::kMillisecond);

}  // namespace
