#pragma once
// WEC-Sim BEMIO HDF5 (.h5) as a hydrodynamic database (WEC-Sim docs, "BEMIO"): datasets
//   /simulation_parameters/{rho, g, water_depth, w [rad/s], wave_dir [deg]}
//   /bodyN/hydro_coeffs/added_mass/{all, inf_freq}        stored as A/ρ
//   /bodyN/hydro_coeffs/radiation_damping/all              stored as B/(ρω)
//   /bodyN/hydro_coeffs/excitation/{re, im}, …/froude-krylov/{re, im}, …/scattering/{re, im}
//                                                          stored as X/(ρg)
//   /bodyN/hydro_coeffs/linear_restoring_stiffness         stored as C/(ρg)
// MATLAB array order: a MATLAB [6, 6Nb, Nω] array is an HDF5 dataset of dims [Nω, 6Nb, 6]
// (column-major written as row-major); arrays stored the other way round ([6, 6Nb, Nω]) are
// recognised by which dimension has Nω entries. WAMIT's e^{iωt} convention (no conjugation).
// Body N's own couplings: columns 6(N−1) … 6N−1.
#include <filesystem>

#include "hydro/database.h"

namespace seaway::config {

/// Throws Error("<file>: <dataset>: <problem>") for a malformed file.
hydro::Database read_bemio(const std::filesystem::path& file, int body = 1);

}  // namespace seaway::config
