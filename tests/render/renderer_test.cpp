// ctest-labels: render
// Headless (OSMesa) frames that a black or garbled image cannot pass: sky above the horizon and
// water below it for a level camera, the hull where its projection says, the periscope
// reticle, and bit-identical reruns.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/error.h"
#include "ocean/sea_state.h"
#include "render/context.h"
#include "tests/render/render_fixture.h"

namespace seaway::render {
namespace {

constexpr int kW = 480, kH = 270;

ocean::WaveField sea() {
  ocean::SeaStateSpec s;
  s.type = ocean::SeaType::kJonswap;
  s.hs_m = 2.0;
  s.tp_s = 8.0;
  s.spreading_s = 8.0;
  s.components = 48;
  s.seed = 3;
  return ocean::build_wave_field(s);
}

double luminance(Rgba c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

struct Frame {
  Image img;
  FrameStats stats;
};

Frame render_frame(const Camera& cam, bool with_hull, bool wireframe = false, int msaa = 4,
                   bool fxaa = false, double yaw_rad = 0.0) {
  auto ctx = make_osmesa_context(kW, kH);
  Renderer r(*ctx, msaa, fxaa);
  const auto f = sea();
  RadialOcean ocean(f, testing::test_ocean_spec(kH, 0.8));
  SceneView v;
  v.camera = cam;
  v.ocean = &ocean.frame(10.0, cam, double(kW) / kH, wireframe);
  if (with_hull) {
    MeshInstance m;
    m.mesh = r.add_mesh(testing::box_mesh(40, 10, 8));
    m.p_WB = Eigen::Vector3d(0, 150, 1.0);  // 150 m north of the eye
    m.R_WB = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    v.meshes.push_back(m);
  }
  r.draw(v);
  return {r.read_image(), r.last_stats()};
}

void save(const Image& img, const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "seaway_render";
  std::filesystem::create_directories(dir);
  write_png(dir / name, img);
}

TEST(Renderer, LevelCameraSeesSkyAboveTheHorizonAndWaterBelow) {
  // eye 15 m up looking north, level: the horizon is just below the image centre
  // (dip √(2H/R) ≈ 0.12°), sky above, water below.
  const Camera cam = Camera::heading_pitch({0, 0, 15}, 0.0, 0.0, 0.8);
  const Frame fr = render_frame(cam, false);
  save(fr.img, "level.png");
  ASSERT_EQ(fr.img.width, kW);
  double sky_blue = 0, sky_lum = 0, sea_lum = 0;
  int n = 0;
  for (int x = 10; x < kW; x += 23) {
    const Rgba s = fr.img.at(x, kH / 10), w = fr.img.at(x, kH - kH / 10);
    sky_blue += s.b - s.r;
    sky_lum += luminance(s);
    sea_lum += luminance(w);
    EXPECT_GT(s.b, s.r) << "sky not blue at x=" << x;
    EXPECT_GT(w.b + w.g, 2 * w.r) << "water not blue-green at x=" << x;
    ++n;
  }
  EXPECT_GT(sky_lum / n, 120.0);  // bright sky
  EXPECT_LT(sea_lum / n, 110.0);  // darker sea looking down
  EXPECT_GT(sky_lum / n - sea_lum / n, 40.0);
  EXPECT_GT(fr.stats.ocean_triangles, 10000u);
  EXPECT_LT(fr.stats.ocean_triangles, 250000u);
  // the horizon: luminance jumps across a row near the middle, not at the top or bottom
  int horizon_row = -1;
  double best = 0;
  for (int y = 1; y < kH; ++y) {
    double d = 0;
    for (int x = 0; x < kW; x += 8)
      d += luminance(fr.img.at(x, y - 1)) - luminance(fr.img.at(x, y));
    if (d > best) {
      best = d;
      horizon_row = y;
    }
  }
  EXPECT_NEAR(horizon_row, kH / 2, kH / 12) << "horizon at row " << horizon_row;
}

TEST(Renderer, HullAppearsWhereItsProjectionSays) {
  const Camera cam = Camera::heading_pitch({0, 0, 15}, 0.0, -0.05, 0.8);
  const Frame with = render_frame(cam, true), without = render_frame(cam, false);
  save(with.img, "hull.png");
  // project the box centre (0, 150, 1) with the same matrices
  const Eigen::Vector4f c =
      cam.projection(double(kW) / kH) * cam.view() * Eigen::Vector4f(0, 150, 1, 1);
  const int px = int((c.x() / c.w() * 0.5 + 0.5) * kW), py = int((0.5 - c.y() / c.w() * 0.5) * kH);
  ASSERT_GT(px, 0);
  ASSERT_LT(px, kW);
  const Rgba h = with.img.at(px, py), e = without.img.at(px, py);
  EXPECT_GT(h.r, h.b) << "hull (red) not at its projected centre";
  EXPECT_LT(e.r, e.b);
  // the hull changes a compact region around its projection, and nothing far away
  int changed = 0, changed_far = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Rgba a = with.img.at(x, y), b = without.img.at(x, y);
      if (std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 30) {
        ++changed;
        if (std::abs(x - px) > kW / 5 || std::abs(y - py) > kH / 5) ++changed_far;
      }
    }
  EXPECT_GT(changed, 200);
  EXPECT_EQ(changed_far, 0);
  EXPECT_EQ(with.stats.mesh_triangles, 12u);
}

TEST(Renderer, PeriscopeReticleIsDrawn) {
  Camera cam = Camera::heading_pitch({0, 0, 1.5}, 0.5, 0.0, 0.15);
  cam.reticle = true;
  const Frame fr = render_frame(cam, false);
  save(fr.img, "periscope.png");
  // the vertical reticle line through the centre column (1 px wide, anti-aliased: look at the
  // darkest of the five central columns): dark rows above the centre gap, in the sky
  auto dark_rows = [](const Image& img) {
    int dark = 0;
    for (int y = kH / 2 - kH / 4; y < kH / 2 - 12; ++y) {
      double m = 255;
      for (int x = kW / 2 - 2; x <= kW / 2 + 2; ++x) m = std::min(m, luminance(img.at(x, y)));
      dark += m < 110;  // the sky there is ~200
    }
    return dark;
  };
  EXPECT_GT(dark_rows(fr.img), kH / 4 - 20);
  cam.reticle = false;
  EXPECT_EQ(dark_rows(render_frame(cam, false).img), 0);
}

TEST(Renderer, RerunsAreBitIdentical) {
  const Camera cam = Camera::heading_pitch({0, 0, 15}, 1.0, -0.1, 0.8);
  EXPECT_EQ(render_frame(cam, true).img.rgba, render_frame(cam, true).img.rgba);
}

TEST(Renderer, BadContextSizeIsAnError) {
  EXPECT_THROW(make_osmesa_context(0, 100), Error);
  EXPECT_THROW(make_osmesa_context(100, -1), Error);
}

// The FXAA pass (render/shaders.h) smooths the hull's edges toward what 4× MSAA draws: over
// the pixels where the unfiltered frame and the multisampled one differ (the edges), the FXAA
// frame is closer to the multisampled one — its mean colour difference at most 0.8 of the
// unfiltered frame's — and it leaves the rest of the picture alone (≥ 97 % of the pixels within
// 3/255 of the unfiltered frame).
TEST(Renderer, FxaaPassMovesEdgesTowardMultisampling) {
  // the hull turned 25° and seen from 50 m up, so that its edges run slanted across the pixels
  const Camera cam = Camera::heading_pitch({0, 100, 50}, 0.0, -0.77, 0.8);
  const double yaw = 25.0 * std::numbers::pi / 180.0;
  const Image none = render_frame(cam, true, false, 0, false, yaw).img;
  const Image fxaa = render_frame(cam, true, false, 0, true, yaw).img;
  const Image msaa = render_frame(cam, true, false, 4, false, yaw).img;
  save(fxaa, "fxaa.png");
  save(none, "fxaa_none.png");
  save(msaa, "fxaa_msaa.png");
  const auto d = [](Rgba a, Rgba b) {
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
  };
  double e_none = 0.0, e_fxaa = 0.0;
  int edges = 0, kept = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Rgba n = none.at(x, y), f = fxaa.at(x, y), m = msaa.at(x, y);
      if (d(f, n) <= 9) ++kept;
      if (d(n, m) < 30) continue;  // not an edge the multisampling changed
      ++edges;
      e_none += d(n, m);
      e_fxaa += d(f, m);
    }
  std::printf(
      "fxaa: %d edge pixels, mean difference from 4x MSAA %.1f (unfiltered %.1f); %.1f %% "
      "of pixels kept\n",
      edges, e_fxaa / std::max(edges, 1), e_none / std::max(edges, 1), 100.0 * kept / (kW * kH));
  ASSERT_GT(edges, 100);
  EXPECT_LT(e_fxaa, 0.8 * e_none);
  EXPECT_GT(double(kept) / (kW * kH), 0.97);
}

}  // namespace
}  // namespace seaway::render
