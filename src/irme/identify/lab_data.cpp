#include "irme/identify/lab_data.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"

namespace irme::identify {
namespace {

// One accepted header for a quantity and how to convert its value to the canonical unit.
struct Variant {
  std::string header;
  std::function<double(double)> to_canonical;
};

struct ColumnReader {
  std::size_t index;
  std::string header;
  std::function<double(double)> to_canonical;
};

std::string join_headers(const std::vector<Variant>& variants) {
  std::string s;
  for (const auto& v : variants) s += (s.empty() ? "" : ", ") + v.header;
  return s;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& v : names) s += (s.empty() ? "" : ", ") + v;
  return s;
}

// The column of a quantity. Two variants of one quantity (temperature_C and temperature_F) are
// ambiguous: the first used to win silently, even when the two disagreed.
std::optional<ColumnReader> find_quantity(const io::CsvTable& t, const std::string& what,
                                          const std::vector<Variant>& variants) {
  std::optional<ColumnReader> found;
  for (const auto& v : variants) {
    if (auto c = t.find_column(v.header)) {
      if (found) {
        throw InputError(t.source, fmt::format("two {} columns, '{}' and '{}': keep only one of them", what,
                                               found->header, v.header));
      }
      found = ColumnReader{*c, v.header, v.to_canonical};
    }
  }
  return found;
}

ColumnReader require_quantity(const io::CsvTable& t, const std::string& what, const std::vector<Variant>& variants) {
  if (auto r = find_quantity(t, what, variants)) return *r;
  throw InputError(t.source, fmt::format("missing {} column: expected one of {}; columns are: {} "
                                         "(map another header with --column NAME=HEADER)",
                                         what, join_headers(variants), join(t.header)));
}

double identity(double x) { return x; }

std::vector<Variant> temperature_variants() {
  return {{"temperature_C", identity},
          {"temperature_F", [](double f) { return (f - 32.0) * 5.0 / 9.0; }},
          {"temperature_K", [](double k) { return k - 273.15; }}};
}
std::vector<Variant> frequency_variants() {
  return {{"frequency_Hz", identity},
          {"angular_frequency_rad_s", [](double w) { return w / (2.0 * std::numbers::pi); }}};
}
// Moduli in MPa from Pa, kPa, MPa, GPa, psi, ksi.
std::vector<Variant> modulus_variants(const std::string& stem) {
  constexpr double psi_MPa = 6.894757293168361e-3;
  return {{stem + "_MPa", identity},
          {stem + "_Pa", [](double x) { return x * 1e-6; }},
          {stem + "_kPa", [](double x) { return x * 1e-3; }},
          {stem + "_GPa", [](double x) { return x * 1e3; }},
          {stem + "_psi", [=](double x) { return x * psi_MPa; }},
          {stem + "_ksi", [=](double x) { return x * 1e3 * psi_MPa; }}};
}
std::vector<Variant> strain_variants() { return {{"strain_microstrain", identity}}; }
std::vector<Variant> cycles_variants() { return {{"cycles", identity}}; }

enum class Sign { any, positive };

// The range of a quantity in its canonical unit (°C, Hz, microstrain, cycles, MPa), checked where
// the cell is read: "1e306" in a modulus_GPa column overflowed to inf MPa and failed in the fit,
// with a message that named no cell.
struct Range {
  double min, max;
  const char* text;
};
constexpr Range kTemperature{-100.0, 300.0, "between -100 and 300 °C"};
constexpr Range kFrequency{1e-6, 1e6, "between 1e-6 and 1e6 Hz"};
constexpr Range kModulus{1e-12, 1e7, "between 1e-12 and 1e7 MPa"};
constexpr Range kStrain{kStrainRange_microstrain.min, kStrainRange_microstrain.max, "between 0.001 and 1e6 microstrain"};
constexpr Range kCycles{1e-3, 1e15, "between 0.001 and 1e15 cycles"};

double read_value(const io::CsvTable& t, std::size_t row, const ColumnReader& c, Sign sign, const Range& range) {
  const double raw = t.number(row, c.index);
  if (sign == Sign::positive && !(raw > 0.0)) {
    throw InputError(t.where(row), fmt::format("column '{}': must be positive, got {}", c.header, t.cell(row, c.index)));
  }
  const double v = c.to_canonical(raw);
  if (&range == &kTemperature && v <= -273.15) {
    throw InputError(t.where(row), fmt::format("column '{}': temperature below absolute zero: {}", c.header,
                                               t.cell(row, c.index)));
  }
  if (!(v >= range.min && v <= range.max)) {
    throw InputError(t.where(row), fmt::format("column '{}': {} is out of range (must be {} once converted)", c.header,
                                               t.cell(row, c.index), range.text));
  }
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void prepare_table(io::CsvTable& table, const LabCsvOptions& options) {
  // A mapping to a name no lab file reads is a typo (it used to fail later as a missing column).
  std::vector<std::string> names = {"specimen"};
  for (const auto& list : {temperature_variants(), frequency_variants(), modulus_variants("modulus"),
                           modulus_variants("stiffness"), strain_variants(), cycles_variants()})
    for (const auto& v : list) names.push_back(v.header);
  for (const auto& [canonical, header] : options.columns)
    if (std::find(names.begin(), names.end(), canonical) == names.end())
      throw InputError("--column", fmt::format("no lab column is called '{}' (mapped from '{}'); the names are: {}", canonical,
                                               header, join(names)));
  if (!options.columns.empty()) io::rename_columns(table, options.columns);
  for (const auto& [column, value] : options.where) io::select_rows(table, column, value);
  if (table.rows.empty()) throw InputError(table.source, "no data rows");
}

FrequencySweep frequency_sweep_from_table(const io::CsvTable& t) {
  const auto temperature = require_quantity(t, "temperature", temperature_variants());
  const auto frequency = require_quantity(t, "frequency", frequency_variants());
  const auto modulus = require_quantity(t, "modulus", modulus_variants("modulus"));
  const auto specimen = t.find_column("specimen");
  if (t.rows.empty()) throw InputError(t.source, "no data rows");
  FrequencySweep s;
  s.source = t.source;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    s.temperature_C.push_back(read_value(t, r, temperature, Sign::any, kTemperature));
    s.frequency_Hz.push_back(read_value(t, r, frequency, Sign::positive, kFrequency));
    s.modulus_MPa.push_back(read_value(t, r, modulus, Sign::positive, kModulus));
    if (s.temperature_C.back() <= -273.15) {
      throw InputError(t.where(r), fmt::format("column '{}': temperature below absolute zero: {}", temperature.header,
                                               t.cell(r, temperature.index)));
    }
    s.specimen.push_back(specimen ? t.cell(r, *specimen) : std::string());
    s.location.push_back(t.where(r));
  }
  return s;
}

FrequencySweep read_frequency_sweep(const std::filesystem::path& path, const LabCsvOptions& options) {
  auto table = io::read_csv(path);
  prepare_table(table, options);
  return frequency_sweep_from_table(table);
}

FatigueData fatigue_data_from_table(const io::CsvTable& t) {
  const auto temperature = require_quantity(t, "temperature", temperature_variants());
  const auto frequency = require_quantity(t, "frequency", frequency_variants());
  const auto strain = require_quantity(t, "strain", strain_variants());
  const auto cycles = require_quantity(t, "cycles", cycles_variants());
  const auto stiffness = require_quantity(t, "stiffness", modulus_variants("stiffness"));
  const auto specimen = t.find_column("specimen");
  if (t.rows.empty()) throw InputError(t.source, "no data rows");

  struct Group {
    std::string name;
    std::vector<std::size_t> rows;
    std::vector<double> T, f, e, n, s;
  };
  std::vector<Group> groups;
  std::map<std::string, std::size_t> index;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double T = read_value(t, r, temperature, Sign::any, kTemperature);
    const double f = read_value(t, r, frequency, Sign::positive, kFrequency);
    const double e = read_value(t, r, strain, Sign::positive, kStrain);
    const double n = read_value(t, r, cycles, Sign::positive, kCycles);
    const double s = read_value(t, r, stiffness, Sign::positive, kModulus);
    std::string key = specimen ? t.cell(r, *specimen) : fmt::format("T{:g}C_f{:g}Hz_{:g}ue", T, f, e);
    if (key.empty()) throw InputError(t.where(r), "column 'specimen': empty specimen name");
    auto [it, inserted] = index.emplace(key, groups.size());
    if (inserted) groups.push_back({key, {}, {}, {}, {}, {}, {}});
    Group& g = groups[it->second];
    g.rows.push_back(r);
    g.T.push_back(T);
    g.f.push_back(f);
    g.e.push_back(e);
    g.n.push_back(n);
    g.s.push_back(s);
  }

  FatigueData data;
  data.source = t.source;
  for (auto& g : groups) {
    FatigueBeam b;
    b.specimen = g.name;
    b.location = t.where(g.rows.front());
    b.temperature_C = median(g.T);
    b.frequency_Hz = median(g.f);
    b.strain_microstrain = median(g.e);
    for (std::size_t k = 0; k < g.rows.size(); ++k) {
      const std::string where = t.where(g.rows[k]);
      if (std::abs(g.T[k] - b.temperature_C) > 1.0) {
        throw InputError(where, fmt::format("specimen '{}': temperature {} °C differs by more than 1 °C from the "
                                            "beam's median {} °C (one specimen per beam?)",
                                            g.name, g.T[k], b.temperature_C));
      }
      if (std::abs(g.f[k] / b.frequency_Hz - 1.0) > 0.01) {
        throw InputError(where, fmt::format("specimen '{}': frequency {} Hz differs by more than 1 % from the "
                                            "beam's median {} Hz (one specimen per beam?)",
                                            g.name, g.f[k], b.frequency_Hz));
      }
      if (std::abs(g.e[k] / b.strain_microstrain - 1.0) > 0.25) {
        throw InputError(where, fmt::format("specimen '{}': strain {} microstrain differs by more than 25 % from the "
                                            "beam's median {} (constant-strain tests; one specimen per beam?)",
                                            g.name, g.e[k], b.strain_microstrain));
      }
    }
    std::vector<std::size_t> order(g.rows.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return g.n[a] < g.n[c]; });
    for (std::size_t k : order) {
      b.cycles.push_back(g.n[k]);
      b.stiffness_MPa.push_back(g.s[k]);
    }
    data.beams.push_back(std::move(b));
  }
  return data;
}

FatigueData read_fatigue_data(const std::filesystem::path& path, const LabCsvOptions& options) {
  auto table = io::read_csv(path);
  prepare_table(table, options);
  return fatigue_data_from_table(table);
}

}  // namespace irme::identify
