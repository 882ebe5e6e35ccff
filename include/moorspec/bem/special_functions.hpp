// Fast special functions for the Green-function hot paths (bem module).
//
// std::cyl_bessel_j / std::cyl_neumann are accurate but cost ~0.1-1 us per call; the panel
// solver needs J0, J1, Y0, Y1 of k R ~1e7 times per frequency. These versions are piecewise
// Chebyshev fits on unit intervals of x in [0, 40) (degree 17, fitted once at first use to the
// standard-library functions; the logarithmic parts of Y0, Y1 are split off analytically,
// A&S 9.1.13) and the Hankel asymptotic expansion (A&S 9.2.5-9.2.10, 12 terms) for x >= 40.
// Error < 5e-15 relative to max(|f|, min(1, 1/sqrt(x))) over (0, 120] (tests/test_green_special.cpp);
// thread-safe.
#pragma once

#include <array>
#include <vector>

namespace moorspec::bem {

/// Bessel functions of the first and second kind of orders 0 and 1 at one argument.
struct BesselJY01 {
  double j0 = 0.0, j1 = 0.0, y0 = 0.0, y1 = 0.0;
};

/// J0(x), J1(x), Y0(x), Y1(x) for x > 0 (x = 0 gives Y0 = Y1 = -inf). Dimensionless.
BesselJY01 bessel_jy01(double x);

/// Smooth parts of Y0, Y1 for 0 <= x <= 2 (A&S 9.1.11, 9.1.13, power series):
/// Yt0 = Y0 - (2/pi) ln(x/2) J0,  Yt1 = Y1 - (2/pi) ln(x/2) J1 + 2/(pi x).
void bessel_y01_smooth(double x, double& yt0, double& yt1);

/// Struve functions H0(x), H1(x) for 0 <= x <= 4 (A&S 12.1.3 power series).
void struve_h01(double x, double& h0, double& h1);

/// J0(x), J1(x) only, x >= 0 (cheaper: no logarithm).
void bessel_j01(double x, double& j0, double& j1);

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; n >= 1).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

/// A real function of two variables on a uniform grid, interpolated by bicubic Hermite
/// polynomials from f, f_x, f_y, f_xy at the nodes (C1 across cells; error O(h^4)).
/// Used for the per-frequency Green-function tables. Immutable after fill: thread-safe reads.
class HermiteTable2D {
 public:
  HermiteTable2D() = default;
  /// nx, ny >= 2 nodes on [x0, x1] x [y0, y1].
  HermiteTable2D(double x0, double x1, int nx, double y0, double y1, int ny);
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double x(int i) const { return x0_ + i * dx_; }
  double y(int j) const { return y0_ + j * dy_; }
  double x_max() const { return x0_ + (nx_ - 1) * dx_; }
  /// Node data {f, f_x, f_y, f_xy}.
  std::array<double, 4>& node(int i, int j) { return nodes_[static_cast<std::size_t>(i) * ny_ + j]; }
  const std::array<double, 4>& node(int i, int j) const { return nodes_[static_cast<std::size_t>(i) * ny_ + j]; }
  /// Interpolated f, f_x, f_y at (x, y), clamped to the grid.
  void evaluate(double x, double y, double& f, double& f_x, double& f_y) const;

 private:
  double x0_ = 0, dx_ = 1, y0_ = 0, dy_ = 1, inv_dx_ = 1, inv_dy_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::array<double, 4>> nodes_;
};

}  // namespace moorspec::bem
