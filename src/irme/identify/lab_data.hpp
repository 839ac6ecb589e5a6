// irme/identify/lab_data.hpp — 4PB (and DSR) laboratory data read from CSV for identification.
//
// Two kinds of file, one row per measurement (docs/lab-csv.md):
//   frequency sweep: temperature, frequency, modulus             (optional specimen)
//   beam fatigue:    temperature, frequency, strain, cycles, stiffness   (optional specimen)
// Canonical headers carry their unit: temperature_C, frequency_Hz, modulus_MPa,
// strain_microstrain, cycles, stiffness_MPa. Also accepted and converted on reading:
// temperature_F, temperature_K; angular_frequency_rad_s (f = ω/2π); moduli and stiffnesses in
// _Pa, _kPa, _MPa, _GPa, _psi, _ksi. Other headers are mapped with LabCsvOptions::columns (the
// CLI's --column NAME=HEADER) and rows are selected with LabCsvOptions::where (--where
// HEADER=VALUE, repeatable: a lab export often holds several mixes, lanes or conditions).
//
// The structs hold the values in the units named by their members (°C, Hz, MPa, microstrain),
// the units the material models are written in. Every value is checked on reading: a malformed
// cell or a non-positive frequency, modulus, strain or cycle count throws
// InputError("<file>:<line>", ...) naming the column and the value.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "irme/io/csv.hpp"

namespace irme::identify {

struct LabCsvOptions {
  // Canonical name (or a unit variant such as modulus_Pa) -> header in the file.
  std::map<std::string, std::string> columns;
  // Rows kept: every (header, value) pair must match (exact text after trimming).
  std::vector<std::pair<std::string, std::string>> where;
};

struct FrequencySweep {
  std::string source;                   // file name, for messages
  std::vector<std::string> specimen;    // empty strings if the file has no specimen column
  std::vector<double> temperature_C;
  std::vector<double> frequency_Hz;
  std::vector<double> modulus_MPa;
  std::vector<std::string> location;    // "<file>:<line>" of each point
  std::size_t size() const { return modulus_MPa.size(); }
};

struct FatigueBeam {
  std::string specimen;
  double temperature_C = 0.0;       // median over the beam's rows
  double frequency_Hz = 0.0;        // median over the beam's rows
  double strain_microstrain = 0.0;  // median over the beam's rows (constant-strain test)
  std::vector<double> cycles;       // ascending
  std::vector<double> stiffness_MPa;
  std::string location;             // "<file>:<line>" of the beam's first row
};

struct FatigueData {
  std::string source;
  std::vector<FatigueBeam> beams;  // in order of first appearance
};

// Applies options.columns then options.where to a parsed table (throws for an absent header or
// a selection that keeps no row).
void prepare_table(io::CsvTable& table, const LabCsvOptions& options);

FrequencySweep frequency_sweep_from_table(const io::CsvTable& table);
FrequencySweep read_frequency_sweep(const std::filesystem::path& path, const LabCsvOptions& options = {});

// Beams are grouped by the `specimen` column; without it, by (temperature, frequency, strain).
// Within one specimen temperature may not vary by more than 1 °C, frequency by more than 1 %
// and strain by more than 25 % (otherwise the grouping is probably wrong: an error).
FatigueData fatigue_data_from_table(const io::CsvTable& table);
FatigueData read_fatigue_data(const std::filesystem::path& path, const LabCsvOptions& options = {});

}  // namespace irme::identify
