// Helpers shared by the CLI commands (parsing lists, formatting tables); JSON of matrices and
// vectors is the library's (core/json_output.hpp).
#pragma once

#include <Eigen/Dense>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/core/json_output.hpp"

namespace moorspec::cli {

/// "1,2.5,-3" -> {1, 2.5, -3}; throws InputError naming the option.
inline std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw InputError("<command line>", option, "expected a comma-separated list of numbers, got \"" + item + "\"");
    }
  }
  if (out.empty()) throw InputError("<command line>", option, "expected at least one number");
  return out;
}

inline std::string fixed(double v, int precision) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

/// Writes `text` to `path` (an output file given by `option`); InputError naming both when it cannot.
inline void write_text_file(const std::string& path, const std::string& option, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (f) f << text;
  if (!f) throw InputError(path, option, "cannot write the output file (does its directory exist?)");
}

}  // namespace moorspec::cli
