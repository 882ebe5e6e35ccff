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

/// Runs all registered setups on `app` (in registration order), then gives every option that
/// takes a value a check rejecting non-finite numbers ("nan", "inf", "1e400") with its name.
void setup_all_commands(CLI::App& app);

/// Exempts `option` from that check (e.g. `hydro solve --depth inf`, deep water).
void allow_infinite(const CLI::Option* option);

/// The subcommand `name` of `parent`, created if it does not exist yet (for nested groups such
/// as `moorspec hydro info` where several files add to `hydro`).
CLI::App* subcommand(CLI::App& parent, const std::string& name, const std::string& description);

/// The CLI's name for a library options field. Library entry points check their options
/// (`XxxOptions::is_valid`, core/option_check.hpp) and name the field, e.g.
/// "DriftOptions::extra_damping_ratio = 1.5: must be in [0, 1]"; when `sub` ran and an error names
/// `field`, the CLI prints it as an error of `option` (with the value given on the command line),
/// so that commands keep no range checks of their own.
void map_option_to_field(CLI::App* sub, const std::string& option, const std::string& field);

/// An error message as the CLI prints it: prefixed by the command-line option whose mapped field
/// it names (see map_option_to_field), else unchanged.
std::string cli_error_message(const std::string& what);

/// Prints one JSON object on stdout (the `--json` contract), followed by a newline.
void print_json(const nlohmann::json& object);

}  // namespace moorspec::cli
