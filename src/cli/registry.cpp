#include "registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace moorspec::cli {

namespace {
std::vector<CommandSetup>& registry() {
  static std::vector<CommandSetup> setups;
  return setups;
}
}  // namespace

CommandRegistration::CommandRegistration(CommandSetup setup) { registry().push_back(std::move(setup)); }

namespace {
struct OptionField {
  CLI::App* sub;
  std::string option, field;
};
std::vector<OptionField>& option_fields() {
  static std::vector<OptionField> fields;
  return fields;
}
}  // namespace

namespace {
std::vector<const CLI::Option*>& infinite_allowed() {
  static std::vector<const CLI::Option*> options;
  return options;
}

/// A token that reads as a number but not a finite one ("nan", "inf", "1e400"): bad input for every
/// numeric option (a range check `v < lo` lets NaN through). Other text is left to the option.
std::string reject_non_finite(const std::string& token) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() && *end == '\0' && !std::isfinite(v))
    return "expected a finite number, got \"" + token + "\"";
  return "";
}

void add_finite_checks(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_expected_min() == 0) continue;  // flags
    if (std::find(infinite_allowed().begin(), infinite_allowed().end(), opt) != infinite_allowed().end()) continue;
    opt->check(CLI::Validator(reject_non_finite, "", "finite"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_finite_checks(*sub);
}
}  // namespace

void allow_infinite(const CLI::Option* option) { infinite_allowed().push_back(option); }

void setup_all_commands(CLI::App& app) {
  // A fresh App (the fuzz target parses many): forget the options of the previous one.
  option_fields().clear();
  infinite_allowed().clear();
  for (auto& setup : registry()) setup(app);
  add_finite_checks(app);
}

CLI::App* subcommand(CLI::App& parent, const std::string& name, const std::string& description) {
  for (CLI::App* sub : parent.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  CLI::App* sub = parent.add_subcommand(name, description);
  sub->require_subcommand(0, 1);
  return sub;
}


void map_option_to_field(CLI::App* sub, const std::string& option, const std::string& field) {
  option_fields().push_back({sub, option, field});
}

std::string cli_error_message(const std::string& what) {
  for (const OptionField& m : option_fields()) {
    if (!m.sub->parsed() || what.find(m.field + " =") == std::string::npos) continue;
    std::string given;
    if (const CLI::Option* opt = m.sub->get_option_no_throw(m.option); opt && opt->count() > 0)
      for (const std::string& r : opt->results()) given += (given.empty() ? " " : ",") + r;
    return "command line: " + m.option + given + ": " + what;
  }
  return what;
}

void print_json(const nlohmann::json& object) { std::cout << object.dump(2) << "\n"; }

}  // namespace moorspec::cli
