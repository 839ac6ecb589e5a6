// The "variability" block and the sampling of realisations; see irme/reliability/variability.hpp.
#include "irme/reliability/variability.hpp"

#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/json_input.hpp"
#include "irme/reliability/random.hpp"

namespace irme::reliability {

using io::child_pointer;

namespace {

double cov_value(const nlohmann::json& obj, const char* key, const std::string& where) {
  const double v = io::number(obj, key, where);
  if (!(v >= 0.0 && v <= kMaxThicknessCov))
    throw InputError(child_pointer(where, key),
                     fmt::format("must be between 0 and {} (a coefficient of variation, 0.08 = 8 %), got {}", kMaxThicknessCov, v));
  return v;
}

double sdf_value(const nlohmann::json& obj, const char* key, const std::string& where) {
  const double v = io::number(obj, key, where);
  if (!(v >= 1.0 && v <= kMaxSdf)) {
    throw InputError(child_pointer(where, key),
                     fmt::format("must be between 1 and {} (a standard deviation factor: log10 sd = log10 Sdf; 1 = no "
                                 "variation), got {}",
                                 kMaxSdf, v));
  }
  return v;
}

}  // namespace

namespace {

// The rules, with `shown` the value as the user wrote it (for messages).
int realisations_rule(const nlohmann::json& value, const std::string& where, const std::string& shown) {
  if (!value.is_number() || !(value.is_number_integer() || value.is_number_unsigned() ||
                              std::floor(value.get<double>()) == value.get<double>())) {
    throw InputError(where, "expected a whole number of realisations (>= 0), got " + shown);
  }
  const double n = value.get<double>();
  if (n < 0 || n > kMaxRealisations)
    throw InputError(where, fmt::format("must be 0 (deterministic) or a positive number up to {}, got {}", kMaxRealisations, shown));
  return static_cast<int>(n);
}

std::uint64_t seed_rule(const nlohmann::json& value, const std::string& where, const std::string& shown) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(value.get<std::int64_t>());
  throw InputError(where, "expected a whole number 0 .. 18446744073709551615, got " + shown);
}

// Command-line text as the JSON value it spells (a number), or else as a string (refused by the
// rules); `shown` is the text itself, quoted unless it is JSON.
nlohmann::json option_value(std::string_view text, const std::string& where, std::string& shown) {
  auto v = io::parse_json_value(text, where);
  shown = v ? std::string(text) : nlohmann::json(std::string(text)).dump();
  return v ? *v : nlohmann::json(std::string(text));
}

}  // namespace

int read_realisations(const nlohmann::json& value, const std::string& where) {
  return realisations_rule(value, where, value.dump());
}

std::uint64_t read_seed(const nlohmann::json& value, const std::string& where) { return seed_rule(value, where, value.dump()); }

int realisations_from_text(std::string_view text, const std::string& where) {
  std::string shown;
  const auto v = option_value(text, where, shown);
  return realisations_rule(v, where, shown);
}

std::uint64_t seed_from_text(std::string_view text, const std::string& where) {
  std::string shown;
  const auto v = option_value(text, where, shown);
  return seed_rule(v, where, shown);
}

Variability read_variability(const nlohmann::json& block, const std::string& pointer,
                             const std::vector<std::string>& layer_names) {
  io::require_object(block, pointer);
  io::check_keys(block, {"realisations", "seed", "layers", "shift_factor_sdf"}, pointer);
  Variability v;
  v.layers.assign(layer_names.size(), LayerVariability{});
  if (auto it = block.find("realisations"); it != block.end())
    v.realisations = read_realisations(*it, child_pointer(pointer, "realisations"));
  if (auto it = block.find("seed"); it != block.end()) v.seed = read_seed(*it, child_pointer(pointer, "seed"));
  if (block.contains("shift_factor_sdf")) v.shift_factor_sdf = sdf_value(block, "shift_factor_sdf", pointer);
  if (auto it = block.find("layers"); it != block.end()) {
    const std::string w = child_pointer(pointer, "layers");
    io::require_object(*it, w);
    for (const auto& [name, spec] : it->items()) {
      std::size_t i = 0;
      while (i < layer_names.size() && layer_names[i] != name) ++i;
      const std::string lw = child_pointer(w, name);
      if (i == layer_names.size()) {
        std::string names;
        for (const auto& n : layer_names) names += (names.empty() ? "\"" : ", \"") + n + "\"";
        throw InputError(lw, fmt::format("no layer named \"{}\"; the layers are {}", name, names));
      }
      io::require_object(spec, lw);
      io::check_keys(spec, {"thickness_cov", "modulus_sdf"}, lw);
      if (spec.contains("thickness_cov")) {
        if (i + 1 == layer_names.size()) {
          throw InputError(child_pointer(lw, "thickness_cov"), "the last layer is the half-space: it has no thickness to vary");
        }
        v.layers[i].thickness_cov = cov_value(spec, "thickness_cov", lw);
      }
      if (spec.contains("modulus_sdf")) v.layers[i].modulus_sdf = sdf_value(spec, "modulus_sdf", lw);
    }
  }
  return v;
}

Sample sample_realisation(const Variability& v, const std::vector<double>& mean_thickness_m, std::uint64_t seed,
                          std::uint64_t index) {
  Sample s;
  const std::size_t n = mean_thickness_m.size();
  s.thickness_m = mean_thickness_m;
  s.modulus_factor.assign(n, 1.0);
  for (std::size_t j = 0; j < n && j < v.layers.size(); ++j) {
    const LayerVariability& L = v.layers[j];
    if (L.thickness_cov > 0.0 && std::isfinite(mean_thickness_m[j])) {
      Xoshiro256 g = stream_for(seed, index, 2 * j);
      const double mu = mean_thickness_m[j], sd = L.thickness_cov * mu;
      double h = 0.0;
      // Truncated to the range of a layer's thickness (1 mm .. 100 m, core/ranges.hpp) by
      // redrawing: P(accept) >= 0.34 for a mean in that range and CoV <= 1.
      for (int tries = 0; tries < 10000 && !kLayerThicknessRange_m.contains(h); ++tries) h = mu + sd * g.standard_normal();
      if (!kLayerThicknessRange_m.contains(h)) h = mu;  // unreachable in practice (probability < 0.66^10000)
      s.thickness_m[j] = h;
    }
    if (L.modulus_sdf > 1.0) {
      Xoshiro256 g = stream_for(seed, index, 2 * j + 1);
      s.modulus_factor[j] = std::pow(10.0, std::log10(L.modulus_sdf) * g.standard_normal());
    }
  }
  if (v.shift_factor_sdf > 1.0) {
    Xoshiro256 g = stream_for(seed, index, kShiftFactorParameter);
    s.shift_factor_factor = std::pow(10.0, std::log10(v.shift_factor_sdf) * g.standard_normal());
  }
  return s;
}

}  // namespace irme::reliability
