#include "ocean/radial_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "ocean/constants.h"

namespace seaway::ocean {

namespace {

std::string deg(double rad) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g°", rad_to_deg(rad));
  return buf;
}

// Upper bound on the vertex count: 32-bit indices and a sane amount of memory.
constexpr double kMaxVertices = 5.0e7;

}  // namespace

double horizon_distance_m(double eye_height_m) {
  // Geometric horizon: tangent from a point at height H above a sphere of radius R,
  // d = √((R + H)² − R²) = √(2 R H + H²) (≈ 3.57 km √(H/m) for H ≪ R). Atmospheric refraction
  // is not modelled: with a refraction coefficient k ≈ 0.13 the visible horizon lies about
  // 1/√(1 − k) − 1 ≈ 7% farther.
  return std::sqrt(2.0 * kEarthRadius * eye_height_m + eye_height_m * eye_height_m);
}

double pixel_angle_rad(double pixels, double vfov_rad, int image_height_px) {
  // Pinhole camera: the image plane at unit distance spans 2 tan(F/2) over h pixels, so p
  // pixels centred on the axis subtend 2 atan(p tan(F/2) / h). Exact at the image centre;
  // towards the edges a pixel subtends less, so the spacing there is finer than p pixels.
  return 2.0 * std::atan(pixels * std::tan(0.5 * vfov_rad) / image_height_px);
}

RadialMeshSpec& RadialMeshSpec::inner_radius(double r0_m) {
  if (!(std::isfinite(r0_m) && r0_m > 0.0))
    throw Error("inner_radius_m: must be > 0, got " + num(r0_m));
  alpha0_rad = std::atan(r0_m / eye_height_m);
  return *this;
}

RadialMeshSpec& RadialMeshSpec::pixel_spacing(double pixels, double vfov_rad, int image_height_px) {
  if (!(std::isfinite(pixels) && pixels > 0.0))
    throw Error("pixel_spacing: must be > 0 pixels, got " + num(pixels));
  if (!(std::isfinite(vfov_rad) && vfov_rad > 0.0 && vfov_rad < kPi))
    throw Error("vfov: must be in (0°, 180°), got " + deg(vfov_rad));
  if (image_height_px < 1)
    throw Error("image_height_px: must be >= 1, got " + std::to_string(image_height_px));
  delta_alpha_rad = pixel_angle_rad(pixels, vfov_rad, image_height_px);
  return *this;
}

RadialMesh::RadialMesh(const RadialMeshSpec& spec) : spec_(spec) {
  const RadialMeshSpec& s = spec_;
  const double H = s.eye_height_m;
  if (s.rays < 3) throw Error("rays: must be >= 3, got " + std::to_string(s.rays));
  if (!(std::isfinite(H) && H > 0.0)) throw Error("eye_height_m: must be > 0, got " + num(H));
  if (!(std::isfinite(s.delta_alpha_rad) && s.delta_alpha_rad > 0.0))
    throw Error("delta_alpha: must be > 0, got " + deg(s.delta_alpha_rad));
  if (!(std::isfinite(s.alpha0_rad) && s.alpha0_rad > 0.0 && s.alpha0_rad < 0.5 * kPi))
    throw Error("alpha0: must be in (0°, 90°) (0 would put ring 0 on the centre vertex), got " +
                deg(s.alpha0_rad));
  if (s.rings < 0) throw Error("rings: must be >= 1, got " + std::to_string(s.rings));
  int M = s.rings;
  if (M == 0) {
    if (!(std::isfinite(s.max_range_m) && s.max_range_m > 0.0))
      throw Error("max_range_m: give a ring count or a maximum range > 0, got " +
                  num(s.max_range_m));
    const double r0 = H * std::tan(s.alpha0_rad);
    if (s.max_range_m < r0)
      throw Error("max_range_m: " + num(s.max_range_m) + " m is inside ring 0 (radius " + num(r0) +
                  " m)");
    // largest j with α0 + j Δα ≤ atan(R / H)
    const double jmax = (std::atan(s.max_range_m / H) - s.alpha0_rad) / s.delta_alpha_rad;
    if (jmax + 1.0 > kMaxVertices / s.rays)
      throw Error("max_range_m: " + num(s.max_range_m) + " m needs more than " + num(kMaxVertices) +
                  " vertices; use a larger delta_alpha");
    M = static_cast<int>(std::floor(jmax + 1e-9)) + 1;
  }
  if (static_cast<double>(M) * s.rays > kMaxVertices)
    throw Error("rings: " + std::to_string(M) + " rings × " + std::to_string(s.rays) +
                " rays is more than " + num(kMaxVertices) + " vertices");
  const double alpha_last = s.alpha0_rad + (M - 1) * s.delta_alpha_rad;
  if (!(alpha_last < 0.5 * kPi))
    throw Error("rings: ring " + std::to_string(M - 1) + " at nadir angle " + deg(alpha_last) +
                " is past the horizon (must be < 90°)");
  angular_rings_ = M;
  radius_.reserve(M + 1);
  for (int j = 0; j < M; ++j) {
    // r_j = H tan(α0 + j Δα): ring j is seen at nadir angle α0 + j Δα from the eye (seed
    // thesis III.D.1, "adjacent vertices ... subtend a constant vertical angle").
    radius_.push_back(H * std::tan(s.alpha0_rad + j * s.delta_alpha_rad));
  }
  if (s.skirt) {
    const double horizon = horizon_distance_m(H);
    const double rs = s.skirt_radius_m == 0.0 ? horizon : s.skirt_radius_m;
    if (!std::isfinite(rs) || rs < 0.0)
      throw Error("skirt_radius_m: must be > 0 (0 = the horizon), got " + num(rs));
    if (!(rs > radius_.back())) {
      throw Error(s.skirt_radius_m == 0.0
                      ? "rings: last ring radius " + num(radius_.back()) +
                            " m is past the horizon (" + num(horizon) + " m at eye height " +
                            num(H) + " m); use fewer rings or no skirt"
                      : "skirt_radius_m: " + num(rs) + " m must be beyond the last ring (" +
                            num(radius_.back()) + " m)");
    }
    radius_.push_back(rs);
  }

  // vertices: centre, then ring by ring
  const int N = s.rays;
  const int R = rings();
  x_.reserve(1 + static_cast<std::size_t>(R) * N);
  y_.reserve(x_.capacity());
  x_.push_back(0.0);
  y_.push_back(0.0);
  for (int j = 0; j < R; ++j) {
    for (int i = 0; i < N; ++i) {
      const double th = kTwoPi * i / N;
      x_.push_back(radius_[j] * std::cos(th));
      y_.push_back(radius_[j] * std::sin(th));
    }
  }
  // triangles, counter-clockwise from above
  indices_.reserve(3 * (static_cast<std::size_t>(N) + 2 * static_cast<std::size_t>(N) * (R - 1)));
  for (int i = 0; i < N; ++i) {
    const int i1 = (i + 1) % N;
    indices_.insert(indices_.end(), {0u, vertex(0, i), vertex(0, i1)});
  }
  for (int b = 1; b < R; ++b) {
    for (int i = 0; i < N; ++i) {
      const int i1 = (i + 1) % N;
      const std::uint32_t a = vertex(b - 1, i), c = vertex(b - 1, i1), d = vertex(b, i1),
                          e = vertex(b, i);
      indices_.insert(indices_.end(), {a, e, d});
      indices_.insert(indices_.end(), {a, d, c});
    }
  }
}

double RadialMesh::ring_nadir_angle_rad(int j) const {
  return std::atan(radius_[j] / spec_.eye_height_m);
}

double RadialMesh::ring_spacing_m(int j) const {
  SEAWAY_CHECK(j >= 0 && j < rings(), "ring index out of range");
  const double chord = 2.0 * radius_[j] * std::sin(kPi / spec_.rays);
  if (j >= angular_rings_) return std::max(radius_[j] - radius_[angular_rings_ - 1], chord);
  const double inner = j == 0 ? radius_[0] : radius_[j] - radius_[j - 1];
  const double outer = j + 1 < angular_rings_ ? radius_[j + 1] - radius_[j] : 0.0;
  return std::max({inner, outer, chord});
}

double RadialMesh::centre_spacing_m() const {
  return angular_rings_ > 1 ? std::max(radius_[0], radius_[1] - radius_[0]) : radius_[0];
}

std::size_t RadialMesh::band_first_triangle(int b) const {
  const std::size_t N = static_cast<std::size_t>(spec_.rays);
  return b == 0 ? 0 : N + 2 * N * static_cast<std::size_t>(b - 1);
}

}  // namespace seaway::ocean
