// AVX2 + FMA kernel of the wave sums (see wave_kernel.h). Compiled with -mavx2 -mfma; only
// called after core::cpu_has_avx2_fma() (core/cpu.h).
#include <immintrin.h>

#include "ocean/wave_kernel.h"

namespace seaway::ocean::detail {

namespace {

inline double hsum(__m256 v) {
  const __m128 lo = _mm256_castps256_ps128(v);
  const __m128 hi = _mm256_extractf128_ps(v, 1);
  __m128 s = _mm_add_ps(lo, hi);
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 0x55));
  return static_cast<double>(_mm_cvtss_f32(s));
}

// Taylor coefficients of sin and cos about 0.
constexpr float kS3 = -1.0f / 6.0f, kS5 = 1.0f / 120.0f, kS7 = -1.0f / 5040.0f,
                kS9 = 1.0f / 362880.0f, kS11 = -1.0f / 39916800.0f;
constexpr float kC2 = -0.5f, kC4 = 1.0f / 24.0f, kC6 = -1.0f / 720.0f, kC8 = 1.0f / 40320.0f,
                kC10 = -1.0f / 3628800.0f, kC12 = 1.0f / 479001600.0f;

// π split in two doubles so that ψ − qπ keeps its accuracy for large |q|.
constexpr double kInvPi = 0.318309886183790671538;
constexpr double kPiHi = 3.14159265358979311600;
constexpr double kPiLo = 1.22464679914735317720e-16;

// ψ of four components (or points) in double: ψ = q π + r, |r| ≤ π/2; r in float, q as int32.
inline void reduce_half(__m256d psi, __m128& rf, __m128i& qi) {
  const __m256d q = _mm256_round_pd(_mm256_mul_pd(psi, _mm256_set1_pd(kInvPi)),
                                    _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256d r = _mm256_fnmadd_pd(q, _mm256_set1_pd(kPiHi), psi);
  r = _mm256_fnmadd_pd(q, _mm256_set1_pd(kPiLo), r);
  rf = _mm256_cvtpd_ps(r);
  qi = _mm256_cvtpd_epi32(q);
}

// sin ψ and cos ψ of eight reduced phases: sin(r + qπ) = (−1)^q sin r, cos likewise; the parity
// bit of q is the sign bit. Taylor sin to r¹¹, cos to r¹² (truncation < 6e-8 on [−π/2, π/2]).
template <bool kSin, bool kCos>
inline void sincos8(const __m128 rf[2], const __m128i qi[2], __m256& s, __m256& c) {
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 r = _mm256_set_m128(rf[1], rf[0]);
  const __m256 sign = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_set_m128i(qi[1], qi[0]), 31));
  const __m256 r2 = _mm256_mul_ps(r, r);
  if constexpr (kSin) {
    s = _mm256_fmadd_ps(r2, _mm256_set1_ps(kS11), _mm256_set1_ps(kS9));
    s = _mm256_fmadd_ps(r2, s, _mm256_set1_ps(kS7));
    s = _mm256_fmadd_ps(r2, s, _mm256_set1_ps(kS5));
    s = _mm256_fmadd_ps(r2, s, _mm256_set1_ps(kS3));
    s = _mm256_fmadd_ps(r2, s, one);
    s = _mm256_xor_ps(_mm256_mul_ps(r, s), sign);
  }
  if constexpr (kCos) {
    c = _mm256_fmadd_ps(r2, _mm256_set1_ps(kC12), _mm256_set1_ps(kC10));
    c = _mm256_fmadd_ps(r2, c, _mm256_set1_ps(kC8));
    c = _mm256_fmadd_ps(r2, c, _mm256_set1_ps(kC6));
    c = _mm256_fmadd_ps(r2, c, _mm256_set1_ps(kC4));
    c = _mm256_fmadd_ps(r2, c, _mm256_set1_ps(kC2));
    c = _mm256_fmadd_ps(r2, c, one);
    c = _mm256_xor_ps(c, sign);
  }
}

// e^x for x ≤ 0 (clamped at −80): x log2 e = n + f, |f| ≤ ½, e^x = 2^n e^{f ln 2}; Taylor to
// degree 6 in g = f ln 2 (|g| ≤ 0.347, truncation g⁷/7! < 1.2e-7).
inline __m256 exp_neg8(__m256 x) {
  x = _mm256_max_ps(x, _mm256_set1_ps(-80.0f));
  const __m256 tt = _mm256_mul_ps(x, _mm256_set1_ps(1.44269504f));
  const __m256 n = _mm256_round_ps(tt, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256 g = _mm256_mul_ps(_mm256_sub_ps(tt, n), _mm256_set1_ps(0.693147181f));
  __m256 p = _mm256_fmadd_ps(_mm256_set1_ps(1.0f / 720.0f), g, _mm256_set1_ps(1.0f / 120.0f));
  p = _mm256_fmadd_ps(p, g, _mm256_set1_ps(1.0f / 24.0f));
  p = _mm256_fmadd_ps(p, g, _mm256_set1_ps(1.0f / 6.0f));
  p = _mm256_fmadd_ps(p, g, _mm256_set1_ps(0.5f));
  p = _mm256_fmadd_ps(p, g, _mm256_set1_ps(1.0f));
  p = _mm256_fmadd_ps(p, g, _mm256_set1_ps(1.0f));
  const __m256i bits =
      _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(p, _mm256_castsi256_ps(bits));
}

}  // namespace

template <int NC, int NS>
void wave_sums_avx2(const KernelView& k, const double* x, const double* y, std::size_t n, double t,
                    const float* const* wc, const float* const* ws, double* const* oc,
                    double* const* os) {
  const __m256d tv = _mm256_set1_pd(t);
  for (std::size_t p = 0; p < n; ++p) {
    const __m256d xv = _mm256_set1_pd(x[p]);
    const __m256d yv = _mm256_set1_pd(y[p]);
    __m256 ac[NC > 0 ? NC : 1];
    __m256 as[NS > 0 ? NS : 1];
    for (int j = 0; j < NC; ++j) ac[j] = _mm256_setzero_ps();
    for (int j = 0; j < NS; ++j) as[j] = _mm256_setzero_ps();
    for (std::size_t i = 0; i < k.n_padded; i += 8) {
      __m128 rf[2];
      __m128i qi[2];
      for (int h = 0; h < 2; ++h) {
        const std::size_t j = i + 4 * h;
        const __m256d c =
            _mm256_fnmadd_pd(_mm256_loadu_pd(k.omega + j), tv, _mm256_loadu_pd(k.phase + j));
        const __m256d psi = _mm256_fmadd_pd(_mm256_loadu_pd(k.kx + j), xv,
                                            _mm256_fmadd_pd(_mm256_loadu_pd(k.ky + j), yv, c));
        reduce_half(psi, rf[h], qi[h]);
      }
      __m256 s, c;
      sincos8<(NS > 0), (NC > 0)>(rf, qi, s, c);
      if constexpr (NS > 0)
        for (int j = 0; j < NS; ++j) as[j] = _mm256_fmadd_ps(_mm256_loadu_ps(ws[j] + i), s, as[j]);
      if constexpr (NC > 0)
        for (int j = 0; j < NC; ++j) ac[j] = _mm256_fmadd_ps(_mm256_loadu_ps(wc[j] + i), c, ac[j]);
    }
    for (int j = 0; j < NC; ++j) oc[j][p] = hsum(ac[j]);
    for (int j = 0; j < NS; ++j) os[j][p] = hsum(as[j]);
  }
}

template void wave_sums_avx2<1, 0>(const KernelView&, const double*, const double*, std::size_t,
                                   double, const float* const*, const float* const*, double* const*,
                                   double* const*);
template void wave_sums_avx2<1, 2>(const KernelView&, const double*, const double*, std::size_t,
                                   double, const float* const*, const float* const*, double* const*,
                                   double* const*);
template void wave_sums_avx2<0, 2>(const KernelView&, const double*, const double*, std::size_t,
                                   double, const float* const*, const float* const*, double* const*,
                                   double* const*);
template void wave_sums_avx2<4, 2>(const KernelView&, const double*, const double*, std::size_t,
                                   double, const float* const*, const float* const*, double* const*,
                                   double* const*);

namespace {

// components whose sines and cosines a block keeps on the stack between its two loops (beyond
// this the second loop recomputes them)
constexpr std::size_t kBuffered = 256;

// One block of up to 8 points per register. kSub: velocity, acceleration and pressure
// (the stretched profiles); kAcc: acceleration too; kDeep: e^{k z'} profiles.
template <bool kSlope, bool kSub, bool kAcc, bool kDeep>
void kinematics_impl(const KinematicsView& k, double t, const KinematicsBatch& io) {
  alignas(32) float cbuf[kSub ? kBuffered * 8 : 8];
  alignas(32) float sbuf[kSub ? kBuffered * 8 : 8];
  const bool buffered = k.n <= kBuffered;
  const double r = k.ramp, rr = k.ramp_rate, h = k.depth;
  for (std::size_t b = 0; b < io.n; b += 8) {
    const std::size_t m = io.n - b < 8 ? io.n - b : 8;
    alignas(32) double xb[8], yb[8], zb[8];
    for (std::size_t j = 0; j < 8; ++j) {
      const std::size_t src = b + (j < m ? j : m - 1);  // the tail repeats the last point
      xb[j] = io.x[src];
      yb[j] = io.y[src];
      zb[j] = kSub ? io.z[src] : 0.0;
    }
    const __m256d x0 = _mm256_load_pd(xb), x1 = _mm256_load_pd(xb + 4);
    const __m256d y0 = _mm256_load_pd(yb), y1 = _mm256_load_pd(yb + 4);
    // ψ_i at the 8 points, reduced: sin ψ_i, cos ψ_i
    auto phase = [&](std::size_t i, __m256& s, __m256& c) {
      const __m256d c0 = _mm256_set1_pd(k.phase[i] - k.omega[i] * t);
      const __m256d kx = _mm256_set1_pd(k.kx[i]), ky = _mm256_set1_pd(k.ky[i]);
      __m128 rf[2];
      __m128i qi[2];
      reduce_half(_mm256_fmadd_pd(kx, x0, _mm256_fmadd_pd(ky, y0, c0)), rf[0], qi[0]);
      reduce_half(_mm256_fmadd_pd(kx, x1, _mm256_fmadd_pd(ky, y1, c0)), rf[1], qi[1]);
      sincos8<true, true>(rf, qi, s, c);
    };
    // loop 1: η = Σ a cos ψ, ∇η = −Σ a k sin ψ
    __m256 eta = _mm256_setzero_ps(), sx = _mm256_setzero_ps(), sy = _mm256_setzero_ps();
    for (std::size_t i = 0; i < k.n; ++i) {
      __m256 s, c;
      phase(i, s, c);
      if constexpr (kSub) {
        if (buffered) {
          _mm256_store_ps(cbuf + 8 * i, c);
          _mm256_store_ps(sbuf + 8 * i, s);
        }
      }
      eta = _mm256_fmadd_ps(_mm256_set1_ps(k.a[i]), c, eta);
      if constexpr (kSlope) {
        sx = _mm256_fmadd_ps(_mm256_set1_ps(k.akx[i]), s, sx);
        sy = _mm256_fmadd_ps(_mm256_set1_ps(k.aky[i]), s, sy);
      }
    }
    alignas(32) float ef[8], sxf[8], syf[8];
    _mm256_store_ps(ef, eta);
    _mm256_store_ps(sxf, sx);
    _mm256_store_ps(syf, sy);
    double etad[8];
    for (std::size_t j = 0; j < 8; ++j) etad[j] = r * double(ef[j]);
    for (std::size_t j = 0; j < m; ++j) {
      if (io.eta) io.eta[b + j] = etad[j];
      if constexpr (kSlope) {
        io.slope_x[b + j] = r * double(sxf[j]);
        io.slope_y[b + j] = r * double(syf[j]);
      }
    }
    if constexpr (kSub) {
      // Wheeler (1970): z' = h (z − η)/(h + η), deep water z' = z − η; clamped to [−h, 0]
      alignas(32) float zsf[8];
      for (std::size_t j = 0; j < 8; ++j) {
        double zs = kDeep ? zb[j] - etad[j] : h * (zb[j] - etad[j]) / (h + etad[j]);
        zs = zs < 0.0 ? zs : 0.0;
        if (!kDeep) zs = zs > -h ? zs : -h;
        zsf[j] = float(zs);
      }
      const __m256 zs = _mm256_load_ps(zsf);
      const __m256 one = _mm256_set1_ps(1.0f);
      __m256 dyn = _mm256_setzero_ps(), u = _mm256_setzero_ps(), v = _mm256_setzero_ps(),
             w = _mm256_setzero_ps(), ax = _mm256_setzero_ps(), ay = _mm256_setzero_ps(),
             az = _mm256_setzero_ps();
      // loop 2: the profiles at z' and the sub-surface sums, with the sines and cosines of loop 1
      for (std::size_t i = 0; i < k.n; ++i) {
        __m256 s, c;
        if (buffered) {
          c = _mm256_load_ps(cbuf + 8 * i);
          s = _mm256_load_ps(sbuf + 8 * i);
        } else {
          phase(i, s, c);
        }
        const __m256 ki = _mm256_set1_ps(k.k[i]);
        const __m256 e = exp_neg8(_mm256_mul_ps(ki, zs));  // e^{k z'}
        __m256 zp, zu, zw;
        if constexpr (kDeep) {
          zp = zu = zw = e;
        } else {
          // cosh(k(z'+h)) / cosh(kh) = e^{kz'} (1 + e^{−2k(z'+h)}) / (1 + e^{−2kh}), etc.
          const __m256 bb =
              exp_neg8(_mm256_fnmadd_ps(_mm256_add_ps(ki, ki), zs, _mm256_set1_ps(-k.kh2[i])));
          const __m256 ep = _mm256_mul_ps(e, _mm256_add_ps(one, bb));
          zp = _mm256_mul_ps(ep, _mm256_set1_ps(k.ip[i]));
          zu = _mm256_mul_ps(ep, _mm256_set1_ps(k.iu[i]));
          zw = _mm256_mul_ps(_mm256_mul_ps(e, _mm256_sub_ps(one, bb)), _mm256_set1_ps(k.iu[i]));
        }
        dyn = _mm256_fmadd_ps(_mm256_set1_ps(k.a[i]), _mm256_mul_ps(zp, c), dyn);
        const __m256 uc = _mm256_mul_ps(zu, c);
        u = _mm256_fmadd_ps(_mm256_set1_ps(k.awx[i]), uc, u);
        v = _mm256_fmadd_ps(_mm256_set1_ps(k.awy[i]), uc, v);
        w = _mm256_fmadd_ps(_mm256_set1_ps(k.aw[i]), _mm256_mul_ps(zw, s), w);
        if constexpr (kAcc) {
          const __m256 us = _mm256_mul_ps(zu, s);
          ax = _mm256_fmadd_ps(_mm256_set1_ps(k.aw2x[i]), us, ax);
          ay = _mm256_fmadd_ps(_mm256_set1_ps(k.aw2y[i]), us, ay);
          az = _mm256_fnmadd_ps(_mm256_set1_ps(k.aw2[i]), _mm256_mul_ps(zw, c), az);
        }
      }
      alignas(32) float df[8], uf[8], vf[8], wf[8], axf[8], ayf[8], azf[8];
      _mm256_store_ps(df, dyn);
      _mm256_store_ps(uf, u);
      _mm256_store_ps(vf, v);
      _mm256_store_ps(wf, w);
      _mm256_store_ps(axf, ax);
      _mm256_store_ps(ayf, ay);
      _mm256_store_ps(azf, az);
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t q = b + j;
        // p = ρ g [r Σ a Zp cos ψ − z] below the surface, 0 at and above it
        if (io.p) io.p[q] = zb[j] < etad[j] ? k.rho_g * (r * double(df[j]) - zb[j]) : 0.0;
        if (io.u) {
          io.u[q] = r * double(uf[j]);
          io.v[q] = r * double(vf[j]);
          io.w[q] = r * double(wf[j]);
        }
        if constexpr (kAcc) {  // ∂(r u)/∂t = r ∂u/∂t + ṙ u
          io.ax[q] = r * double(axf[j]) + rr * double(uf[j]);
          io.ay[q] = r * double(ayf[j]) + rr * double(vf[j]);
          io.az[q] = r * double(azf[j]) + rr * double(wf[j]);
        }
      }
    }
  }
}

template <bool kSlope, bool kSub, bool kAcc>
void kinematics_depth(const KinematicsView& k, double t, const KinematicsBatch& io) {
  if (k.deep)
    kinematics_impl<kSlope, kSub, kAcc, true>(k, t, io);
  else
    kinematics_impl<kSlope, kSub, kAcc, false>(k, t, io);
}

}  // namespace

void kinematics_avx2(const KinematicsView& k, double t, const KinematicsBatch& io) {
  const bool slope = io.slope_x != nullptr;
  const bool acc = io.ax != nullptr;
  const bool sub = acc || io.u != nullptr || io.p != nullptr;
  if (slope) {
    if (acc)
      kinematics_depth<true, true, true>(k, t, io);
    else if (sub)
      kinematics_depth<true, true, false>(k, t, io);
    else
      kinematics_depth<true, false, false>(k, t, io);
  } else {
    if (acc)
      kinematics_depth<false, true, true>(k, t, io);
    else if (sub)
      kinematics_depth<false, true, false>(k, t, io);
    else
      kinematics_depth<false, false, false>(k, t, io);
  }
}

}  // namespace seaway::ocean::detail
