// irme/io/json_input.hpp — strict reading of JSON input files.
//
// Every irme input file is strict: unknown keys are errors, every error names the field as a
// JSON pointer ("/layers/2/poisson") and the offending value. Numbers may be given as JSON
// numbers (SI) or as strings with a unit ("63 mm"), see irme/core/units.hpp.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "irme/core/units.hpp"

namespace irme::io {

using json = nlohmann::json;

// Deepest nesting of arrays and objects any irme input may have (a project file needs 5); deeper
// text is refused before parsing (60 000 levels overflowed the stack in nlohmann's recursion).
inline constexpr std::size_t kMaxJsonDepth = 100;

// Reads and parses a JSON file; throws InputError("<path>", ...) if it cannot be read, or
// "<path>:<line>:<column>" if it is not UTF-8, is nested deeper than kMaxJsonDepth, is
// malformed (with the parser's message) or has a duplicate key.
json read_json_file(const std::filesystem::path& path);
// The same for text already in memory; `source` names it in messages.
json parse_json_text(std::string_view text, const std::string& source);

// One JSON value given on the command line (a --set value): nullopt if `text` is not JSON (the
// caller may take it as a string). Throws InputError(where, ...) for text that is not UTF-8, and
// InputError(where, "<what> is nested deeper than ..." / "<what> is out of the range of a
// double: <text>") for nesting deeper than kMaxJsonDepth or a number beyond the double range.
std::optional<json> parse_json_value(std::string_view text, const std::string& where,
                                     const std::string& what = "value");

// Depth of the deepest array/object nesting of JSON text (strings skipped); stops once `limit`
// is exceeded, storing that bracket's byte offset in *offset.
std::size_t json_nesting_depth(std::string_view text, std::size_t limit, std::size_t* offset);

// JSON pointer of a child: child_pointer("/layers/2", "poisson") == "/layers/2/poisson".
std::string child_pointer(const std::string& parent, std::string_view key);
std::string child_pointer(const std::string& parent, std::size_t index);

// Throws unless `value` is an object whose keys are all in `allowed` ("unknown key 'x'; expected
// one of: a, b"). `where` is the object's JSON pointer.
void require_object(const json& value, const std::string& where);
void check_keys(const json& object, std::initializer_list<std::string_view> allowed,
                const std::string& where);

// A quantity in SI: a JSON number, or a string with a unit of dimension `dim`.
// quantity() throws "<where>/<key>: missing required field" when the key is absent.
double quantity(const json& object, std::string_view key, const Dimension& dim,
                const std::string& where);
std::optional<double> optional_quantity(const json& object, std::string_view key,
                                        const Dimension& dim, const std::string& where);
// The same for one value already extracted (where = its own pointer).
double quantity_value(const json& value, const Dimension& dim, const std::string& where);

// A fraction: a JSON number, or a string that is a plain number or a percentage ("20 %").
double fraction_value(const json& value, const std::string& where);
// The same for an optional key of `object` (absent or null: nullopt).
std::optional<double> optional_fraction(const json& object, std::string_view key, const std::string& where);

// A plain number (no unit allowed); throws if missing or not a finite number.
double number(const json& object, std::string_view key, const std::string& where);
std::optional<double> optional_number(const json& object, std::string_view key,
                                      const std::string& where);
std::string string_field(const json& object, std::string_view key, const std::string& where);

// `value` itself if it is > 0 and finite; otherwise InputError(where, "must be > 0, got <value>")
// (10 significant digits): the check of a positive value in the project files and layers.
double positive(double value, const std::string& where);

// `value` itself if it is a finite layer's thickness (m): > 0 (positive()'s message), then within
// kLayerThicknessRange_m (core/ranges.hpp): InputError(where, "must be between 1 mm and 100 m (a
// pavement layer), got 1e+08 m"). The one thickness rule of every layer reader (respond, HVS and
// design layers through materials::read_layer_common, and the thermal view of `irme temperatures`).
double layer_thickness(double value, const std::string& where);

// A label that names output columns (a layer or axle-group name): `text` itself if it contains no
// control character (U+0000-U+001F, U+007F: a NUL or a newline would end up in a CSV header);
// otherwise InputError(where, "must not contain control characters (U+0000-U+001F, U+007F), got
// \"HMA \u0000 top\"") with the value escaped (escaped()). Emptiness is the caller's rule.
const std::string& check_label(const std::string& text, const std::string& where);

// `text` in double quotes with its control characters written as JSON escapes (\n, \t, \u0000,
// \u007F) and `"` and `\` escaped: a value shown in a message stays on one line.
std::string escaped(std::string_view text);

}  // namespace irme::io
