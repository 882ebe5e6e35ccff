// Mean drift force and yaw moment: far field (momentum / angular momentum) and near field
// (pressure integration; the fixed body is the zero-motion case of the moving one). Formulas and their derivation: mean_drift.hpp and
// docs/mean-drift.md.
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/core/option_check.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace moorspec::bem {
namespace {

void require_diffraction(const FrequencyResult& r, std::size_t b, const char* who) {
  if (b >= r.headings_rad.size() || static_cast<Eigen::Index>(6 + b) >= r.source_strength.cols())
    throw ModelError(std::string("bem ") + who + ": heading index " + std::to_string(b) +
                     " out of range (the result holds " + std::to_string(r.headings_rad.size()) +
                     " diffraction headings)");
  if (!(r.omega_rad_s > 0.0) || !std::isfinite(r.omega_rad_s))
    throw ModelError(std::string("bem ") + who + ": needs a wave frequency (0 < omega < inf)");
}

// Weights selecting "scattered wave of heading b plus the waves radiated by the motions":
// phi_d = phi_7 + sum_j (i omega xi_j) phi_j (radiation potentials are per unit velocity).
Eigen::VectorXcd disturbance_weights(const FrequencyResult& r, std::size_t b, const Vec6c* motion) {
  Eigen::VectorXcd w = Eigen::VectorXcd::Zero(r.source_strength.cols());
  w[6 + static_cast<Eigen::Index>(b)] = 1.0;
  if (motion)
    for (int j = 0; j < 6; ++j) w[j] = Complex(0.0, r.omega_rad_s) * (*motion)[j];
  return w;
}

}  // namespace

MeanDrift mean_drift_far_field(const PanelSolver& solver, const FrequencyResult& r, std::size_t b,
                               const Vec6c* motion, const FarFieldDriftOptions& options) {
  require_valid(options, "bem::mean_drift_far_field options");
  require_diffraction(r, b, "mean_drift_far_field");
  if (options.n_theta < 8) throw ModelError("bem mean_drift_far_field: n_theta must be >= 8");
  const double beta = r.headings_rad[b];
  // The quadrature angles, then theta = beta for the incident x disturbance cross terms.
  std::vector<double> theta(options.n_theta + 1);
  const double dtheta = 2.0 * units::pi / options.n_theta;
  for (int t = 0; t < options.n_theta; ++t) theta[t] = t * dtheta;
  theta[options.n_theta] = beta;
  std::vector<Complex> a, da;
  solver.far_field_pattern(r, disturbance_weights(r, b, motion), theta, a, da);

  double fx = 0.0, fy = 0.0, mz = 0.0;
  for (int t = 0; t < options.n_theta; ++t) {
    const double e = std::norm(a[t]);
    fx += e * std::cos(theta[t]);
    fy += e * std::sin(theta[t]);
    mz += (a[t] * std::conj(da[t])).imag();
  }
  fx *= dtheta;
  fy *= dtheta;
  mz *= 0.5 * dtheta;
  const Complex a_beta = a.back(), da_beta = da.back();
  const double root = std::sqrt(2.0 * units::pi);
  const double cross_force = 2.0 * root * (std::polar(1.0, 0.25 * units::pi) * std::conj(a_beta)).real();
  const double cross_moment = root * (std::polar(1.0, -0.25 * units::pi) * std::conj(da_beta)).real();

  const double k = r.wavenumber_rad_m, g = solver.options().gravity_m_s2, rho = solver.options().rho_kg_m3;
  const double n = group_velocity_m_s(r.omega_rad_s, k, r.depth_m) * k / r.omega_rad_s;  // c_g / c
  MeanDrift out;
  out.surge_N_m2 = -(rho * g * n / (2.0 * k)) * (fx + cross_force * std::cos(beta));
  out.sway_N_m2 = -(rho * g * n / (2.0 * k)) * (fy + cross_force * std::sin(beta));
  out.yaw_Nm_m2 = -(rho * g * n / (k * k)) * (mz + cross_moment);
  return out;
}

std::vector<WaterlineEdge> waterline_edges(const PanelSolver& solver) {
  const std::vector<FlatPanel> panels = solver.full_body_panels();
  std::vector<WaterlineEdge> edges;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const FlatPanel& panel = panels[p];
    // FlatPanel vertices are projected onto the panel's mean plane, which moves the waterline
    // vertices of a warped quadrilateral off z = 0 by up to ~1 % of its size (the MSS tanker
    // mesh: 94 of its 246 waterline edges pass a 1e-6 tolerance, 176 pass 1e-3, all 1e-2).
    const double tol = 1e-2 * panel.diameter_m;
    for (int e = 0; e < panel.n_vertices; ++e) {
      const Vec3& va = panel.vertices[e];
      const Vec3& vb = panel.vertices[(e + 1) % panel.n_vertices];
      if (std::abs(va.z()) > tol || std::abs(vb.z()) > tol) continue;
      const double length = (vb - va).norm();
      if (length <= tol) continue;
      Eigen::Vector2d horizontal(panel.normal.x(), panel.normal.y());
      if (horizontal.norm() < 1e-9)
        throw ModelError("bem waterline_edges: panel " + std::to_string(p + 1) +
                         " has a waterline edge but lies in a horizontal plane (no waterline normal)");
      WaterlineEdge edge;
      edge.panel = static_cast<int>(p);
      edge.midpoint_m = 0.5 * (va + vb);
      edge.midpoint_m.z() = 0.0;
      edge.length_m = length;
      edge.normal = horizontal.normalized();
      edges.push_back(edge);
    }
  }
  return edges;
}

namespace {

void add(MeanDrift& to, const MeanDrift& a) {
  to.surge_N_m2 += a.surge_N_m2;
  to.sway_N_m2 += a.sway_N_m2;
  to.yaw_Nm_m2 += a.yaw_Nm_m2;
}

// A load w [N/m^2 per unit normal] along the horizontal normal (nx, ny) with yaw lever arm
// (x n_y - y n_x) [m].
void add_along(MeanDrift& to, double w, double nx, double ny, double arm) {
  to.surge_N_m2 += w * nx;
  to.sway_N_m2 += w * ny;
  to.yaw_Nm_m2 += w * arm;
}

// Bilinear cross product of complex amplitudes. Not Eigen's cross(): for complex scalars that
// returns the CONJUGATE of the bilinear product (Eigen/src/Geometry/OrthoMethods.h), which gave
// X = xi + alpha x x with the wrong phase of the rotational part.
Vec3c cross(const Vec3c& a, const Vec3c& b) {
  return Vec3c(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}

// <Re(a e^{iwt}) x Re(b e^{iwt})> = Re(a x conj(b)) / 2, component-wise for 3-vectors.
Vec3 mean_cross(const Vec3c& a, const Vec3c& b) { return 0.5 * cross(a, b.conjugate()).real(); }

// All near-field terms for a prescribed motion (zero: the fixed body). The callers check the
// preconditions; a mesh without waterline edges throws `no_waterline_error` unless it is null.
NearFieldDriftTerms near_field_terms(const PanelSolver& solver, const GreenFunction& green, const FrequencyResult& r,
                                     std::size_t b, const Vec6c& motion, const Mat6& mass,
                                     const char* no_waterline_error) {
  const double omega = r.omega_rad_s, k = r.wavenumber_rad_m, h = r.depth_m;
  const double g = solver.options().gravity_m_s2, rho = solver.options().rho_kg_m3;
  const double beta = r.headings_rad[b];
  const Complex iw(0.0, omega);
  const Vec3c xi = motion.head<3>(), alpha = motion.tail<3>();
  const PanelSolver::BodyFlow flow = solver.body_flow(green, r, disturbance_weights(r, b, &motion));
  const std::vector<FlatPanel> panels = solver.full_body_panels();
  const std::vector<Vec6>& gn = solver.full_generalised_normals();

  NearFieldDriftTerms t;
  Vec3c f1 = Vec3c::Zero(), m1 = Vec3c::Zero();  // hydrodynamic first-order load about the origin
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const FlatPanel& panel = panels[p];
    Complex phi0;
    Vec3c grad0;
    incident_potential(panel.centroid, omega, k, h, beta, g, phi0, grad0);
    const Eigen::Index ip = static_cast<Eigen::Index>(p);
    const Vec3c velocity = grad0 + flow.velocity.row(ip).transpose();
    const Complex phi = phi0 + flow.potential[ip];
    const Vec3& nn = panel.normal;  // into the fluid
    const Vec3& c = panel.centroid;
    const double arm = c.x() * nn.y() - c.y() * nn.x();  // (x x n)_z
    // B: mean Bernoulli pressure -rho/4 |grad phi|^2, F = -int p n dS.
    const double q = 0.25 * rho * velocity.squaredNorm() * panel.area_m2;
    add_along(t.bernoulli, q, nn.x(), nn.y(), arm);
    // D: pressure gradient over the displacement, -rho <X . grad Phi_t> acting with -n.
    const Vec3c X = xi + cross(alpha, c.cast<Complex>());
    const Vec3c grad_t = iw * velocity;
    Complex xg = 0.0;
    for (int i = 0; i < 3; ++i) xg += X[i] * std::conj(grad_t[i]);
    const double d = 0.5 * rho * xg.real() * panel.area_m2;
    add_along(t.displacement, d, nn.x(), nn.y(), arm);
    // First-order hydrodynamic load, p_1 = -rho i omega phi.
    const Vec6& gnp = gn[p];
    f1 += (iw * rho * phi * panel.area_m2) * gnp.head<3>().cast<Complex>();
    m1 += (iw * rho * phi * panel.area_m2) * gnp.tail<3>().cast<Complex>();
  }
  // R: rotation of the normal (force and moment) and the moving lever arm (moment).
  const Vec3 af = mean_cross(alpha, f1), xf = mean_cross(xi, f1), am = mean_cross(alpha, m1);
  t.rotation.surge_N_m2 = af.x();
  t.rotation.sway_N_m2 = af.y();
  t.rotation.yaw_Nm_m2 = xf.z() + am.z();
  // Pinkster's rotation term with the total first-order load of a free body, -omega^2 M xi.
  const Vec6c load_total = -omega * omega * (mass.cast<Complex>() * motion);
  const Vec3 aft = mean_cross(alpha, load_total.head<3>()), xft = mean_cross(xi, load_total.head<3>()),
             amt = mean_cross(alpha, load_total.tail<3>());
  t.pinkster_rotation.surge_N_m2 = aft.x();
  t.pinkster_rotation.sway_N_m2 = aft.y();
  t.pinkster_rotation.yaw_Nm_m2 = xft.z() + amt.z();

  // W1, W2: waterline, the elevation extrapolated from the top panel's centroid to the edge
  // midpoint with the panel's own velocity (first-order Taylor).
  const std::vector<WaterlineEdge> edges = waterline_edges(solver);
  if (edges.empty() && no_waterline_error) throw ModelError(no_waterline_error);
  for (const WaterlineEdge& e : edges) {
    const FlatPanel& panel = panels[e.panel];
    Complex phi0;
    Vec3c grad0;
    incident_potential(panel.centroid, omega, k, h, beta, g, phi0, grad0);
    const Vec3c velocity = grad0 + flow.velocity.row(e.panel).transpose();
    const Vec3 dx = e.midpoint_m - panel.centroid;
    const Complex phi_wl = phi0 + flow.potential[e.panel] + velocity.x() * dx.x() + velocity.y() * dx.y() + velocity.z() * dx.z();
    const Complex zeta = Complex(0.0, -omega / g) * phi_wl;
    const Complex x3 = xi.z() + alpha.x() * e.midpoint_m.y() - alpha.y() * e.midpoint_m.x();
    const double arm = e.midpoint_m.x() * e.normal.y() - e.midpoint_m.y() * e.normal.x();
    const double w1 = -0.25 * rho * g * std::norm(zeta) * e.length_m;
    const double w2 = 0.5 * rho * g * (zeta * std::conj(x3)).real() * e.length_m;
    const double wr = -0.25 * rho * g * std::norm(zeta - x3) * e.length_m;
    add_along(t.waterline, w1, e.normal.x(), e.normal.y(), arm);
    add_along(t.waterline_motion, w2, e.normal.x(), e.normal.y(), arm);
    add_along(t.pinkster_waterline, wr, e.normal.x(), e.normal.y(), arm);
  }
  t.total = t.bernoulli;
  add(t.total, t.displacement);
  add(t.total, t.rotation);
  add(t.total, t.waterline);
  add(t.total, t.waterline_motion);
  t.pinkster = t.bernoulli;
  add(t.pinkster, t.displacement);
  add(t.pinkster, t.pinkster_rotation);
  add(t.pinkster, t.pinkster_waterline);
  return t;
}

}  // namespace

MeanDrift mean_drift_near_field_fixed(const PanelSolver& solver, const GreenFunction& green, const FrequencyResult& r,
                                      std::size_t b, bool allow_no_waterline) {
  require_diffraction(r, b, "mean_drift_near_field_fixed");
  // Zero motion: the displacement, rotation and waterline-motion terms vanish exactly.
  return near_field_terms(solver, green, r, b, Vec6c::Zero(), Mat6::Zero(),
                          allow_no_waterline ? nullptr
                                             : "bem mean_drift_near_field_fixed: the mesh has no waterline edges "
                                               "(z = 0); pass allow_no_waterline for a submerged body")
      .total;
}

MeanDrift mean_drift_near_field_free(const PanelSolver& solver, const GreenFunction& green, const FrequencyResult& r,
                                     std::size_t b, const Vec6c& motion, const Mat6& mass, NearFieldDriftTerms* terms) {
  require_diffraction(r, b, "mean_drift_near_field_free");
  if (solver.options().reference_point_m.norm() != 0.0)
    throw ModelError("bem mean_drift_near_field_free: the solver's reference point must be the origin (motions, "
                     "rotational radiation potentials and the yaw moment are all about x = y = z = 0)");
  if (!motion.allFinite() || !mass.allFinite())
    throw ModelError("bem mean_drift_near_field_free: motions and mass matrix must be finite");
  const NearFieldDriftTerms t = near_field_terms(
      solver, green, r, b, motion, mass, "bem mean_drift_near_field_free: the mesh has no waterline edges (z = 0)");
  if (terms) *terms = t;
  return t.total;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool FarFieldDriftOptions::is_valid(std::string* why) const {
  return OptionCheck("FarFieldDriftOptions", why).in_range("n_theta", n_theta, 16, 1000000);
}

}  // namespace moorspec::bem
