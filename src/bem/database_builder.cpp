// Hydrodynamic database builder (see database_builder.hpp).
#include "moorspec/bem/database_builder.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "moorspec/bem/bem_to_hydro.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/bem/rankine_limits.hpp"

#include "wall_clock.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace moorspec::bem {
namespace {

using detail::Clock;
using detail::seconds_since;

std::string g4(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& item, const std::string& option, const std::string& whole) {
  try {
    std::size_t used = 0;
    const double v = std::stod(item, &used);
    if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
    return v;
  } catch (const std::exception&) {
    throw InputError("<command line>", option,
                     "expected numbers as \"a,b,c\" or \"start:stop:step\", got \"" + item + "\" in \"" + whole + "\"");
  }
}

// Skew matrix [c]x with [c]x v = c x v.
Mat3 skew(const Vec3& c) {
  Mat3 s;
  s << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return s;
}

std::unique_ptr<GreenFunction> wave_green(double omega, double depth, double g) {
  if (std::isinf(depth)) return std::make_unique<DeepWaterGreenFunction>(omega, g);
  FiniteDepthGreenOptions o;
  o.gravity_m_s2 = g;
  return std::make_unique<FiniteDepthGreenFunction>(omega, depth, o);
}

// Trapezoid over the circle (periodic) of f(theta) sampled at ascending headings in [0, 2 pi).
double circle_integral(const std::vector<double>& theta, const std::vector<double>& f) {
  const std::size_t n = theta.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    double dt = theta[j] - theta[i];
    if (j == 0) dt += 2 * units::pi;
    sum += 0.5 * (f[i] + f[j]) * dt;
  }
  return sum;
}

DatabaseInvariants compute_invariants(const HydroDatabase& db_in, const std::vector<bool>& flagged) {
  DatabaseInvariants inv;
  const std::size_t nw = db_in.frequency_count();
  inv.near_irregular_frequency = flagged;
  // Reciprocity with the class scales of check_database: S_i = max over frequencies of |M_ii|.
  auto asym = [&](const std::vector<Mat6>& m, bool regular_only) {
    Vec6 s = Vec6::Zero();
    for (const auto& a : m)
      for (int i = 0; i < 6; ++i) s[i] = std::max(s[i], std::abs(a(i, i)));
    double worst = 0.0;
    for (std::size_t w = 0; w < m.size(); ++w) {
      if (regular_only && flagged[w]) continue;
      const Mat6& a = m[w];
      for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) {
          const double scale = std::sqrt(s[i] * s[j]);
          if (scale > 0) worst = std::max(worst, std::abs(a(i, j) - a(j, i)) / scale);
        }
    }
    return worst;
  };
  inv.max_asymmetry_added_mass = asym(db_in.added_mass, false);
  inv.max_asymmetry_damping = asym(db_in.radiation_damping, false);
  inv.max_asymmetry_added_mass_regular = asym(db_in.added_mass, true);
  inv.max_asymmetry_damping_regular = asym(db_in.radiation_damping, true);

  // Full heading circle for the energy identity.
  HydroDatabase db = db_in;
  if (db.port_starboard_symmetric && !db.headings_cover_circle()) db = complete_headings_by_symmetry(db_in);
  inv.energy_identity_checked = db.headings_cover_circle() && db.heading_count() >= 8;
  const std::size_t nb = db.heading_count();
  inv.energy_identity_max_relative_error.fill(std::numeric_limits<double>::quiet_NaN());
  inv.energy_identity_worst_period_s.fill(std::numeric_limits<double>::quiet_NaN());
  inv.energy_identity_max_relative_error_regular.fill(std::numeric_limits<double>::quiet_NaN());
  if (inv.energy_identity_checked) {
    inv.energy_identity_max_relative_error_regular.fill(0.0);
    inv.energy_identity_relative_error.assign(nw, {});
    Vec6 bmax = Vec6::Zero();
    for (const auto& b : db.radiation_damping)
      for (int j = 0; j < 6; ++j) bmax[j] = std::max(bmax[j], b(j, j));
    inv.energy_identity_max_relative_error.fill(0.0);
    for (std::size_t w = 0; w < nw; ++w) {
      const double omega = db.omega_rad_s[w];
      const double k = std::isinf(db.water_depth_m) ? omega * omega / db.g_m_s2
                                                    : propagating_wavenumber_rad_m(omega * omega / db.g_m_s2, db.water_depth_m);
      const double cg = group_velocity_m_s(omega, k, db.water_depth_m);
      for (int j = 0; j < 6; ++j) {
        std::vector<double> f(nb);
        for (std::size_t b = 0; b < nb; ++b) f[b] = std::norm(db.excitation.values[db.flat_index(w, b)][j]);
        const double energy = k / (8 * units::pi * db.rho_kg_m3 * db.g_m_s2 * cg) * circle_integral(db.heading_rad, f);
        const double bjj = db.radiation_damping[w](j, j);
        const double denom = std::max(std::abs(bjj), 0.05 * bmax[j]);
        if (!(denom > 0)) continue;
        const double err = std::abs(bjj - energy) / denom;
        inv.energy_identity_relative_error[w][j] = err;
        if (!flagged[w])
          inv.energy_identity_max_relative_error_regular[j] = std::max(inv.energy_identity_max_relative_error_regular[j], err);
        if (err > inv.energy_identity_max_relative_error[j]) {
          inv.energy_identity_max_relative_error[j] = err;
          inv.energy_identity_worst_period_s[j] = 2 * units::pi / omega;
        }
      }
    }
  }
  // Haskind vs diffraction X.
  inv.haskind_max_relative_difference.fill(0.0);
  inv.haskind_max_relative_difference_regular.fill(0.0);
  if (!db_in.excitation_haskind.empty()) {
    for (std::size_t w = 0; w < nw; ++w)
      for (int j = 0; j < 6; ++j) {
        double scale = 0.0;
        for (std::size_t b = 0; b < db_in.heading_count(); ++b)
          scale = std::max(scale, std::abs(db_in.excitation.values[db_in.flat_index(w, b)][j]));
        if (!(scale > 0)) continue;
        for (std::size_t b = 0; b < db_in.heading_count(); ++b) {
          const std::size_t idx = db_in.flat_index(w, b);
          const double d = std::abs(db_in.excitation.values[idx][j] - db_in.excitation_haskind.values[idx][j]) / scale;
          inv.haskind_max_relative_difference[j] = std::max(inv.haskind_max_relative_difference[j], d);
          if (!flagged[w])
            inv.haskind_max_relative_difference_regular[j] = std::max(inv.haskind_max_relative_difference_regular[j], d);
        }
      }
  }
  return inv;
}

const char* kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

}  // namespace

std::vector<double> box_irregular_periods_s(double L, double B, double T, double min_period_s, double g, int max_mode) {
  std::vector<double> out;
  if (!(L > 0 && B > 0 && T > 0)) return out;
  for (int m = 1; m <= max_mode; ++m)
    for (int n = 1; n <= max_mode; ++n) {
      const double k = units::pi * std::sqrt((m / L) * (m / L) + (n / B) * (n / B));
      const double omega2 = g * k / std::tanh(k * T);
      const double period = 2 * units::pi / std::sqrt(omega2);
      if (period >= min_period_s) out.push_back(period);
    }
  std::sort(out.begin(), out.end(), std::greater<>());
  return out;
}

std::vector<double> parse_value_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    part = trim(part);
    if (part.empty()) continue;
    if (part.find(':') == std::string::npos) {
      out.push_back(parse_number(part, option, text));
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream ps(part);
    std::string f;
    while (std::getline(ps, f, ':')) fields.push_back(trim(f));
    if (fields.size() != 3)
      throw InputError("<command line>", option, "a range must be start:stop:step, got \"" + part + "\"");
    const double start = parse_number(fields[0], option, text), stop = parse_number(fields[1], option, text),
                 step = parse_number(fields[2], option, text);
    if (!(step > 0)) throw InputError("<command line>", option, "range step must be > 0 in \"" + part + "\"");
    if (stop < start) throw InputError("<command line>", option, "range stop < start in \"" + part + "\"");
    const double count = (stop - start) / step;
    if (count > 100000) throw InputError("<command line>", option, "range \"" + part + "\" has too many values");
    const long n = static_cast<long>(std::floor(count + 1e-9));
    for (long i = 0; i <= n; ++i) out.push_back(start + i * step);
  }
  if (out.empty()) throw InputError("<command line>", option, "expected at least one number");
  return out;
}

Mesh hull_mesh_from_file(const std::string& path, double draft_m, int panels_length, int panels_girth,
                         HullParticulars* particulars_out) {
  const HullParticulars particulars = read_hull_particulars(path);
  if (!(draft_m > 0.0) || !std::isfinite(draft_m))
    throw InputError(path, "--draft", "draft must be a positive number of metres, got " + g4(draft_m));
  if (draft_m > particulars.depth_m)
    throw InputError(path, "--draft",
                     "draft " + g4(draft_m) + " m exceeds the hull's moulded depth " + g4(particulars.depth_m) + " m");
  const HullFitResult fit = fit_hull(particulars);
  HullMeshOptions mo;
  mo.draft_m = draft_m;
  mo.panels_length = panels_length;
  mo.panels_girth = panels_girth;
  Mesh mesh = mesh_hull(fit.hull, mo);
  if (particulars_out) *particulars_out = fit.hull.particulars();
  return mesh;
}

DatabaseBuildResult build_database(const Mesh& mesh, const DatabaseBuildOptions& options) {
  const auto t0 = Clock::now();
  DatabaseBuildResult result;
  result.options = options;
  result.options.progress = nullptr;
  const std::string where = options.hull_source.empty() ? mesh.name : options.hull_source;

  // --- options -------------------------------------------------------------------------------
  require_valid(options, where.c_str());
  const double depth = options.water_depth_m;
  std::vector<double> periods = options.periods_s;
  std::sort(periods.begin(), periods.end(), std::greater<>());  // ascending omega
  for (std::size_t i = 1; i < periods.size(); ++i)
    if (std::abs(periods[i] - periods[i - 1]) < 1e-9 * periods[i])
      throw InputError(where, "--periods", "duplicate period " + g4(periods[i]) + " s");
  {
    std::vector<double> h;
    for (double b : options.headings_rad) {
      double x = std::fmod(b, 2 * units::pi);
      if (x < 0) x += 2 * units::pi;
      if (x > 2 * units::pi - 1e-9) x = 0.0;
      h.push_back(x);
    }
    std::sort(h.begin(), h.end());
    for (std::size_t i = 1; i < h.size(); ++i)
      if (h[i] - h[i - 1] < 1e-9)
        throw InputError(where, "--headings",
                         "duplicate heading " + g4(h[i] / units::deg) + " deg (headings are taken modulo 360 deg)");
  }

  // --- mesh checks ---------------------------------------------------------------------------
  if (mesh.panels.empty()) throw InputError(where, "", "mesh has no panels");
  double keel = 0.0;
  for (const auto& p : mesh.panels)
    for (const auto& v : p.vertices) keel = std::min(keel, v.z());
  result.draft_m = -keel;
  if (std::isfinite(depth) && result.draft_m >= depth)
    throw InputError(where, "--depth",
                     "draft " + g4(result.draft_m) + " m is not less than the water depth " + g4(depth) +
                         " m: the hull would sit on the sea bed");
  MeshCheckOptions co;
  if (std::isfinite(depth)) co.water_depth_m = depth;
  co.min_wave_period_s = periods.back();
  co.gravity_m_s2 = options.gravity_m_s2;
  const MeshCheckReport report = require_valid_mesh(mesh, where, co);
  for (const auto& issue : report.issues) result.warnings.push_back(warning(issue.code, "mesh", "mesh " + issue.code + ": " + issue.message));
  result.stored_panels = static_cast<int>(mesh.size());
  result.largest_panel_m = report.largest_panel_size_m;
  result.panels_per_wavelength = report.panels_per_wavelength;

  // --- hydrostatics and mass -----------------------------------------------------------------
  const MeshHydrostatics hs = compute_mesh_hydrostatics(mesh);
  result.hydrostatics = hs;
  const double volume = hs.volume_m3;
  const double mass = options.mass.mass_kg.value_or(options.rho_kg_m3 * volume);
  if (!(mass > 0)) throw InputError(where, "mass", "mass must be positive");
  const double L = hs.max_corner_m.x() - hs.min_corner_m.x();
  const double B = hs.max_corner_m.y() - hs.min_corner_m.y();
  Vec3 cog;
  if (options.mass.centre_of_gravity_m) {
    cog = *options.mass.centre_of_gravity_m;
  } else {
    cog = Vec3(hs.centre_of_buoyancy_m.x(), mesh.symmetric_y ? 0.0 : hs.centre_of_buoyancy_m.y(), 0.0);
    if (options.mass.kg_m) cog.z() = *options.mass.kg_m - result.draft_m;
    else result.warnings.push_back(warning("no_kg", "database", "no KG given: centre of gravity taken on the waterline (z_G = 0)"));
  }
  auto radius = [&](const std::optional<double>& r, double fallback, const char* name) {
    if (r) {
      if (!(*r >= 0) || !std::isfinite(*r)) throw InputError(where, name, "radius of gyration must be >= 0 m");
      return *r;
    }
    result.warnings.push_back(warning("no_radius_of_gyration", "database", std::string("no ") + name + " given: " + g4(fallback) + " m assumed"));
    return fallback;
  };
  const double kxx = radius(options.mass.kxx_m, 0.35 * B, "kxx");
  const double kyy = radius(options.mass.kyy_m, 0.25 * L, "kyy");
  const double kzz = radius(options.mass.kzz_m, 0.25 * L, "kzz");
  result.radii_of_gyration_m = Vec3(kxx, kyy, kzz);
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  M.topRightCorner<3, 3>() = -mass * skew(cog);
  M.bottomLeftCorner<3, 3>() = mass * skew(cog);
  const Mat3 inertia_cog = mass * Vec3(kxx * kxx, kyy * kyy, kzz * kzz).asDiagonal().toDenseMatrix();
  M.bottomRightCorner<3, 3>() = inertia_cog + mass * (cog.squaredNorm() * Mat3::Identity() - cog * cog.transpose());
  RestoringOptions ro;
  ro.centre_of_gravity_m = cog;
  ro.rho_kg_m3 = options.rho_kg_m3;
  ro.gravity_m_s2 = options.gravity_m_s2;
  ro.mass_kg = mass;
  const Mat6 C = hydrostatic_restoring_matrix(hs, ro);

  // --- irregular frequencies (box estimate) --------------------------------------------------
  result.irregular_periods_s = box_irregular_periods_s(L, B, result.draft_m, 0.8 * periods.back(), options.gravity_m_s2);
  std::vector<bool> flagged(periods.size(), false);  // index = ascending omega = descending period
  for (std::size_t ip = 0; ip < periods.size(); ++ip) {
    const double p = periods[ip];
    double nearest = 0.0, best = std::numeric_limits<double>::infinity();
    for (double q : result.irregular_periods_s)
      if (std::abs(p - q) / q < best) best = std::abs(p - q) / q, nearest = q;
    if (best < options.irregular_frequency_tolerance) flagged[ip] = true;
    if (best < options.irregular_frequency_tolerance)
      result.warnings.push_back(warning("near_irregular_frequency", "database", "period " + g4(p) + " s is within " + g4(100 * best) +
                                " % of an irregular frequency of the equivalent box (" + g4(nearest) +
                                " s): results there are unreliable" +
                                (options.irregular_frequency_lid ? std::string(" without the lid (the lid is on: check the energy identity there)") : std::string(" (no lid)"))));
  }

  // --- solve ---------------------------------------------------------------------------------
  PanelSolverOptions so;
  so.rho_kg_m3 = options.rho_kg_m3;
  so.gravity_m_s2 = options.gravity_m_s2;
  so.headings_rad = options.headings_rad;
  if (options.irregular_frequency_lid) so.lid = make_lid_mesh(mesh);
  const PanelSolver solver(mesh, so);
  result.full_panels = solver.full_panel_count();
  result.lid_panels = solver.full_lid_panel_count();
  if (!options.external_damping.allFinite()) throw InputError(where, "external_damping", "must be finite");
  std::size_t nf = periods.size();
  std::vector<FrequencyResult> solved(nf + (options.infinite_frequency_limit ? 1 : 0));
  std::vector<std::vector<MeanDrift>> drift(nf);
  // Energy integral k/(8 pi rho g c_g) int |X_j^Haskind|^2 dtheta on a 1-degree circle.
  constexpr int kFineHeadings = 360;
  std::vector<Vec6> fine_energy(nf, Vec6::Constant(std::numeric_limits<double>::quiet_NaN()));
  std::vector<std::exception_ptr> errors(nf);
  auto solve_one = [&](std::size_t i) {
    try {
      const double omega = 2 * units::pi / periods[i];
      const auto green = wave_green(omega, depth, options.gravity_m_s2);
      solved[i] = solver.solve(*green);
      if (options.mean_drift) {
        // Free-floating motions per heading: [-w^2 (M + A) + i w (B + B_ext) + C] xi = X.
        const FrequencyResult& r = solved[i];
        const MotionEquation motion(omega, M + r.added_mass, r.damping + options.external_damping, C,
                                    where + " (free-floating drift motions, T " + g4(periods[i]) + " s)");
        for (std::size_t b = 0; b < r.headings_rad.size(); ++b) {
          const Vec6c xi = motion.solve(r.excitation_diffraction[b]);
          drift[i].push_back(mean_drift_far_field(solver, r, b, &xi));
        }
      }
      {
        const FrequencyResult& r = solved[i];
        const double cg = group_velocity_m_s(omega, r.wavenumber_rad_m, depth);
        Vec6 sum = Vec6::Zero();
        for (int t = 0; t < kFineHeadings; ++t) {
          const Vec6c x = solver.haskind_excitation(r, 2 * units::pi * t / kFineHeadings);
          for (int j = 0; j < 6; ++j) sum[j] += std::norm(x[j]);
        }
        fine_energy[i] = (r.wavenumber_rad_m / (8 * units::pi * options.rho_kg_m3 * options.gravity_m_s2 * cg) *
                          (2 * units::pi / kFineHeadings)) * sum;
      }
      solved[i].radiation_potential_m.resize(0, 6);  // not needed any more: free the memory
      solved[i].source_strength.resize(0, 0);
      if (options.progress)
        options.progress("T " + g4(periods[i]) + " s: " + g4(solved[i].total_s) + " s (assembly " +
                         g4(solved[i].assembly_s) + " s, LU " + g4(solved[i].factorization_s) + " s)");
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
#ifdef _OPENMP
  result.threads = omp_get_max_threads();
  if (options.parallel_frequencies && nf > 1) {
    const int saved = omp_get_max_active_levels();
    omp_set_max_active_levels(1);  // the solver's own parallel loops run serially inside
#pragma omp parallel for schedule(dynamic, 1)
    for (long i = 0; i < static_cast<long>(nf); ++i) solve_one(static_cast<std::size_t>(i));
    omp_set_max_active_levels(saved);
  } else {
    for (std::size_t i = 0; i < nf; ++i) solve_one(i);
  }
#else
  for (std::size_t i = 0; i < nf; ++i) solve_one(i);
#endif
  // A frequency whose solve fails (ModelError, InputError) is kept as a failure naming its period
  // and left out of the database; the build fails only when no frequency solved. Anything else is
  // a bug and propagates.
  {
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < nf; ++i) {
      if (!errors[i]) {
        kept.push_back(i);
        continue;
      }
      const std::string subject = "period " + g4(periods[i]) + " s";
      try {
        std::rethrow_exception(errors[i]);
      } catch (const ModelError& e) {
        result.failed_frequencies.push_back(failure_from_exception(e, subject));
      } catch (const InputError& e) {
        result.failed_frequencies.push_back(failure_from_exception(e, subject));
      }
    }
    if (kept.empty())
      throw ModelError(ModelErrorCode::not_converged,
                       where + ": every frequency failed; the first: " + result.failed_frequencies.front().message);
    if (kept.size() < nf) {
      auto compact = [&](auto& v) {
        for (std::size_t k = 0; k < kept.size(); ++k) v[k] = std::move(v[kept[k]]);
      };
      compact(periods);
      compact(solved);
      compact(drift);
      compact(fine_energy);
      std::vector<bool> kept_flags(kept.size());
      for (std::size_t k = 0; k < kept.size(); ++k) kept_flags[k] = flagged[kept[k]];
      flagged = kept_flags;
      if (options.infinite_frequency_limit) solved[kept.size()] = std::move(solved[nf]);
      periods.resize(kept.size());
      solved.resize(kept.size() + (options.infinite_frequency_limit ? 1 : 0));
      drift.resize(kept.size());
      fine_energy.resize(kept.size());
      for (const auto& f : result.failed_frequencies)
        result.warnings.push_back(warning("frequency_failed", f.subject, "left out of the database: " + f.message));
      nf = kept.size();
    }
  }
  if (options.infinite_frequency_limit) {
    const RankineLimitGreenFunction g = std::isinf(depth) ? RankineLimitGreenFunction::infinite_frequency_deep()
                                                          : RankineLimitGreenFunction::infinite_frequency_finite_depth(depth);
    solved[nf] = solver.solve(g);
    solved[nf].radiation_potential_m.resize(0, 6);
    if (options.progress) options.progress("omega -> inf limit: " + g4(solved[nf].total_s) + " s");
  }
  for (std::size_t i = 0; i < nf; ++i) {
    FrequencyTiming t;
    t.period_s = periods[i];
    t.omega_rad_s = solved[i].omega_rad_s;
    t.wavenumber_rad_m = solved[i].wavenumber_rad_m;
    t.assembly_s = solved[i].assembly_s;
    t.factorization_s = solved[i].factorization_s;
    t.total_s = solved[i].total_s;
    result.timings.push_back(t);
  }

  // --- database ------------------------------------------------------------------------------
  BemToHydroOptions bo;
  bo.source = options.hull_name.empty() ? mesh.name : options.hull_name;
  bo.rho_kg_m3 = options.rho_kg_m3;
  bo.gravity_m_s2 = options.gravity_m_s2;
  bo.port_starboard_symmetric = mesh.symmetric_y;
  bo.irregular_frequency_lid = options.irregular_frequency_lid;
  HydroDatabase db = make_hydro_database(solved, bo);
  db.water_depth_m = depth;
  db.zero_frequency_is_true_limit = std::isinf(depth);
  db.hydrostatic_stiffness = C;
  db.has_hydrostatics = true;
  db.mass_matrix = M;
  db.centre_of_gravity_m = cog;
  Vec3 cob = hs.centre_of_buoyancy_m;
  if (mesh.symmetric_y) cob.y() = 0.0;  // exact by symmetry (the integral leaves ~1e-15 m)
  db.centre_of_buoyancy_m = cob;
  db.displaced_volume_m3 = volume;
  if (!options.external_damping.isZero()) db.external_damping = options.external_damping;
  if (options.mean_drift) {
    // .8 layout: surge, sway, yaw per (omega, beta), per unit amplitude squared, real.
    db.mean_drift_momentum.mode_present = {true, true, false, false, false, true};
    db.mean_drift_momentum.values.assign(db.frequency_count() * db.heading_count(), Vec6c::Zero());
    for (std::size_t i = 0; i < nf; ++i)
      for (std::size_t b = 0; b < drift[i].size(); ++b) {
        // make_hydro_database sorts headings; find this one in the table.
        std::size_t ib = 0;
        double best = std::numeric_limits<double>::infinity();
        double beta = std::fmod(options.headings_rad[b], 2 * units::pi);
        if (beta < 0) beta += 2 * units::pi;
        for (std::size_t h = 0; h < db.heading_count(); ++h) {
          const double d = std::abs(std::remainder(db.heading_rad[h] - beta, 2 * units::pi));
          if (d < best) best = d, ib = h;
        }
        Vec6c& v = db.mean_drift_momentum.values[db.flat_index(i, ib)];
        v[0] = drift[i][b].surge_N_m2;
        v[1] = drift[i][b].sway_N_m2;
        v[5] = drift[i][b].yaw_Nm_m2;
      }
    db.notes.push_back("mean drift (.8): far-field momentum balance, free floating (M, C, A, B" +
                       std::string(options.external_damping.isZero() ? "" : " + external damping") +
                       "), moments about the frame origin; finite depth per mean_drift.hpp");
  }
  const double longest = periods.front();
  const double k_long = solved.front().wavenumber_rad_m;
  std::string low = "no omega -> 0 row: ";
  low += std::isinf(depth) ? "deep water, the rigid-lid limit is not computed; "
                           : "in finite depth heave, roll and pitch added mass grow like ln(1/kh) as omega -> 0; ";
  low += "the longest tabulated period " + g4(longest) + " s (kh = " + g4(k_long * depth) +
         ") is the low-frequency information";
  db.notes.push_back(low);
  db.validate();
  result.database = db;

  // --- checks --------------------------------------------------------------------------------
  result.invariants = compute_invariants(db, flagged);
  {
    DatabaseInvariants& inv = result.invariants;
    inv.fine_heading_count = kFineHeadings;
    Vec6 bmax = Vec6::Zero();
    for (const auto& b : db.radiation_damping)
      for (int j = 0; j < 6; ++j) bmax[j] = std::max(bmax[j], b(j, j));
    inv.energy_identity_fine_haskind_relative_error.assign(nf, {});
    inv.energy_identity_fine_haskind_max_relative_error.fill(0.0);
    inv.energy_identity_fine_haskind_worst_period_s.fill(std::numeric_limits<double>::quiet_NaN());
    for (std::size_t w = 0; w < nf; ++w)
      for (int j = 0; j < 6; ++j) {
        const double bjj = db.radiation_damping[w](j, j);
        const double denom = std::max(std::abs(bjj), 0.05 * bmax[j]);
        if (!(denom > 0)) continue;
        const double err = std::abs(bjj - fine_energy[w][j]) / denom;
        inv.energy_identity_fine_haskind_relative_error[w][j] = err;
        if (err > inv.energy_identity_fine_haskind_max_relative_error[j]) {
          inv.energy_identity_fine_haskind_max_relative_error[j] = err;
          inv.energy_identity_fine_haskind_worst_period_s[j] = periods[w];
        }
      }
  }
  const DatabaseInvariants& inv = result.invariants;
  std::size_t n_flagged = 0;
  for (bool f : flagged) n_flagged += f ? 1 : 0;
  if (n_flagged > 0)
    result.warnings.push_back(warning("irregular_frequencies_flagged", "database", std::to_string(n_flagged) +
                              " period(s) near irregular frequencies; the invariant warnings below include them (the "
                              "build record also gives the maxima without them)"));
  if (inv.max_asymmetry_added_mass > options.asymmetry_tolerance)
    result.warnings.push_back(warning("added_mass_asymmetric", "database", "A not symmetric: max |A_ij - A_ji| / sqrt(S_i S_j) = " + g4(inv.max_asymmetry_added_mass)));
  if (inv.max_asymmetry_damping > options.asymmetry_tolerance)
    result.warnings.push_back(warning("damping_asymmetric", "database", "B not symmetric: max |B_ij - B_ji| / sqrt(S_i S_j) = " + g4(inv.max_asymmetry_damping)));
  if (!inv.energy_identity_checked) {
    result.warnings.push_back(warning("energy_identity_unchecked", "database", "energy identity not checked: the headings (with symmetry) do not cover 0-360 deg"));
  } else {
    for (int j = 0; j < 6; ++j)
      if (inv.energy_identity_max_relative_error[j] > options.energy_identity_tolerance)
        result.warnings.push_back(warning("energy_identity", "database", std::string("Haskind-Newman energy identity, ") + kModeNames[j] + ": max error " +
                                  g4(100 * inv.energy_identity_max_relative_error[j]) + " % at T " +
                                  g4(inv.energy_identity_worst_period_s[j]) + " s (tolerance " +
                                  g4(100 * options.energy_identity_tolerance) + " %)"));
  }
  if (inv.energy_identity_checked) {
    // Data-driven hint: the box estimate is only approximate for a ship hull, so periods where
    // the identity fails badly (surge, sway, heave, pitch, yaw) are named as well.
    // Where the fine-heading Haskind identity holds, the failure is the stored heading step
    // undersampling |X(theta)|^2 (short waves on a long hull): the check, not the data.
    std::string suspects, undersampled;
    for (std::size_t w = 0; w < inv.energy_identity_relative_error.size(); ++w) {
      double worst = 0.0, worst_fine = 0.0;
      for (int j : {0, 1, 2, 4, 5}) {
        worst = std::max(worst, inv.energy_identity_relative_error[w][j]);
        if (w < inv.energy_identity_fine_haskind_relative_error.size())
          worst_fine = std::max(worst_fine, inv.energy_identity_fine_haskind_relative_error[w][j]);
      }
      if (worst <= 0.05) continue;
      const std::string entry = g4(2 * units::pi / db.omega_rad_s[w]) + " s (" + g4(100 * worst) + " %";
      if (worst_fine <= options.energy_identity_tolerance)
        undersampled += (undersampled.empty() ? "" : ", ") + entry + ", 1-degree Haskind " + g4(100 * worst_fine) + " %)";
      else
        suspects += (suspects.empty() ? "" : ", ") + entry + ", 1-degree Haskind " + g4(100 * worst_fine) + " %)";
    }
    if (!suspects.empty())
      result.warnings.push_back(warning("energy_identity_suspect_periods", "database", "energy identity off by more than 5 % at " + suspects +
                                ": irregular frequencies of the hull or too coarse a mesh; do not use these periods"));
    if (!undersampled.empty())
      result.warnings.push_back(warning("energy_identity_heading_undersampled", "database", "energy identity with the stored headings off by more than 5 % at " + undersampled +
                                ": the heading step undersamples |X|^2 there; the radiation solution passes"));
  }
  for (int j = 0; j < 6; ++j)
    if (inv.energy_identity_fine_haskind_max_relative_error[j] > options.energy_identity_tolerance)
      result.warnings.push_back(warning("energy_identity_fine", "database", std::string("energy identity with 1-degree Haskind X, ") + kModeNames[j] + ": max error " +
                                g4(100 * inv.energy_identity_fine_haskind_max_relative_error[j]) + " % at T " +
                                g4(inv.energy_identity_fine_haskind_worst_period_s[j]) + " s (tolerance " +
                                g4(100 * options.energy_identity_tolerance) + " %)"));
  for (int j = 0; j < 6; ++j)
    if (inv.haskind_max_relative_difference[j] > options.haskind_tolerance)
      result.warnings.push_back(warning("haskind_diffraction_mismatch", "database", std::string("Haskind vs diffraction X, ") + kModeNames[j] + ": max difference " +
                                g4(100 * inv.haskind_max_relative_difference[j]) + " % of max |X| over headings"));
  HydroCheckOptions hco;
  hco.asymmetry_tolerance = options.asymmetry_tolerance;
  hco.haskind_tolerance = options.haskind_tolerance;
  append(result.warnings, check_database(db, hco), "check_database: ");

  // --- sidecar -------------------------------------------------------------------------------
  wamit::Sidecar sc;
  sc.water_depth_m = depth;
  sc.draft_m = result.draft_m;
  sc.displacement_t = mass / 1000.0;
  sc.displaced_volume_m3 = volume;
  sc.centre_of_gravity_m = cog;
  sc.centre_of_buoyancy_m = cob;
  sc.hull = bo.source + ", draft " + g4(result.draft_m) + " m";
  sc.solver = "moorspec-bem";
  sc.solver_version = kDatabaseBuilderVersion;
  sc.rho_kg_m3 = options.rho_kg_m3;
  sc.g_m_s2 = options.gravity_m_s2;
  sc.port_starboard_symmetric = mesh.symmetric_y;
  result.wall_time_s = seconds_since(t0);
  std::ostringstream notes;
  notes << "mesh " << (options.mesh_description.empty() ? mesh.name : options.mesh_description) << ": "
        << result.stored_panels << " stored panels (" << result.full_panels << " full body), largest edge "
        << g4(result.largest_panel_m) << " m; " << nf << " periods " << g4(periods.back()) << "-" << g4(periods.front())
        << " s, " << options.headings_rad.size() << " headings; " << low
        << "; constant-panel source method, "
        << (options.irregular_frequency_lid ? "irregular frequencies removed by a waterplane lid of " +
                                                  std::to_string(result.lid_panels) + " panels"
                                            : std::string("no irregular-frequency removal"))
        << " (box estimate of the first irregular period: "
        << (result.irregular_periods_s.empty() ? std::string("none in range") : g4(result.irregular_periods_s.front()) + " s")
        << "); wall time " << g4(result.wall_time_s) << " s; details and invariant checks in the .build.json record";
  sc.notes = notes.str();
  result.sidecar = sc;
  return result;
}

std::string build_record_json(const DatabaseBuildResult& r) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : (std::isnan(v) ? json(nullptr) : json("infinite")); };
  auto vec3 = [](const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); };
  const HydroDatabase& db = r.database;
  json j;
  j["builder"] = kDatabaseBuilderVersion;
  j["hull"] = r.options.hull_name;
  j["hull_source"] = r.options.hull_source;
  j["mesh"] = {{"description", r.options.mesh_description},
               {"stored_panels", r.stored_panels},
               {"full_body_panels", r.full_panels},
               {"full_lid_panels", r.lid_panels},
               {"largest_panel_m", r.largest_panel_m},
               {"panels_per_wavelength_at_shortest_period",
                r.panels_per_wavelength ? json(*r.panels_per_wavelength) : json(nullptr)}};
  j["water_depth_m"] = num(r.options.water_depth_m);
  j["draft_m"] = r.draft_m;
  j["rho_kg_m3"] = r.options.rho_kg_m3;
  j["g_m_s2"] = r.options.gravity_m_s2;
  json periods = json::array(), headings = json::array();
  for (double w : db.omega_rad_s) periods.push_back(2 * units::pi / w);
  for (double b : db.heading_rad) headings.push_back(b / units::deg);
  j["periods_s"] = periods;
  j["headings_deg"] = headings;
  j["low_frequency"] = db.notes.empty() ? json(nullptr) : json(db.notes.back());
  j["infinite_frequency_row"] = db.added_mass_infinite_frequency.has_value();
  j["mass"] = {{"mass_kg", (*db.mass_matrix)(0, 0)},
               {"centre_of_gravity_m", vec3(*db.centre_of_gravity_m)},
               // The values used (a missing one defaulted, with a warning), not null.
               {"radii_of_gyration_m", vec3(r.radii_of_gyration_m)},
               {"radii_of_gyration_defaulted", {!r.options.mass.kxx_m, !r.options.mass.kyy_m, !r.options.mass.kzz_m}}};
  j["hydrostatics"] = {{"volume_m3", r.hydrostatics.volume_m3},
                       {"centre_of_buoyancy_m", vec3(r.hydrostatics.centre_of_buoyancy_m)},
                       {"waterplane_area_m2", r.hydrostatics.waterplane_area_m2},
                       {"gm_transverse_m", db.hydrostatic_stiffness(3, 3) / ((*db.mass_matrix)(0, 0) * db.g_m_s2)}};
  PanelSolverOptions defaults;
  j["solver"] = {{"method", "constant-panel source method, centroid collocation, y-symmetry"},
                 {"green_function", std::isinf(r.options.water_depth_m) ? "deep water" : "finite depth (John series + tabulated near field)"},
                 {"exact_within_diameters", defaults.integrals.exact_within_diameters},
                 {"quadrature_within_diameters", defaults.integrals.quadrature_within_diameters},
                 {"regular_quadrature_within_diameters", defaults.regular_quadrature_within_diameters},
                 {"irregular_frequency_removal", r.options.irregular_frequency_lid ? "waterplane lid (extended boundary condition)" : "none"},
                 {"mean_drift", r.options.mean_drift ? "far field (momentum), free floating, stem.8" : "not computed"},
                 {"external_roll_damping_Nms_rad", r.options.external_damping(3, 3)},
                 {"parallel_frequencies", r.options.parallel_frequencies},
                 {"openmp_threads", r.threads}};
  json times = json::array();
  double solve_sum = 0.0;
  for (const auto& t : r.timings) {
    times.push_back({{"period_s", t.period_s}, {"k_rad_m", t.wavenumber_rad_m},
                     {"total_s", t.total_s}, {"assembly_s", t.assembly_s}, {"factorization_s", t.factorization_s}});
    // k h only in finite depth (deep water has no finite value; JSON has no infinity).
    if (std::isfinite(r.options.water_depth_m)) times.back()["kh"] = t.wavenumber_rad_m * r.options.water_depth_m;
    const std::size_t w = times.size() - 1;
    if (w < r.invariants.near_irregular_frequency.size())
      times.back()["near_irregular_frequency"] = static_cast<bool>(r.invariants.near_irregular_frequency[w]);
    if (w < r.invariants.energy_identity_relative_error.size()) {
      json e = json::array();
      for (double v : r.invariants.energy_identity_relative_error[w]) e.push_back(v);
      times.back()["energy_identity_relative_error"] = e;
    }
    if (w < r.invariants.energy_identity_fine_haskind_relative_error.size()) {
      json e = json::array();
      for (double v : r.invariants.energy_identity_fine_haskind_relative_error[w]) e.push_back(v);
      times.back()["energy_identity_fine_haskind_relative_error"] = e;
    }
    solve_sum += t.total_s;
  }
  j["timing"] = {{"wall_time_s", r.wall_time_s}, {"sum_of_solve_times_s", solve_sum}, {"per_frequency", times}};
  const DatabaseInvariants& inv = r.invariants;
  json energy = json::object(), haskind = json::object(), fine = json::object();
  for (int m = 0; m < 6; ++m) {
    energy[kModeNames[m]] = {{"max_relative_error", num(inv.energy_identity_max_relative_error[m])},
                             {"at_period_s", num(inv.energy_identity_worst_period_s[m])}};
    fine[kModeNames[m]] = {{"max_relative_error", num(inv.energy_identity_fine_haskind_max_relative_error[m])},
                           {"at_period_s", num(inv.energy_identity_fine_haskind_worst_period_s[m])}};
    haskind[kModeNames[m]] = inv.haskind_max_relative_difference[m];
  }
  json regular = {{"max_asymmetry_added_mass", inv.max_asymmetry_added_mass_regular},
                  {"max_asymmetry_damping", inv.max_asymmetry_damping_regular}};
  for (int m = 0; m < 6; ++m) {
    regular["energy_identity"][kModeNames[m]] = num(inv.energy_identity_max_relative_error_regular[m]);
    regular["haskind_vs_diffraction"][kModeNames[m]] = inv.haskind_max_relative_difference_regular[m];
  }
  j["invariants"] = {{"max_asymmetry_added_mass", inv.max_asymmetry_added_mass},
                     {"max_asymmetry_damping", inv.max_asymmetry_damping},
                     {"energy_identity_checked", inv.energy_identity_checked},
                     {"energy_identity", energy},
                     {"energy_identity_definition",
                      "|B_jj - k/(8 pi rho g c_g) int |X_j|^2 dtheta| / max(B_jj, 0.05 max_omega B_jj), diffraction X, "
                      "periodic trapezoid over the headings completed by symmetry"},
                     {"energy_identity_fine_haskind", fine},
                     {"energy_identity_fine_haskind_definition",
                      "as energy_identity with the Haskind X of the radiation potentials at " +
                          std::to_string(inv.fine_heading_count) +
                          " equal heading steps over 360 deg (independent of the stored heading step)"},
                     {"haskind_vs_diffraction", haskind},
                     {"excluding_periods_near_irregular_frequencies", regular},
                     {"haskind_definition", "max over (omega, beta) |X_haskind - X_diffraction| / max_beta |X_diffraction|"}};
  json irr = json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(5, r.irregular_periods_s.size()); ++i) irr.push_back(r.irregular_periods_s[i]);
  j["irregular_periods_box_estimate_s"] = irr;
  j["warnings"] = messages(r.warnings);
  j["diagnostics"] = diagnostics_json(r.warnings);
  j["failed_frequencies"] = diagnostics_json(r.failed_frequencies);
  return j.dump(1);
}

void write_built_database(const std::string& stem, const DatabaseBuildResult& result) {
  wamit::WriteOptions wo;
  wo.sidecar = result.sidecar;
  wamit::write_database(stem, result.database, wo);
  const std::string path = stem + ".build.json";
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write file");
  out << build_record_json(result) << "\n";
  if (!out) throw InputError(path, "", "write failed");
}

std::string DefaultDatabaseSpec::stem(const DefaultCondition& c, double depth_m) const {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s-h%.1f", c.name.c_str(), depth_m);
  return buf;
}

DefaultDatabaseSpec default_database_spec() {
  DefaultDatabaseSpec s;
  // Mass models: KG and radii of gyration from designs/withnell-bay/design.json (ballast and
  // laden GM) and Table 6.1 (S125); kzz 60 m for all (design.json; eq. 8.8 of the report implies
  // 58.6 m with the S125 mass). Mass = rho V of the mesh (free floating at even keel).
  s.conditions = {
      {"nw-ballast-t9.00", "designs/withnell-bay/hull-northwest.json",
       "Northwest hull, Appendix E ballast draft 9.00 m; KG 16.00 m, kxx 17.80, kyy 62.00 (Table 6.1 NWSandp)",
       9.00, 16.00, 17.80, 62.00, 60.0},
      {"nw-laden-t10.95", "designs/withnell-bay/hull-northwest.json",
       "Northwest hull, Appendix E laden draft 10.95 m; KG 16.16 m = KM_T 19.25 m of this hull - GM 3.09 m (design.json "
       "laden GM and KG; the S125 KG 18.94 m would leave GM 0.3 m on the narrower Northwest hull), kxx 17.56, kyy 62.16",
       10.95, 16.16, 17.56, 62.16, 60.0},
      {"s125-t11.30", "designs/withnell-bay/hull-s125.json",
       "S125 hull (MARIN standard loaded carrier, B 48.1 m, 103,858 m3) at its design draft 11.30 m; KG 18.94, kxx 17.56, "
       "kyy 62.16 (Table 6.1)",
       11.30, 18.94, 17.56, 62.16, 60.0},
  };
  s.water_depths_m = {15.0, 16.5, 17.7, 20.0};
  // Periods (42): 5 s, then 6-22 s every 0.5 s (wind sea and short swell below 12 s, where the
  // earlier 6/7/8/10 s rows moved line tensions by up to 2.5 % in a leave-one-out test, issue 13
  // item 3; 5-6 s is the irregular-frequency band of this hull; yaw natural period ~16 s), 24,
  // 27, 30, 35, 40 s, and 60, 100, 150 s for the low-frequency behaviour (no omega -> 0 row in
  // finite depth). About 2 min per database on 2 idle cores at 1200 half-hull panels.
  s.periods_s.push_back(5.0);
  for (int i = 0; i <= 32; ++i) s.periods_s.push_back(6.0 + 0.5 * i);
  for (double t : {24.0, 27.0, 30.0, 35.0, 40.0, 60.0, 100.0, 150.0}) s.periods_s.push_back(t);
  // 0-180 deg every 10 deg: the hulls are port/starboard symmetric and readers complete the
  // circle by reflection (complete_headings_by_symmetry); keeps hydro/ small.
  for (int b = 0; b <= 180; b += 10) s.headings_deg.push_back(b);
  s.panels_length = 60;
  s.panels_girth = 20;
  s.infinite_frequency_limit = true;  // omega -> inf row (PER = 0) from the finite-depth Rankine limit
  // Waterplane lid: the hull's interior eigenfrequencies fall at 5-7 s (docs/default-database.md).
  s.irregular_frequency_lid = true;
  // Viscous roll damping for the drift motions: the report's 1,598,000 kN m s/rad, which MARIN
  // added to the S125 files (ch. 6); it bounds the roll resonance (T 13-16 s) in the swell band.
  s.roll_damping_Nms_rad = 1.598e9;
  return s;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool DatabaseBuildOptions::is_valid(std::string* why) const {
  OptionCheck check("DatabaseBuildOptions", why);
  check.rule(water_depth_m > 0.0, "water_depth_m", format_option_value(water_depth_m), "must be > 0 (+inf: deep water)")
      .rule(!periods_s.empty(), "periods_s", "[]", "must hold at least one wave period")
      .rule(!headings_rad.empty(), "headings_rad", "[]", "must hold at least one wave heading");
  for (double p : periods_s) check.in_range("periods_s", p, 0.1, 1000.0);
  // Headings beyond two turns are a unit mistake (degrees read as radians), not a direction.
  for (double b : headings_rad) check.in_range("headings_rad", b, -4.0 * units::pi, 4.0 * units::pi);
  check.greater("rho_kg_m3", rho_kg_m3, 0.0).greater("gravity_m_s2", gravity_m_s2, 0.0);
  // The finite-depth Green function needs k h <= 300 (beyond, tanh(k h) = 1 to double precision:
  // deep water). k >= omega^2 / g, with equality once tanh(k h) = 1, so the deep-water k decides.
  if (check.ok() && std::isfinite(water_depth_m)) {
    const double shortest = *std::min_element(periods_s.begin(), periods_s.end());
    const double omega = 2.0 * units::pi / shortest;
    const double kh = omega * omega / gravity_m_s2 * water_depth_m;
    check.rule(kh <= 300.0, "water_depth_m", format_option_value(water_depth_m),
               "must give k h <= 300 for the finite-depth Green function (k h = " + format_option_value(kh) + " at " +
                   format_option_value(shortest) + " s): this is deep water, give +inf (CLI: --depth inf)");
  }
  if (mass.mass_kg) check.greater("mass.mass_kg", *mass.mass_kg, 0.0);
  if (mass.centre_of_gravity_m) check.finite("mass.centre_of_gravity_m", *mass.centre_of_gravity_m);
  if (mass.kg_m) check.finite("mass.kg_m", *mass.kg_m);
  if (mass.kxx_m) check.greater("mass.kxx_m", *mass.kxx_m, 0.0);
  if (mass.kyy_m) check.greater("mass.kyy_m", *mass.kyy_m, 0.0);
  if (mass.kzz_m) check.greater("mass.kzz_m", *mass.kzz_m, 0.0);
  check.finite("external_damping", external_damping);
  for (int k = 0; k < 6; ++k)
    check.rule(external_damping(k, k) >= 0.0, "external_damping", format_option_value(external_damping(k, k)),
               "must have diagonal entries >= 0 (damping removes energy)");
  return check
      .greater("irregular_frequency_tolerance", irregular_frequency_tolerance, 0.0)
      .greater("energy_identity_tolerance", energy_identity_tolerance, 0.0)
      .greater("haskind_tolerance", haskind_tolerance, 0.0)
      .greater("asymmetry_tolerance", asymmetry_tolerance, 0.0);
}

}  // namespace moorspec::bem
