// irme report — one self-contained HTML page from an output folder (docs/report.md).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/report/html_report.hpp"

namespace {

struct ReportOptions {
  std::string folder;
  std::string output;
};

const irme::cli::CommandRegistrar registrar(90, [](CLI::App& app) {
  auto opts = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Write a one-file HTML report of an output folder of simulate, calibrate or design.");
  cmd->footer(
      "Reads OUTDIR/provenance.json (irme version, command line, date, SHA-256 of the input files, and the\n"
      "structure, traffic and climate of the run), the result files (summary.json, calibration.json, any\n"
      "other *.json), every *.svg plot and the CSV files it knows (history.csv, deflections.csv), and\n"
      "writes one HTML file with the plots inline: no scripts, fonts or network resources. It reflows at\n"
      "phone widths and prints on A4. Format: docs/report.md. Exit 2 for a folder without results.\n\n"
      "Example:\n"
      "  irme simulate examples/hvs-section/project.json -o out/hvs\n"
      "  irme report out/hvs -o out/hvs/report.html");
  cmd->add_option("outdir", opts->folder, "Output folder of irme simulate, calibrate or design")->required();
  cmd->add_option("-o,--output", opts->output, "HTML file to write")->required()->check(irme::cli::kOutputPath);
  cmd->callback([opts] {
    irme::report::write_html_report(opts->folder, opts->output);
    fmt::print(stderr, "wrote {}\n", opts->output);
  });
});

}  // namespace
