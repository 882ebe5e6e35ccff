// Predictions of campaign periods (issue 8): the Tm01 conversion, the spreading discretisation's
// convergence, the simulated records against the response spectra, the sampling correction.
#include <catch2/catch.hpp>

#include "moorspec/validation/prediction.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::validation;

namespace {
// Tolerances, each with where it comes from (measured: build/test_prediction -s, 2026-12-25).
/// jonswap_tm01_over_tp: a 6000-interval trapezoid to 12 wp plus the analytic omega^-5 tail,
/// against the Pierson-Moskowitz closed form (measured 2.4e-8); 1e-4 not derived.
constexpr double kTm01TrapezoidRel = 1e-4;
/// The report's Tm 14.0 s and Tp 16.8 s (8.1), each printed to 0.1 s: half a unit in each moves
/// their ratio 0.8333 by up to +-0.0055; measured 3.3e-4 off 0.834.
constexpr double kReportTm01OverTpAbs = 0.005;
/// 15 wrapped-normal headings against 41: group maxima "within 1 %", the test's requirement
/// (measured 0.75 %).
constexpr double kSpreadingHeadingsRel = 0.01;
/// The variance of 64 x 600 s records of a ~14 s process against the spectrum's: the estimate's own
/// scatter is a few per cent (measured 3.7 % Gaussian, 3.8 % element law); 8 % not derived.
constexpr double kRecordVarianceScatterRel = 0.08;
/// The element-law records' mean: 64 x 600 s with the slow drift (periods ~ 100 s) scatters by
/// ~ sigma / sqrt(400) = 0.05 sigma; three of that, in stds (measured 0.0014).
constexpr double kRecordMeanScatterStd = 0.15;

const Campaign& campaign() {
  static const Campaign c = read_campaign(test::source_path("designs/withnell-bay/campaign-1996.json"));
  return c;
}
const Period& period(const std::string& id) {
  for (const auto& p : campaign().periods)
    if (p.id == id) return p;
  throw std::runtime_error(id);
}
}  // namespace

TEST_CASE("Tm01 / Tp of JONSWAP: Pierson-Moskowitz analytic limit, gamma 3.3") {
  // PM: m0/m1 = Tp Gamma(5/4)^-1 ... Tm01/Tp = (5/4)^(-1/4) / Gamma(3/4) = 0.7718 (analytic).
  const double pm = std::pow(1.25, -0.25) / std::tgamma(0.75);
  CHECK(jonswap_tm01_over_tp(1.0) == Approx(pm).epsilon(kTm01TrapezoidRel));
  const double r = jonswap_tm01_over_tp(3.3);
  CHECK(r > pm);
  CHECK(r == Approx(0.834).margin(kReportTm01OverTpAbs));  // Tm 14.0 s <-> Tp 16.8 s of report 8.1
}

TEST_CASE("wrapped-normal spreading: 15 headings converged against 41 (group maxima within 1 %)") {
  const Period& p = period("jul22");
  PredictionOptions coarse, fine;
  coarse.sampled_intervals = fine.sampled_intervals = 0;
  fine.spreading_headings = 41;
  const CampaignModel a(campaign(), test::source_path("hydro"), coarse), b(campaign(), test::source_path("hydro"), fine);
  const PeriodPrediction pa = a.predict(p, {}), pb = b.predict(p, {});
  double worst = 0;
  for (const auto& l : pa.lines) worst = std::max(worst, std::abs(l.max_mean_N / pb.find(l.id)->max_mean_N - 1.0));
  INFO("worst line difference " << worst);
  CHECK(worst < kSpreadingHeadingsRel);
}

TEST_CASE("simulated line records have the response spectra's variance; the sampling correction is bounded") {
  const Period& p = period("jul21");
  PredictionOptions o;
  o.sampled_intervals = 0;
  o.response.linearisation.maxima = response::ElementMaxima::gaussian_force;  // Gaussian records
  const CampaignModel m(campaign(), test::source_path("hydro"), o);
  const PeriodResponse r = m.respond(p, {});
  const Eigen::MatrixXd rec = simulate_line_records(r, 64, 0.5, 600.0, 7);
  int q = 0;
  double worst = 0;
  for (const auto& quantity : r.result.quantities) {
    if (quantity.quantity.kind != response::QuantityKind::line) continue;
    const Eigen::RowVectorXd x = rec.row(q).array() - quantity.quantity.mean;
    const double var = x.squaredNorm() / static_cast<double>(x.size());
    const double spectral = quantity.combined.std * quantity.combined.std;
    worst = std::max(worst, std::abs(var / spectral - 1.0));
    ++q;
  }
  // 64 x 600 s of a ~14 s process: the variance estimate's own scatter is a few per cent.
  INFO("worst relative variance difference " << worst);
  CHECK(worst < kRecordVarianceScatterRel);
  CHECK(q == 16);

  PredictionOptions with = o;
  with.sampled_intervals = 128;
  const CampaignModel mc(campaign(), test::source_path("hydro"), with);
  const PeriodPrediction spectral = m.predict(p, {}), sampled = mc.predict(p, {});
  for (const auto& l : spectral.lines) {
    const double k = sampled.find(l.id)->max_mean_N / l.max_mean_N;
    INFO("line " << l.id << " sampled / eq. 6.3 = " << k);
    CHECK(k > 0.8);
    CHECK(k < 1.05);
  }
}

TEST_CASE("element-law records: the line's law applied to the Gaussian distance (mean and variance)") {
  // With element-law maxima a record is T(x(t)), x Gaussian with mean x0 and std sigma_T / k.
  // Its mean and variance are then E[T(X)] and Var[T(X)] for X ~ N(x0, sigma_x^2): integrated
  // here by Simpson over +-8 sigma_x, independently of the record synthesis.
  const Period& p = period("jul21");
  PredictionOptions o;
  o.sampled_intervals = 0;
  const CampaignModel m(campaign(), test::source_path("hydro"), o);
  const PeriodResponse r = m.respond(p, {});
  REQUIRE(r.line_laws.size() == 16);
  const Eigen::MatrixXd rec = simulate_line_records(r, 64, 0.5, 600.0, 7);
  int q = 0;
  double worst_var = 0, worst_mean = 0, largest_shift = 0;
  for (const auto& quantity : r.result.quantities) {
    if (quantity.quantity.kind != response::QuantityKind::line) continue;
    const std::size_t line = static_cast<std::size_t>(quantity.quantity.index);
    const MooringLine& law = r.line_laws[line];
    const double x0 = r.result.equilibrium.lines[line].distance_m;
    const double sx = quantity.combined.std / r.result.equilibrium.lines[line].axial_stiffness_N_m;
    const int n = 4000;
    const double h = 16 * sx / n;
    double e1 = 0, e2 = 0;
    for (int i = 0; i <= n; ++i) {
      const double z = -8 + 16.0 * i / n;
      const double w = (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * h / 3 * std::exp(-0.5 * z * z) /
                       (std::sqrt(2 * units::pi) * sx);
      const double t = law.tension(x0 + z * sx);
      e1 += w * t;
      e2 += w * t * t;
    }
    const double var_law = e2 - e1 * e1;
    const Eigen::RowVectorXd row = rec.row(q);
    const double mean = row.mean(), var = (row.array() - mean).square().mean();
    worst_var = std::max(worst_var, std::abs(var / var_law - 1.0));
    worst_mean = std::max(worst_mean, std::abs(mean - e1) / std::sqrt(var_law));
    largest_shift = std::max(largest_shift, std::abs(e1 - quantity.quantity.mean) / std::sqrt(var_law));
    ++q;
  }
  INFO("worst relative variance difference " << worst_var << ", worst mean difference " << worst_mean
                                             << " std, largest E[T] - T0 " << largest_shift << " std");
  // As the Gaussian records above: the variance estimate's scatter is a few per cent; the mean of
  // 64 x 600 s with the slow drift (periods ~ 100 s) scatters by ~ sigma / sqrt(400) = 0.05 sigma:
  // bound 3 x that. Without the law the variance is 16.6 % off (measured), the mean 0.087 sigma.
  CHECK(worst_var < kRecordVarianceScatterRel);
  CHECK(worst_mean < kRecordMeanScatterStd);
  CHECK(q == 16);
}

#include "moorspec/validation/diagnosis.hpp"

TEST_CASE("validate refuses a campaign with fewer usable periods than a leave-one-out fit needs") {
  Campaign c = campaign();
  std::vector<Period> kept;
  for (const auto& p : c.periods)
    if (p.id == "jul21" || p.id == "jul22" || p.id == "dec01") kept.push_back(p);
  c.periods = kept;  // two usable periods (dec01 is wind-dominated: compared, not diagnosed)
  ValidationOptions o;
  o.prediction.sampled_intervals = 0;
  try {
    validate(c, test::source_path("hydro"), o);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("at least 3 usable periods") != std::string::npos);
  }
}
