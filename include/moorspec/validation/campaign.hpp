// A measured campaign (issue 8): per reference period the environment the terminal recorded, the
// ship state, and per mooring line the statistics of the 10-minute averages, minima and maxima as
// the report reduces them (section 5.3.2, Appendix F); optionally the reference simulation's values
// (TERMSIM, Appendix G) on its own inputs (Table 6.3). Format: docs/validation.md.
//
// Units: SI inside (forces in N, angles in deg only where they are the file's inputs: directions
// stay in degrees as recorded, converted where a sea state is built). Files carry forces in tonnes
// force (`*_t`) or kN (`*_kN`); a value given as null or left out is missing, never zero.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::validation {

/// NaN marks a missing statistic (skipped and counted, never read as zero).
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
inline bool present(double v) { return std::isfinite(v); }

/// Statistics of one line over one period (report 5.3.2) [N]; maxima/minima are deviations from
/// the interval average (or from the overall mean for a tide period, `maxima_reference`).
struct LineStatistics {
  int id = 0;                           ///< line (mooring leg) number, 1-based as in the design
  double overall_mean_N = kMissing;     ///< mean force over the period (tide period only)
  double avg_mean_N = kMissing;         ///< mean of the 10-min averages
  double avg_std_N = kMissing;          ///< std of the 10-min averages (n - 1)
  double min_mean_N = kMissing;         ///< mean of (min - avg) per interval (negative)
  double min_std_N = kMissing;          ///< std of (min - avg)
  double max_mean_N = kMissing;         ///< mean of (max - avg) per interval: the "10-min mean maximum"
  double max_std_N = kMissing;          ///< std of (max - avg)
  double max_3h_N = kMissing;           ///< expected 3-h maximum (eq. 6.4 narrow band or 6.5 Gumbel)
};

/// One wave system as recorded (by the buoy, or as the reference simulation's input).
struct WaveRecord {
  std::string label;                        ///< "swell", "sea"
  double hs_m = 0;                          ///< significant wave height [m]
  double period_s = 0;                      ///< Tp or Tm01 [s], see `period_is_tm01`
  bool period_is_tm01 = false;              ///< true: mean period Tm01 = 2 pi m0/m1 (converted with the spectrum)
  double gamma = 3.3;                       ///< JONSWAP peak enhancement [-] (the assumed shape)
  double direction_deg = 180;               ///< mean direction waves travel to, relative to the ship [deg]
  std::optional<double> spreading_deg;      ///< buoy's directional spreading width (circular std) [deg]
};

/// Wind and current as recorded (directions where they go TO, relative to the ship, as the waves):
/// they enter every prediction (PredictionOptions::model_wind_and_current).
struct FlowRecord {
  double speed_m_s = 0;      ///< [m/s]
  double direction_deg = 0;  ///< [deg], as recorded
};

/// A reference-simulation run (TERMSIM, Appendix G) with its inputs (Table 6.3).
struct ReferenceRun {
  std::string run;                       ///< "4a-1"
  double water_level_m = 0;              ///< [m] relative to chart datum
  std::string hyd_file;                  ///< the simulation's hydrodynamic file (for the record)
  std::vector<WaveRecord> waves;         ///< its wave inputs (two-direction runs: two systems)
  std::optional<FlowRecord> wind, current;
  bool softer_tails = false;
  std::vector<LineStatistics> lines;     ///< empty when the tables are not in the reference material
};

struct Period {
  std::string id, category, date, time;  ///< category: "swell", "sea", "tide", "wind"
  int intervals = 0;                     ///< number of 10-min intervals n (standard errors use it)
  double loading_pct = 50;               ///< [%] 0 ballast .. 100 laden
  double water_level_m = 0;              ///< [m] relative to chart datum
  std::vector<WaveRecord> waves;
  std::optional<FlowRecord> wind, current;
  std::string maxima_reference = "interval_average";  ///< or "overall_mean" (5.3.2, tide case)
  std::string dominant_load;             ///< "wind": main load wind (compared, not diagnosed by default)
  std::string note;
  std::vector<LineStatistics> lines;     ///< empty: no measurements
  std::string lines_source;
  std::string reference_run;             ///< id of the reference run on the measured inputs (or empty)
  std::vector<ReferenceRun> runs;
  const ReferenceRun* find_run(const std::string& id) const;
  const LineStatistics* find_line(int id) const;
};

struct LineGroup {
  std::string name;
  std::vector<int> lines;  ///< 1-based line ids
};

struct Campaign {
  std::string file;         ///< where it was read from (messages)
  std::string name;
  std::string design_path;  ///< resolved relative to the campaign file
  std::string hydro_path;   ///< resolved; empty = the caller's default
  std::vector<LineGroup> groups;
  std::vector<Period> periods;
};

/// Reads and validates a campaign file. InputError naming the file, JSON path and expected unit or
/// range for anything malformed (unknown keys, mixed force units in one object, a line id twice,
/// a group naming a line no period has, non-finite numbers); missing values become kMissing.
Campaign read_campaign(const std::string& path);
Campaign campaign_from_json(const nlohmann::json& j, const std::string& source);

/// The campaign as JSON (forces in tonnes force, the format read_campaign reads).
nlohmann::json campaign_json(const Campaign& campaign);

// --- raw 10-minute records ------------------------------------------------------------------------

/// One 10-minute interval of one line as a terminal records it [N].
struct IntervalRecord {
  int interval = 0;   ///< interval index within the period
  int line = 0;       ///< line id
  double avg_N = 0, min_N = 0, max_N = 0;
};

/// Reduction of the raw intervals exactly as report 5.3.2: mean/std (n - 1) of the averages, of
/// (min - avg) and of (max - avg) (deviations from `reference_N` instead of the interval average
/// when given: the tide case), and the 3-hour estimate eq. 6.4 (narrow band, head/breast/stern) or
/// eq. 6.5 (Gumbel, `gumbel_3h` for springs) from the sample of maxima (statistics::summarise_maxima).
/// ModelError with fewer than 2 intervals.
LineStatistics reduce_intervals(int line, const std::vector<IntervalRecord>& records, bool gumbel_3h,
                                std::optional<double> reference_N = std::nullopt);

/// Reads a CSV `interval,line,avg_t,min_t,max_t` (or `_kN` columns; header required), one row per
/// interval and line. InputError naming the file and row for malformed rows or max < avg < min.
std::vector<IntervalRecord> read_interval_csv(const std::string& path);

}  // namespace moorspec::validation
