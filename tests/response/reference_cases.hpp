// tests/response/reference_cases.hpp — reads tests/data/lea/cases.json (the shared converged
// layered-elastic references) and measures the normalised error of irme's results:
//   e = |Δ| / max(|ref|, 1 % of the case's largest magnitude of the same family)
// per family (displacement, stress, strain; principal values belong to their family).
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/response/layered_elastic.hpp"

namespace irme::test {

using nlohmann::json;
namespace r = irme::response;

struct ReferenceCase {
  std::string id;
  r::Structure structure;
  std::vector<r::CircularLoad> loads;
  std::vector<r::EvaluationPoint> points;
  json expected;  // array, one object per point
};

inline json load_reference_json() {
  std::ifstream in(std::string(IRME_TEST_DATA_DIR) + "/lea/cases.json");
  return json::parse(in);
}

inline ReferenceCase to_case(const json& c) {
  ReferenceCase rc;
  rc.id = c.at("id").get<std::string>();
  const json& in = c.at("input");
  for (const auto& L : in.at("layers")) {
    r::Layer layer;
    layer.thickness_m = L.contains("thickness") ? L.at("thickness").get<double>() : r::kHalfSpace;
    layer.modulus_Pa = L.at("modulus").get<double>();
    layer.poisson = L.at("poisson").get<double>();
    if (L.contains("interface_below")) {
      const json& ib = L.at("interface_below");
      if (ib.is_string() && ib.get<std::string>() == "frictionless") {
        layer.interface_below = r::Interface::frictionless();
      } else if (ib.is_object()) {
        layer.interface_below = r::Interface::shear_spring(ib.at("shear_spring").get<double>());
      }
    }
    rc.structure.layers.push_back(layer);
  }
  for (const auto& l : in.at("loads")) {
    rc.loads.push_back(r::CircularLoad::from_force_pressure(l.at("x").get<double>(), l.at("y").get<double>(),
                                                            l.at("force").get<double>(),
                                                            l.at("pressure").get<double>()));
  }
  for (const auto& p : in.at("points")) {
    rc.points.push_back({p.at("x").get<double>(), p.at("y").get<double>(), p.at("z").get<double>(),
                         p.value("layer", 0)});
  }
  rc.expected = c.at("expected");
  return rc;
}

inline std::vector<double> family_values(const json& e, int family) {
  std::vector<double> v;
  if (family == 0) {
    for (const char* k : {"x", "y", "z"}) v.push_back(e.at("displacement").at(k).get<double>());
  } else {
    const char* name = family == 1 ? "stress" : "strain";
    for (const char* k : {"xx", "yy", "zz", "xy", "xz", "yz"}) v.push_back(e.at(name).at(k).get<double>());
    for (const auto& x : e.at(family == 1 ? "principal_stress" : "principal_strain")) v.push_back(x.get<double>());
  }
  return v;
}

inline std::vector<double> family_values(const r::PointResponse& p, int family) {
  if (family == 0) return {p.displacement_m[0], p.displacement_m[1], p.displacement_m[2]};
  const auto& t = family == 1 ? p.stress_Pa : p.strain;
  const auto& pr = family == 1 ? p.principal_stress_Pa : p.principal_strain;
  return {t.xx, t.yy, t.zz, t.xy, t.xz, t.yz, pr[0], pr[1], pr[2]};
}

// Largest magnitude of a family over all expected points of a case.
inline double family_scale(const json& expected, int family) {
  double s = 0.0;
  for (const auto& e : expected) {
    for (double v : family_values(e, family)) s = std::max(s, std::fabs(v));
  }
  return s;
}

// Worst normalised error of point p, family f.
inline double normalised_error(const json& expected_point, const r::PointResponse& got, int family,
                               double scale) {
  const auto ref = family_values(expected_point, family);
  const auto val = family_values(got, family);
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double denom = std::max(std::fabs(ref[i]), 0.01 * scale);
    worst = std::max(worst, std::fabs(val[i] - ref[i]) / denom);
  }
  return worst;
}

}  // namespace irme::test
