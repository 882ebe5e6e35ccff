// Time-series files: CSV with one header row of column names that carry their unit after the last
// underscore ("time_s", "surge_m", "yaw_deg", "line_3_kN", "fender_F2_kN"), one row per sample.
// Records from other tools are read through a mapping file (docs/timedomain.md):
//
//     {"time": {"column": "Time", "unit": "s"},
//      "quantities": {"surge": {"column": "X", "unit": "m"}, "line 3": {"column": "T3", "unit": "t"}}}
//
// Quantity names are those of `response` ("surge".."yaw", "manifold.x", "line 3", "fender F2").
// Units: length m, cm, mm; angle rad, deg; force N, kN, MN, t (tonne-force, 9.80665 kN); time s.
// Values are converted to SI on reading (rad for angles).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::timedomain {

enum class Dimension { length, angle, force, time, unknown };

/// The dimension a response quantity name must carry (length for motions 1-3 and points, angle for
/// roll/pitch/yaw, force for "line ..." and "fender ..."); unknown otherwise.
Dimension quantity_dimension(const std::string& quantity);

/// Factor to SI of `unit` if it has dimension `d`; InputError(file, where, ...) otherwise.
double unit_factor_to_si(const std::string& unit, Dimension d, const std::string& file, const std::string& where);

struct SeriesColumn {
  std::string quantity;     ///< response name, e.g. "line 3"
  std::string file_column;  ///< header in the file
  std::string unit;         ///< unit in the file
  Eigen::VectorXd values;   ///< SI
};

struct TimeSeriesTable {
  std::string file;
  Eigen::VectorXd time_s;
  double time_step_s = 0;
  std::vector<SeriesColumn> columns;
  const SeriesColumn* find(const std::string& quantity) const;
};

/// Reads a series. Without `map_path`, every column named QUANTITY_UNIT with a known quantity and
/// unit is taken (others are ignored and listed in `ignored`), the time column is "time_s".
/// InputError (naming file, row/column) for: a missing file or column, a non-numeric or non-finite
/// value, a unit that does not match the quantity, a non-uniform or non-increasing time step
/// (relative deviation > 1e-6), fewer than two rows, no quantity columns.
TimeSeriesTable read_time_series_csv(const std::string& path, const std::string& map_path = "",
                                     std::vector<std::string>* ignored = nullptr);

/// Writes a CSV: header `names` (with units), then per row the time and the values (full precision).
void write_time_series_csv(const std::string& path, const std::vector<std::string>& names, const Eigen::MatrixXd& rows);

/// Column header for a response quantity in `unit`: "line 3", "kN" -> "line_3_kN".
std::string column_name(const std::string& quantity, const std::string& unit);

}  // namespace moorspec::timedomain
