// irme/reliability/monte_carlo.hpp — Monte Carlo design: N realisations of a design project with
// random layer thicknesses and moduli (and optionally φ), failure probability over time
// (docs/reliability.md).
//
// Each realisation is a copy of the typed design project with its sampled values applied
// (variability.hpp: layer thickness_m; asphalt modulus_factor × factor; unbound E0 × factor;
// shift_factor × factor) and run by design::run_design() with the one temperature source shared
// by every realisation (design::precompute_temperatures(), a function of depth: each realisation
// evaluates it at its own depths). The deterministic run of the mean project is done as well and
// gives distress.csv & co. Realisations run on `threads` threads; results depend on the seed and
// the realisation index only, so every output is byte-identical for any thread count.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "irme/design/design.hpp"
#include "irme/reliability/outputs.hpp"
#include "irme/reliability/variability.hpp"

namespace irme::reliability {

// A design project with its Monte Carlo settings.
struct ReliabilityProject {
  design::DesignProject design;
  std::optional<Variability> variability;  // the project's "variability" block, if any
};

// Reads PROJECT.json, applies the --set overrides (they may address /variability/...), takes the
// "variability" block out (read_variability) and gives the rest to design::parse_design_project().
ReliabilityProject read_reliability_project(const std::filesystem::path& path, const std::vector<std::string>& sets = {});
// The same from a document already read and overridden; relative file names against `dir`.
ReliabilityProject reliability_project_from(nlohmann::json doc, const std::filesystem::path& dir);

// The realisation's project: `mean` with the sample applied.
design::DesignProject realisation_project(const design::DesignProject& mean, const Sample& s);

struct MonteCarloOptions {
  int realisations = kDefaultRealisations;  // > 0
  std::uint64_t seed = 1;
  unsigned threads = 0;                     // 0 = the hardware's count
  // Called (from any worker thread, serialised by the caller if needed) after each realisation
  // with (realisations done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct MonteCarloResult {
  design::DesignResult deterministic;  // the mean project
  ReliabilityReport report;
  bool usable = true;                  // false if the deterministic run or any realisation stopped
  std::string message;
};

MonteCarloResult run_monte_carlo(const design::DesignProject& project, const Variability& variability,
                                 const MonteCarloOptions& options);

// The design outputs of the deterministic run, with summary.json's "reliability" object, plus
// reliability.csv, realisations.csv, reliability.svg and bands.svg.
std::vector<io::OutputFile> monte_carlo_outputs(const design::DesignProject& project, const MonteCarloResult& result);

// The outcome a statistic needs from one design run.
RealisationOutcome outcome_of(const design::DesignResult& r);

}  // namespace irme::reliability
