#include "buoyancy/piece_kernel.h"

#include <cmath>

#include "core/cpu.h"

namespace seaway::buoyancy::detail {

namespace {

// four lanes in plain double arithmetic
struct V {
  double l[4];
  V() = default;
  explicit V(double d) : l{d, d, d, d} {}
  static V load(const double* p) {
    V v;
    for (int i = 0; i < 4; ++i) v.l[i] = p[i];
    return v;
  }
};
inline V operator+(const V& a, const V& b) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = a.l[i] + b.l[i];
  return r;
}
inline V operator-(const V& a, const V& b) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = a.l[i] - b.l[i];
  return r;
}
inline V operator*(const V& a, const V& b) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = a.l[i] * b.l[i];
  return r;
}
inline V sqrt(const V& a) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = std::sqrt(a.l[i]);
  return r;
}
inline V abs(const V& a) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = std::abs(a.l[i]);
  return r;
}
inline V pick_positive(const V& x, const V& a, const V& b) {
  V r;
  for (int i = 0; i < 4; ++i) r.l[i] = x.l[i] > 0.0 ? a.l[i] : b.l[i];
  return r;
}
inline bool all_zero(const V& a) {
  return a.l[0] == 0.0 && a.l[1] == 0.0 && a.l[2] == 0.0 && a.l[3] == 0.0;
}
inline double lane(const V& a, int i) { return a.l[i]; }

#include "buoyancy/piece_kernel.inc"

}  // namespace

void integrate_whole_portable(const WholeTriangles& in, WholeTriangleSums& out) {
  integrate_lanes(in, out);
}

void integrate_whole(const WholeTriangles& in, WholeTriangleSums& out, bool simd) {
  if (simd && core::cpu_has_avx2_fma())
    integrate_whole_avx2(in, out);
  else
    integrate_whole_portable(in, out);
}

}  // namespace seaway::buoyancy::detail
