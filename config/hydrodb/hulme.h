#pragma once
// The floating hemisphere of Hulme (1982) as a hydrodynamic database: a documented generator
// (not hand-typed numbers) that reads the published tables
//   assets/reference/hulme1982_hemisphere_{heave,surge}_coefficients.csv
// (A/m₀ and B/(ω m₀) against ka = ω² a/g, m₀ = ρ 2/3 π a³; Hulme, J. Fluid Mech. 121, 1982)
// and builds the database about the centre of the waterplane (the sphere's centre), deep water:
// - A, B of heave and surge by monotone cubic (Fritsch–Carlson) interpolation in ka of the
//   tables, on a uniform ω grid; sway = surge by symmetry; roll, pitch, yaw and the surge–pitch
//   coupling are zero about the centre (every pressure normal passes through it).
//   A(∞): the tables' ka = ∞ rows; A(0): their ka = 0 rows.
// - Excitation magnitude by the Haskind relation, deep water (Newman 1977, §6.18):
//   B_jj = ω³/(4π ρ g³) ∫₀^{2π} |X_j(β)|² dβ ⇒ heave |X₃| = √(2ρg³B₃₃/ω³) (axisymmetric),
//   surge |X₁(β)| = √(4ρg³B₁₁/ω³) |cos β|, sway |X₂(β)| = √(4ρg³B₂₂/ω³) |sin β|.
// - Excitation phase from the long-wave (relative-motion) form, exact as ka → 0 and an
//   approximation otherwise: X₃ ∝ (C₃₃ − ω²A₃₃) + iωB₃₃, X₁ ∝ ω[B₁₁ + iω(ρV + A₁₁)] cos β.
//   The heave RAO's magnitude does not depend on it; its phase does.
// - Froude–Krylov part by exact integration of the incident pressure ρ g e^{kz} e^{−ik·x}
//   over the wetted hemisphere (φ integral in Bessel functions, θ by Gauss–Legendre):
//   F₃ = 2π ρ g a² ∫₀^{π/2} e^{−ka cos θ} J₀(ka sin θ) cos θ sin θ dθ,
//   F₁ = 2π i ρ g a² cos β ∫₀^{π/2} e^{−ka cos θ} J₁(ka sin θ) sin² θ dθ (F₂ with sin β);
//   scattered = X − F_FK.
// - Hydrostatics about the centre: C₃₃ = ρ g π a², all else 0 (the buoyancy part only).
#include <filesystem>
#include <vector>

#include "hydro/database.h"

namespace seaway::config {

struct HulmeOptions {
  double radius_m = 5.0;
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  int frequencies = 100;  ///< uniform in ω from ka_min to ka_max
  double ka_min = 0.05, ka_max = 10.0;
  std::vector<double> headings_deg = {0, 45, 90, 135, 180};
};

/// One row of a Hulme table (ka = ∞ as infinity).
struct HulmeRow {
  double ka, a_nd, b_nd;
};
/// Reads a table; throws Error("<file>: line <n>: …").
std::vector<HulmeRow> read_hulme_table(const std::filesystem::path& csv);

/// The database (about the waterplane centre). Tables from the given CSVs.
hydro::Database hulme_hemisphere(const std::filesystem::path& heave_csv,
                                 const std::filesystem::path& surge_csv,
                                 const HulmeOptions& opts = {});

/// Exact Froude–Krylov force per unit amplitude on the hemisphere (surge, heave) at k, β.
Vector6c hemisphere_froude_krylov(double radius_m, double k_rad_m, double beta_rad,
                                  double density_kg_m3, double gravity_m_s2);

}  // namespace seaway::config
