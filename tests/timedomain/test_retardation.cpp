// Retardation functions (eq. 4.11 / A.7): the closed form against brute-force quadrature, and the
// reconstruction of the database's A(w), B(w) from the sampled kernel (what the solver sees).
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/timedomain/retardation.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {
// Tolerances, each with where it comes from (measured: build/test_retardation -s, 2026-12-25).
/// The closed-form cosine transform of the piecewise-linear B against a 400 000-point midpoint rule:
/// the midpoint rule's O(h^2 t^2) error at t = 60 s (h = top / 4e5), relative to K_ii(0) (measured
/// 9.5e-12); 1e-6 not derived.
constexpr double kMidpointRuleOfKernelRel = 1e-6;
/// The 60 s, 0.1 s kernel's reconstruction of B and A, relative to the diagonal scale: measured
/// B 3.1 %, A 5.2 % (as the table of docs/timedomain.md), B
/// worst at 150 s where the memory truncates the slow tail; 5 % and 10 % not derived.
constexpr double kKernelDampingReconstructionRel = 0.05;
constexpr double kKernelAddedMassReconstructionRel = 0.10;

const HydroDatabase& laden_database() {
  static const HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  return db;
}
}  // namespace

TEST_CASE("retardation: closed form equals fine midpoint quadrature of the piecewise-linear B", "[timedomain]") {
  const HydroDatabase& db = laden_database();
  const Mat6 T = Mat6::Identity();
  for (double t : {0.0, 0.37, 3.0, 17.5, 60.0}) {
    const Mat6 r = retardation_at(db, T, t, 1.5);
    // independent: midpoint rule on 400k points of (2/pi) B(w) cos(w t), B linear as documented
    const auto& w = db.omega_rad_s;
    const double top = 1.5 * w.back();
    const int n = 400000;
    const double h = top / n;
    for (int i : {0, 2, 5}) {
      double sum = 0;
      for (int k = 0; k < n; ++k) {
        const double x = (k + 0.5) * h;
        double b;
        if (x < w.front()) b = db.radiation_damping.front()(i, i) * x / w.front();
        else if (x > w.back()) b = db.radiation_damping.back()(i, i) * (top - x) / (top - w.back());
        else {
          const FrequencyBracket fb = db.bracket(x);
          b = (1 - fb.weight_upper) * db.radiation_damping[fb.lower](i, i) + fb.weight_upper * db.radiation_damping[fb.upper](i, i);
        }
        sum += b * std::cos(x * t) * h;
      }
      const double expected = 2.0 / units::pi * sum;
      const double scale = std::abs(retardation_at(db, T, 0.0, 1.5)(i, i));
      CHECK(std::abs(r(i, i) - expected) < kMidpointRuleOfKernelRel * scale);
    }
  }
}

TEST_CASE("retardation: the sampled kernel recovers the database's B(w) and A(w)", "[timedomain]") {
  const HydroDatabase& db = laden_database();
  REQUIRE(db.added_mass_infinite_frequency.has_value());
  const Mat6 T = response::rigid_body_transport(Vec3(2.0, 0.0, 5.0));
  RetardationOptions o;
  o.time_step_s = 0.1;
  o.memory_s = 60.0;
  const RetardationKernel k = make_retardation_kernel(db, T, o);
  const ReconstructionError e = check_reconstruction(k, db, T);
  INFO("max B error " << e.max_damping_error << " at " << e.worst_omega_rad_s << " rad/s, max A error "
                      << e.max_added_mass_error);
  for (int i = 0; i < 6; ++i) INFO(kModeNames[i] << ": B " << e.damping_error_per_mode[i] << " A " << e.added_mass_error_per_mode[i]);
  // measured (docs/timedomain.md): B 3.1 %, A 5.2 % of the diagonal scale, worst at the lowest
  // frequency (150 s: the 60 s memory truncates the slow tail); a 20 s kernel must be clearly worse
  CHECK(e.max_damping_error < kKernelDampingReconstructionRel);
  CHECK(e.max_added_mass_error < kKernelAddedMassReconstructionRel);
  RetardationOptions short_memory = o;
  short_memory.memory_s = 20.0;
  const ReconstructionError e20 = check_reconstruction(make_retardation_kernel(db, T, short_memory), db, T);
  CHECK(e20.max_damping_error > e.max_damping_error);
}

TEST_CASE("retardation: bad options are errors", "[timedomain]") {
  const HydroDatabase& db = laden_database();
  RetardationOptions o;
  o.memory_s = 0.05;
  CHECK_THROWS_AS(make_retardation_kernel(db, Mat6::Identity(), o), ModelError);
  o.memory_s = 60;
  o.time_step_s = -1;
  CHECK_THROWS_AS(make_retardation_kernel(db, Mat6::Identity(), o), ModelError);
}
