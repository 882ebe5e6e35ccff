// The statics' full non-linear mooring model as the restoring force of Cummins' equation:
// tension-only lines with the load-elongation curve of each segment in series (straight lines,
// mooring/statics.hpp), compression-only fenders with their reaction curves, flexible dolphins
// (massless: their heads are in quasi-static equilibrium at every instant, Newton on their 2 dof
// each, warm-started), hydrostatics of the motion system (design or database), the condition's
// constant external load, and Coulomb friction between hull and fender faces
//
//     f = -mu R v_t / sqrt(|v_t|^2 + v_eps^2)
//
// (mu from the fender type, 0.4 in the Withnell Bay design; R the fender reaction; v_t the hull's
// velocity at the fender face tangential to the ship side; v_eps a regularisation velocity: the
// sticking phase is a stiff viscous law). Lines go slack and snap, fenders lose contact: exactly
// as in the statics' force function, which this class calls.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "moorspec/mooring/statics.hpp"
#include "moorspec/timedomain/cummins.hpp"

namespace moorspec::timedomain {

struct MooringRestoringOptions {
  double friction_regularisation_m_s = 0.005;  ///< v_eps [m/s]
  bool fender_friction = true;
  double dolphin_force_tolerance_N = 1.0;      ///< dolphin-head equilibrium tolerance [N]
  int dolphin_max_iterations = 30;
};

class MooringRestoring final : public RestoringForce {
 public:
  /// `model` must outlive this object; `hydrostatic_stiffness` about the CoG [SI];
  /// `initial_state` the full generalised displacement (ship + dolphins) to warm-start from.
  MooringRestoring(const MooringModel& model, const Mat6& hydrostatic_stiffness, const Eigen::VectorXd& initial_state,
                   const MooringRestoringOptions& options = {});

  Vec6 force(const Vec6& x, const Vec6& v) override;
  /// line_<id>_kN per line, then fender_<id>_kN per fender, then fender_<id>_friction_kN.
  std::vector<std::string> channel_names() const override;
  void channels(const Vec6& x, const Vec6& v, std::span<double> out) override;

  long force_evaluations() const { return evaluations_; }
  long dolphin_iterations() const { return dolphin_iterations_; }

 private:
  /// Dolphin heads in equilibrium for ship displacement x (friction from velocity v); returns the
  /// generalised forces of the full model (ship rows incl. friction).
  Eigen::VectorXd equilibrate(const Vec6& x, const Vec6& v, Eigen::VectorXd* friction_per_fender = nullptr);

  const MooringModel* model_;
  Mat6 hydrostatic_;
  MooringRestoringOptions options_;
  Eigen::VectorXd u_;  // full state, dolphins warm
  Eigen::SparseMatrix<double> tangent_;
  long evaluations_ = 0, dolphin_iterations_ = 0;
};

}  // namespace moorspec::timedomain
