// The one reader of a layer's shared part (irme/materials/layer_reader.hpp).
#include "irme/materials/layer_reader.hpp"

#include <limits>

#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"

namespace irme::materials {
namespace {

using nlohmann::json;
using io::child_pointer;

// A key present with a non-null value (null is "not given", as for io::optional_number).
const json* given(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && !it->is_null() ? &*it : nullptr;
}

}  // namespace

LayerCommon read_layer_common(const json& v, const std::string& where, bool last, const LayerRules& rules) {
  io::require_object(v, where);
  LayerCommon layer;
  if (const json* n = given(v, "name")) {
    const std::string w = child_pointer(where, "name");
    if (!n->is_string()) throw InputError(w, "expected a string, got " + n->dump());
    layer.name = n->get<std::string>();
    if (layer.name.empty()) throw InputError(w, "must not be empty");
    io::check_label(layer.name, w);  // it labels CSV columns
  } else if (rules.name_required) {
    throw InputError(child_pointer(where, "name"), "missing required field");
  }
  const std::string tw = child_pointer(where, "thickness");
  if (last) {
    if (const json* t = given(v, "thickness"))
      throw InputError(tw, "the last layer is the half-space and has no thickness (got " + t->dump() +
                               "); remove it, or add a layer below it");
    if (given(v, "interface_below"))
      throw InputError(child_pointer(where, "interface_below"),
                       "the last layer is the half-space and has no interface below it");
    layer.thickness_m = std::numeric_limits<double>::infinity();
  } else {
    layer.thickness_m = io::layer_thickness(io::quantity(v, "thickness", Dimension::length_m, where), tw);
  }
  const auto nu = rules.default_poisson ? io::optional_number(v, "poisson", where).value_or(*rules.default_poisson)
                                        : io::number(v, "poisson", where);
  if (!(nu > 0.0 && nu <= 0.5))
    throw InputError(child_pointer(where, "poisson"), "Poisson's ratio must be in (0, 0.5], got " + io::format_number(nu));
  layer.poisson = nu;
  if (!last) {
    if (const json* i = given(v, "interface_below"))
      layer.interface_below = read_interface(*i, child_pointer(where, "interface_below"));
  }
  return layer;
}

}  // namespace irme::materials
