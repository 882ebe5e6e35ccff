// Case files of a batch (issue 12): one sea state and berth condition per row, from CSV (a
// hindcast: one row per hour) or JSON (a scatter table: one cell per row with its probability).
//
// A bad row never stops the batch: it is kept with its row number and the reason, and reported as
// a failed case. Only a file that cannot be read at all (missing, no header, no required column,
// unknown column, not JSON) is an InputError. Format: docs/batch.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace moorspec::batch {

/// One case: a single-system sea state (JONSWAP, gamma 1 = Pierson-Moskowitz) and the berth
/// condition. Directions are where the waves travel TO, relative to the ship (head-on 180 deg).
struct SeaCase {
  int row = 0;                   ///< CSV: line number in the file (header = 1); JSON: index + 1
  std::string id;                ///< user's label (default: the row number)
  double hs_m = 0.0;             ///< significant wave height [m], (0, 100]
  double tp_s = 0.0;             ///< peak period [s], [0.5, 100]
  double gamma = 3.3;            ///< JONSWAP peak enhancement [-], [1, 20]
  double direction_deg = 180.0;  ///< mean direction waves travel to [deg], [-360, 360]
  std::string spreading = "none";///< as --spreading: none | two-direction:D | cos2s:S[:N] | ...
  /// Relative to chart datum [m]; empty (no such column or JSON key): the design's pretension
  /// reference, as every other command (BatchRunner::condition_of).
  std::optional<double> water_level_m;
  /// 0 ballast .. 100 laden [%]; empty: the design's pretension reference.
  std::optional<double> loading_pct;
  double weight = 1.0;           ///< occurrence: hours (hindcast) or probability (scatter) [-], >= 0
  int month = 0;                 ///< 1..12 when the input has a time or month, else 0
  std::string error;             ///< non-empty: the row is bad (kept as a failed case)
};

/// Reads a .csv or .json case file (by extension). InputError for an unreadable file.
std::vector<SeaCase> read_cases_file(const std::string& path);

/// CSV text (first line the header). `source` names the file in messages.
std::vector<SeaCase> read_cases_csv(const std::string& text, const std::string& source);
/// JSON text: {"kind": "cases"|"scatter", "cases": [{...}, ...]} or a bare array.
std::vector<SeaCase> read_cases_json(const std::string& text, const std::string& source);

/// A shard k of N (1-based): the cases whose 0-based position p satisfies p % N == k - 1.
struct Shard {
  int index = 1;
  int count = 1;
  bool contains(std::size_t position) const {
    return static_cast<int>(position % static_cast<std::size_t>(count)) == index - 1;
  }
};

/// Parses "k/N" (1 <= k <= N <= 100000). InputError naming `option` otherwise.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

}  // namespace moorspec::batch
