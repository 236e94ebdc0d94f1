#pragma once
// The one wave field everything samples: ocean mesh, hull panels, RAO models, renderer.
//
// Linear (Airy) superposition of plane waves, component i:
//   η(x, y, t) = Σ a_i cos ψ_i,   ψ_i = k_i (d_i · x) − ω_i t + φ_i,
// with d_i = (sin θ_i, cos θ_i) for compass direction θ_i (clockwise from north, direction of
// travel; world x east, y north). Source: Dean & Dalrymple (1991) ch. 3–4; valid for small
// steepness a k ≪ 1. Kinematics below the surface use Wheeler stretching (Wheeler 1970): the
// linear profile is evaluated at the stretched depth z' = h (z − η)/(h + η) (deep water:
// z' = z − η), so that the pressure is zero on the instantaneous surface
// (shared/reference/README.md, "Linear incident pressure").
//
// Optional Gerstner mode (rendering): the surface point of undisplaced position X is
//   (X − Q Σ a_i d_i sin ψ_i(X),  Σ a_i cos ψ_i(X)),
// a trochoid for Q = 1 (Gerstner 1802; Fenton 1990 for its properties). All queries at a
// world (x, y) first invert the horizontal displacement (fixed point; contraction Q Σ a k < 1),
// so "height at (x, y)" is the height of the drawn surface and physics and pictures agree.
//
// The field is immutable after construction (model); every query is const and thread-safe.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ocean/constants.h"
#include "ocean/dispersion.h"
#include "ocean/wave_kinematics.h"

namespace seaway {
class ThreadPool;
}
namespace seaway::ocean::detail {
struct KernelView;
}

namespace seaway::ocean {

/// One plane wave component.
struct WaveComponent {
  double amplitude_m = 0.0;      ///< amplitude a [m]
  double omega_rad_s = 0.0;      ///< angular frequency ω [rad/s]
  double k_rad_m = 0.0;          ///< wavenumber k [rad/m]; set from ω by WaveField (dispersion)
  double direction_rad = 0.0;    ///< compass direction of travel θ [rad], clockwise from north
  double phase_rad = 0.0;        ///< phase φ [rad]
  double bandwidth_rad_s = 0.0;  ///< Δω of the spectral bin it stands for [rad/s]; 0 = discrete

  double wavelength_m() const { return kTwoPi / k_rad_m; }
  double period_s() const { return kTwoPi / omega_rad_s; }
  double kx() const;  ///< k sin θ [rad/m] (east)
  double ky() const;  ///< k cos θ [rad/m] (north)
};

struct WaveFieldOptions {
  double depth_m = kDeepWater;              ///< water depth h [m]; ∞ = deep water
  double gravity_m_s2 = kGravity;           ///< g [m/s²]
  double density_kg_m3 = kSeaWaterDensity;  ///< ρ [kg/m³]
  double gerstner_steepness = 0.0;          ///< Q ∈ [0, 1]; 0 = linear (Airy) surface
  /// Smooth start [s]: every wave quantity is multiplied by r(t) = ½(1 − cos(π t/T)) for
  /// 0 ≤ t < T (0 before, 1 after); 0 = none. Linear surface only (not with Gerstner).
  double ramp_s = 0.0;
};

/// Execution options of the batched queries.
struct BatchOptions {
  bool parallel = true;        ///< spread large batches over the shared thread pool
  bool simd = true;            ///< use the AVX2 kernel when the CPU has it (else portable scalar)
  ThreadPool* pool = nullptr;  ///< nullptr = ThreadPool::shared()
};

/// Integral quantities of the component list (the realised sea).
struct SeaSummary {
  double m0_m2 = 0.0;   ///< zeroth moment Σ a²/2 [m²]
  double hs_m = 0.0;    ///< significant wave height Hm0 = 4 √m0 [m]
  double tp_s = 0.0;    ///< peak period [s]: of the largest spectral density a²/(2Δω) (or a²)
  double tz_s = 0.0;    ///< zero-crossing period 2π √(m0/m2) [s]
  double tm01_s = 0.0;  ///< mean period 2π m0/m1 [s]
  double max_crest_m = 0.0;  ///< Σ a: bound on |η| [m]
};

class WaveField {
 public:
  WaveField() : WaveField(std::vector<WaveComponent>{}, WaveFieldOptions{}) {}
  /// k of every component is recomputed from ω at opts.depth_m. Throws seaway::Error on
  /// invalid components (non-finite, negative amplitude, ω ≤ 0) or options (depth ≤ 0,
  /// Q outside [0, 1], or Q Σ a k ≥ 1: the Gerstner surface would fold).
  WaveField(std::vector<WaveComponent> components, WaveFieldOptions opts);

  const std::vector<WaveComponent>& components() const { return components_; }
  const WaveFieldOptions& options() const { return opts_; }
  double depth_m() const { return opts_.depth_m; }
  bool deep() const;
  SeaSummary summary() const;
  /// Σ a_i [m]: no crest or trough exceeds it (padding for culling bounds).
  double max_crest_m() const { return max_crest_; }
  /// Σ a_i k_i: no slope |∇η| of the linear surface exceeds it [-]. With max_elevation_rate()
  /// it bounds how far η can move: |η(x', t') − η(x, t)| ≤ r [Σak |x' − x| + Σaω |t' − t|]
  /// for a ramp factor r held constant (linear surface; Gerstner fields are not bounded so).
  double max_slope() const { return max_slope_; }
  /// A number no other field built in this process has (copies keep it: same sea): lets a
  /// user of a field's past samples tell it is still the same sea.
  std::uint64_t serial() const { return serial_; }
  /// Σ a_i ω_i: no |∂η/∂t| of the linear surface exceeds it [m/s].
  double max_elevation_rate() const { return max_rate_; }
  /// The ramp factor r(t) ∈ [0, 1] (1 without a ramp) and its time derivative [1/s].
  double ramp(double t) const;
  double ramp_rate(double t) const;

  // --- scalar queries (double precision, std:: trig): tests, tools, single points ----------
  /// Free-surface elevation η [m] at world (x, y) [m], time t [s].
  double elevation(double x, double y, double t) const;
  /// Surface slope (∂η/∂x, ∂η/∂y) [-].
  Eigen::Vector2d slope(double x, double y, double t) const;
  /// Upward unit normal of the surface.
  Eigen::Vector3d normal(double x, double y, double t) const;
  // velocity(), acceleration() and pressure() are the scalar reference of the batched
  // kinematics query (kinematics_reference) at one point; formulas in ocean/wave_kinematics.h.
  /// Orbital velocity [m/s] at world point p (z up, 0 = mean level). Wheeler-stretched; above
  /// the surface the surface value (z' = 0) is returned.
  Eigen::Vector3d velocity(const Eigen::Vector3d& p, double t) const;
  /// Local (∂/∂t) orbital acceleration [m/s²] at p, stretched as velocity().
  Eigen::Vector3d acceleration(const Eigen::Vector3d& p, double t) const;
  /// Incident gauge pressure [Pa] at p: ρ g [Σ a_i Z_i(z') cos ψ_i − z], Z = e^{kz'} (deep) or
  /// cosh(k(z'+h))/cosh(kh); 0 at and above the surface. Hydrostatic plus Froude–Krylov.
  double pressure(const Eigen::Vector3d& p, double t) const;
  /// Gerstner mode: undisplaced position X whose surface point lies above (x, y); identity in
  /// linear mode.
  Eigen::Vector2d undisplaced(double x, double y, double t) const;
  /// Gerstner mode: the drawn surface point of undisplaced X (for meshes that move vertices
  /// horizontally); linear mode: (X, η(X)).
  Eigen::Vector3d surface_point(double X, double Y, double t) const;

  // --- batched queries (structure of arrays; AVX2 float kernel, |error| ≲ 1e-6 Σa) ---------
  /// η at n points. All spans the same length.
  void sample_elevation(std::span<const double> x, std::span<const double> y, double t,
                        std::span<double> eta, const BatchOptions& opts = {}) const;
  /// η and slope at n points.
  void sample_surface(std::span<const double> x, std::span<const double> y, double t,
                      std::span<double> eta, std::span<double> slope_x, std::span<double> slope_y,
                      const BatchOptions& opts = {}) const;
  /// Incident pressure at n points (kinematics() with only p wanted).
  void sample_pressure(std::span<const double> x, std::span<const double> y,
                       std::span<const double> z, double t, std::span<double> p,
                       const BatchOptions& opts = {}) const;

  // --- the batched kinematics query (ocean/wave_kinematics.h) ---------------------------------
  /// η, ∇η, orbital velocity and acceleration and incident pressure (whichever outputs are
  /// non-null) at b.n points, in one pass over the components: the AVX2 kernel for a linear
  /// surface when opts.simd and the CPU has it, else kinematics_reference. Allocates nothing.
  void kinematics(const KinematicsBatch& b, double t, const BatchOptions& opts = {}) const;
  /// The same query in double precision with std:: trig, point by point: the reference the
  /// SIMD kernel is tested against, and the fallback without AVX2 (and for Gerstner fields).
  void kinematics_reference(const KinematicsBatch& b, double t) const;

  /// True when the AVX2 kernel is compiled in and the CPU supports AVX2 and FMA.
  static bool simd_available();

  // --- level of detail (ocean mesh) ---------------------------------------------------------
  /// A weighted prefix of the component list: components [0, count) of components(), the
  /// contribution of component i scaled by a weight w_i ∈ [0, 1] (a fade factor). Model data:
  /// build it once with lod_level(); the query with it allocates nothing.
  struct LodLevel {
    std::size_t count = 0;           ///< components evaluated: 1 + the last index with w_i > 0
    std::size_t padded = 0;          ///< count rounded up to a multiple of 8
    std::vector<float> a, akx, aky;  ///< w a, −w a kx, −w a ky; zero past count
  };
  /// The level of per-component weights (weights.size() == components().size(), each in
  /// [0, 1]; SEAWAY_CHECK otherwise). Weights of 0 past the last non-zero one cost nothing,
  /// so sort the components (sorted_by_wavelength()) to make "the long ones" a prefix.
  LodLevel lod_level(std::span<const double> weights) const;
  /// η and slope at n points of the weighted sub-sea Σ w_i a_i cos ψ_i (linear surface only:
  /// SEAWAY_CHECK that gerstner_steepness is 0). Same kernels and accuracy as sample_surface.
  void sample_surface(std::span<const double> x, std::span<const double> y, double t,
                      const LodLevel& level, std::span<double> eta, std::span<double> slope_x,
                      std::span<double> slope_y, const BatchOptions& opts = {}) const;
  /// The same sea (same options) with its components stably sorted by decreasing wavelength,
  /// so that "every component longer than a cutoff" is a prefix of components().
  WaveField sorted_by_wavelength() const;

  // Per-component, structure-of-arrays data for the kernels (padded to a multiple of 8 with
  // zero weights). Public for the kernel translation units; not part of the user API.
  struct Kernel {
    std::size_t n = 0;  ///< padded count
    std::vector<double> kx, ky, omega, phase;
    // float weights: amplitude; −a kx, −a ky (slope); Q a dx, Q a dy (Gerstner displacement);
    // Q a dx kx, Q a dx ky, Q a dy ky (Gerstner Jacobian).
    std::vector<float> a, akx, aky, qadx, qady, qadxkx, qadxky, qadyky;
    // kinematics (ocean/wave_kernel.h, KinematicsView): k; a ω dx, a ω dy, a ω; a ω² dx,
    // a ω² dy, a ω²; finite depth 2kh, 1/(1 + e^{−2kh}), 1/(1 − e^{−2kh})
    std::vector<float> k, awx, awy, aw, aw2x, aw2y, aw2, kh2, ip, iu;
  };

 private:
  // stretched depth z' and vertical profile of component i
  double stretched_z(double z, double eta) const;
  // the scalar reference at one point: writes whichever of the outputs are non-null
  struct PointKinematics {
    double eta = 0.0, slope_x = 0.0, slope_y = 0.0, p = 0.0;
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  };
  PointKinematics point_kinematics(double x, double y, double z, double t, bool slope,
                                   bool sub) const;
  // undisplaced position (X, Y) of the Gerstner surface point above (x, y), batched kernel
  void invert_gerstner(bool simd, const detail::KernelView& kv, double x, double y, double t,
                       double& X, double& Y) const;
  template <class F>
  void for_chunks(std::size_t n, const BatchOptions& opts, std::size_t cost, F&& f) const;

  std::vector<WaveComponent> components_;
  WaveFieldOptions opts_;
  double max_crest_ = 0.0, max_slope_ = 0.0, max_rate_ = 0.0;
  std::uint64_t serial_ = 0;
  Kernel kernel_;
};

}  // namespace seaway::ocean
