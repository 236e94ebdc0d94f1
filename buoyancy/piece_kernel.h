#pragma once
// Stage 3 of the panel forces over the hull's whole submerged triangles, vectorised
// (buoyancy/panel_forces.h). Most wet triangles need no clipping; their body-frame geometry is
// constant, so it is kept as structure of arrays in the PanelModel, and stage 2 writes each
// triangle's vertex values beside it (its pressures, the sum of its depths and of its orbital
// velocities, and a mask: 1 for a whole submerged triangle, 0 for a dry or a clipped one, whose
// values are then 0). One pass over all triangles, four at a time, sums
//   pressure:  F = −an Σp/3,  M = −S × an,  S = (3 Σp r_c + Σ p_i q_i)/12,
//   volume:    −(e_z · an) Σd/3,  wetted area  A,
//   drag:      per-panel pressure drag and ITTC-57 skin friction at the centroid
//              (buoyancy/damping.h) and their moments r_c × F,
// with A and the drag scaled by the mask. Whole submerged triangles and the clipped pieces
// (written as triangles of their own) both go through this kernel; there is no scalar piece
// loop beside it.
//
// Two implementations of one formula: the portable one and an AVX2 + FMA one
// (piece_kernel_avx2.cpp, chosen at run time). Both sum triangle t into lane t mod 4 and add
// the lanes in the order ((0 + 1) + 2) + 3, so a result depends only on the binary and the CPU
// (not on threads); the two differ by FMA rounding only (~1e-15 relative).
// Deliberately free of std:: templates and Eigen (the AVX2 unit is compiled with -mavx2).
#include <cstddef>

namespace seaway::buoyancy::detail {

/// Rows of the PanelModel's per-triangle geometry, body frame: vertices q0, q1, q2 [m], area ×
/// outward normal an [m²], centroid rc [m], area A [m²], unit normal n.
// clang-format off
enum TriangleRow : int {
  kQ0x, kQ0y, kQ0z, kQ1x, kQ1y, kQ1z, kQ2x, kQ2y, kQ2z,
  kAnx, kAny, kAnz, kRcx, kRcy, kRcz, kArea, kNx, kNy, kNz,
  kTriangleRows
};
// clang-format on
/// Rows of the per-triangle values stage 2 writes: mask (1 whole submerged, else 0), vertex
/// pressures p0, p1, p2 [Pa], Σ depth [m], Σ orbital velocity in body axes [m/s] (all 0 unless
/// the mask is 1).
enum TriangleStateRow : int { kMask, kP0, kP1, kP2, kDepthSum, kUsx, kUsy, kUsz, kStateRows };

struct WholeTriangles {
  std::size_t n = 0;                 ///< triangles to integrate, a multiple of 4 (padding: mask 0)
  std::size_t stride = 0;            ///< distance between rows (≥ n)
  const double* geometry = nullptr;  ///< kTriangleRows rows
  const double* state = nullptr;     ///< kStateRows rows
  double ez[3] = {0, 0, 1};          ///< world up in body axes
  // drag (with_drag only): body velocity and rate of G, coefficients
  bool with_drag = false;
  bool steady_pressure_drag = false;  ///< pressure drag on (u_B, 0, 0) only (PanelModel)
  double v[3] = {0, 0, 0};            ///< v_B [m/s]
  double w[3] = {0, 0, 0};            ///< ω_B [rad/s]
  double linear = 0.0;                ///< C_L [Pa s/m]
  double half_rho_cd_pressure = 0.0;  ///< ½ ρ C_D, panel moving into the water
  double half_rho_cd_suction = 0.0;   ///< ½ ρ C_D, suction side
  double friction = 0.0;              ///< ½ ρ C_F (1 + k), 0 without skin friction
};

/// The sums, body axes, about G.
struct WholeTriangleSums {
  double pressure_force[3], pressure_moment[3];
  double drag_force[3], drag_moment[3], friction_force[3], friction_moment[3];
  double area, volume;
};

/// The portable implementation.
void integrate_whole_portable(const WholeTriangles& in, WholeTriangleSums& out);
/// AVX2 + FMA, 4 triangles per register; only after core::cpu_has_avx2_fma().
void integrate_whole_avx2(const WholeTriangles& in, WholeTriangleSums& out);
/// The AVX2 one when the CPU has it (and simd), else the portable one.
void integrate_whole(const WholeTriangles& in, WholeTriangleSums& out, bool simd);

}  // namespace seaway::buoyancy::detail
