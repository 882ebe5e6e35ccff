#pragma once
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "test_paths.hpp"

namespace moorspec::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `moorspec ARGS`, capturing stdout and stderr through temporary files.
inline int run_cli(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
  char out_name[] = "/tmp/moorspec_out_XXXXXX";
  char err_name[] = "/tmp/moorspec_err_XXXXXX";
  const int fo = mkstemp(out_name), fe = mkstemp(err_name);
  close(fo);
  close(fe);
  const std::string cmd = cli_path() + " " + args + " >" + out_name + " 2>" + err_name;
  const int status = std::system(cmd.c_str());
  if (out) *out = slurp(out_name);
  if (err) *err = slurp(err_name);
  std::remove(out_name);
  std::remove(err_name);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace moorspec::test
