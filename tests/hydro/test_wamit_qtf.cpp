// Second-order WAMIT files and the full-QTF slow drift: the IEA-15 .12d (triangle completion,
// diagonal), QTF interpolation, .7 and QTF round trips and bad input, and the slow-drift force
// spectrum against Newman, an independent quadrature and a synthesised force record.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "moorspec/response/response.hpp"
#include "moorspec/waves/spectrum.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = units::pi;
const double kRhoG = units::rho_seawater_kg_m3 * units::gravity_m_s2;

// Measured values below: build/test_wamit_qtf -s on 2026-12-25 (worst over each loop).
// Periods typed as 25.133 and 2.5133 s (5 digits, half a unit 2e-5): measured 0 (the file's own
// digits).
constexpr double kTypedPeriodFiveDigitsRel = 1e-4;
// File rows parsed and scaled by rho g: round-off (measured 0); the first row typed with the
// file's own 6 digits (measured 0).
constexpr double kFileRowRoundOffRel = 1e-12;
constexpr double kFirstRowRel = 1e-9;
// "Diagonal real": the IEA-15 file's imaginary parts on the diagonal relative to the largest
// value (measured 0.59 %). No derivation of 1 %.
constexpr double kDiagonalImaginaryRel = 0.01;
// Bilinear interpolation of a bilinear function, heading interpolation, mirror signs and the
// sqrt(w1 w2)/w_min extrapolation are exact arithmetic: round-off (measured 3e-16 relative); the
// floor covers exact zeros.
constexpr double kInterpolationRoundOffRel = 1e-12;
constexpr double kInterpolationZeroFloor = 1e-14;
// Written with 7 significant digits and read back (measured 0: the values came from a file of
// that precision).
constexpr double kPrintSevenDigitsRel = 1e-6;
// The QTF diagonal built from the mean drift itself, and the 10 % error the check reports:
// round-off (measured 0 and 3.1e-16).
constexpr double kDiagonalCheckRoundOffRel = 1e-12;
constexpr double kReportedDifferenceRel = 1e-9;
// Newman-form QTF vs Newman: bilinear (w1, w2) vs linear-in-w interpolation of D = d0 w^2
// (measured 3.1e-4 of the peak); a real T has no quadrature spectrum (measured 0).
constexpr double kBilinearVersusNewmanRel = 2e-3;
constexpr double kNoQuadratureRoundOffRel = 1e-12;
// Against an independent 20000-interval trapezoid of 8 int S S T^2 dw: the spectrum's mu grid and
// interpolation (measured 1.6e-3 of the peak, Newman form; 4e-4 geometric). No derivation of 3e-3.
constexpr double kVersusFineQuadratureRel = 3e-3;
// Synthesised record, 6000 random-phase samples: 3.5 standard errors (a factor-2 error is > 25;
// measured 0.23); leaving out the quadrature term must be off by more than 5 (measured 6.6).
constexpr double kRecordStandardErrors = 3.5;
constexpr double kNoQuadratureStandardErrorsMin = 5.0;
// Mean drift 2 int S T(w, w) dw against the record's 300-midpoint sum (measured 6.2e-4).
constexpr double kMeanDriftMidpointRel = 2e-3;
// hydro info --json prints the diagonal value (measured 0).
constexpr double kJsonDiagonalRel = 1e-6;

std::string iea_stem() { return test::shared_data("wamit/iea15-umainesemi/IEA-15-240-RWT-UMaineSemi"); }

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("moorspec_qtf_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A minimal database on a frequency grid with headings {0, pi} (mirror-complete for symmetry).
HydroDatabase grid_database(double w0, double dw, int n) {
  HydroDatabase db;
  db.source = "synthetic";
  for (int i = 0; i < n; ++i) db.omega_rad_s.push_back(w0 + dw * i);
  db.heading_rad = {0.0, kPi};
  db.port_starboard_symmetric = true;
  db.water_depth_m = INFINITY;
  db.added_mass.assign(n, Mat6::Zero());
  db.radiation_damping.assign(n, Mat6::Zero());
  return db;
}

// QTF on the database grid with one equal-heading pair per stored heading, from a function.
template <typename F>
QuadraticTransferFunction make_qtf(const HydroDatabase& db, F&& f) {
  QuadraticTransferFunction q;
  q.kind = QtfKind::difference;
  q.source = "synthetic QTF";
  q.omega_rad_s = db.omega_rad_s;
  q.heading_rad = db.heading_rad;
  for (std::size_t k = 0; k < db.heading_count(); ++k) q.heading_pairs.push_back({k, k});
  const std::size_t n = q.frequency_count();
  q.values.assign(q.heading_pairs.size() * n * n, Vec6c::Zero());
  q.stored.assign(q.values.size(), true);
  q.mode_present.fill(true);
  for (std::size_t p = 0; p < q.heading_pairs.size(); ++p)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) q.values[q.flat_index(p, i, j)] = f(q.omega_rad_s[i], q.omega_rad_s[j]);
  return q;
}

double variance(const response::DriftForceSpectrum& s, int p, double mu_from = 0.0) {
  double v = 0;
  for (std::size_t j = 0; j + 1 < s.s.size(); ++j) {
    const double a = j * s.mu_step_rad_s, b = (j + 1) * s.mu_step_rad_s;
    if (b <= mu_from) continue;
    const double lo = std::max(a, mu_from);
    v += 0.5 * (s.at(lo)(p, p) + s.s[j + 1](p, p)) * (b - lo);
  }
  return v;
}

// A QTF row of the IEA-15 file read independently of the reader (whitespace split).
struct RawRow {
  double per1, per2, b1, b2;
  int mode;
  double re, im;
};
std::vector<RawRow> raw_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<RawRow> rows;
  RawRow r;
  double mod = 0, ph = 0;
  while (in >> r.per1 >> r.per2 >> r.b1 >> r.b2 >> r.mode >> mod >> ph >> r.re >> r.im) rows.push_back(r);
  return rows;
}

}  // namespace

TEST_CASE("IEA-15 .12d: one triangle read, Hermitian completion, diagonal real", "[wamit][qtf]") {
  const std::string path = iea_stem() + ".12d";
  const QuadraticTransferFunction q = wamit::read_qtf(path, QtfKind::difference);
  REQUIRE(q.frequency_count() == 46);
  REQUIRE(q.heading_pairs.size() == 1);
  CHECK(q.heading_rad[0] == 0.0);
  for (int m = 0; m < 6; ++m) CHECK(q.mode_present[m]);
  CHECK(q.omega_rad_s.front() == Approx(2 * kPi / 25.133).epsilon(kTypedPeriodFiveDigitsRel));
  CHECK(q.omega_rad_s.back() == Approx(2 * kPi / 2.5133).epsilon(kTypedPeriodFiveDigitsRel));
  std::size_t stored = 0;
  for (bool b : q.stored) stored += b;
  CHECK(stored == 1081);  // 46 * 47 / 2: one triangle incl. the diagonal (notes §2)

  // Every file row, located independently: T(w1, w2) = rho g Fbar and T(w2, w1) = conj.
  const auto rows = raw_rows(path);
  REQUIRE(rows.size() == 6486);
  auto index_of = [&](double per) {
    const double w = 2 * kPi / per;
    std::size_t best = 0;
    for (std::size_t i = 0; i < q.frequency_count(); ++i)
      if (std::abs(q.omega_rad_s[i] - w) < std::abs(q.omega_rad_s[best] - w)) best = i;
    return best;
  };
  double worst = 0;
  for (const RawRow& r : rows) {
    const std::size_t i = index_of(r.per1), j = index_of(r.per2);
    const double scale = kRhoG * (r.mode >= 4 ? 1.0 : 1.0);  // ULEN = 1
    const Complex expected = scale * Complex(r.re, r.im);
    const Complex got = q.values[q.flat_index(0, i, j)][r.mode - 1];
    const Complex partner = q.values[q.flat_index(0, j, i)][r.mode - 1];
    const double ref = std::max(std::abs(expected), 1e-30);
    worst = std::max(worst, std::abs(got - expected) / ref);
    if (i != j) worst = std::max(worst, std::abs(partner - std::conj(expected)) / ref);
  }
  CHECK(worst < kFileRowRoundOffRel);

  // Diagonal = mean drift: no .7/.8/.9 for IEA-15, so only "real on the diagonal" is checkable.
  HydroDatabase db = wamit::read_database(iea_stem());
  REQUIRE_FALSE(db.qtf_difference.empty());
  const auto checks = check_qtf_diagonal(db);
  REQUIRE(checks.size() == 1);
  CHECK(checks[0].table.empty());
  for (int m = 0; m < 6; ++m) {
    INFO("mode " << m + 1 << ": |Im T(w,w)| / max |T(w,w)| = " << checks[0].max_relative_imaginary[m]);
    CHECK(checks[0].max_relative_imaginary[m] < kDiagonalImaginaryRel);
  }
  // Surge drift at 25.1 s: 0.401132 rho g (first file row).
  CHECK(db.qtf_difference.at(q.omega_rad_s[0], q.omega_rad_s[0], 0.0)[0].real() == Approx(0.401132 * kRhoG).epsilon(kFirstRowRel));
}

TEST_CASE("QTF interpolation is exact for a bilinear function; heading by symmetry", "[wamit][qtf]") {
  HydroDatabase db = grid_database(0.3, 0.1, 12);
  db.heading_rad = {0.0, kPi / 2, kPi};
  const Complex a(1.0, 0.5), b(2.0, -1.0), c(-0.7, 0.2), d(0.4, 0.9);
  auto f = [&](double w1, double w2) {
    Vec6c v = Vec6c::Zero();
    for (int m = 0; m < 6; ++m) v[m] = (m + 1.0) * (a + b * w1 + c * w2 + d * w1 * w2);
    return v;
  };
  QuadraticTransferFunction q = make_qtf(db, f);
  // Make the heading pi/2 different so heading interpolation is visible: values x 3.
  for (std::size_t i = 0; i < q.frequency_count(); ++i)
    for (std::size_t j = 0; j < q.frequency_count(); ++j) q.values[q.flat_index(1, i, j)] *= 3.0;
  for (double w1 : {0.3, 0.37, 0.81, 1.4}) {
    for (double w2 : {0.3, 0.55, 1.23, 1.4}) {
      const Vec6c exact = f(w1, w2);
      const Vec6c got = q.at(w1, w2, 0.0);
      for (int m = 0; m < 6; ++m) CHECK(std::abs(got[m] - exact[m]) < kInterpolationRoundOffRel * std::abs(exact[m]) + kInterpolationZeroFloor);
      // Quarter of the way from 0 to pi/2: factor 1.5.
      const Vec6c mid = q.at(w1, w2, kPi / 8);
      CHECK(std::abs(mid[2] - 1.5 * exact[2]) < kInterpolationRoundOffRel * std::abs(exact[2]));
      // beta = -pi/4 is only the mirror of pi/4 (symmetric hull): signs {+,-,+,-,+,-}.
      const Vec6c mirrored = q.at(w1, w2, -kPi / 4, true);
      const Vec6c direct = q.at(w1, w2, kPi / 4);
      for (int m = 0; m < 6; ++m) CHECK(std::abs(mirrored[m] - kMirrorSigns[m] * direct[m]) < kInterpolationRoundOffRel * std::abs(direct[m]));
    }
  }
  CHECK_THROWS_AS(q.at(1.6, 0.5, 0.0), ModelError);        // outside the table
  CHECK_THROWS_AS(q.at(1.0, 0.5, -kPi / 4), ModelError);   // -45 deg without symmetry
  CHECK_FALSE(q.covers_heading(-kPi / 4, false));
  CHECK(q.covers_heading(-kPi / 4, true));
  // Extrapolation: held above, scaled by sqrt(w1 w2)/w_min below.
  const Vec6c edge = q.at(0.3, 0.3, 0.0);
  const Vec6c below = q.at(0.15, 0.3, 0.0, false, true);
  CHECK(std::abs(below[0] - std::sqrt(0.5) * edge[0]) < kInterpolationRoundOffRel * std::abs(edge[0]));
}

TEST_CASE("QTF and .7 files round trip; bad QTF input names file and line", "[wamit][qtf]") {
  const std::string dir = scratch("roundtrip");
  HydroDatabase db = wamit::read_database(iea_stem());
  // Triangle (the reader completes it) and full square give the same QTF back.
  for (bool triangle : {true, false}) {
    const std::string path = dir + (triangle ? "/tri.12d" : "/full.12d");
    wamit::write_qtf(path, db, db.qtf_difference, {}, triangle);
    const QuadraticTransferFunction back = wamit::read_qtf(path, QtfKind::difference);
    REQUIRE(back.values.size() == db.qtf_difference.values.size());
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < back.values.size(); ++k)
      for (int m = 0; m < 6; ++m) {
        worst = std::max(worst, std::abs(back.values[k][m] - db.qtf_difference.values[k][m]));
        scale = std::max(scale, std::abs(db.qtf_difference.values[k][m]));
      }
    CHECK(worst < kPrintSevenDigitsRel * scale);
  }

  // .7 (6 DOF, beta1 = beta2) on the tanker grid: write, read back through read_database.
  HydroDatabase t = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  t.mean_drift_control_surface = t.mean_drift_pressure;  // any 6-DOF drift-like table
  wamit::write_database(dir + "/tk", t);
  const HydroDatabase tb = wamit::read_database(dir + "/tk");
  REQUIRE_FALSE(tb.mean_drift_control_surface.empty());
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < tb.mean_drift_control_surface.values.size(); ++k)
    for (int m = 0; m < 6; ++m) {
      worst = std::max(worst, std::abs(tb.mean_drift_control_surface.values[k][m] - t.mean_drift_control_surface.values[k][m]));
      scale = std::max(scale, std::abs(t.mean_drift_control_surface.values[k][m]));
    }
  CHECK(worst < kPrintSevenDigitsRel * scale);

  // Bad input.
  const std::string good = "  0.62832E+01  0.62832E+01  0.0 0.0 1  1.0 0.0  1.0  0.0\n";
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const std::string path = dir + "/bad.12d";
    write_text(path, text);
    try {
      (void)wamit::read_qtf(path, QtfKind::difference);
      FAIL("no error for: " << needle);
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("bad.12d") != std::string::npos);
      CHECK(what.find(needle) != std::string::npos);
    }
  };
  expect_error(good + "  0.31416E+01  0.62832E+01  0.0 0.0 1  1.0 0.0  1.0\n", "line 2");   // 8 columns
  expect_error(good + " -1.0  0.62832E+01  0.0 0.0 1  1.0 0.0  1.0  0.0\n", "line 2");      // limit period
  expect_error(good + good, "duplicate");                                                     // same row twice
  expect_error(good + "  0.62832E+01  0.62832E+01  0.0 0.0 0  1.0 0.0  1.0  0.0\n", "line 2");  // mode 0
  // (w1, w2) without the diagonal of w2: incomplete.
  expect_error(good + "  0.31416E+01  0.62832E+01  0.0 0.0 1  1.0 0.0  1.0  0.5\n", "incomplete QTF");
  // Both partners stored but not Hermitian.
  expect_error(good + "  0.31416E+01  0.31416E+01  0.0 0.0 1  1.0 0.0  1.0  0.0\n" +
                   "  0.31416E+01  0.62832E+01  0.0 0.0 1  1.0 0.0  1.0  0.5\n" +
                   "  0.62832E+01  0.31416E+01  0.0 0.0 1  1.0 0.0  1.0  0.5\n",
               "violate F(w2,w1) = conj F(w1,w2)");
  fs::remove_all(dir);
}

TEST_CASE("difference-QTF diagonal is compared with the mean drift table", "[wamit][qtf][hydro]") {
  HydroDatabase db = grid_database(0.2, 0.05, 30);
  const std::size_t n = db.frequency_count() * db.heading_count();
  db.mean_drift_pressure.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.mode_present.fill(true);
  auto drift = [](double w) { return 1e5 * w * w; };
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t h = 0; h < 2; ++h) db.mean_drift_pressure.values[f * 2 + h][0] = drift(db.omega_rad_s[f]);
  db.qtf_difference = make_qtf(db, [&](double w1, double w2) {
    Vec6c v = Vec6c::Zero();
    v[0] = drift(0.5 * (w1 + w2));
    return v;
  });
  auto c = check_qtf_diagonal(db);
  REQUIRE(c.size() == 1);
  CHECK(c[0].table == ".9");
  CHECK(c[0].compared == 360);  // 30 frequencies x 2 headings x 6 modes
  CHECK(c[0].max_relative_difference[0] < kDiagonalCheckRoundOffRel);
  // A 10 % error on one diagonal value is reported (and warned about by check_database).
  db.qtf_difference.values[db.qtf_difference.flat_index(1, 7, 7)][0] *= 1.1;
  c = check_qtf_diagonal(db);
  CHECK(c[0].max_relative_difference[0] == Approx(0.1 * drift(db.omega_rad_s[7]) / drift(db.omega_rad_s.back())).epsilon(kReportedDifferenceRel));
  HydroCheckOptions tight;
  tight.qtf_diagonal_tolerance = 1e-3;
  bool warned = false;
  for (const auto& w : messages(check_database(db, tight))) warned |= w.find("QTF diagonal") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("full-QTF slow drift reduces to Newman for a QTF built from the mean drift", "[response][drift][qtf]") {
  // Surge D = d0 w^2 > 0, sway D = -d1 w^3 < 0 (sign-preserving construction), heading-independent.
  const double d0 = 1.0e5, d1 = 4.0e4;
  HydroDatabase db = grid_database(0.1, 0.03, 80);
  const std::size_t n = db.frequency_count() * db.heading_count();
  db.excitation.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.mode_present.fill(true);
  auto dx = [&](double w) { return d0 * w * w; };
  auto dy = [&](double w) { return -d1 * w * w * w; };
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t h = 0; h < 2; ++h) {
      db.mean_drift_pressure.values[f * 2 + h][0] = dx(db.omega_rad_s[f]);
      db.mean_drift_pressure.values[f * 2 + h][1] = dy(db.omega_rad_s[f]);
    }
  waves::WaveSystem sys;
  sys.spectrum = std::make_shared<waves::TabulatedSpectrum>(std::vector<double>{0.4, 0.6, 0.8, 1.2},
                                                            std::vector<double>{0.0, 0.3, 0.1, 0.0},
                                                            waves::FrequencyUnit::rad_per_s, "band");
  sys.direction_rad = kPi;
  const auto sea = waves::make_sea_state({sys});
  const Vec3 r = Vec3::Zero();
  response::DriftOptions newman;
  newman.slow_drift_method = response::SlowDriftMethod::newman;
  const auto sn = response::drift_force_spectrum(db, r, sea, newman);
  CHECK(sn.method == response::SlowDriftMethod::newman);

  // (a) T(w1, w2) = D((w1 + w2)/2): the same integrand as Newman, evaluated through the QTF.
  db.qtf_difference = make_qtf(db, [&](double w1, double w2) {
    Vec6c v = Vec6c::Zero();
    v[0] = dx(0.5 * (w1 + w2));
    v[1] = dy(0.5 * (w1 + w2));
    return v;
  });
  REQUIRE(response::full_qtf_applies(db, sea));
  const auto sa = response::drift_force_spectrum(db, r, sea);  // automatic -> full QTF
  CHECK(sa.method == response::SlowDriftMethod::full_qtf);
  REQUIRE(sa.s.size() == sn.s.size());
  double max_s = 0, max_diff = 0, max_quad = 0;
  for (std::size_t j = 0; j < sn.s.size(); ++j) {
    max_s = std::max(max_s, sn.s[j].cwiseAbs().maxCoeff());
    max_diff = std::max(max_diff, (sa.s[j] - sn.s[j]).cwiseAbs().maxCoeff());
    max_quad = std::max(max_quad, sa.quadrature[j].cwiseAbs().maxCoeff());
  }
  INFO("Newman-form QTF vs Newman: max spectral difference " << max_diff / max_s << " of the peak");
  CHECK(max_diff < kBilinearVersusNewmanRel * max_s);
  CHECK(max_quad < kNoQuadratureRoundOffRel * max_s);

  // (b) T = sign(D) sqrt(D(w1) D(w2)) (sign-preserving geometric mean): against an independent
  // fine quadrature of 8 int S(w) S(w + mu) T(w + mu, w)^2 dw with the analytic D.
  db.qtf_difference = make_qtf(db, [&](double w1, double w2) {
    Vec6c v = Vec6c::Zero();
    v[0] = std::sqrt(dx(w1) * dx(w2));
    v[1] = -std::sqrt(dy(w1) * dy(w2));
    return v;
  });
  const auto sb = response::drift_force_spectrum(db, r, sea);
  auto reference = [&](double mu, int mode, bool geometric) {
    const int nq = 20000;
    const double a = 0.4, b = 1.2 - mu, h = (b - a) / nq;
    double acc = 0;
    for (int k = 0; k <= nq; ++k) {
      const double w = a + k * h, wt = (k == 0 || k == nq) ? 0.5 : 1.0;
      const double d1v = mode == 0 ? dx(w) : dy(w), d2v = mode == 0 ? dx(w + mu) : dy(w + mu);
      const double t = geometric ? std::copysign(std::sqrt(d1v * d2v), d1v)
                                 : (mode == 0 ? dx(w + 0.5 * mu) : dy(w + 0.5 * mu));
      acc += wt * sea.density_m2s_rad(w) * sea.density_m2s_rad(w + mu) * t * t;
    }
    return 8.0 * acc * h;
  };
  for (int mode : {0, 1}) {
    double peak = 0;
    for (const auto& m : sb.s) peak = std::max(peak, m(mode, mode));
    for (double mu : {0.0, 0.05, 0.13, 0.3, 0.5}) {
      INFO("mode " << mode << " mu " << mu);
      CHECK(std::abs(sb.at(mu)(mode, mode) - reference(mu, mode, true)) < kVersusFineQuadratureRel * peak);
      CHECK(std::abs(sn.at(mu)(mode, mode) - reference(mu, mode, false)) < kVersusFineQuadratureRel * peak);
    }
  }
  const double var_newman = variance(sn, 0), var_geometric = variance(sb, 0);
  WARN("slow-drift surge variance: Newman D((w1+w2)/2) " << var_newman << " N^2, geometric-mean QTF "
                                                         << var_geometric << " N^2 (ratio " << var_geometric / var_newman
                                                         << ")");
  CHECK(var_geometric < var_newman);  // w1 w2 <= ((w1 + w2)/2)^2 for D ~ w^2
}

TEST_CASE("full-QTF slow-drift spectrum against a synthesised second-order force record", "[response][drift][qtf]") {
  // JONSWAP (Hs 3 m, Tp 10 s, gamma 3.3) tabulated on [0.3, 2.4] rad/s so that the record holds
  // all the energy; complex Hermitian QTFs with a phase that turns with w1 - w2.
  waves::JonswapParameters jp;
  jp.hs_m = 3.0;
  jp.tp_s = 10.0;
  const auto jonswap = waves::make_jonswap(jp);
  std::vector<double> wf, sf;
  for (int k = 0; k <= 420; ++k) {
    wf.push_back(0.3 + 2.1 * k / 420.0);
    sf.push_back(jonswap->density_m2s_rad(wf.back()));
  }
  waves::WaveSystem sys;
  sys.spectrum = std::make_shared<waves::TabulatedSpectrum>(wf, sf, waves::FrequencyUnit::rad_per_s, "JONSWAP 3 m 10 s");
  sys.direction_rad = kPi;
  const auto sea = waves::make_sea_state({sys});

  const double kappa_s = 3.0;  // phase slope of the surge QTF [s]
  auto tx = [&](double w1, double w2) {
    return Complex(2e5 * std::pow(0.5 * (w1 + w2), 2), 0.0) * std::polar(1.0, kappa_s * (w1 - w2));
  };
  auto ty = [&](double w1, double w2) { return Complex(8e4 * w1 * w2, 5e4 * (w1 - w2) * 0.5 * (w1 + w2)); };
  HydroDatabase db = grid_database(0.2, 0.02, 121);  // 0.2 .. 2.6 rad/s
  db.qtf_difference = make_qtf(db, [&](double w1, double w2) {
    Vec6c v = Vec6c::Zero();
    v[0] = tx(w1, w2);
    v[1] = ty(w1, w2);
    return v;
  });
  const auto s = response::drift_force_spectrum(db, Vec3::Zero(), sea);
  REQUIRE(s.method == response::SlowDriftMethod::full_qtf);
  REQUIRE(s.quadrature.size() == s.s.size());

  // Record: eta = Re sum A_i e^{i w_i t}, |A_i|^2 = 2 S dw; F_p(t) = Re sum_{i != j} A_i A_j* T_p e^{i(w_i - w_j)t}.
  const int nw = 300;
  const double w0 = 0.3, w1 = 2.4, dw = (w1 - w0) / nw;
  std::vector<double> w(nw), amp(nw);
  for (int i = 0; i < nw; ++i) {
    w[i] = w0 + (i + 0.5) * dw;
    amp[i] = std::sqrt(2.0 * sea.density_m2s_rad(w[i]) * dw);
  }
  const double tau_s = 3.0;  // y = F_x(0) + F_y(-tau): a delay exercises the quadrature spectrum
  Eigen::MatrixXcd mx(nw, nw), my(nw, nw);
  double mean_expected = 0;
  for (int i = 0; i < nw; ++i)
    for (int j = 0; j < nw; ++j) {
      mx(i, j) = i == j ? Complex(0) : amp[i] * amp[j] * tx(w[i], w[j]);
      my(i, j) = i == j ? Complex(0) : amp[i] * amp[j] * ty(w[i], w[j]) * std::polar(1.0, -(w[i] - w[j]) * tau_s);
      if (i == j) mean_expected += amp[i] * amp[i] * tx(w[i], w[i]).real();
    }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 2 * kPi);
  const int samples = 6000;
  Eigen::VectorXcd e(nw);
  double sx2 = 0, sx4 = 0, sy2 = 0, sy4 = 0;
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < nw; ++i) e[i] = std::polar(1.0, u(rng));
    const double fx = (e.transpose() * mx * e.conjugate()).value().real();
    const double fy = fx + (e.transpose() * my * e.conjugate()).value().real();
    sx2 += fx * fx;
    sx4 += fx * fx * fx * fx;
    sy2 += fy * fy;
    sy4 += fy * fy * fy * fy;
  }
  const double var_x = sx2 / samples, se_x = std::sqrt((sx4 / samples - var_x * var_x) / samples);
  const double var_y = sy2 / samples, se_y = std::sqrt((sy4 / samples - var_y * var_y) / samples);
  // The record's difference frequencies are k dw, each standing for [(k - 1/2) dw, (k + 1/2) dw]:
  // integrate the formula from dw/2.
  const double formula_x = variance(s, 0, 0.5 * dw);
  double formula_y = 0;
  for (std::size_t j = 0; j + 1 < s.s.size(); ++j) {
    auto integrand = [&](double mu) {
      const Eigen::Matrix3d c = s.at(mu), q = s.quadrature_at(mu);
      return c(0, 0) + c(1, 1) + 2 * (std::cos(mu * tau_s) * c(0, 1) - std::sin(mu * tau_s) * q(0, 1));
    };
    const double a = std::max(j * s.mu_step_rad_s, 0.5 * dw), b = (j + 1) * s.mu_step_rad_s;
    if (b > a) formula_y += 0.5 * (integrand(a) + integrand(b)) * (b - a);
  }
  INFO("surge: record variance " << var_x << " +- " << se_x << ", formula " << formula_x);
  INFO("surge + delayed sway: record " << var_y << " +- " << se_y << ", formula " << formula_y);
  CHECK(std::abs(var_x - formula_x) < kRecordStandardErrors * se_x);
  CHECK(std::abs(var_y - formula_y) < kRecordStandardErrors * se_y);
  // Without the quadrature term the delayed combination would be off by many standard errors.
  double no_quadrature = 0;
  for (std::size_t j = 0; j + 1 < s.s.size(); ++j) {
    auto integrand = [&](double mu) {
      const Eigen::Matrix3d c = s.at(mu);
      return c(0, 0) + c(1, 1) + 2 * std::cos(mu * tau_s) * c(0, 1);
    };
    const double a = std::max(j * s.mu_step_rad_s, 0.5 * dw), b = (j + 1) * s.mu_step_rad_s;
    if (b > a) no_quadrature += 0.5 * (integrand(a) + integrand(b)) * (b - a);
  }
  INFO("without quadrature " << no_quadrature);
  CHECK(std::abs(var_y - no_quadrature) > kNoQuadratureStandardErrorsMin * se_y);
  // Mean drift from the QTF diagonal (no .7/.8/.9 here): 2 int S T(w, w) dw.
  const Vec6 mean = response::mean_drift_force(db, Vec3::Zero(), sea);
  CHECK(mean[0] == Approx(mean_expected).epsilon(kMeanDriftMidpointRel));
}

TEST_CASE("IEA-15: Newman vs full-QTF slow-drift surge force (measured, not asserted)", "[response][drift][qtf]") {
  const HydroDatabase db = wamit::read_database(iea_stem());
  // Waves travelling +x (beta = 0, the only QTF heading): Hs 6 m, Tp 10 s, gamma 3.3.
  const auto sea = waves::sea_state_from_parameters(6.0, 10.0, 3.3, 0.0, "none");
  response::DriftOptions o;
  o.slow_drift_method = response::SlowDriftMethod::newman;
  const auto sn = response::drift_force_spectrum(db, Vec3::Zero(), sea, o);
  o.slow_drift_method = response::SlowDriftMethod::full_qtf;
  const auto sq = response::drift_force_spectrum(db, Vec3::Zero(), sea, o);
  const double std_newman = std::sqrt(variance(sn, 0)), std_qtf = std::sqrt(variance(sq, 0));
  const Vec6 mean = response::mean_drift_force(db, Vec3::Zero(), sea);
  WARN("IEA-15, Hs 6 m Tp 10 s gamma 3.3, beta 0: mean surge drift " << mean[0] / 1e3 << " kN; slow-drift surge std "
                                                                      << std_newman / 1e3 << " kN (Newman, QTF diagonal) vs "
                                                                      << std_qtf / 1e3 << " kN (full QTF), ratio "
                                                                      << std_qtf / std_newman);
  for (const auto& n : sq.notes) WARN(n);
  CHECK(std::isfinite(std_newman));
  CHECK(std::isfinite(std_qtf));
  CHECK(std_newman > 0);
  CHECK(std_qtf > 0);
  // A heading the QTF does not hold: the full QTF is refused, automatic falls back to Newman... but
  // Newman here has only the QTF diagonal (beta = 0) too, so both refuse 90 deg.
  const auto sea90 = waves::sea_state_from_parameters(6.0, 10.0, 3.3, 90.0, "none");
  CHECK_FALSE(response::full_qtf_applies(db, sea90));
  CHECK_THROWS_AS(response::drift_force_spectrum(db, Vec3::Zero(), sea90, o), ModelError);
}

TEST_CASE("hydro info reports the QTF and its diagonal check", "[cli][qtf]") {
  std::string out, err;
  const int rc = test::run_cli("hydro info " + iea_stem() + " --json", &out, &err);
  INFO(err);
  REQUIRE(rc == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["files"]["qtf_difference"] == true);
  CHECK(j["files"]["qtf_sum"] == false);
  CHECK(j["qtf_difference"]["frequency_count"] == 46);
  CHECK(j["qtf_difference"]["heading_pairs_deg"].size() == 1);
  CHECK(j["qtf_difference"]["surge_diagonal_N_m2"][0].get<double>() == Approx(0.401132 * kRhoG).epsilon(kJsonDiagonalRel));
  CHECK(j["qtf_difference"]["diagonal_check"][0]["drift_table"].is_null());
}
