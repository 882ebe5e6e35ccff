#include "registry.hpp"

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

void setup_all_commands(CLI::App& app) {
  for (auto& setup : registry()) setup(app);
}

CLI::App* subcommand(CLI::App& parent, const std::string& name, const std::string& description) {
  for (CLI::App* sub : parent.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  CLI::App* sub = parent.add_subcommand(name, description);
  sub->require_subcommand(0, 1);
  return sub;
}

void print_json(const nlohmann::json& object) { std::cout << object.dump(2) << "\n"; }

}  // namespace moorspec::cli
