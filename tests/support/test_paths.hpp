// Where tests find the public verification data (../shared/data beside the clone; never copied
// into the project) and the moorspec executable.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "source_dir.hpp"

namespace moorspec::test {

inline std::string shared_data_dir() {
  if (const char* env = std::getenv("MOORSPEC_SHARED_DATA")) return env;
  return std::string(moorspec::configured_source_dir()) + "/../shared/data";
}

inline std::string shared_data(const std::string& relative) { return shared_data_dir() + "/" + relative; }

inline std::string source_path(const std::string& relative) {
  return std::string(moorspec::configured_source_dir()) + "/" + relative;
}

inline std::string cli_path() {
  if (const char* env = std::getenv("MOORSPEC_CLI")) return env;
  return std::string(moorspec::configured_source_dir()) + "/build/moorspec";
}

}  // namespace moorspec::test
