#pragma once
// `seaway drive`'s Dear ImGui panels: helm & telemetry (with the strip charts of the
// selected vessel and its RAO ghost, axis values on both axes), sea state (changes the sea
// live), vessels (spawn), and the F1 key help. Drawn between render::ImGuiLayer::new_frame()
// and render(); they read the DriveSim and change it only through its helm and sea calls.
#include <deque>
#include <string>
#include <vector>

#include "apps/drive_input.h"
#include "apps/drive_sim.h"
#include "ocean/sea_state.h"
#include "render/cameras.h"

namespace seaway::apps {

/// A fixed-length history for a strip chart.
struct Strip {
  std::deque<float> v;
  void push(float x, std::size_t n) {
    v.push_back(x);
    while (v.size() > n) v.pop_front();
  }
};

/// The smallest "nice" value ≥ x (1, 2, 2.5 or 5 × 10^k) for a chart's axis limit; x ≤ 0
/// gives 0.
double nice_ceiling(double x);

/// The sea-state panel's editable values (compass degrees as the user writes them).
struct SeaPanel {
  int type = 2;  // 0 regular, 1 seed generator, 2 JONSWAP
  float reg_amplitude = 1.0f, reg_wavelength = 100.0f, reg_direction = 45.0f;
  int seed_n = 7;
  float seed_amplitude = 1.0f, seed_wavelength = 80.0f, seed_direction = 45.0f;
  float hs = 2.5f, tp = 8.0f, gamma = 3.3f, js_direction = 45.0f, spreading = 10.0f;
  int js_components = 64;
  std::string message;
  bool error = false;
  void from(const ocean::SeaStateSpec& s);
  ocean::SeaStateSpec spec() const;
};

/// The wind-and-current panel's editable values (compass degrees: the wind from, the current to).
struct EnvPanel {
  float wind_m_s = 0.0f, wind_from_deg = 0.0f;
  bool gusts = false;
  float current_m_s = 0.0f, current_to_deg = 0.0f;
  /// Reads the values the sim has now.
  void from(const DriveSim& sim);
};

/// What the panels show and the app's state they may change.
struct DriveUi {
  bool paused = false, show_help = false;
  double time_scale = 1.0;
  render::CameraMode camera = render::CameraMode::kChase;
  double fps = 0.0, rtf = 0.0, phys_ms = 0.0;
  std::string status;
  std::vector<std::string> spawn_hulls;
  int spawn_choice = 0;
  SeaPanel sea;
  EnvPanel env;
};

/// A panel's place on the screen as drawn in the last frame [px, top-left origin].
struct PanelRect {
  std::string name;
  float x = 0, y = 0, w = 0, h = 0;
  bool shown = true;  ///< false while it is drawn transparent (placed, not yet settled)
  bool overlaps(const PanelRect& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
};

class DrivePanels {
 public:
  /// history_n: samples kept per strip chart; sample_dt_s: simulated time between them.
  explicit DrivePanels(std::size_t history_n = 300, double sample_dt_s = 0.1);
  /// A new telemetry sample for the strip charts (the selected vessel).
  void push(const TelemetrySample& s);
  /// Empties the strip charts (another vessel selected, a reset).
  void clear();
  /// Draws every panel. Buttons add to actions (reset, camera, spawn). Returns true when the
  /// sea state was changed (the app rebuilds its ocean surface from sim.field()).
  bool draw(DriveSim& sim, const TelemetrySample& last, DriveUi& ui, DriveActions& actions,
            int width_px, int height_px);
  /// Every panel's rectangle in the last frame drawn (helm, sea state, wind & current,
  /// vessels). The panels are laid out from each other's measured sizes over the first
  /// frames (sea state top right, wind & current under it, vessels under that when there is
  /// room, else at the bottom left of wind & current), so none overlaps another; the user may
  /// move them afterwards. Until then the two panels placed from others' sizes are drawn
  /// transparent (shown false), so no frame shows them over another panel.
  const std::vector<PanelRect>& rects() const { return rects_; }

 private:
  void helm_panel(DriveSim& sim, const TelemetrySample& s, DriveUi& ui, DriveActions& actions);
  bool sea_panel(DriveSim& sim, DriveUi& ui, int width_px);
  void env_panel(DriveSim& sim, DriveUi& ui, int width_px, int height_px);
  void vessels_panel(DriveSim& sim, DriveUi& ui, DriveActions& actions, int width_px,
                     int height_px);
  void chart(const char* label, const char* unit, const Strip& phys, const Strip& ghost,
             double min_limit, bool time_axis) const;
  std::size_t n_;
  double dt_;
  Strip heave_, gheave_, roll_, groll_, pitch_, gpitch_;
  std::vector<PanelRect> rects_, prev_;  // this frame's and the last frame's
  int frames_ = 0;                       // frames drawn (the layout is applied over the first)
  bool hide_ = false;                    // the panel being drawn is transparent (settling)
  void record_rect(const char* name);
  const PanelRect* prev(const char* name) const;
};

}  // namespace seaway::apps
