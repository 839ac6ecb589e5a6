// irme fatigue-test — simulate a constant-strain four-point-bending fatigue test of a material.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/core/units.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/materials/material_file.hpp"
#include "irme/materials/time_hardening.hpp"

namespace {

struct FatigueTestOptions {
  std::string material;
  std::string temperature;
  std::string frequency;
  std::string strain;
  std::string shift_factor = "1";
  std::string until_ratio = "0.2";
  std::string points_per_decade = "20";
  std::string output;
};

double number_option(const std::string& text, const char* option) {
  return irme::parse_quantity(text, irme::Dimension::dimensionless, option);
}

void run_fatigue_test(const FatigueTestOptions& o) {
  namespace m = irme::materials;
  const double T = irme::parse_temperature_C(o.temperature, "--temperature");
  const double f = irme::parse_quantity(o.frequency, irme::Dimension::frequency_Hz, "--frequency");
  const double strain = irme::parse_strain_microstrain(o.strain, "--strain");
  const double phi = number_option(o.shift_factor, "--shift-factor");
  const double ratio = irme::parse_fraction(o.until_ratio, "--until-stiffness-ratio");
  const double per_decade = number_option(o.points_per_decade, "--points-per-decade");
  if (!(per_decade >= 1.0 && per_decade <= 1000.0 && per_decade == std::floor(per_decade))) {
    throw irme::InputError("--points-per-decade", "expected an integer from 1 to 1000, got " + o.points_per_decade);
  }
  irme::io::ensure_not_input(o.output, {o.material});
  if (o.output != "-") irme::io::check_output_target(o.output);

  const auto material = m::read_material_file(o.material);
  const m::FatigueModel& fatigue = m::require_fatigue(material, o.material);
  const m::BeamTest beam{T, f, strain, phi};
  m::BeamTestFields fields;  // the options' names, and the material file for the damage exponent
  fields.damage_exponent = o.material + ": /fatigue/alpha0";
  // The conditions' ranges, the damage below 1 at the ratio, a finite number of cycles: the
  // library's checks, which the Python module's beam functions share.
  const double n_end = m::checked_cycles_to_stiffness_ratio(material.master_curve, fatigue, beam, ratio, fields);
  const m::BeamCondition cond = m::beam_condition(material.master_curve, beam);

  // Grid: 10^(k/points_per_decade) cycles, k = 0, 1, ..., below n_end, then n_end itself.
  std::vector<double> cycles;
  for (long k = 0;; ++k) {
    const double n = std::pow(10.0, double(k) / per_decade);
    if (n >= n_end * (1.0 - 1e-9)) break;
    cycles.push_back(n);
  }
  cycles.push_back(n_end);
  const auto points = m::beam_response(material.master_curve, fatigue, beam, cycles);

  using irme::io::format_number;
  std::string csv = irme::io::csv_line({"cycles", "stiffness_MPa", "stiffness_ratio", "damage"});
  for (const auto& p : points) {
    csv += irme::io::csv_line({format_number(p.cycles), format_number(p.stiffness_MPa),
                               format_number(p.stiffness_ratio), format_number(p.damage)});
  }
  irme::io::write_output(o.output, csv);
  // With -o - the table is standard output; the summary goes to standard error.
  fmt::print(o.output == "-" ? stderr : stdout, "{}: initial stiffness {} MPa; stiffness ratio {} after {} cycles ({} rows)\n", o.output,
             format_number(cond.intact_modulus_MPa), format_number(ratio), format_number(n_end),
             points.size());
}

const irme::cli::CommandRegistrar registrar(30, [](CLI::App& app) {
  auto opts = std::make_shared<FatigueTestOptions>();
  auto* cmd = app.add_subcommand(
      "fatigue-test",
      "Simulate a constant-strain four-point-bending fatigue test (stiffness vs cycles) to a CSV file.");
  cmd->footer(
      "The beam is held at one temperature, frequency and strain amplitude. Damage grows by CalME's\n"
      "time hardening, omega = (MN/(phi*MNp))^a with MNp = A*(strain/strain_ref)^beta*(E/E_ref)^gamma*\n"
      "(Ei/E_ref)^delta re-evaluated continuously as the stiffness E falls (the continuous limit, computed in closed\n"
      "form; docs/materials.md). E and Ei come from the material's master curve at the temperature and\n"
      "the loading time of the frequency (the material's convention, 1/(2*pi*f) by default).\n\n"
      "Output columns: cycles (load cycles, not millions), stiffness_MPa, stiffness_ratio (E/Ei),\n"
      "damage (omega). Rows at 10^(k/N) cycles, k = 0, 1, ... (N = --points-per-decade), from 1 cycle\n"
      "up to the cycles at which the stiffness ratio reaches --until-stiffness-ratio, which is the\n"
      "last row.\n\n"
      "Example:\n"
      "  irme fatigue-test data/materials/hvs-top-lift.json --temperature 20 --frequency 10 \\\n"
      "      --strain 400 -o beam.csv");
  cmd->add_option("material", opts->material, "Material file with a \"fatigue\" block (JSON, docs/materials.md)")
      ->required();
  cmd->add_option("--temperature", opts->temperature,
                  "Test temperature: a number in degrees C, or with a unit (\"68 F\")")
      ->required();
  cmd->add_option("--frequency", opts->frequency, "Loading frequency in Hz (> 0)")->required();
  cmd->add_option("--strain", opts->strain, "Tensile strain amplitude: microstrain (> 0), or with a unit (\"0.04 %\" = 400)")->required();
  cmd->add_option("--shift-factor", opts->shift_factor, "Shift factor phi (> 0; default 1, the laboratory)");
  cmd->add_option("--until-stiffness-ratio", opts->until_ratio,
                  "Stop when E/Ei reaches this ratio, in (0, 1), or a percentage (\"20 %\") (default 0.2)");
  cmd->add_option("--points-per-decade", opts->points_per_decade,
                  "Rows per decade of cycles, integer 1-1000 (default 20)");
  cmd->add_option("-o,--output", opts->output, "Output CSV file (\"-\": standard output)")->required()->check(irme::cli::kOutputPath);
  cmd->callback([opts] { run_fatigue_test(*opts); });
});

}  // namespace
