#pragma once
// Kernels of the batched wave-field queries: for each point p, weighted sums over components
//   oc[j][p] = Σ_i wc[j][i] cos ψ_i(p),   os[j][p] = Σ_i ws[j][i] sin ψ_i(p),
//   ψ_i = kx_i x + ky_i y − ω_i t + φ_i.
// Deliberately free of std:: templates and Eigen: the AVX2 translation unit is compiled with
// -mavx2 -mfma and must not emit inline library code that other units could link to.
#include <cstddef>

#include "ocean/wave_kinematics.h"  // plain struct, no std:: templates

namespace seaway::ocean::detail {

struct KernelView {
  std::size_t n_padded = 0;  ///< multiple of 8, zero weights past n_real
  std::size_t n_real = 0;
  const double* kx = nullptr;
  const double* ky = nullptr;
  const double* omega = nullptr;
  const double* phase = nullptr;
};

/// AVX2 + FMA: phase in double, reduced by multiples of π in double, then a float Taylor
/// sincos on [−π/2, π/2] (degree 11/12, truncation error < 6e-8) with the parity sign of the
/// half-turn count; float accumulation. Error ≲ 1e-6 of Σ|w| for up to thousands of terms.
/// Instantiated for (NC, NS) = (1,0), (1,2), (0,2), (4,2).
template <int NC, int NS>
void wave_sums_avx2(const KernelView& k, const double* x, const double* y, std::size_t n, double t,
                    const float* const* wc, const float* const* ws, double* const* oc,
                    double* const* os);

/// Per-component tables of the kinematics kernel (ocean/wave_kinematics.h), n entries each
/// (the kernel reads n, not the padding). Weights in float: a, −a kx, −a ky (η, ∇η); k;
/// a ω dx, a ω dy, a ω (velocity); a ω² dx, a ω² dy, a ω² (acceleration); finite depth: 2 k h
/// and 1/(1 + e^{−2kh}), 1/(1 − e^{−2kh}) (the profiles written with exponentials).
struct KinematicsView {
  std::size_t n = 0;
  const double* kx = nullptr;
  const double* ky = nullptr;
  const double* omega = nullptr;
  const double* phase = nullptr;
  const float *a = nullptr, *akx = nullptr, *aky = nullptr, *k = nullptr;
  const float *awx = nullptr, *awy = nullptr, *aw = nullptr;
  const float *aw2x = nullptr, *aw2y = nullptr, *aw2 = nullptr;
  const float *kh2 = nullptr, *ip = nullptr, *iu = nullptr;
  bool deep = true;
  double depth = 0.0;      ///< h [m] (finite depth)
  double rho_g = 0.0;      ///< ρ g [Pa/m]
  double ramp = 1.0;       ///< r(t)
  double ramp_rate = 0.0;  ///< ṙ(t) [1/s]
};

/// AVX2 + FMA kinematics kernel, 8 points per register: one pass over the components gives
/// sin ψ, cos ψ (the same polynomials as wave_sums_avx2), η and ∇η; the stretched profiles and
/// the sub-surface sums reuse those sines and cosines. Linear (non-Gerstner) fields only.
void kinematics_avx2(const KinematicsView& k, double t, const KinematicsBatch& io);

}  // namespace seaway::ocean::detail
