// irme modulus — the (damaged) master-curve modulus of an asphalt material at one condition.
#include <cmath>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/core/units.hpp"
#include "irme/io/csv.hpp"
#include "irme/materials/material_file.hpp"

namespace {

struct ModulusOptions {
  std::string material;
  std::string temperature;
  std::string frequency;
  std::string loading_time;
  std::string damage = "0";
};

double damage_option(const std::string& text) {
  const double w = irme::parse_fraction(text, "--damage");
  if (!(w >= 0.0 && w < 1.0)) {
    throw irme::InputError("--damage", "damage must be in [0, 1), got " + text);
  }
  return w;
}

void run_modulus(const ModulusOptions& o) {
  const auto material = irme::materials::read_material_file(o.material);
  const double T = irme::parse_temperature_C(o.temperature, "--temperature");
  if (!(T > -273.15)) {
    throw irme::InputError("--temperature", "temperature must be above absolute zero (-273.15 C), got " +
                                                o.temperature);
  }
  if (!irme::kTemperatureRange_C.contains(T)) {  // as fatigue-test and the lab files
    throw irme::InputError("--temperature", std::string("temperature must be ") + irme::kTemperatureRange_C.text +
                                                ", got " + o.temperature);
  }
  double lt = 0.0;
  if (!o.frequency.empty()) {
    const double f = irme::parse_quantity(o.frequency, irme::Dimension::frequency_Hz, "--frequency");
    if (!(f > 0.0)) throw irme::InputError("--frequency", "frequency must be positive, got " + o.frequency);
    if (!irme::kFrequencyRange_Hz.contains(f)) {
      throw irme::InputError("--frequency", std::string("frequency must be ") + irme::kFrequencyRange_Hz.text +
                                                ", got " + o.frequency);
    }
    lt = material.master_curve.loading_time_at_frequency_s(f);
  } else if (!o.loading_time.empty()) {
    lt = irme::parse_quantity(o.loading_time, irme::Dimension::time_s, "--loading-time");
    if (!(lt > 0.0)) {
      throw irme::InputError("--loading-time", "loading time must be positive, got " + o.loading_time);
    }
    if (!irme::kLoadingTimeRange_s.contains(lt)) {
      throw irme::InputError("--loading-time", std::string("loading time must be ") + irme::kLoadingTimeRange_s.text +
                                                   ", got " + o.loading_time);
    }
  } else {
    throw irme::InputError("--frequency", "give the loading as --frequency HZ or --loading-time S");
  }
  const double w = damage_option(o.damage);
  const double E = material.master_curve.modulus_MPa(T, lt, w);
  if (!(std::isfinite(E) && E > 0.0)) {
    // The material file's bounds keep the curve finite at its reference temperature; far from
    // it (a temperature a hair above absolute zero) the viscosity may still overflow.
    throw irme::InputError("--temperature", fmt::format("the master curve of {} gives no finite modulus at {} C "
                                                        "and loading time {} s (got {})",
                                                        o.material, T, lt, E));
  }
  fmt::print("{}\n", irme::io::format_number(E));
}

const irme::cli::CommandRegistrar registrar(20, [](CLI::App& app) {
  auto opts = std::make_shared<ModulusOptions>();
  auto* cmd = app.add_subcommand(
      "modulus",
      "Print an asphalt material's modulus (MPa) from its master curve.");
  cmd->footer(
      "Evaluates log10 E = delta + alpha*(1 - damage)/(1 + exp(beta + gamma*log10 tr)) with the reduced\n"
      "time tr from the A-VTS viscosity (seed paper Eqs 1-4; docs/materials.md). Prints E in MPa on\n"
      "one line (10 significant digits).\n"
      "The loading time is given directly (--loading-time) or from a laboratory frequency with the\n"
      "material's convention (\"loading_time\": \"1/(2*pi*f)\" by default, or \"1/f\").\n"
      "For a pavement layer use the loading time lt = (0.2 m + z)/v at one third of the layer depth.\n\n"
      "Example (seed paper Table 2, E_ref = 9028 MPa):\n"
      "  irme modulus data/materials/hvs-top-lift.json --temperature 20 --loading-time 0.015");
  cmd->add_option("material", opts->material, "Material file (JSON, docs/materials.md)")
      ->required();
  cmd->add_option("--temperature", opts->temperature,
                  "Temperature: a number in degrees C, or with a unit (\"68 F\", \"293.15 K\")")
      ->required();
  auto* f = cmd->add_option("--frequency", opts->frequency,
                            "Loading frequency in Hz (or with a unit, \"10 Hz\")");
  auto* lt = cmd->add_option("--loading-time", opts->loading_time,
                             "Loading time in s (or with a unit, \"15 ms\")");
  f->excludes(lt);
  lt->excludes(f);
  cmd->add_option("--damage", opts->damage, "Fatigue damage omega in [0, 1), or a percentage (\"50 %\") (default 0: intact)");
  cmd->callback([opts] { run_modulus(*opts); });
});

}  // namespace
