#pragma once
// The report of `seaway hydro` (apps/hydro_study.h): WAMIT files per speed, the coefficient and
// kernel CSVs, the PNG plots and the summary (or one JSON document) on stdout.
#include <filesystem>
#include <string>

#include "apps/hydro_study.h"

namespace seaway::apps {

/// Writes into out (created): <hull>.1/.3/.3fk/.3sc/.hst (ULEN 1) for the first speed and
/// <hull>_fn<Fn>.* for the others, <hull>_coefficients.csv (diagonal A [kg, kg m^2], B [N s/m,
/// N m s/rad], viscous B and head-seas |X| [N/m, N m/m] per speed and ω [rad/s]),
/// <hull>_kernel.csv (K(t) [N/m, N m/rad] and its fit against t [s]) and, with plots, the PNGs
/// of A, B, |X| and K(t); then prints the database, the kernel and the fit quality and the
/// files written (json: one JSON document). Returns the exit code (0).
int write_hydro_report(const HydroStudy& study, const std::string& hull_name,
                       const std::filesystem::path& out, bool plots, bool json);

}  // namespace seaway::apps
