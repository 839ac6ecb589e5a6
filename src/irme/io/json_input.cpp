#include "irme/io/json_input.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <vector>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/core/utf8.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/text_file.hpp"

namespace irme::io {

std::size_t json_nesting_depth(std::string_view text, std::size_t limit, std::size_t* offset) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) {
        deepest = depth;
        if (deepest > limit) {
          if (offset) *offset = i;
          return deepest;
        }
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

json parse_json_text(std::string_view text, const std::string& source) {
  require_utf8_text(text, source);
  std::size_t too_deep = 0;
  if (json_nesting_depth(text, kMaxJsonDepth, &too_deep) > kMaxJsonDepth) {
    throw InputError(source + ":" + line_column(text, too_deep),
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels of arrays and objects");
  }
  const std::filesystem::path path(source);
  // nlohmann keeps the last of duplicated keys silently; a strict reader refuses them. The
  // callback tracks the JSON pointer of the value being read to name the first duplicate.
  struct Frame {
    bool object = false;
    std::string key;
    std::size_t index = 0;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  std::string duplicate, duplicate_key;
  const auto pointer_of_stack = [&](std::size_t frames) {
    std::string ptr;
    for (std::size_t i = 0; i < frames; ++i) {
      ptr = stack[i].object ? child_pointer(ptr, stack[i].key) : ptr + "/" + std::to_string(stack[i].index);
    }
    return ptr;
  };
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: stack.push_back({true, {}, 0, {}}); break;
      case json::parse_event_t::array_start: stack.push_back({false, {}, 0, {}}); break;
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && duplicate.empty()) {
          duplicate = pointer_of_stack(stack.size());
          duplicate_key = f.key;
        }
        break;
      }
      case json::parse_event_t::value:
        if (!stack.empty() && !stack.back().object) ++stack.back().index;
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        if (!stack.empty() && !stack.back().object) ++stack.back().index;
        break;
    }
    return true;
  };
  try {
    json j = json::parse(text, track);
    if (!duplicate.empty()) {
      throw InputError(path.string() + ": " + duplicate,
                       "duplicate key '" + duplicate_key + "' (a key may appear only once in an object)");
    }
    return j;
  } catch (const json::parse_error& e) {
    // The byte offset as line:column (e.byte is one past the offending byte).
    std::string msg = e.what();
    if (auto p = msg.find("parse error"); p != std::string::npos) msg = msg.substr(p);
    throw InputError(path.string() + ":" + line_column(text, e.byte),
                     "malformed JSON (" + to_valid_utf8(msg) + ")");
  } catch (const json::out_of_range& e) {
    // A number literal beyond the double range (1e400): the parser gives no offset, so locate
    // the literal it names.
    const std::string msg = e.what();
    std::string where = path.string();
    std::string literal;
    if (auto a = msg.find('\''), b = msg.rfind('\''); a != std::string::npos && b > a) {
      literal = msg.substr(a + 1, b - a - 1);
      if (auto at = text.find(literal); !literal.empty() && at != std::string::npos) {
        where += ":" + line_column(text, at);
      }
    }
    throw InputError(where, literal.empty() ? "number out of range (" + msg + ")"
                                            : "number " + literal + " is out of the range of a double (about 1.8e308)");
  }
}

json read_json_file(const std::filesystem::path& path) { return parse_json_text(read_text_file(path), path.string()); }

std::optional<json> parse_json_value(std::string_view text, const std::string& where, const std::string& what) {
  require_utf8(text, where);
  if (json_nesting_depth(text, kMaxJsonDepth, nullptr) > kMaxJsonDepth) {
    throw InputError(where, what + " is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels of JSON arrays and objects");
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    return std::nullopt;
  } catch (const json::out_of_range&) {
    throw InputError(where, what + " is out of the range of a double: " + std::string(text));
  }
}

std::string child_pointer(const std::string& parent, std::string_view key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return parent + "/" + escaped;
}

std::string child_pointer(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

void require_object(const json& value, const std::string& where) {
  if (!value.is_object()) {
    throw InputError(where.empty() ? "/" : where, "expected a JSON object, got " + value.dump());
  }
}

void check_keys(const json& object, std::initializer_list<std::string_view> allowed,
                const std::string& where) {
  require_object(object, where);
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    for (auto a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(child_pointer(where, key), "unknown key '" + key + "'; expected one of: " + list);
    }
  }
}

double quantity_value(const json& value, const Dimension& dim, const std::string& where) {
  if (value.is_number()) {
    const double v = value.get<double>();
    if (!std::isfinite(v)) throw InputError(where, "value is not finite");
    return v;
  }
  if (value.is_string()) return parse_quantity(value.get<std::string>(), dim, where);
  throw InputError(where, "expected a number (SI, " + si_unit_name(dim) +
                              ") or a string with a unit, got " + value.dump());
}

double fraction_value(const json& value, const std::string& where) {
  if (value.is_string()) return parse_fraction(value.get<std::string>(), where);
  if (value.is_number()) return quantity_value(value, Dimension::dimensionless, where);
  throw InputError(where, "expected a number or a percentage (\"20 %\"), got " + value.dump());
}

std::optional<double> optional_fraction(const json& object, std::string_view key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  return fraction_value(*it, child_pointer(where, key));
}

std::optional<double> optional_quantity(const json& object, std::string_view key,
                                        const Dimension& dim, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  return quantity_value(*it, dim, child_pointer(where, key));
}

double quantity(const json& object, std::string_view key, const Dimension& dim,
                const std::string& where) {
  auto v = optional_quantity(object, key, dim, where);
  if (!v) throw InputError(child_pointer(where, key), "missing required field");
  return *v;
}

std::optional<double> optional_number(const json& object, std::string_view key,
                                      const std::string& where) {
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  const std::string field = child_pointer(where, key);
  if (!it->is_number()) throw InputError(field, "expected a number, got " + it->dump());
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw InputError(field, "value is not finite");
  return v;
}

double number(const json& object, std::string_view key, const std::string& where) {
  auto v = optional_number(object, key, where);
  if (!v) throw InputError(child_pointer(where, key), "missing required field");
  return *v;
}

std::string string_field(const json& object, std::string_view key, const std::string& where) {
  auto it = object.find(key);
  const std::string field = child_pointer(where, key);
  if (it == object.end()) throw InputError(field, "missing required field");
  if (!it->is_string()) throw InputError(field, "expected a string, got " + it->dump());
  return it->get<std::string>();
}

double positive(double value, const std::string& where) {
  if (!(value > 0.0) || !std::isfinite(value)) throw InputError(where, "must be > 0, got " + format_number(value));
  return value;
}

double layer_thickness(double value, const std::string& where) {
  positive(value, where);
  if (!kLayerThicknessRange_m.contains(value))
    throw InputError(where, std::string("must be ") + kLayerThicknessRange_m.text + " (a pavement layer), got " +
                                format_number(value) + " m");
  return value;
}

namespace {
bool is_control(unsigned char c) { return c < 0x20 || c == 0x7F; }
}  // namespace

std::string escaped(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (is_control(c)) {
      out += fmt::format("\\u{:04X}", unsigned(c));
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

const std::string& check_label(const std::string& text, const std::string& where) {
  for (const char ch : text)
    if (is_control(static_cast<unsigned char>(ch)))
      throw InputError(where, "must not contain control characters (U+0000-U+001F, U+007F), got " + escaped(text));
  return text;
}

}  // namespace irme::io
