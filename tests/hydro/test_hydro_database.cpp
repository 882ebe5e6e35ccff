// HydroDatabase interpolation, heading handling, errors and plausibility checks, on small
// synthetic tables (exact expected values) and on the tanker (leave-one-out interpolation).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

// Synthetic excitation of modulus <= 12: interpolation at table points, on the heading arc, and the
// mirror signs are exact up to round-off of O(10) numbers (~1e-15; -s prints 0 to 10 decimals on
// 2026-12-18). No derivation of 1e-12. Bare Approx(x) uses Catch2's default (1.2e-5 relative).
constexpr double kSyntheticRoundOffAbs = 1e-12;
// Leave-one-out statistics skip force components below 1 % of the case's largest (their relative
// error is noise); a selection threshold, not an assertion bound. No derivation.
constexpr double kNegligibleForceFraction = 0.01;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Three frequencies, headings 0, 90, 180, 270 deg; X_i = (i+1) * omega * e^{i phase(beta)}.
HydroDatabase synthetic() {
  HydroDatabase db;
  db.source = "synthetic";
  db.water_depth_m = INFINITY;
  db.omega_rad_s = {0.5, 1.0, 2.0};
  for (double deg : {0.0, 90.0, 180.0, 270.0}) db.heading_rad.push_back(units::to_rad(deg));
  for (double w : db.omega_rad_s) {
    Mat6 a = Mat6::Identity() * 1e6 * (1.0 + w);
    Mat6 b = Mat6::Identity() * 1e5 * w;
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
  }
  db.excitation.mode_present.fill(true);
  for (double w : db.omega_rad_s)
    for (double beta : db.heading_rad) {
      Vec6c x;
      for (int i = 0; i < 6; ++i) x[i] = std::polar((i + 1) * w, beta + 0.3 * w);
      db.excitation.values.push_back(x);
    }
  db.hydrostatic_stiffness = Mat6::Identity() * 1e7;
  db.has_hydrostatics = true;
  db.mass_matrix = Mat6::Identity() * 5e6;
  return db;
}

template <typename F>
std::string model_error_of(F&& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.what();
  }
  FAIL("expected a ModelError");
  return "";
}

}  // namespace

TEST_CASE("A and B are linear in omega between table points and exact at them", "[hydro][interp]") {
  const HydroDatabase db = synthetic();
  REQUIRE_NOTHROW(db.validate());
  CHECK(db.added_mass_at(1.0)(2, 2) == Approx(2e6));
  CHECK(db.added_mass_at(1.5)(2, 2) == Approx(2.5e6));        // linear between 1 and 2 rad/s
  CHECK(db.radiation_damping_at(0.75)(0, 0) == Approx(7.5e4));
  const FrequencyBracket fb = db.bracket(1.25);
  CHECK(fb.lower == 1);
  CHECK(fb.upper == 2);
  CHECK(fb.weight_upper == Approx(0.25));
  CHECK(db.bracket(2.0).weight_upper == 0.0);
}

TEST_CASE("outside the frequency range: ModelError naming the frequency and the range", "[hydro][interp][bad-input]") {
  const HydroDatabase db = synthetic();
  const std::string m = model_error_of([&] { db.added_mass_at(3.0); });
  CHECK(contains(m, "synthetic"));
  CHECK(contains(m, "3 rad/s"));
  CHECK(contains(m, "0.5 .. 2 rad/s"));
  CHECK_THROWS_AS(db.excitation_at(0.1, 0.0), ModelError);
  CHECK_THROWS_AS(db.added_mass_at(std::nan("")), ModelError);
}

TEST_CASE("excitation: modulus/phase interpolation in omega, periodic linear in heading", "[hydro][interp]") {
  const HydroDatabase db = synthetic();
  // At a table point the value is exact, whatever the method.
  CHECK(std::abs(db.excitation_at(1.0, units::pi)[2] - std::polar(3.0, units::pi + 0.3)) < kSyntheticRoundOffAbs);
  // Between frequencies the modulus is linear and the phase too (shorter arc).
  const Complex mid = db.excitation_at(1.5, 0.0)[0];
  CHECK(std::abs(mid) == Approx(1.5));
  CHECK(std::arg(mid) == Approx(0.45));
  // Real/imag interpolation under-estimates the modulus when the phase turns.
  const Complex ri = db.excitation_at(1.5, 0.0, ExcitationInterpolation::real_imag)[0];
  CHECK(std::abs(ri) < std::abs(mid));
  CHECK(ri == (0.5 * (db.excitation.values[db.flat_index(1, 0)][0] + db.excitation.values[db.flat_index(2, 0)][0])));
  // Heading 315 deg sits on the wrap-around arc between 270 and 360 = 0 deg.
  REQUIRE(db.headings_cover_circle());
  const Complex wrap = db.excitation_at(1.0, units::to_rad(315.0))[0];
  const Complex expect = 0.5 * (db.excitation.values[db.flat_index(1, 3)][0] + db.excitation.values[db.flat_index(1, 0)][0]);
  CHECK(std::abs(wrap - expect) < kSyntheticRoundOffAbs);
  CHECK(std::abs(db.excitation_at(1.0, units::to_rad(-45.0))[0] - wrap) < kSyntheticRoundOffAbs);  // -45 == 315
  // All headings at once, into a caller-owned buffer.
  std::vector<Vec6c> out(db.heading_count());
  db.excitation_all_headings(1.5, out);
  CHECK(std::abs(out[0][0] - mid) < kSyntheticRoundOffAbs);
  std::vector<Vec6c> wrong(2);
  CHECK_THROWS_AS(db.excitation_all_headings(1.5, wrong), ModelError);
}

TEST_CASE("half-range headings: mirror for symmetric hulls, error otherwise", "[hydro][heading]") {
  HydroDatabase db = synthetic();
  // Keep 0, 90, 180 only.
  ModeTable half;
  half.mode_present = db.excitation.mode_present;
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t k = 0; k < 3; ++k) half.values.push_back(db.excitation.values[db.flat_index(f, k)]);
  db.heading_rad.resize(3);
  db.excitation = half;
  REQUIRE_NOTHROW(db.validate());
  CHECK_FALSE(db.headings_cover_circle());
  const std::string m = model_error_of([&] { db.excitation_at(1.0, units::to_rad(270.0)); });
  CHECK(contains(m, "270 deg"));
  CHECK(contains(m, "not declared port/starboard symmetric"));
  CHECK_THROWS_AS(complete_headings_by_symmetry(db), ModelError);

  db.port_starboard_symmetric = true;
  const Vec6c x270 = db.excitation_at(1.0, units::to_rad(270.0));
  const Vec6c x90 = db.excitation_at(1.0, units::to_rad(90.0));
  for (int i = 0; i < 6; ++i) CHECK(std::abs(x270[i] - kMirrorSigns[i] * x90[i]) < kSyntheticRoundOffAbs);
  const HydroDatabase full = complete_headings_by_symmetry(db);
  CHECK(full.heading_count() == 4);
  CHECK(full.headings_cover_circle());
  const Vec6c full270 = full.excitation_at(1.0, units::to_rad(270.0));
  for (int i = 0; i < 6; ++i) CHECK(std::abs(full270[i] - x270[i]) < kSyntheticRoundOffAbs);
}

TEST_CASE("validate() rejects broken tables", "[hydro][bad-input]") {
  HydroDatabase db = synthetic();
  db.omega_rad_s[1] = 0.4;  // not ascending
  CHECK(contains(model_error_of([&] { db.validate(); }), "ascending"));
  db = synthetic();
  db.added_mass[1](0, 0) = std::nan("");
  CHECK(contains(model_error_of([&] { db.validate(); }), "non-finite"));
  db = synthetic();
  db.excitation.values.pop_back();
  CHECK(contains(model_error_of([&] { db.validate(); }), "excitation"));
  db = synthetic();
  db.heading_rad[0] = -0.1;
  CHECK(contains(model_error_of([&] { db.validate(); }), "heading"));
}

TEST_CASE("checks flag asymmetric A, non-PSD B and Haskind disagreement", "[hydro][checks]") {
  HydroDatabase db = synthetic();
  auto has = [](const Diagnostics& w, const std::string& part) {
    for (const auto& s : messages(w))
      if (contains(s, part)) return true;
    return false;
  };
  const auto clean = check_database(db);
  CHECK_FALSE(has(clean, "not symmetric"));
  CHECK_FALSE(has(clean, "semi-definite"));
  db.added_mass[1](0, 2) = 0.5e6;  // A13 != A31 = 0
  db.radiation_damping[2](3, 3) = -5e4;
  db.excitation_haskind = db.excitation;
  db.excitation_haskind.values[5][4] *= 1.5;
  const auto w = check_database(db);
  CHECK(has(w, "added mass not symmetric"));
  CHECK(has(w, "positive semi-definite"));
  CHECK(has(w, "T = 3.14"));  // the period where B is broken (omega = 2 rad/s)
  CHECK(has(w, "Haskind"));
  CHECK(has(w, "mode 5"));
  // Structured: a stable code per check, the database as subject.
  CHECK(has_code(w, "radiation_asymmetric"));
  CHECK(has_code(w, "damping_not_psd"));
  CHECK(has_code(w, "haskind_diffraction_mismatch"));
  CHECK_FALSE(has_code(clean, "damping_not_psd"));
  for (const auto& d : w) CHECK(d.subject == "database");
}

TEST_CASE("tanker: leave-one-out interpolation error of X, modulus/phase vs real/imag", "[hydro][interp][tanker]") {
  // Drop every other frequency, interpolate the dropped ones from their neighbours, and compare
  // with the file values (periods >= 5 s, components above 1 % of the case maximum). This is
  // the measurement behind the default ExcitationInterpolation::modulus_phase.
  wamit::ReadOptions o;
  o.water_depth_m = INFINITY;
  const HydroDatabase full = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"), o);
  HydroDatabase even = full;
  even.omega_rad_s.clear();
  even.added_mass.clear();
  even.radiation_damping.clear();
  even.excitation.values.clear();
  for (std::size_t f = 0; f < full.frequency_count(); f += 2) {
    even.omega_rad_s.push_back(full.omega_rad_s[f]);
    even.added_mass.push_back(full.added_mass[f]);
    even.radiation_damping.push_back(full.radiation_damping[f]);
    for (std::size_t k = 0; k < full.heading_count(); ++k)
      even.excitation.values.push_back(full.excitation.values[full.flat_index(f, k)]);
  }
  even.reference_rao = {};
  even.mean_drift_pressure = even.mean_drift_pressure_body = {};
  REQUIRE_NOTHROW(even.validate());
  std::vector<double> err_mp, err_ri, mod_mp, mod_ri;
  for (std::size_t f = 1; f + 1 < full.frequency_count(); f += 2) {
    const double w = full.omega_rad_s[f];
    if (2 * units::pi / w < 5.0) continue;
    for (std::size_t k = 0; k < full.heading_count(); ++k) {
      const Vec6c& ref = full.excitation.values[full.flat_index(f, k)];
      const Vec6c mp = even.excitation_at(w, full.heading_rad[k], ExcitationInterpolation::modulus_phase);
      const Vec6c ri = even.excitation_at(w, full.heading_rad[k], ExcitationInterpolation::real_imag);
      double case_max = 0;
      for (int i = 0; i < 3; ++i) case_max = std::max(case_max, std::abs(ref[i]));  // forces only
      for (int i = 0; i < 3; ++i) {
        if (std::abs(ref[i]) < kNegligibleForceFraction * case_max) continue;
        err_mp.push_back(std::abs(mp[i] - ref[i]) / std::abs(ref[i]));
        err_ri.push_back(std::abs(ri[i] - ref[i]) / std::abs(ref[i]));
        mod_mp.push_back(std::abs(std::abs(mp[i]) - std::abs(ref[i])) / std::abs(ref[i]));
        mod_ri.push_back(std::abs(std::abs(ri[i]) - std::abs(ref[i])) / std::abs(ref[i]));
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  REQUIRE(err_mp.size() > 200);
  const double med_mp = median(err_mp), med_ri = median(err_ri);
  std::cout << "tanker leave-one-out |dX|/|X| over " << err_mp.size() << " force components: modulus/phase median "
            << 100 * med_mp << " % mean " << 100 * mean(err_mp) << " %; real/imag median " << 100 * med_ri
            << " % mean " << 100 * mean(err_ri) << " %\n"
            << "  modulus only: modulus/phase median " << 100 * median(mod_mp) << " % mean " << 100 * mean(mod_mp)
            << " %; real/imag median " << 100 * median(mod_ri) << " % mean " << 100 * mean(mod_ri) << " %\n";
  // The default (modulus/phase) must be the better of the two on this real data set for the
  // median complex error and for the modulus (what a spectral response integrates). Its mean
  // complex error is larger: where the phase turns by more than 180 deg between retained
  // points the shorter arc is the wrong one (documented in docs/hydro-format.md).
  CHECK(med_mp <= med_ri);
  CHECK(mean(mod_mp) <= mean(mod_ri));
}
