#include "sim/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "hydro/linear_model.h"
#include "ocean/constants.h"
#include "sim/linear_metrics.h"
#include "sim/recorder.h"
#include "sim/restraint.h"

namespace seaway::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using ocean::rad_to_deg;

// The linear-model metrics of a restrained vessel (sim/linear_metrics.h): the model is
// built now, from the hull, the vessel's speed and restraint and the sea's own components.
std::vector<std::pair<std::string, double>> linear_metrics(const MetricInput& in) {
  std::vector<std::pair<std::string, double>> out;
  const Scenario& s = *in.scenario;
  const VesselSpec& v = *in.vessel;
  const ocean::WaveField& field = *in.field;
  if (in.t->empty()) return out;
  buoyancy::PanelLinearModelOptions lo;
  lo.density_kg_m3 = field.options().density_kg_m3;
  lo.gravity_m_s2 = in.g_m_s2;
  lo.depth_m = field.options().depth_m;
  // with a hydrodynamic database the same one the time domain uses (A(ω), B(ω), scattered
  // excitation: hydro/linear_model.h); without one hydro::LinearModel is buoyancy's
  const std::shared_ptr<const hydro::Database>& db = v.database;  // the run's own
  Restraint rs = soft_restraint(*v.hull, v.restraint.period_s, v.restraint.damping_ratio);
  rs.stiffness(5) += speed_yaw_stiffness(db.get(), v.speed_m_s);  // as the runner's restraint
  lo.extra_stiffness = rs.stiffness;
  lo.extra_damping = rs.damping;
  hydro::LinearModelOptions ho;
  ho.panel = lo;
  const hydro::LinearModel model(*v.hull, db.get(), v.speed_m_s, ho);
  const std::vector<ResponseLine> lines =
      linear_response_lines(model, field.components(), v.heading_rad, v.x_m, v.y_m);
  const std::vector<double>& T = *in.t;
  const double t_start = std::isnan(s.transient_s) ? 0.5 * T.back() : s.transient_s;
  const std::array<const std::vector<double>*, 3> traces = {in.heave, in.roll, in.pitch};
  if (s.sea_components == 1) {
    for (int k = 0; k < 3; ++k) {
      const double expected = lines.empty() ? kNaN : lines[0].amplitude[k];
      const double we = lines.empty() ? kNaN : lines[0].omega_e_rad_s;
      out.emplace_back(std::string(kResponseDofs[k]) + "_rao_ratio_linear",
                       rao_ratio(T, *traces[k], we, t_start, expected));
    }
    return out;
  }
  const std::size_t i0 =
      static_cast<std::size_t>(std::lower_bound(T.begin(), T.end(), t_start) - T.begin());
  const std::vector<double> t(T.begin() + static_cast<std::ptrdiff_t>(i0), T.end());
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> x(traces[k]->begin() + static_cast<std::ptrdiff_t>(i0),
                                traces[k]->end());
    double var = 0.0;
    for (const auto& l : lines) var += l.energy[k];
    const std::string n = kResponseDofs[k];
    out.emplace_back(n + "_std_ratio_linear", std_ratio(x, var));
    std::vector<double> lin = synthesise(lines, k, t);
    for (std::size_t i = 0; i < t.size(); ++i) lin[i] *= field.ramp(t[i]);
    const std::array<double, 3> b = band_ratios(x, lin, s.time_step_s, lines);
    for (int j = 0; j < 3; ++j)
      out.emplace_back(n + "_band" + std::to_string(j + 1) + "_ratio_linear", b[j]);
  }
  return out;
}

engine::VesselTelemetry final_state(const MetricInput& in) { return in.world->state(in.index); }
double final_speed(const MetricInput& in) { return in.track->back().u_m_s; }
double mean_z(const MetricInput& in) {
  return in.samples ? in.z_sum / double(in.samples) : final_state(in).pose.p_WB.z();
}

// |Σ_i J_c,i| / Σ_i |J_c,i| over all vessels: 0 when contacts conserve momentum (Newton's
// third law); NaN without contacts
double contact_impulse_balance(const MetricInput& in) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mag = 0.0;
  long long contacts = 0;
  for (int j = 0; j < static_cast<int>(in.world->vessel_count()); ++j) {
    const engine::ContactStats cj = in.world->contact_stats(j);
    sum += cj.impulse_W;
    mag += cj.impulse_W.norm();
    contacts += cj.contact_substeps;
  }
  return contacts > 0 && mag > 0.0 ? sum.norm() / mag : kNaN;
}

bool energy_ok(const MetricInput& in) { return in.has_energy && in.e0_J > 0.0; }

constexpr MetricScope kR = MetricScope::kRegularLinear, kI = MetricScope::kIrregularLinear;

double lin(const MetricInput& in, const char* n) { return in.linear(n); }

const MetricDef kTable[] = {
    {"final_speed_m_s", "m/s", MetricScope::kEvery, final_speed,
     "forward speed through the water at the end (body x)"},
    {"froude_number", "-", MetricScope::kEvery,
     [](const MetricInput& in) { return final_speed(in) / std::sqrt(in.g_m_s2 * in.length_m); },
     "Fn = U / √(g L) at the end"},
    {"final_heading_deg", "deg", MetricScope::kEvery,
     [](const MetricInput& in) {
       return rad_to_deg(attitude_of(final_state(in).pose.R_WB).heading_rad);
     },
     "compass heading at the end"},
    {"max_abs_roll_deg", "deg", MetricScope::kEvery,
     [](const MetricInput& in) { return rad_to_deg(in.max_abs_roll_rad); }, "largest |roll|"},
    {"max_abs_pitch_deg", "deg", MetricScope::kEvery,
     [](const MetricInput& in) { return rad_to_deg(in.max_abs_pitch_rad); }, "largest |pitch|"},
    {"final_x_m", "m", MetricScope::kEvery,
     [](const MetricInput& in) { return final_state(in).pose.p_WB.x(); }, "G east at the end"},
    {"final_y_m", "m", MetricScope::kEvery,
     [](const MetricInput& in) { return final_state(in).pose.p_WB.y(); }, "G north at the end"},
    {"rms_heave_m", "m", MetricScope::kEvery,
     [](const MetricInput& in) {
       if (!in.samples) return 0.0;
       const double m = in.z_sum / double(in.samples);
       return std::sqrt(std::max(0.0, in.z_sq / double(in.samples) - m * m));
     },
     "standard deviation of G's height"},
    {"mean_z_m", "m", MetricScope::kEvery, mean_z, "mean height of G"},
    {"final_z_m", "m", MetricScope::kEvery,
     [](const MetricInput& in) { return final_state(in).pose.p_WB.z(); }, "G's height at the end"},
    {"roll_period_s", "s", MetricScope::kEvery,
     [](const MetricInput& in) { return zero_crossing_period(*in.t, *in.roll); },
     "mean period between up-crossings of roll"},
    {"heave_period_s", "s", MetricScope::kEvery,
     [](const MetricInput& in) { return zero_crossing_period(*in.t, *in.heave); },
     "mean period between up-crossings of heave"},
    {"final_vz_m_s", "m/s", MetricScope::kEvery,
     [](const MetricInput& in) { return final_state(in).twist.v_WB.z(); },
     "vertical velocity of G at the end (sinking)"},
    {"max_penetration_m", "m", MetricScope::kEvery,
     [](const MetricInput& in) { return in.world->contact_stats(in.index).max_penetration_m; },
     "deepest contact penetration"},
    {"contact_impulse_N_s", "N s", MetricScope::kEvery,
     [](const MetricInput& in) { return in.world->contact_stats(in.index).impulse_W.norm(); },
     "|contact impulse| on this vessel"},
    {"contact_impulse_balance", "-", MetricScope::kEvery, contact_impulse_balance,
     "|Σ J_c| / Σ |J_c| over all vessels (0: momentum conserved)"},
    {"initial_energy_J", "J", MetricScope::kEvery,
     [](const MetricInput& in) { return in.has_energy ? in.e0_J : kNaN; },
     "calm water: energy above the equilibrium at t = 0"},
    {"max_energy_ratio", "-", MetricScope::kEvery,
     [](const MetricInput& in) { return energy_ok(in) ? in.e_max_J / in.e0_J : kNaN; },
     "calm water: largest energy over the initial"},
    {"final_energy_ratio", "-", MetricScope::kEvery,
     [](const MetricInput& in) { return energy_ok(in) ? in.e_last_J / in.e0_J : kNaN; },
     "calm water: final energy over the initial"},
    {"final_shaft_rpm", "rpm", MetricScope::kEvery,
     [](const MetricInput& in) {
       const auto& props = in.world->actuators(in.index).propellers();
       return props.empty() ? 0.0 : props[0].rpm;
     },
     "first propeller's shaft speed at the end"},
    // linear-model ratios (sim/linear_metrics.h)
    {"heave_rao_ratio_linear", "-", kR,
     [](const MetricInput& in) { return lin(in, "heave_rao_ratio_linear"); },
     "heave first harmonic over the linear RAO"},
    {"roll_rao_ratio_linear", "-", kR,
     [](const MetricInput& in) { return lin(in, "roll_rao_ratio_linear"); },
     "roll first harmonic over the linear RAO"},
    {"pitch_rao_ratio_linear", "-", kR,
     [](const MetricInput& in) { return lin(in, "pitch_rao_ratio_linear"); },
     "pitch first harmonic over the linear RAO"},
    {"heave_std_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "heave_std_ratio_linear"); },
     "heave σ over the linear σ"},
    {"heave_band1_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "heave_band1_ratio_linear"); },
     "heave spectrum, low band"},
    {"heave_band2_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "heave_band2_ratio_linear"); },
     "heave spectrum, middle band"},
    {"heave_band3_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "heave_band3_ratio_linear"); },
     "heave spectrum, high band"},
    {"roll_std_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "roll_std_ratio_linear"); },
     "roll σ over the linear σ"},
    {"roll_band1_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "roll_band1_ratio_linear"); },
     "roll spectrum, low band"},
    {"roll_band2_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "roll_band2_ratio_linear"); },
     "roll spectrum, middle band"},
    {"roll_band3_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "roll_band3_ratio_linear"); },
     "roll spectrum, high band"},
    {"pitch_std_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "pitch_std_ratio_linear"); },
     "pitch σ over the linear σ"},
    {"pitch_band1_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "pitch_band1_ratio_linear"); },
     "pitch spectrum, low band"},
    {"pitch_band2_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "pitch_band2_ratio_linear"); },
     "pitch spectrum, middle band"},
    {"pitch_band3_ratio_linear", "-", kI,
     [](const MetricInput& in) { return lin(in, "pitch_band3_ratio_linear"); },
     "pitch spectrum, high band"},
    // manoeuvres (sim/manoeuvres.h; NaN when not completed)
    {"approach_speed_m_s", "m/s", MetricScope::kManoeuvre,
     [](const MetricInput& in) { return in.approach_speed_m_s; }, "speed at the manoeuvre's start"},
    {"advance_m", "m", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_90 ? tc.advance_m : kNaN;
     },
     "advance at 90° heading change"},
    {"advance_L", "-", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_90 ? tc.advance_m / in.length_m : kNaN;
     },
     "advance / L"},
    {"transfer_m", "m", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_90 ? tc.transfer_m : kNaN;
     },
     "transfer at 90°"},
    {"tactical_diameter_m", "m", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_180 ? tc.tactical_diameter_m : kNaN;
     },
     "tactical diameter (at 180°)"},
    {"tactical_diameter_L", "-", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_180 ? tc.tactical_diameter_m / in.length_m : kNaN;
     },
     "tactical diameter / L"},
    {"time_to_90_s", "s", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_90 ? tc.time_to_90_s : kNaN;
     },
     "time from the rudder order to 90°"},
    {"time_to_180_s", "s", MetricScope::kTurningCircle,
     [](const MetricInput& in) {
       const auto& tc = in.turning_circle();
       return tc.reached_180 ? tc.time_to_180_s : kNaN;
     },
     "time from the rudder order to 180°"},
    {"first_overshoot_deg", "deg", MetricScope::kZigZag,
     [](const MetricInput& in) { return in.zigzag().first_overshoot_deg; }, "first overshoot"},
    {"second_overshoot_deg", "deg", MetricScope::kZigZag,
     [](const MetricInput& in) { return in.zigzag().second_overshoot_deg; }, "second overshoot"},
    {"initial_turning_L", "-", MetricScope::kZigZag,
     [](const MetricInput& in) { return in.zigzag().initial_turning_m / in.length_m; },
     "track until the heading changed ψ, / L"},
    {"L_over_V_s", "s", MetricScope::kZigZag,
     [](const MetricInput& in) { return in.length_m / in.approach_speed_m_s; },
     "L / approach speed (IMO's time scale)"},
    {"track_reach_m", "m", MetricScope::kStopping,
     [](const MetricInput& in) {
       const auto& sp = in.stopping();
       return sp.stopped ? sp.track_reach_m : kNaN;
     },
     "track reach until u ≤ 0"},
    {"track_reach_L", "-", MetricScope::kStopping,
     [](const MetricInput& in) {
       const auto& sp = in.stopping();
       return sp.stopped ? sp.track_reach_m / in.length_m : kNaN;
     },
     "track reach / L"},
    {"head_reach_m", "m", MetricScope::kStopping,
     [](const MetricInput& in) {
       const auto& sp = in.stopping();
       return sp.stopped ? sp.head_reach_m : kNaN;
     },
     "head reach along the original course"},
    {"stop_time_s", "s", MetricScope::kStopping,
     [](const MetricInput& in) {
       const auto& sp = in.stopping();
       return sp.stopped ? sp.time_s : kNaN;
     },
     "time from the engine order to the stop"},
};

}  // namespace

const TurningCircle& MetricInput::turning_circle() const {
  if (!turning_) turning_ = sim::turning_circle(*track, vessel->manoeuvre.start_s);
  return *turning_;
}

const ZigZag& MetricInput::zigzag() const {
  const Manoeuvre& m = vessel->manoeuvre;
  if (!zigzag_) zigzag_ = sim::zigzag(*track, m.start_s, m.switch_rad, m.to_starboard);
  return *zigzag_;
}

const Stopping& MetricInput::stopping() const {
  if (!stopping_) stopping_ = sim::stopping(*track, vessel->manoeuvre.start_s);
  return *stopping_;
}

double MetricInput::linear(const char* name) const {
  if (!linear_) linear_ = linear_metrics(*this);
  for (const auto& [n, v] : *linear_)
    if (n == name) return v;
  return kNaN;
}

std::span<const MetricDef> metric_table() { return kTable; }

bool metric_applies(const MetricDef& m, const VesselSpec& v, int sea_components) {
  switch (m.scope) {
    case MetricScope::kEvery:
      return true;
    case MetricScope::kManoeuvre:
      return v.manoeuvre.type != ManoeuvreType::kNone;
    case MetricScope::kTurningCircle:
      return v.manoeuvre.type == ManoeuvreType::kTurningCircle;
    case MetricScope::kZigZag:
      return v.manoeuvre.type == ManoeuvreType::kZigZag;
    case MetricScope::kStopping:
      return v.manoeuvre.type == ManoeuvreType::kStopping;
    case MetricScope::kRegularLinear:
      return v.restraint.enabled && sea_components == 1;
    case MetricScope::kIrregularLinear:
      return v.restraint.enabled && sea_components >= 2;
  }
  return false;
}

std::vector<Metric> compute_metrics(const MetricInput& in) {
  std::vector<Metric> out;
  for (const MetricDef& m : metric_table())
    if (metric_applies(m, *in.vessel, in.scenario->sea_components))
      out.push_back({m.name, m.compute(in)});
  return out;
}

std::vector<std::string> scenario_metric_names(const Manoeuvre& m) {
  // the metrics every vessel has and its manoeuvre's (sim/metrics.h)
  VesselSpec v;
  v.manoeuvre = m;
  std::vector<std::string> names;
  for (const MetricDef& d : metric_table())
    if (d.scope != MetricScope::kRegularLinear && d.scope != MetricScope::kIrregularLinear &&
        metric_applies(d, v, 0))
      names.emplace_back(d.name);
  return names;
}

namespace {

const MetricDef* find_metric(const std::string& name) {
  for (const MetricDef& d : metric_table())
    if (name == d.name) return &d;
  return nullptr;
}

}  // namespace

std::vector<std::string> scenario_metric_names(const VesselSpec& v, int sea_components) {
  std::vector<std::string> names;
  for (const MetricDef& d : metric_table())
    if (metric_applies(d, v, sea_components)) names.emplace_back(d.name);
  return names;
}

std::string linear_metric_requirement(const std::string& metric, const VesselSpec& v,
                                      int sea_components) {
  const MetricDef* d = find_metric(metric);
  const bool rao = d && d->scope == MetricScope::kRegularLinear,
             irr = d && d->scope == MetricScope::kIrregularLinear;
  if (!rao && !irr) return "";
  if (!v.restraint.enabled)
    return metric +
           " compares with the linear model about steady motion: the vessel needs a "
           "`restraint` (soft surge/sway/yaw springs)";
  if (rao && sea_components != 1)
    return metric + " needs a regular sea (exactly one wave component), the sea has " +
           std::to_string(sea_components);
  if (irr && sea_components < 2)
    return metric + " needs an irregular sea (two or more wave components), the sea has " +
           std::to_string(sea_components);
  return "";
}

double zero_crossing_period(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = std::min(t.size(), x.size());
  double first = kNaN, last = kNaN;
  long long crossings = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double a = x[i - 1], b = x[i];
    // a crossing: strictly changes sign, or arrives at exactly zero from a non-zero value
    if (!((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0))) continue;
    const double tc = t[i - 1] + (t[i] - t[i - 1]) * (a / (a - b));
    if (crossings == 0) first = tc;
    last = tc;
    ++crossings;
  }
  if (crossings < 3) return kNaN;
  return 2.0 * (last - first) / static_cast<double>(crossings - 1);
}

}  // namespace seaway::sim
