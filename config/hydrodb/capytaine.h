#pragma once
// Capytaine's NetCDF (xarray) output as a hydrodynamic database (Capytaine docs, "Outputs";
// saved with separate_complex_values): variables
//   omega(omega) [rad/s], wave_direction(wave_direction) [rad, direction of travel from +x],
//   radiating_dof, influenced_dof (names Surge…Yaw), rho, g, water_depth (0-d or attributes),
//   added_mass, radiation_damping (omega × radiating_dof × influenced_dof, any order),
//   diffraction_force, Froude_Krylov_force (complex × omega × wave_direction × influenced_dof).
// A(i, j) = added_mass[radiating = j, influenced = i]. Capytaine's time dependence is e^{−iωt}:
// the excitation is conjugated to the project's e^{iωt}. Diffraction force = the scattered
// part. The data refer to the rotation centre of the Capytaine body (the caller moves to G).
#include <filesystem>

#include "hydro/database.h"

namespace seaway::config {

/// Throws Error("<file>: <variable>: <problem>") for a malformed file.
hydro::Database read_capytaine(const std::filesystem::path& file);

}  // namespace seaway::config
