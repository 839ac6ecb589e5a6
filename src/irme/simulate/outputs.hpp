// irme/simulate/outputs.hpp — the files `irme simulate` and `irme calibrate` write.
//
// history.csv (one row per hour, columns in docs/simulation.md), deflections.csv in the measured
// format `repetitions,load_kN,station,depth_m,deflection_m`, summary.json, and SVG plots like the
// seed paper's Figs 6–11. All functions return file contents; the CLI writes them atomically.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "irme/io/csv.hpp"

#include <nlohmann/json.hpp>

#include "irme/io/atomic_file.hpp"
#include "irme/simulate/hvs_simulation.hpp"

namespace irme::simulate {

// Column-safe label: spaces and commas become '_' (io::column_label, which the readers' checks
// of colliding names use too).
std::string column_label(const std::string& name);

std::string history_csv(const Project& p, const std::vector<HourRecord>& hours);
std::string deflections_csv(const std::vector<DeflectionRow>& rows);

// The plausible magnitude of a measured (positive) deflection, m: 1 nm … 1 m. Beyond, a value is a
// typo, not an MDD reading (HVS deflections are about 10 µm … 5 mm).
inline constexpr double kMinMeasuredDeflection_m = 1e-9;
inline constexpr double kMaxMeasuredDeflection_m = 1.0;

// Reads a deflections.csv / measured file (columns repetitions, load_kN, station, depth_m,
// deflection_m; other columns are ignored). Errors name "file:line", the column and the value:
// repetitions < 0, load ≤ 0, depth < 0, a positive deflection outside kMin/kMaxMeasuredDeflection_m
// (a deflection ≤ 0 is kept: calibration skips it).
// `locations`, if given, receives "file:line" of each row, for error messages.
std::vector<DeflectionRow> read_deflections_csv(const std::filesystem::path& path,
                                                std::vector<std::string>* locations = nullptr);
// The same rules on a table already read (io::parse_csv of text from elsewhere, e.g. Python's).
std::vector<DeflectionRow> read_deflections(const io::CsvTable& table, std::vector<std::string>* locations = nullptr);

// When each interface first has k below the "slipped" threshold: (hour, repetitions, ESAL), or
// nothing if it never does.
struct SlipEvent {
  std::size_t interface = 0;
  std::int64_t hour = 0;
  double repetitions = 0.0;
  double esal = 0.0;
};
std::vector<SlipEvent> slip_events(const Project& p, const std::vector<HourRecord>& hours);

nlohmann::json summary_json(const HvsSimulation& sim, const SimulationSummary& s, const std::vector<HourRecord>& hours,
                            const std::vector<DeflectionRow>& rows, double seconds);

// Plots. `measured` (may be empty) adds markers per depth to the deflection panels.
std::string deflection_plot(const Project& p, const std::vector<DeflectionRow>& calculated,
                            const std::vector<DeflectionRow>& measured = {});
// Layer moduli against repetitions, at the first measurement load and speed (like Fig 10).
std::string moduli_plot(const Project& p, const std::vector<DeflectionRecord>& records);
// Asphalt damage and interface bond degree against repetitions (like Fig 11).
std::string damage_plot(const Project& p, const std::vector<HourRecord>& hours);

// Everything `irme simulate` writes: history.csv, deflections.csv, summary.json and the plots.
std::vector<io::OutputFile> simulation_outputs(const HvsSimulation& sim, const SimulationSummary& s,
                                               const MemoryRecorder& rec, double seconds);

}  // namespace irme::simulate
