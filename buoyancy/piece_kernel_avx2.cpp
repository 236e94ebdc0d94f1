// AVX2 + FMA implementation of the whole-triangle integration (piece_kernel.h). Compiled with
// -mavx2 -mfma; only called after core::cpu_has_avx2_fma() (core/cpu.h).
#include <immintrin.h>

#include "buoyancy/piece_kernel.h"

namespace seaway::buoyancy::detail {

namespace {

// four lanes in one register
struct V {
  __m256d r;
  V() = default;
  explicit V(double d) : r(_mm256_set1_pd(d)) {}
  explicit V(__m256d v) : r(v) {}
  static V load(const double* p) { return V(_mm256_loadu_pd(p)); }
};
inline V operator+(const V& a, const V& b) { return V(_mm256_add_pd(a.r, b.r)); }
inline V operator-(const V& a, const V& b) { return V(_mm256_sub_pd(a.r, b.r)); }
inline V operator*(const V& a, const V& b) { return V(_mm256_mul_pd(a.r, b.r)); }
inline V sqrt(const V& a) { return V(_mm256_sqrt_pd(a.r)); }
inline V abs(const V& a) { return V(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.r)); }
inline V pick_positive(const V& x, const V& a, const V& b) {
  return V(_mm256_blendv_pd(b.r, a.r, _mm256_cmp_pd(x.r, _mm256_setzero_pd(), _CMP_GT_OQ)));
}
inline bool all_zero(const V& a) {
  return _mm256_movemask_pd(_mm256_cmp_pd(a.r, _mm256_setzero_pd(), _CMP_NEQ_UQ)) == 0;
}
inline double lane(const V& a, int i) {
  alignas(32) double d[4];
  _mm256_store_pd(d, a.r);
  return d[i];
}

#include "buoyancy/piece_kernel.inc"

}  // namespace

void integrate_whole_avx2(const WholeTriangles& in, WholeTriangleSums& out) {
  integrate_lanes(in, out);
}

}  // namespace seaway::buoyancy::detail
