#include "moorspec/mooring/statics.hpp"
#include "moorspec/core/option_check.hpp"
#include "moorspec/mooring/mode_labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sparse_cholesky.hpp"

namespace moorspec {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat32 = Eigen::Matrix<double, 3, 2>;

const Mat32& horizontal_embedding() {
  static const Mat32 P = (Mat32() << 1, 0, 0, 1, 0, 0).finished();
  return P;
}

// Adds -dF/du for a dense block at (row0, col0) to the triplets (K = -dF/du).
template <typename Block>
void add_block(Triplets& t, int row0, int col0, const Block& dFdu) {
  for (int r = 0; r < dFdu.rows(); ++r)
    for (int c = 0; c < dFdu.cols(); ++c)
      if (dFdu(r, c) != 0.0) t.emplace_back(row0 + r, col0 + c, -dFdu(r, c));
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(precision);
  o << v;
  return o.str();
}

// Gradient of a fender's deflection delta = B/2 - sigma e_y . R^T (p_f - G) with respect to the
// ship DOFs (1 x 6) and to the head displacement of its dolphin (1 x 2); pf_from_cog = p_f - G.
struct DeflectionGradient {
  Eigen::Matrix<double, 1, 6> ship;
  Eigen::Matrix<double, 1, 2> dolphin;
};
DeflectionGradient fender_deflection_gradient(const Mat3& R, const Mat3 (&dR)[3], double sigma, const Vec3& pf_from_cog) {
  const Vec3 ey = Vec3::UnitY();
  DeflectionGradient g;
  g.ship.head<3>() = sigma * (R * ey).transpose();
  for (int k = 0; k < 3; ++k) g.ship(3 + k) = -sigma * (dR[k] * ey).dot(pf_from_cog);
  g.dolphin = -sigma * (R * ey).transpose() * horizontal_embedding();
  return g;
}

double scaled_residual(const Eigen::VectorXd& F) {
  // Moments are compared as forces at a 100 m lever arm, so that the tolerance is uniform.
  double m = 0;
  for (int i = 0; i < F.size(); ++i) m = std::max(m, std::abs(i >= 3 && i < 6 ? F[i] / 100.0 : F[i]));
  return m;
}

}  // namespace

Mat6 rigid_body_mass(const LoadingCondition& c) {
  Mat6 M = Mat6::Zero();
  const double m = c.displacement_kg;
  M(0, 0) = M(1, 1) = M(2, 2) = m;
  M(3, 3) = m * c.kxx_m * c.kxx_m;
  M(4, 4) = m * c.kyy_m * c.kyy_m;
  M(5, 5) = m * c.kzz_m * c.kzz_m;
  return M;
}

Mat6 hydrostatic_stiffness(const LoadingCondition& c, double rho, double g) {
  Mat6 C = Mat6::Zero();
  const double volume = c.displacement_kg / rho;
  C(2, 2) = rho * g * c.waterplane_area_m2;
  // Positive pitch is bow down (right-handed, y to port); the waterplane centroid at x_F - x_G
  // sinks by pitch * (x_F - x_G), hence the coupling sign.
  C(2, 4) = C(4, 2) = -rho * g * c.waterplane_area_m2 * (c.lcf_m - c.lcg_m);
  C(3, 3) = rho * g * volume * c.gm_m;
  C(4, 4) = rho * g * volume * c.gml_m;
  return C;
}

Mat6 hydrostatic_stiffness_report_b3(const LoadingCondition& c, double rho) {
  Mat6 C = Mat6::Zero();
  const double volume = c.displacement_kg / rho;
  C(2, 2) = rho * c.waterplane_area_m2;
  C(3, 3) = rho * volume * c.gm_m;
  C(4, 4) = c.kyy_m * c.kyy_m * rho * c.waterplane_area_m2;
  return C;
}

MooringModel::MooringModel(const Design& design, const BerthCondition& condition)
    : design_(&design), condition_(condition), lines_(design.lines) {
  if (condition.loading_pct < 0 || condition.loading_pct > 100)
    throw InputError(design.file, "", "loading percentage " + fmt(condition.loading_pct, 1) + " % is outside [0, 100] %");
  loading_ = design.ship.at_loading(condition.loading_pct);
  const double water_depth = condition.water_level_m - design.jetty.bottom_level_m;
  if (water_depth <= loading_.draft_m)
    throw InputError(design.file, "/ship", "draft " + fmt(loading_.draft_m, 2) + " m at " + fmt(condition.loading_pct, 0) +
                                               " % loading is not less than the water depth " + fmt(water_depth, 2) +
                                               " m (water level " + fmt(condition.water_level_m, 2) +
                                               " m, bottom " + fmt(design.jetty.bottom_level_m, 2) + " m)");
  // A water level at or above a mooring hook puts the jetty under water: no mooring model applies
  // (the tide study switches off the line-length check that catches it for a single case).
  for (const MooringLine& line : design.lines) {
    const Dolphin& d = design.jetty.dolphins[line.dolphin_index];
    if (!(condition.water_level_m < d.hook_position_m.z()))
      throw InputError(design.file, "", "water level " + fmt(condition.water_level_m, 2) + " m is not below the hook of dolphin \"" +
                                            d.id + "\" at " + fmt(d.hook_position_m.z(), 2) + " m (the jetty would be under water)");
  }
  hydrostatic_ = hydrostatic_stiffness(loading_, design.water_density_kg_m3);
  cog0_ = Vec3(design.berth.midship_X1_m + loading_.lcg_m, design.berth.centreline_X2_m,
               condition.water_level_m - loading_.draft_m + loading_.kg_m);
}

Vec3 MooringModel::fairlead_ship_frame(int i) const {
  const Vec3& f = lines_[i].fairlead_from_keel_midship_m;
  return Vec3(f.x() - loading_.lcg_m, f.y(), f.z() - loading_.kg_m);
}

namespace {

/// The two ends of line i [m, earth axes] with the CoG at G and the ship rotated by R, the
/// dolphins displaced by u (its dolphin entries): one geometry for line_states and
/// check_line_lengths (which needs the distance only, not the line's law: under an element std
/// that is a Gaussian expectation).
struct LineEnds {
  Vec3 fairlead_m, hook_m;
};

LineEnds line_ends(const MooringModel& model, std::size_t i, const Vec3& G, const Mat3& R, const Eigen::VectorXd& u) {
  const MooringLine& line = model.lines()[i];
  return {G + R * model.fairlead_ship_frame(static_cast<int>(i)),
          model.design().jetty.dolphins[line.dolphin_index].hook_position_m +
              horizontal_embedding() * u.segment<2>(6 + 2 * line.dolphin_index)};
}

}  // namespace

void MooringModel::check_line_lengths(const Eigen::VectorXd* u) const {
  const Eigen::VectorXd u0 = u ? *u : Eigen::VectorXd::Zero(dof_count());
  const Vec3 G = cog0_ + u0.head<3>();
  const Mat3 R = rotation_matrix(u0[3], u0[4], u0[5]);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const MooringLine& line = lines_[i];
    const LineEnds ends = line_ends(*this, i, G, R, u0);
    const double distance = (ends.hook_m - ends.fairlead_m).norm();
    const double l0 = line.unstretched_length_m();
    if (l0 <= 0) continue;  // not yet set (pretension inverse problem pending)
    const double strain = distance / l0 - 1.0;
    const double at_mbl = line.stretched_length(line.mbl_N()) / l0 - 1.0;
    if (strain > at_mbl)
      throw InputError(design_->file, "/lines/" + std::to_string(i),
                       "line " + std::to_string(line.id) + " is too short: unstretched length " + fmt(l0, 2) +
                           " m cannot reach its hook " + fmt(distance, 2) + " m away without exceeding its MBL (needs " +
                           fmt(100 * strain, 2) + " % strain, " + fmt(100 * at_mbl, 2) + " % at MBL)");
  }
}

void MooringModel::set_element_std(ElementMotionStd e) {
  auto check = [&](const std::vector<double>& v, std::size_t n, const char* what) {
    if (!v.empty() && v.size() != n)
      throw ModelError(std::string("equivalent linearisation: ") + what + " std has " + std::to_string(v.size()) +
                       " entries for " + std::to_string(n) + " elements");
    for (double x : v)
      if (!(std::isfinite(x) && x >= 0))
        throw ModelError(std::string("equivalent linearisation: ") + what + " std " + fmt(x, 6) + " m must be finite and >= 0");
  };
  check(e.line_distance_m, lines_.size(), "line distance");
  check(e.fender_deflection_m, design_->jetty.fenders.size(), "fender deflection");
  element_std_ = std::move(e);
  // Tabulate once what the expectations evaluate at >= 256 quadrature nodes per line and statics
  // iteration (issue 9: a Newton solve over the segments at each node was 66 % of an equivalent
  // optimiser evaluation, docs/optimisation.md §1). Tables of unchanged lines are kept: the passes
  // of a fixed point and the sea states of one model reuse them.
  const bool smoothed = std::any_of(element_std_.line_distance_m.begin(), element_std_.line_distance_m.end(),
                                    [](double s) { return s > 0; });
  if (!element_std_.tabulated_line_laws || !smoothed) return;
  if (line_laws_.size() != lines_.size()) line_laws_.assign(lines_.size(), LineLawTable());
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (line_laws_[i].tabulates(lines_[i])) continue;
    try {
      line_laws_[i] = LineLawTable(lines_[i]);
    } catch (const std::invalid_argument&) {
      // A law the table cannot represent (no finite stiffness at zero tension): this line keeps
      // its Newton law, as without tables, and line_law_tables() gives none.
      line_laws_[i] = LineLawTable();
    }
  }
}

const std::vector<LineLawTable>* MooringModel::line_law_tables() const {
  if (line_laws_.size() != lines_.size() || lines_.empty()) return nullptr;
  for (std::size_t i = 0; i < lines_.size(); ++i)
    if (!line_laws_[i].tabulates(lines_[i])) return nullptr;
  return &line_laws_;
}

double MooringModel::line_tension(std::size_t i, double distance_m, double* stiffness_N_m) const {
  const double s = i < element_std_.line_distance_m.size() ? element_std_.line_distance_m[i] : 0.0;
  if (!(s > 0)) return lines_[i].tension(distance_m, stiffness_N_m);
  // The table when set_element_std built it and the line still has its segments (lines() may have
  // changed them since): otherwise the Newton law, which is always right.
  const bool table = element_std_.tabulated_line_laws && i < line_laws_.size() && line_laws_[i].tabulates(lines_[i]);
  const GaussianLinearisation g =
      table ? line_laws_[i].expected_tension(distance_m, s) : lines_[i].expected_tension(distance_m, s);
  if (stiffness_N_m) *stiffness_N_m = g.equivalent_stiffness;
  if (element_std_.expected_forces) return g.expected_force;
  return table ? line_laws_[i].tension(distance_m) : lines_[i].tension(distance_m);
}

double MooringModel::fender_reaction(std::size_t i, double deflection_m, double* stiffness_N_m) const {
  const Fender& f = design_->jetty.fenders[i];
  const double s = i < element_std_.fender_deflection_m.size() ? element_std_.fender_deflection_m[i] : 0.0;
  if (!(s > 0)) return f.reaction(deflection_m, stiffness_N_m);
  const GaussianLinearisation g = f.expected_reaction(deflection_m, s);
  if (stiffness_N_m) *stiffness_N_m = g.equivalent_stiffness;
  return element_std_.expected_forces ? g.expected_force : f.reaction(deflection_m);
}

Eigen::VectorXd MooringModel::forces(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>* tangent,
                                     bool include_hydrostatics) const {
  const int n = dof_count();
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  Triplets trip;
  const Vec3 G = cog0_ + u.head<3>();
  Mat3 dR[3];
  const Mat3 R = rotation_matrix(u[3], u[4], u[5]);
  rotation_matrix_derivatives(u[3], u[4], u[5], dR[0], dR[1], dR[2]);
  const Mat32& P = horizontal_embedding();
  const auto& dolphins = design_->jetty.dolphins;

  // --- lines: straight, tension-only springs from fairlead p to hook h.
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const MooringLine& line = lines_[i];
    const int j = line.dolphin_index;
    const int dj = 6 + 2 * j;
    const Vec3 r = fairlead_ship_frame(static_cast<int>(i));
    const Vec3 a = R * r;
    const Vec3 p = G + a;
    const Vec3 h = dolphins[j].hook_position_m + P * u.segment<2>(dj);
    const Vec3 dvec = h - p;
    const double D = dvec.norm();
    const Vec3 e = dvec / D;
    double dT = 0;
    const double T = line_tension(i, D, &dT);
    const Vec3 f = T * e;
    F.head<3>() += f;
    F.segment<3>(3) += a.cross(f);
    F.segment<2>(dj) -= f.head<2>();
    if (tangent && (T > 0 || dT > 0)) {
      const Mat3 S = dT * e * e.transpose() + (T / D) * (Mat3::Identity() - e * e.transpose());
      Mat36 Jp = Mat36::Zero(), Ja = Mat36::Zero();
      Jp.leftCols<3>() = Mat3::Identity();
      for (int k = 0; k < 3; ++k) Ja.col(3 + k) = Jp.col(3 + k) = dR[k] * r;
      const Mat36 df_dus = -S * Jp;
      const Mat32 df_dd = S * P;
      add_block(trip, 0, 0, df_dus);
      add_block(trip, 0, dj, df_dd);
      const Eigen::Matrix<double, 3, 6> dm_dus = -skew(f) * Ja + skew(a) * df_dus;
      add_block(trip, 3, 0, dm_dus);
      add_block(trip, 3, dj, Mat32(skew(a) * df_dd));
      add_block(trip, dj, 0, Eigen::Matrix<double, 2, 6>(-P.transpose() * df_dus));
      add_block(trip, dj, dj, Eigen::Matrix2d(-P.transpose() * df_dd));
    }
  }

  // --- dolphins: linear horizontal springs.
  for (std::size_t j = 0; j < dolphins.size(); ++j) {
    const int dj = 6 + 2 * static_cast<int>(j);
    const double k = dolphins[j].horizontal_stiffness_N_m;
    F.segment<2>(dj) -= k * u.segment<2>(dj);
    if (tangent) {
      trip.emplace_back(dj, dj, k);
      trip.emplace_back(dj + 1, dj + 1, k);
    }
  }

  // --- fenders: compression-only, pressing on the flat ship side (plane y = sigma B/2 in the
  // ship frame); the face point is carried by the dolphin head.
  const double sigma = design_->berth.side == "port" ? 1.0 : -1.0;
  const double half_beam = 0.5 * design_->ship.beam_m;
  const Vec3 ey = Vec3::UnitY();
  for (std::size_t fi = 0; fi < design_->jetty.fenders.size(); ++fi) {
    const Fender& fender = design_->jetty.fenders[fi];
    const int dj = 6 + 2 * fender.dolphin_index;
    const Vec3 pf = fender.face_position_m + P * u.segment<2>(dj);
    const Vec3 s = R.transpose() * (pf - G);
    const double delta = half_beam - sigma * s.y();
    double kf = 0;
    const double reaction = fender_reaction(fi, delta, &kf);
    if (reaction <= 0 && kf <= 0) continue;
    const Vec3 nf = -sigma * (R * ey);
    const Vec3 f = reaction * nf;
    const Vec3 a = pf - G;
    F.head<3>() += f;
    F.segment<3>(3) += a.cross(f);
    F.segment<2>(dj) -= f.head<2>();
    if (tangent) {
      const DeflectionGradient ddelta = fender_deflection_gradient(R, dR, sigma, pf - G);
      const Eigen::Matrix<double, 1, 6>& ddelta_dus = ddelta.ship;
      const Eigen::Matrix<double, 1, 2>& ddelta_dd = ddelta.dolphin;
      Mat36 dn_dus = Mat36::Zero();
      for (int k = 0; k < 3; ++k) dn_dus.col(3 + k) = -sigma * dR[k] * ey;
      const Mat36 df_dus = kf * nf * ddelta_dus + reaction * dn_dus;
      const Mat32 df_dd = kf * nf * ddelta_dd;
      Mat36 da_dus = Mat36::Zero();
      da_dus.leftCols<3>() = -Mat3::Identity();
      add_block(trip, 0, 0, df_dus);
      add_block(trip, 0, dj, df_dd);
      add_block(trip, 3, 0, Mat36(-skew(f) * da_dus + skew(a) * df_dus));
      add_block(trip, 3, dj, Mat32(-skew(f) * P + skew(a) * df_dd));
      add_block(trip, dj, 0, Eigen::Matrix<double, 2, 6>(-P.transpose() * df_dus));
      add_block(trip, dj, dj, Eigen::Matrix2d(-P.transpose() * df_dd));
    }
  }

  // --- hydrostatics (linear about the free-floating position at this water level) and the
  // constant external load.
  if (include_hydrostatics) {
    F.head<6>() -= hydrostatic_ * u.head<6>();
    if (tangent) add_block(trip, 0, 0, Mat6(-hydrostatic_));
  }
  F.head<6>() += condition_.external_force;

  if (tangent) {
    tangent->resize(n, n);
    tangent->setFromTriplets(trip.begin(), trip.end());
  }
  return F;
}

std::vector<LineState> MooringModel::line_states(const Eigen::VectorXd& u) const {
  std::vector<LineState> out;
  const Vec3 G = cog0_ + u.head<3>();
  const Mat3 R = rotation_matrix(u[3], u[4], u[5]);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const MooringLine& line = lines_[i];
    LineState s;
    s.id = line.id;
    s.group = line.group;
    const LineEnds ends = line_ends(*this, i, G, R, u);
    s.fairlead_m = ends.fairlead_m;
    s.hook_m = ends.hook_m;
    const Vec3 dvec = s.hook_m - s.fairlead_m;
    s.distance_m = dvec.norm();
    s.unstretched_length_m = line.unstretched_length_m();
    s.tension_N = line_tension(i, s.distance_m, &s.axial_stiffness_N_m);
    s.slack = s.tension_N <= 0;
    const Vec3 e_ship = R.transpose() * (dvec / s.distance_m);
    s.horizontal_angle_deg = units::to_deg(std::atan2(e_ship.y(), e_ship.x()));
    s.vertical_angle_deg = units::to_deg(std::asin(std::clamp(-dvec.z() / s.distance_m, -1.0, 1.0)));
    s.utilisation_pct_mbl = 100.0 * s.tension_N / line.mbl_N();
    s.utilisation_pct_wll = 100.0 * s.tension_N / line.working_load_limit_N();
    out.push_back(s);
  }
  return out;
}

std::vector<FenderState> MooringModel::fender_states(const Eigen::VectorXd& u) const {
  std::vector<FenderState> out;
  const Vec3 G = cog0_ + u.head<3>();
  const Mat3 R = rotation_matrix(u[3], u[4], u[5]);
  const double sigma = design_->berth.side == "port" ? 1.0 : -1.0;
  for (std::size_t fi = 0; fi < design_->jetty.fenders.size(); ++fi) {
    const Fender& fender = design_->jetty.fenders[fi];
    FenderState s;
    s.id = fender.id;
    const Vec3 pf = fender.face_position_m + horizontal_embedding() * u.segment<2>(6 + 2 * fender.dolphin_index);
    const Vec3 local = R.transpose() * (pf - G);
    s.deflection_m = 0.5 * design_->ship.beam_m - sigma * local.y();
    s.force_N = fender_reaction(fi, s.deflection_m, &s.stiffness_N_m);
    s.in_contact = s.deflection_m > 0;
    s.friction_capacity_N = fender.type->friction_coefficient * s.force_N;
    const double rated = fender.units * fender.type->rated_reaction_N;
    s.utilisation_pct_rated = rated > 0 ? 100.0 * s.force_N / rated : 0.0;
    out.push_back(s);
  }
  return out;
}

Mat6 condense_dolphins(const Eigen::SparseMatrix<double>& K, Eigen::MatrixXd* dolphin_response) {
  const int n = static_cast<int>(K.rows());
  const int nd = n - 6;
  const Eigen::MatrixXd Kdense = Eigen::MatrixXd(K);
  const Mat6 Kss = Kdense.topLeftCorner<6, 6>();
  if (nd == 0) {
    if (dolphin_response) dolphin_response->resize(0, 6);
    return Kss;
  }
  const Eigen::MatrixXd Ksd = Kdense.topRightCorner(6, nd);
  const Eigen::MatrixXd Kds = Kdense.bottomLeftCorner(nd, 6);
  const Eigen::SparseMatrix<double> Kdd = K.bottomRightCorner(nd, nd);
  const detail::SparseCholesky chol(Kdd);
  const Eigen::MatrixXd T = -chol.solve(Kds);  // dolphin displacement per unit ship displacement
  if (dolphin_response) *dolphin_response = T;
  return Kss + Ksd * T;
}

namespace {

// Dominant degree of freedom of a mode shape (rotations scaled by 100 m).
int dominant_dof(const Vec6& v) {
  int best = 0;
  double m = -1;
  for (int k = 0; k < 6; ++k) {
    const double s = std::abs(v[k]) * (k >= 3 ? 100.0 : 1.0);
    if (s > m) {
      m = s;
      best = k;
    }
  }
  return best;
}

void check_restraint(const Mat6& K, const MooringModel& model) {
  // An unrestrained degree of freedom shows as a (near) zero singular value of the 6x6 stiffness
  // (rotations scaled to forces at 100 m so that the scales are comparable).
  Vec6 scale;
  scale << 1, 1, 1, 0.01, 0.01, 0.01;
  const Mat6 Ks = scale.asDiagonal() * K * scale.asDiagonal();
  Eigen::JacobiSVD<Mat6> svd(Ks, Eigen::ComputeFullV);
  const auto sv = svd.singularValues();
  if (sv[5] <= 1e-9 * sv[0]) {
    // Name every degree of freedom that dominates a (near) null mode.
    std::string names;
    std::array<bool, 6> named{};
    for (int k = 5; k >= 0 && sv[k] <= 1e-9 * sv[0]; --k) {
      const int dof = dominant_dof(svd.matrixV().col(k));
      if (named[dof]) continue;
      named[dof] = true;
      names += (names.empty() ? "" : ", ") + std::string(kModeNames[dof]);
    }
    std::string slack;
    const auto states = model.line_states(Eigen::VectorXd::Zero(model.dof_count()));
    for (const auto& s : states)
      if (s.slack) slack += (slack.empty() ? "" : ", ") + std::to_string(s.id);
    throw ModelError(ModelErrorCode::unrestrained, "unrestrained degree(s) of freedom: " + names +
                     ": no line, fender or hydrostatic stiffness acts there" +
                     (slack.empty() ? std::string("") : " (slack lines at the start: " + slack + ")"));
  }
}

Equilibrium solve_equilibrium_unchecked(const MooringModel& model, const StaticOptions& options,
                                        const Eigen::VectorXd* initial_state);

}  // namespace

Equilibrium solve_equilibrium(const MooringModel& model, const StaticOptions& options,
                              const Eigen::VectorXd* initial_state) {
  require_valid(options, "solve_equilibrium options");
  if (!options.check_line_lengths) return solve_equilibrium_unchecked(model, options, initial_state);
  // A line too short for its hook is bad input, but only at the equilibrium: from the reference
  // position a stiff line (wire, or any line stiffened x 1.8 and more) can need more than its strain
  // at MBL while the ship's equilibrium offset of a few decimetres leaves it well below (issue 9).
  // When the iteration itself fails, the reach from the reference position names the likely cause.
  Equilibrium eq;
  try {
    eq = solve_equilibrium_unchecked(model, options, initial_state);
  } catch (const ModelError&) {
    model.check_line_lengths();
    throw;
  }
  model.check_line_lengths(&eq.state);
  return eq;
}

namespace {

Equilibrium solve_equilibrium_unchecked(const MooringModel& model, const StaticOptions& options,
                                        const Eigen::VectorXd* initial_state) {
  const int n = model.dof_count();
  Eigen::VectorXd u = initial_state ? *initial_state : Eigen::VectorXd::Zero(n);
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd F = model.forces(u, &K, options.include_hydrostatics);
  if (!initial_state) check_restraint(condense_dolphins(K), model);

  Equilibrium eq;
  int it = 0;
  // Pseudo-transient continuation (Kelley & Keyes, SIAM J. Numer. Anal. 35, 1998): where the
  // Newton line search cannot reduce |F| (a buckling fender past its peak: the residual must grow
  // before the ship reaches the next branch) the step solves (K + 2 D / dt) du = F, D the tangent's
  // diagonal magnitude, a damped pseudo-dynamic step that follows the load through the
  // snap-through to a stable state; dt (>= 1, the shift at most twice the diagonal) grows as the
  // residual falls (switched evolution relaxation) and Newton resumes above 1e4.
  double ptc_dt = 0.0;  // 0: Newton
  double ptc_residual = 0.0;
  for (; it < options.max_iterations; ++it) {
    if (!F.allFinite()) throw ModelError(ModelErrorCode::not_converged, "non-finite forces during the equilibrium iteration (iteration " + std::to_string(it) + ")");
    if (scaled_residual(F) < options.force_tolerance_N) break;
    // Newton step K du = F by condensation: the dolphin block by sparse Cholesky.
    Eigen::VectorXd du(n);
    {
      const int nd = n - 6;
      const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
      if (nd > 0) {
        const detail::SparseCholesky chol(K.bottomRightCorner(nd, nd));
        const Eigen::MatrixXd rhs = [&] {
          Eigen::MatrixXd r(nd, 7);
          r.leftCols(6) = Kd.bottomLeftCorner(nd, 6);
          r.col(6) = F.tail(nd);
          return r;
        }();
        const Eigen::MatrixXd X = chol.solve(rhs);  // K_dd^-1 [K_ds, F_d]
        Mat6 Kc = Kd.topLeftCorner<6, 6>() - Kd.topRightCorner(6, nd) * X.leftCols(6);
        if (ptc_dt > 0)
          for (int i = 0; i < 6; ++i) Kc(i, i) += (2.0 * std::abs(Kc(i, i)) + 1e-6) / ptc_dt;
        const Vec6 Fc = F.head<6>() - Kd.topRightCorner(6, nd) * X.col(6);
        Eigen::FullPivLU<Mat6> lu(Kc);
        if (!lu.isInvertible()) {
          check_restraint(Kc, model);
          throw ModelError(ModelErrorCode::singular_system, "singular stiffness during the equilibrium iteration");
        }
        du.head<6>() = lu.solve(Fc);
        du.tail(nd) = X.col(6) - X.leftCols(6) * du.head<6>();
      } else {
        du = Eigen::MatrixXd(K).fullPivLu().solve(F);
      }
    }
    if (ptc_dt > 0) {
      // Pseudo-transient step: taken whole, at most 0.05 m (rotations as 100 m arms).
      double big = 0;
      for (int i = 0; i < 6; ++i) big = std::max(big, std::abs(du[i]) * (i >= 3 ? 100.0 : 1.0));
      if (big > 0.05) du *= 0.05 / big;
      u += du;
      F = model.forces(u, &K, options.include_hydrostatics);
      const double r = F.norm();
      ptc_dt = std::max(1.0, ptc_dt * std::clamp(ptc_residual / std::max(r, 1e-300), 0.3, 3.0));
      ptc_residual = r;
      if (ptc_dt > 1e4) ptc_dt = 0.0;  // back to Newton
      continue;
    }
    // Backtracking line search on the residual (contact changes make the model only piecewise smooth).
    const double r0 = F.norm();
    double step = 1.0;
    Eigen::VectorXd u_try, F_try;
    Eigen::SparseMatrix<double> K_try;
    for (int ls = 0; ls < 12; ++ls) {
      u_try = u + step * du;
      F_try = model.forces(u_try, &K_try, options.include_hydrostatics);
      if (F_try.allFinite() && F_try.norm() < (1 - 1e-4 * step) * r0) break;
      step *= 0.5;
    }
    if (!(F_try.allFinite() && F_try.norm() < r0) && scaled_residual(F) >= 100 * options.force_tolerance_N) {
      // No descent along the Newton direction far from a root (below 100 x the tolerance the
      // stalled step is accepted as before): pseudo-transient steps from here.
      ptc_dt = 1.0;
      ptc_residual = r0;
      continue;
    }
    u = u_try;
    F = F_try;
    K = K_try;
    if (step * du.norm() < options.step_tolerance_m && scaled_residual(F) < 100 * options.force_tolerance_N) break;
  }
  eq.iterations = it;
  eq.residual_norm = scaled_residual(F);
  if (eq.residual_norm >= 100 * options.force_tolerance_N || it >= options.max_iterations) {
    std::string slack, open;
    for (const auto& s : model.line_states(u))
      if (s.slack) slack += (slack.empty() ? "" : ", ") + std::to_string(s.id);
    for (const auto& s : model.fender_states(u))
      if (!s.in_contact) open += (open.empty() ? "" : ", ") + s.id;
    throw ModelError(ModelErrorCode::not_converged, "equilibrium did not converge after " + std::to_string(it) + " iterations (largest residual " +
                     fmt(eq.residual_norm / 1000.0, 3) + " kN); slack lines: " + (slack.empty() ? "none" : slack) +
                     "; fenders out of contact: " + (open.empty() ? "none" : open));
  }

  eq.condition = model.condition();
  eq.loading = model.loading();
  eq.state = u;
  eq.displacement = u.head<6>();
  eq.dolphin_displacement_m = u.tail(n - 6);
  eq.hydrostatic_stiffness = hydrostatic_stiffness(model.loading(), model.design().water_density_kg_m3);
  eq.mass = rigid_body_mass(model.loading());
  eq.added_mass_estimate = Mat6(model.design().added_mass.factors.asDiagonal()) * eq.mass;

  // Mooring stiffness (no hydrostatics) condensed, and the dolphin response for the Jacobians.
  Eigen::SparseMatrix<double> Km;
  model.forces(u, &Km, false);
  Eigen::MatrixXd Td;
  eq.mooring_stiffness = condense_dolphins(Km, &Td);

  // Stability (buckling fenders, issue 15): the equilibrium is stable when the total tangent
  // stiffness is positive definite. A fender on the falling branch of its curve adds a negative
  // stiffness; where the lines, dolphins and the other fenders do not outweigh it, the ship would
  // snap through to another equilibrium.
  {
    Vec6 scale;
    scale << 1, 1, 1, 0.01, 0.01, 0.01;
    Mat6 total = eq.mooring_stiffness;
    if (options.include_hydrostatics) total += eq.hydrostatic_stiffness;
    const Mat6 ks = scale.asDiagonal() * total * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Mat6> es(Mat6(0.5 * (ks + ks.transpose())));
    eq.min_stiffness_eigenvalue_N_m = es.eigenvalues()[0];
    eq.stable = es.eigenvalues()[0] > 0.0;
    if (!eq.stable) {
      const int dof = dominant_dof(es.eigenvectors().col(0));
      eq.warnings.push_back(warning("equilibrium_unstable", kModeNames[dof],
                                    "the static equilibrium is unstable: the total stiffness has a negative eigenvalue " +
                                        fmt(es.eigenvalues()[0] / 1000.0, 1) + " kN/m (mode mostly " + kModeNames[dof] +
                                        "; a fender on the falling branch of its reaction curve): the ship would snap "
                                        "through to another equilibrium",
                                    es.eigenvalues()[0], 0.0, "N/m"));
    }
  }

  eq.lines = model.line_states(u);
  eq.fenders = model.fender_states(u);
  for (std::size_t k = 0; k < eq.fenders.size(); ++k) {
    const FenderState& s = eq.fenders[k];
    if (!(s.stiffness_N_m < 0.0)) continue;
    // Negative tangent on the falling branch: the same reaction is reached at other deflections
    // of the curve, so other equilibria may exist (the one found depends on the start).
    const Fender& fender = model.design().jetty.fenders[k];
    std::string others;
    for (double d : fender.type->reaction_of_deflection.solutions(s.force_N / fender.units))
      if (std::abs(d - s.deflection_m) > 1e-6) others += (others.empty() ? "" : ", ") + fmt(d, 3) + " m";
    eq.warnings.push_back(warning("fender_negative_stiffness", "fender " + s.id,
                                  "fender " + s.id + " is on the falling branch of its reaction curve at " +
                                      fmt(s.deflection_m, 3) + " m (stiffness " + fmt(s.stiffness_N_m / 1000.0, 1) +
                                      " kN/m); its reaction " + fmt(s.force_N / 1000.0, 1) +
                                      " kN is also reached at " + (others.empty() ? std::string("no other deflection") : others) +
                                      ": the equilibrium may not be unique",
                                  s.stiffness_N_m, 0.0, "N/m"));
  }
  const Mat3 R = rotation_matrix(u[3], u[4], u[5]);
  Mat3 dR[3];
  rotation_matrix_derivatives(u[3], u[4], u[5], dR[0], dR[1], dR[2]);
  const Mat32& P = horizontal_embedding();
  for (std::size_t i = 0; i < eq.lines.size(); ++i) {
    LineState& s = eq.lines[i];
    const MooringLine& line = model.lines()[i];
    const Vec3 e = (s.hook_m - s.fairlead_m) / s.distance_m;
    const Vec3 r = model.fairlead_ship_frame(static_cast<int>(i));
    Eigen::Matrix<double, 1, 6> dD_dus;
    dD_dus.head<3>() = -e.transpose();
    for (int k = 0; k < 3; ++k) dD_dus(3 + k) = -e.dot(dR[k] * r);
    const Eigen::Matrix<double, 1, 2> dD_dd = e.transpose() * P;
    const int dj = 2 * line.dolphin_index;
    const Eigen::Matrix<double, 1, 6> total = dD_dus + dD_dd * Td.middleRows(dj, 2);
    s.distance_jacobian = total.transpose();
    s.tension_jacobian = s.axial_stiffness_N_m * total.transpose();
    // Report eq. B.4/B.5: k_i f f^T with directional cosines at the fairlead.
    Vec6 g;
    g.head<3>() = e;
    g.tail<3>() = (R * r).cross(e);
    eq.mooring_stiffness_b4 += s.axial_stiffness_N_m * g * g.transpose();
    const std::string line_name = "line " + std::to_string(s.id);
    if (s.slack)
      eq.warnings.push_back(warning("line_slack", line_name, line_name + " (" + s.group + ") is slack", s.tension_N, 0.0, "N"));
    // Working load limit per material of the governing segment (MEG4: 55 % steel wire, 50 % synthetic).
    const LineSegment* governing = nullptr;
    line.working_load_limit_N(&governing);
    if (governing && s.utilisation_pct_wll > 100.0) {
      const WorkingLoadLimit wll = working_load_limit(governing->type->material);
      eq.warnings.push_back(warning("line_over_wll", line_name,
                                    line_name + " at " + fmt(s.utilisation_pct_mbl, 1) +
                                        " % MBL exceeds the working load limit of its " + governing->type->name + " (" +
                                        wll.material + ") segment, " + fmt(100.0 * wll.fraction_of_mbl, 0) +
                                        " % MBL (" + wll.source + ")",
                                    s.utilisation_pct_wll, 100.0, "% WLL"));
    }
  }
  const double sigma = model.design().berth.side == "port" ? 1.0 : -1.0;
  for (std::size_t k = 0; k < eq.fenders.size(); ++k) {
    FenderState& s = eq.fenders[k];
    const Fender& fender = model.design().jetty.fenders[k];
    const Vec3 G = model.reference_cog_m() + u.head<3>();
    const Vec3 pf = fender.face_position_m + P * u.segment<2>(6 + 2 * fender.dolphin_index);
    const DeflectionGradient dd = fender_deflection_gradient(R, dR, sigma, pf - G);
    const Eigen::Matrix<double, 1, 6> total = dd.ship + dd.dolphin * Td.middleRows(2 * fender.dolphin_index, 2);
    s.deflection_jacobian = total.transpose();
    s.force_jacobian = s.stiffness_N_m * total.transpose();
    if (s.in_contact) {
      Vec6 g;
      const Vec3 nf = -sigma * (R * Vec3::UnitY());
      g.head<3>() = nf;
      g.tail<3>() = (pf - G).cross(nf);
      eq.mooring_stiffness_b4 += s.stiffness_N_m * g * g.transpose();
    } else {
      eq.warnings.push_back(warning("fender_out_of_contact", "fender " + s.id,
                                    "fender " + s.id + " is out of contact (gap " + fmt(-s.deflection_m, 3) + " m)",
                                    s.deflection_m, 0.0, "m"));
    }
    if (s.deflection_m > fender.type->rated_deflection_m)
      eq.warnings.push_back(warning("fender_over_rated_deflection", "fender " + s.id,
                                    "fender " + s.id + " deflection " + fmt(s.deflection_m, 3) + " m exceeds its rated " +
                                        fmt(fender.type->rated_deflection_m, 3) + " m (" + fender.type->rating_source + ")",
                                    s.deflection_m, fender.type->rated_deflection_m, "m"));
    // Rated reaction of the units behind the panel (criterion and its source: FenderType).
    const double rated_N = fender.units * fender.type->rated_reaction_N;
    if (rated_N > 0 && s.force_N > rated_N)
      eq.warnings.push_back(warning("fender_over_rated_reaction", "fender " + s.id,
                                    "fender " + s.id + " reaction " + fmt(s.force_N / 1000.0, 4) +
                                        " kN exceeds its rated " + fmt(rated_N / 1000.0, 4) + " kN (" +
                                        fender.type->rating_source + ")",
                                    s.force_N, rated_N, "N"));
  }
  return eq;
}

}  // namespace

PretensionResult set_lengths_from_pretension(Design& design, const StaticOptions& options) {
  require_valid(options, "set_lengths_from_pretension options");
  PretensionResult result;
  BerthCondition ref;
  ref.water_level_m = design.pretension_reference.water_level_m;
  ref.loading_pct = design.pretension_reference.loading_pct;
  MooringModel model(design, ref);
  auto& lines = model.lines();
  std::vector<int> targeted;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].pretension_N && lines[i].free_segment()) targeted.push_back(static_cast<int>(i));
  result.free_length_m.assign(lines.size(), std::numeric_limits<double>::quiet_NaN());
  if (targeted.empty()) return result;

  // The free-segment length that gives line i its target tension over a fairlead-hook distance D.
  auto length_for_target = [&](int i, double D) {
    const MooringLine& line = lines[i];
    const double T = *line.pretension_N;
    double fixed = 0;
    for (const auto& s : line.segments)
      if (!s.length_from_pretension) fixed += s.unstretched_length_m * (1 + s.type->strain(T));
    return std::make_pair((D - fixed) / (1 + line.free_segment()->type->strain(T)), fixed);
  };
  // First guess: lengths that give the target tension at the reference position.
  for (int i : targeted) {
    MooringLine& line = lines[i];
    const Vec3 p = model.reference_cog_m() + model.fairlead_ship_frame(i);
    const double D = (design.jetty.dolphins[line.dolphin_index].hook_position_m - p).norm();
    const double T = *line.pretension_N;
    if (!(T < line.mbl_N()))
      throw InputError(design.file, "/lines/" + std::to_string(i) + "/pretension",
                       "line " + std::to_string(line.id) + ": pretension " + fmt(T / 1000, 1) +
                           " kN is not below the line's MBL " + fmt(line.mbl_N() / 1000, 1) + " kN");
    const auto [l, fixed] = length_for_target(i, D);
    if (!(l > 0.5))
      throw InputError(design.file, "/lines/" + std::to_string(i) + "/segments",
                       "line " + std::to_string(line.id) + ": its fixed segments (" + fmt(fixed, 2) +
                           " m stretched) are longer than the fairlead-hook distance " + fmt(D, 2) +
                           " m at the pretension reference state");
    line.free_segment()->unstretched_length_m = l;
  }

  // The reach check belongs to the lengths the user gave and to this first guess (each targeted
  // line reaches its hook at its target tension from the reference position). The iterates below
  // are not checked: the ship's equilibrium moves away from the reference position, so a converged
  // stiff line (stiffness x 1.8 and more, issue 9) can be too short to reach its hook from there
  // although it holds exactly its target at equilibrium; the targets themselves are held to the
  // MBL once converged.
  if (options.check_line_lengths) model.check_line_lengths();
  StaticOptions iterate_options = options;
  iterate_options.check_line_lengths = false;
  const int m = static_cast<int>(targeted.size());
  Eigen::VectorXd state;
  for (int it = 0; it < 60; ++it) {
    const Equilibrium eq = solve_equilibrium(model, iterate_options, it == 0 ? nullptr : &state);
    state = eq.state;
    Eigen::VectorXd r(m);
    for (int a = 0; a < m; ++a) r[a] = eq.lines[targeted[a]].tension_N - *lines[targeted[a]].pretension_N;
    result.max_error_N = r.cwiseAbs().maxCoeff();
    result.iterations = it;
    if (result.max_error_N < 1.0) break;
    // Sensitivities: J_ab = dT_a/dL_b = delta_ab b_b + T'_a dD_a/du . du/dL_b, du/dL_b = K^-1 g_b b_b,
    // g_b = dF/dT_b (generalised direction of line b), b_b = dT_b/dL_b at fixed distance.
    Eigen::SparseMatrix<double> K;
    model.forces(state, &K, options.include_hydrostatics);
    const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Kd);
    const int n = model.dof_count();
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, m);
    Eigen::VectorXd b(m);
    for (int a = 0; a < m; ++a) {
      const int i = targeted[a];
      const LineState& s = eq.lines[i];
      const Vec3 e = (s.hook_m - s.fairlead_m) / s.distance_m;
      const Vec3 arm = s.fairlead_m - (model.reference_cog_m() + state.head<3>());
      g.block<3, 1>(0, a) = e;
      g.block<3, 1>(3, a) = arm.cross(e);
      g.block<2, 1>(6 + 2 * lines[i].dolphin_index, a) = -e.head<2>();
      b[a] = -(1 + lines[i].free_segment()->type->strain(s.tension_N)) * s.axial_stiffness_N_m;
    }
    const Eigen::MatrixXd du = lu.solve(g * b.asDiagonal());
    Eigen::MatrixXd J = b.asDiagonal();
    for (int a = 0; a < m; ++a) {
      // dT_a/du = T'_a dD_a/du and dD_a/du = -g_a^T (exact for the translations and dolphins; for the
      // rotations it is the small-angle form, which is fine for a Newton iteration).
      J.row(a) += -eq.lines[targeted[a]].axial_stiffness_N_m * g.col(a).transpose() * du;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    Eigen::MatrixXd A = JtJ;
    A.diagonal() *= 1.0 + 1e-6;
    Eigen::VectorXd dl = -A.ldlt().solve(J.transpose() * r);
    const double maxstep = dl.cwiseAbs().maxCoeff();
    if (maxstep > 1.0) dl *= 1.0 / maxstep;
    for (int a = 0; a < m; ++a) lines[targeted[a]].free_segment()->unstretched_length_m += dl[a];
    // A targeted line gone slack has no tension sensitivity (its Jacobian row is zero) and the
    // Newton step cannot take it up again: stiff lines (x 4) do that once the ship moves to its
    // equilibrium. Re-take it to its target over its present distance, as the first guess did.
    for (int a = 0; a < m; ++a)
      if (eq.lines[targeted[a]].slack)
        lines[targeted[a]].free_segment()->unstretched_length_m = length_for_target(targeted[a], eq.lines[targeted[a]].distance_m).first;
  }
  if (result.max_error_N >= 1.0) {
    result.warnings.push_back(warning("pretension_not_reached", "pretension",
                                      "pretension targets not reached to 1 N (largest miss " +
                                          fmt(result.max_error_N / 1000, 3) +
                                          " kN): the targets may not be in equilibrium (the surge components of the "
                                          "line pretensions must balance: fender friction is not in the static model)",
                                      result.max_error_N, 1.0, "N"));
  }
  for (int i : targeted) {
    result.free_length_m[i] = lines[i].free_segment()->unstretched_length_m;
    design.lines[i].free_segment()->unstretched_length_m = result.free_length_m[i];
  }
  return result;
}

Vec6 natural_periods_s(const Mat6& mass, const Mat6& stiffness, std::vector<std::string>* notes) {
  Eigen::GeneralizedEigenSolver<Mat6> ges(stiffness, mass);
  Vec6 periods = Vec6::Constant(std::numeric_limits<double>::infinity());
  // Labels by kinetic energy, clearest mode first (mooring/mode_labels.hpp), not in the solver's
  // output order.
  Mat6 fractions;
  Vec6 omega2;
  for (int k = 0; k < 6; ++k) {
    omega2[k] = ges.eigenvalues()[k].real();
    fractions.col(k) = mode_energy_fractions(mass, ges.eigenvectors().col(k).real());
  }
  const std::array<int, 6> label = label_modes(fractions);
  for (int dof = 0; dof < 6; ++dof) {
    const double w2 = omega2[label[dof]];
    if (w2 > 0) periods[dof] = 2 * units::pi / std::sqrt(w2);
    else if (notes) notes->push_back(std::string(kModeNames[dof]) + " has no restoring stiffness");
  }
  return periods;
}

std::vector<CaseOutcome<TideRow>> tide_study(const Design& design, const std::vector<double>& levels,
                                             const std::vector<double>& loadings, const StaticOptions& options) {
  require_valid(options, "tide_study options");
  BerthCondition ref;
  ref.water_level_m = design.pretension_reference.water_level_m;
  ref.loading_pct = design.pretension_reference.loading_pct;
  const Equilibrium eq0 = solve_equilibrium(MooringModel(design, ref), options);
  // Away from the reference state a line may be driven past its MBL: that is a result (warned
  // about), not bad input.
  StaticOptions study = options;
  study.check_line_lengths = false;
  std::vector<CaseOutcome<TideRow>> rows;
  for (double level : levels)
    for (double loading : loadings) {
      const std::string subject = "water level " + fmt(level, 2) + " m, loading " + fmt(loading, 0) + " %";
      rows.push_back(run_case<TideRow>(subject, [&] {
        BerthCondition c = ref;
        c.water_level_m = level;
        c.loading_pct = loading;
        const MooringModel model(design, c);
        const Equilibrium eq = solve_equilibrium(model, study, &eq0.state);
        TideRow row;
        row.water_level_m = level;
        row.loading_pct = loading;
        row.displacement = eq.displacement;
        for (std::size_t i = 0; i < eq.lines.size(); ++i)
          row.delta_tension_N.push_back(eq.lines[i].tension_N - eq0.lines[i].tension_N);
        row.warnings = eq.warnings;
        return row;
      }));
    }
  return rows;
}

}  // namespace moorspec

#include "moorspec/core/json_input.hpp"
#include <nlohmann/json.hpp>

namespace moorspec {

TideReferenceTable load_tide_reference(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  JsonView root(j, path);
  root.allow_only({"source", "reference", "cases", "rows"});
  TideReferenceTable t;
  t.source = root.string_or("source", path);
  JsonView ref = root.at("reference");
  ref.allow_only({"water_level_m", "loading_pct"});
  t.reference.water_level_m = ref.number("water_level_m", "m", -20, 20);
  t.reference.loading_pct = ref.number("loading_pct", "%", 0, 100);
  JsonView rows = root.at("rows");
  rows.expect_array(1);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    JsonView r = rows.at(i);
    r.allow_only({"case", "water_level_m", "loading_pct", "delta_tension_t"});
    TideReferenceTable::Row row;
    row.name = r.string_or("case", "case " + std::to_string(i + 1));
    row.water_level_m = r.number("water_level_m", "m", -20, 20);
    row.loading_pct = r.number("loading_pct", "%", 0, 100);
    for (double v : r.number_list("delta_tension_t", 1, "t", -1e4, 1e4)) row.delta_tension_N.push_back(units::tonnef_to_N(v));
    t.rows.push_back(row);
  }
  return t;
}

TideComparison compare_tide_table(const Design& design, const TideReferenceTable& table, const StaticOptions& options) {
  TideComparison c;
  BerthCondition ref;
  ref.water_level_m = table.reference.water_level_m;
  ref.loading_pct = table.reference.loading_pct;
  const Equilibrium eq0 = solve_equilibrium(MooringModel(design, ref), options);
  c.reference_k66_N_m_rad = eq0.mooring_stiffness(5, 5);
  StaticOptions study = options;
  study.check_line_lengths = false;
  double sse = 0;
  int count = 0;
  for (const auto& row : table.rows) {
    if (row.delta_tension_N.size() != design.lines.size())
      throw InputError("", "", "reference row \"" + row.name + "\" has " + std::to_string(row.delta_tension_N.size()) +
                                   " legs, the design " + std::to_string(design.lines.size()));
    BerthCondition bc = ref;
    bc.water_level_m = row.water_level_m;
    bc.loading_pct = row.loading_pct;
    const Equilibrium eq = solve_equilibrium(MooringModel(design, bc), study, &eq0.state);
    TideReferenceTable::Row m = row;
    for (std::size_t i = 0; i < eq.lines.size(); ++i) {
      m.delta_tension_N[i] = eq.lines[i].tension_N - eq0.lines[i].tension_N;
      const double e = units::N_to_tonnef(m.delta_tension_N[i] - row.delta_tension_N[i]);
      sse += e * e;
      c.max_abs_error_t = std::max(c.max_abs_error_t, std::abs(e));
      ++count;
    }
    append(c.warnings, eq.warnings, row.name + ": ");
    c.reference.push_back(row);
    c.model.push_back(m);
  }
  c.sum_squared_error_t2 = sse;
  c.rms_error_t = std::sqrt(sse / std::max(count, 1));
  return c;
}

}  // namespace moorspec

namespace moorspec {

bool StaticOptions::is_valid(std::string* why) const {
  return OptionCheck("StaticOptions", why)
      .in_range("max_iterations", max_iterations, 1, 100000)
      .greater("force_tolerance_N", force_tolerance_N, 0.0)
      .greater("step_tolerance_m", step_tolerance_m, 0.0);
}

}  // namespace moorspec
