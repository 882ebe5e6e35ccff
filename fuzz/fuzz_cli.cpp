// libFuzzer target: command-line parsing and validation. The input is split into arguments at
// NUL and newline bytes and parsed by the real command tree (src/cli, without main.cpp); the
// commands' callbacks run too, in a scratch directory, so every value check is exercised.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "fuzz_common.hpp"
#include "registry.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::string dir = "/tmp/moorspec_fuzz_cli_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  std::cout.setstate(std::ios::failbit);  // commands print tables; keep the fuzzer's output readable
  std::cerr.setstate(std::ios::failbit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"moorspec"};
  std::string current;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  args.push_back(current);
  if (args.size() > 32) return 0;
  for (const auto& a : args)
    if (a == "build-default") return 0;  // builds every default database: minutes per input
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CLI::App app{"moorspec"};
  app.require_subcommand(1);
  moorspec::cli::setup_all_commands(app);
  moorspec::fuzz::expect_value_or_input_error([&] {
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::Error&) {
    }
  });
  return 0;
}
