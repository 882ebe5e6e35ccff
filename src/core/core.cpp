#include "moorspec/core/core.hpp"

#include <cmath>

namespace moorspec {

namespace {
std::string compose(const std::string& file, const std::string& path, const std::string& rule) {
  // No file (a library call with in-memory values): the path and the rule alone.
  std::string out = file.empty() ? std::string() : file + ": ";
  if (!path.empty()) out += "at " + path + ": ";
  out += rule;
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string json_path, std::string rule)
    : std::runtime_error(compose(file, json_path, rule)),
      file_(std::move(file)),
      json_path_(std::move(json_path)),
      rule_(std::move(rule)) {}

Mat3 rotation_matrix(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return rz * ry * rx;
}

void rotation_matrix_derivatives(double roll, double pitch, double yaw, Mat3& d_roll,
                                 Mat3& d_pitch, Mat3& d_yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 rx, ry, rz, drx, dry, drz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  drx << 0, 0, 0, 0, -sr, -cr, 0, cr, -sr;
  dry << -sp, 0, cp, 0, 0, 0, -cp, 0, -sp;
  drz << -sy, -cy, 0, cy, -sy, 0, 0, 0, 0;
  d_roll = rz * ry * drx;
  d_pitch = rz * dry * rx;
  d_yaw = drz * ry * rx;
}

double wrap_degrees_360(double degrees) {
  double w = std::fmod(degrees, 360.0);
  if (w < 0) w += 360.0;
  if (w >= 360.0) w -= 360.0;
  return w;
}

}  // namespace moorspec
