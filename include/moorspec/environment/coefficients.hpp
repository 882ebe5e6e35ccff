// Wind and current force and moment coefficients C(alpha) of a ship (report 4.2.2, 4.2.3):
//
//   current (eq. 4.9):  F1 = q_w C1 T B,      F2 = q_w C2 T Lpp,     F6 = q_w C6 T Lpp^2,
//   wind    (eq. 4.10): F1 = q_a C1 A_T,      F2 = q_a C2 A_L,       F6 = q_a C6 A_L Lpp,
//
// with q = rho V^2 / 2 and alpha the relative incidence. Roll, where a table gives it:
// current F4 = q_w C4 T Lpp T, wind F4 = q_a C4 A_L D (D the moulded depth).
//
// Conventions (one for all of moorspec, the same as wave headings): alpha is the direction the flow
// goes TO, relative to the ship, counter-clockwise from the bow axis x1 seen from above: 0 = flow
// from astern towards the bow, 90 = towards port (from starboard), 180 = head-on (from ahead).
// Forces are in ship axes (x1 forward, x2 to port), the yaw moment is positive bow-to-port and
// refers to midship (station 10) on the centreline, the roll moment to the still waterline; the
// loads module transports them to the CoG. Tables given as OCIMF prints them (angle the flow comes
// FROM, clockwise from the bow: 0 head-on, 90 from starboard) are read with
// "angle_convention": "from_bow" and converted, alpha = 180 - theta.
//
// File formats (JSON and CSV, one table per loading condition): docs/wind-current.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/mooring/design.hpp"

namespace moorspec::environment {

enum class Medium { wind, current };
const char* medium_name(Medium m);

/// Coefficient values at one incidence [-] (roll 0 when the table has none).
struct CoefficientValues {
  double surge = 0, sway = 0, yaw = 0, roll = 0;
};

/// C(alpha) of one loading condition on a closed circle alpha in [0, 360] deg, linear between the
/// tabulated angles (as the report's TERMSIM tables).
struct CoefficientTable {
  std::string source;              ///< where the numbers come from (file and its stated source, or the method)
  std::vector<double> alpha_deg;   ///< ascending, first 0, last 360
  std::vector<double> surge, sway, yaw, roll;  ///< same length; roll may be empty
  bool has_roll() const { return !roll.empty(); }
  /// Values at alpha [rad] (any value; wrapped to [0, 2 pi)).
  CoefficientValues at(double alpha_rad) const;
  /// d C / d alpha [1/rad] at alpha (slope of the interval containing alpha).
  CoefficientValues slope(double alpha_rad) const;
};

/// Options for reading and checking tables.
struct TableCheckOptions {
  double max_angle_step_deg = 30.0;  ///< a larger gap between tabulated angles is bad input
  /// Port/starboard symmetry of a full-circle table: |C(alpha) - s C(360 - alpha)| (s = +1 surge,
  /// -1 sway, yaw, roll) at most this fraction of the table's largest |C| of that mode.
  double symmetry_tolerance = 0.05;
};

/// Checks and completes a table as read (angles in the moorspec convention, any order of input
/// checks): strictly ascending angles in [0, 360]; a half circle [0, 180] is mirrored to the full
/// circle (sway, yaw, roll change sign), so it must have zero sway, yaw and roll at 0 and 180 deg;
/// a full circle must end at 360 with the values of 0 and, unless `asymmetric`, be port/starboard
/// symmetric. Throws InputError(file, json_path, rule) naming the loading condition and the angle.
CoefficientTable complete_table(CoefficientTable t, const std::string& file, const std::string& json_path,
                                bool asymmetric, const TableCheckOptions& options = {});

/// The tables of one medium for the loading conditions "ballast" (0 %) and "laden" (100 %).
struct CoefficientSet {
  Medium medium = Medium::wind;
  std::string file;  ///< where it was read from (for messages), or "built-in"
  std::map<std::string, CoefficientTable> by_loading;  ///< keys "ballast", "laden"
  /// The table at a loading percentage: linear between ballast and laden (the same rule as
  /// Ship::at_loading). InputError (naming the file and the missing condition) when the loading
  /// needs a condition the set does not have (0 % needs ballast, 100 % laden, between: both).
  CoefficientTable at_loading(double loading_pct) const;
};

/// Reads a coefficient file: JSON (".json") or CSV (anything else), see docs/wind-current.md.
/// `expected` is the medium the caller needs (a JSON file stating another one is bad input).
CoefficientSet read_coefficient_file(const std::string& path, Medium expected,
                                     const TableCheckOptions& options = {});
/// Same from text (tests); `source_name` names it in messages; `json` selects the format.
CoefficientSet read_coefficient_text(const std::string& text, const std::string& source_name, bool json,
                                     Medium expected, const TableCheckOptions& options = {});

// --- built-in estimates -------------------------------------------------------------------------

/// Isherwood (1972), "Wind resistance of merchant ships", Trans. RINA 115, 327-338: multiple
/// regression of CX, CY, CN on 2 A_L/Loa^2, 2 A_T/B^2, Loa/B, S/Loa, C/Loa, M and A_SS/A_L per
/// 10 deg of incidence (transcribed from the paper's Table 2 coefficients), here converted to the
/// report's normalisation (eq. 4.10: yaw with A_L Lpp about midship). Uses the loading condition's
/// windage fields; missing optional ones are estimated and the estimate is named in `source`.
CoefficientTable isherwood_wind(const Ship& ship, const LoadingCondition& loading);

/// Current coefficients after UFC 4-159-03 (US DoD, Design: Moorings, 2005, ch. 4-5): lateral
/// C2 = C_yc sin(alpha) with C_yc = C0 + (C1 - C0) (T/d)^K (eq. 11), C0 = 0.22 sqrt(chi),
/// chi = L_wL^2 A_m / (B V) (eq. 12-13), C1 = 3.2, K = 2: the shallow-water increase at small
/// under-keel clearance; longitudinal form drag 0.1 B T plus ITTC-57 skin friction on
/// S = 1.7 T L_wL + V/T (eq. 16-20, propeller drag omitted); yaw as the lateral force at an
/// eccentricity e/L_wL that varies linearly with angle (the form of eq. 25; moorspec's default
/// slope, not UFC Table 4-10: see docs/wind-current.md). Normalised to eq. 4.9.
struct CurrentEstimateOptions {
  double shallow_water_c1 = 3.2;        ///< UFC C1 at T/d = 1 [-]
  double shallow_water_exponent = 2.0;  ///< UFC K [-]
  double eccentricity_bow_on = 0.15;    ///< e/L_wL for flow from ahead (centre of pressure forward) [-]
  double reference_speed_m_s = 1.0;     ///< speed for the Reynolds number of the friction term [m/s]
  double kinematic_viscosity_m2_s = 1.19e-6;
};
CoefficientTable ufc_current(const Ship& ship, const LoadingCondition& loading, double water_depth_m,
                             const CurrentEstimateOptions& options = {});

}  // namespace moorspec::environment
