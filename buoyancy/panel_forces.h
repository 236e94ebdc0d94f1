#pragma once
// Per-panel wave forces on a hull: (hull, pose, velocity, wave field, time) -> wrench about G.
// Knows nothing of Bullet (DESIGN.md). A step runs named stages:
//   1. sample_waves: vertices to the world; one kinematics query of the wave field
//      (ocean::WaveField::kinematics, ocean/wave_kinematics.h): η, incident pressure and
//      orbital velocity in one pass at the vertices of the triangles that can be wet (those
//      reaching below a bound on η: the highest possible crest r(t) Σa, or the last sample's η
//      moved by at most r (Σak |Δx| + Σaω |Δt|)); the other vertices are dry for certain;
//   2. clip_panels: every triangle clipped against the surface through its vertex heights
//      (buoyancy/clipping.h) into submerged pieces;
//   3. integrate_pieces: one vectorised pass over the whole submerged triangles and one over
//      the clipped pieces (buoyancy/piece_kernel.h): pressure, linear between its vertices (0
//      at surface crossings), integrated exactly as a force at its centre of pressure, and the
//      damping terms (buoyancy/damping.h) at each piece's centroid; summed about G in a fixed
//      order.
//
// The wave formulas (incident pressure p = ρ g [Σ a_i Z_i(z') cos ψ_i − z] with Wheeler
// stretching, orbital velocity) live in ocean/ only. Linear (Airy) theory: valid for small
// steepness; the hull does not disturb the waves (Froude–Krylov hypothesis — diffraction and
// radiation are left to the hull's added mass and damping coefficients).
// PressureModel::kLocalHydrostatic instead uses p = ρ g (η − z), hydrostatic to the local
// surface, as game engines do (e.g. Kerner 2015), for comparison.
//
// Model vs state: PanelModel is built once from a Hull; PanelState holds every buffer a step
// uses, sized at construction, so a step allocates nothing.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "buoyancy/clipping.h"
#include "buoyancy/hull.h"
#include "core/frames.h"
#include "ocean/wave_field.h"

namespace seaway::buoyancy {

/// An allocator whose value-initialising construct leaves a double uninitialised, for buffers
/// that are always written before they are read: a state built per query (the linear model's
/// excitation builds one per frequency) then costs no zeroing of megabytes.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() noexcept = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
/// Rows of doubles (structure of arrays), uninitialised on resize.
using RowBuffer = std::vector<double, UninitialisedAllocator<double>>;

enum class PressureModel {
  kIncident,          ///< hydrostatic + Froude–Krylov, Wheeler-stretched (default)
  kLocalHydrostatic,  ///< ρ g (η − z): hydrostatic to the local surface
};

struct PanelOptions {
  PressureModel pressure = PressureModel::kIncident;
  bool panel_drag = true;    ///< pressure drag and skin friction per panel
  bool hull_damping = true;  ///< the hull's 6×6 linear + quadratic damping
  /// Vertex kinematics from the field's SIMD kernel (ocean/wave_kinematics.h, float,
  /// |error| ≤ 1e-6 Σa); false = its double-precision scalar reference.
  bool fast_kinematics = true;
};

/// Immutable per-hull panel data (body frame).
struct PanelModel {
  explicit PanelModel(const Hull& hull);
  const Hull* hull = nullptr;               ///< coefficients (must outlive the model)
  std::vector<Eigen::Vector3d> vertices_B;  ///< [m], origin at G
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector3d> area_normal_B;  ///< ½ (b − a) × (c − a) per triangle [m²]
  std::vector<double> area_m2;                 ///< per triangle [m²]
  std::vector<Eigen::Vector3d> normal_B;       ///< unit outward normal per triangle
  std::vector<Eigen::Vector3d> centroid_B;     ///< per triangle [m]
  double waterline_length_m = 0.0;             ///< for the friction Reynolds number
  /// The per-panel pressure drag on the steady forward flow only: each piece sees the body's
  /// surge velocity (u_B, 0, 0), not its rotation, heave, sway or the orbital velocity (skin
  /// friction keeps the full relative velocity). For a hull with a hydrodynamic database, whose
  /// radiation damps the oscillations the full per-panel drag used to stand in for: what is
  /// left is the form and residual resistance of the hull going ahead or astern.
  bool steady_pressure_drag = false;
  /// The same triangles as structure of arrays for the vectorised stage 3 (buoyancy/
  /// piece_kernel.h): row r (detail::TriangleRow) of triangle t at
  /// triangle_rows[r * triangle_stride + t]; the stride is the triangle count rounded up to 4.
  RowBuffer triangle_rows;
  std::size_t triangle_stride = 0;
};

/// Breakdown of one evaluation.
struct PanelResult {
  Wrench total;
  Wrench pressure;       ///< incident (or local hydrostatic) pressure
  Wrench pressure_drag;  ///< per-panel linear + quadratic normal drag
  Wrench friction;       ///< ITTC-57 skin friction
  Wrench hull_damping;   ///< hull 6×6 linear + quadratic damping
  double wetted_area_m2 = 0.0;
  double submerged_volume_m3 = 0.0;  ///< volume below the piecewise-linear surface [m³]
  std::size_t pieces = 0;            ///< submerged sub-triangles
};

/// Stage 3 of one sampled state: the pressure integral (hydrostatics + Froude–Krylov) over the
/// submerged pieces, about G, body axes, with the wetted area, the submerged volume and the
/// piece count; and the per-panel pressure drag and skin friction.
struct PressureIntegral {
  BodyWrench wrench;
  double wetted_area_m2 = 0.0;
  double submerged_volume_m3 = 0.0;
  std::size_t pieces = 0;
};
struct DragIntegral {
  BodyWrench pressure_drag, friction;
};
struct PieceIntegrals {
  PressureIntegral pressure;
  DragIntegral drag;  ///< zero unless computed with drag
};

/// Scratch and cached per-step data of one hull (the state side).
struct PanelState {
  explicit PanelState(const PanelModel& model);
  /// Records the field the state is used with (no tables: ocean/ owns them). Kept so that a
  /// sea-state change has one place to tell the state (engine Data::bind_wave_field).
  void bind(const ocean::WaveField& f) {
    field = &f;
    last.valid = false;
  }

  const ocean::WaveField* field = nullptr;
  // per vertex
  /// η is the surface elevation at the vertices of triangles that can be wet (maybe), and at
  /// the others only a bound on it (eta_max; depth = eta − z < 0 there either way).
  std::vector<double> x, y, z, eta, depth, p;
  std::vector<Eigen::Vector3d> u;    ///< orbital velocity at the vertex (surface value above it)
  std::vector<Eigen::Vector3d> u_B;  ///< the same in body axes (0 at dry vertices)
  std::vector<std::uint8_t> wet;     ///< vertex belongs to a triangle with a submerged vertex
  std::vector<std::uint8_t> maybe;   ///< vertex belongs to a triangle that can be wet
  // the vertices of one kinematics query, compacted: the ones that can be wet first
  std::vector<std::uint32_t> order;
  std::vector<double> qx, qy, qz, qeta, qp, qu, qv, qw;
  /// The last sample (stage 1), which bounds how high the surface can be at each vertex in
  /// the next one (the vertices that cannot be wet need η only): its field, time and ramp
  /// factor, and per vertex the unramped η/r and the horizontal position.
  struct LastSample {
    bool valid = false;
    std::uint64_t field_serial = 0;
    double t = 0.0;
    std::vector<double> eta_unramped, x, y;
  } last;
  std::vector<double> eta_max;  ///< per vertex: the bound on η this sample [m]
  // per triangle (stage 2): whole submerged triangles' vertex values beside the model's
  // triangle_rows (detail::TriangleStateRow rows, the model's stride; 0 unless whole)
  RowBuffer triangle_state;
  std::size_t n_whole = 0;  ///< whole submerged triangles
  // the pieces of the partly submerged triangles as triangles of their own, in the same rows
  // (clipped_rows: detail::TriangleRow, clipped_state: detail::TriangleStateRow; stride
  // clipped_stride; the lanes past n_clipped up to a multiple of 4 have mask 0)
  RowBuffer clipped_rows, clipped_state;
  std::size_t clipped_stride = 0;
  std::size_t n_clipped = 0;
  // stage 3 of the current sample (integrate_pieces computes it once per sample)
  PieceIntegrals integrals;
  bool integrals_fresh = false;  ///< false after sample_waves / clip_panels
  bool integrals_drag = false;   ///< integrals.drag computed
};

/// Stage 1: vertex positions, η, incident pressure and orbital velocity.
void sample_waves(const PanelModel& m, PanelState& s, const ocean::WaveField& field, double t,
                  const Pose& pose, const PanelOptions& opts);
/// Stage 2: submerged pieces of every triangle: the whole submerged triangles' vertex values
/// (s.triangle_state) and the clipped pieces of the others.
void clip_panels(const PanelModel& m, PanelState& s);
/// Stage 3: one pass over the submerged pieces: the pressure integral, and with drag the
/// per-panel pressure drag and skin friction (buoyancy/damping.h) at each piece's centroid
/// (relative velocity of the piece through the orbital velocity of the water), about G, body
/// axes. Computed once per sample (stages 1–2) and kept in s.integrals: a second call (another
/// force element of the same substep, same pose and twist) returns the kept result, and
/// computes again only for drag not computed the first time.
const PieceIntegrals& integrate_pieces(const PanelModel& m, PanelState& s, double rho,
                                       const Pose& pose, const Twist& twist, bool drag);
/// The hull's 6×6 linear + quadratic damping (buoyancy/damping.h) at body velocities v_B, w_B.
BodyWrench hull_damping_wrench(const Hull& hull, const Eigen::Vector3d& v_B,
                               const Eigen::Vector3d& w_B);

/// Stage 3: pressure and damping integrated to a wrench about G.
PanelResult integrate_panels(const PanelModel& m, PanelState& s, const ocean::WaveField& field,
                             double t, const Pose& pose, const Twist& twist,
                             const PanelOptions& opts);

/// All three stages.
PanelResult evaluate_panels(const PanelModel& m, PanelState& s, const ocean::WaveField& field,
                            double t, const Pose& pose, const Twist& twist,
                            const PanelOptions& opts = {});

}  // namespace seaway::buoyancy
