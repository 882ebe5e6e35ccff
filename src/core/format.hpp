// Number formatting for messages and text reports (internal: library code only; the CLI prints
// what the library's full_report functions give it).
#pragma once

#include <ios>
#include <sstream>
#include <string>

namespace moorspec::format {

/// Fixed-point with `precision` decimals: fixed(1.23456, 2) == "1.23".
inline std::string fixed(double v, int precision) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(precision);
  o << v;
  return o.str();
}

/// `precision` significant digits, shortest form: significant(0.123456, 4) == "0.1235".
inline std::string significant(double v, int precision = 4) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

/// Writes `s` padded with spaces to `width` (right-aligned; left-aligned when `left`).
inline void pad(std::ostream& o, const std::string& s, int width, bool left = false) {
  const int n = width - static_cast<int>(s.size());
  if (left) o << s;
  for (int i = 0; i < n; ++i) o << ' ';
  if (!left) o << s;
}

}  // namespace moorspec::format
