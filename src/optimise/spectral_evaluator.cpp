// Precomputed hydrodynamics and the per-evaluation re-solve with a new mooring stiffness
// (spectral_evaluator.hpp). The linear algebra repeats response::compute_transfer (same scaling,
// same heading interpolation) so that both give the same transfer functions; the test compares them.
#include "moorspec/optimise/spectral_evaluator.hpp"
#include "core/format.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "moorspec/response/element_maxima.hpp"
#include "moorspec/response/equivalent_linearisation.hpp"

namespace moorspec::optimise {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

/// Frequency [rad/s] below which `q` of the sea state's m0 lies (trapezoid on a fine grid).
double energy_quantile(const waves::DirectionalSeaState& sea, double q, double lo, double hi) {
  const int n = 4000;
  std::vector<double> cum(n + 1, 0.0);
  double prev = sea.density_m2s_rad(lo);
  const double h = (hi - lo) / n;
  for (int i = 1; i <= n; ++i) {
    const double s = sea.density_m2s_rad(lo + i * h);
    cum[i] = cum[i - 1] + 0.5 * h * (prev + s);
    prev = s;
  }
  const double target = q * cum[n];
  for (int i = 1; i <= n; ++i)
    if (cum[i] >= target) {
      const double d = cum[i] - cum[i - 1];
      const double t = d > 0 ? (target - cum[i - 1]) / d : 0.0;
      return lo + (i - 1 + t) * h;
    }
  return hi;
}

}  // namespace

SpectralEvaluator::SpectralEvaluator(const Design& baseline, const BerthCondition& condition, const HydroDatabase& db,
                                     std::vector<DesignSeaState> seas, const EvaluatorOptions& options)
    : options_(options), condition_(condition), db_(response::prepare_headings(db)), seas_(std::move(seas)) {
  if (seas_.empty()) throw InputError("<optimisation>", "sea_states", "the set of design sea states is empty");
  if (!(options_.omega_step_rad_s > 0 && options_.omega_step_rad_s < 0.1))
    throw InputError("<optimisation>", "frequency_step_rad_s", "expected a step in (0, 0.1) rad/s");
  if (std::string why; !options_.linearisation.is_valid(&why))
    throw InputError("<optimisation>", "linearisation", "evaluator options: " + why);
  db_.validate();
  if (db_.excitation.empty()) throw ModelError("hydro database has no excitation (.3) for the response");
  double psum = 0;
  for (const auto& s : seas_) {
    if (!(s.probability >= 0) || !std::isfinite(s.probability))
      throw InputError("<optimisation>", "sea_states." + s.name + ".probability", "expected a probability >= 0");
    if (s.sea.components.empty())
      throw InputError("<optimisation>", "sea_states." + s.name, "sea state has no wave components");
    psum += s.probability;
  }
  if (!(psum > 0)) throw InputError("<optimisation>", "sea_states", "the probabilities sum to zero");
  for (auto& s : seas_) s.probability /= psum;

  // Baseline system: mass, hydrostatics, damping and transport (only K changes later).
  const MooringModel model(baseline, condition_);
  const Equilibrium eq = solve_equilibrium(model);
  system_ = response::make_motion_system(baseline, eq, db_, options_.system);

  // Fixed grid: the union of the energetic ranges inside the database range.
  const double lo_db = db_.omega_rad_s.front(), hi_db = db_.omega_rad_s.back();
  double lo = hi_db, hi = lo_db;
  for (const auto& s : seas_) {
    waves::require_energy_in_range(s.sea, lo_db, hi_db);
    lo = std::min(lo, energy_quantile(s.sea, options_.energy_tail, lo_db, hi_db));
    hi = std::max(hi, energy_quantile(s.sea, 1.0 - options_.energy_tail, lo_db, hi_db));
  }
  lo = std::max(lo, lo_db);
  hi = std::min(hi, hi_db);
  const int nf = std::max(3, static_cast<int>(std::ceil((hi - lo) / options_.omega_step_rad_s)) + 1);
  omega_ = Eigen::VectorXd::LinSpaced(nf, lo, hi);

  // Unique headings of all components; one excitation per heading.
  for (std::size_t s = 0; s < seas_.size(); ++s)
    for (const auto& c : seas_[s].sea.components) {
      int h = -1;
      for (std::size_t k = 0; k < headings_.size(); ++k)
        if (std::abs(headings_[k] - c.heading_rad) < 1e-12) h = static_cast<int>(k);
      if (h < 0) {
        h = static_cast<int>(headings_.size());
        headings_.push_back(c.heading_rad);
      }
      terms_.push_back({static_cast<int>(s), h});
    }
  // What the all-sea-states solve and each sea state's own solve cover.
  per_sea_.resize(seas_.size());
  for (std::size_t h = 0; h < headings_.size(); ++h) all_seas_.headings.push_back(static_cast<int>(h));
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const Term& term = terms_[t];
    all_seas_.terms.push_back({static_cast<int>(t), term.heading, term.sea});
    SolveSet& one = per_sea_[static_cast<std::size_t>(term.sea)];
    int column = -1;
    for (std::size_t k = 0; k < one.headings.size(); ++k)
      if (one.headings[k] == term.heading) column = static_cast<int>(k);
    if (column < 0) {
      column = static_cast<int>(one.headings.size());
      one.headings.push_back(term.heading);
    }
    one.terms.push_back({static_cast<int>(t), column, 0});
  }
  // Heading brackets exactly as response::compute_transfer (linear in complex H = linear in X).
  response::TransferTable bracket_table;
  bracket_table.heading_rad = db_.heading_rad;
  bracket_table.periodic = db_.headings_cover_circle();
  std::vector<FrequencyBracket> hb;
  for (double b : headings_) hb.push_back(bracket_table.heading_bracket(b));

  const Mat6 Tt = system_.transport.transpose();
  std::vector<Vec6c> x(db_.heading_count());
  Mat6 a, b;
  real_part_.resize(nf);
  imag_part_.resize(nf);
  excitation_.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const double w = omega_[f];
    response::radiation_at_cog(db_, system_.transport, w, a, b);
    real_part_[f] = -w * w * (system_.mass + a) + system_.hydrostatic_stiffness;
    imag_part_[f] = w * (b + system_.linear_damping);
    db_.excitation_all_headings(w, std::span<Vec6c>(x), options_.interpolation);
    excitation_[f].resize(6, static_cast<Eigen::Index>(headings_.size()));
    for (std::size_t h = 0; h < headings_.size(); ++h)
      excitation_[f].col(static_cast<Eigen::Index>(h)) =
          Tt * ((1.0 - hb[h].weight_upper) * x[hb[h].lower] + hb[h].weight_upper * x[hb[h].upper]);
  }
  // Spectral weights S_k(w_f) dw_f (trapezoid).
  weights_.resize(static_cast<Eigen::Index>(terms_.size()), nf);
  std::size_t t = 0;
  for (const auto& s : seas_)
    for (const auto& c : s.sea.components) {
      for (int f = 0; f < nf; ++f) {
        const double dw = (f == 0)        ? 0.5 * (omega_[1] - omega_[0])
                          : (f == nf - 1) ? 0.5 * (omega_[f] - omega_[f - 1])
                                          : 0.5 * (omega_[f + 1] - omega_[f - 1]);
        weights_(static_cast<Eigen::Index>(t), f) = c.spectrum->density_m2s_rad(omega_[f]) * dw;
      }
      ++t;
    }
}

std::pair<double, double> SpectralEvaluator::energy_band_rad_s(double fraction) const {
  const double tail = 0.5 * (1.0 - fraction);
  const double lo_db = db_.omega_rad_s.front(), hi_db = db_.omega_rad_s.back();
  double lo = hi_db, hi = lo_db;
  for (const auto& s : seas_) {
    lo = std::min(lo, energy_quantile(s.sea, tail, lo_db, hi_db));
    hi = std::max(hi, energy_quantile(s.sea, 1.0 - tail, lo_db, hi_db));
  }
  return {lo, hi};
}

void SpectralEvaluator::solve_moments(const Mat6& k, const Eigen::MatrixXd& rows,
                                      std::vector<statistics::SpectralMoments>& moments) const {
  solve(k, rows, all_seas_, seas_.size(), moments);
}

void SpectralEvaluator::solve_sea_moments(const Mat6& k, const Eigen::MatrixXd& rows, std::size_t sea,
                                          std::vector<statistics::SpectralMoments>& moments) const {
  if (sea >= seas_.size())
    throw ModelError("SpectralEvaluator::solve_sea_moments: sea state " + std::to_string(sea) + " of " +
                     std::to_string(seas_.size()));
  solve(k, rows, per_sea_[sea], 1, moments);
}

void SpectralEvaluator::solve(const Mat6& k, const Eigen::MatrixXd& rows, const SolveSet& set, std::size_t slots,
                              std::vector<statistics::SpectralMoments>& moments) const {
  const Eigen::Index nq = rows.rows(), nh = static_cast<Eigen::Index>(set.headings.size());
  const Eigen::Index nh_all = static_cast<Eigen::Index>(headings_.size());
  moments.assign(slots * static_cast<std::size_t>(nq), statistics::SpectralMoments{});
  // Buffers sized for every heading; a one-sea-state solve uses their first columns.
  rhs_.resize(6, nh_all);
  sol_.resize(6, nh_all);
  out_.resize(nq, nh_all);
  rows_c_ = rows.cast<Complex>();
  Eigen::PartialPivLU<Mat6c> lu(6);
  Mat6c z;
  for (Eigen::Index f = 0; f < omega_.size(); ++f) {
    const double w = omega_[f];
    const Mat6 re = real_part_[static_cast<std::size_t>(f)] + k;
    const Mat6& im = imag_part_[static_cast<std::size_t>(f)];
    Vec6 d;  // symmetric scaling D Z D as in response::compute_transfer
    for (int i = 0; i < 6; ++i) {
      const double m = std::max(std::hypot(re(i, i), im(i, i)),
                                1e-300 + std::max(re.row(i).cwiseAbs().maxCoeff(), im.row(i).cwiseAbs().maxCoeff()));
      d[i] = 1.0 / std::sqrt(m);
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) z(i, j) = Complex(re(i, j), im(i, j)) * (d[i] * d[j]);
    lu.compute(z);
    const double rc = lu.rcond();
    if (!(rc >= options_.min_rcond) || !z.allFinite())
      throw ModelError("equation of motion is singular at " + num(w, 6) + " rad/s (period " + num(kTwoPi / w, 5) +
                       " s): reciprocal condition " + num(rc, 3));
    const auto& x = excitation_[static_cast<std::size_t>(f)];
    for (Eigen::Index c = 0; c < nh; ++c)
      rhs_.col(c) = d.cast<Complex>().asDiagonal() * x.col(set.headings[static_cast<std::size_t>(c)]);
    sol_.leftCols(nh).noalias() = lu.solve(rhs_.leftCols(nh));
    sol_.leftCols(nh) = d.cast<Complex>().asDiagonal() * sol_.leftCols(nh);
    out_.leftCols(nh).noalias() = rows_c_ * sol_.leftCols(nh);
    const double w2 = w * w, w4 = w2 * w2;
    for (const SolveTerm& t : set.terms) {
      const double wt = weights_(t.term, f);
      if (wt == 0.0) continue;
      statistics::SpectralMoments* m = &moments[static_cast<std::size_t>(t.slot) * static_cast<std::size_t>(nq)];
      const Complex* h = out_.col(t.column).data();
      for (Eigen::Index q = 0; q < nq; ++q) {
        const double s = wt * std::norm(h[q]);
        m[q].m0 += s;
        m[q].m1 += w * s;
        m[q].m2 += w2 * s;
        m[q].m4 += w4 * s;
      }
    }
  }
}

response::NaturalModes SpectralEvaluator::natural_modes(const Mat6& k) const {
  response::MotionSystem s = system_;
  s.mooring_stiffness = k;
  return response::natural_modes(db_, s);
}

MooringEvaluation SpectralEvaluator::evaluate(const Design& design) const {
  MooringEvaluation e;
  MooringModel model(design, condition_);
  e.equilibrium = solve_equilibrium(model);
  e.modes = natural_modes(e.equilibrium.mooring_stiffness);
  const std::vector<response::NamedPoint> points{response::manifold_point(design, e.equilibrium.loading)};
  e.quantities = response::standard_quantities(design, e.equilibrium, points);
  for (std::size_t q = 0; q < e.quantities.size(); ++q) {
    if (e.quantities[q].name == "manifold.x") e.manifold_x = static_cast<int>(q);
    if (e.quantities[q].name == "manifold.y") e.manifold_y = static_cast<int>(q);
  }
  for (const auto& l : design.lines) e.line_wll_N.push_back(l.working_load_limit_N());
  for (const auto& f : design.jetty.fenders)
    e.fender_rated_reaction_N.push_back(f.type ? f.type->rated_reaction_N * f.units : 0.0);

  const response::LinearisationOptions& lin = options_.linearisation;
  const bool equivalent = lin.method == response::MooringLinearisation::equivalent;
  response::LinearisationReport tangent_report;
  tangent_report.method = lin.method;
  tangent_report.maxima = lin.maxima;
  for (const LineState& l : e.equilibrium.lines) tangent_report.line_tangent_stiffness_N_m.push_back(l.axial_stiffness_N_m);
  for (const FenderState& f : e.equilibrium.fenders) tangent_report.fender_tangent_stiffness_N_m.push_back(f.stiffness_N_m);

  // Pass 0, the tangent linearisation at the static mean: one solve for every sea state.
  const Eigen::MatrixXd rows0 = evaluation_rows(e);
  std::vector<statistics::SpectralMoments> m;
  solve_moments(e.equilibrium.mooring_stiffness, rows0, m);
  const std::size_t n_rows = static_cast<std::size_t>(rows0.rows());
  if (!equivalent) {
    for (std::size_t s = 0; s < seas_.size(); ++s) {
      e.stats.push_back(sea_statistics(design, e, m, s));
      e.linearisation.push_back(tangent_report);
    }
    return e;
  }

  // Equivalent linearisation, per sea state as response::analyse (docs/linearisation.md §7): the
  // element stds of the pass's response against the ones it was linearised with, the shared
  // fixed-point rule, the statics with the expected laws from the previous state. First order
  // only: the stds are the wave-frequency ones (analyse with low_frequency = false gives the same).
  const std::size_t nq = e.quantities.size();
  const std::size_t n_lines = e.equilibrium.lines.size(), n_elements = n_lines + e.equilibrium.fenders.size();
  std::vector<statistics::SpectralMoments> ms;
  std::vector<double> response_std(n_elements);
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(n_rows), 6);
  for (std::size_t s = 0; s < seas_.size(); ++s) {
    ms.assign(m.begin() + static_cast<std::ptrdiff_t>(s * n_rows), m.begin() + static_cast<std::ptrdiff_t>((s + 1) * n_rows));
    ElementMotionStd used;
    used.expected_forces = lin.mean_offset_shift;
    used.tabulated_line_laws = lin.tabulated_line_laws;
    used.line_distance_m.assign(n_lines, 0.0);
    used.fender_deflection_m.assign(n_elements - n_lines, 0.0);
    model.set_element_std(used);
    Equilibrium eq = e.equilibrium;
    std::vector<response::Quantity> quantities = e.quantities;
    response::LinearisationReport report = tangent_report;
    for (int pass = 0;; ++pass) {
      for (std::size_t el = 0; el < n_elements; ++el) response_std[el] = std::sqrt(std::max(0.0, ms[nq + el].m0));
      if (response::equivalent_linearisation_pass(lin, pass, response_std, used, report)) break;
      model.set_element_std(used);
      eq = solve_equilibrium(model, StaticOptions{}, &eq.state);
      quantities = response::standard_quantities(design, eq, points);
      rows.topRows(static_cast<Eigen::Index>(nq)) = response::quantity_rows(quantities);
      rows.bottomRows(static_cast<Eigen::Index>(n_elements)) = response::element_coordinate_rows(eq);
      solve_sea_moments(eq.mooring_stiffness, rows, s, ms);
    }
    if (!report.converged)
      e.warnings.push_back(response::equivalent_linearisation_not_converged(lin, report, "sea state " + seas_[s].name));
    e.stats.push_back(statistics_of(design, eq, quantities, ms.data(), true, model.line_law_tables()));
    e.linearisation.push_back(std::move(report));
    e.sea_equilibria.push_back(std::move(eq));
  }
  return e;
}

Eigen::MatrixXd SpectralEvaluator::evaluation_rows(const MooringEvaluation& e) const {
  // The element coordinates ride along as extra rows when their maxima go through the laws or
  // their stds drive the equivalent linearisation.
  const bool element_rows = options_.linearisation.maxima == response::ElementMaxima::element_law ||
                            options_.linearisation.method == response::MooringLinearisation::equivalent;
  const Eigen::Index nq = static_cast<Eigen::Index>(e.quantities.size());
  const Eigen::Index ne = element_rows ? static_cast<Eigen::Index>(e.equilibrium.lines.size() + e.equilibrium.fenders.size()) : 0;
  Eigen::MatrixXd rows(nq + ne, 6);
  rows.topRows(nq) = response::quantity_rows(e.quantities);
  if (element_rows) rows.bottomRows(ne) = response::element_coordinate_rows(e.equilibrium);
  return rows;
}

std::vector<QuantitySeaStatistics> SpectralEvaluator::sea_statistics(const Design& design, const MooringEvaluation& e,
                                                                     const std::vector<statistics::SpectralMoments>& m,
                                                                     std::size_t sea) const {
  const bool element_rows = options_.linearisation.maxima == response::ElementMaxima::element_law ||
                            options_.linearisation.method == response::MooringLinearisation::equivalent;
  const std::size_t n_rows =
      e.quantities.size() + (element_rows ? e.equilibrium.lines.size() + e.equilibrium.fenders.size() : 0);
  if (sea >= seas_.size() || m.size() != seas_.size() * n_rows)
    throw ModelError("SpectralEvaluator::sea_statistics: " + std::to_string(m.size()) + " moments for " +
                     std::to_string(seas_.size()) + " sea states x " + std::to_string(n_rows) + " rows (sea state " +
                     std::to_string(sea) + ")");
  return statistics_of(design, e.equilibrium, e.quantities, &m[sea * n_rows], element_rows);
}

std::vector<QuantitySeaStatistics> SpectralEvaluator::statistics_of(const Design& design, const Equilibrium& equilibrium,
                                                                    const std::vector<response::Quantity>& quantities,
                                                                    const statistics::SpectralMoments* ms,
                                                                    bool element_rows,
                                                                    const std::vector<LineLawTable>* line_laws) const {
  const bool element_law = options_.linearisation.maxima == response::ElementMaxima::element_law;
  const std::size_t nq = quantities.size(), n_lines = equilibrium.lines.size();
  if (element_law && !element_rows) throw ModelError("SpectralEvaluator: element-law maxima without the element rows");
  std::vector<QuantitySeaStatistics> out(nq);
  for (std::size_t q = 0; q < nq; ++q) {
    const response::Quantity& quantity = quantities[q];
    response::QuantityStatistics st = response::quantity_statistics(ms[q], quantity.mean, options_.statistics);
    const bool line = quantity.kind == response::QuantityKind::line;
    if (element_law && (line || quantity.kind == response::QuantityKind::fender)) {
      // Lines and fenders as response::analyse: eq. 6.3-6.5 on the coordinate, through the law
      // (the element's own law; the equilibrium gives the mean and the slope of the linearisation).
      const std::size_t element = static_cast<std::size_t>(quantity.index) + (line ? 0 : n_lines);
      response::apply_element_law_maxima(design.lines, design.jetty.fenders, equilibrium, element, ms[nq + element],
                                         options_.statistics, st, 0.0, {line_laws});
    }
    out[q] = {st.mean, st.std, st.significant, st.tz_s, st.mean_max_interval, st.max_duration};
  }
  return out;
}

}  // namespace moorspec::optimise
