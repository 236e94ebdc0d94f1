#include "apps/drive_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "ocean/angles.h"

namespace seaway::apps {

namespace {
constexpr int kLayoutFrames = 6;  // frames over which the panels are placed from their sizes
constexpr float kGap = 8.0f;      // between neighbouring panels [px]
}  // namespace

namespace {

const ImVec4 kPhysColour(1.0f, 0.75f, 0.2f, 1.0f), kGhostColour(0.5f, 0.9f, 1.0f, 1.0f);

}  // namespace

double nice_ceiling(double x) {
  if (!(x > 0.0)) return 0.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= x * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

void SeaPanel::from(const ocean::SeaStateSpec& s) {
  auto f = [](double v, float fallback) { return std::isfinite(v) ? float(v) : fallback; };
  switch (s.type) {
    case ocean::SeaType::kRegular:
      type = 0;
      reg_amplitude =
          std::isfinite(s.amplitude_m) ? float(s.amplitude_m) : f(0.5 * s.height_m, reg_amplitude);
      reg_wavelength = f(s.wavelength_m, reg_wavelength);
      reg_direction = float(s.direction_deg);
      break;
    case ocean::SeaType::kSeed:
      type = 1;
      seed_n = s.components > 0 ? s.components : seed_n;
      seed_amplitude = f(s.amplitude_m, seed_amplitude);
      seed_wavelength = f(s.wavelength_m, seed_wavelength);
      seed_direction = float(s.direction_deg);
      break;
    default:
      type = 2;
      hs = f(s.hs_m, hs);
      tp = f(s.tp_s, tp);
      gamma = f(s.gamma, gamma);
      js_direction = float(s.direction_deg);
      spreading = float(s.spreading_s);
      js_components = s.components > 0 ? std::min(s.components, 256) : js_components;
  }
}

ocean::SeaStateSpec SeaPanel::spec() const {
  ocean::SeaStateSpec s;
  if (type == 0) {
    s.type = ocean::SeaType::kRegular;
    s.amplitude_m = reg_amplitude;
    s.wavelength_m = reg_wavelength;
    s.direction_deg = reg_direction;
  } else if (type == 1) {
    s.type = ocean::SeaType::kSeed;
    s.components = seed_n;
    s.amplitude_m = seed_amplitude;
    s.wavelength_m = seed_wavelength;
    s.direction_deg = seed_direction;
  } else {
    s.type = ocean::SeaType::kJonswap;
    s.hs_m = hs;
    s.tp_s = tp;
    s.gamma = gamma;
    s.direction_deg = js_direction;
    s.spreading_s = spreading;
    s.components = js_components;
  }
  return s;
}

DrivePanels::DrivePanels(std::size_t history_n, double sample_dt_s)
    : n_(history_n), dt_(sample_dt_s) {}

void DrivePanels::push(const TelemetrySample& s) {
  heave_.push(float(s.heave_m), n_);
  gheave_.push(float(s.ghost_heave_m), n_);
  roll_.push(float(s.roll_deg), n_);
  groll_.push(float(s.ghost_roll_deg), n_);
  pitch_.push(float(s.pitch_deg), n_);
  gpitch_.push(float(s.ghost_pitch_deg), n_);
}

void DrivePanels::clear() {
  for (Strip* st : {&heave_, &gheave_, &roll_, &groll_, &pitch_, &gpitch_}) st->v.clear();
}

// One strip chart: the physics trace and the ghost's over the same frame, symmetric about 0
// with a "nice" limit; the values of the limits and of 0 on the left, and (time_axis) the
// time span below.
void DrivePanels::chart(const char* label, const char* unit, const Strip& phys, const Strip& ghost,
                        double min_limit, bool time_axis) const {
  const std::vector<float> a(phys.v.begin(), phys.v.end()), b(ghost.v.begin(), ghost.v.end());
  double m = min_limit;
  for (float x : a) m = std::max(m, double(std::abs(x)));
  for (float x : b) m = std::max(m, double(std::abs(x)));
  const float lim = float(nice_ceiling(m));
  const float label_w = 48.0f, width = 300.0f, height = 56.0f;
  const ImVec2 pos = ImGui::GetCursorPos();
  const ImVec2 at(pos.x + label_w, pos.y);
  char title[64];
  std::snprintf(title, sizeof title, "%s [%s]", label, unit);
  ImGui::SetCursorPos(at);
  if (a.empty()) {
    ImGui::Dummy(ImVec2(width, height));
  } else {
    ImGui::PushStyleColor(ImGuiCol_PlotLines, kPhysColour);
    ImGui::PlotLines("##phys", a.data(), int(a.size()), 0, title, -lim, lim, ImVec2(width, height));
    ImGui::PopStyleColor();
  }
  const ImVec2 r0 = ImGui::GetItemRectMin(), r1 = ImGui::GetItemRectMax();
  if (!b.empty()) {
    ImGui::SetCursorPos(at);
    ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_PlotLines, kGhostColour);
    ImGui::PlotLines("##ghost", b.data(), int(b.size()), 0, nullptr, -lim, lim,
                     ImVec2(width, height));
    ImGui::PopStyleColor(2);
  }
  // the value axis: +lim, 0, −lim, right-aligned against the frame; a faint zero line
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  const float mid = 0.5f * (r0.y + r1.y), fh = ImGui::GetFontSize();
  auto value = [&](float v, float y) {
    char buf[24];
    std::snprintf(buf, sizeof buf, v == 0.0f ? "0" : "%+g", double(v));
    const float w = ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(r0.x - w - 4.0f, y), text, buf);
  };
  value(lim, r0.y);
  value(0.0f, mid - 0.5f * fh);
  value(-lim, r1.y - fh);
  dl->AddLine(ImVec2(r0.x, mid), ImVec2(r1.x, mid), IM_COL32(255, 255, 255, 48));
  if (time_axis) {
    const double span = double(std::max(a.size(), b.size())) * dt_;
    char left[32];
    std::snprintf(left, sizeof left, "-%.0f s", span);
    ImGui::SetCursorPosX(at.x);
    ImGui::TextDisabled("%s", left);
    const char* now = "now";
    ImGui::SameLine(at.x + width - ImGui::CalcTextSize(now).x);
    ImGui::TextDisabled("%s", now);
  }
}

void DrivePanels::record_rect(const char* name) {
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  rects_.push_back({name, p.x, p.y, sz.x, sz.y, !hide_});
}

const PanelRect* DrivePanels::prev(const char* name) const {
  for (const PanelRect& r : prev_)
    if (r.name == name) return &r;
  return nullptr;
}

void DrivePanels::helm_panel(DriveSim& sim, const TelemetrySample& s, DriveUi& ui,
                             DriveActions& actions) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("Helm & telemetry", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("t %.1f s   %s x%.2g   camera %s", sim.time(), ui.paused ? "PAUSED" : "run",
              ui.time_scale, render::camera_mode_name(ui.camera));
  {
    // the selected vessel (Tab cycles)
    const std::string cur = sim.vessel_name(sim.selected());
    if (ImGui::BeginCombo("vessel (Tab)", cur.c_str())) {
      for (std::size_t i = 0; i < sim.vessel_count(); ++i) {
        const std::string label = sim.vessel_name(i) + " (" + sim.vessel_hull(i).name +
                                  (sim.manual(i) ? ", helm" : ", scenario") + ")";
        if (ImGui::Selectable(label.c_str(), i == sim.selected()) && i != sim.selected()) {
          sim.select(i);
          clear();
        }
      }
      ImGui::EndCombo();
    }
  }
  ImGui::Text("speed %.2f m/s (%.1f kn)  heading %05.1f", s.speed_m_s, s.speed_m_s * 1.943844,
              s.heading_deg);
  ImGui::Text("rudder %+.1f deg (cmd %+.1f, + port)", s.rudder_deg, s.rudder_cmd_deg);
  ImGui::Text("shaft %.1f rpm (cmd %.1f)", s.shaft_rpm, s.shaft_rpm_cmd);
  if (sim.controllable_pitch())
    ImGui::Text("pitch P/D %.3f (cmd %.2f, CPP)   thrust %.0f kN", s.pitch_ratio, s.pitch_ratio_cmd,
                s.thrust_kn);
  else
    ImGui::Text("pitch P/D %.2f (fixed)   thrust %.0f kN", s.pitch_ratio, s.thrust_kn);
  ImGui::Text("encounter freq %.3f rad/s", s.encounter_rad_s);
  ImGui::Text("%.1f fps   physics x%.2f real time (%.1f ms)", ui.fps, ui.rtf, ui.phys_ms);
  float rpm = float(sim.shaft_rpm_cmd());
  if (ImGui::SliderFloat("shaft rpm", &rpm, float(-0.5 * sim.max_rpm()), float(sim.max_rpm())))
    sim.set_shaft_rpm(rpm);
  if (sim.controllable_pitch()) {
    float pd = float(sim.pitch_ratio_cmd());
    if (ImGui::SliderFloat("pitch P/D", &pd, float(sim.min_pitch_ratio()),
                           float(sim.max_pitch_ratio()), "%.2f"))
      sim.set_pitch_ratio(pd);
  }
  float rud = float(ocean::rad_to_deg(sim.rudder_cmd_rad()));
  const float rmax = float(ocean::rad_to_deg(sim.max_rudder_rad()));
  if (ImGui::SliderFloat("rudder deg", &rud, -rmax, rmax, "%.0f (+ port)"))
    sim.set_rudder_rad(ocean::deg_to_rad(rud));
  float ts = float(ui.time_scale);
  if (ImGui::SliderFloat("time scale", &ts, 0.25f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    ui.time_scale = std::clamp(double(ts), 0.25, 8.0);
  if (ImGui::Button(ui.paused ? "resume" : "pause")) ui.paused = !ui.paused;
  ImGui::SameLine();
  if (ImGui::Button("reset")) actions.reset = true;
  ImGui::SameLine();
  if (ImGui::Button("camera")) ++actions.cycle_camera;
  ImGui::SameLine();
  if (ImGui::Button("F1 help")) ui.show_help = !ui.show_help;
  ImGui::Separator();
  ImGui::TextColored(kPhysColour, "physics");
  ImGui::SameLine();
  ImGui::TextColored(kGhostColour, "RAO ghost");
  chart("heave", "m", heave_, gheave_, 0.5, false);
  chart("roll", "deg", roll_, groll_, 1.0, false);
  chart("pitch", "deg", pitch_, gpitch_, 0.5, true);
  // every force element of the selected vessel by name (engine/standard_elements.h): its last
  // wrench about G in body axes and its time — a new element appears here by itself
  if (ImGui::CollapsingHeader("forces (body axes, about G)")) {
    const engine::World& w = sim.world();
    const int i = int(sim.selected());
    ImGui::Text("%-20s %9s %9s %9s %10s %7s", "element", "X kN", "Y kN", "Z kN", "|M| kN m", "us");
    for (std::size_t k = 0; k < w.element_count(i); ++k) {
      const BodyWrench& f = w.element_wrench(i, k);
      ImGui::Text("%-20s %9.1f %9.1f %9.1f %10.1f %7.1f", w.element_name(i, k),
                  1e-3 * f.force_B.x(), 1e-3 * f.force_B.y(), 1e-3 * f.force_B.z(),
                  1e-3 * f.torque_B.norm(), 1e6 * w.element_seconds(i, k));
    }
  }
  if (!ui.status.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 350.0f);
    ImGui::TextWrapped("%s", ui.status.c_str());
    ImGui::PopTextWrapPos();
  }
  record_rect("Helm & telemetry");
  ImGui::End();
}

bool DrivePanels::sea_panel(DriveSim& sim, DriveUi& ui, int width_px) {
  SeaPanel& sea = ui.sea;
  ImGui::SetNextWindowPos(ImVec2(float(width_px) - 10.0f, 10), ImGuiCond_FirstUseEver,
                          ImVec2(1.0f, 0.0f));
  ImGui::Begin("Sea state", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  bool apply = false;
  apply |= ImGui::RadioButton("regular", &sea.type, 0);
  ImGui::SameLine();
  apply |= ImGui::RadioButton("seed generator", &sea.type, 1);
  ImGui::SameLine();
  apply |= ImGui::RadioButton("JONSWAP", &sea.type, 2);
  auto edited = [&]() { apply |= ImGui::IsItemDeactivatedAfterEdit(); };
  if (sea.type == 0) {
    ImGui::SliderFloat("amplitude m", &sea.reg_amplitude, 0.0f, 5.0f), edited();
    ImGui::SliderFloat("wavelength m", &sea.reg_wavelength, 10.0f, 400.0f), edited();
    ImGui::SliderFloat("direction deg", &sea.reg_direction, 0.0f, 360.0f), edited();
  } else if (sea.type == 1) {
    ImGui::SliderInt("components N", &sea.seed_n, 1, 31), edited();
    ImGui::SliderFloat("amplitude m", &sea.seed_amplitude, 0.0f, 5.0f), edited();
    ImGui::SliderFloat("wavelength m", &sea.seed_wavelength, 10.0f, 400.0f), edited();
    ImGui::SliderFloat("direction deg", &sea.seed_direction, 0.0f, 360.0f), edited();
  } else {
    ImGui::SliderFloat("Hs m", &sea.hs, 0.1f, 12.0f), edited();
    ImGui::SliderFloat("Tp s", &sea.tp, 3.0f, 20.0f), edited();
    ImGui::SliderFloat("gamma", &sea.gamma, 1.0f, 7.0f), edited();
    ImGui::SliderFloat("direction deg", &sea.js_direction, 0.0f, 360.0f), edited();
    ImGui::SliderFloat("spreading s", &sea.spreading, 0.0f, 30.0f), edited();
    ImGui::SliderInt("components", &sea.js_components, 8, 256), edited();
  }
  apply |= ImGui::Button("apply");
  ImGui::SameLine();
  ImGui::TextDisabled("(applied on release)");
  bool changed = false;
  if (apply) {
    try {
      sim.set_sea(sea.spec());
      changed = true;
      const ocean::SeaSummary sm = sim.field()->summary();
      char buf[160];
      std::snprintf(buf, sizeof buf, "applied: %zu components, Hs %.2f m, Tp %.1f s",
                    sim.field()->components().size(), sm.hs_m, sm.tp_s);
      sea.message = buf;
      sea.error = false;
    } catch (const Error& e) {
      sea.message = e.what();
      sea.error = true;
    }
  }
  if (!sea.message.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 300.0f);
    if (sea.error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.4f, 1));
    ImGui::TextWrapped("%s%s", sea.error ? "rejected: " : "", sea.message.c_str());
    if (sea.error) ImGui::PopStyleColor();
    ImGui::PopTextWrapPos();
  }
  record_rect("Sea state");
  ImGui::End();
  return changed;
}

void EnvPanel::from(const DriveSim& sim) {
  const ocean::WindSpec w = sim.wind_spec();
  wind_m_s = float(w.speed_m_s);
  wind_from_deg = float(ocean::rad_to_deg(w.from_rad));
  gusts = w.gusts.enabled;
  const Eigen::Vector3d& c = sim.current_W();
  current_m_s = float(c.head<2>().norm());
  double to = current_m_s > 0.0f ? ocean::rad_to_deg(std::atan2(c.x(), c.y())) : current_to_deg;
  if (to < 0.0) to += 360.0;
  current_to_deg = float(to);
}

namespace {

// an arrow through the centre of a compass (north up) toward compass direction to_deg, of
// length frac (0..1) of the radius, with a head at its tip
void compass_arrow(ImDrawList* dl, ImVec2 c, float r, double to_deg, double frac, ImU32 col,
                   float thickness) {
  if (frac <= 0.0) return;
  const double a = ocean::deg_to_rad(to_deg);
  const float l = float(r * std::clamp(frac, 0.15, 1.0));
  const ImVec2 d(float(std::sin(a)), float(-std::cos(a)));  // screen y down
  const ImVec2 tail(c.x - d.x * l, c.y - d.y * l), tip(c.x + d.x * l, c.y + d.y * l);
  dl->AddLine(tail, tip, col, thickness);
  const ImVec2 n(-d.y, d.x);
  const float h = 9.0f;
  dl->AddTriangleFilled(
      tip, ImVec2(tip.x - d.x * h + n.x * h * 0.5f, tip.y - d.y * h + n.y * h * 0.5f),
      ImVec2(tip.x - d.x * h - n.x * h * 0.5f, tip.y - d.y * h - n.y * h * 0.5f), col);
}

}  // namespace

void DrivePanels::env_panel(DriveSim& sim, DriveUi& ui, int width_px, int height_px) {
  EnvPanel& env = ui.env;
  // below the sea-state panel, on the right (laid out from its measured size over the first
  // frames, while the auto-resizing panels settle)
  const PanelRect* sea = prev("Sea state");
  if (frames_ < kLayoutFrames && sea)
    ImGui::SetNextWindowPos(ImVec2(float(width_px) - 10.0f, sea->y + sea->h + kGap),
                            ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  else
    ImGui::SetNextWindowPos(ImVec2(float(width_px) - 10.0f, 250.0f), ImGuiCond_FirstUseEver,
                            ImVec2(1.0f, 0.0f));
  ImGui::Begin("Wind & current", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  bool wind = false, current = false;
  ImGui::SliderFloat("wind m/s", &env.wind_m_s, 0.0f, 40.0f, "%.1f");
  wind |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("from deg", &env.wind_from_deg, 0.0f, 360.0f, "%.0f");
  wind |= ImGui::IsItemDeactivatedAfterEdit();
  wind |= ImGui::Checkbox("gusts (NPD spectrum)", &env.gusts);
  ImGui::SliderFloat("current m/s", &env.current_m_s, 0.0f, 3.0f, "%.2f");
  current |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("to deg", &env.current_to_deg, 0.0f, 360.0f, "%.0f");
  current |= ImGui::IsItemDeactivatedAfterEdit();
  if (wind) {
    ocean::WindSpec w = sim.wind_spec();
    w.speed_m_s = env.wind_m_s;
    w.from_rad = ocean::deg_to_rad(env.wind_from_deg);
    w.gusts.enabled = env.gusts;
    if (env.gusts) w.gusts.seed = sim.scenario().seed;
    sim.set_wind(w);
  }
  if (current) sim.set_current(env.current_m_s, ocean::deg_to_rad(env.current_to_deg));
  // the compass, north up: the selected ship's heading (white), the wind blowing (yellow, toward
  // where it goes) and the current (cyan, where it flows)
  const float r = 60.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(2 * r + 20, 2 * r + 20));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 c(p0.x + r + 10, p0.y + r + 10);
  dl->AddCircle(c, r, IM_COL32(200, 200, 200, 160), 48, 1.5f);
  dl->AddText(ImVec2(c.x - 4, c.y - r - 2), IM_COL32(255, 255, 255, 255), "N");
  const TelemetrySample s = sim.sample();
  const double hdg = ocean::deg_to_rad(s.heading_deg);
  dl->AddLine(c, ImVec2(c.x + float(0.8 * r * std::sin(hdg)), c.y - float(0.8 * r * std::cos(hdg))),
              IM_COL32(255, 255, 255, 255), 5.0f);
  if (s.wind_m_s > 0.0)
    compass_arrow(dl, c, r, s.wind_from_deg + 180.0, s.wind_m_s / 30.0, IM_COL32(255, 220, 40, 255),
                  3.0f);
  if (s.current_m_s > 0.0)
    compass_arrow(dl, c, r, s.current_to_deg, s.current_m_s / 2.0, IM_COL32(40, 220, 255, 255),
                  3.0f);
  ImGui::TextColored(ImVec4(1, 0.86f, 0.16f, 1), "wind %.1f m/s from %03.0f", s.wind_m_s,
                     s.wind_from_deg);
  ImGui::TextColored(ImVec4(0.16f, 0.86f, 1, 1), "current %.2f m/s to %03.0f", s.current_m_s,
                     s.current_to_deg);
  ImGui::TextDisabled("white: heading; B/V wind, J/K current");
  (void)height_px;
  record_rect("Wind & current");
  ImGui::End();
}

void DrivePanels::vessels_panel(DriveSim& sim, DriveUi& ui, DriveActions& actions, int width_px,
                                int height_px) {
  // under the wind-and-current panel when it fits, else at the bottom just left of it (right of
  // the helm panel)
  const PanelRect* env = prev("Wind & current");
  const PanelRect* me = prev("Vessels");
  if (frames_ < kLayoutFrames && env && me) {
    const float below = env->y + env->h + kGap;
    if (below + me->h <= float(height_px) - 10.0f)
      ImGui::SetNextWindowPos(ImVec2(float(width_px) - 10.0f, below), ImGuiCond_Always,
                              ImVec2(1.0f, 0.0f));
    else
      ImGui::SetNextWindowPos(ImVec2(env->x - kGap, float(height_px) - 10.0f), ImGuiCond_Always,
                              ImVec2(1.0f, 1.0f));
  } else {
    ImGui::SetNextWindowPos(ImVec2(float(width_px) - 10.0f, float(height_px) - 10.0f),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
  }
  ImGui::Begin("Vessels", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  // narrow (about 230 px) so that it fits between the helm panel and the right-hand column
  // at 960 px
  ImGui::Text("%zu physics, %zu RAO traffic", sim.vessel_count(), sim.traffic().size());
  ImGui::Text("selected %s", sim.vessel_name(sim.selected()).c_str());
  const auto& hulls = ui.spawn_hulls;
  ImGui::SetNextItemWidth(150.0f);
  if (ImGui::BeginCombo("hull", hulls.empty() ? "" : hulls[std::size_t(ui.spawn_choice)].c_str())) {
    for (std::size_t i = 0; i < hulls.size(); ++i)
      if (ImGui::Selectable(hulls[i].c_str(), int(i) == ui.spawn_choice)) ui.spawn_choice = int(i);
    ImGui::EndCombo();
  }
  if (ImGui::Button("spawn (N)")) ++actions.spawn;
  record_rect("Vessels");
  ImGui::End();
}

bool DrivePanels::draw(DriveSim& sim, const TelemetrySample& last, DriveUi& ui,
                       DriveActions& actions, int width_px, int height_px) {
  prev_.swap(rects_);
  rects_.clear();
  helm_panel(sim, last, ui, actions);
  const bool sea_changed = sea_panel(sim, ui, width_px);
  // the panels placed from the others' measured sizes stay transparent while they settle
  hide_ = frames_ < kLayoutFrames;
  if (hide_) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.0f);
  env_panel(sim, ui, width_px, height_px);
  vessels_panel(sim, ui, actions, width_px, height_px);
  if (hide_) ImGui::PopStyleVar();
  hide_ = false;
  ++frames_;
  if (ui.show_help) {
    ImGui::SetNextWindowPos(ImVec2(float(width_px) * 0.5f - 200.0f, 80), ImGuiCond_Appearing);
    ImGui::Begin("Keys (F1)", &ui.show_help, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(kDriveHelp);
    ImGui::End();
  }
  return sea_changed;
}

}  // namespace seaway::apps
