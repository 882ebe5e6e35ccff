// Non-linear restoring of the moored ship from the statics' force function (report ch. 4.2.5).
#include "moorspec/timedomain/mooring_restoring.hpp"

#include <cmath>

namespace moorspec::timedomain {

MooringRestoring::MooringRestoring(const MooringModel& model, const Mat6& c, const Eigen::VectorXd& u0,
                                   const MooringRestoringOptions& o)
    : model_(&model), hydrostatic_(c), options_(o), u_(u0) {
  if (u_.size() != model.dof_count())
    throw ModelError("mooring restoring: initial state has " + std::to_string(u_.size()) + " entries, the model " +
                     std::to_string(model.dof_count()));
}

Eigen::VectorXd MooringRestoring::equilibrate(const Vec6& x, const Vec6& v, Eigen::VectorXd* friction_out) {
  const int n = model_->dof_count();
  const int nd = n - 6;
  u_.head<6>() = x;
  const auto& fenders = model_->design().jetty.fenders;
  Eigen::VectorXd f;
  Eigen::VectorXd friction;  // 3 per fender, earth axes
  auto friction_forces = [&](Eigen::VectorXd& F) {
    // Coulomb friction at each fender in contact, on the ship and (reaction) on its dolphin head.
    if (!options_.fender_friction) return;
    const std::vector<FenderState> states = model_->fender_states(u_);
    friction.setZero(3 * static_cast<Eigen::Index>(fenders.size()));
    const Vec3 G = model_->reference_cog_m() + x.head<3>();
    const Vec3 omega = v.tail<3>();  // small-angle angular velocity
    for (std::size_t i = 0; i < fenders.size(); ++i) {
      const FenderState& s = states[i];
      const double mu = fenders[i].type ? fenders[i].type->friction_coefficient : 0.0;
      if (!s.in_contact || s.force_N <= 0 || mu <= 0) continue;
      const int dj = 6 + 2 * fenders[i].dolphin_index;
      const Vec3 pf = fenders[i].face_position_m + Vec3(u_[dj], u_[dj + 1], 0.0);
      const Vec3 a = pf - G;
      const Vec3 normal = rotation_matrix(x[3], x[4], x[5]) * Vec3::UnitY();
      Vec3 vt = v.head<3>() + omega.cross(a);
      vt -= vt.dot(normal) * normal;
      const double speed = std::sqrt(vt.squaredNorm() + options_.friction_regularisation_m_s * options_.friction_regularisation_m_s);
      const Vec3 ff = -(mu * s.force_N / speed) * vt;
      friction.segment<3>(3 * static_cast<Eigen::Index>(i)) = ff;
      F.head<3>() += ff;
      F.segment<3>(3) += a.cross(ff);
      F.segment<2>(dj) -= ff.head<2>();
    }
  };
  for (int it = 0;; ++it) {
    const bool need_tangent = nd > 0;
    f = model_->forces(u_, need_tangent ? &tangent_ : nullptr, false);
    friction_forces(f);
    if (nd == 0) break;
    const Eigen::VectorXd r = f.tail(nd);
    if (r.lpNorm<Eigen::Infinity>() < options_.dolphin_force_tolerance_N) break;
    if (it >= options_.dolphin_max_iterations)
      throw ModelError("dolphin heads did not reach equilibrium in " + std::to_string(it) + " Newton iterations (residual " +
                       std::to_string(r.lpNorm<Eigen::Infinity>()) + " N)");
    const Eigen::MatrixXd kdd = Eigen::MatrixXd(tangent_).bottomRightCorner(nd, nd);
    u_.tail(nd) += kdd.ldlt().solve(r);  // K = -dF/du: F(d + delta) ~ F - K_dd delta = 0
    ++dolphin_iterations_;
  }
  f.head<6>() -= hydrostatic_ * x;
  if (friction_out) *friction_out = friction;
  return f;
}

Vec6 MooringRestoring::force(const Vec6& x, const Vec6& v) {
  ++evaluations_;
  return equilibrate(x, v).head<6>();
}

std::vector<std::string> MooringRestoring::channel_names() const {
  std::vector<std::string> names;
  for (const auto& l : model_->lines()) names.push_back("line_" + std::to_string(l.id) + "_kN");
  for (const auto& f : model_->design().jetty.fenders) names.push_back("fender_" + f.id + "_kN");
  if (options_.fender_friction)
    for (const auto& f : model_->design().jetty.fenders) names.push_back("fender_" + f.id + "_friction_kN");
  return names;
}

void MooringRestoring::channels(const Vec6& x, const Vec6& v, std::span<double> out) {
  Eigen::VectorXd friction;
  equilibrate(x, v, &friction);
  std::size_t c = 0;
  for (const auto& s : model_->line_states(u_)) out[c++] = s.tension_N / units::kN;
  for (const auto& s : model_->fender_states(u_)) out[c++] = s.force_N / units::kN;
  if (options_.fender_friction)
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(model_->design().jetty.fenders.size()); ++i)
      out[c++] = (friction.size() ? friction.segment<3>(3 * i).norm() : 0.0) / units::kN;
}

}  // namespace moorspec::timedomain
