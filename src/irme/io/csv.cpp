#include "irme/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "irme/core/error.hpp"
#include "irme/core/utf8.hpp"
#include "irme/io/text_file.hpp"

namespace irme::io {
namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return std::string(s);
}

std::string location(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line);
}

}  // namespace

std::optional<std::size_t> CsvTable::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t CsvTable::require_column(std::string_view name) const {
  if (auto c = find_column(name)) return *c;
  std::string list;
  for (const auto& h : header) list += (list.empty() ? "" : ", ") + h;
  throw InputError(source, "missing column '" + std::string(name) + "'; columns are: " + list);
}

std::string CsvTable::where(std::size_t row) const { return location(source, line_numbers[row]); }

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& s = rows[row][column];
  // from_chars takes no leading '+', which spreadsheets write for positive exponents and values.
  const char* first = s.data() + (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+' ? 1 : 0);
  double value = 0.0;
  auto [p, ec] = std::from_chars(first, s.data() + s.size(), value);
  if (!s.empty() && ec == std::errc::result_out_of_range && p == s.data() + s.size()) {
    throw InputError(where(row), "column '" + header[column] + "': number out of the range of a double, got \"" + s + "\"");
  }
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(value)) {
    throw InputError(where(row), "column '" + header[column] + "': expected a number, got \"" + s + "\"");
  }
  return value;
}

CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable table;
  table.source = std::move(source);
  require_utf8_text(text, table.source);
  std::size_t line = 1;
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // UTF-8 byte order mark
  const std::size_t n = text.size();
  // A line ends at "\r\n", "\n" or a lone "\r" (old Mac OS); all three count as one line.
  const auto at_line_end = [&](std::size_t k) { return text[k] == '\n' || text[k] == '\r'; };
  const auto skip_line_end = [&](std::size_t& k) {
    if (text[k] == '\r' && k + 1 < n && text[k + 1] == '\n') ++k;
    ++k;
    ++line;
  };
  while (i < n) {
    const std::size_t record_line = line;
    // Skip comment lines (a '#' in the first column).
    if (text[i] == '#') {
      while (i < n && !at_line_end(i)) ++i;
      if (i < n) skip_line_end(i);
      continue;
    }
    std::vector<std::string> cells;
    cells.reserve(table.header.size());
    std::string cell;
    bool quoted_cell = false;
    bool any_quoted = false;
    bool end_of_record = false;
    while (!end_of_record) {
      // Fast path: an unquoted cell without a quote up to its end is taken whole.
      if (!quoted_cell && cell.empty() && i < n && text[i] != '"') {
        std::size_t k = text.find_first_of(",\r\n\"", i);
        if (k == std::string_view::npos) k = n;
        if (k == n || text[k] != '"') {
          cell.assign(text.data() + i, k - i);
          i = k;
        }
      }
      if (i >= n) {
        end_of_record = true;
      } else if (text[i] == '"' && trim(cell).empty() && !quoted_cell) {
        quoted_cell = any_quoted = true;
        cell.clear();
        ++i;
        while (true) {
          if (i >= n) throw InputError(location(table.source, record_line), "unterminated quoted field");
          if (text[i] == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              cell += '"';
              i += 2;
            } else {
              ++i;
              break;
            }
          } else {
            if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= n || text[i + 1] != '\n'))) ++line;
            cell += text[i++];
          }
        }
      } else if (text[i] == ',') {
        cells.push_back(quoted_cell ? cell : trim(cell));
        cell.clear();
        quoted_cell = false;
        ++i;
      } else if (at_line_end(i)) {
        skip_line_end(i);
        end_of_record = true;
      } else {
        if (quoted_cell) {
          throw InputError(location(table.source, record_line), "text after a closing quote");
        }
        cell += text[i++];
      }
    }
    cells.push_back(quoted_cell ? cell : trim(cell));
    // Blank lines, whitespace-only lines and rows of empty cells (Excel's trailing ",,,") are
    // skipped; a row with a quoted empty cell ("") is data.
    bool blank = !any_quoted;
    for (const auto& c : cells) blank = blank && c.empty();
    if (blank) continue;
    if (table.header.empty()) {
      table.header = std::move(cells);
      for (std::size_t a = 0; a < table.header.size(); ++a) {
        if (table.header[a].empty()) {
          throw InputError(location(table.source, record_line), "empty column name in header (column " + std::to_string(a + 1) + ")");
        }
        for (std::size_t b = 0; b < a; ++b) {
          if (table.header[a] == table.header[b]) {
            throw InputError(location(table.source, record_line), "duplicate column '" + table.header[a] + "' in header");
          }
        }
      }
    } else {
      if (cells.size() != table.header.size()) {
        throw InputError(location(table.source, record_line),
                         "expected " + std::to_string(table.header.size()) + " cells, found " +
                             std::to_string(cells.size()));
      }
      table.rows.push_back(std::move(cells));
      table.line_numbers.push_back(record_line);
    }
  }
  if (table.header.empty()) throw InputError(table.source, "empty CSV file (no header)");
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) { return parse_csv(read_text_file(path), path.string()); }

void rename_columns(CsvTable& table, const std::map<std::string, std::string>& canonical_to_header) {
  for (const auto& [canonical, header] : canonical_to_header) {
    auto c = table.find_column(header);
    if (!c) {
      table.require_column(header);  // throws with the list of columns
    }
    if (auto existing = table.find_column(canonical); existing && *existing != *c) {
      table.header[*existing] += " (unmapped)";
    }
    table.header[*c] = canonical;
  }
}

void select_rows(CsvTable& table, const std::string& column, const std::string& value) {
  const std::size_t c = table.require_column(column);
  CsvTable kept;
  kept.source = table.source;
  kept.header = table.header;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r][c] == value) {
      kept.rows.push_back(table.rows[r]);
      kept.line_numbers.push_back(table.line_numbers[r]);
    }
  }
  if (kept.rows.empty()) {
    throw InputError(table.source, "no row has " + column + " = \"" + value + "\"");
  }
  table = std::move(kept);
}

std::pair<std::string, std::string> parse_assignment(const std::string& text, const std::string& option) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(option, "expected NAME=VALUE, got \"" + text + "\"");
  }
  return {trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
}

std::string csv_escape(std::string_view raw) {
  const std::string valid = is_valid_utf8(raw) ? std::string() : to_valid_utf8(raw);
  const std::string_view cell = valid.empty() ? raw : std::string_view(valid);
  if (cell.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(cell);
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string describe_number(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  return format_number(value);
}

std::string format_number(double value) {
  if (!std::isfinite(value)) {
    throw NumericalError("a non-finite result (" + std::string(std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf")) +
                         ") was about to be written; nothing written");
  }
  // std::to_chars with a precision formats as printf's "%.10g" in the C locale, much faster.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 10);
  return std::string(buf, r.ptr);
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_escape(cells[i]);
  }
  out += '\n';
  return out;
}

std::string column_label(std::string_view name) {
  std::string s(name);
  for (char& c : s)
    if (c == ' ' || c == ',' || c == '"' || c == '\t') c = '_';
  return s;
}

}  // namespace irme::io
