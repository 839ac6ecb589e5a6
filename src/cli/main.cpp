// irme — command-line front end. Every subcommand lives in its own cmd_<name>.cpp.
#include <algorithm>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"irme — incremental-recursive mechanistic-empirical analysis of flexible pavements.\n"
               "SI units throughout; see `irme <command> --help` and docs/."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "irme 0.1.0");
  auto entries = irme::cli::command_registry();
  std::stable_sort(entries.begin(), entries.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  for (auto& e : entries) e.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const irme::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 4;
  }
  return irme::cli::exit_code();
}
