#pragma once
// The cases of an RAO sweep and their results (physics, linear model, closed form, reference),
// with the files a sweep writes: cases.csv, plots, an HTML report, and run.json (parameters).
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace seaway::apps {

/// One case of a sweep: a hull at Froude number fn in regular waves of λ/L at encounter angle
/// heading_deg (μ: 180 head seas) and steepness H/λ.
struct RaoCase {
  int index = 0;  ///< position in the full sweep (shards keep it)
  double fn = 0.0, heading_deg = 180.0, lambda_over_l = 1.0, steepness = 0.01;
  double omega_rad_s = 0.0, omega_e_rad_s = 0.0, k_rad_m = 0.0, speed_m_s = 0.0;
};

enum RaoDof { kHeave = 0, kPitch = 1, kRoll = 2 };
inline constexpr const char* kRaoDofNames[3] = {"heave", "pitch", "roll"};

/// Amplitude (heave m/m; pitch, roll rad/m) and phase [deg] of one model, per dof.
struct ModelRao {
  std::array<std::optional<double>, 3> amp, phase_deg;
  bool any() const { return amp[0] || amp[1] || amp[2]; }
};

struct PhysicsDiagnostics {
  bool converged = false;
  double residual = 0.0;         ///< RMS fit residual / amplitude (heave)
  double second_harmonic = 0.0;  ///< |2ω_e| / |ω_e| amplitude ratio (heave)
  double wall_s = 0.0;
};

struct RaoCaseResult {
  RaoCase c;
  ModelRao physics, linear, closed_form, reference;
  PhysicsDiagnostics diag;
  /// The hydrodynamic model the physics and linear curves used ("constant estimates (hull
  /// file)", "imported database: …", "strip theory: …"); "" when unknown (a merged CSV).
  std::string hydrodynamics;
};

enum class RaoModel { kPhysics, kLinear, kClosedForm, kReference };
inline constexpr const char* kRaoModelNames[4] = {"physics", "linear", "closed_form", "reference"};
const ModelRao& model_of(const RaoCaseResult& r, RaoModel m);
ModelRao& model_of(RaoCaseResult& r, RaoModel m);

/// Writes cases.csv (one row per case, every model and dof) atomically.
void write_cases_csv(const std::filesystem::path& path, const std::vector<RaoCaseResult>& rs);
/// Reads a cases.csv written by write_cases_csv (for `seaway rao merge`).
std::vector<RaoCaseResult> read_cases_csv(const std::filesystem::path& path);

/// The cases as JSON (the --json document's "cases").
nlohmann::json cases_json(const std::vector<RaoCaseResult>& rs);

/// A measured or published RAO point (`--reference exp.csv`, docs/formats.md "Experiment
/// RAO CSV"): drawn as a point, never interpolated or extrapolated.
struct ExperimentPoint {
  int dof = kHeave;
  double fn = 0.0, heading_deg = 180.0;
  double lambda_over_l = 0.0;  ///< λ/L (from ω by deep-water dispersion when the file gives ω)
  double amp = 0.0;            ///< heave z/ζ [m/m]; pitch and roll θ/(kζ) [-]
  std::optional<double> phase_deg;
  std::string label;
};

/// True when the CSV's header is the experiment format (a `lambda_over_l` or `omega_rad_s`
/// column and no `speed_m_s`), false for the RAO-table format of buoyancy::RaoTable.
bool is_experiment_csv(const std::filesystem::path& path);
/// Reads an experiment CSV for a hull of length L [m]; throws Error("<file>: line <n>: <column>:
/// <problem>").
std::vector<ExperimentPoint> read_experiment_csv(const std::filesystem::path& path,
                                                 double length_m);

/// The sentences of the report's summary: per Froude number and heading, how physics and the
/// linear model agree in heave and pitch amplitude and phase, where they differ most, and the
/// mean absolute error of each model against experiment points of the same case.
std::vector<std::string> agreement_summary(const std::vector<RaoCaseResult>& rs,
                                           const std::vector<ExperimentPoint>& exp);

/// Plots heave, pitch and roll RAO (rotations per unit wave slope) and phase against λ/L
/// (physics as points, models as lines) into dir/rao_{heave,pitch,roll}.png and
/// rao_phase_{heave,pitch,roll}.png (roll only when any model has it and it is not zero by
/// symmetry: head or following seas only). Returns the files written.
/// Also one figure per (Fn, heading), rao_case_fn<Fn>_mu<μ>.png: amplitude and phase of heave
/// and pitch (and roll when not zero by symmetry) against λ/L with ω_e on the top axis, every
/// model and the experiment points of that case.
std::vector<std::filesystem::path> write_plots(const std::filesystem::path& dir,
                                               const std::vector<RaoCaseResult>& rs,
                                               const std::string& title,
                                               const std::vector<ExperimentPoint>& exp = {});

/// True when every case is in head or following seas (μ 0° or 180°), where a port–starboard
/// symmetric hull does not roll.
bool roll_zero_by_symmetry(const std::vector<RaoCaseResult>& rs);

/// Self-contained HTML report: a summary (cases, convergence, notes, INCOMPLETE when
/// run["incomplete"]), plots, the case table (scrolls in its box) (plots inlined as data URIs).
void write_html_report(const std::filesystem::path& path, const std::vector<RaoCaseResult>& rs,
                       const nlohmann::json& run, const std::vector<std::filesystem::path>& plots,
                       const std::vector<ExperimentPoint>& exp = {});

/// One-screen summary table.
std::string summary_table(const std::vector<RaoCaseResult>& rs);

}  // namespace seaway::apps
