// Monte Carlo design; see irme/reliability/monte_carlo.hpp.
#include "irme/reliability/monte_carlo.hpp"

#include <atomic>
#include <cmath>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"
#include "irme/io/json_output.hpp"
#include "irme/reliability/parallel.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"

namespace irme::reliability {

ReliabilityProject read_reliability_project(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  nlohmann::json doc = io::read_json_file(path);
  simulate::apply_overrides(doc, sets);
  auto dir = path.parent_path();
  if (dir.empty()) dir = ".";
  ReliabilityProject p = reliability_project_from(std::move(doc), dir);
  p.design.input_files.insert(p.design.input_files.begin(), path);
  return p;
}

ReliabilityProject reliability_project_from(nlohmann::json doc, const std::filesystem::path& dir) {
  nlohmann::json block;
  const bool has_block = doc.is_object() && doc.contains("variability");
  if (has_block) {
    block = doc["variability"];
    doc.erase("variability");
  }
  ReliabilityProject p;
  p.design = design::parse_design_project(doc, dir);
  if (has_block) {
    std::vector<std::string> names;
    for (const auto& L : p.design.layers) names.push_back(L.spec.name);
    p.variability = read_variability(block, "/variability", names);
  }
  return p;
}

design::DesignProject realisation_project(const design::DesignProject& mean, const Sample& s) {
  design::DesignProject p = mean;
  for (std::size_t j = 0; j < p.layers.size(); ++j) {
    auto& L = p.layers[j];
    if (j + 1 < p.layers.size()) L.spec.thickness_m = s.thickness_m[j];
    if (L.spec.kind == simulate::LayerKind::asphalt) L.modulus_factor *= s.modulus_factor[j];
    else L.spec.unbound.E0_Pa *= s.modulus_factor[j];
  }
  p.shift_factor *= s.shift_factor_factor;
  return p;
}

RealisationOutcome outcome_of(const design::DesignResult& r) {
  RealisationOutcome o;
  o.usable = r.usable;
  o.message = r.message;
  for (const auto& inc : r.increments) {
    o.pwc_percent.push_back(inc.pwc_percent);
    o.rut_m.push_back(inc.rut_total_m);
  }
  for (const auto& f : r.failures) {
    if (f.criterion == "cracking") o.life_cracking_years = f.age_years;
    else if (f.criterion == "rutting") o.life_rutting_years = f.age_years;
  }
  return o;
}

MonteCarloResult run_monte_carlo(const design::DesignProject& project, const Variability& variability,
                                 const MonteCarloOptions& options) {
  if (options.realisations <= 0) throw InputError("--realisations", fmt::format("must be > 0 for a Monte Carlo run, got {}", options.realisations));
  MonteCarloResult out;
  const auto temperatures = design::precompute_temperatures(project, {}, true);
  design::DesignRunOptions ro;
  ro.temperatures = temperatures;
  ro.grids = std::make_shared<design::SharedGrids>();  // the mean run's grids, the weights of all runs
  std::vector<double> mean_h;
  for (const auto& L : project.layers) mean_h.push_back(L.spec.thickness_m);
  const auto n = static_cast<std::size_t>(options.realisations);
  std::atomic<std::size_t> done{0};
  struct Run {  // one realisation
    Sample sample;
    RealisationOutcome outcome;
  };
  // The mean project's run first, on every thread (its own loops: DesignRunOptions::threads),
  // then the realisations one per thread: an odd count of runs no longer leaves one thread a
  // whole run behind the other at the end.
  design::DesignRunOptions mean_options = ro;
  mean_options.threads = options.threads;  // 0: all cores (run_design resolves it)
  design::DesignResult mean = design::run_design(project, mean_options);
  auto runs = parallel_map(n, options.threads, [&](std::size_t i) {
    Run run;
    run.sample = sample_realisation(variability, mean_h, options.seed, i);
    const design::DesignProject pi = realisation_project(project, run.sample);
    try {
      run.outcome = outcome_of(design::run_design(pi, ro));
    } catch (const InputError& e) {
      // A sampled structure the engine refuses (e.g. a layer far thinner than the mean).
      run.outcome.usable = false;
      run.outcome.message = e.what();
    }
    if (!run.outcome.usable && run.outcome.message.empty()) run.outcome.message = "stopped";
    const std::size_t d = ++done;
    if (options.progress) options.progress(d, n);
    return run;
  });
  out.deterministic = std::move(mean);
  ReliabilityReport& rep = out.report;
  rep.variability = variability;
  rep.seed = options.seed;
  for (const auto& L : project.layers) rep.layer_labels.push_back(simulate::column_label(L.spec.name));
  for (const auto& inc : out.deterministic.increments) {
    rep.dates.push_back(design::format_date(inc.date));
    rep.age_years.push_back(inc.age_years);
  }
  rep.pwc_limit_percent = project.limits.pwc_percent;
  rep.rut_limit_m = project.limits.rut_m;
  rep.design_life_years = project.time.design_life_years;
  for (std::size_t i = 0; i < n; ++i) {
    RealisationOutcome& o = runs[i].outcome;
    // A realisation that stopped early cannot count in the per-increment statistics.
    if (o.usable && o.pwc_percent.size() != rep.age_years.size()) {
      o.usable = false;
      o.message = fmt::format("{} increments instead of {}", o.pwc_percent.size(), rep.age_years.size());
    }
    rep.samples.push_back(std::move(runs[i].sample));
    rep.outcomes.push_back(std::move(o));
  }
  rep.statistics = compute_statistics(rep.outcomes, rep.age_years.size(), rep.pwc_limit_percent, rep.rut_limit_m,
                                      rep.design_life_years);
  if (!out.deterministic.usable) {
    out.usable = false;
    out.message = "the mean project stopped: " + out.deterministic.message;
  } else if (rep.statistics.stopped > 0) {
    out.usable = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!rep.outcomes[i].usable) {
        out.message = fmt::format("{} of {} realisations stopped (first: realisation {}: {})", rep.statistics.stopped, n, i + 1,
                                  rep.outcomes[i].message);
        break;
      }
    }
  }
  return out;
}

std::vector<io::OutputFile> monte_carlo_outputs(const design::DesignProject& project, const MonteCarloResult& result) {
  auto files = design::design_outputs(project, result.deterministic);
  for (auto& f : files) {
    if (f.name == "summary.json") {
      auto j = nlohmann::json::parse(f.content);
      // No run time in a Monte Carlo summary: every output is byte-identical for any thread count.
      j.erase("seconds");
      j["reliability"] = reliability_json(result.report);
      f.content = io::json_text(j);
    }
  }
  for (auto& f : reliability_outputs(result.report)) files.push_back(std::move(f));
  return files;
}

}  // namespace irme::reliability
