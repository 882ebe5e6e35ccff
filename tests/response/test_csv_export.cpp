// CSV of RAOs and response spectra: the header names every column with its unit, the rows hold
// the same numbers as the JSON, and the spectra integrate back to the response's own variances.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "moorspec/response/csv_export.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

// Tolerances, each with where it comes from (measured: build/test_csv_export -s, 2026-12-25).
/// The CSV prints 9 significant digits: a value read back is within 5e-9 of the number it
/// printed; a product of two such values within 1e-8 (measured 2.0e-9 for T omega = 2 pi, 4.7e-9
/// against the JSON's amplitudes).
constexpr double kNineDigitsRel = 1e-8;
/// Absolute floors for amplitudes that vanish (roll in head seas), at which the 9 digits say
/// nothing relative: deg/m and kN/m. Origin not recorded; in this case no amplitude is below 1e-6,
/// so the floors do not bind (measured 2026-12-25).
constexpr double kRollAmplitudeFloor_deg_per_m = 1e-12;
constexpr double kLineAmplitudeFloor_kN_per_m = 1e-9;
/// The trapezoidal m0 of a printed column against the library's trapezoidal moment on the same grid:
/// 9 printed digits per ordinate (measured 2.0e-10); 1e-6 not derived.
constexpr double kPrintedSpectrumMomentRel = 1e-6;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cells.push_back(c);
  return cells;
}

// Header and data rows (comment lines skipped).
std::pair<std::vector<std::string>, std::vector<std::vector<std::string>>> read_csv(const std::string& text) {
  std::stringstream s(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(s, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) header = split(line);
    else rows.push_back(split(line));
  }
  return {header, rows};
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  FAIL("no column " << name);
  return 0;
}

// strtod: also reads subnormal values (spectra far from their peak), which std::stod rejects.
double value(const std::string& cell) {
  REQUIRE(!cell.empty());
  return std::strtod(cell.c_str(), nullptr);
}

BerthCase withnell_case() {
  CaseRequest q;
  q.design_path = test::source_path("designs/withnell-bay/design.json");
  q.require_database = true;
  return prepare_case(q);
}

}  // namespace

TEST_CASE("RAO CSV: units in the header, one row per heading and frequency, the JSON's numbers") {
  const BerthCase c = withnell_case();
  const MooredRaos r = run_rao_case(c, {180.0, 200.0});
  const auto [header, rows] = read_csv(rao_csv(c, r));
  REQUIRE(header.size() == 3 + 2 * r.quantities.size());
  CHECK(header[0] == "direction_deg");
  CHECK(header[1] == "omega_rad_s");
  CHECK(header[2] == "period_s");
  CHECK(column(header, "surge_amplitude_m_per_m") == 3);
  CHECK(column(header, "roll_amplitude_deg_per_m") > 3);
  CHECK(column(header, "line_1_amplitude_kN_per_m") > 3);
  CHECK(column(header, "manifold_x_phase_deg") > 3);
  REQUIRE(rows.size() == 2 * static_cast<std::size_t>(r.omega_rad_s.size()));
  const nlohmann::json j = to_json(c, r);
  const std::size_t roll = column(header, "roll_amplitude_deg_per_m"), line1 = column(header, "line_1_amplitude_kN_per_m");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t h = k / static_cast<std::size_t>(r.omega_rad_s.size()), f = k % static_cast<std::size_t>(r.omega_rad_s.size());
    REQUIRE(rows[k].size() == header.size());
    CHECK(value(rows[k][0]) == Approx(h == 0 ? 180.0 : 200.0));
    CHECK(value(rows[k][2]) * value(rows[k][1]) == Approx(2 * units::pi).epsilon(kNineDigitsRel));
    CHECK(value(rows[k][roll]) == Approx(j["headings"][h]["roll"]["amplitude"][f].get<double>()).epsilon(kNineDigitsRel).margin(kRollAmplitudeFloor_deg_per_m));
    CHECK(value(rows[k][line1]) == Approx(j["headings"][h]["line 1"]["amplitude"][f].get<double>()).epsilon(kNineDigitsRel).margin(kLineAmplitudeFloor_kN_per_m));
  }
}

TEST_CASE("spectra CSV: both bands, SI units, and the trapezoidal m0 of each column is the response's variance") {
  const BerthCase c = withnell_case();
  const auto sea = waves::sea_state_from_parameters(0.8, 14.0, 3.3, 195.0, "none");
  const ResponseResult r = run_response_case(c, sea);
  REQUIRE(r.mu_rad_s.size() > 1);
  const auto [header, rows] = read_csv(spectra_csv(c, r));
  CHECK(header[0] == "band");
  CHECK(header[1] == "omega_rad_s");
  REQUIRE(header.size() == 2 + r.quantities.size());
  CHECK(column(header, "surge_m2_s_per_rad") == 2);
  CHECK(column(header, "yaw_rad2_s_per_rad") == 7);
  CHECK(column(header, "line_1_N2_s_per_rad") > 7);
  REQUIRE(rows.size() == static_cast<std::size_t>(r.omega_rad_s.size() + r.mu_rad_s.size()));
  for (const char* band : {"wave_frequency", "low_frequency"})
    for (const std::string q : {"sway", "line 4"}) {
      std::size_t qi = 0;
      while (r.quantities[qi].quantity.name != q) ++qi;
      const std::size_t col = 2 + qi;
      double m0 = 0, w_prev = 0, s_prev = 0;
      bool first = true;
      for (const auto& row : rows) {
        if (row[0] != band) continue;
        const double w = value(row[1]), s = value(row[col]);
        if (!first) m0 += 0.5 * (w - w_prev) * (s + s_prev);
        first = false;
        w_prev = w;
        s_prev = s;
      }
      const double sigma = std::string(band) == "wave_frequency" ? r.quantities[qi].wave_frequency.std : r.quantities[qi].low_frequency.std;
      INFO(band << " " << q);
      REQUIRE(sigma > 0);
      // 9 significant digits in the file; the library's moments are trapezoidal on the same grid.
      CHECK(std::sqrt(m0) == Approx(sigma).epsilon(kPrintedSpectrumMomentRel));
    }
}

TEST_CASE("spectra CSV of a swell and a wind sea: each system's columns, and they sum to the total") {
  // Independent wave systems: S_q = sum_s S_q,s at every frequency (SystemContribution), so the
  // per-system columns add up to the total column to the file's 9 significant digits
  // (kNineDigitsRel: three printed cells; measured 6.5e-9 on 2026-12-25).
  CaseRequest q;
  q.design_path = test::source_path("designs/product-tanker/design.json");
  q.hydro = test::source_path("designs/product-tanker/hydro");
  q.require_database = true;
  const BerthCase c = prepare_case(q);
  const auto sea = waves::read_sea_state_file(test::source_path("designs/product-tanker/sea-swell-windsea.json"));
  const ResponseResult r = run_response_case(c, sea);
  REQUIRE(r.systems.size() == 2);
  const auto [header, rows] = read_csv(spectra_csv(c, r));
  REQUIRE(header.size() == 2 + 3 * r.quantities.size());
  const std::size_t total = column(header, "sway_m2_s_per_rad");
  std::vector<std::size_t> parts;
  for (const auto& s : r.systems) {
    std::string stem = s.label;
    for (char& ch : stem)
      if (ch == ' ' || ch == '.') ch = '_';
    parts.push_back(column(header, "sway_" + stem + "_m2_s_per_rad"));
  }
  int compared = 0;
  double worst = 0;
  for (const auto& row : rows) {
    if (row[0] != "wave_frequency") {
      for (std::size_t p : parts) CHECK((p >= row.size() || row[p].empty()));  // empty in the LF band
      continue;
    }
    const double t = value(row[total]);
    if (!(t > 0)) continue;
    const double sum = value(row[parts[0]]) + value(row[parts[1]]);
    worst = std::max(worst, std::abs(sum - t) / t);
    ++compared;
  }
  INFO("worst relative |swell + wind sea - total| " << worst);
  CHECK(compared > 50);
  CHECK(worst < kNineDigitsRel);
}
