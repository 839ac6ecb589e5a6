// cli/command_registry.hpp — how the irme subcommands plug into the CLI.
//
// Each cmd_<name>.cpp defines one static CommandRegistrar. Its setup function adds a CLI11
// subcommand to the app and sets its callback; the callback does the work and throws
// irme::InputError for bad input (main() prints "error: ..." and exits 2) or returns an exit
// code through set_exit_code() (e.g. 3 for a fit that did not converge).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace irme::cli {

struct CommandEntry {
  int order;                                  // position in `irme --help`
  std::function<void(CLI::App&)> setup;       // adds the subcommand
};

inline std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

struct CommandRegistrar {
  CommandRegistrar(int order, std::function<void(CLI::App&)> setup) {
    command_registry().push_back({order, std::move(setup)});
  }
};

// Exit status a command asks for when it returns normally (0 by default).
inline int& exit_code() {
  static int code = 0;
  return code;
}
inline void set_exit_code(int code) { exit_code() = code; }

// The check of every option that names a file or folder to write (-o, --report, --plot): an
// empty name is refused (`-o ""` wrote a design's files into the current folder), exit 2 with
// "error: --output: an empty file name; ...". Attach it with ->check(kOutputPath).
inline const CLI::Validator kOutputPath(
    [](std::string& name) {
      return name.empty() ? std::string("an empty file name; give the file or folder to write") : std::string();
    },
    "PATH", "output path");

// The command line as given (argv), for provenance.json; set by main().
inline std::vector<std::string>& command_line() {
  static std::vector<std::string> args;
  return args;
}

}  // namespace irme::cli
