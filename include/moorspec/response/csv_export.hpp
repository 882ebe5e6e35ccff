// CSV files of moored RAOs and response spectra (issue 15: "CSV of RAOs and spectra"), for
// spreadsheets and plotting tools. One header line naming every column with its unit, then one
// row per frequency; numbers with 9 significant digits; '#' comment lines first say what the
// file is (case condition, conventions).
#pragma once

#include <string>

#include "moorspec/response/berth_case.hpp"

namespace moorspec::response {

/// Moored RAOs: columns direction_deg, omega_rad_s, period_s, then per quantity
/// "<name>_amplitude_<unit>" and "<name>_phase_deg" (units m_per_m, deg_per_m for rotations,
/// kN_per_m for lines and fenders; names with spaces and dots as underscores: line_1, manifold_x).
/// One block of rows per heading, frequencies ascending.
std::string rao_csv(const BerthCase& c, const MooredRaos& r);

/// Response spectra: columns band (wave_frequency | low_frequency), omega_rad_s, then per quantity
/// "<name>_<unit>" in SI (m2_s_per_rad, rad2_s_per_rad, N2_s_per_rad); the wave-frequency rows on
/// the integration grid, then the low-frequency (slow drift + gusts) rows on the difference-
/// frequency grid (none with --no-drift). A sea of several wave systems (swell and wind sea) adds,
/// per system and quantity, "<name>_<system>_<unit>": the wave-frequency spectrum to that system
/// alone (they sum to the total column); empty in the low-frequency rows (each system's slow drift
/// alone is in the JSON's wave_systems as a variance).
std::string spectra_csv(const BerthCase& c, const ResponseResult& r);

}  // namespace moorspec::response
