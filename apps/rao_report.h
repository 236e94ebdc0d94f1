#pragma once
// The report of `seaway rao` (and `seaway rao merge`): run.json, cases.csv, plots and the HTML
// report in the output directory, and the summary table (or one JSON document) on stdout.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "apps/rao_results.h"
#include "apps/rao_study.h"

namespace seaway::apps {

/// The parameters of a sweep for run.json and the report: hull, particulars (lengths in m),
/// the sweep, the models, the shard and the notes of the request and the study.
nlohmann::json rao_run_json(const RaoRequest& req, const RaoStudy& study);

/// Writes out/cases.csv, out/run.json, the plots and out/report.html for the cases (sorted by
/// index here), then prints the summary table and a line on the files (or, json, one JSON
/// document) on stdout. tolerance > 0 counts the physics amplitudes (heave m/m, rotations per
/// unit wave slope) that leave the linear model by more than tolerance (relative); wall_s [s]
/// is the sweep's wall time. Returns the exit code: 3 when any value is outside, else 0.
int write_rao_report(const std::filesystem::path& out, std::vector<RaoCaseResult>& cases,
                     const nlohmann::json& run, bool json, double tolerance, double wall_s,
                     const std::vector<ExperimentPoint>& exp = {});

}  // namespace seaway::apps
