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

// Reads and parses a JSON file; throws InputError("<path>", ...) if it cannot be read, or
// "<path>:<line>:<column>" with the parser's message if it is malformed.
json read_json_file(const std::filesystem::path& path);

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

// A plain number (no unit allowed); throws if missing or not a finite number.
double number(const json& object, std::string_view key, const std::string& where);
std::optional<double> optional_number(const json& object, std::string_view key,
                                      const std::string& where);
std::string string_field(const json& object, std::string_view key, const std::string& where);

}  // namespace irme::io
