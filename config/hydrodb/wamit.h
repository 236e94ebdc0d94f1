#pragma once
// WAMIT output files as a hydrodynamic database (WAMIT User Manual v7, ch. 4 "Output"):
//   .1    PER I J Ā B̄        added mass and damping;  PER = −1, 0: only Ā (see below)
//   .3    PER β I |X̄| φ Re Im  diffraction (total) excitation, β and φ in degrees
//   .3fk  same layout          Froude–Krylov part;   .3sc: scattered part
//   .hst  I J C̄              hydrostatic restoring
// Non-dimensional by the fluid density ρ, gravity g and length ULEN = L (not in the files):
//   A = Ā ρ Lᵏ, B = B̄ ρ Lᵏ ω (k = 3, 4, 5 for translation–translation, mixed, rotation–
//   rotation); X = X̄ ρ g A Lᵐ (m = 2 forces, 3 moments); C = C̄ ρ g Lᵏ (k = 2, 3, 4).
// Time dependence e^{iωt}, phases leads over the incident elevation at the origin — the
// project's convention. Modes 1–6 of one body only. PER > 0 is a period [s]; PER = 0 is the
// zero period, i.e. the infinite-frequency limit A(∞), and PER < 0 (WAMIT writes −1) the
// infinite period, A(0) (WAMIT User Manual v7, 4.2), on import and on export alike; a file
// whose trend says the opposite is read as WAMIT defines it, with a warning. Coefficients
// not listed are zero; a coupling or mode
// listed at one frequency (and heading) must be listed at all of them.
// The data refer to the WAMIT body origin; the caller moves them to G (hydro::transform_to_g).
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

#include "hydro/database.h"

namespace seaway::config {

/// The conventions a WAMIT-format file may use (other exporters' choices). The database is
/// always in body axes (x forward, y port, z up; hydro/database.h); a file in other axes is
/// mapped by T = diag(sx, sy, 1, d sx, d sy, d), d = sx sy (rotations are pseudovectors, so a
/// mirror flips them once more): A_B = T A_F T, B_B = T B_F T, C_B = T C_F T, X_B = T X_F, and a
/// heading by its direction of travel, (cos β_B, sin β_B) = (sx cos β_F, sy sin β_F).
struct WamitConventions {
  bool x_aft = false;        ///< the file's x points aft (sx = −1); else forward
  bool y_starboard = false;  ///< the file's y points to starboard (sy = −1); else port; z is up
  /// .1 index order: false = WAMIT's (I the mode of the force, J the radiating mode);
  /// true = I the radiating mode (the transpose, as Capytaine's WAMIT exporter writes).
  bool i_radiating = false;
  /// β: false = WAMIT's, the direction the waves travel to (counter-clockwise from +x);
  /// true = the direction they come from (β_to = β_from + 180°).
  bool heading_from = false;
};

struct WamitOptions {
  double ulen_m = 1.0;  ///< WAMIT's ULEN [m]
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  double depth_m = std::numeric_limits<double>::infinity();
  WamitConventions conventions;  ///< of the files read (default: WAMIT's own)
};

/// The texts of one WAMIT run (empty string = file absent) and their names for messages.
struct WamitTexts {
  std::string one, three, three_fk, three_sc, hst;
  /// mean drift, far field (momentum: surge, sway, yaw): the body free (.8) and, as seaway
  /// writes it, held fixed (<stem>_fixed.8); optional
  std::string eight, eight_fixed;
  std::string name_one = "x.1", name_three = "x.3", name_three_fk = "x.3fk",
              name_three_sc = "x.3sc", name_hst = "x.hst", name_eight = "x.8",
              name_eight_fixed = "x_fixed.8";
};

/// Parses the texts into a database (about the WAMIT origin, speed 0). Throws
/// seaway::Error("<file>: line <n>: <field>: <problem>") for a malformed file.
hydro::Database parse_wamit(const WamitTexts& t, const WamitOptions& opts);

/// Reads <stem>.1 (required) and <stem>.3, .3fk, .3sc, .hst, .8 and <stem>_fixed.8 when present
/// (and the water depth HBOT from <stem>.pot's second line when present: > 0 sets depth_m)
/// (the .8 files: PER β₁ β₂ I MOD PHA RE IM, unidirectional β₁ = β₂, modes 1, 2, 6, RE taken as
/// F̄ / (ρ g A² Lᵏ), on the excitation files' frequencies and headings); path names the .1.
hydro::Database read_wamit(const std::filesystem::path& file_1, const WamitOptions& opts);

/// Writes speed index 0 of db as <stem>.1, .3 (total), .3fk, .3sc (when split) and .hst
/// (when present), and the mean drift when the database has it (.8 far field, modes 1, 2, 6;
/// .9 near field, 1–6; the body free; <stem>_fixed.8/.9 the body fixed; F / (ρ g A² Lᵏ), k = 1
/// forces, 2 moments; export only),
/// and <stem>.pot, WAMIT's potential control file with the water depth HBOT (−1 infinite),
/// the periods and headings (export only; the depth as WAMIT records it),
/// non-dimensional with ULEN ulen_m, ρ and g of the database, in the given
/// conventions (default WAMIT's: body axes, I the force mode, β towards); each file written
/// atomically. Returns the paths written.
std::vector<std::filesystem::path> write_wamit(const hydro::Database& db,
                                               const std::filesystem::path& stem,
                                               double ulen_m = 1.0,
                                               const WamitConventions& conventions = {});

}  // namespace seaway::config
