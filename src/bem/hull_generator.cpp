// Simple-body meshes and the parametric LNG-carrier hull (see hull_generator.hpp).
#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/core/option_check.hpp"

#include <optional>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "moorspec/core/json_input.hpp"

namespace moorspec::bem {

namespace {

constexpr double kPi = units::pi;

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError("", "", std::string(what) + " must be > 0 (found " + format_option_value(value) + ")");
}
void require_count(int n, int min, const char* what) {
  if (n < min) throw InputError("", "", std::string(what) + " must be >= " + std::to_string(min) + " (found " + std::to_string(n) + ")");
}

/// Appends the quad a b c d (outward by the right-hand rule), dropping repeated consecutive
/// vertices: three distinct vertices become a triangle (4th = 3rd), fewer are skipped.
void add_panel(Mesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  std::array<Vec3, 4> in = {a, b, c, d};
  std::vector<Vec3> out;
  for (int k = 0; k < 4; ++k) {
    const Vec3& p = in[k];
    if (!out.empty() && (out.back() - p).norm() <= 1e-12 * (1.0 + p.norm())) continue;
    out.push_back(p);
  }
  if (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-12 * (1.0 + out.back().norm())) out.pop_back();
  if (out.size() < 3) return;
  Panel panel;
  panel.vertices = {out[0], out[1], out[2], out.size() == 4 ? out[3] : out[2]};
  update_panel_geometry(panel);
  if (panel.area_m2 > 0.0) mesh.panels.push_back(panel);
}

/// A planar grid of nu x nv quads on origin + s du + t dv, s, t in [0, 1]; normal du x dv.
void add_grid(Mesh& mesh, const Vec3& origin, const Vec3& du, const Vec3& dv, int nu, int nv) {
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      auto p = [&](int a, int b) { return Vec3(origin + du * (double(a) / nu) + dv * (double(b) / nv)); };
      add_panel(mesh, p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
    }
}

// 8-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 8> kGaussNodes = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                               0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGaussWeights = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                 0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};

/// Composite Gauss-Legendre: sum over `pieces` equal sub-intervals of [a, b] of f(x) w.
void gauss(double a, double b, int pieces, const std::function<void(double x, double w)>& f) {
  if (!(b > a)) return;
  const double h = (b - a) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (int k = 0; k < 8; ++k) f(mid + 0.5 * h * kGaussNodes[k], 0.5 * h * kGaussWeights[k]);
  }
}

}  // namespace

// ---------------------------------------------------------------- simple bodies

Mesh make_box_mesh(double L, double B, double T, int nl, int nb, int nt, bool symmetric_y) {
  require_positive(L, "box length");
  require_positive(B, "box beam");
  require_positive(T, "box draft");
  require_count(nl, 1, "panels along the length");
  require_count(nb, 1, "panels across the beam");
  require_count(nt, 1, "panels over the draft");
  Mesh mesh;
  mesh.name = "box";
  mesh.symmetric_y = symmetric_y;
  const double width = symmetric_y ? 0.5 * B : B;
  const int nbw = symmetric_y ? std::max(1, nb / 2) : nb;
  const Vec3 corner(-0.5 * L, -0.5 * B, -T);
  // Each face: du x dv points out of the box.
  add_grid(mesh, corner, Vec3(0, width, 0), Vec3(L, 0, 0), nbw, nl);             // bottom, -z
  add_grid(mesh, corner, Vec3(L, 0, 0), Vec3(0, 0, T), nl, nt);                  // y = -B/2, -y
  if (!symmetric_y) add_grid(mesh, Vec3(-0.5 * L, 0.5 * B, -T), Vec3(0, 0, T), Vec3(L, 0, 0), nt, nl);  // +y
  add_grid(mesh, Vec3(0.5 * L, -0.5 * B, -T), Vec3(0, width, 0), Vec3(0, 0, T), nbw, nt);  // x = +L/2, +x
  add_grid(mesh, corner, Vec3(0, 0, T), Vec3(0, width, 0), nt, nbw);             // x = -L/2, -x
  return mesh;
}

Mesh make_vertical_cylinder_mesh(double R, double T, int n_around, int n_radial, int n_draft, bool symmetric_y) {
  require_positive(R, "cylinder radius");
  require_positive(T, "cylinder draft");
  require_count(n_around, 4, "panels around the cylinder");
  require_count(n_radial, 1, "radial panels of the bottom");
  require_count(n_draft, 1, "panels over the draft");
  if (symmetric_y && n_around % 2 != 0)
    throw InputError("", "", "a y-symmetric cylinder needs an even number of panels around (found " +
                                 std::to_string(n_around) + ")");
  Mesh mesh;
  mesh.name = "vertical_cylinder";
  mesh.symmetric_y = symmetric_y;
  // Angles from pi to 2 pi cover y <= 0.
  const int n_phi = symmetric_y ? n_around / 2 : n_around;
  const double phi0 = symmetric_y ? kPi : 0.0;
  const double dphi = 2.0 * kPi / n_around;
  auto ring = [&](double r, int j, double z) {
    const double phi = phi0 + j * dphi;
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  for (int j = 0; j < n_phi; ++j) {
    // Side: (d/dphi) x (d/dz) points outward.
    for (int k = 0; k < n_draft; ++k) {
      const double z0 = -T + T * k / n_draft, z1 = -T + T * (k + 1) / n_draft;
      add_panel(mesh, ring(R, j, z0), ring(R, j + 1, z0), ring(R, j + 1, z1), ring(R, j, z1));
    }
    // Bottom: (d/dr) x (d/dphi) points up, so the order is reversed for the outward -z normal.
    for (int i = 0; i < n_radial; ++i) {
      const double r0 = R * i / n_radial, r1 = R * (i + 1) / n_radial;
      add_panel(mesh, ring(r0, j, -T), ring(r0, j + 1, -T), ring(r1, j + 1, -T), ring(r1, j, -T));
    }
  }
  return mesh;
}

Mesh make_sphere_mesh(double R, double zc, int n_polar, int n_around, bool lower_half_only, bool symmetric_y) {
  require_positive(R, "sphere radius");
  require_count(n_polar, 2, "polar panels");
  require_count(n_around, 4, "panels around the sphere");
  if (symmetric_y && n_around % 2 != 0)
    throw InputError("", "", "a y-symmetric sphere needs an even number of panels around");
  Mesh mesh;
  mesh.name = lower_half_only ? "hemisphere" : "sphere";
  mesh.symmetric_y = symmetric_y;
  const int n_phi = symmetric_y ? n_around / 2 : n_around;
  const double phi0 = symmetric_y ? kPi : 0.0;
  const double dphi = 2.0 * kPi / n_around;
  const double theta0 = lower_half_only ? 0.5 * kPi : 0.0;  // polar angle from +z
  const double dtheta = (kPi - theta0) / n_polar;
  auto point = [&](int i, int j) {
    const double theta = i == n_polar ? kPi : theta0 + i * dtheta;
    const double phi = phi0 + j * dphi;
    const double s = std::sin(theta);
    return Vec3(R * s * std::cos(phi), R * s * std::sin(phi), zc + R * std::cos(theta));
  };
  for (int i = 0; i < n_polar; ++i)
    for (int j = 0; j < n_phi; ++j) {
      // (d/dtheta) x (d/dphi) = R^2 sin(theta) e_r: outward.
      Vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      if (lower_half_only && i == 0) {
        a.z() = zc;  // exactly on the waterline when zc = 0
        d.z() = zc;
      }
      add_panel(mesh, a, b, c, d);
    }
  return mesh;
}

// ---------------------------------------------------------------- hull particulars (JSON)

HullParticulars parse_hull_particulars(const std::string& json_text, const std::string& source_name) {
  const nlohmann::json j = parse_json_text(json_text, source_name);
  const JsonView root(j, source_name);
  root.expect_object();
  root.allow_only({"name", "source", "notes", "lpp_m", "beam_m", "depth_m", "loa_m", "design_draft_m",
                   "block_coefficient", "midship_coefficient", "bilge_radius_m", "target_lcb_m",
                   "target_waterplane_coefficient", "target_km_transverse_m", "bow", "stern", "reference_conditions"});
  HullParticulars p;
  p.name = root.string_or("name", "hull");
  p.source = root.string_or("source", "");
  p.lpp_m = root.number("lpp_m", "m", 1.0, 1000.0);
  p.beam_m = root.number("beam_m", "m", 0.1, 200.0);
  p.depth_m = root.number("depth_m", "m", 0.1, 100.0);
  p.design_draft_m = root.number("design_draft_m", "m", 0.01, 100.0);
  if (p.design_draft_m > p.depth_m) root.fail_at("design_draft_m", "the design draft must not exceed the depth_m");
  p.block_coefficient = root.number("block_coefficient", "-", 0.3, 0.95);
  p.midship_coefficient = root.optional_number("midship_coefficient", "-", 0.80, 1.0);
  p.bilge_radius_m = root.optional_number("bilge_radius_m", "m", 0.0, 100.0);
  if (p.midship_coefficient.has_value() == p.bilge_radius_m.has_value())
    root.fail("give exactly one of midship_coefficient and bilge_radius_m");
  if (p.bilge_radius_m && *p.bilge_radius_m > std::min(0.5 * p.beam_m, p.design_draft_m))
    root.fail_at("bilge_radius_m", "the bilge radius must not exceed half the beam or the design draft");
  p.target_lcb_m = root.number("target_lcb_m", "m (forward of midship)", -0.2 * p.lpp_m, 0.2 * p.lpp_m);
  p.target_waterplane_coefficient = root.optional_number("target_waterplane_coefficient", "-", 0.5, 1.0);
  p.target_km_transverse_m = root.optional_number("target_km_transverse_m", "m", 0.0, 1000.0);
  if (p.target_waterplane_coefficient.has_value() == p.target_km_transverse_m.has_value())
    root.fail("give exactly one of target_waterplane_coefficient and target_km_transverse_m");
  auto end_shape = [&](const char* key) {
    HullEndShape e;
    if (!root.has(key)) return e;
    const JsonView v = root.at(key);
    v.expect_object();
    v.allow_only({"keel_fullness", "section_exponent"});
    e.keel_fullness = v.number_or("keel_fullness", e.keel_fullness, "-", 0.05, 1.0);
    e.section_exponent = v.number_or("section_exponent", e.section_exponent, "-", 0.05, 10.0);
    return e;
  };
  p.bow = end_shape("bow");
  p.stern = end_shape("stern");
  if (root.has("reference_conditions")) root.at("reference_conditions").expect_array();  // documentation only
  return p;
}

HullParticulars read_hull_particulars(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the hull file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_hull_particulars(text.str(), path);
}

// ---------------------------------------------------------------- parametric hull

ParametricHull::ParametricHull(HullParticulars particulars, HullShape shape)
    : particulars_(std::move(particulars)), shape_(shape) {
  const auto& p = particulars_;
  if (!(shape_.bilge_radius_m >= 0.0)) {
    shape_.bilge_radius_m = 0.0;
  }
  if (shape_.bilge_radius_m == 0.0 && p.bilge_radius_m) shape_.bilge_radius_m = *p.bilge_radius_m;
  if (shape_.bilge_radius_m == 0.0 && p.midship_coefficient) {
    // C_M = 1 - 2 (1 - pi/4) R^2 / (B T): two quarter-circle bilges cut from the rectangle.
    shape_.bilge_radius_m =
        std::sqrt((1.0 - *p.midship_coefficient) * p.beam_m * p.design_draft_m / (2.0 * (1.0 - kPi / 4.0)));
  }
  shape_.bilge_radius_m = std::min(shape_.bilge_radius_m, std::min(0.5 * p.beam_m, p.design_draft_m));
}

double ParametricHull::fullness_exponent(double z, const HullEndShape& end) const {
  const double zeta = std::clamp(z / particulars_.design_draft_m, 0.0, 1.0);
  return shape_.waterline_exponent * (end.keel_fullness + (1.0 - end.keel_fullness) * std::pow(zeta, end.section_exponent));
}

double ParametricHull::half_breadth_m(double x, double z) const {
  const auto& p = particulars_;
  const double half_l = 0.5 * p.lpp_m;
  if (x < -half_l || x > half_l || z < 0.0) return 0.0;
  z = std::min(z, p.depth_m);
  const double R = shape_.bilge_radius_m;
  double midship = 0.5 * p.beam_m;
  if (z < R) midship = 0.5 * p.beam_m - R + std::sqrt(std::max(0.0, R * R - (R - z) * (R - z)));
  const double shoulder_fwd = half_l - shape_.entrance_length_m;
  const double shoulder_aft = -half_l + shape_.run_length_m;
  double taper = 1.0;
  if (x > shoulder_fwd) {
    const double u = std::min(1.0, (x - shoulder_fwd) / shape_.entrance_length_m);
    taper = 1.0 - std::pow(u, fullness_exponent(z, p.bow));
  } else if (x < shoulder_aft) {
    const double u = std::min(1.0, (shoulder_aft - x) / shape_.run_length_m);
    taper = 1.0 - std::pow(u, fullness_exponent(z, p.stern));
  }
  return midship * std::max(0.0, taper);
}

HullSurfaceHydrostatics ParametricHull::surface_hydrostatics(double T) const {
  const auto& p = particulars_;
  HullSurfaceHydrostatics h;
  h.draft_m = T;
  const double R = shape_.bilge_radius_m;
  const double half_l = 0.5 * p.lpp_m;
  const double shoulder_fwd = half_l - shape_.entrance_length_m;
  const double shoulder_aft = -half_l + shape_.run_length_m;
  const double bilge_top = std::min(R, T);
  const double theta_max = R > 0.0 ? std::acos(1.0 - bilge_top / R) : 0.0;

  double volume = 0, moment_x = 0, moment_z = 0, area_wp = 0, sx_wp = 0, sxx_wp = 0, i_t = 0;
  auto section = [&](double x, double wx) {
    // Section area and vertical moment: bilge in the angle (smooth), side in z.
    double a = 0.0, mz = 0.0;
    if (theta_max > 0.0)
      gauss(0.0, theta_max, 2, [&](double th, double w) {
        const double z = R * (1.0 - std::cos(th));
        const double y = half_breadth_m(x, z);
        a += 2.0 * y * R * std::sin(th) * w;
        mz += 2.0 * y * z * R * std::sin(th) * w;
      });
    gauss(bilge_top, T, 4, [&](double z, double w) {
      const double y = half_breadth_m(x, z);
      a += 2.0 * y * w;
      mz += 2.0 * y * z * w;
    });
    volume += a * wx;
    moment_x += x * a * wx;
    moment_z += mz * wx;
    const double yw = half_breadth_m(x, T);
    area_wp += 2.0 * yw * wx;
    sx_wp += 2.0 * x * yw * wx;
    sxx_wp += 2.0 * x * x * yw * wx;
    i_t += (2.0 / 3.0) * yw * yw * yw * wx;
  };
  gauss(-half_l, shoulder_aft, 12, section);
  gauss(shoulder_aft, shoulder_fwd, 4, section);
  gauss(shoulder_fwd, half_l, 12, section);

  h.volume_m3 = volume;
  h.lcb_m = moment_x / volume;
  h.kb_m = moment_z / volume;
  h.waterplane_area_m2 = area_wp;
  h.lcf_m = sx_wp / area_wp;
  h.i_transverse_m4 = i_t;
  h.i_longitudinal_m4 = sxx_wp - area_wp * h.lcf_m * h.lcf_m;
  h.bm_transverse_m = i_t / volume;
  h.km_transverse_m = h.kb_m + h.bm_transverse_m;
  h.block_coefficient = volume / (p.lpp_m * p.beam_m * T);
  h.waterplane_coefficient = area_wp / (p.lpp_m * p.beam_m);
  double a_mid = 0.0;
  gauss(0.0, T, 16, [&](double z, double w) { a_mid += 2.0 * half_breadth_m(std::max(shoulder_aft, std::min(0.0, shoulder_fwd)), z) * w; });
  h.midship_coefficient = a_mid / (p.beam_m * T);
  return h;
}

namespace {

// One fit with the end-section shapes as given (keel fullness may be scaled, see below); never
// throws for unmet targets: `residual` receives (volume error, LCB error / L, C_WP or KM_T error).
HullFitResult attempt_fit(const HullParticulars& particulars, const HullFitOptions& options,
                          Eigen::Vector3d* residual_out) {
  // Small fixed-capacity matrices: 3 or 4 unknowns, 3 residuals.
  using Params = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
  using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 4>;
  using Normal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
  const auto& p = particulars;
  const double L = p.lpp_m;
  const double T = p.design_draft_m;
  const double target_volume = p.block_coefficient * L * p.beam_m * T;
  const double max_keel_fullness = std::max(p.bow.keel_fullness, p.stern.keel_fullness);
  // In this family the half-breadth never decreases upwards (keel fullness <= 1), so V <= A_w T,
  // i.e. C_B <= C_WP: reject impossible targets before searching.
  if (p.target_waterplane_coefficient && *p.target_waterplane_coefficient < p.block_coefficient)
    throw ModelError("hull '" + p.name + "': target_waterplane_coefficient " +
                     format_option_value(*p.target_waterplane_coefficient) + " is below the block coefficient " +
                     format_option_value(p.block_coefficient) +
                     "; hull sections that never narrow upwards need C_WP >= C_B");

  // Unknowns q = (entrance / L, run / L, p_wl[, keel-fullness scale]), bounded.
  auto clamp_q = [&](Params q) {
    q[0] = std::clamp(q[0], 0.03, 0.60);
    q[1] = std::clamp(q[1], 0.03, 0.60);
    if (q[0] + q[1] > 0.98) {
      const double s = 0.98 / (q[0] + q[1]);
      q[0] *= s;
      q[1] *= s;
    }
    q[2] = std::clamp(q[2], 1.0, 12.0);
    if (q.size() > 3) q[3] = std::clamp(q[3], 0.1, 1.0 / max_keel_fullness);
    return q;
  };
  auto make_hull = [&](const Params& q) {
    HullShape s;
    s.entrance_length_m = q[0] * L;
    s.run_length_m = q[1] * L;
    s.waterline_exponent = q[2];
    HullParticulars scaled = p;
    if (q.size() > 3) {
      scaled.bow.keel_fullness = std::min(1.0, p.bow.keel_fullness * q[3]);
      scaled.stern.keel_fullness = std::min(1.0, p.stern.keel_fullness * q[3]);
    }
    return ParametricHull(scaled, s);
  };
  auto residual = [&](const Params& q) {
    const HullSurfaceHydrostatics h = make_hull(q).surface_hydrostatics(T);
    Eigen::Vector3d r;
    r[0] = h.volume_m3 / target_volume - 1.0;
    r[1] = (h.lcb_m - p.target_lcb_m) / L;
    r[2] = p.target_waterplane_coefficient ? h.waterplane_coefficient - *p.target_waterplane_coefficient
                                           : (h.km_transverse_m - *p.target_km_transverse_m) / p.beam_m;
    return r;
  };
  auto converged = [&](const Eigen::Vector3d& r) {
    return std::abs(r[0]) < options.volume_tolerance && std::abs(r[1]) * L < options.lcb_tolerance_m &&
           std::abs(r[2]) < options.waterplane_tolerance;
  };

  // Levenberg-Marquardt with backtracking from one start (with 4 unknowns the small damping
  // makes the step the minimum-norm Gauss-Newton step: the section shape changes no more than
  // needed).
  auto solve_from = [&](Params q, Eigen::Vector3d& r, int& iteration) {
    const auto n = q.size();
    r = residual(q);
    iteration = 0;
    bool ok = converged(r);
    for (; iteration < options.max_iterations && !ok; ++iteration) {
      Jacobian jac(3, n);
      for (Eigen::Index k = 0; k < n; ++k) {
        Params dq = Params::Zero(n);
        dq[k] = k < 2 ? 1e-5 : 1e-4;
        jac.col(k) = (residual(clamp_q(q + dq)) - residual(clamp_q(q - dq))) / (2.0 * dq[k]);
      }
      const Normal jtj = jac.transpose() * jac;
      const double damping = 1e-10 * std::max(1e-30, jtj.diagonal().maxCoeff());
      const Params step =
          -(jtj + damping * Normal::Identity(n, n)).ldlt().solve(jac.transpose() * r);
      double lambda = 1.0;
      bool improved = false;
      for (int back = 0; back < 30; ++back) {
        const Params trial = clamp_q(q + lambda * step);
        const Eigen::Vector3d rt = residual(trial);
        if (rt.norm() < r.norm()) {
          q = trial;
          r = rt;
          improved = true;
          break;
        }
        lambda *= 0.5;
      }
      if (!improved) break;
      ok = converged(r);
    }
    return q;
  };
  // The bounds make single starts stall for some targets: try a small grid of starts (fine long
  // ends ... blunt short ends) and keep the best. If the user's end-section fullness cannot give
  // the targets (C_B / C_WP is mostly set by it), the keel fullness of both ends is scaled too.
  Params q = Params::Zero(3);
  Eigen::Vector3d r = Eigen::Vector3d::Constant(1.0);
  int iteration = 0;
  bool ok = false;
  double best = std::numeric_limits<double>::infinity();
  for (int unknowns : {3, 4}) {
    for (double ends : {0.3, 0.2, 0.4}) {
      for (double exponent : {2.5, 1.5, 4.0}) {
        Params start(unknowns);
        start.head(3) << ends, ends, exponent;
        if (unknowns == 4) start[3] = 1.0;
        Eigen::Vector3d rs;
        int its = 0;
        const Params qs = solve_from(start, rs, its);
        if (rs.norm() < best) {
          best = rs.norm();
          q = qs;
          r = rs;
          iteration = its;
          ok = converged(rs);
        }
        if (ok) break;
      }
      if (ok) break;
    }
    if (ok) break;
  }
  const ParametricHull hull = make_hull(q);
  HullFitResult result{hull, ok, iteration, hull.surface_hydrostatics(T), ""};
  std::ostringstream msg;
  msg << (ok ? "targets met" : "targets not met") << " after " << iteration << " iterations: volume "
      << r[0] * 100.0 << " %, LCB " << r[1] * L << " m, "
      << (p.target_waterplane_coefficient ? "C_WP " + std::to_string(r[2]) : "KM_T " + std::to_string(r[2] * p.beam_m) + " m")
      << " (entrance " << q[0] * L << " m, run " << q[1] * L << " m, p_wl " << q[2];
  if (q.size() > 3)
    msg << "; keel fullness changed to bow " << hull.particulars().bow.keel_fullness << ", stern "
        << hull.particulars().stern.keel_fullness;
  msg << ")";
  result.message = msg.str();
  *residual_out = r;
  return result;
}

bool close_enough(const Eigen::Vector3d& r) {
  return std::abs(r[0]) <= 1e-3 && std::abs(r[1]) <= 1e-3 && std::abs(r[2]) <= 1e-3;
}

}  // namespace

HullFitResult fit_hull(const HullParticulars& p, const HullFitOptions& options) {
  require_valid(options, "bem::fit_hull options");
  Eigen::Vector3d r;
  HullFitResult first = attempt_fit(p, options, &r);
  if (first.converged || close_enough(r)) return first;
  // C_B / C_WP (the vertical prismatic coefficient) is set mostly by how fast the sections fill out
  // from keel to waterline. Full-bodied ships (tankers, bulk carriers, C_B 0.78-0.85) with a large
  // C_WP need fine lower waterlines over more of the draft, i.e. a larger section_exponent, than the
  // LNG carriers' 0.5: try the exponents 1-4 on both ends before giving up, and say so.
  const Eigen::Vector3d r_given = r;
  std::optional<HullFitResult> best;
  double best_exponent = 0.0, best_change = std::numeric_limits<double>::infinity();
  for (double exponent : {1.0, 2.0, 3.0, 4.0}) {
    HullParticulars q = p;
    q.bow.section_exponent = q.stern.section_exponent = exponent;
    Eigen::Vector3d rq;
    HullFitResult fit = attempt_fit(q, options, &rq);
    if (!(fit.converged || close_enough(rq))) continue;
    // Keep the exponent that needs the smallest change of the given keel fullness.
    const double change = std::abs(std::log(fit.hull.particulars().bow.keel_fullness / p.bow.keel_fullness));
    if (change < best_change) {
      best_change = change;
      best_exponent = exponent;
      best = std::move(fit);
    }
  }
  if (best) {
    std::ostringstream note;
    note << best->message << "; section_exponent changed to " << best_exponent << " on both ends (the given bow "
         << p.bow.section_exponent << ", stern " << p.stern.section_exponent
         << " could not give C_B / C_WP; set it in the hull file to keep this shape)";
    best->message = note.str();
    return *best;
  }
  // Name the parameter to change, from the sign of what is missed with the user's shape.
  std::string advice;
  if (r_given[0] > 1e-3)
    advice = "the hull is too full for its waterplane: raise bow/stern section_exponent above 4 (finer "
             "sections near the keel), lower keel_fullness, or lower target_waterplane_coefficient";
  else if (r_given[0] < -1e-3)
    advice = "the hull is too fine for its waterplane: raise keel_fullness toward 1 or lower section_exponent "
             "(fuller sections near the keel), raise midship_coefficient, or raise target_waterplane_coefficient";
  else if (std::abs(r_given[1]) > 1e-3)
    advice = "the LCB target is out of reach: make the " + std::string(r_given[1] > 0 ? "stern" : "bow") +
             " end fuller (keel_fullness up, section_exponent down) or move target_lcb_m";
  else
    advice = p.target_waterplane_coefficient
                 ? "the waterplane target is out of reach: change target_waterplane_coefficient"
                 : "the KM_T target is out of reach: change target_km_transverse_m or the midship coefficient";
  throw ModelError("hull '" + p.name + "': the shape family cannot meet the targets (also with section_exponent "
                   "1-4): " + first.message + ". " + advice);
}

Mesh mesh_hull(const ParametricHull& hull, const HullMeshOptions& o) {
  require_valid(o, "bem::mesh_hull options");
  const auto& p = hull.particulars();
  const double T = o.draft_m;
  if (!(T > 0.0) || T > p.depth_m)
    throw InputError("", "", "draft must be in (0, depth_m = " + format_option_value(p.depth_m) + "] m (found " +
                                 format_option_value(T) + ")");
  require_count(o.panels_length, 4, "panels along the length");
  require_count(o.panels_girth, 3, "panels around the girth");
  if (static_cast<double>(o.panels_length) * o.panels_girth > 2e6)
    throw InputError("", "", "panels_length x panels_girth must not exceed 2,000,000 (found " +
                                 std::to_string(o.panels_length) + " x " + std::to_string(o.panels_girth) + ")");
  if (!(o.end_clustering >= 0.0 && o.end_clustering <= 1.0))
    throw InputError("", "", "end_clustering must be in [0, 1]");
  const double L = p.lpp_m;
  const double R = hull.shape().bilge_radius_m;
  const double bilge_top = std::min(R, T);
  const double theta_max = R > 0.0 ? std::acos(1.0 - bilge_top / R) : 0.0;

  // Girth: flat bottom, bilge arc, side; panels shared out by midship lengths (bilge weighted).
  const double len_bottom = 0.5 * p.beam_m - R;
  const double len_bilge = R * theta_max;
  const double len_side = T - bilge_top;
  const double weighted_total = len_bottom + o.bilge_refinement * len_bilge + len_side;
  // Shares of panels_girth: bilge and bottom at least one each (when present), the side the rest.
  auto share = [&](double len) {
    return len > 1e-9 ? std::max(1, int(std::lround(o.panels_girth * len / weighted_total))) : 0;
  };
  const int n_bottom = share(len_bottom);
  const int n_bilge = share(o.bilge_refinement * len_bilge);
  int n_side = len_side > 1e-9 ? std::max(1, o.panels_girth - n_bottom - n_bilge) : 0;
  if (n_side == 0 && n_bottom + n_bilge == 0) n_side = 1;

  // Stations: blend of uniform and cosine spacing (fine at the stem and stern posts).
  std::vector<double> xs(o.panels_length + 1);
  for (int i = 0; i <= o.panels_length; ++i) {
    const double t = double(i) / o.panels_length;
    const double s = (1.0 - o.end_clustering) * t + o.end_clustering * 0.5 * (1.0 - std::cos(kPi * t));
    xs[i] = -0.5 * L + L * s;
  }
  xs.back() = 0.5 * L;

  auto girth_point = [&](double x, int j) -> Vec3 {
    // Returns (x, -y, z - T): j = 0 on the keel centreline, j = n_total on the waterline.
    double y = 0.0, z = 0.0;
    if (j <= n_bottom && n_bottom > 0) {
      z = 0.0;
      y = hull.half_breadth_m(x, 0.0) * double(j) / n_bottom;
    } else if (j <= n_bottom + n_bilge) {
      const double th = theta_max * double(j - n_bottom) / n_bilge;
      z = R * (1.0 - std::cos(th));
      y = hull.half_breadth_m(x, z);
    } else {
      z = bilge_top + len_side * double(j - n_bottom - n_bilge) / n_side;
      y = hull.half_breadth_m(x, z);
    }
    if (j == n_bottom + n_bilge + n_side) z = T;
    return Vec3(x, -y, z - T);
  };
  const int n_girth = n_bottom + n_bilge + n_side;
  Mesh mesh;
  mesh.name = p.name;
  mesh.symmetric_y = true;
  for (int i = 0; i < o.panels_length; ++i)
    for (int j = 0; j < n_girth; ++j)
      add_panel(mesh, girth_point(xs[i], j), girth_point(xs[i + 1], j), girth_point(xs[i + 1], j + 1),
                girth_point(xs[i], j + 1));
  for (Panel& panel : mesh.panels)
    for (Vec3& v : panel.vertices)
      if (std::abs(v.z()) < 1e-12) v.z() = 0.0;
  mesh.update_geometry();
  return mesh;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool HullFitOptions::is_valid(std::string* why) const {
  return OptionCheck("HullFitOptions", why)
      .in_range("max_iterations", max_iterations, 1, 100000)
      .greater("volume_tolerance", volume_tolerance, 0.0)
      .greater("lcb_tolerance_m", lcb_tolerance_m, 0.0)
      .greater("waterplane_tolerance", waterplane_tolerance, 0.0);
}

bool HullMeshOptions::is_valid(std::string* why) const {
  return OptionCheck("HullMeshOptions", why)
      .greater("draft_m", draft_m, 0.0)
      .in_range("panels_length", panels_length, 4, 100000)
      .in_range("panels_girth", panels_girth, 3, 100000)
      .in_range("end_clustering", end_clustering, 0.0, 1.0)
      .greater("bilge_refinement", bilge_refinement, 0.0);
}

}  // namespace moorspec::bem
