// WAMIT readers and writers on the public file sets of ../shared/data/wamit (notes/wamit-format.md
// §7 golden checks), write -> read round trips, and bad-input errors that name file and line.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;
namespace fs = std::filesystem;

namespace {

constexpr double rho = 1025.0, g = 9.80665;

// Golden values of notes/wamit-format.md §7, printed there to a few significant digits: each bound
// holds the value to its printed digits (half a unit of the last digit, relative, in brackets) with
// some room. Measured: build/test_wamit_io -s on 2026-12-25.
// 7 digits: C55 = 4.347174e7 (1.2e-7); measured 0 (the .hst prints these digits).
constexpr double kNotesSevenDigitsRel = 1e-6;
// 5-6 digits: C33 = 10221.5 (4.9e-6), C46 = 374.607 (1.3e-6), A33(0) = 0.090256 (5.5e-6);
// measured 0, 0 and 3.4e-6.
constexpr double kNotesSixDigitsRel = 1e-5;
// 5 digits: A11(0) = 3981.6 (1.3e-5), A11(inf) = 1589.2 (3.1e-5), IEA C33 = 443.05 (1.1e-5);
// measured at most 9.4e-6.
constexpr double kNotesFiveDigitsRel = 1e-4;
// 3-4 digits: A33 = 3.811e5, 1.894e5, 2.693e7, 2.482e7 kg, 2.428 (<= 2.6e-4), IEA C46 = -9.08
// (5.5e-4); measured at most 7.2e-5, and 3.3e-4 for C46.
constexpr double kNotesFourDigitsRel = 1e-3;
// 3 digits: GM_T = 9.98 m (5.0e-4), C44 = -0.0645 (7.8e-4); measured 2.6e-4 and 1.2e-4.
constexpr double kNotesThreeDigitsRel = 2e-3;
// The cylinder's first and last frequencies 0.04 and 21 rad/s from periods printed to 7 digits
// (measured 4.7e-6).
constexpr double kFrequencyGridRel = 1e-5;
// Golden check b: |X3| / C33 at the longest period, notes §7: tanker -0.7 %, WEC-Sim -0.01 %; the
// IEA-15 semi at 125.66 s is -2.6 % off (not yet the long-wave limit). Measured 0.71 %, 0.014 %,
// 2.6 %.
constexpr double kLongWaveHeaveRel = 0.01;
constexpr double kLongWaveHeaveIeaRel = 0.03;
// IEA-15 semi, X(beta) vs the mirror of X(-beta) from the file's two sides: the producer's mesh and
// printed digits (measured 0: the file's two sides are exact mirrors). No derivation of 1e-3.
constexpr double kFileMirrorRel = 1e-3;
// Without the sign flip sway disagrees grossly at 90 deg (measured 2 |X2|); 0.5 has no derivation.
constexpr double kNoSignFlipMinRel = 0.5;
// Headings completed by symmetry are exact copies with signs: the RAO solve repeated on them
// differs by round-off (measured 0).
constexpr double kMirrorRaoRoundOffRel = 1e-9;
// Heading lookup of the mirror: headings are whole degrees, far apart compared with this.
constexpr double kHeadingMatch_rad = 1e-9;
// HAMS .4 converted by -i rho g against our RAOs: the tanker's suggested "median < 0.5 %"
// (notes §7, as test_hydro_rao); notes §5 item 4 computed 0.04 % for the relation itself (measured
// 0.039 %). Taken as a WAMIT .4 the file is off by rho g and 90 deg (measured median 1.0e4).
constexpr double kHamsConvertedMedianRel = 0.005;
constexpr double kHamsUnconvertedMedianMin = 0.9;

std::string tanker_stem() { return test::shared_data("wamit/mss-tanker/tanker"); }
std::string iea_stem() { return test::shared_data("wamit/iea15-umainesemi/IEA-15-240-RWT-UMaineSemi"); }
std::string cyl_stem() { return test::shared_data("wamit/wecsim-cylinder-h3/cyl"); }
std::string hams_stem() { return test::shared_data("wamit/hams-cylinder-h10/Buoy"); }

HydroDatabase read_tanker() {
  wamit::ReadOptions o;
  o.water_depth_m = INFINITY;
  return wamit::read_database(tanker_stem(), o);
}
HydroDatabase read_iea() {
  wamit::ReadOptions o;
  o.water_depth_m = 200.0;  // README: HBOT = 200 m (its .pot has another stem)
  return wamit::read_database(iea_stem(), o);
}
wamit::ReadOptions hams_options() {
  wamit::ReadOptions o;
  o.producer = wamit::Producer::hams;
  o.g_m_s2 = 9.81;  // HAMS case: implied by Hydrostatic.in (README)
  o.water_depth_m = 10.0;
  return o;
}

// A fresh scratch directory per test case.
std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("moorspec_wamit_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Message of the InputError thrown by f (fails the test when nothing is thrown).
template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Relative agreement of every real number to print precision (7 significant digits).
constexpr double kPrintPrecision = 6e-7;
bool close(double a, double b) { return std::abs(a - b) <= kPrintPrecision * std::max(std::abs(a), std::abs(b)) + 1e-300; }
bool close(const Mat6& a, const Mat6& b) {
  for (int i = 0; i < 36; ++i)
    if (!close(a.data()[i], b.data()[i])) return false;
  return true;
}
bool close(const ModeTable& a, const ModeTable& b) {
  if (a.values.size() != b.values.size() || a.mode_present != b.mode_present) return false;
  for (std::size_t n = 0; n < a.values.size(); ++n)
    for (int i = 0; i < 6; ++i)
      if (!close(a.values[n][i].real(), b.values[n][i].real()) || !close(a.values[n][i].imag(), b.values[n][i].imag()))
        return false;
  return true;
}

}  // namespace

TEST_CASE("tanker: grid, limit rows, hydrostatics and .frc as documented", "[wamit][tanker]") {
  const HydroDatabase db = read_tanker();
  CHECK(db.frequency_count() == 58);
  CHECK(db.heading_count() == 19);
  CHECK(2 * units::pi / db.omega_rad_s.back() == Approx(1.05));
  CHECK(2 * units::pi / db.omega_rad_s.front() == Approx(163.88));
  REQUIRE(db.added_mass_zero_frequency);
  REQUIRE(db.added_mass_infinite_frequency);
  // notes §7.4: PER = -1 is omega = 0, PER = 0 is omega = inf.
  CHECK((*db.added_mass_zero_frequency)(0, 0) == Approx(3981.6 * rho).epsilon(kNotesFiveDigitsRel));
  CHECK((*db.added_mass_infinite_frequency)(0, 0) == Approx(1589.2 * rho).epsilon(kNotesFiveDigitsRel));
  CHECK((*db.added_mass_zero_frequency)(2, 2) == Approx(3.811e5 * rho).epsilon(kNotesFourDigitsRel));
  CHECK((*db.added_mass_infinite_frequency)(2, 2) == Approx(1.894e5 * rho).epsilon(kNotesFourDigitsRel));
  CHECK(db.zero_frequency_is_true_limit);
  // Sparse .1: pairs not listed are zero (e.g. surge-sway).
  CHECK(db.added_mass[10](0, 1) == 0.0);
  // .hst kept as read: C46 != C64 = 0.
  CHECK(db.hydrostatic_stiffness(2, 2) == Approx(10221.5 * rho * g).epsilon(kNotesSixDigitsRel));
  CHECK(db.hydrostatic_stiffness(3, 5) == Approx(374.607 * rho * g).epsilon(kNotesSixDigitsRel));
  CHECK(db.hydrostatic_stiffness(5, 3) == 0.0);
  CHECK(db.hydrostatic_stiffness(4, 4) == Approx(4.347174e7 * rho * g).epsilon(kNotesSevenDigitsRel));
  // GM_T = C44 / (rho g V) = 9.98 m with V = 92 310 m^3 (notes §7).
  CHECK(db.hydrostatic_stiffness(3, 3) / (rho * g * 92309.5) == Approx(9.98).epsilon(kNotesThreeDigitsRel));
  REQUIRE(db.mass_matrix);
  CHECK((*db.mass_matrix)(0, 0) == Approx(94620210.0));
  CHECK((*db.mass_matrix)(0, 4) == Approx(94620210.0 * 2.5));  // m zG
  REQUIRE(db.external_damping);
  CHECK((*db.external_damping)(0, 0) == Approx(4.1e5));
  CHECK((*db.external_damping)(3, 3) == Approx(1.56e9));
  REQUIRE(db.centre_of_gravity_m);
  CHECK(db.centre_of_gravity_m->x() == Approx(3.93));
  CHECK(db.port_starboard_symmetric);
  // .9 with global (1..6) and body-axes (-4..-6) rows.
  CHECK(db.mean_drift_pressure.mode_present == std::array<bool, 6>{true, true, true, true, true, true});
  CHECK(db.mean_drift_pressure_body.mode_present == std::array<bool, 6>{false, false, false, true, true, true});
  // Mean surge drift pushes the ship along the wave direction where waves are reflected
  // (periods 5..11 s, wavelength < 0.8 Lpp). Below 5 s the pressure-integrated drift is
  // unreliable (like the RAOs); beyond ~12 s the file's surge drift at beta = 0 turns slightly
  // negative, so the sign test stops at 11 s.
  const std::size_t k_head = db.heading_count() - 1;
  int checked = 0;
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    const double period = 2 * units::pi / db.omega_rad_s[f];
    if (period < 5.0 || period > 11.0) continue;
    ++checked;
    CHECK(db.mean_drift_pressure.values[db.flat_index(f, 0)][0].real() > 0);       // beta = 0
    CHECK(db.mean_drift_pressure.values[db.flat_index(f, k_head)][0].real() < 0);  // beta = 180
  }
  CHECK(checked > 5);
}

TEST_CASE("long-wave heave excitation tends to the hydrostatic C33 (golden check b)", "[wamit][golden]") {
  struct Case {
    const char* name;
    HydroDatabase db;
    double tolerance;
  };
  wamit::ReadOptions cyl;
  std::vector<Case> cases = {{"tanker", read_tanker(), kLongWaveHeaveRel},
                             {"wecsim", wamit::read_database(cyl_stem(), cyl), kLongWaveHeaveRel},
                             {"iea15", read_iea(), kLongWaveHeaveIeaRel}};
  for (const auto& c : cases) {
    const double w = c.db.omega_rad_s.front();
    const double x3 = std::abs(c.db.excitation_at(w, 0.0)[2]);  // [N/m]
    const double c33 = c.db.hydrostatic_stiffness(2, 2);         // [N/m]
    INFO(c.name << ": |X3| / C33 at T = " << 2 * units::pi / w << " s is " << x3 / c33);
    CHECK(std::abs(x3 / c33 - 1.0) < c.tolerance);
  }
}

TEST_CASE("limit rows present and A33(0) > A33(inf) in all four cases (golden check c)", "[wamit][golden]") {
  wamit::ReadOptions hams = hams_options();
  hams.read_reference_rao = false;
  const std::vector<HydroDatabase> dbs = {read_tanker(), read_iea(), wamit::read_database(cyl_stem()),
                                          wamit::read_database(hams_stem(), hams)};
  for (const auto& db : dbs) {
    INFO(db.source);
    REQUIRE(db.added_mass_zero_frequency);
    REQUIRE(db.added_mass_infinite_frequency);
    CHECK((*db.added_mass_zero_frequency)(2, 2) > (*db.added_mass_infinite_frequency)(2, 2));
  }
  CHECK((*dbs[1].added_mass_zero_frequency)(2, 2) == Approx(2.693e7).epsilon(kNotesFourDigitsRel));  // IEA, kg
  CHECK((*dbs[1].added_mass_infinite_frequency)(2, 2) == Approx(2.482e7).epsilon(kNotesFourDigitsRel));
  CHECK((*dbs[2].added_mass_zero_frequency)(2, 2) == Approx(0.090256 * rho).epsilon(kNotesSixDigitsRel));  // WEC-Sim
  CHECK((*dbs[3].added_mass_zero_frequency)(2, 2) == Approx(2.428 * rho).epsilon(kNotesFourDigitsRel));     // HAMS
  // Finite depth: the omega = 0 row is not the true heave limit, and the checks say so.
  CHECK_FALSE(dbs[1].zero_frequency_is_true_limit);
  bool warned = false;
  for (const auto& w : messages(check_database(dbs[1]))) warned = warned || contains(w, "not the omega -> 0 limit");
  CHECK(warned);
}

TEST_CASE("NUMHDR = 1 header lines parse; finite depth from the .pot; negative C44 kept (check d)", "[wamit]") {
  const HydroDatabase db = wamit::read_database(cyl_stem());
  CHECK(db.frequency_count() == 525);
  CHECK(db.heading_count() == 1);
  CHECK(db.water_depth_m == Approx(3.0));
  CHECK(db.omega_rad_s.front() == Approx(0.04).epsilon(kFrequencyGridRel));
  CHECK(db.omega_rad_s.back() == Approx(21.0).epsilon(kFrequencyGridRel));
  CHECK(db.hydrostatic_stiffness(3, 3) < 0);  // C44bar = -0.0645: VCG = 0, do not "fix"
  CHECK(db.hydrostatic_stiffness(3, 3) == Approx(-0.0645 * rho * g).epsilon(kNotesThreeDigitsRel));
  CHECK_FALSE(db.mass_matrix);  // IALTFRC = 1 with zero radii and no mass known
  // Axisymmetric: detected as port/starboard symmetric although yaw is numerical noise
  // (A66 ~ 3e-11 rho), thanks to the class floor of the relative measures.
  CHECK(db.port_starboard_symmetric);
}

TEST_CASE("IEA-15 semi: 37 headings -180..180 merge to 36 covering the circle", "[wamit][iea]") {
  const HydroDatabase db = read_iea();
  CHECK(db.frequency_count() == 100);
  CHECK(db.heading_count() == 36);
  CHECK(db.headings_cover_circle());
  bool merged_note = false;
  for (const auto& n : db.notes) merged_note = merged_note || contains(n, "merged");
  CHECK(merged_note);
  CHECK(db.hydrostatic_stiffness(2, 2) == Approx(443.05 * rho * g).epsilon(kNotesFiveDigitsRel));
  CHECK(db.hydrostatic_stiffness(3, 5) == Approx(-9.08 * rho * g).epsilon(kNotesFourDigitsRel));
  // Heading 350 deg (stored as -10 in the file) and 10 deg are mirror images (sign table
  // {+,-,+,-,+,-}) for this port/starboard symmetric semi: a check of the sign table on genuine
  // data from both sides (golden check g).
  REQUIRE(db.port_starboard_symmetric);
  double worst = 0;
  std::array<double, 6> max_mod{};
  for (const Vec6c& v : db.excitation.values)
    for (int i = 0; i < 6; ++i) max_mod[i] = std::max(max_mod[i], std::abs(v[i]));
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (double beta_deg : {10.0, 40.0, 90.0, 130.0, 170.0}) {
      const Vec6c a = db.excitation_at(db.omega_rad_s[f], units::to_rad(beta_deg));
      const Vec6c b = db.excitation_at(db.omega_rad_s[f], units::to_rad(-beta_deg));
      for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(a[i] - kMirrorSigns[i] * b[i]) / max_mod[i]);
    }
  INFO("largest |X(beta) - S X(-beta)| / max|X| = " << worst);
  CHECK(worst < kFileMirrorRel);
  // Without the sign flip the antisymmetric modes disagree grossly at beta = 90 deg.
  const double w = db.omega_rad_s[50];
  const Vec6c a = db.excitation_at(w, units::to_rad(90.0)), b = db.excitation_at(w, units::to_rad(-90.0));
  CHECK(std::abs(a[1] - b[1]) > kNoSignFlipMinRel * std::abs(a[1]));
}

TEST_CASE("tanker heading completion: mirrored headings differ only in the signs of modes 2, 4, 6",
          "[wamit][tanker][golden]") {
  const HydroDatabase half = read_tanker();
  const HydroDatabase full = complete_headings_by_symmetry(half);
  CHECK(full.heading_count() == 36);
  CHECK(full.headings_cover_circle());
  const ModeTable xi = free_floating_raos(full);
  for (std::size_t k = 0; k < full.heading_count(); ++k) {
    const double beta = full.heading_rad[k];
    const double mirror = std::fmod(2 * units::pi - beta, 2 * units::pi);
    std::size_t km = full.heading_count();
    for (std::size_t q = 0; q < full.heading_count(); ++q) {
      const double d = std::abs(full.heading_rad[q] - mirror);
      if (d < kHeadingMatch_rad || d > 2 * units::pi - kHeadingMatch_rad) km = q;
    }
    REQUIRE(km < full.heading_count());
    if (km == k) continue;  // 0 and 180 deg are their own mirror images
    for (std::size_t f = 0; f < full.frequency_count(); f += 7)
      for (int i = 0; i < 6; ++i) {
        const Complex a = xi.values[full.flat_index(f, k)][i], b = xi.values[full.flat_index(f, km)][i];
        CHECK(std::abs(a - kMirrorSigns[i] * b) <= kMirrorRaoRoundOffRel * std::max(std::abs(a), 1e-30));
      }
  }
  // A heading beyond 180 deg needs the symmetry: without it, a clear ModelError.
  HydroDatabase asym = half;
  asym.port_starboard_symmetric = false;
  try {
    asym.excitation_at(0.5, units::to_rad(200.0));
    FAIL("no error");
  } catch (const ModelError& e) {
    CHECK(contains(e.what(), "200"));
    CHECK(contains(e.what(), "not declared port/starboard symmetric"));
  }
  CHECK_NOTHROW(half.excitation_at(0.5, units::to_rad(200.0)));
}

TEST_CASE("HAMS .4 is rejected, or converted by -i rho g and then matches our RAOs (check f)", "[wamit][hams]") {
  const std::string msg = input_error_of([] { wamit::read_database(hams_stem(), hams_options()); });
  CHECK(contains(msg, "Buoy.4"));
  CHECK(contains(msg, "HAMS"));

  wamit::ReadOptions o = hams_options();
  o.hams_rao = wamit::HamsRao::convert;
  HydroDatabase db = wamit::read_database(hams_stem(), o);
  CHECK(db.frequency_count() == 30);
  CHECK(db.heading_count() == 36);
  // Mass matrix from HAMS Hydrostatic.in (dimensional; "Body Mass Matrix:" block).
  std::ifstream in(test::shared_data("wamit/hams-cylinder-h10/Hydrostatic.in"));
  std::string line;
  while (std::getline(in, line) && !contains(line, "Body Mass Matrix")) {
  }
  Mat6 m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) in >> m(r, c);
  REQUIRE(in.good());
  CHECK(m(0, 0) == Approx(1604.0));
  db.mass_matrix = m;
  const RaoComparison converted = compare_raos(db, free_floating_raos(db), db.reference_rao, 0.0, 0.01);
  std::cout << "HAMS converted .4 vs our RAOs: n=" << converted.component_count
            << " median=" << 100 * converted.median_relative_error << "% p99=" << 100 * converted.p99_relative_error
            << "%\n";
  CHECK(converted.component_count > 1000);
  CHECK(converted.median_relative_error < kHamsConvertedMedianRel);

  // Taken as a WAMIT .4 the same file is off by rho g and 90 deg.
  wamit::ReadOptions raw = o;
  raw.producer = wamit::Producer::wamit;
  HydroDatabase db_raw = wamit::read_database(hams_stem(), raw);
  db_raw.mass_matrix = m;
  const RaoComparison unconverted = compare_raos(db_raw, free_floating_raos(db_raw), db_raw.reference_rao, 0.0, 0.01);
  CHECK(unconverted.median_relative_error > kHamsUnconvertedMedianMin);
}

TEST_CASE("write -> read round trip is exact to print precision and idempotent", "[wamit][roundtrip]") {
  HydroDatabase db = read_tanker();
  // Exercise the .2 and .8 writers/readers too (synthetic contents on the tanker grid).
  db.excitation_haskind = db.excitation;
  for (Vec6c& v : db.excitation_haskind.values) v *= Complex(1.01, 0.02);
  db.mean_drift_momentum = db.mean_drift_pressure;
  db.mean_drift_momentum.mode_present = {true, true, false, false, false, true};
  for (Vec6c& v : db.mean_drift_momentum.values) v[2] = v[3] = v[4] = 0.0;
  for (double ulen : {1.0, 2.5}) {
    const std::string dir = scratch("rt" + std::to_string(static_cast<int>(ulen * 10)));
    HydroDatabase src = db;
    src.ulen_m = ulen;
    wamit::WriteOptions wo;
    wo.header_line = ulen != 1.0;  // also exercise NUMHDR = 1 output
    wo.sidecar = wamit::Sidecar{};
    wo.sidecar->water_depth_m = INFINITY;
    wo.sidecar->draft_m = 10.0;
    wo.sidecar->hull = "MSS tanker";
    wo.sidecar->solver = "WAMIT";
    wo.sidecar->solver_version = "6.314";
    wo.sidecar->ulen_m = ulen;
    wo.sidecar->port_starboard_symmetric = true;
    wamit::write_database(dir + "/t", src, wo);

    wamit::ReadOptions ro;
    ro.ulen_m = ulen;
    const HydroDatabase back = wamit::read_database(dir + "/t", ro);
    INFO("ULEN " << ulen);
    CHECK(std::isinf(back.water_depth_m));  // from the sidecar
    REQUIRE(back.frequency_count() == db.frequency_count());
    REQUIRE(back.heading_count() == db.heading_count());
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      CHECK(close(back.omega_rad_s[f], db.omega_rad_s[f]));
      CHECK(close(back.added_mass[f], db.added_mass[f]));
      CHECK(close(back.radiation_damping[f], db.radiation_damping[f]));
    }
    CHECK(close(*back.added_mass_zero_frequency, *db.added_mass_zero_frequency));
    CHECK(close(*back.added_mass_infinite_frequency, *db.added_mass_infinite_frequency));
    CHECK(close(back.hydrostatic_stiffness, db.hydrostatic_stiffness));
    CHECK(close(back.excitation, db.excitation));
    CHECK(close(back.reference_rao, db.reference_rao));
    CHECK(close(back.mean_drift_pressure, db.mean_drift_pressure));
    CHECK(close(back.mean_drift_pressure_body, db.mean_drift_pressure_body));
    CHECK(close(back.excitation_haskind, db.excitation_haskind));
    CHECK(close(back.mean_drift_momentum, db.mean_drift_momentum));
    CHECK(*back.mass_matrix == *db.mass_matrix);  // .frc written with 15 digits
    CHECK(*back.external_damping == *db.external_damping);
    CHECK(back.port_starboard_symmetric);
    // Writing what was read gives the same bytes once the values are at print precision (the
    // first write from unrounded values may differ in the last digit of |X| and phase, which are
    // computed from Re and Im before they are rounded).
    wamit::write_database(dir + "/u", back, wo);
    const HydroDatabase back2 = wamit::read_database(dir + "/u", ro);
    wamit::write_database(dir + "/v", back2, wo);
    for (const char* ext : {".1", ".2", ".3", ".4", ".8", ".9", ".hst", ".frc"}) {
      std::string t = slurp(dir + "/v" + ext), u = slurp(dir + "/u" + ext);
      if (wo.header_line || std::string(ext) == ".frc") {  // the title line names the file itself
        t = t.substr(t.find('\n'));
        u = u.substr(u.find('\n'));
      }
      CHECK(t == u);
    }
    // WAMIT layout: limit rows have 4 columns, period rows 5.
    std::ifstream one(dir + "/t.1");
    std::string row;
    if (wo.header_line) std::getline(one, row);
    std::getline(one, row);
    std::istringstream ss(row);
    int tokens = 0;
    for (std::string t; ss >> t;) ++tokens;
    CHECK(tokens == 4);
    CHECK(contains(row, "-1.000000E+00"));
    fs::remove_all(dir);
  }
}

TEST_CASE("ULEN scaling follows the powers of notes §3", "[wamit]") {
  wamit::ReadOptions o1, o2;
  o1.water_depth_m = o2.water_depth_m = INFINITY;
  o2.ulen_m = 2.0;
  const auto r1 = wamit::read_radiation(tanker_stem() + ".1", o1), r2 = wamit::read_radiation(tanker_stem() + ".1", o2);
  const std::size_t f = 20;
  CHECK(r2.added_mass[f](0, 0) == Approx(8 * r1.added_mass[f](0, 0)));     // L^3
  CHECK(r2.added_mass[f](0, 4) == Approx(16 * r1.added_mass[f](0, 4)));    // L^4
  CHECK(r2.added_mass[f](4, 4) == Approx(32 * r1.added_mass[f](4, 4)));    // L^5
  CHECK(r2.radiation_damping[f](2, 2) == Approx(8 * r1.radiation_damping[f](2, 2)));
  const Mat6 c1 = wamit::read_hydrostatics(tanker_stem() + ".hst", o1), c2 = wamit::read_hydrostatics(tanker_stem() + ".hst", o2);
  CHECK(c2(2, 2) == Approx(4 * c1(2, 2)));
  CHECK(c2(2, 4) == Approx(8 * c1(2, 4)));
  CHECK(c2(4, 4) == Approx(16 * c1(4, 4)));
  const auto x1 = wamit::read_mode_grid(tanker_stem() + ".3", wamit::ModeFile::diffraction_3, o1);
  const auto x2 = wamit::read_mode_grid(tanker_stem() + ".3", wamit::ModeFile::diffraction_3, o2);
  CHECK(std::abs(x2.table.values[100][2]) == Approx(4 * std::abs(x1.table.values[100][2])));
  CHECK(std::abs(x2.table.values[100][4]) == Approx(8 * std::abs(x1.table.values[100][4])));
  const auto d1 = wamit::read_mode_grid(tanker_stem() + ".9", wamit::ModeFile::drift_pressure_9, o1);
  const auto d2 = wamit::read_mode_grid(tanker_stem() + ".9", wamit::ModeFile::drift_pressure_9, o2);
  CHECK(std::abs(d2.table.values[100][0]) == Approx(2 * std::abs(d1.table.values[100][0])));
  CHECK(std::abs(d2.table.values[100][4]) == Approx(4 * std::abs(d1.table.values[100][4])));
  const auto p1 = wamit::read_mode_grid(tanker_stem() + ".4", wamit::ModeFile::rao_4, o1);
  const auto p2 = wamit::read_mode_grid(tanker_stem() + ".4", wamit::ModeFile::rao_4, o2);
  CHECK(std::abs(p2.table.values[100][2]) == Approx(std::abs(p1.table.values[100][2])));
  CHECK(std::abs(p2.table.values[100][4]) == Approx(0.5 * std::abs(p1.table.values[100][4])));
}

TEST_CASE("unsorted periods and sparse pairs in a .1 are sorted and zero-filled", "[wamit]") {
  const std::string dir = scratch("unsorted");
  write_text(dir + "/s.1",
             "  2.0  1  1  1.0  0.5\n"
             "  -1   3  3  9.0\n"
             "  4.0  1  1  2.0  0.25\n"
             "  0    3  3  7.0\n"
             "  4.0  3  3  8.0  0.1\n");
  const auto r = wamit::read_radiation(dir + "/s.1");
  REQUIRE(r.omega_rad_s.size() == 2);
  CHECK(r.omega_rad_s[0] == Approx(2 * units::pi / 4.0));  // ascending omega
  CHECK(r.added_mass[0](0, 0) == Approx(2.0 * rho));
  CHECK(r.radiation_damping[0](0, 0) == Approx(0.25 * rho * r.omega_rad_s[0]));
  CHECK(r.added_mass[1](2, 2) == 0.0);  // (3,3) not listed at T = 2 s
  CHECK((*r.added_mass_zero_frequency)(2, 2) == Approx(9.0 * rho));
  CHECK((*r.added_mass_infinite_frequency)(2, 2) == Approx(7.0 * rho));
  // HAMS Output_frequency_type 3: the first column is omega [rad/s] (pitfall 6).
  wamit::ReadOptions w;
  w.first_column = wamit::FirstColumn::omega_rad_s;
  const auto rw = wamit::read_radiation(dir + "/s.1", w);
  CHECK(rw.omega_rad_s[0] == Approx(2.0));
  CHECK(rw.omega_rad_s[1] == Approx(4.0));
  CHECK(rw.radiation_damping[1](0, 0) == Approx(0.25 * rho * 4.0));
  fs::remove_all(dir);
}

TEST_CASE("bad files: InputError naming file, line and the rule", "[wamit][bad-input]") {
  const std::string dir = scratch("bad");
  const std::string good3 = "  10.0  0.0  1  1.0  0.0  1.0  0.0\n  10.0  0.0  3  2.0  0.0  2.0  0.0\n";

  write_text(dir + "/nan.3", good3 + "  12.0  0.0  1  NaN  0.0  NaN  0.0\n");
  std::string m = input_error_of([&] { wamit::read_mode_grid(dir + "/nan.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "nan.3"));
  CHECK(contains(m, "line 3"));
  CHECK(contains(m, "not finite"));

  write_text(dir + "/cols.3", good3 + "  12.0  0.0  1  1.0  0.0  1.0\n");
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/cols.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "line 3"));
  CHECK(contains(m, "expected 7 columns"));

  write_text(dir + "/text.3", " header\n" + good3 + " garbage here\n");
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/text.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "line 4"));

  write_text(dir + "/over.3", good3 + "  12.0  0.0  1  ******  0.0  1.0  0.0\n");
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/over.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "line 3"));
  CHECK(contains(m, "is not a number"));

  write_text(dir + "/miss.3", good3 + "  12.0  0.0  1  1.0  0.0  1.0  0.0\n");  // mode 3 missing at 12 s
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/miss.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "incomplete grid"));
  CHECK(contains(m, "mode(s) 3"));

  write_text(dir + "/dup.3", good3 + good3);
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/dup.3", wamit::ModeFile::diffraction_3); });
  CHECK(contains(m, "duplicate row"));
  CHECK(contains(m, "line 3"));

  write_text(dir + "/short.1", "  -1  1  1  3.0\n  10.0  1  1  2.0\n");
  m = input_error_of([&] { wamit::read_radiation(dir + "/short.1"); });
  CHECK(contains(m, "line 2"));
  CHECK(contains(m, "5 columns"));

  write_text(dir + "/mode.8", "  10.0  0.0  0.0  3  1.0  0.0  1.0  0.0\n");
  m = input_error_of([&] { wamit::read_mode_grid(dir + "/mode.8", wamit::ModeFile::drift_momentum_8); });
  CHECK(contains(m, "only modes 1, 2, 6"));

  m = input_error_of([&] { wamit::read_database(dir + "/nothing"); });
  CHECK(contains(m, "nothing.1"));

  // .3 on other frequencies than the .1.
  write_text(dir + "/grid.1", "  10.0  1  1  1.0  0.5\n  10.0  3  3  1.0  0.5\n");
  write_text(dir + "/grid.3", "  11.0  0.0  1  1.0  0.0  1.0  0.0\n");
  m = input_error_of([&] { wamit::read_database(dir + "/grid"); });
  CHECK(contains(m, "grid.3"));
  CHECK(contains(m, "frequencies differ"));

  // Sidecar: unknown key, and ULEN different from the read options.
  write_text(dir + "/side.1", "  10.0  1  1  1.0  0.5\n");
  write_text(dir + "/side.json", R"({"water_depth_m": 15, "draught_m": 10})");
  m = input_error_of([&] { wamit::read_database(dir + "/side"); });
  CHECK(contains(m, "side.json"));
  CHECK(contains(m, "draught_m"));
  write_text(dir + "/side.json", R"({"water_depth_m": 15, "ulen_m": 2})");
  m = input_error_of([&] { wamit::read_database(dir + "/side"); });
  CHECK(contains(m, "ulen_m"));
  write_text(dir + "/side.json", R"({"water_depth_m": 15, "draft_m": 10})");
  const HydroDatabase db = wamit::read_database(dir + "/side");
  CHECK(db.water_depth_m == 15.0);
  CHECK_FALSE(db.zero_frequency_is_true_limit);

  // Bad read options.
  wamit::ReadOptions bad;
  bad.ulen_m = 0.0;
  m = input_error_of([&] { wamit::read_radiation(dir + "/side.1", bad); });
  CHECK(contains(m, "ulen_m"));
  fs::remove_all(dir);
}

TEST_CASE(".frc IALTFRC = 1: VCG and radii of gyration give the mass matrix when the mass is known", "[wamit]") {
  const std::string dir = scratch("frc1");
  write_text(dir + "/b.frc",
             "b.frc -- test\n"
             " 1 0 1 0 0 0 0 0 0   IOPTN\n"
             " -0.5                VCG\n"
             " 2.0  0.0  0.0\n"
             " 0.0  3.0  0.0\n"
             " 0.0  0.0  4.0       XPRDCT\n"
             " 0                   NBETAH\n"
             " 0                   NFIELD\n");
  const auto none = wamit::read_force_control(dir + "/b.frc");
  CHECK(none.ialtfrc == 1);
  CHECK_FALSE(none.mass_matrix);
  const double m = 1000.0;
  const auto d = wamit::read_force_control(dir + "/b.frc", m);
  REQUIRE(d.mass_matrix);
  const Mat6& mm = *d.mass_matrix;
  CHECK(mm(0, 0) == m);
  CHECK(mm(3, 3) == Approx(m * 4.0));   // m r44^2
  CHECK(mm(5, 5) == Approx(m * 16.0));
  CHECK(mm(0, 4) == Approx(m * -0.5));  // surge-pitch coupling m zG
  CHECK(mm(1, 3) == Approx(-m * -0.5));
  CHECK((mm - mm.transpose()).norm() == 0.0);
  // The cylinder's IALTFRC = 1 file (zero radii) parses too.
  const auto cyl = wamit::read_force_control(cyl_stem() + ".frc", 247.8);
  CHECK(cyl.ialtfrc == 1);
  CHECK((*cyl.mass_matrix)(2, 2) == Approx(247.8));
  // IEA: IALTFRC = 2 without mass, damping or stiffness.
  const auto iea = wamit::read_force_control(test::shared_data("wamit/iea15-umainesemi/IEA-15-240-RWT.frc"));
  CHECK(iea.ialtfrc == 2);
  CHECK(*iea.rho_kg_m3 == 1025.0);
  CHECK_FALSE(iea.mass_matrix);
  CHECK_FALSE(iea.external_damping);
  fs::remove_all(dir);
}

TEST_CASE(".frc with CRLF line ends reads as the LF file", "[wamit]") {
  // Files written on Windows end lines in CR LF; the last number of each line must not be lost.
  const std::string dir = scratch("frc_crlf");
  std::ifstream in(tanker_stem() + ".frc");
  std::string crlf;
  for (std::string text; std::getline(in, text);) crlf += text + "\r\n";
  write_text(dir + "/t.frc", crlf);
  const auto lf = wamit::read_force_control(tanker_stem() + ".frc");
  const auto cr = wamit::read_force_control(dir + "/t.frc");
  REQUIRE(lf.mass_matrix);
  REQUIRE(cr.mass_matrix);
  CHECK(cr.ialtfrc == lf.ialtfrc);
  CHECK(*cr.rho_kg_m3 == *lf.rho_kg_m3);
  CHECK(cr.centre_of_gravity_m == lf.centre_of_gravity_m);
  CHECK(*cr.mass_matrix == *lf.mass_matrix);
  REQUIRE(lf.external_damping);
  REQUIRE(cr.external_damping);
  CHECK(*cr.external_damping == *lf.external_damping);
  CHECK((*lf.mass_matrix)(5, 5) > 0.0);  // the last column of a row is the one CR used to cut
  fs::remove_all(dir);
}
