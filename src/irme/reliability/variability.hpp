// irme/reliability/variability.hpp — the "variability" block of a design project and the
// sampling of one Monte Carlo realisation (docs/reliability.md §1–2).
//
// Block (top level of the design project, strict; docs/reliability.md):
//   "variability": {
//     "realisations": 60,            // N >= 0 (0 = deterministic); default 60
//     "seed": 1,                     // unsigned 64-bit integer; default 1
//     "layers": {                    // by layer name; layers not listed do not vary
//       "AC":       {"thickness_cov": 0.08, "modulus_sdf": 1.3},
//       "subgrade": {"modulus_sdf": 1.5}       // the half-space has no thickness
//     },
//     "shift_factor_sdf": 1.2        // between-project variability of φ; default 1 (none)
//   }
// Sampling, independent between layers and parameters:
//   * thickness: normal with mean h and sd CoV·h, truncated to a layer's range 1 mm .. 100 m
//     (core/ranges.hpp; redrawn while outside);
//   * modulus: a factor 10^(log10(Sdf)·z), z ~ N(0, 1): lognormal with median 1 (the project's
//     value is the median), log10 sd = log10 Sdf; for asphalt it multiplies the master-curve
//     modulus (intact and damaged), for unbound layers E0;
//   * φ: the same lognormal factor with shift_factor_sdf.
// Parameter k of realisation i uses its own stream stream_for(seed, i, k) (random.hpp): layer j's
// thickness k = 2j, its modulus k = 2j + 1, φ k = kShiftFactorParameter.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace irme::reliability {

inline constexpr int kDefaultRealisations = 60;
inline constexpr int kMaxRealisations = 10000000;
// Upper bounds of the block's spreads: a thickness CoV above 100 % is no longer a normal spread
// about the thickness, and an Sdf of 10 is already an order of magnitude per standard deviation
// (realistic values: CoV 0.03-0.3, Sdf 1.1-2).
inline constexpr double kMaxThicknessCov = 1.0;
inline constexpr double kMaxSdf = 10.0;
inline constexpr std::uint64_t kShiftFactorParameter = 1000000;

struct LayerVariability {
  double thickness_cov = 0.0;  // >= 0 (coefficient of variation of the thickness)
  double modulus_sdf = 1.0;    // >= 1 (standard deviation factor; 1 = no variation)
};

struct Variability {
  int realisations = kDefaultRealisations;
  std::uint64_t seed = 1;
  std::vector<LayerVariability> layers;  // one per project layer, in order
  double shift_factor_sdf = 1.0;         // >= 1
};

// Reads the block at `pointer` ("/variability"). `layer_names` are the project's layers (the
// last is the half-space: a thickness_cov for it is an error). Throws InputError naming the
// pointer and the value: unknown key or layer name, CoV outside [0, 1], Sdf outside [1, 10], N
// outside 0 .. 10^7 or not a whole number, a seed that is not an unsigned 64-bit whole number.
Variability read_variability(const nlohmann::json& block, const std::string& pointer,
                             const std::vector<std::string>& layer_names);

// The block's rules for its realisations and seed, also for the same values given elsewhere
// (`irme design --realisations N --seed S`, a batch manifest's realisations column): one rule.
//   realisations: a whole number 0 .. kMaxRealisations (1e3 and 5.0 are whole numbers);
//   seed: a whole number 0 .. 2^64 - 1 (-1, 1e23 and 18446744073709551616 are refused, not wrapped).
// InputError(where, "... got <value>"). The *_from_text forms read command-line text as JSON (a
// number), anything else as a string that is then refused.
int read_realisations(const nlohmann::json& value, const std::string& where);
std::uint64_t read_seed(const nlohmann::json& value, const std::string& where);
int realisations_from_text(std::string_view text, const std::string& where);
std::uint64_t seed_from_text(std::string_view text, const std::string& where);

// One realisation's sampled values.
struct Sample {
  std::vector<double> thickness_m;     // per layer (the half-space's is its mean, +inf)
  std::vector<double> modulus_factor;  // per layer, multiplies the layer's modulus (median 1)
  double shift_factor_factor = 1.0;    // multiplies φ
};

// Realisation `index` of a run seeded `seed`; `mean_thickness_m` per layer.
Sample sample_realisation(const Variability& v, const std::vector<double>& mean_thickness_m, std::uint64_t seed,
                          std::uint64_t index);

}  // namespace irme::reliability
