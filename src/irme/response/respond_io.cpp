// The `irme respond` input and output formats; see irme/response/respond_io.hpp and
// docs/respond-format.md.
#include "irme/response/respond_io.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/layer_reader.hpp"

namespace irme::response {

using nlohmann::json;
using io::child_pointer;

namespace {

// A key that is present with a non-null value; `null` means "not given", as for the optional
// quantities (io::optional_quantity).
bool given(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && !it->is_null();
}

const json& array_field(const json& obj, const char* key, const std::string& where) {
  const std::string field = child_pointer(where, key);
  auto it = obj.find(key);
  if (it == obj.end()) throw InputError(field, "missing required field");
  if (!it->is_array()) throw InputError(field, "expected an array, got " + it->dump());
  if (it->empty()) throw InputError(field, std::string("no ") + key + " given (the array is empty)");
  return *it;
}

std::string show(double v) { return fmt::format("{}", v); }

double positive_quantity(const json& obj, const char* key, const Dimension& dim,
                         const std::string& where, const char* what) {
  const double v = io::quantity(obj, key, dim, where);
  if (!(v > 0.0)) {
    throw InputError(child_pointer(where, key),
                     fmt::format("{} must be positive, got {} ({})", what, show(v), obj.at(key).dump()));
  }
  return v;
}

// The interface of the shared layer reader as the engine's; a static response has no traffic, so
// a slip table (k over cumulative ESAL) has no meaning here.
Interface response_interface(const materials::InterfaceSpec& spec, const std::string& where) {
  switch (spec.kind) {
    case materials::InterfaceKind::bonded: return Interface::bonded();
    case materials::InterfaceKind::frictionless: return Interface::frictionless();
    case materials::InterfaceKind::spring: return Interface::shear_spring(spec.k_Pa_per_m);
    case materials::InterfaceKind::slip_table: break;
  }
  throw InputError(where, "a slip table (k over cumulative ESAL) needs traffic; a response takes \"bonded\", "
                          "\"frictionless\" or a spring");
}

// The name, thickness, Poisson's ratio and interface go through the layer reader shared with the
// HVS and design projects (materials::read_layer_common); the modulus is respond's own.
Layer parse_layer(const json& L, const std::string& w, bool last) {
  io::require_object(L, w);
  io::check_keys(L, {"name", "thickness", "modulus", "poisson", "interface_below"}, w);
  const materials::LayerCommon common = materials::read_layer_common(L, w, last, materials::kRespondLayerRules);
  Layer layer;
  layer.thickness_m = last ? kHalfSpace : common.thickness_m;
  layer.modulus_Pa = io::quantity(L, "modulus", Dimension::stress_Pa, w);
  check_layer_modulus(layer.modulus_Pa, child_pointer(w, "modulus"), L.at("modulus").dump());
  layer.poisson = common.poisson;
  if (!last) layer.interface_below = response_interface(common.interface_below, child_pointer(w, "interface_below"));
  return layer;
}

CircularLoad parse_load(const json& l, const std::string& w) {
  io::check_keys(l, {"x", "y", "force", "pressure", "radius"}, w);
  const double x = io::optional_quantity(l, "x", Dimension::length_m, w).value_or(0.0);
  const double y = io::optional_quantity(l, "y", Dimension::length_m, w).value_or(0.0);
  const int count = int(given(l, "force")) + int(given(l, "pressure")) + int(given(l, "radius"));
  if (count != 2) {
    throw InputError(w, fmt::format("give exactly two of force, pressure and radius (got {}): {}", count,
                                    l.dump()));
  }
  if (!given(l, "radius")) {
    return CircularLoad::from_force_pressure(
        x, y, positive_quantity(l, "force", Dimension::force_N, w, "force"),
        positive_quantity(l, "pressure", Dimension::stress_Pa, w, "pressure"));
  }
  const double a = positive_quantity(l, "radius", Dimension::length_m, w, "radius");
  if (!given(l, "pressure")) {
    return CircularLoad::from_force_radius(x, y, positive_quantity(l, "force", Dimension::force_N, w, "force"), a);
  }
  CircularLoad c;
  c.x_m = x;
  c.y_m = y;
  c.radius_m = a;
  c.pressure_Pa = positive_quantity(l, "pressure", Dimension::stress_Pa, w, "pressure");
  return c;
}

EvaluationPoint parse_point(const json& p, const std::string& w, std::size_t n_layers) {
  io::check_keys(p, {"x", "y", "z", "layer"}, w);
  EvaluationPoint e;
  e.x_m = io::optional_quantity(p, "x", Dimension::length_m, w).value_or(0.0);
  e.y_m = io::optional_quantity(p, "y", Dimension::length_m, w).value_or(0.0);
  e.z_m = io::quantity(p, "z", Dimension::length_m, w);
  if (e.z_m < 0.0) {
    throw InputError(child_pointer(w, "z"),
                     "point is above the surface: z must be >= 0 (depth, positive down), got " + show(e.z_m));
  }
  if (auto it = p.find("layer"); it != p.end() && !it->is_null()) {
    if (!it->is_number_integer() || it->get<long long>() < 1 ||
        it->get<long long>() > static_cast<long long>(n_layers)) {
      throw InputError(child_pointer(w, "layer"),
                       fmt::format("layer must be an integer 1..{} (1 = top), got {}", n_layers, it->dump()));
    }
    e.layer = static_cast<int>(it->get<long long>());
  }
  return e;
}

// Re-throws an engine InputError with the case's pointer in front.
[[noreturn]] void rethrow_with_prefix(const InputError& e, const std::string& where) {
  const std::string what = e.what();
  const std::string msg = e.where().empty() ? what : what.substr(std::min(what.size(), e.where().size() + 2));
  throw InputError(where + e.where(), msg);
}

nlohmann::ordered_json tensor_json(const SymmetricTensor& t) {
  return nlohmann::ordered_json{{"xx", t.xx}, {"yy", t.yy}, {"zz", t.zz}, {"xy", t.xy}, {"xz", t.xz}, {"yz", t.yz}};
}

}  // namespace

void check_layer_modulus(double modulus_Pa, const std::string& field, const std::string& given) {
  const std::string as_given = given.empty() ? std::string() : " (" + given + ")";
  if (!(modulus_Pa > 0.0) && !std::isnan(modulus_Pa)) {
    throw InputError(field, fmt::format("modulus must be positive, got {}{}", show(modulus_Pa), as_given));
  }
  if (!kModulusRange_Pa.contains(modulus_Pa)) {
    throw InputError(field,
                     fmt::format("modulus must be {}, got {}{}", kModulusRange_Pa.text, show(modulus_Pa), as_given));
  }
}

void validate_respond_structure(const Structure& structure, const std::string& where) {
  for (std::size_t i = 0; i < structure.layers.size(); ++i) {
    check_layer_modulus(structure.layers[i].modulus_Pa,
                        child_pointer(child_pointer(child_pointer(where, "layers"), i), "modulus"));
  }
  try {
    structure.validate();
  } catch (const InputError& e) {
    rethrow_with_prefix(e, where);
  }
}

void check_finite_responses(const std::vector<PointResponse>& responses, const std::string& where) {
  for (std::size_t p = 0; p < responses.size(); ++p) {
    const auto& x = responses[p];
    bool ok = true;
    for (double v : x.displacement_m) ok = ok && std::isfinite(v);
    for (double v : x.principal_stress_Pa) ok = ok && std::isfinite(v);
    for (double v : x.principal_strain) ok = ok && std::isfinite(v);
    if (!ok) {
      throw NumericalError(fmt::format("{}/points/{}: the response is not finite (the layer moduli, thicknesses or "
                                       "load are too far apart for double precision); nothing written",
                                       where, p));
    }
  }
}

RespondCase parse_respond_case(const json& j, const std::string& where) {
  io::check_keys(j, {"layers", "loads", "points"}, where);
  RespondCase c;
  c.where = where;
  const json& layers = array_field(j, "layers", where);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    c.structure.layers.push_back(
        parse_layer(layers[i], child_pointer(child_pointer(where, "layers"), i), i + 1 == layers.size()));
  }
  const json& loads = array_field(j, "loads", where);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    c.loads.push_back(parse_load(loads[i], child_pointer(child_pointer(where, "loads"), i)));
  }
  const json& points = array_field(j, "points", where);
  for (std::size_t i = 0; i < points.size(); ++i) {
    c.points.push_back(
        parse_point(points[i], child_pointer(child_pointer(where, "points"), i), layers.size()));
  }
  return c;
}

RespondInput parse_respond_input(const json& j) {
  io::require_object(j, "");
  RespondInput in;
  if (j.contains("cases")) {
    io::check_keys(j, {"cases"}, "");
    in.batch = true;
    const json& cases = array_field(j, "cases", "");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      in.cases.push_back(parse_respond_case(cases[i], child_pointer("/cases", i)));
    }
  } else {
    in.cases.push_back(parse_respond_case(j, ""));
  }
  return in;
}

std::vector<PointResponse> solve_respond_case(const RespondCase& c, const SolverOptions& o) {
  std::vector<PointResponse> r;
  try {
    r = solve(c.structure, c.loads, c.points, o);
  } catch (const InputError& e) {
    rethrow_with_prefix(e, c.where);
  }
  check_finite_responses(r, c.where);
  return r;
}

std::vector<std::vector<PointResponse>> solve_respond_input(const RespondInput& in, const SolverOptions& o) {
  std::vector<std::vector<PointResponse>> out;
  for (const auto& c : in.cases) out.push_back(solve_respond_case(c, o));
  return out;
}

nlohmann::ordered_json respond_results_to_json(const RespondCase& c, const std::vector<PointResponse>& r) {
  using oj = nlohmann::ordered_json;
  oj pts = oj::array();
  for (std::size_t p = 0; p < r.size(); ++p) {
    const auto& x = r[p];
    pts.push_back(oj{{"x", c.points[p].x_m},
                   {"y", c.points[p].y_m},
                   {"z", c.points[p].z_m},
                   {"layer", x.layer},
                   {"displacement", oj{{"x", x.displacement_m[0]}, {"y", x.displacement_m[1]}, {"z", x.displacement_m[2]}}},
                   {"stress", tensor_json(x.stress_Pa)},
                   {"strain", tensor_json(x.strain)},
                   {"principal_stress", x.principal_stress_Pa},
                   {"principal_strain", x.principal_strain}});
  }
  return oj{{"points", pts}};
}

nlohmann::ordered_json respond_output_json(const RespondInput& in,
                                           const std::vector<std::vector<PointResponse>>& results) {
  if (!in.batch) return respond_results_to_json(in.cases.at(0), results.at(0));
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < in.cases.size(); ++i) cases.push_back(respond_results_to_json(in.cases[i], results[i]));
  return nlohmann::ordered_json{{"cases", cases}};
}

const std::vector<std::string>& respond_csv_columns() {
  static const std::vector<std::string> cols = {
      "case", "point", "x", "y", "z", "layer",
      "displacement_x", "displacement_y", "displacement_z",
      "stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_xz", "stress_yz",
      "strain_xx", "strain_yy", "strain_zz", "strain_xy", "strain_xz", "strain_yz",
      "principal_stress_1", "principal_stress_2", "principal_stress_3",
      "principal_strain_1", "principal_strain_2", "principal_strain_3"};
  return cols;
}

std::string respond_output_csv(const RespondInput& in, const std::vector<std::vector<PointResponse>>& results) {
  std::string out = io::csv_line(respond_csv_columns());
  const auto f = [](double v) { return io::format_number(v); };
  for (std::size_t c = 0; c < in.cases.size(); ++c) {
    for (std::size_t p = 0; p < results[c].size(); ++p) {
      const auto& x = results[c][p];
      const auto& pt = in.cases[c].points[p];
      const auto& s = x.stress_Pa;
      const auto& e = x.strain;
      out += io::csv_line({std::to_string(c), std::to_string(p), f(pt.x_m), f(pt.y_m), f(pt.z_m),
                           std::to_string(x.layer), f(x.displacement_m[0]), f(x.displacement_m[1]),
                           f(x.displacement_m[2]), f(s.xx), f(s.yy), f(s.zz), f(s.xy), f(s.xz), f(s.yz),
                           f(e.xx), f(e.yy), f(e.zz), f(e.xy), f(e.xz), f(e.yz),
                           f(x.principal_stress_Pa[0]), f(x.principal_stress_Pa[1]),
                           f(x.principal_stress_Pa[2]), f(x.principal_strain[0]),
                           f(x.principal_strain[1]), f(x.principal_strain[2])});
    }
  }
  return out;
}

}  // namespace irme::response
