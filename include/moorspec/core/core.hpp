// moorspec core: units, constants, frames and the error types every module uses.
//
// SI inside (N, m, s, rad, kg). Conversions happen only at the edges (design files, CLI output).
// Frames follow the source report (ch. 6.1): earth-fixed X1..X3 with X3 up and X3 = 0 at chart
// datum (AHD); ship-bound x1..x3 with origin at the centre of gravity, x1 to the bow, x2 to port,
// x3 up. Wave directions are the direction waves travel TO, relative to the ship: stern-on 0 deg,
// head-on 180 deg (report symbol list), the same as WAMIT's beta for a bow pointing along +x.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace moorspec {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Complex = std::complex<double>;
using Vec6c = Eigen::Matrix<Complex, 6, 1>;
using Mat6c = Eigen::Matrix<Complex, 6, 6>;

namespace units {
inline constexpr double pi = std::numbers::pi;
inline constexpr double gravity_m_s2 = 9.80665;         // standard gravity, used everywhere
inline constexpr double rho_seawater_kg_m3 = 1025.0;    // default water density
inline constexpr double rho_air_kg_m3 = 1.225;
inline constexpr double tonne_force_N = 9806.65;        // 1 t (tonne-force) = 9.80665 kN
inline constexpr double kN = 1000.0;
inline constexpr double deg = pi / 180.0;                // multiply degrees to get radians

inline constexpr double to_rad(double degrees) { return degrees * deg; }
inline constexpr double to_deg(double radians) { return radians / deg; }
inline constexpr double tonnef_to_N(double t) { return t * tonne_force_N; }
inline constexpr double N_to_tonnef(double n) { return n / tonne_force_N; }
}  // namespace units

/// Names of the six rigid-body modes, in order.
inline constexpr const char* kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// Bad input: a file, a JSON path (RFC 6901 pointer, "" for the whole file) and the rule it broke.
/// The CLI prints what() on one line and exits with status 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string json_path, std::string rule);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string file_, json_path_, rule_;
};

/// Why a model could not be solved (stable: programs and studies group failures by it).
enum class ModelErrorCode {
  unspecified,       ///< "model_error": not classified yet
  not_converged,     ///< an iteration (equilibrium, pretension, fixed point) did not converge
  singular_system,   ///< a singular matrix (stiffness, Z(w))
  unrestrained,      ///< a degree of freedom without restoring (named in the message)
  outside_database,  ///< a frequency, heading, draft or depth outside the hydro database
  no_energy,         ///< a sea state with (almost) no energy where the database has data
  missing_data,      ///< the database lacks what the analysis needs (mass matrix, QTF, drift)
  database_mismatch, ///< the database is of another ship (Lpp, beam, draft, displacement)
};

/// "model_error", "not_converged", "singular_system", "unrestrained", "outside_database",
/// "no_energy", "missing_data", "database_mismatch".
const char* to_string(ModelErrorCode code);

/// A model that cannot be solved as given (unrestrained degree of freedom, an equilibrium that
/// does not converge, a singular system at a frequency). Also exit status 2: the input is at fault.
/// code() says which kind (ModelErrorCode::unspecified when thrown with a message only).
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& message)
      : std::runtime_error(message), code_(ModelErrorCode::unspecified) {}
  ModelError(ModelErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ModelErrorCode code() const { return code_; }

 private:
  ModelErrorCode code_;
};

/// Skew (cross-product) matrix: skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// Rotation matrix from ship-bound to earth-fixed axes for roll, pitch, yaw [rad]
/// (x-y-z Tait-Bryan angles, R = Rz(yaw) Ry(pitch) Rx(roll)).
Mat3 rotation_matrix(double roll_rad, double pitch_rad, double yaw_rad);

/// Derivatives of rotation_matrix with respect to roll, pitch and yaw.
void rotation_matrix_derivatives(double roll_rad, double pitch_rad, double yaw_rad, Mat3& d_roll,
                                 Mat3& d_pitch, Mat3& d_yaw);

/// Wraps an angle to [0, 360) degrees.
double wrap_degrees_360(double degrees);

}  // namespace moorspec
