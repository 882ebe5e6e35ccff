// moorspec: frequency-domain preliminary-design calculator for ships moored at open jetties.
#include <iostream>

#include "moorspec/core/core.hpp"
#include "registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"moorspec: moored-ship statics, spectral response and quick yaw estimates"};
  app.require_subcommand(1);
  moorspec::cli::setup_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input too: one line on stderr, exit 2.
    std::cerr << "moorspec: " << e.what() << "\n";
    return 2;
  } catch (const moorspec::InputError& e) {
    std::cerr << "moorspec: input error: " << e.what() << "\n";
    return 2;
  } catch (const moorspec::ModelError& e) {
    std::cerr << "moorspec: model error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "moorspec: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
