// Analytic panel meshes for the panel-method tests: hemisphere / sphere, truncated vertical cylinder;
// and a semi-analytic reference solution for the truncated cylinder (eigenfunction expansion).
//
// Panels are built from exact surface points; vertex order is fixed so that the right-hand normal
// points out of the body (into the fluid), as moorspec::bem::Mesh requires. Geometry (centroid,
// normal, area) is filled from the flat projection of moorspec::bem::make_flat_panel, so these
// meshes do not depend on Mesh::update_geometry.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/mesh.hpp"
#include "moorspec/bem/panel_integrals.hpp"

namespace moorspec::test {

/// Appends the panel (a, b, c, d) oriented so that its normal has a positive component along
/// `outward` (a triangle repeats a vertex).
inline void add_oriented_panel(bem::Mesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, const Vec3& outward) {
  std::array<Vec3, 4> v{a, b, c, d};
  bem::FlatPanel flat = bem::make_flat_panel(v);
  if (flat.normal.dot(outward) < 0.0) {
    v = {d, c, b, a};
    flat = bem::make_flat_panel(v);
  }
  bem::Panel p;
  p.vertices = v;
  p.centroid = flat.centroid;
  p.normal = flat.normal;
  p.area_m2 = flat.area_m2;
  mesh.panels.push_back(p);
}

/// Sphere-segment surface of radius R centred at the origin, polar angle theta measured from the
/// bottom pole (theta = 0 at z = -R) up to theta_max (pi/2: hemisphere z <= 0, pi: full sphere),
/// azimuth phi from phi0 to phi1. n_theta x n_phi panels (triangles at the pole).
inline void add_sphere_patch(bem::Mesh& mesh, double radius_m, double theta_max, int n_theta, double phi0,
                             double phi1, int n_phi) {
  auto point = [&](double theta, double phi) {
    return Vec3(radius_m * std::sin(theta) * std::cos(phi), radius_m * std::sin(theta) * std::sin(phi),
                -radius_m * std::cos(theta));
  };
  for (int i = 0; i < n_theta; ++i) {
    const double t0 = theta_max * i / n_theta, t1 = theta_max * (i + 1) / n_theta;
    for (int j = 0; j < n_phi; ++j) {
      const double p0 = phi0 + (phi1 - phi0) * j / n_phi, p1 = phi0 + (phi1 - phi0) * (j + 1) / n_phi;
      const Vec3 a = point(t0, p0), b = point(t0, p1), c = point(t1, p1), d = point(t1, p0);
      const Vec3 mid = point(0.5 * (t0 + t1), 0.5 * (p0 + p1));
      if (i == 0 && t0 == 0.0)
        add_oriented_panel(mesh, a, c, d, d, mid);  // pole: triangle
      else if (std::abs(t1 - units::pi) < 1e-12)
        add_oriented_panel(mesh, a, b, c, c, mid);  // top pole of a full sphere
      else
        add_oriented_panel(mesh, a, b, c, d, mid);
    }
  }
}

/// Floating hemisphere (z <= 0) of radius R. half_y: store only y <= 0 (phi in [pi, 2 pi]) and set
/// symmetric_y. n_phi counts panels on the stored azimuth range.
inline bem::Mesh hemisphere_mesh(double radius_m, int n_theta, int n_phi, bool half_y) {
  bem::Mesh mesh;
  mesh.name = "hemisphere";
  mesh.symmetric_y = half_y;
  if (half_y)
    add_sphere_patch(mesh, radius_m, units::pi / 2, n_theta, units::pi, 2 * units::pi, n_phi);
  else
    add_sphere_patch(mesh, radius_m, units::pi / 2, n_theta, 0.0, 2 * units::pi, n_phi);
  return mesh;
}

/// Closed sphere (for solid-angle identities).
inline bem::Mesh sphere_mesh(double radius_m, int n_theta, int n_phi) {
  bem::Mesh mesh;
  mesh.name = "sphere";
  add_sphere_patch(mesh, radius_m, units::pi, n_theta, 0.0, 2 * units::pi, n_phi);
  return mesh;
}

/// Spacing of the truncated-cylinder mesh over the draft and the bottom radius.
enum class CylinderGrading {
  corners,  ///< cosine in z (fine at the waterline and the bottom corner), sine in r (fine at the rim)
  uniform,  ///< equal steps in z and r (as e.g. WAMIT's cyl.gdf)
};

/// Truncated vertical cylinder of radius R and draft T (side z in [-T, 0] and flat bottom).
/// n_phi panels around the stored azimuth range, n_z over the draft, n_r rings on the bottom
/// (the inner ring is triangles). Default: cosine grading towards the waterline and the bottom
/// corner; CylinderGrading::uniform for equal steps.
inline bem::Mesh truncated_cylinder_mesh(double radius_m, double draft_m, int n_phi, int n_z, int n_r,
                                         bool half_y, CylinderGrading grading = CylinderGrading::corners) {
  bem::Mesh mesh;
  mesh.name = "cylinder";
  mesh.symmetric_y = half_y;
  const double phi0 = half_y ? units::pi : 0.0;
  const double phi1 = 2 * units::pi;
  // Cosine spacing: panels shrink towards the waterline and towards the bottom corner, where the
  // source strength varies fastest (edge singularity of the flow round the corner).
  auto zeta = [&](int k) {  // k = 0 at the waterline, n_z at the bottom
    const double s = static_cast<double>(k) / n_z;
    if (grading == CylinderGrading::uniform) return -draft_m * s;
    return -0.5 * draft_m * (1.0 - std::cos(units::pi * s));
  };
  auto radius = [&](int k) {  // k = 0 at the axis, n_r at the rim; finer towards the rim
    const double s = static_cast<double>(k) / n_r;
    if (grading == CylinderGrading::uniform) return radius_m * s;
    return radius_m * std::sin(0.5 * units::pi * s);
  };
  auto on_circle = [&](double r, double phi, double z) { return Vec3(r * std::cos(phi), r * std::sin(phi), z); };
  for (int j = 0; j < n_phi; ++j) {
    const double p0 = phi0 + (phi1 - phi0) * j / n_phi, p1 = phi0 + (phi1 - phi0) * (j + 1) / n_phi;
    const double pm = 0.5 * (p0 + p1);
    const Vec3 radial(std::cos(pm), std::sin(pm), 0.0);
    for (int k = 0; k < n_z; ++k) {
      const double za = zeta(k), zb = zeta(k + 1);
      add_oriented_panel(mesh, on_circle(radius_m, p0, za), on_circle(radius_m, p1, za), on_circle(radius_m, p1, zb),
                         on_circle(radius_m, p0, zb), radial);
    }
    for (int k = 0; k < n_r; ++k) {
      const double r0 = radius(k), r1 = radius(k + 1);
      const Vec3 down(0, 0, -1);
      if (k == 0)
        add_oriented_panel(mesh, Vec3(0, 0, -draft_m), on_circle(r1, p0, -draft_m), on_circle(r1, p1, -draft_m),
                           on_circle(r1, p1, -draft_m), down);
      else
        add_oriented_panel(mesh, on_circle(r0, p0, -draft_m), on_circle(r1, p0, -draft_m),
                           on_circle(r1, p1, -draft_m), on_circle(r0, p1, -draft_m), down);
    }
  }
  return mesh;
}

/// Submerged volume from the divergence theorem, V = int z n_z dS over the wetted surface
/// (outward normal; the waterplane z = 0 contributes nothing). Counts the mirror half.
inline double mesh_volume_m3(const bem::Mesh& mesh) {
  double v = 0.0;
  for (const auto& p : mesh.panels) v += p.centroid.z() * p.normal.z() * p.area_m2;  // exact for flat panels
  return mesh.symmetric_y ? 2.0 * v : v;
}

// --- Reference solution: matched eigenfunction expansion for the truncated cylinder -------------
// (used by tests/bem/test_bem_wamit_cylinder.cpp and tools/study_wamit_cylinder.cpp)
// Truncated vertical cylinder (radius a, draft T) in depth h, radiation per unit velocity
// (Garrett 1971, J. Fluid Mech. 50:433; Yeung 1981, Appl. Ocean Res. 3:119). phi = psi(r, z)
// cos(m theta), m = 0 (heave) or 1 (surge, pitch about the waterline origin).
//   outer r > a:  psi = sum_n A_n R_n(r)/R_n(a) Z_n(z), Z_n orthonormal on [-h, 0]:
//                 Z_0 ~ cosh k(z+h), R_0 = H_m^(2)(k r) (outgoing for e^{+i omega t}),
//                 Z_n ~ cos k_n(z+h), R_n = K_m(k_n r), k_n tan k_n h = -nu;
//                 omega -> inf: phi = 0 on z = 0, Z_n ~ cos((n - 1/2) pi (z+h)/h), all K_m.
//   inner r < a, -h < z < -T (gap d = h - T):
//                 psi = P + sum_j B_j S_j(r) Y_j(z), Y_j = cos(j pi (z+h)/d),
//                 S_j = I_m(mu_j r)/I_m(mu_j a), S_0 = (r/a)^m;
//                 P a particular solution carrying the bottom condition:
//                 heave  P = ((z+h)^2 - r^2/2)/(2d)            (psi_z = 1 at z = -T),
//                 pitch  P = -((z+h)^2 r - r^3/4)/(2d)          (psi_z = -r at z = -T),
//                 surge  P = 0.
//   r = a: psi continuous on [-h, -T] (projected on Y_j); psi_r of the outer region equals the
//          inner psi_r on [-h, -T] and the body condition (heave 0, surge 1, pitch z) on [-T, 0]
//          (projected on Z_l). No irregular frequencies; the only error is the truncation (the
//          corner singularity makes it algebraic: compare two truncations).
// Loads as in the panel method, F_kj = -rho int phi_j n_k dS = A_kj - (i/omega) B_kj.
struct EigenfunctionResult {
  Mat6 added_mass_over_rho = Mat6::Zero();         // A/rho [m^3, m^4, m^5]
  Mat6 damping_over_rho_omega = Mat6::Zero();      // B/(rho omega)
};

class CylinderEigenfunctionSolution {
 public:
  CylinderEigenfunctionSolution(double radius_m, double draft_m, double depth_m, int n_outer)
      : a_(radius_m), t_(draft_m), h_(depth_m), n_outer_(n_outer),
        n_inner_(std::max(4, static_cast<int>(std::lround(n_outer * (depth_m - draft_m) / depth_m)))) {
    // Composite 8-point Gauss-Legendre on [-h, -T] and [-T, 0] (smooth, at most ~n/2 oscillations).
    static const double x8[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    static const double w8[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    auto add = [&](double lo, double hi, int pieces, std::vector<double>& z, std::vector<double>& w) {
      for (int p = 0; p < pieces; ++p) {
        const double a = lo + (hi - lo) * p / pieces, b = lo + (hi - lo) * (p + 1) / pieces;
        const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
        for (int q = 0; q < 4; ++q)
          for (int sgn : {-1, 1}) {
            z.push_back(c + sgn * hw * x8[q]);
            w.push_back(hw * w8[q]);
          }
      }
    };
    const int pieces = 4 * n_outer + 40;
    add(-h_, -t_, pieces, z_gap_, w_gap_);
    add(-t_, 0.0, pieces, z_side_, w_side_);
  }

  /// omega [rad/s] (+inf: the omega -> inf limit), gravity g [m/s^2].
  EigenfunctionResult solve(double omega_rad_s, double g_m_s2) const {
    const bool infinite = std::isinf(omega_rad_s);
    const double nu = infinite ? 0.0 : omega_rad_s * omega_rad_s / g_m_s2;
    const double k0 = infinite ? 0.0 : bem::propagating_wavenumber_rad_m(nu, h_);
    // Outer vertical modes (value at z, log-derivative of the radial function at a, per m).
    const int n = n_outer_;
    std::vector<double> kn(n);
    std::vector<double> norm(n);
    for (int i = 0; i < n; ++i) {
      if (infinite) {
        kn[i] = (i + 0.5) * units::pi / h_;
      } else if (i == 0) {
        kn[i] = k0;
      } else {
        kn[i] = bem::evanescent_wavenumber_rad_m(nu, h_, i);
      }
      const double kh = kn[i] * h_;
      norm[i] = (!infinite && i == 0) ? std::sqrt(0.5 * h_ + std::sinh(2 * kh) / (4 * kn[i]))
                                      : std::sqrt(0.5 * h_ + std::sin(2 * kh) / (4 * kn[i]));
    }
    auto z_mode = [&](int i, double z) {
      return ((!infinite && i == 0) ? std::cosh(kn[i] * (z + h_)) : std::cos(kn[i] * (z + h_))) / norm[i];
    };
    const double d = h_ - t_;
    EigenfunctionResult out;
    for (int problem = 0; problem < 3; ++problem) {  // 0 heave (m 0), 1 surge (m 1), 2 pitch (m 1)
      const int m = problem == 0 ? 0 : 1;
      const int nb = n_inner_;
      Eigen::MatrixXcd lhs = Eigen::MatrixXcd::Zero(n + nb, n + nb);
      Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n + nb);
      // Radial log-derivatives R_n'(a)/R_n(a) (outer) and S_j'(a) (inner).
      std::vector<Complex> outer_log_derivative(n);
      for (int i = 0; i < n; ++i) {
        const double x = kn[i] * a_;
        if (!infinite && i == 0) {
          const Complex hm(std::cyl_bessel_j(m, x), -std::cyl_neumann(m, x));
          const Complex hm1 = m == 0 ? -Complex(std::cyl_bessel_j(1, x), -std::cyl_neumann(1, x))
                                     : Complex(std::cyl_bessel_j(m - 1, x), -std::cyl_neumann(m - 1, x)) - (m / x) * hm;
          outer_log_derivative[i] = kn[i] * hm1 / hm;
        } else {
          const double km = std::cyl_bessel_k(m, x);
          const double dk = m == 0 ? -std::cyl_bessel_k(1, x) : -std::cyl_bessel_k(m - 1, x) - (m / x) * km;
          outer_log_derivative[i] = kn[i] * dk / km;
        }
      }
      std::vector<double> mu(nb), inner_derivative(nb), y_norm2(nb);
      for (int j = 0; j < nb; ++j) {
        mu[j] = j * units::pi / d;
        y_norm2[j] = j == 0 ? d : 0.5 * d;
        if (j == 0) {
          inner_derivative[j] = m / a_;
        } else {
          const double x = mu[j] * a_;
          const double im = std::cyl_bessel_i(m, x);
          const double di = m == 0 ? std::cyl_bessel_i(1, x) : std::cyl_bessel_i(m - 1, x) - (m / x) * im;
          inner_derivative[j] = mu[j] * di / im;
        }
      }
      auto particular = [&](double r, double z) {
        const double s = z + h_;
        if (problem == 0) return (s * s - 0.5 * r * r) / (2 * d);
        if (problem == 2) return -(s * s * r - 0.25 * r * r * r) / (2 * d);
        return 0.0;
      };
      auto particular_r = [&](double r, double z) {
        const double s = z + h_;
        if (problem == 0) return -r / (2 * d);
        if (problem == 2) return -(s * s - 0.75 * r * r) / (2 * d);
        return 0.0;
      };
      auto body_condition = [&](double z) { return problem == 0 ? 0.0 : (problem == 1 ? 1.0 : z); };
      // Projections over the gap [-h, -T] and the side [-T, 0].
      for (std::size_t q = 0; q < z_gap_.size(); ++q) {
        const double z = z_gap_[q], w = w_gap_[q];
        for (int l = 0; l < n; ++l) {
          const double zl = z_mode(l, z);
          rhs[l] += w * particular_r(a_, z) * zl;
          for (int j = 0; j < nb; ++j) {
            const double c = w * std::cos(mu[j] * (z + h_)) * zl;  // C_jl
            lhs(l, n + j) -= inner_derivative[j] * c;               // - sum_j B_j S_j'(a) C_jl
            lhs(n + j, l) += c;                                     // sum_n A_n C_jn
          }
        }
        for (int j = 0; j < nb; ++j) rhs[n + j] += w * particular(a_, z) * std::cos(mu[j] * (z + h_));
      }
      for (std::size_t q = 0; q < z_side_.size(); ++q)
        for (int l = 0; l < n; ++l) rhs[l] += w_side_[q] * body_condition(z_side_[q]) * z_mode(l, z_side_[q]);
      for (int l = 0; l < n; ++l) lhs(l, l) += outer_log_derivative[l];
      for (int j = 0; j < nb; ++j) lhs(n + j, n + j) -= y_norm2[j];
      const Eigen::VectorXcd x = lhs.partialPivLu().solve(rhs);
      // Side integrals of psi_o(a, z) = sum A_n Z_n(z): plain and times z.
      Complex side = 0.0, side_z = 0.0;
      for (std::size_t q = 0; q < z_side_.size(); ++q) {
        Complex psi = 0.0;
        for (int l = 0; l < n; ++l) psi += x[l] * z_mode(l, z_side_[q]);
        side += w_side_[q] * psi;
        side_z += w_side_[q] * z_side_[q] * psi;
      }
      // Bottom integral int_0^a psi_i(r, -T) r^{m+1} dr (int I_m(mu r) r^{m+1} = a^{m+1} I_{m+1}(mu a)/mu).
      Complex bottom = 0.0;
      if (problem == 0) bottom = (d * d * a_ * a_ / 2 - std::pow(a_, 4) / 8) / (2 * d);
      if (problem == 2) bottom = -(d * d * std::pow(a_, 4) / 4 - std::pow(a_, 6) / 24) / (2 * d);
      for (int j = 0; j < nb; ++j) {
        const double sign = (j % 2 == 0) ? 1.0 : -1.0;  // Y_j(-T) = cos(j pi)
        double integral;
        if (j == 0) {
          integral = std::pow(a_, m + 2) / (2 * m + 2);  // int (r/a)^m r^{m+1} dr
        } else {
          const double xa = mu[j] * a_;
          integral = std::pow(a_, m + 1) * std::cyl_bessel_i(m + 1, xa) / (mu[j] * std::cyl_bessel_i(m, xa));
        }
        bottom += x[n + j] * sign * integral;
      }
      // Forces over rho per unit velocity (n_3 = -1 on the bottom; n_1 = cos, n_5 = z cos on the
      // side, n_5 = r cos on the bottom; the cos^2 average gives pi).
      auto store = [&](int k, int j, Complex f) {
        out.added_mass_over_rho(k, j) = f.real();
        out.damping_over_rho_omega(k, j) = infinite ? 0.0 : -f.imag();
      };
      if (problem == 0) {
        store(2, 2, 2 * units::pi * bottom);
      } else {
        const Complex f1 = -units::pi * a_ * side;
        const Complex f5 = -units::pi * (a_ * side_z + bottom);
        const int j = problem == 1 ? 0 : 4;
        store(0, j, f1);
        store(4, j, f5);
      }
    }
    // Axisymmetry: sway/roll from surge/pitch (A22 = A11, A44 = A55, A24 = -A15).
    for (Mat6* mat : {&out.added_mass_over_rho, &out.damping_over_rho_omega}) {
      Mat6& c = *mat;
      c(1, 1) = c(0, 0);
      c(3, 3) = c(4, 4);
      c(1, 3) = -c(0, 4);
      c(3, 1) = -c(4, 0);
    }
    return out;
  }

 private:
  double a_, t_, h_;
  int n_outer_, n_inner_;
  std::vector<double> z_gap_, w_gap_, z_side_, w_side_;
};

}  // namespace moorspec::test
