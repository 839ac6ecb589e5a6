// irme/io/csv.hpp — RFC-4180 CSV tables for lab data, climate files and results.
//
// Reading keeps each row's line number so that every error names "file:line". Columns are
// found by header name; column_map renames headers (the CLI's --column NAME=HEADER) and
// select_rows keeps the rows whose column equals a value (the CLI's --where HEADER=VALUE).
//
// Example:
//   auto t = irme::io::read_csv("fatigue.csv");
//   int c = t.require_column("cycles");
//   double n = t.number(0, c);            // throws "fatigue.csv:2: column 'cycles': ..." if bad
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace irme::io {

struct CsvTable {
  std::string source;                           // file name used in messages
  std::vector<std::string> header;              // column names, trimmed
  std::vector<std::vector<std::string>> rows;   // each row has header.size() cells
  std::vector<std::size_t> line_numbers;        // 1-based line of each row in the source

  // Index of a column by exact header name, or nullopt.
  std::optional<std::size_t> find_column(std::string_view name) const;
  // Index of a column; throws InputError(source, "missing column 'name'; columns are: ...").
  std::size_t require_column(std::string_view name) const;
  // Cell as a finite double; throws InputError("<source>:<line>", "column 'x': ... \"cell\"").
  double number(std::size_t row, std::size_t column) const;
  const std::string& cell(std::size_t row, std::size_t column) const { return rows[row][column]; }
  // "<source>:<line>" of a row, for messages.
  std::string where(std::size_t row) const;
};

// Parses CSV text: comma separated, quoted fields with "" escapes; lines end with "\r\n", "\n" or
// a lone "\r" (old Mac OS), read identically. Skipped: blank lines, whitespace-only lines, rows
// whose cells are all empty (Excel's trailing ",,,") and lines starting with '#'. The text must
// be UTF-8 (a leading byte order mark is skipped). Throws InputError("<source>:<line>", ...) for
// a row with the wrong number of cells or an unterminated quote, "<source>:<line>:<column>" for
// a byte that is not UTF-8, and InputError(source, ...) for an empty file or duplicate header.
CsvTable parse_csv(std::string_view text, std::string source);
CsvTable read_csv(const std::filesystem::path& path);

// Renames header cells: mapping from the canonical name irme expects to the header in the file
// ({"modulus_MPa": "Stiffness (MPa)"}). Throws if a mapped header is absent.
void rename_columns(CsvTable& table, const std::map<std::string, std::string>& canonical_to_header);

// Keeps only rows whose `column` cell equals `value` (exact, after trimming). Throws if the
// column is absent or no row remains.
void select_rows(CsvTable& table, const std::string& column, const std::string& value);

// Parses "NAME=VALUE" (for --column and --where); throws InputError(option, ...) otherwise.
std::pair<std::string, std::string> parse_assignment(const std::string& text, const std::string& option);

// Writing: quotes a cell when needed (and replaces bytes that are not UTF-8 by U+FFFD);
// format_number prints a double with 10 significant digits (round-trippable enough for results,
// stable across runs) and throws irme::NumericalError for a non-finite value, so that no result
// file holds nan or inf. describe_number is the same for messages, where "nan" / "inf" is allowed.
std::string csv_escape(std::string_view cell);
std::string format_number(double value);
std::string describe_number(double value);
std::string csv_line(const std::vector<std::string>& cells);  // joined, with '\n'

// The part of a header a name gives (a layer's in "E_<label>_MPa", a group's in periods.csv):
// spaces, tabs, commas and double quotes become '_'. Two names with the same label would give
// two columns of one name, which the readers refuse.
std::string column_label(std::string_view name);

}  // namespace irme::io
