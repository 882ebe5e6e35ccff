// moorspec: frequency-domain preliminary-design calculator for ships moored at open jetties.
#include <iostream>

#include "moorspec/core/core.hpp"
#include "registry.hpp"

namespace {

/// One printable line: control and non-ASCII bytes of a bad token become \xNN (a binary file's
/// bytes must not reach the terminal), and a message stays on one line.
std::string printable(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

/// For a command group left without a (valid) subcommand: "unknown command "X"; the commands of
/// moorspec hydro are: info, rao, ...". Empty when the error is about something else.
std::string unknown_command_message(CLI::App& app, int argc, char** argv) {
  CLI::App* group = &app;
  std::string path;  // "" at the top level, "hydro" for moorspec hydro ...
  for (;;) {
    auto parsed = group->get_subcommands();
    if (parsed.empty()) break;
    group = parsed.front();
    path += (path.empty() ? "" : " ") + group->get_name();
  }
  const auto children = group->get_subcommands([](CLI::App*) { return true; });
  if (children.empty()) return "";
  // The word the user gave where a command was expected: the first non-option argument after the
  // names of the commands that were recognised.
  std::string word;
  std::size_t depth = 0;
  const std::size_t levels = path.empty() ? 0 : 1 + static_cast<std::size_t>(std::count(path.begin(), path.end(), ' '));
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (!a.empty() && a[0] == '-') continue;
    if (depth++ < levels) continue;
    word = a;
    break;
  }
  std::string list;
  for (CLI::App* c : children) list += (list.empty() ? "" : ", ") + c->get_name();
  const std::string prefix = path.empty() ? "" : path + ": ";
  if (word.empty()) return prefix + "a command is required; commands: " + list;
  return prefix + "unknown command \"" + word + "\"; commands: " + list;
}

}  // namespace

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
    const std::string unknown = (dynamic_cast<const CLI::RequiredError*>(&e) || dynamic_cast<const CLI::ExtrasError*>(&e))
                                    ? unknown_command_message(app, argc, argv)
                                    : std::string();
    std::cerr << "moorspec: " << printable(unknown.empty() ? std::string(e.what()) : unknown) << "\n";
    return 2;
  } catch (const moorspec::InputError& e) {
    std::cerr << "moorspec: input error: " << printable(moorspec::cli::cli_error_message(e.what())) << "\n";
    return 2;
  } catch (const moorspec::ModelError& e) {
    std::cerr << "moorspec: model error: " << printable(moorspec::cli::cli_error_message(e.what())) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "moorspec: out of memory (the problem is too large for this machine)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "moorspec: internal error: " << printable(e.what()) << "\n";
    return 3;
  }
  return 0;
}
