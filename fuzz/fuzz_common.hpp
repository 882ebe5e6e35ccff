// Shared by the libFuzzer targets: the contract every reader must keep on arbitrary bytes is
// "return a value or throw moorspec::InputError / ModelError" - never crash, hang, read out of
// bounds, hit undefined behaviour (the targets are built with ASan + UBSan) or throw anything else.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "moorspec/core/core.hpp"

namespace moorspec::fuzz {

/// Writes the input to a per-process file with extension `ext` (readers that take a path).
inline std::string write_input(const uint8_t* data, size_t size, const std::string& ext) {
  static const std::string dir = [] {
    std::string d = "/tmp/moorspec_fuzz_" + std::to_string(getpid());
    std::string cmd = "mkdir -p " + d;
    if (std::system(cmd.c_str()) != 0) std::abort();
    return d;
  }();
  const std::string path = dir + "/input" + ext;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Runs `f`; the project's own errors are the expected outcome of bad input, anything else
/// escapes and libFuzzer reports it as a crash.
template <typename F>
void expect_value_or_input_error(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const ModelError&) {
  }
}

}  // namespace moorspec::fuzz
