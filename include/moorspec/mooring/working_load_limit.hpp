// Working load limits of mooring-line materials as data (value, source, clause), so that the
// statics warning, the optimiser's constraints and the reports use one definition.
//
// OCIMF Mooring Equipment Guidelines, 4th edition (MEG4, 2018): the working load limit (WLL) of a
// mooring line is 55 % of the ship design MBL for steel wire rope and 50 % for synthetic (fibre)
// ropes, tails included. A material that the design does not state is held to the stricter 50 %
// and says so in its `note`.
#pragma once

#include <string>

namespace moorspec {

enum class LineMaterial { steel_wire, synthetic, unspecified };

/// "steel_wire", "synthetic", "unspecified" (the design-file spelling).
const char* to_string(LineMaterial material);

/// Parses the design-file spelling; returns false for an unknown word.
bool parse_line_material(const std::string& word, LineMaterial* material);

struct WorkingLoadLimit {
  double fraction_of_mbl = 0.5;  ///< WLL / MBL [-]
  std::string material;          ///< as to_string(LineMaterial)
  std::string source;            ///< publication the value comes from
  std::string clause;            ///< where in it
  std::string note;              ///< e.g. why a default was taken
};

/// The WLL rule for a material (MEG4 values).
WorkingLoadLimit working_load_limit(LineMaterial material);

}  // namespace moorspec
