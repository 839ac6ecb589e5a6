// irme respond — multilayer linear elastic responses (displacements, stresses, strains) under
// circular loads, from a JSON input file (docs/respond-format.md, method in docs/response.md).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/json_input.hpp"
#include "irme/io/json_output.hpp"
#include "irme/response/respond_io.hpp"

namespace {

struct RespondOptions {
  std::string input;
  std::string output;
  std::string format = "json";
};

void run_respond(const RespondOptions& o) {
  if (o.format != "json" && o.format != "csv") {
    throw irme::InputError("--format", "expected json or csv, got '" + o.format + "'");
  }
  const bool to_stdout = o.output.empty() || o.output == "-";
  if (!to_stdout) {
    irme::io::ensure_not_input(o.output, {o.input});
    irme::io::check_output_target(o.output);
  }
  const auto input = irme::response::parse_respond_input(irme::io::read_json_file(o.input));
  const auto results = irme::response::solve_respond_input(input);
  const std::string text = o.format == "csv"
                               ? irme::response::respond_output_csv(input, results)
                               : irme::io::json_text(irme::response::respond_output_json(input, results));
  irme::io::write_output(to_stdout ? std::string("-") : o.output, text);
}

const irme::cli::CommandRegistrar registrar(10, [](CLI::App& app) {
  auto opts = std::make_shared<RespondOptions>();
  auto* cmd = app.add_subcommand(
      "respond", "Layered elastic response (Burmister) under circular loads: displacements, stresses, strains.");
  cmd->footer(
      "Input (JSON; numbers in SI, or strings with a unit such as \"63 mm\", \"6 GPa\", \"20 kN\"):\n"
      "  {\"layers\": [{\"thickness\": 0.15, \"modulus\": \"3 GPa\", \"poisson\": 0.35,\n"
      "               \"interface_below\": \"bonded\" | \"frictionless\" | {\"shear_spring\": \"1 MPa/mm\"}},\n"
      "              {\"modulus\": 1e8, \"poisson\": 0.45}],          (the last layer is the half-space)\n"
      "   \"loads\":  [{\"x\": 0, \"y\": 0, \"force\": \"40 kN\", \"pressure\": \"690 kPa\"}],  (two of force/pressure/radius)\n"
      "   \"points\": [{\"x\": 0, \"y\": 0, \"z\": 0.15, \"layer\": 1}]}     (layer picks the side of an interface)\n"
      "or a batch {\"cases\": [case, ...]}.\n"
      "A layer may also have a \"name\" (a label). name, thickness, poisson and interface_below are read\n"
      "by the layer reader of the HVS and design projects (the same units, ranges and messages).\n"
      "Output per point: displacement (x, y, z; z positive down), stress and strain tensors (tension\n"
      "positive, tensor shear strains), principal stresses and strains (ascending); SI units.\n"
      "Formats and column names: docs/respond-format.md. Method and accuracy: docs/response.md.\n\n"
      "Example:\n"
      "  irme respond section.json -o responses.csv --format csv");
  cmd->add_option("input", opts->input, "Input file (JSON)")->required();
  cmd->add_option("-o,--output", opts->output, "Output file (default, or \"-\": standard output)")->check(irme::cli::kOutputPath);
  cmd->add_option("--format", opts->format, "Output format: json (default) or csv");
  cmd->callback([opts] { run_respond(*opts); });
});

}  // namespace
