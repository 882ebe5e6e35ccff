// Spectral response solver: the linear system about the CoG, transfer functions (one LU per
// frequency, all headings as right-hand sides), response spectra summed over directional
// components, statistics (report eq. 6.3-6.5, 8.7), and the end-to-end analysis. Physics and
// verification: docs/response.md.
#include "moorspec/response/response.hpp"
#include "core/format.hpp"

#include "moorspec/response/equivalent_linearisation.hpp"
#include "moorspec/response/element_maxima.hpp"
#include "response/system_contributions.hpp"
#include "moorspec/core/option_check.hpp"
#include "moorspec/mooring/mode_labels.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "moorspec/waves/dispersion.hpp"

namespace moorspec::response {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

std::string db_label(const HydroDatabase& db) { return db.source.empty() ? "hydro database" : db.source; }

double wrap_2pi(double beta) {
  double b = std::fmod(beta, kTwoPi);
  if (b < 0) b += kTwoPi;
  if (b >= kTwoPi) b -= kTwoPi;
  return b;
}

double relative_difference(double a, double b) {
  const double s = std::max(std::abs(a), std::abs(b));
  return s > 0 ? std::abs(a - b) / s : 0.0;
}

Mat6 congruent(const Mat6& T, const Mat6& m) { return T.transpose() * m * T; }

}  // namespace

// --- transport ---------------------------------------------------------------------------------

Mat6 rigid_body_transport(const Vec3& r) {
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(0, 3) = skew(r);  // u_O = u_G + theta x (O - G) = u_G + r x theta
  return t;
}

Eigen::Matrix<double, 3, 6> point_translation_rows(const Vec3& p) {
  Eigen::Matrix<double, 3, 6> rows;
  rows.leftCols<3>() = Mat3::Identity();
  rows.rightCols<3>() = -skew(p);  // theta x p = -p x theta
  return rows;
}

// --- the linear system -------------------------------------------------------------------------

namespace {

Vec3 design_cog_from_origin(const LoadingCondition& c, const SystemOptions& o) {
  return Vec3(c.lcg_m, 0.0, c.kg_m - c.draft_m) - o.database_origin_from_midship_waterline_m;
}

double database_displacement_kg(const HydroDatabase& db) {
  if (db.mass_matrix) return (*db.mass_matrix)(0, 0);
  if (db.displaced_volume_m3) return db.rho_kg_m3 * *db.displaced_volume_m3;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

MotionSystem make_motion_system(const Design& design, const Equilibrium& eq, const HydroDatabase& db,
                                const SystemOptions& options) {
  require_valid(options, "response::make_motion_system options");
  MotionSystem s;
  const LoadingCondition& c = eq.loading;
  s.cog_from_database_origin_m = design_cog_from_origin(c, options);
  s.transport = rigid_body_transport(s.cog_from_database_origin_m);
  const Mat6& T = s.transport;

  // Mass: design loading condition (diagonal about the CoG) or the database's (transported).
  const double m_db = database_displacement_kg(db);
  if (options.mass_from_database) {
    if (!db.mass_matrix) throw ModelError(ModelErrorCode::missing_data, db_label(db) + ": mass_from_database needs a mass matrix (.frc)");
    s.mass = congruent(T, *db.mass_matrix);
  } else {
    s.mass = eq.mass;
  }
  if (std::isfinite(m_db) && relative_difference(m_db, c.displacement_kg) > options.mass_tolerance)
    s.warnings.push_back(warning("database_displacement_mismatch", "database",
                                 "database displacement " + num(m_db / 1000.0, 6) + " t differs from the design's " +
                                     num(c.displacement_kg / 1000.0, 6) + " t at " + num(eq.condition.loading_pct, 3) +
                                     " % loading by " + num(100 * relative_difference(m_db, c.displacement_kg), 3) +
                                     " %; mass from the " + (options.mass_from_database ? "database" : "design"),
                                 relative_difference(m_db, c.displacement_kg), options.mass_tolerance, "-"));
  if (db.centre_of_gravity_m) {
    const double d = (*db.centre_of_gravity_m - s.cog_from_database_origin_m).norm();
    if (d > options.cog_tolerance_m)
      s.warnings.push_back(warning("database_cog_mismatch", "database",
                                   "database CoG (" + num((*db.centre_of_gravity_m)[0]) + ", " +
                                       num((*db.centre_of_gravity_m)[1]) + ", " + num((*db.centre_of_gravity_m)[2]) +
                                       ") m differs from the design's (" + num(s.cog_from_database_origin_m[0]) +
                                       ", 0, " + num(s.cog_from_database_origin_m[2]) + ") m by " + num(d, 3) +
                                       " m; A, B, X transported to the design's CoG",
                                   d, options.cog_tolerance_m, "m"));
  }

  // Hydrostatics.
  const Mat6 c_design = eq.hydrostatic_stiffness;
  Mat6 c_db = Mat6::Zero();
  if (db.has_hydrostatics) c_db = congruent(T, db.hydrostatic_stiffness);
  if (options.hydrostatics == HydrostaticsSource::database) {
    if (!db.has_hydrostatics) throw ModelError(ModelErrorCode::missing_data, db_label(db) + ": hydrostatics from the database needs a .hst");
    s.hydrostatic_stiffness = c_db;
    s.hydrostatics_source = "database (.hst, transported to the CoG)";
  } else {
    s.hydrostatic_stiffness = c_design;
    s.hydrostatics_source = "design loading condition (statics)";
  }
  if (db.has_hydrostatics) {
    const char* names[3] = {"C33", "C44", "C55"};
    for (int i = 2; i < 5; ++i) {
      const double d = relative_difference(c_db(i, i), c_design(i, i));
      if (d > options.hydrostatics_tolerance)
        s.warnings.push_back(warning("hydrostatics_mismatch", names[i - 2],
                                     std::string("hydrostatics: database ") + names[i - 2] + " = " +
                                         num(c_db(i, i), 4) + " vs design " + num(c_design(i, i), 4) +
                                         " (SI, about the CoG) differ by " + num(100 * d, 3) + " %; using the " +
                                         (options.hydrostatics == HydrostaticsSource::database ? "database" : "design"),
                                     d, options.hydrostatics_tolerance, "-"));
    }
  }

  s.mooring_stiffness = eq.mooring_stiffness;
  s.linear_damping = Mat6(design.viscous_damping.asDiagonal());
  if (options.include_database_external_damping && db.external_damping)
    s.linear_damping += congruent(T, *db.external_damping);
  if (options.include_database_external_stiffness && db.external_stiffness)
    s.hydrostatic_stiffness += congruent(T, *db.external_stiffness);
  return s;
}

MotionSystem database_motion_system(const HydroDatabase& db, const Mat6& mooring) {
  if (!db.mass_matrix) throw ModelError(ModelErrorCode::missing_data, db_label(db) + ": no mass matrix (.frc)");
  if (!db.centre_of_gravity_m) throw ModelError(ModelErrorCode::missing_data, db_label(db) + ": no centre of gravity (.frc/sidecar)");
  MotionSystem s;
  s.cog_from_database_origin_m = *db.centre_of_gravity_m;
  s.transport = rigid_body_transport(s.cog_from_database_origin_m);
  s.mass = congruent(s.transport, *db.mass_matrix);
  s.hydrostatic_stiffness = congruent(s.transport, db.hydrostatic_stiffness);
  if (db.external_stiffness) s.hydrostatic_stiffness += congruent(s.transport, *db.external_stiffness);
  if (db.external_damping) s.linear_damping = congruent(s.transport, *db.external_damping);
  s.mooring_stiffness = mooring;
  s.hydrostatics_source = "database (.hst, transported to the CoG)";
  return s;
}

void radiation_at_cog(const HydroDatabase& db, const Mat6& T, double w, Mat6& a, Mat6& b) {
  const double lo = db.omega_rad_s.front(), hi = db.omega_rad_s.back();
  if (w >= lo && w <= hi) {
    const FrequencyBracket fb = db.bracket(w);
    const double t = fb.weight_upper;
    a = (1 - t) * db.added_mass[fb.lower] + t * db.added_mass[fb.upper];
    b = (1 - t) * db.radiation_damping[fb.lower] + t * db.radiation_damping[fb.upper];
  } else if (w < lo) {
    const double t = std::max(0.0, w / lo);
    const Mat6& a_lo = db.added_mass.front();
    if (db.added_mass_zero_frequency) {
      a = (1 - t) * *db.added_mass_zero_frequency + t * a_lo;
      if (!db.zero_frequency_is_true_limit)  // heave, roll, pitch rows are not the limit: hold
        for (int i : {2, 3, 4})
          for (int j = 0; j < 6; ++j) a(i, j) = a(j, i) = a_lo(i, j);
    } else {
      a = a_lo;
    }
    b = t * db.radiation_damping.front();  // B -> 0 as w -> 0
  } else {
    const Mat6& a_hi = db.added_mass.back();
    if (db.added_mass_infinite_frequency) {
      const double t = hi / w;
      a = t * a_hi + (1 - t) * *db.added_mass_infinite_frequency;
    } else {
      a = a_hi;
    }
    b = db.radiation_damping.back();
  }
  a = congruent(T, a);
  b = congruent(T, b);
}

namespace {

/// Eigenmodes of (M + A) x'' + K x = 0: omega^2 and shapes, unlabelled.
struct Eigenmodes {
  Vec6 omega2 = Vec6::Zero();
  Mat6 shape = Mat6::Zero();  ///< columns
};

Eigenmodes eigenmodes(const Mat6& inertia, const Mat6& stiffness) {
  const Eigen::GeneralizedEigenSolver<Mat6> ges(stiffness, inertia);
  Eigenmodes e;
  for (int k = 0; k < 6; ++k) {
    e.omega2[k] = ges.eigenvalues()[k].real();
    Vec6 v = ges.eigenvectors().col(k).real();
    const double n = v.norm();
    e.shape.col(k) = n > 0 ? Vec6(v / n) : v;
  }
  return e;
}

/// One-to-one matching of labelled shapes (rows) to modes (columns) with the largest total MAC
/// (all 720 permutations).
std::array<int, 6> match_shapes(const Mat6& macs) {
  std::array<int, 6> perm = {0, 1, 2, 3, 4, 5}, best = perm;  // perm[label] = mode
  double best_score = -1;
  do {
    double score = 0;
    for (int d = 0; d < 6; ++d) score += macs(d, perm[d]);
    if (score > best_score + 1e-12) {
      best_score = score;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

/// Modal assurance criterion between two shapes with the inertia as the metric [-].
double mac(const Mat6& inertia, const Vec6& a, const Vec6& b) {
  const double ab = a.dot(inertia * b), aa = a.dot(inertia * a), bb = b.dot(inertia * b);
  return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
}

}  // namespace

NaturalModes natural_modes(const HydroDatabase& db, const MotionSystem& s) {
  NaturalModes out;
  const Mat6 k = s.stiffness();
  // Start from the lowest tabulated frequency's added mass. Per mode a fixed point on A(2 pi/T),
  // each mode followed by its shape (one-to-one largest MAC with the previous iterates), never by
  // a label: re-labelling every eigen-analysis made a period jump where two coupled modes traded
  // labels between iterations. The labels are given once, at the end, to the converged modes.
  Mat6 a, b;
  radiation_at_cog(db, s.transport, db.omega_rad_s.front(), a, b);
  const Eigenmodes e0 = eigenmodes(s.mass + a, k);
  Vec6 omega2 = e0.omega2;
  Mat6 shape = e0.shape;
  for (int it = 0; it < 40; ++it) {
    double change = 0.0;
    for (int d = 0; d < 6; ++d) {
      if (!(omega2[d] > 0)) continue;
      radiation_at_cog(db, s.transport, std::sqrt(omega2[d]), a, b);
      const Mat6 inertia = s.mass + a;
      const Eigenmodes e = eigenmodes(inertia, k);
      Mat6 macs;
      for (int l = 0; l < 6; ++l)
        for (int m = 0; m < 6; ++m) macs(l, m) = mac(inertia, shape.col(l), e.shape.col(m));
      const int best = match_shapes(macs)[d];
      const double w2 = e.omega2[best];
      if (w2 > 0) change = std::max(change, std::abs(std::sqrt(w2 / omega2[d]) - 1.0));
      omega2[d] = w2;
      Vec6 v = e.shape.col(best);
      if (v.dot(inertia * shape.col(d)) < 0) v = -v;  // keep the sign for the next MAC
      shape.col(d) = v;
    }
    if (change < 1e-7) break;
  }
  // Labels from the converged modes' kinetic-energy fractions, each with its own M + A(2 pi/T).
  Mat6 fractions;
  for (int m = 0; m < 6; ++m) {
    if (omega2[m] > 0) radiation_at_cog(db, s.transport, std::sqrt(omega2[m]), a, b);
    fractions.col(m) = mode_energy_fractions(s.mass + a, shape.col(m));
  }
  const std::array<int, 6> label = label_modes(fractions);  // mooring/mode_labels.hpp
  for (int i = 0; i < 6; ++i) {
    const int m = label[i];
    if (!(omega2[m] > 0)) {
      out.notes.push_back(std::string(kModeNames[i]) + " has no restoring stiffness");
      continue;
    }
    out.period_s[i] = kTwoPi / std::sqrt(omega2[m]);
    const double w = std::sqrt(omega2[m]);
    radiation_at_cog(db, s.transport, w, a, b);
    const double inertia = s.mass(i, i) + a(i, i);
    out.damping_ratio[i] = (b(i, i) + s.linear_damping(i, i)) / (2.0 * w * inertia);
    // Shape scaled to 1 in its largest-energy degree of freedom (m or rad per unit of it).
    Vec6 v = shape.col(m);
    out.energy_fraction.col(i) = fractions.col(m);
    Eigen::Index dom = 0;
    out.energy_fraction.col(i).maxCoeff(&dom);
    if (v[dom] != 0) v /= v[dom];
    out.shape.col(i) = v;
  }
  return out;
}

// --- quantities --------------------------------------------------------------------------------

NamedPoint manifold_point(const Design& design, const LoadingCondition& c) {
  // Manifold on the centreline at main-deck level (depth above keel), forward of midship.
  return {"manifold", Vec3(design.ship.manifold_from_midship_m - c.lcg_m, 0.0, design.ship.depth_m - c.kg_m)};
}

void horizontal_maximum_bounds(double std_x, double tz_x, double max_x, double std_y, double tz_y, double max_y,
                               double duration_s, double* lower, double* upper) {
  *lower = std::max(max_x, max_y);
  // E[X^2] of the largest of 2N Rayleigh amplitudes (both signs of N = duration / Tz cycles), eq. 6.3.
  auto second_moment = [&](double sigma, double tz) {
    if (!(sigma > 0) || !(tz > 0)) return 0.0;
    double mean = 0, std = 0;
    maxima_moments(sigma, 2.0 * duration_s / tz, mean, std);
    return mean * mean + std * std;
  };
  *upper = std::max(*lower, std::sqrt(second_moment(std_x, tz_x) + second_moment(std_y, tz_y)));
}

std::vector<NamedPoint> design_points(const Design& design, const LoadingCondition& c) {
  std::vector<NamedPoint> out;
  out.reserve(design.ship.points.size());
  for (const ShipPoint& p : design.ship.points)
    out.push_back({p.name, Vec3(p.x_from_midship_m - c.lcg_m, p.y_from_centreline_m, p.z_above_keel_m - c.kg_m)});
  return out;
}

std::vector<NamedPoint> reported_points(const Design& design, const LoadingCondition& c) {
  std::vector<NamedPoint> out = design_points(design, c);
  out.insert(out.begin(), manifold_point(design, c));
  return out;
}

std::vector<Quantity> standard_quantities(const Design& design, const Equilibrium& eq,
                                          const std::vector<NamedPoint>& points) {
  std::vector<Quantity> q;
  for (int i = 0; i < 6; ++i) {
    Quantity m;
    m.kind = QuantityKind::motion;
    m.name = kModeNames[i];
    m.unit = i < 3 ? "m" : "rad";
    m.row(i) = 1.0;
    m.mean = eq.displacement[i];
    m.index = i;
    q.push_back(m);
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto rows = point_translation_rows(points[p].from_cog_m);
    const char* axis[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      Quantity m;
      m.kind = QuantityKind::point;
      m.name = points[p].name + "." + axis[k];
      m.unit = "m";
      m.row = rows.row(k);
      m.mean = 0.0;
      m.index = static_cast<int>(p);
      q.push_back(m);
    }
  }
  for (std::size_t i = 0; i < eq.lines.size(); ++i) {
    Quantity m;
    m.kind = QuantityKind::line;
    m.name = "line " + std::to_string(eq.lines[i].id);
    m.unit = "N";
    m.row = eq.lines[i].tension_jacobian.transpose();
    m.mean = eq.lines[i].tension_N;
    m.index = static_cast<int>(i);
    m.mbl_N = i < design.lines.size() ? design.lines[i].mbl_N() : 0.0;
    if (i < design.lines.size()) {
      const LineSegment* governing = nullptr;
      m.limit_N = design.lines[i].working_load_limit_N(&governing);
      if (governing) {
        const WorkingLoadLimit wll = working_load_limit(governing->type->material);
        m.limit_source = "working load limit of its " + governing->type->name + " (" + wll.material + ") segment, " +
                         num(100.0 * wll.fraction_of_mbl, 3) + " % MBL (" + wll.source + ")";
      }
    }
    q.push_back(m);
  }
  for (std::size_t i = 0; i < eq.fenders.size(); ++i) {
    Quantity m;
    m.kind = QuantityKind::fender;
    m.name = "fender " + eq.fenders[i].id;
    m.unit = "N";
    m.row = eq.fenders[i].in_contact || eq.fenders[i].stiffness_N_m > 0  // equivalent: k_eq > 0 out of contact
                ? Eigen::Matrix<double, 1, 6>(eq.fenders[i].force_jacobian.transpose())
                                     : Eigen::Matrix<double, 1, 6>::Zero();
    m.mean = eq.fenders[i].force_N;
    m.index = static_cast<int>(i);
    if (i < design.jetty.fenders.size()) {
      const Fender& f = design.jetty.fenders[i];
      m.limit_N = f.units * f.type->rated_reaction_N;
      m.rated_deflection_m = f.type->rated_deflection_m;
      m.limit_source = f.type->rating_source;
    }
    m.stiffness_N_m = eq.fenders[i].stiffness_N_m;
    q.push_back(m);
  }
  return q;
}

Eigen::MatrixXd quantity_rows(const std::vector<Quantity>& quantities) {
  Eigen::MatrixXd l(static_cast<Eigen::Index>(quantities.size()), 6);
  for (std::size_t i = 0; i < quantities.size(); ++i) l.row(static_cast<Eigen::Index>(i)) = quantities[i].row;
  return l;
}

// --- transfer functions ------------------------------------------------------------------------

Eigen::VectorXd snap_to_range(const Eigen::VectorXd& omega, double lo, double hi) {
  const double tol = 1e-12 * std::max(std::abs(lo), std::abs(hi));
  Eigen::VectorXd out = omega;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    if (out[i] < lo && out[i] >= lo - tol) out[i] = lo;
    if (out[i] > hi && out[i] <= hi + tol) out[i] = hi;
  }
  return out;
}

HydroDatabase prepare_headings(const HydroDatabase& db) {
  if (db.heading_count() == 0) throw ModelError(ModelErrorCode::missing_data, db_label(db) + ": no headings");
  if (!db.headings_cover_circle() && db.port_starboard_symmetric) return complete_headings_by_symmetry(db);
  return db;
}

FrequencyBracket TransferTable::heading_bracket(double beta) const {
  const std::size_t n = heading_rad.size();
  if (n == 0) throw ModelError("transfer table has no headings");
  const double b = wrap_2pi(beta);
  constexpr double tol = 1e-7;
  auto angle_gap = [](double a, double c) {
    double d = std::abs(a - c);
    return std::min(d, kTwoPi - d);
  };
  for (std::size_t k = 0; k < n; ++k)
    if (angle_gap(b, heading_rad[k]) < tol) return {k, k, 0.0};
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (b > heading_rad[k] && b < heading_rad[k + 1])
      return {k, k + 1, (b - heading_rad[k]) / (heading_rad[k + 1] - heading_rad[k])};
  if (periodic && n > 1) {
    const double lo = heading_rad.back(), hi = heading_rad.front() + kTwoPi;
    const double bb = b < heading_rad.front() ? b + kTwoPi : b;
    return {n - 1, 0, (bb - lo) / (hi - lo)};
  }
  throw ModelError(ModelErrorCode::outside_database, "wave heading " + num(units::to_deg(b), 5) + " deg is not covered by the database headings " +
                   num(units::to_deg(heading_rad.front()), 5) + ".." + num(units::to_deg(heading_rad.back()), 5) +
                   " deg (missing headings; the hull is not declared port/starboard symmetric)");
}

TransferTable compute_transfer(const HydroDatabase& db_in, const MotionSystem& s, const Eigen::VectorXd& omega_in,
                               const Eigen::MatrixXd& rows, const TransferOptions& options) {
  require_valid(options, "response::compute_transfer options");
  if (rows.cols() != 6) throw ModelError("compute_transfer: quantity rows must have 6 columns");
  if (db_in.excitation.empty()) throw ModelError(ModelErrorCode::missing_data, db_label(db_in) + ": no excitation (.3) for the response");
  const HydroDatabase db = prepare_headings(db_in);
  TransferTable t;
  t.heading_rad = db.heading_rad;
  t.periodic = db.headings_cover_circle();
  const std::size_t nh = db.heading_count();
  const Eigen::Index nf = omega_in.size(), nq = rows.rows();
  const double lo = db.omega_rad_s.front(), hi = db.omega_rad_s.back();
  // A grid computed to end at the database's end points may miss them by a few ulps (issue 15:
  // lo + (hi - lo) * n / n > hi): such frequencies are the end points; only a real excursion is
  // an error.
  t.omega_rad_s = snap_to_range(omega_in, lo, hi);
  const Eigen::VectorXd& omega = t.omega_rad_s;
  for (Eigen::Index f = 0; f < nf; ++f)
    if (!(omega[f] >= lo && omega[f] <= hi))
      throw ModelError(ModelErrorCode::outside_database, "response frequency " + num(omega[f], 6) + " rad/s (period " + num(kTwoPi / omega[f], 5) +
                       " s) is outside the database range " + num(lo, 6) + ".." + num(hi, 6) + " rad/s of " +
                       db_label(db));
  t.motion.assign(static_cast<std::size_t>(nf) * nh, Vec6c::Zero());
  t.output.resize(nq, nf * static_cast<Eigen::Index>(nh));

  // Buffers reused across frequencies: nothing below allocates per frequency.
  const Mat6& T = s.transport;
  const Mat6 Tt = T.transpose();
  const Mat6 k = s.stiffness();
  const Eigen::MatrixXcd lc = rows.cast<Complex>();
  std::vector<Vec6c> x(nh);
  Eigen::Matrix<Complex, 6, Eigen::Dynamic> rhs(6, static_cast<Eigen::Index>(nh)), sol(6, static_cast<Eigen::Index>(nh));
  Eigen::PartialPivLU<Mat6c> lu(6);
  Mat6 a, b;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double w = omega[f];
    radiation_at_cog(db, T, w, a, b);
    const Mat6 re = -w * w * (s.mass + a) + k;
    const Mat6 im = w * (b + s.linear_damping);
    // Symmetric diagonal scaling D Z D (translations vs rotations differ by ~1e4 in magnitude) so
    // the pivoting and the condition estimate see a balanced matrix.
    Vec6 d;
    for (int i = 0; i < 6; ++i) {
      const double m = std::max(std::hypot(re(i, i), im(i, i)),
                                1e-300 + std::max(re.row(i).cwiseAbs().maxCoeff(), im.row(i).cwiseAbs().maxCoeff()));
      d[i] = 1.0 / std::sqrt(m);
    }
    Mat6c z;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) z(i, j) = Complex(re(i, j), im(i, j)) * (d[i] * d[j]);
    lu.compute(z);
    const double rc = lu.rcond();
    if (!(rc >= options.min_rcond) || !z.allFinite())
      throw ModelError(ModelErrorCode::singular_system, "equation of motion is singular at " + num(w, 6) + " rad/s (period " + num(kTwoPi / w, 5) +
                       " s): reciprocal condition " + num(rc, 3) +
                       " (a mode without inertia, stiffness and damping?)");
    db.excitation_all_headings(w, std::span<Vec6c>(x), options.interpolation);
    for (std::size_t h = 0; h < nh; ++h) rhs.col(static_cast<Eigen::Index>(h)) = d.cast<Complex>().cwiseProduct(Tt * x[h]);
    sol.noalias() = lu.solve(rhs);
    for (std::size_t h = 0; h < nh; ++h) {
      const Vec6c xi = d.cast<Complex>().cwiseProduct(sol.col(static_cast<Eigen::Index>(h)));
      t.motion[static_cast<std::size_t>(f) * nh + h] = xi;
      sol.col(static_cast<Eigen::Index>(h)) = xi;
    }
    if (nq > 0) t.output.middleCols(f * static_cast<Eigen::Index>(nh), static_cast<Eigen::Index>(nh)).noalias() = lc * sol;
  }
  return t;
}

// --- spectra and statistics --------------------------------------------------------------------

void response_spectra(const TransferTable& t, const waves::DirectionalSeaState& sea, SpectrumWorkspace& ws) {
  const Eigen::Index nf = t.omega_rad_s.size(), nq = t.output.rows();
  const Eigen::Index nk = static_cast<Eigen::Index>(sea.components.size());
  const Eigen::Index nh = static_cast<Eigen::Index>(t.heading_count());
  ws.density.resize(nf, nk);
  ws.spectra.setZero(nq, nf);
  for (Eigen::Index k = 0; k < nk; ++k) {
    const auto& c = sea.components[static_cast<std::size_t>(k)];
    for (Eigen::Index f = 0; f < nf; ++f) ws.density(f, k) = c.spectrum->density_m2s_rad(t.omega_rad_s[f]);
  }
  for (Eigen::Index k = 0; k < nk; ++k) {
    const FrequencyBracket hb = t.heading_bracket(sea.components[static_cast<std::size_t>(k)].heading_rad);
    const double wu = hb.weight_upper, wl = 1.0 - wu;
    for (Eigen::Index f = 0; f < nf; ++f) {
      const double sk = ws.density(f, k);
      if (sk == 0.0) continue;
      const Complex* hl = t.output.col(f * nh + static_cast<Eigen::Index>(hb.lower)).data();
      const Complex* hu = t.output.col(f * nh + static_cast<Eigen::Index>(hb.upper)).data();
      double* out = ws.spectra.col(f).data();
      for (Eigen::Index q = 0; q < nq; ++q) out[q] += sk * std::norm(wl * hl[q] + wu * hu[q]);
    }
  }
}

statistics::SpectralMoments row_moments(const Eigen::VectorXd& w, const Eigen::MatrixXd& s, Eigen::Index q) {
  statistics::SpectralMoments m;
  for (Eigen::Index f = 0; f + 1 < w.size(); ++f) {
    const double w0 = w[f], w1 = w[f + 1], h = 0.5 * (w1 - w0);
    const double s0 = s(q, f), s1 = s(q, f + 1);
    m.m0 += h * (s0 + s1);
    m.m1 += h * (w0 * s0 + w1 * s1);
    m.m2 += h * (w0 * w0 * s0 + w1 * w1 * s1);
    m.m4 += h * (w0 * w0 * w0 * w0 * s0 + w1 * w1 * w1 * w1 * s1);
  }
  return m;
}

namespace {

// Moments of the eq. 6.3 maxima distribution scale with sigma and depend only on N:
// E[a] = sigma g1(ln N), E[a^2] = sigma^2 g2(ln N). Tabulated once from the exact integrals of
// statistics::RayleighMaximaDistribution (unit sigma) on ln N in [ln 2, ln 1e9] and interpolated
// linearly (step 0.02 in ln N: relative error < 1e-5, tests/response/test_response_drift.cpp), so a batch of
// sea states does not repeat adaptive quadratures.
struct MaximaTable {
  static constexpr double x0 = 0.69314718055994531, x1 = 20.723265836946411;  // ln 2, ln 1e9
  static constexpr int n = 1002;
  std::vector<double> g1, g2;
  MaximaTable() : g1(n), g2(n) {
    for (int i = 0; i < n; ++i) {
      const double x = x0 + (x1 - x0) * i / (n - 1);
      const statistics::RayleighMaximaDistribution d(1.0, std::exp(x));
      g1[i] = d.mean_exact();
      g2[i] = d.rms_exact() * d.rms_exact();
    }
  }
  void at(double n_cycles, double& m1, double& m2) const {
    const double x = std::clamp(std::log(n_cycles), x0, x1);
    const double u = (x - x0) / (x1 - x0) * (n - 1);
    const int i = std::min(n - 2, static_cast<int>(u));
    const double t = u - i;
    m1 = (1 - t) * g1[i] + t * g1[i + 1];
    m2 = (1 - t) * g2[i] + t * g2[i + 1];
  }
};

const MaximaTable& maxima_table() {
  static const MaximaTable table;
  return table;
}

}  // namespace

void maxima_moments(double sigma, double n_cycles, double& mean, double& std) {
  double g1 = 0, g2 = 0;
  maxima_table().at(std::max(2.0, n_cycles), g1, g2);
  mean = sigma * g1;
  std = sigma * std::sqrt(std::max(0.0, g2 - g1 * g1));
}

QuantityStatistics quantity_statistics(const statistics::SpectralMoments& m, double mean,
                                       const StatisticsOptions& o) {
  require_valid(o, "response::quantity_statistics options");
  QuantityStatistics q;
  q.mean = mean;
  q.moments = m;
  if (!(m.m0 > 0.0)) return q;
  q.std = std::sqrt(m.m0);
  q.significant = 2.0 * q.std;  // eq. 8.7
  q.tz_s = m.m2 > 0 ? kTwoPi * std::sqrt(m.m0 / m.m2) : std::numeric_limits<double>::infinity();
  q.bandwidth_epsilon = m.m4 > 0 ? std::sqrt(std::max(0.0, 1.0 - m.m2 * m.m2 / (m.m0 * m.m4))) : 1.0;
  // eq. 6.3 is an asymptotic form for many cycles; below 2 cycles per interval hold N = 2.
  q.cycles_per_interval = std::isfinite(q.tz_s) ? o.interval_s / q.tz_s : 0.0;
  const double n = std::max(2.0, q.cycles_per_interval);
  const double intervals = o.duration_s / o.interval_s;
  // eq. 6.3: F(a) = exp(-N exp(-a^2 / (2 sigma^2))); mode sigma sqrt(2 ln N) (eq. 8.11).
  q.most_probable_max = q.std * std::sqrt(2.0 * std::log(n));
  maxima_moments(q.std, n, q.mean_max_interval, q.std_max_interval);
  if (q.bandwidth_epsilon <= o.narrow_band_epsilon) {
    // eq. 6.4 (consistent form): a^2/(2 sigma^2) is Gumbel(ln N, 1) (eq. 8.11), so the interval
    // maxima squared have mean 2 sigma^2 (ln N + gamma_E) and std 2 sigma^2 pi/sqrt(6).
    const double s2 = 2.0 * q.std * q.std;
    q.max_duration = statistics::expected_max_eq_6_4(s2 * (std::log(n) + statistics::kEulerGamma),
                                                     s2 * units::pi / std::sqrt(6.0), intervals);
    q.form = MaximumForm::eq_6_4_narrow_band;
  } else {
    q.max_duration = statistics::expected_max_eq_6_5(q.mean_max_interval, q.std_max_interval, intervals);  // eq. 6.5
    q.form = MaximumForm::eq_6_5_gumbel;
  }
  double std_total = 0;  // the max over m intervals of N cycles follows eq. 6.3 with m N cycles
  maxima_moments(q.std, n * intervals, q.max_duration_exact, std_total);
  const double n_total = std::max(1.0, o.duration_s / q.tz_s);
  q.mpm_duration = statistics::most_probable_maximum(q.std, n_total);
  return q;
}

// --- the whole analysis -------------------------------------------------------------------------

namespace {

/// The high-frequency tail (waves shorter than the database's shortest period): the ship is taken
/// not to respond there. A long hull averages the pressure of waves much shorter than itself and
/// its inertia dominates above its heave/pitch/roll resonances, so the transfer functions fall with
/// frequency at the top of a database that reaches below those periods. The check holds each
/// transfer function at its value at the database's highest frequency over the whole tail, which
/// bounds the omitted variance, sum_k |H_q(w_max, beta_k)|^2 m0_k(w > w_max) (conservative: the
/// transfer functions keep falling), which is stated; the sea state is refused when that bound
/// exceeds `high_frequency_tail_tolerance` of a quantity's wave-frequency variance.
void high_frequency_tail_check(const Design& design, const BerthCondition& condition, const HydroDatabase& db,
                               const waves::DirectionalSeaState& sea, const TransferTable& table,
                               const std::vector<Quantity>& quantities, const ResponseOptions& o, ResponseResult& r) {
  const double hi = db.omega_rad_s.back();
  const Eigen::Index last = table.omega_rad_s.size() - 1;
  if (last < 0 || table.omega_rad_s[last] < hi) return;  // cannot happen: the grid's coarse cover ends at hi
  const Eigen::Index nh = static_cast<Eigen::Index>(table.heading_count());
  const Eigen::Index nq = table.output.rows();
  Eigen::VectorXd tail_bound = Eigen::VectorXd::Zero(nq);
  for (const auto& c : sea.components) {
    waves::DirectionalSeaState one;
    one.name = sea.name;
    one.components = {c};
    const double m0_total = 0.0625 * std::pow(one.significant_wave_height_m(), 2);
    const double m0_tail = m0_total * waves::energy_fraction_in_range(one, hi, std::numeric_limits<double>::infinity());
    if (!(m0_tail > 0)) continue;
    const FrequencyBracket hb = table.heading_bracket(c.heading_rad);
    for (Eigen::Index q = 0; q < nq; ++q) {
      const Complex h = (1 - hb.weight_upper) * table.output(q, last * nh + static_cast<Eigen::Index>(hb.lower)) +
                        hb.weight_upper * table.output(q, last * nh + static_cast<Eigen::Index>(hb.upper));
      tail_bound[q] += std::norm(h) * m0_tail;
    }
  }
  double worst = 0.0;
  std::string worst_name;
  for (Eigen::Index q = 0; q < std::min<Eigen::Index>(nq, static_cast<Eigen::Index>(quantities.size())); ++q) {
    const double m0 = row_moments(r.omega_rad_s, r.wave_spectra, q).m0;
    if (!(tail_bound[q] > 0)) continue;
    const double ratio = m0 > 0 ? tail_bound[q] / m0 : std::numeric_limits<double>::infinity();
    if (ratio > worst) {
      worst = ratio;
      worst_name = quantities[static_cast<std::size_t>(q)].name;
    }
  }
  r.high_frequency_tail_bound = worst;
  const double t_min = kTwoPi / hi;
  const double depth = condition.water_level_m - design.jetty.bottom_level_m;
  const double lambda = kTwoPi / waves::wavenumber_rad_m(hi, depth > 0 ? depth : waves::kDeepWater);
  const std::string what = num(100.0 * r.energy_fraction_above_range, 4) + " % of the wave energy lies at periods below " +
                           num(t_min, 4) + " s, the database's shortest (wavelength " + num(lambda, 4) + " m, " +
                           num(lambda / design.ship.lpp_m, 3) + " Lpp)";
  if (worst > o.high_frequency_tail_tolerance)
    throw ModelError("sea state '" + sea.name + "': " + what + ", and the ship's response there cannot be neglected: " +
                     "holding the transfer functions at " + num(t_min, 4) + " s, the omitted variance of " + worst_name +
                     " could reach " + num(100.0 * worst, 3) + " % of the computed one (tolerance " +
                     num(100.0 * o.high_frequency_tail_tolerance, 3) + " %); use a database with shorter periods");
  r.warnings.push_back(warning("high_frequency_tail", "sea state",
                               "high-frequency tail left out: " + what +
                                   "; the ship is taken not to respond there (holding each transfer function at its " +
                                   num(t_min, 4) + " s value bounds the omitted variance at " + num(100.0 * worst, 3) +
                                   " % of the computed one (upper bound), largest for " +
                                   (worst_name.empty() ? std::string("none") : worst_name) + ")",
                               r.energy_fraction_above_range, 0.0, "-"));
}

}  // namespace

/// Line slack-cycle fraction above which `analyse` warns that the linearisation is not good
/// enough (measured: docs/linearisation.md).
constexpr double kSlackCycleWarningFraction = 0.01;

ResponseResult analyse(const Design& design, const BerthCondition& condition_in, const HydroDatabase& db,
                       const waves::DirectionalSeaState& sea, const ResponseOptions& o) {
  require_valid(o, "response::analyse options");
  db.validate();
  ResponseResult r;
  if (sea.components.empty()) throw ModelError("sea state has no components");
  const double lo = db.omega_rad_s.front(), hi = db.omega_rad_s.back();

  // Energy inside the database range. Long waves beyond the table must be covered (the moored
  // ship responds to them). Short waves above its highest frequency (the high-frequency tail) are
  // taken, by default, as giving no response: checked below by bounding their contribution.
  r.energy_fraction_in_range = waves::energy_fraction_in_range(sea, lo, hi);
  r.energy_fraction_above_range = waves::energy_fraction_in_range(sea, hi, std::numeric_limits<double>::infinity());
  const bool tail_as_no_response = o.high_frequency_tail_without_response && r.energy_fraction_above_range > 0.0;
  if (tail_as_no_response) {
    const double covered = r.energy_fraction_in_range + r.energy_fraction_above_range;
    if (!(covered >= o.min_energy_fraction))
      throw ModelError("sea state '" + sea.name + "': only " + num(100.0 * r.energy_fraction_in_range, 5) +
                       " % of the wave energy lies in the database range " + num(lo, 4) + ".." + num(hi, 4) +
                       " rad/s and " + num(100.0 * (1.0 - covered), 4) + " % at periods longer than " +
                       num(kTwoPi / lo, 5) + " s, where the ship responds: at least " +
                       num(100.0 * o.min_energy_fraction, 4) + " % must be covered; extend the database to longer periods");
  } else {
    waves::require_energy_in_range(sea, lo, hi, o.min_energy_fraction);
  }
  if (r.energy_fraction_in_range < o.clip_warning_fraction && !tail_as_no_response)
    r.warnings.push_back(warning("energy_clipped", "sea state",
                                 "frequency range clipped to the database's " + num(lo, 4) + ".." + num(hi, 4) +
                                     " rad/s (" + num(kTwoPi / hi, 4) + ".." + num(kTwoPi / lo, 5) + " s): " +
                                     num(100.0 * r.energy_fraction_in_range, 5) + " % of the wave energy is inside",
                                 r.energy_fraction_in_range, o.clip_warning_fraction, "-"));

  // Mean drift (second order) as a constant external load on the statics.
  const LoadingCondition loading = design.ship.at_loading(condition_in.loading_pct);
  const Vec3 cog_db = design_cog_from_origin(loading, o.system);
  BerthCondition condition = condition_in;
  const bool drift = o.low_frequency && has_drift(db);
  if (has_drift(db)) r.mean_drift = mean_drift_force(db, cog_db, sea, o.drift);
  if (drift && o.mean_drift_in_statics) condition.external_force += r.mean_drift;
  if (!has_drift(db))
    r.warnings.push_back(warning("no_drift_coefficients", "database",
                                 "no mean drift coefficients (.8/.9) in " + db_label(db) +
                                     ": low-frequency (slow-drift) response omitted"));

  // Wind and current (issue 11): mean loads on the statics too.
  r.environment = prepare_environment(design, condition_in, o.environment);
  condition.external_force += r.environment.mean_load;
  for (const auto& n : r.environment.notes) r.warnings.push_back(note("environment", "wind and current", "environment: " + n));

  // Linearisation of the lines and fenders: the tangent at the static mean, or (equivalent) a
  // fixed point between the element stds of the response and the Gaussian-expected element laws
  // (LinearisationOptions; Roberts & Spanos 1990, ch. 5).
  MooringModel model(design, condition);
  r.equilibrium = solve_equilibrium(model);
  const bool equivalent = o.linearisation.method == MooringLinearisation::equivalent;
  r.linearisation.method = o.linearisation.method;
  r.linearisation.maxima = o.linearisation.maxima;
  // The element coordinates ride along as extra rows when either the equivalent linearisation
  // (their stds) or the element-law maxima (their moments) need them.
  const bool element_law = o.linearisation.maxima == ElementMaxima::element_law;
  const bool element_rows = equivalent || element_law;
  for (const LineState& l : r.equilibrium.lines) r.linearisation.line_tangent_stiffness_N_m.push_back(l.axial_stiffness_N_m);
  for (const FenderState& f : r.equilibrium.fenders) r.linearisation.fender_tangent_stiffness_N_m.push_back(f.stiffness_N_m);
  const std::size_t n_lines = r.equilibrium.lines.size(), n_fenders = r.equilibrium.fenders.size();
  const std::size_t n_elements = n_lines + n_fenders;
  ElementMotionStd element_std;
  element_std.expected_forces = o.linearisation.mean_offset_shift;
  element_std.tabulated_line_laws = o.linearisation.tabulated_line_laws;
  element_std.line_distance_m.assign(n_lines, 0.0);
  element_std.fender_deflection_m.assign(n_fenders, 0.0);
  std::vector<NamedPoint> points = reported_points(design, r.equilibrium.loading);
  for (const NamedPoint& extra : o.points) {
    for (const NamedPoint& p : points)
      if (p.name == extra.name)
        throw InputError(design.file, "/ship/points", "point \"" + extra.name +
                                                           "\" is given twice (the design and ResponseOptions::points)");
    points.push_back(extra);
  }
  std::vector<Quantity> quantities;
  TransferTable table;  // of the last pass (the systems' contributions below)
  double mu_max = 0.0;
  SlowDriftMethod drift_method = o.drift.slow_drift_method;
  const std::size_t warnings_before_pass = r.warnings.size();
  for (int pass = 0;; ++pass) {
    r.warnings.resize(warnings_before_pass);  // each pass states its own warnings
    r.mu_rad_s.resize(0);
    r.low_frequency_spectra.resize(0, 0);
    r.wind_spectra.resize(0, 0);
    append(r.warnings, r.equilibrium.warnings, "statics: ");
    r.system = make_motion_system(design, r.equilibrium, db, o.system);
    append(r.warnings, r.system.warnings);
    r.system.mooring_stiffness += r.environment.stiffness;  // coefficient-slope yaw stiffness
    r.system.linear_damping += r.environment.damping;       // current damping (when asked)
    r.modes = natural_modes(db, r.system);

    // Integration grid: the sea's energetic range and peaks, plus the moored resonances.
    waves::FrequencyGridOptions g = o.grid;
    g.omega_min_rad_s = lo;
    g.omega_max_rad_s = hi;
    g.resonance_frequencies_rad_s.clear();
    g.resonance_damping_ratios.clear();
    for (int i = 0; i < 6; ++i) {
      const double tp = r.modes.period_s[i];
      if (!std::isfinite(tp) || tp <= 0) continue;
      const double wn = kTwoPi / tp;
      if (wn < lo || wn > hi) continue;
      g.resonance_frequencies_rad_s.push_back(wn);
      g.resonance_damping_ratios.push_back(std::clamp(r.modes.damping_ratio[i], 0.002, 0.5));
    }
    r.omega_rad_s = snap_to_range(waves::integration_frequencies(sea, g), lo, hi);

    quantities = standard_quantities(design, r.equilibrium, points);
    // The element coordinates (line distances, fender deflections) ride along as extra rows: their
    // std drives the equivalent linearisation; they are dropped from the reported spectra below.
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(quantities.size() + (element_rows ? n_elements : 0)), 6);
    rows.topRows(static_cast<Eigen::Index>(quantities.size())) = quantity_rows(quantities);
    if (element_rows) rows.bottomRows(static_cast<Eigen::Index>(n_elements)) = element_coordinate_rows(r.equilibrium);

    table = compute_transfer(db, r.system, r.omega_rad_s, rows, o.transfer);
    SpectrumWorkspace ws;
    response_spectra(table, sea, ws);
    r.wave_spectra = ws.spectra;
    if (tail_as_no_response) high_frequency_tail_check(design, condition_in, db, sea, table, quantities, o, r);

    double wp_min = std::numeric_limits<double>::infinity();
    for (const auto& c : sea.components) wp_min = std::min(wp_min, c.spectrum->peak_frequency_rad_s());
    double wn_max = 0;
    for (int i : {0, 1, 5})
      if (std::isfinite(r.modes.period_s[i]) && r.modes.period_s[i] > 0)
        wn_max = std::max(wn_max, kTwoPi / r.modes.period_s[i]);
    mu_max = std::max(0.5 * wp_min, 2.0 * wn_max);
    std::size_t lf_count = static_cast<std::size_t>(std::ceil(mu_max / o.drift.omega_step_rad_s)) + 2;
    double lf_step = o.drift.omega_step_rad_s;
    if (drift) {
      const DriftForceSpectrum force = drift_force_spectrum(db, cog_db, sea, o.drift);
      drift_method = force.method;
      for (const auto& n : force.notes) r.warnings.push_back(note("slow_drift", "slow drift", n));
      const LowFrequencyResponse lf = low_frequency_response(db, r.system, force, rows, r.modes, mu_max, o.drift);
      for (const auto& n : lf.notes) r.warnings.push_back(note("low_frequency", "low frequency", n));
      r.mu_rad_s = lf.mu_rad_s;
      r.low_frequency_spectra = lf.spectra;
      lf_step = force.mu_step_rad_s;  // the same samples give the same LF grid
      lf_count = force.s.size();
    }
    if (r.environment.gusts) {  // wind gusts (issue 11), independent of the waves: spectra add
      const DriftForceSpectrum wind = wind_force_spectrum(r.environment, lf_step, lf_count);
      for (const auto& n : wind.notes) r.warnings.push_back(note("wind_gusts", "wind", n));
      const LowFrequencyResponse lf = low_frequency_response(db, r.system, wind, rows, r.modes, mu_max, o.drift);
      if (r.mu_rad_s.size() > 0 && r.mu_rad_s.size() != lf.mu_rad_s.size())
        throw ModelError("wind low-frequency grid differs from the slow-drift grid");
      if (r.mu_rad_s.size() == 0) {
        r.mu_rad_s = lf.mu_rad_s;
        r.low_frequency_spectra = lf.spectra;
      } else {
        r.low_frequency_spectra += lf.spectra;
      }
      r.wind_spectra = lf.spectra;
    }

    if (!equivalent) break;
    // Element stds of this pass (wave + low frequency) against the ones it was linearised with.
    const Eigen::Index q0 = static_cast<Eigen::Index>(quantities.size());
    std::vector<double> response_std(n_elements);
    for (std::size_t e = 0; e < n_elements; ++e) {
      const Eigen::Index q = q0 + static_cast<Eigen::Index>(e);
      double m0 = row_moments(r.omega_rad_s, r.wave_spectra, q).m0;
      if (r.mu_rad_s.size() > 1) m0 += row_moments(r.mu_rad_s, r.low_frequency_spectra, q).m0;
      response_std[e] = std::sqrt(std::max(0.0, m0));
    }
    if (equivalent_linearisation_pass(o.linearisation, pass, response_std, element_std, r.linearisation)) break;
    model.set_element_std(element_std);
    r.equilibrium = solve_equilibrium(model, StaticOptions{}, &r.equilibrium.state);
  }
  if (!r.equilibrium.stable)
    r.warnings.push_back(warning("linearised_stiffness_unstable", "linearisation",
                                 std::string("the ") + (equivalent ? "equivalent" : "tangent") +
                                     " linear stiffness of the mooring is not positive definite (smallest eigenvalue " +
                                     num(r.equilibrium.min_stiffness_eigenvalue_N_m / 1000.0, 4) +
                                     " kN/m: a fender on the falling branch of its reaction curve): the linear system is "
                                     "unstable and its frequency-domain response is not meaningful; check with moorspec "
                                     "simulate" + (equivalent ? "" : " or use the equivalent linearisation"),
                                 r.equilibrium.min_stiffness_eigenvalue_N_m, 0.0, "N/m"));
  // Combined moments (wave + low frequency) of each element coordinate, before its rows are dropped.
  std::vector<statistics::SpectralMoments> element_moments(element_rows ? n_elements : 0);
  for (std::size_t e = 0; e < element_moments.size(); ++e) {
    const Eigen::Index q = static_cast<Eigen::Index>(quantities.size() + e);
    const auto mw = row_moments(r.omega_rad_s, r.wave_spectra, q);
    statistics::SpectralMoments ml;
    if (r.mu_rad_s.size() > 1) ml = row_moments(r.mu_rad_s, r.low_frequency_spectra, q);
    element_moments[e] = {mw.m0 + ml.m0, mw.m1 + ml.m1, mw.m2 + ml.m2, mw.m4 + ml.m4};
  }
  if (element_rows) {
    // Drop the element rows from the reported spectra.
    const Eigen::Index nq = static_cast<Eigen::Index>(quantities.size());
    r.wave_spectra.conservativeResize(nq, Eigen::NoChange);
    if (r.low_frequency_spectra.rows() > nq) r.low_frequency_spectra.conservativeResize(nq, Eigen::NoChange);
    if (r.wind_spectra.rows() > nq) r.wind_spectra.conservativeResize(nq, Eigen::NoChange);
  }
  if (equivalent && !r.linearisation.converged)
    r.warnings.push_back(equivalent_linearisation_not_converged(o.linearisation, r.linearisation));

  {
    DriftOptions drift_options = o.drift;
    drift_options.slow_drift_method = drift_method;  // the systems alone with the form the whole sea used
    r.duration_s = o.statistics.duration_s;
    system_contributions(db, sea, table, quantity_rows(quantities), drift ? mu_max : 0.0, cog_db, drift_options, r);
  }

  const statistics::LfWfCombination other = o.combination == statistics::LfWfCombination::root_sum_square
                                                ? statistics::LfWfCombination::dnv_max_of_pairs
                                                : statistics::LfWfCombination::root_sum_square;
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    const Eigen::Index q = static_cast<Eigen::Index>(i);
    QuantityResult res;
    res.quantity = quantities[i];
    const auto mw = row_moments(r.omega_rad_s, r.wave_spectra, q);
    statistics::SpectralMoments ml;
    if (r.mu_rad_s.size() > 1) ml = row_moments(r.mu_rad_s, r.low_frequency_spectra, q);
    res.wave_frequency = quantity_statistics(mw, quantities[i].mean, o.statistics);
    res.low_frequency = quantity_statistics(ml, quantities[i].mean, o.statistics);
    if (r.wind_spectra.rows() > 0)
      res.wind_low_frequency = quantity_statistics(row_moments(r.mu_rad_s, r.wind_spectra, q), quantities[i].mean, o.statistics);
    statistics::SpectralMoments mt{mw.m0 + ml.m0, mw.m1 + ml.m1, mw.m2 + ml.m2, mw.m4 + ml.m4};
    res.combined = quantity_statistics(mt, quantities[i].mean, o.statistics);
    const auto c1 = statistics::combine_lf_wf(mw, ml, o.statistics.duration_s, o.combination);
    const auto c2 = statistics::combine_lf_wf(mw, ml, o.statistics.duration_s, other);
    res.rss_extreme = o.combination == statistics::LfWfCombination::root_sum_square ? c1.extreme : c2.extreme;
    res.dnv_extreme = o.combination == statistics::LfWfCombination::root_sum_square ? c2.extreme : c1.extreme;
    // Element-law maxima (response/element_maxima.hpp): eq. 6.3-6.5 on the Gaussian coordinate,
    // mapped through the element's own (not the Gaussian-expected) law.
    double fender_max_deflection_m = std::numeric_limits<double>::quiet_NaN();
    if (element_law && (res.quantity.kind == QuantityKind::line || res.quantity.kind == QuantityKind::fender)) {
      const bool line = res.quantity.kind == QuantityKind::line;
      const std::size_t e = static_cast<std::size_t>(res.quantity.index) + (line ? 0 : n_lines);
      // The laws: the model's lines (lengths as the statics set them) and the design's fenders;
      // the lines through the tables the equivalent statics built (none with the tangent method).
      const QuantityStatistics xs = apply_element_law_maxima(model.lines(), design.jetty.fenders, r.equilibrium, e,
                                                             element_moments[e], o.statistics, res.combined, 0.0,
                                                             {model.line_law_tables()});
      if (!line) fender_max_deflection_m = xs.mean + xs.max_duration;
    }
    const double lower = res.quantity.mean - 3.0 * res.combined.std;
    if (res.quantity.kind == QuantityKind::line && res.combined.std > 0 && lower < 0.0)
      r.warnings.push_back(warning("line_slack_dynamic", res.quantity.name,
                                   res.quantity.name + " goes slack dynamically: mean " +
                                       num(res.quantity.mean / 1e3, 4) + " kN - 3 std " +
                                       num(3 * res.combined.std / 1e3, 4) + " kN < 0 (linearisation suspect, [N-ms] §6)",
                                   lower, 0.0, "N"));
    if (res.quantity.kind == QuantityKind::fender && res.combined.std > 0 && lower < 0.0)
      r.warnings.push_back(warning("fender_contact_loss_dynamic", res.quantity.name,
                                   res.quantity.name + " loses contact dynamically: mean " +
                                       num(res.quantity.mean / 1e3, 4) + " kN - 3 std " +
                                       num(3 * res.combined.std / 1e3, 4) + " kN < 0 (linearisation suspect)",
                                   lower, 0.0, "N"));
    const double upper = res.quantity.mean + res.combined.max_duration;  // expected 3-h maximum
    if (res.quantity.kind == QuantityKind::line && res.quantity.limit_N > 0 && upper > res.quantity.limit_N)
      r.warnings.push_back(warning("line_over_wll", res.quantity.name,
                                   res.quantity.name + ": mean + expected 3-h maximum " + num(upper / 1e3, 4) +
                                       " kN exceeds the " + res.quantity.limit_source + ", " +
                                       num(res.quantity.limit_N / 1e3, 4) + " kN",
                                   upper, res.quantity.limit_N, "N"));
    if (res.quantity.kind == QuantityKind::fender && res.quantity.limit_N > 0 && upper > res.quantity.limit_N)
      r.warnings.push_back(warning("fender_over_rated_reaction", res.quantity.name,
                                   res.quantity.name + ": mean + expected 3-h maximum reaction " +
                                       num(upper / 1e3, 4) + " kN exceeds its rated " +
                                       num(res.quantity.limit_N / 1e3, 4) + " kN (" + res.quantity.limit_source +
                                       (element_law ? "; maxima through its reaction curve)" : "; linearised two-sided fender: the dynamic part is approximate)"),
                                   upper, res.quantity.limit_N, "N"));
    if (res.quantity.kind == QuantityKind::fender && res.quantity.stiffness_N_m > 0 &&
        res.quantity.rated_deflection_m > 0) {
      const std::size_t k = static_cast<std::size_t>(res.quantity.index);
      const double deflection = std::isfinite(fender_max_deflection_m)
                                    ? fender_max_deflection_m  // the coordinate's own 3-h maximum
                                    : r.equilibrium.fenders[k].deflection_m +
                                          res.combined.max_duration / res.quantity.stiffness_N_m;  // linearised
      if (deflection > res.quantity.rated_deflection_m)
        r.warnings.push_back(warning("fender_over_rated_deflection", res.quantity.name,
                                     res.quantity.name + ": mean + expected 3-h maximum deflection " +
                                         num(deflection, 4) + " m (linearised) exceeds its rated " +
                                         num(res.quantity.rated_deflection_m, 4) + " m (" +
                                         res.quantity.limit_source + ")",
                                     deflection, res.quantity.rated_deflection_m, "m"));
    }
    r.quantities.push_back(std::move(res));
  }
  // Where the linearisation stops being good enough (docs/linearisation.md, measured with the
  // time domain): with Rayleigh amplitudes a line is slack in exp(-T0^2 / (2 sigma^2)) of its
  // cycles; at 2.0-2.4 % (Withnell Bay swell, Hs 0.25 m) the time domain's 10-min mean maxima
  // exceeded these by 9-23 %, at 0 % (Hs 0.1 m) they agreed within 7 %: the threshold lies between.
  const QuantityResult* worst = nullptr;
  double worst_p = 0;
  for (const auto& q : r.quantities)
    if (q.quantity.kind == QuantityKind::line && q.combined.std > 0) {
      const double p = std::exp(-q.quantity.mean * q.quantity.mean / (2 * q.combined.std * q.combined.std));
      if (p > worst_p) worst_p = p, worst = &q;
    }
  if (worst && worst_p > kSlackCycleWarningFraction)
    r.warnings.push_back(warning("linearisation_unreliable", worst->quantity.name,
                                 "frequency domain not reliable here: " + worst->quantity.name + " is slack in about " +
                                     num(100 * worst_p, 3) + " % of its cycles (Rayleigh estimate); above " +
                                     num(100 * kSlackCycleWarningFraction, 2) +
                                     " % the linearisation is not good enough: at 2 % the time domain gave 10-min mean "
                                     "maxima 9-23 % higher for the Withnell Bay swell (docs/linearisation.md); check with "
                                     "moorspec simulate",
                                 worst_p, kSlackCycleWarningFraction, "-"));
  for (int i = 0; i < 6; ++i)
    if (std::isfinite(r.modes.period_s[i]) && r.modes.damping_ratio[i] < 0.01 && (i == 0 || i == 1 || i == 5))
      r.warnings.push_back(warning("low_damping", kModeNames[i],
                                   std::string("moored ") + kModeNames[i] + " mode (T = " +
                                       num(r.modes.period_s[i], 4) + " s) has only " +
                                       num(100 * r.modes.damping_ratio[i], 3) +
                                       " % critical damping (radiation + design viscous); its resonant response is "
                                       "inversely proportional to the damping (set viscous_damping or the LF "
                                       "damping ratio)",
                                   r.modes.damping_ratio[i], 0.01, "-"));
  for (const auto& n : r.modes.notes) r.warnings.push_back(warning("natural_period", "natural periods", "natural periods: " + n));
  return r;
}

}  // namespace moorspec::response

namespace moorspec::response {

bool SystemOptions::is_valid(std::string* why) const {
  return OptionCheck("SystemOptions", why)
      .rule(hydrostatics == HydrostaticsSource::design || hydrostatics == HydrostaticsSource::database, "hydrostatics",
            std::to_string(static_cast<int>(hydrostatics)), "must be design or database")
      .finite("database_origin_from_midship_waterline_m", database_origin_from_midship_waterline_m)
      .greater("hydrostatics_tolerance", hydrostatics_tolerance, 0.0)
      .greater("mass_tolerance", mass_tolerance, 0.0)
      .greater("cog_tolerance_m", cog_tolerance_m, 0.0);
}

bool TransferOptions::is_valid(std::string* why) const {
  return OptionCheck("TransferOptions", why)
      .rule(interpolation == ExcitationInterpolation::real_imag || interpolation == ExcitationInterpolation::modulus_phase,
            "interpolation", std::to_string(static_cast<int>(interpolation)), "must be real_imag or modulus_phase")
      .rule(min_rcond > 0.0 && min_rcond < 1.0, "min_rcond", format_option_value(min_rcond), "must be in (0, 1)");
}

bool StatisticsOptions::is_valid(std::string* why) const {
  return OptionCheck("StatisticsOptions", why)
      .greater("interval_s", interval_s, 0.0)
      .at_least("duration_s", duration_s, std::isfinite(interval_s) ? interval_s : 0.0)
      .in_range("narrow_band_epsilon", narrow_band_epsilon, 0.0, 1.0);
}

bool LinearisationOptions::is_valid(std::string* why) const {
  return OptionCheck("LinearisationOptions", why)
      .rule(method == MooringLinearisation::tangent || method == MooringLinearisation::equivalent, "method",
            std::to_string(static_cast<int>(method)), "must be tangent or equivalent")
      .rule(maxima == ElementMaxima::gaussian_force || maxima == ElementMaxima::element_law, "maxima",
            std::to_string(static_cast<int>(maxima)), "must be gaussian_force or element_law")
      .in_range("relaxation", relaxation, 1e-3, 1.0)
      .rule(relative_tolerance > 0.0 && relative_tolerance < 1.0, "relative_tolerance",
            format_option_value(relative_tolerance), "must be in (0, 1)")
      .at_least("absolute_tolerance_m", absolute_tolerance_m, 0.0)
      .rule(max_iterations >= 1 && max_iterations <= 1000, "max_iterations", std::to_string(max_iterations),
            "must be in [1, 1000]");
}

bool ResponseOptions::is_valid(std::string* why) const {
  OptionCheck check("ResponseOptions", why);
  check.nested(linearisation.is_valid(check.why_for_nested()))
      .nested(system.is_valid(check.why_for_nested()))
      .nested(transfer.is_valid(check.why_for_nested()))
      .nested(statistics.is_valid(check.why_for_nested()))
      .nested(drift.is_valid(check.why_for_nested()))
      .nested(grid.is_valid(check.why_for_nested()))
      .rule(min_energy_fraction > 0.0 && min_energy_fraction <= 1.0, "min_energy_fraction",
            format_option_value(min_energy_fraction), "must be in (0, 1]")
      .in_range("clip_warning_fraction", clip_warning_fraction, std::isfinite(min_energy_fraction) ? min_energy_fraction : 0.0, 1.0);
  for (const NamedPoint& p : points) {
    check.rule(!p.name.empty(), "points", "\"\"", "must be a non-empty name");
    check.finite("points", p.from_cog_m);
  }
  return check.rule(combination == statistics::LfWfCombination::root_sum_square ||
                        combination == statistics::LfWfCombination::dnv_max_of_pairs,
                    "combination", std::to_string(static_cast<int>(combination)), "must be root_sum_square or dnv_max_of_pairs");
}

}  // namespace moorspec::response
