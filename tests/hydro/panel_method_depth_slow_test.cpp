// ctest-labels: slow physics
// The panel method in finite depth (hydro/panel_method.h, depth_m): a bottom-mounted
// surface-piercing vertical cylinder, fixed, with no bottom panels (the seabed is in the Green
// function, hydro/green_function_depth.h), against the exact horizontal excitation of MacCamy &
// Fuchs (1954), "Wave forces on piles: a diffraction theory", US Army Corps of Engineers, Beach
// Erosion Board, Tech. Memo 69. For the incident potential φ_I = (igA/ω) cosh k(z+h)/cosh kh
// e^{−ikx} the scattered field of a cylinder r = a is the series in Hₙ⁽²⁾(kr)/Hₙ⁽²⁾'(ka)
// (e^{iωt}), and the pressure integrated over the cylinder leaves the n = 1 term only:
//   |F_x| = ρ g A (4/k²) tanh(kh) / |H₁'(ka)|,  H₁' = J₁' − i Y₁', J₁' = J₀ − J₁/x, Y₁' = Y₀ − Y₁/x
// (the depth integral ∫_{−h}^0 cosh k(z+h) dz / cosh kh = tanh(kh)/k; in deep water tanh → 1);
// the Bessel functions from std::cyl_bessel_j / std::cyl_neumann.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "buoyancy/hull_generators.h"
#include "buoyancy/mesh.h"
#include "hydro/panel_method.h"
#include "tests/support/mirrored_mesh.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
constexpr double kRho = 1025.0, kG = 9.81;

// an exactly mirror-symmetric copy of m (the x > 0, y > 0 quarter mirrored twice)
buoyancy::TriMesh quarter_mirrored(const buoyancy::TriMesh& m) {
  return seaway::testing::mirrored_mesh(m, true);
}

// a vertical cylinder of radius a standing on the seabed z = −h, its side only (levels up to
// the seabed, two more above the waterline), the bottom cap dropped
buoyancy::TriMesh standing_cylinder(double a, double h, int segments, int levels) {
  buoyancy::CylinderParams p;
  p.radius_m = a;
  p.height_m = h + 2.0 * h / levels;
  p.segments = segments;
  p.levels = levels + 2;
  p.rings = 2;
  buoyancy::TriMesh m = buoyancy::make_cylinder(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -h));
  buoyancy::TriMesh side;
  side.vertices = m.vertices;
  for (const auto& t : m.triangles) {
    double zmax = -1e300;
    for (auto k : t) zmax = std::max(zmax, m.vertices[k].z());
    if (zmax > -h + 1e-9) side.triangles.push_back(t);  // not on the seabed
  }
  return quarter_mirrored(side);
}

// MacCamy & Fuchs (1954): the horizontal excitation per unit wave amplitude [N/m]
double maccamy_fuchs(double k, double a, double h) {
  const double x = k * a;
  const double j0 = std::cyl_bessel_j(0.0, x), j1 = std::cyl_bessel_j(1.0, x);
  const double y0 = std::cyl_neumann(0.0, x), y1 = std::cyl_neumann(1.0, x);
  const double dj = j0 - j1 / x, dy = y0 - y1 / x;
  return kRho * kG * 4.0 / (k * k) * std::tanh(k * h) / std::hypot(dj, dy);
}

TEST(PanelMethodFiniteDepthCylinder, StandingSurgeExcitationMatchesMacCamyFuchs) {
  const double a = 1.0, h = 2.0;
  PanelMethodOptions o;
  o.depth_m = h;
  o.zero_frequency = o.infinite_frequency = false;
  o.headings_rad = {0.0};
  const std::vector<double> kas{0.5, 1.0, 2.0};
  for (double ka : kas) {
    const double k = ka / a;
    o.omegas_rad_s.push_back(std::sqrt(kG * k * std::tanh(k * h)));
  }
  const buoyancy::TriMesh mesh = standing_cylinder(a, h, 32, 8);
  const PanelResult r = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "cylinder");
  std::printf("standing cylinder h/a = 2: %zu panels, lid %zu, symmetry %s, %.2f s\n", r.panels,
              r.lid_panels, r.symmetry.c_str(), r.assembly_s + r.solve_s + r.post_s);
  for (std::size_t i = 0; i < kas.size(); ++i) {
    const double ref = maccamy_fuchs(kas[i] / a, a, h);
    const double X = std::abs(r.froude_krylov[0][i][0] + r.scattered[0][i][0]);
    const double Xh = std::abs(r.haskind[0][i][0]);
    std::printf("  ka %.1f: MacCamy-Fuchs %.1f, panel method %.1f (%+.2f%%), Haskind %+.2f%%\n",
                kas[i], ref, X, 100 * (X / ref - 1), 100 * (Xh / ref - 1));
    EXPECT_NEAR(X, ref, 0.02 * ref) << "ka " << kas[i];
    EXPECT_NEAR(Xh, ref, 0.02 * ref) << "ka " << kas[i];
  }
}

}  // namespace
