// The CLI is a thin layer: each subcommand lives in its own file (cmd_*.cpp) and registers
// itself here at start-up, so adding a command never touches main.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace moorspec::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

/// Registers a setup function; call from a static object in the command's file.
struct CommandRegistration {
  explicit CommandRegistration(CommandSetup setup);
};

/// Runs all registered setups on `app` (in registration order).
void setup_all_commands(CLI::App& app);

/// The subcommand `name` of `parent`, created if it does not exist yet (for nested groups such
/// as `moorspec hydro info` where several files add to `hydro`).
CLI::App* subcommand(CLI::App& parent, const std::string& name, const std::string& description);

/// Prints one JSON object on stdout (the `--json` contract), followed by a newline.
void print_json(const nlohmann::json& object);

}  // namespace moorspec::cli
