// irme/report/html_report.hpp — one self-contained HTML page from an output folder of
// `irme simulate`, `irme calibrate` or `irme design` (docs/report.md).
//
// Reads, generically: provenance.json (irme version, command line, date, input files with their
// SHA-256, and "inputs": the structure table, traffic and climate), every other *.json (results:
// summary.json first, e.g. calibration.json), every *.svg (inlined, ids made unique per plot), and
// the CSV files it knows (history.csv: first and last row of each column; deflections.csv: the
// rows at the last record; other CSVs are listed). Every file of the folder is listed with its
// size. The page has no script, no external resource (fonts, styles, images) and no network
// access; it reflows for phone widths and has print rules for A4.
//
// Example:
//   irme::report::write_html_report("out/hvs", "out/hvs/report.html");
#pragma once

#include <filesystem>
#include <string>

namespace irme::report {

// The HTML text. Throws InputError(outdir, ...) if the folder does not exist or holds no result
// (no *.json and no *.svg), and InputError(file, ...) for a malformed JSON file.
std::string html_report(const std::filesystem::path& outdir);

// Writes html_report(outdir) to `html_path` atomically; refuses to overwrite a file of the folder
// that the report reads.
void write_html_report(const std::filesystem::path& outdir, const std::filesystem::path& html_path);

// Whether the report reads a file of this name when it lies in the folder (*.json, *.svg,
// *.csv): a report path naming such a file there is refused (by write_html_report, and up front
// by the commands' --report check).
bool report_reads(const std::filesystem::path& file);

}  // namespace irme::report
