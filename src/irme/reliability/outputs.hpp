// irme/reliability/outputs.hpp — the files of a Monte Carlo design (docs/reliability.md §4).
//
//   reliability.csv   increment,date,age_years,p_cracking,p_rutting,p_either,
//                     pwc_percent_q10,pwc_percent_q50,pwc_percent_q90,rut_mm_q10,rut_mm_q50,rut_mm_q90
//   realisations.csv  realisation,status,<layer>_thickness_mm..., <layer>_modulus_factor...,
//                     shift_factor,life_cracking_years,life_rutting_years,final_pwc_percent,
//                     final_rut_mm,message (a thickness column only for layers whose thickness varies,
//                     a factor column only for layers whose modulus varies, shift_factor only when φ varies)
//   reliability.svg   failure probability (cracking, rutting, either) against age, with the 5 % line
//   bands.svg         10/50/90 % bands of PWC and rut against age, with the limits
// and the "reliability" object of summary.json (reliability_json()).
// Numbers are printed with io::format_number (10 significant digits): the files depend only on the
// inputs and the seed, never on the thread count or the run time.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/io/atomic_file.hpp"
#include "irme/reliability/statistics.hpp"
#include "irme/reliability/variability.hpp"

namespace irme::reliability {

struct ReliabilityReport {
  Variability variability;                 // realisations, seed, per-layer values
  std::uint64_t seed = 1;                  // the seed used (the CLI may override the block's)
  std::vector<std::string> layer_labels;   // column labels of the layers
  std::vector<std::string> dates;          // per increment (YYYY-MM-DD, end of the increment)
  std::vector<double> age_years;           // per increment
  double pwc_limit_percent = 10.0;
  double rut_limit_m = 0.0125;
  double design_life_years = 20.0;
  std::vector<Sample> samples;             // per realisation
  std::vector<RealisationOutcome> outcomes;  // per realisation
  ReliabilityStatistics statistics;
};

nlohmann::json reliability_json(const ReliabilityReport& r);
std::vector<io::OutputFile> reliability_outputs(const ReliabilityReport& r);
// The names of reliability_outputs()' files, in order: what a Monte Carlo design writes besides
// the design's own files (design::kDesignOutputFiles).
inline const std::vector<std::string> kReliabilityOutputFiles = {"reliability.csv", "realisations.csv", "reliability.svg",
                                                                 "bands.svg"};

}  // namespace irme::reliability
