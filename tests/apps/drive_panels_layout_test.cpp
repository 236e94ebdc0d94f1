// ctest-labels: unit slow
// `seaway drive`'s panels at 960×600 and 1280×720 (issue 29: at 960×600 the Vessels panel lay
// over the Wind & current panel). The real panels, drawn by Dear ImGui without a window (a
// headless context: the default font and the dark style drive uses, no renderer backend), for
// the default scenario: after the first frames no two panels overlap and every panel lies on
// the screen. Label slow: building the default scenario's DriveSim (its ghost's linear model)
// takes 2.6 s alone, about 4 s beside another test.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdio>
#include <string>
#include <utility>

#include "apps/drive_panels.h"
#include "apps/drive_sim.h"
#include "buoyancy/hull.h"

namespace seaway::apps {
namespace {

// the rectangles of every frame drawn, first to last
std::vector<std::vector<PanelRect>> layout(DriveSim& sim, int w, int h) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(float(w), float(h));
  io.DeltaTime = 1.0f / 20.0f;
  ImGui::StyleColorsDark();
  unsigned char* px = nullptr;
  int tw = 0, th = 0;
  io.Fonts->GetTexDataAsRGBA32(&px, &tw, &th);  // builds the font atlas (no texture upload)
  DriveUi ui;
  ui.spawn_hulls = buoyancy::bundled_hulls();
  ui.sea.from(sim.sea_spec());
  ui.env.from(sim);
  ui.status = "selected ship120";
  DrivePanels panels;
  DriveActions actions;
  std::vector<std::vector<PanelRect>> frames;
  for (int f = 0; f < 12; ++f) {
    panels.push(sim.sample());
    ImGui::NewFrame();
    panels.draw(sim, sim.sample(), ui, actions, w, h);
    ImGui::Render();
    frames.push_back(panels.rects());
  }
  ImGui::DestroyContext();
  return frames;
}

// no frame shows a panel over another: the panels still settling are drawn transparent (the
// first frames at 1280x720 showed Wind & current and Vessels over Sea state), and from the
// seventh frame on every panel is shown
void expect_no_frame_overlaps(const std::vector<std::vector<PanelRect>>& frames) {
  for (std::size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const std::vector<PanelRect>& r = frames[f];
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (f >= 6) {
        EXPECT_TRUE(r[i].shown) << r[i].name;
      }
      for (std::size_t j = i + 1; j < r.size(); ++j) {
        if (r[i].shown && r[j].shown) {
          EXPECT_FALSE(r[i].overlaps(r[j])) << r[i].name << " overlaps " << r[j].name;
        }
      }
    }
  }
}

void expect_apart(const std::vector<PanelRect>& r, int w, int h) {
  ASSERT_EQ(r.size(), 4u);
  for (const PanelRect& p : r)
    std::printf("  %dx%d: %-18s x %4.0f y %4.0f  %4.0f x %4.0f\n", w, h, p.name.c_str(), p.x, p.y,
                p.w, p.h);
  for (std::size_t i = 0; i < r.size(); ++i) {
    SCOPED_TRACE(r[i].name);
    EXPECT_GT(r[i].w, 50.0f);
    EXPECT_GT(r[i].h, 30.0f);
    EXPECT_GE(r[i].x, 0.0f);
    EXPECT_GE(r[i].y, 0.0f);
    EXPECT_LE(r[i].x + r[i].w, float(w));
    EXPECT_LE(r[i].y + r[i].h, float(h));
    for (std::size_t j = i + 1; j < r.size(); ++j)
      EXPECT_FALSE(r[i].overlaps(r[j]))
          << r[i].name << " (" << r[i].x << ", " << r[i].y << ", " << r[i].w << " x " << r[i].h
          << ") overlaps " << r[j].name << " (" << r[j].x << ", " << r[j].y << ", " << r[j].w
          << " x " << r[j].h << ")";
  }
}

// one DriveSim (the default scenario) for both window sizes
TEST(DrivePanelsLayout, NoPanelOverlapsAnotherAt960x600And1280x720) {
  DriveSim sim;
  for (const auto& [w, h] : {std::pair{960, 600}, std::pair{1280, 720}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const std::vector<std::vector<PanelRect>> frames = layout(sim, w, h);
    expect_apart(frames.back(), w, h);
    expect_no_frame_overlaps(frames);
  }
}

TEST(DrivePanelsLayout, RectOverlap) {
  const PanelRect a{"a", 0, 0, 10, 10}, b{"b", 10, 0, 5, 5}, c{"c", 9, 9, 5, 5};
  EXPECT_FALSE(a.overlaps(b));  // touching edges do not overlap
  EXPECT_TRUE(a.overlaps(c));
  EXPECT_TRUE(c.overlaps(a));
}

}  // namespace
}  // namespace seaway::apps
