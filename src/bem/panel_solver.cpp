// Constant-panel source method: assembly, factorisation, radiation/diffraction loads (see
// panel_solver.hpp and docs/panel-method.md for the formulation and sign conventions).
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/core/option_check.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "wall_clock.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace moorspec::bem {
namespace {

using detail::Clock;
using detail::seconds_since;

using MatrixXc = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic>;

bool is_identity(const RankineImage& im) { return im.z_factor > 0.0 && im.z_offset_m == 0.0; }

// Generalised normal (n, (x - x_ref) x n) of a point with unit normal n.
Vec6 generalised_normal(const Vec3& x, const Vec3& n, const Vec3& ref) {
  Vec6 g;
  g.head<3>() = n;
  g.tail<3>() = (x - ref).cross(n);
  return g;
}

// The smooth (regular) part of G integrated over a source panel at the field point x: with the
// panel's Gauss points when x is within `q_reg` panel diameters of the source or of its
// free-surface image (where the finite-depth regular part varies logarithmically), otherwise with
// the one-point centroid rule. Adds to value [m] and gradient [-].
void add_regular_panel_integral(const GreenFunction& green, const FlatPanel& src, const Vec3& x, double q_reg,
                                Complex& value, Vec3c& gradient) {
  const Vec3& c = src.centroid;
  const Vec3 c_fs(c.x(), c.y(), -c.z());
  const double lim2 = q_reg * q_reg * src.diameter_m * src.diameter_m;
  Complex val;
  Vec3c grad;
  if ((x - c).squaredNorm() < lim2 || (x - c_fs).squaredNorm() < lim2) {
    for (int q = 0; q < src.n_gauss; ++q) {
      green.regular_part(x, src.gauss_points[q], val, grad);
      value += src.gauss_weights_m2[q] * val;
      gradient += src.gauss_weights_m2[q] * grad;
    }
  } else {
    green.regular_part(x, c, val, grad);
    value += src.area_m2 * val;
    gradient += src.area_m2 * grad;
  }
}

}  // namespace

double dense_system_bytes(std::size_t unknowns, bool symmetric_y) {
  const double n = static_cast<double>(unknowns);
  // S and D per parity (2 with y-symmetry), n x n complex doubles each.
  return 2.0 * (symmetric_y ? 2.0 : 1.0) * n * n * static_cast<double>(sizeof(Complex));
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 8e9;
}

bool PanelSolverOptions::is_valid(std::string* why) const {
  OptionCheck check("PanelSolverOptions", why);
  check.greater("rho_kg_m3", rho_kg_m3, 0.0).greater("gravity_m_s2", gravity_m_s2, 0.0).finite("reference_point_m", reference_point_m);
  // Headings beyond a few turns are a unit mistake (degrees given as radians, 1e300 taken modulo 2 pi).
  for (double b : headings_rad) check.in_range("headings_rad", b, -4.0 * units::pi, 4.0 * units::pi);
  return check.nested(integrals.is_valid(check.why_for_nested()))
      .at_least("regular_quadrature_within_diameters", regular_quadrature_within_diameters, 0.0);
}

PanelSolver::PanelSolver(const Mesh& mesh, PanelSolverOptions options) : options_(std::move(options)) {
  require_valid(options_, "bem::PanelSolver options");
  if (mesh.panels.empty()) throw ModelError("bem panel solver: mesh '" + mesh.name + "' has no panels");
  // Refuse before allocating: a mesh too large for memory ended in std::bad_alloc (exit 3).
  const double needed = dense_system_bytes(mesh.panels.size() + options_.lid.panels.size(), mesh.symmetric_y);
  if (needed > 0.8 * physical_memory_bytes())
    throw ModelError("bem panel solver: mesh '" + mesh.name + "' has " + std::to_string(mesh.panels.size()) +
                     " stored panels; its dense influence matrices need " + format_option_value(needed / 1e9) +
                     " GB, more than 80 % of this machine's " + format_option_value(physical_memory_bytes() / 1e9) +
                     " GB: use a coarser mesh");
  symmetric_ = mesh.symmetric_y;
  const Mesh& lid = options_.lid;
  if (!lid.panels.empty() && lid.symmetric_y != mesh.symmetric_y)
    throw ModelError("bem panel solver: lid '" + lid.name + "' and mesh '" + mesh.name + "' differ in symmetric_y");
  panels_.reserve(mesh.panels.size() + lid.panels.size());
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    try {
      panels_.push_back(make_flat_panel(mesh.panels[i].vertices));
    } catch (const ModelError& e) {
      throw ModelError("bem panel solver: mesh '" + mesh.name + "' panel " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  n_body_ = static_cast<int>(panels_.size());
  for (std::size_t i = 0; i < lid.panels.size(); ++i) {
    FlatPanel p;
    try {
      p = make_flat_panel(lid.panels[i].vertices);
    } catch (const ModelError& e) {
      throw ModelError("bem panel solver: lid '" + lid.name + "' panel " + std::to_string(i + 1) + ": " + e.what());
    }
    for (int v = 0; v < p.n_vertices; ++v)
      if (std::abs(p.vertices[v].z()) > 1e-6 * std::max(1.0, p.diameter_m))
        throw ModelError("bem panel solver: lid '" + lid.name + "' panel " + std::to_string(i + 1) +
                         " is not on the free surface z = 0");
    panels_.push_back(p);
  }
  if (symmetric_)
    for (const auto& p : panels_) mirrors_.push_back(mirror_panel_y(p));
  auto add_full = [&](const FlatPanel& p) {
    full_centroid_.push_back(p.centroid);
    full_normal_.push_back(p.normal);
    full_area_.push_back(p.area_m2);
    full_generalised_normal_.push_back(generalised_normal(p.centroid, p.normal, options_.reference_point_m));
  };
  auto add_lid = [&](const FlatPanel& p) {
    full_lid_centroid_.push_back(p.centroid);
    full_lid_area_.push_back(p.area_m2);
  };
  for (int i = 0; i < n_body_; ++i) add_full(panels_[i]);
  for (int i = 0; i < static_cast<int>(mirrors_.size()) && i < n_body_; ++i) add_full(mirrors_[i]);
  for (int i = n_body_; i < static_cast<int>(panels_.size()); ++i) add_lid(panels_[i]);
  for (int i = n_body_; i < static_cast<int>(mirrors_.size()); ++i) add_lid(mirrors_[i]);
}

void incident_potential(const Vec3& x, double omega, double k, double h, double beta, double g, Complex& phi0,
                        Vec3c& gradient) {
  const double phase = -k * (x.x() * std::cos(beta) + x.y() * std::sin(beta));
  const Complex e(std::cos(phase), std::sin(phase));
  const Complex amp = Complex(0.0, g / omega) * e;  // (i g / omega) e^{-ik(x cos b + y sin b)}
  double vertical, vertical_dz;  // cosh k(z+h)/cosh kh and its z-derivative / k
  if (std::isinf(h)) {
    vertical = vertical_dz = std::exp(k * x.z());
  } else {
    // Overflow-free forms: cosh k(z+h)/cosh kh = (e^{kz} + e^{-k(z+2h)})/(1 + e^{-2kh}).
    const double a = std::exp(k * x.z()), b = std::exp(-k * (x.z() + 2.0 * h)), c = 1.0 + std::exp(-2.0 * k * h);
    vertical = (a + b) / c;
    vertical_dz = (a - b) / c;
  }
  phi0 = amp * vertical;
  gradient = Vec3c(Complex(0.0, -k * std::cos(beta)) * phi0, Complex(0.0, -k * std::sin(beta)) * phi0,
                   amp * (k * vertical_dz));
}

double group_velocity_m_s(double omega, double k, double h) {
  const double c = omega / k;
  if (std::isinf(h) || k * h > 350.0) return 0.5 * c;
  return 0.5 * c * (1.0 + 2.0 * k * h / std::sinh(2.0 * k * h));
}

FrequencyResult PanelSolver::solve(const GreenFunction& green) const {
  const auto t_start = Clock::now();
  const int n = system_size();
  const int n_full = full_panel_count();
  const bool regular = green.has_regular_part();
  const double omega = green.omega_rad_s();
  const double k = green.wavenumber_rad_m();
  const double h = green.depth_m();
  const bool wave_problem = regular && std::isfinite(omega) && omega > 0.0;
  const double rho = options_.rho_kg_m3;
  const auto& images = green.rankine_images();
  const int n_images = static_cast<int>(images.size());
  const int n_sides = symmetric_ ? 2 : 1;

  FrequencyResult out;
  out.omega_rad_s = omega;
  out.wavenumber_rad_m = k;
  out.depth_m = h;

  // Image panels: image_panels[side][image][j]; the identity image reuses the panel itself.
  std::vector<std::vector<std::vector<FlatPanel>>> image_panels(n_sides);
  for (int side = 0; side < n_sides; ++side) {
    const auto& source = side == 0 ? panels_ : mirrors_;
    image_panels[side].resize(n_images);
    for (int m = 0; m < n_images; ++m) {
      if (is_identity(images[m])) continue;
      image_panels[side][m].reserve(n);
      for (const auto& p : source) image_panels[side][m].push_back(image_panel_z(p, images[m].z_factor, images[m].z_offset_m));
    }
  }

  // Influence matrices: potential S and normal derivative D, for the symmetric (+) and
  // antisymmetric (-) parity: S+- = S(direct panel) +- S(mirror panel).
  const auto t_assembly = Clock::now();
  std::vector<MatrixXc> S(n_sides, MatrixXc(n, n)), D(n_sides, MatrixXc(n, n));
  const PanelIntegralOptions& iopt = options_.integrals;
  const double q_reg = options_.regular_quadrature_within_diameters;

  // Columns (source panels) in parallel: each thread writes whole contiguous columns.
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec3& x = panels_[i].centroid;
      const Vec3& nx = panels_[i].normal;
      Complex s_side[2], d_side[2];
      for (int side = 0; side < n_sides; ++side) {
        const FlatPanel& src = side == 0 ? panels_[j] : mirrors_[j];
        double sv = 0.0;
        Vec3 gv = Vec3::Zero();
        for (int m = 0; m < n_images; ++m) {
          const FlatPanel& ip = is_identity(images[m]) ? src : image_panels[side][m][j];
          // On the lid (z = 0) the free-surface image of a lid panel is the panel itself.
          const bool self = side == 0 && i == j &&
                            (is_identity(images[m]) ||
                             (i >= n_body_ && images[m].z_factor < 0.0 && images[m].z_offset_m == 0.0));
          const RankineIntegral r = rankine_integral(ip, x, iopt, self);
          sv += images[m].coefficient * r.value_m;
          gv += images[m].coefficient * r.gradient;
        }
        Complex s = sv, d = nx.dot(gv);
        if (regular) {
          Complex value = 0.0;
          Vec3c grad = Vec3c::Zero();
          add_regular_panel_integral(green, src, x, q_reg, value, grad);
          s += value;
          d += nx.x() * grad.x() + nx.y() * grad.y() + nx.z() * grad.z();
        }
        s_side[side] = s;
        d_side[side] = d;
      }
      if (symmetric_) {
        S[0](i, j) = s_side[0] + s_side[1];
        D[0](i, j) = d_side[0] + d_side[1];
        S[1](i, j) = s_side[0] - s_side[1];
        D[1](i, j) = d_side[0] - d_side[1];
      } else {
        S[0](i, j) = s_side[0];
        D[0](i, j) = d_side[0];
      }
    }
  }
  out.assembly_s = seconds_since(t_assembly);

  // Right-hand sides on the full body: 6 radiation modes, then the diffraction headings.
  const std::vector<double> headings = wave_problem && options_.solve_diffraction ? options_.headings_rad
                                                                                   : std::vector<double>{};
  const int n_beta = static_cast<int>(headings.size());
  const int n_rhs = 6 + n_beta;
  MatrixXc f(n_full, n_rhs);
  MatrixXc phi0_full(n_full, n_beta);
  for (int p = 0; p < n_full; ++p) {
    for (int jm = 0; jm < 6; ++jm) f(p, jm) = full_generalised_normal_[p][jm];
    for (int b = 0; b < n_beta; ++b) {
      Complex phi0;
      Vec3c grad;
      incident_potential(full_centroid_[p], omega, k, h, headings[b], options_.gravity_m_s2, phi0, grad);
      phi0_full(p, b) = phi0;
      f(p, 6 + b) = -(full_normal_[p].x() * grad.x() + full_normal_[p].y() * grad.y() + full_normal_[p].z() * grad.z());
    }
  }

  // Solve per parity and recombine potentials on the full body.
  MatrixXc phi_full(n_full, n_rhs);
  const auto t_factor = Clock::now();
  const int nb = n_body_;     // hull unknowns per system
  const int n_lid = n - nb;   // lid unknowns per system (0: no irregular-frequency removal)
  if (n_lid > 0) {
    // Extended boundary condition (docs/panel-method.md): the interior flow has no vertical
    // velocity under the lid, d phi/dz(z = 0-) = 0. On z = 0 every G satisfies dG/dz = K G away
    // from the source and a lid source sheet (G ~ 2/r there) adds its one-sided jump 4 pi sigma:
    //     d phi/dz(0-) = 4 pi sigma(x) + K int sigma G dS = 0,   K = k tanh kh,
    // scaled by 1/(4 pi); zero right-hand side. K = 0 for the Rankine limits (sigma_lid = 0:
    // no irregular frequencies at omega = 0, and G = 0 on z = 0 at omega = inf).
    const double K = !wave_problem ? 0.0 : (std::isinf(h) || k * h > 350.0 ? k : k * std::tanh(k * h));
    for (int side = 0; side < n_sides; ++side) {
      D[side].bottomRows(n_lid) = (K / (4.0 * units::pi)) * S[side].bottomRows(n_lid);
      for (int i = nb; i < n; ++i) D[side](i, i) += 1.0;
    }
    const int n_parity = symmetric_ ? 2 : 1;
    MatrixXc f_parity[2], sigma_parity[2], phi_parity[2];
    for (int parity = 0; parity < n_parity; ++parity) {
      f_parity[parity] = MatrixXc::Zero(n, n_rhs);
      if (symmetric_)
        f_parity[parity].topRows(nb) = 0.5 * (f.topRows(nb) + (parity == 0 ? 1.0 : -1.0) * f.bottomRows(nb));
      else
        f_parity[parity].topRows(nb) = f;
    }
#pragma omp parallel for schedule(static, 1) num_threads(2)
    for (int parity = 0; parity < n_parity; ++parity) {
      Eigen::PartialPivLU<Eigen::Ref<MatrixXc>> lu(D[parity]);
      sigma_parity[parity] = lu.solve(f_parity[parity]);
      phi_parity[parity] = S[parity].topRows(nb) * sigma_parity[parity];
    }
    out.source_strength.resize(n_full + full_lid_panel_count(), n_rhs);
    if (symmetric_) {
      phi_full.topRows(nb) = phi_parity[0] + phi_parity[1];
      phi_full.bottomRows(nb) = phi_parity[0] - phi_parity[1];
      out.source_strength.topRows(nb) = sigma_parity[0].topRows(nb) + sigma_parity[1].topRows(nb);
      out.source_strength.middleRows(nb, nb) = sigma_parity[0].topRows(nb) - sigma_parity[1].topRows(nb);
      out.source_strength.middleRows(2 * nb, n_lid) = sigma_parity[0].bottomRows(n_lid) + sigma_parity[1].bottomRows(n_lid);
      out.source_strength.bottomRows(n_lid) = sigma_parity[0].bottomRows(n_lid) - sigma_parity[1].bottomRows(n_lid);
    } else {
      phi_full = phi_parity[0];
      out.source_strength = sigma_parity[0];
    }
  } else if (symmetric_) {
    // The two parities are independent: factor them concurrently, one thread each (Eigen runs
    // its kernels serially inside an OpenMP region). Coarse-grained parallelism is robust on a
    // shared, oversubscribed machine, where Eigen's fine-grained parallel GEMM degrades badly
    // (measured 6x slower for N = 1152 at load 6 on 2 cores).
    const MatrixXc f_parity[2] = {0.5 * (f.topRows(n) + f.bottomRows(n)), 0.5 * (f.topRows(n) - f.bottomRows(n))};
    MatrixXc phi_parity[2], sigma_parity[2];
#pragma omp parallel for schedule(static, 1) num_threads(2)
    for (int parity = 0; parity < 2; ++parity) {
      Eigen::PartialPivLU<Eigen::Ref<MatrixXc>> lu(D[parity]);
      sigma_parity[parity] = lu.solve(f_parity[parity]);
      phi_parity[parity] = S[parity] * sigma_parity[parity];
    }
    phi_full.topRows(n) = phi_parity[0] + phi_parity[1];
    phi_full.bottomRows(n) = phi_parity[0] - phi_parity[1];
    out.source_strength.resize(n_full, n_rhs);
    out.source_strength.topRows(n) = sigma_parity[0] + sigma_parity[1];
    out.source_strength.bottomRows(n) = sigma_parity[0] - sigma_parity[1];
  } else {
    Eigen::PartialPivLU<Eigen::Ref<MatrixXc>> lu(D[0]);
    out.source_strength = lu.solve(f);
    phi_full = S[0] * out.source_strength;
  }
  out.factorization_s = seconds_since(t_factor);

  // Loads. I_kj = int phi_j n_k dS; A - (i/omega) B = -rho I.
  Mat6c I = Mat6c::Zero();
  for (int p = 0; p < n_full; ++p)
    for (int jm = 0; jm < 6; ++jm)
      for (int km = 0; km < 6; ++km) I(km, jm) += phi_full(p, jm) * (full_generalised_normal_[p][km] * full_area_[p]);
  out.added_mass = -rho * I.real();
  out.damping = wave_problem ? Mat6(rho * omega * I.imag()) : Mat6::Zero();
  out.radiation_potential_m = phi_full.leftCols(6);

  if (wave_problem) {
    out.headings_rad = options_.headings_rad;
    for (int b = 0; b < n_beta; ++b) {
      Vec6c X = Vec6c::Zero();
      for (int p = 0; p < n_full; ++p) {
        const Complex total = phi0_full(p, b) + phi_full(p, 6 + b);
        X += (total * full_area_[p]) * full_generalised_normal_[p].cast<Complex>();
      }
      out.excitation_diffraction.push_back(Complex(0.0, omega * rho) * X);
    }
    for (double beta : options_.headings_rad) out.excitation_haskind.push_back(haskind_excitation(out, beta));
  }
  out.total_s = seconds_since(t_start);
  return out;
}

Vec6c PanelSolver::haskind_excitation(const FrequencyResult& r, double beta) const {
  if (r.radiation_potential_m.rows() != full_panel_count())
    throw ModelError("bem haskind_excitation: result does not belong to this solver");
  Vec6c X = Vec6c::Zero();
  for (int p = 0; p < full_panel_count(); ++p) {
    Complex phi0;
    Vec3c grad;
    incident_potential(full_centroid_[p], r.omega_rad_s, r.wavenumber_rad_m, r.depth_m, beta, options_.gravity_m_s2,
                       phi0, grad);
    const Vec3& nn = full_normal_[p];
    const Complex dphi0_dn = nn.x() * grad.x() + nn.y() * grad.y() + nn.z() * grad.z();
    for (int km = 0; km < 6; ++km)
      X[km] += (phi0 * full_generalised_normal_[p][km] - r.radiation_potential_m(p, km) * dphi0_dn) * full_area_[p];
  }
  return Complex(0.0, r.omega_rad_s * options_.rho_kg_m3) * X;
}

Complex PanelSolver::far_field_elevation(const FrequencyResult& r, int column, double theta) const {
  if (r.source_strength.rows() != full_panel_count() + full_lid_panel_count() || column < 0 ||
      column >= r.source_strength.cols())
    throw ModelError("bem far_field_elevation: no such problem in this result");
  Eigen::VectorXcd weights = Eigen::VectorXcd::Zero(r.source_strength.cols());
  weights[column] = 1.0;
  std::vector<Complex> a, da;
  far_field_pattern(r, weights, {theta}, a, da);
  return a[0];
}

void PanelSolver::far_field_pattern(const FrequencyResult& r, const Eigen::VectorXcd& weights,
                                    const std::vector<double>& thetas, std::vector<Complex>& elevation,
                                    std::vector<Complex>& derivative) const {
  const int n_full = full_panel_count(), n_lid = full_lid_panel_count();
  if (r.source_strength.rows() != n_full + n_lid || weights.size() != r.source_strength.cols())
    throw ModelError("bem far_field_pattern: result does not belong to this solver or weights mis-sized");
  if (!(r.omega_rad_s > 0.0) || !std::isfinite(r.omega_rad_s)) throw ModelError("bem far_field_pattern: needs a wave frequency");
  const double k = r.wavenumber_rad_m, h = r.depth_m, g = options_.gravity_m_s2;
  const double nu = r.omega_rad_s * r.omega_rad_s / g;
  // C0 cosh^2(kh) = k^2 / (h k^2 sech^2(kh) + nu), -> k in deep water (overflow-free form).
  double c0_cosh2;
  if (std::isinf(h)) {
    c0_cosh2 = k;
  } else {
    const double sech = 1.0 / std::cosh(std::min(k * h, 350.0));
    c0_cosh2 = k * k / (h * k * k * sech * sech + nu);
  }
  // Combined strength times area times the depth factor cosh k(zeta + h)/cosh kh of each source
  // (overflow-free as in incident_potential; lid sources sit at z = 0: factor 1).
  const Eigen::VectorXcd sigma = r.source_strength * weights;
  std::vector<Complex> w(n_full + n_lid);
  std::vector<Vec3> x(n_full + n_lid);
  for (int p = 0; p < n_full; ++p) {
    const Vec3& c = full_centroid_[p];
    const double vertical = std::isinf(h) ? std::exp(k * c.z())
                                          : (std::exp(k * c.z()) + std::exp(-k * (c.z() + 2.0 * h))) / (1.0 + std::exp(-2.0 * k * h));
    w[p] = sigma[p] * (full_area_[p] * vertical);
    x[p] = c;
  }
  for (int q = 0; q < n_lid; ++q) {
    w[n_full + q] = sigma[n_full + q] * full_lid_area_[q];
    x[n_full + q] = full_lid_centroid_[q];
  }
  // phi_s ~ Z(z) A(theta) e^{-ikr}/sqrt(kr), A = -i 2 pi C0 cosh^2(kh) sqrt(2/pi) e^{i pi/4} sum;
  // eta = -(i omega/g) phi at z = 0, so a = -(omega/g) 2 pi C0 cosh^2 sqrt(2/pi) e^{i pi/4} sum.
  const Complex e_pi4(std::cos(0.25 * units::pi), std::sin(0.25 * units::pi));
  const Complex factor = -(r.omega_rad_s / g) * 2.0 * units::pi * c0_cosh2 * std::sqrt(2.0 / units::pi) * e_pi4;
  elevation.assign(thetas.size(), Complex(0.0));
  derivative.assign(thetas.size(), Complex(0.0));
  for (std::size_t t = 0; t < thetas.size(); ++t) {
    const double ct = std::cos(thetas[t]), st = std::sin(thetas[t]);
    Complex sum = 0.0, dsum = 0.0;
    for (std::size_t p = 0; p < w.size(); ++p) {
      const double phase = k * (x[p].x() * ct + x[p].y() * st);
      const Complex term = w[p] * Complex(std::cos(phase), std::sin(phase));
      sum += term;
      // d/dtheta e^{i k (x cos + y sin)} = i k (-x sin + y cos) e^{...}
      dsum += term * Complex(0.0, k * (-x[p].x() * st + x[p].y() * ct));
    }
    elevation[t] = factor * sum;
    derivative[t] = factor * dsum;
  }
}

std::vector<FlatPanel> PanelSolver::full_body_panels() const {
  std::vector<FlatPanel> out(panels_.begin(), panels_.begin() + n_body_);
  if (symmetric_) out.insert(out.end(), mirrors_.begin(), mirrors_.begin() + n_body_);
  return out;
}

PanelSolver::BodyFlow PanelSolver::body_flow(const GreenFunction& green, const FrequencyResult& r,
                                             const Eigen::VectorXcd& weights) const {
  const int n_full = full_panel_count(), n_lid_full = full_lid_panel_count();
  if (r.source_strength.rows() != n_full + n_lid_full || weights.size() != r.source_strength.cols())
    throw ModelError("bem body_flow: result does not belong to this solver or weights mis-sized");
  if (green.omega_rad_s() != r.omega_rad_s || green.depth_m() != r.depth_m)
    throw ModelError("bem body_flow: the Green function is not the one the result was solved with");
  const Eigen::VectorXcd sigma = r.source_strength * weights;
  // All source panels of the full body with their row in source_strength: hull (stored, mirror),
  // then lid (stored, mirror).
  const int nb = n_body_, n_lid = static_cast<int>(panels_.size()) - nb;
  std::vector<const FlatPanel*> sources;
  std::vector<int> rows;
  for (int j = 0; j < nb; ++j) sources.push_back(&panels_[j]), rows.push_back(j);
  if (symmetric_)
    for (int j = 0; j < nb; ++j) sources.push_back(&mirrors_[j]), rows.push_back(nb + j);
  const int lid_row0 = symmetric_ ? 2 * nb : nb;
  for (int j = 0; j < n_lid; ++j) sources.push_back(&panels_[nb + j]), rows.push_back(lid_row0 + j);
  if (symmetric_)
    for (int j = 0; j < n_lid; ++j) sources.push_back(&mirrors_[nb + j]), rows.push_back(lid_row0 + n_lid + j);
  const std::vector<FlatPanel> field = full_body_panels();
  const auto& images = green.rankine_images();
  const bool regular = green.has_regular_part();
  const PanelIntegralOptions& iopt = options_.integrals;
  const double q_reg = options_.regular_quadrature_within_diameters;
  // Image panels of every source, once (not per field point).
  std::vector<std::vector<FlatPanel>> source_images(sources.size());
  for (std::size_t q = 0; q < sources.size(); ++q)
    for (const RankineImage& im : images)
      source_images[q].push_back(is_identity(im) ? *sources[q] : image_panel_z(*sources[q], im.z_factor, im.z_offset_m));
  BodyFlow flow;
  flow.potential.resize(n_full);
  flow.velocity.resize(n_full, 3);
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n_full; ++i) {
    const Vec3& x = field[i].centroid;
    Vec3c sum = Vec3c::Zero();
    Complex potential = 0.0;
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const FlatPanel& src = *sources[s];
      const bool self = static_cast<int>(s) == i;  // hull sources come first, in field order
      Vec3 gv = Vec3::Zero();
      double sv = 0.0;
      for (std::size_t m = 0; m < images.size(); ++m) {
        const RankineIntegral ri = rankine_integral(source_images[s][m], x, iopt, self && is_identity(images[m]));
        gv += images[m].coefficient * ri.gradient;
        sv += images[m].coefficient * ri.value_m;
      }
      Vec3c grad = gv.cast<Complex>();
      Complex value = sv;
      if (regular) add_regular_panel_integral(green, src, x, q_reg, value, grad);
      sum += sigma[rows[s]] * grad;
      potential += sigma[rows[s]] * value;
    }
    flow.velocity.row(i) = sum.transpose();
    flow.potential[i] = potential;
  }
  return flow;
}

}  // namespace moorspec::bem
