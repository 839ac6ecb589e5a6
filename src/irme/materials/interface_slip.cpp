#include "irme/materials/interface_slip.hpp"

#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"

namespace irme::materials {
namespace {

using nlohmann::json;
using io::child_pointer;

const char* const kGrammar =
    "expected \"bonded\", \"frictionless\", {\"shear_spring\": k}, {\"type\": \"spring\", \"k\": k} or "
    "{\"type\": \"slip_table\", \"points\": [[esal, k], ...]}";

double spring(const json& v, const char* key, const std::string& where) {
  const double k = io::quantity(v, key, Dimension::spring_Pa_per_m, where);
  if (!(k >= 0.0))
    throw InputError(child_pointer(where, key), "the spring stiffness must be >= 0 (Pa/m), got " + v.at(key).dump());
  return k;
}

}  // namespace

InterfaceSpec read_interface(const json& v, const std::string& where) {
  InterfaceSpec spec;
  if (v.is_string()) {
    const auto s = v.get<std::string>();
    if (s == "bonded") return spec;
    if (s == "frictionless") {
      spec.kind = InterfaceKind::frictionless;
      return spec;
    }
    throw InputError(where, "unknown interface '" + s + "'; " + kGrammar);
  }
  if (!v.is_object()) throw InputError(where, std::string(kGrammar) + ", got " + v.dump());
  if (v.contains("shear_spring")) {
    io::check_keys(v, {"shear_spring"}, where);
    spec.kind = InterfaceKind::spring;
    spec.k_Pa_per_m = spring(v, "shear_spring", where);
    return spec;
  }
  io::check_keys(v, {"type", "k", "points"}, where);
  const std::string type = io::string_field(v, "type", where);
  if (type == "bonded" || type == "frictionless") {
    io::check_keys(v, {"type"}, where);
    spec.kind = type == "bonded" ? InterfaceKind::bonded : InterfaceKind::frictionless;
  } else if (type == "spring") {
    io::check_keys(v, {"type", "k"}, where);
    spec.kind = InterfaceKind::spring;
    spec.k_Pa_per_m = spring(v, "k", where);
  } else if (type == "slip_table") {
    io::check_keys(v, {"type", "points"}, where);
    spec.kind = InterfaceKind::slip_table;
    const std::string pw = child_pointer(where, "points");
    auto it = v.find("points");
    if (it == v.end()) throw InputError(pw, "missing required field");
    if (!it->is_array() || it->empty()) throw InputError(pw, "expected a non-empty array of [esal, k] pairs, got " + it->dump());
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& p = (*it)[i];
      const std::string w = child_pointer(pw, i);
      if (!p.is_array() || p.size() != 2) throw InputError(w, "expected [esal, k], got " + p.dump());
      const double esal = io::quantity_value(p[0], Dimension::dimensionless, child_pointer(w, 0));
      const double k = io::quantity_value(p[1], Dimension::spring_Pa_per_m, child_pointer(w, 1));
      if (!(esal >= 0.0)) throw InputError(child_pointer(w, 0), "ESAL must be >= 0, got " + p[0].dump());
      if (!(k > 0.0)) throw InputError(child_pointer(w, 1), "k must be > 0 (log-linear table), got " + p[1].dump());
      if (!spec.table.empty() && !(esal > spec.table.back().first))
        throw InputError(child_pointer(w, 0), "ESAL values must increase, got " + p[0].dump());
      spec.table.emplace_back(esal, k);
    }
  } else {
    throw InputError(child_pointer(where, "type"),
                     "expected bonded, frictionless, spring or slip_table, got \"" + type + "\"");
  }
  return spec;
}

}  // namespace irme::materials
