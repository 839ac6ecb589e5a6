// One layer grammar for the three file kinds (issue 8): the name, thickness, Poisson's ratio,
// interface and half-space of a layer are read by materials::read_layer_common from an
// `irme respond` file, an HVS project and a design project alike. The same layer block gives the
// same values in all three (checked against the SI values of the units written in it), and the
// same bad value gives the same JSON pointer and the same message in all three.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "irme/climate/climate.hpp"
#include "irme/core/error.hpp"
#include "irme/design/design.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/layer_reader.hpp"
#include "irme/response/respond_io.hpp"
#include "irme/simulate/project.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
namespace mat = irme::materials;
using irme::InputError;

const fs::path kHvs = fs::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json";
const fs::path kDesign = fs::path(IRME_SOURCE_DIR) / "examples/design-sacramento/project.json";

// The shared part of a five-layer structure (the seed paper's section), written with units, and
// the SI values it stands for.
const json kCommon = json::parse(R"([
  {"name": "HMA top lift", "thickness": "63 mm", "poisson": 0.35, "interface_below": {"type": "spring", "k": "1000 MPa/mm"}},
  {"name": "HMA bottom lift", "thickness": "3.3 in", "poisson": 0.3, "interface_below": {"shear_spring": "2 MPa/mm"}},
  {"name": "AB", "thickness": 0.274, "poisson": 0.4, "interface_below": "frictionless"},
  {"name": "ASB", "thickness": "21.5 cm", "poisson": 0.5},
  {"name": "SG", "poisson": 0.45}])");
const double kThickness_m[] = {0.063, 3.3 * 0.0254, 0.274, 0.215};
const double kPoisson[] = {0.35, 0.3, 0.4, 0.5, 0.45};

// The three documents with their own parts (moduli, materials, types) and kCommon's members
// written over their layers (the interface of a layer that kCommon leaves out is removed).
json with_common(json doc, bool respond) {
  for (std::size_t i = 0; i < kCommon.size(); ++i) {
    json& L = doc["layers"][i];
    if (respond) L.erase("name");
    L.erase("interface_below");
    for (const auto& [k, v] : kCommon[i].items()) L[k] = v;
  }
  return doc;
}
json respond_doc() {
  json layers = json::array();
  for (const char* E : {"6 GPa", "8 GPa", "350 MPa", "160 MPa", "70 MPa"}) layers.push_back({{"modulus", E}});
  return with_common({{"layers", layers},
                      {"loads", json::array({{{"force", "40 kN"}, {"pressure", "690 kPa"}}})},
                      {"points", json::array({{{"z", 0.147}}})}},
                     true);
}
json hvs_doc() { return with_common(irme::io::read_json_file(kHvs), false); }
json design_doc() { return with_common(irme::io::read_json_file(kDesign), false); }

// What the three readers saw of one layer.
struct Seen {
  double thickness_m, poisson;
  mat::InterfaceKind kind;
  double k_Pa_per_m;
};

std::vector<Seen> seen_by_respond(const json& doc) {
  const auto c = irme::response::parse_respond_case(doc, "");
  std::vector<Seen> out;
  for (const auto& L : c.structure.layers) {
    using T = irme::response::InterfaceType;
    const auto t = L.interface_below.type;
    out.push_back({L.thickness_m, L.poisson,
                   t == T::bonded ? mat::InterfaceKind::bonded
                                  : t == T::frictionless ? mat::InterfaceKind::frictionless : mat::InterfaceKind::spring,
                   L.interface_below.spring_stiffness_Pa_per_m});
  }
  return out;
}
std::vector<Seen> seen(const std::vector<irme::simulate::LayerSpec>& layers) {
  std::vector<Seen> out;
  for (const auto& L : layers) out.push_back({L.thickness_m, L.poisson, L.interface_below.kind, L.interface_below.k_Pa_per_m});
  return out;
}
std::vector<Seen> seen_by_hvs(const json& doc) { return seen(irme::simulate::parse_project(doc, kHvs.parent_path()).layers); }
std::vector<Seen> seen_by_design(const json& doc) {
  std::vector<irme::simulate::LayerSpec> specs;
  for (const auto& L : irme::design::parse_design_project(doc, kDesign.parent_path()).layers) specs.push_back(L.spec);
  return seen(specs);
}

TEST(LayerGrammar, TheSameLayerBlockGivesTheSameValuesInRespondHvsAndDesignFiles) {
  const std::vector<std::vector<Seen>> all = {seen_by_respond(respond_doc()), seen_by_hvs(hvs_doc()),
                                              seen_by_design(design_doc())};
  const mat::InterfaceKind kinds[] = {mat::InterfaceKind::spring, mat::InterfaceKind::spring,
                                      mat::InterfaceKind::frictionless, mat::InterfaceKind::bonded};
  const double k[] = {1000e9, 2e9, 0.0, 0.0};  // 1 MPa/mm = 1e9 Pa/m
  for (std::size_t f = 0; f < all.size(); ++f) {
    const auto& s = all[f];
    ASSERT_EQ(s.size(), 5u) << "file kind " << f;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_DOUBLE_EQ(s[i].thickness_m, kThickness_m[i]) << "file kind " << f << ", layer " << i;
      EXPECT_EQ(s[i].kind, kinds[i]) << "file kind " << f << ", layer " << i;
      EXPECT_DOUBLE_EQ(s[i].k_Pa_per_m, k[i]) << "file kind " << f << ", layer " << i;
    }
    EXPECT_TRUE(std::isinf(s[4].thickness_m)) << "file kind " << f;  // the half-space
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(s[i].poisson, kPoisson[i]) << "file kind " << f << ", layer " << i;
  }
  // Bit for bit, not only to DOUBLE_EQ.
  for (std::size_t f = 1; f < all.size(); ++f)
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(all[f][i].thickness_m, all[0][i].thickness_m);
      EXPECT_EQ(all[f][i].poisson, all[0][i].poisson);
      EXPECT_EQ(all[f][i].k_Pa_per_m, all[0][i].k_Pa_per_m);
    }
}

// The error of a document: (where, message), or ("", "no error").
using Error = std::pair<std::string, std::string>;
Error error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return {e.where(), e.message()};
  }
  return {"", "no error"};
}

struct BadValue {
  std::size_t layer;
  const char* key;
  json value;  // null: the key removed
  Error expected;
};

TEST(LayerGrammar, ABadValueGivesTheSamePointerAndMessageInAllThreeFileKinds) {
  const std::vector<BadValue> cases = {
      {1, "thickness", -0.084, {"/layers/1/thickness", "must be > 0, got -0.084"}},
      {1, "thickness", "-84 mm", {"/layers/1/thickness", "must be > 0, got -0.084"}},
      {0, "thickness", 0, {"/layers/0/thickness", "must be > 0, got 0"}},
      {0, "thickness", nullptr, {"/layers/0/thickness", "missing required field"}},
      {0, "thickness", "6 furlongs", {"/layers/0/thickness", "unknown unit 'furlongs' in \"6 furlongs\""}},
      {0, "thickness", "20 kN", {"/layers/0/thickness", "unit 'kN' in \"20 kN\" is not a unit of m"}},
      // A finite layer is 1 mm .. 100 m thick (1e308 m made a design run allocate without bound,
      // 0.001 mm leaked the response engine's /points/N pointer).
      {0, "thickness", 1e308, {"/layers/0/thickness", "must be between 1 mm and 100 m (a pavement layer), got 1e+308 m"}},
      {1, "thickness", "100.1 m", {"/layers/1/thickness", "must be between 1 mm and 100 m (a pavement layer), got 100.1 m"}},
      {2, "thickness", "0.001 mm", {"/layers/2/thickness", "must be between 1 mm and 100 m (a pavement layer), got 1e-06 m"}},
      {4, "thickness", "1 m",
       {"/layers/4/thickness",
        "the last layer is the half-space and has no thickness (got \"1 m\"); remove it, or add a layer below it"}},
      {4, "interface_below", "bonded",
       {"/layers/4/interface_below", "the last layer is the half-space and has no interface below it"}},
      {2, "poisson", 0.55, {"/layers/2/poisson", "Poisson's ratio must be in (0, 0.5], got 0.55"}},
      {2, "poisson", 0, {"/layers/2/poisson", "Poisson's ratio must be in (0, 0.5], got 0"}},
      {2, "poisson", "0.3", {"/layers/2/poisson", "expected a number, got \"0.3\""}},
      {0, "interface_below", "glued", {"/layers/0/interface_below", ""}},
      {0, "interface_below", {{"shear_spring", -1}},
       {"/layers/0/interface_below/shear_spring", "the spring stiffness must be >= 0 (Pa/m), got -1"}},
      {0, "name", "", {"/layers/0/name", "must not be empty"}},
      {0, "name", 3, {"/layers/0/name", "expected a string, got 3"}},
      // Names label CSV columns: a NUL or a newline went into distress.csv's header.
      {0, "name", std::string("HMA \0 top", 9),
       {"/layers/0/name", "must not contain control characters (U+0000-U+001F, U+007F), got \"HMA \\u0000 top\""}},
      {3, "name", "AS\nB", {"/layers/3/name", "must not contain control characters (U+0000-U+001F, U+007F), got \"AS\\nB\""}},
      {4, "name", "SG\x7f", {"/layers/4/name", "must not contain control characters (U+0000-U+001F, U+007F), got \"SG\\u007F\""}},
  };
  for (const auto& c : cases) {
    json docs[] = {respond_doc(), hvs_doc(), design_doc()};
    for (auto& d : docs) {
      if (c.value.is_null()) d["layers"][c.layer].erase(c.key);
      else d["layers"][c.layer][c.key] = c.value;
    }
    const Error r = error_of([&] { irme::response::parse_respond_case(docs[0], ""); });
    const Error h = error_of([&] { irme::simulate::parse_project(docs[1], kHvs.parent_path()); });
    const Error d = error_of([&] { irme::design::parse_design_project(docs[2], kDesign.parent_path()); });
    const std::string what = std::string(c.key) + " = " + c.value.dump() + " on layer " + std::to_string(c.layer);
    EXPECT_EQ(r.first, c.expected.first) << what << ": " << r.second;
    if (!c.expected.second.empty()) {
      EXPECT_EQ(r.second, c.expected.second) << what;
    }
    EXPECT_EQ(h, r) << what;
    EXPECT_EQ(d, r) << what;
  }
}

// `irme temperatures` reads only the thermal view of the same layers (climate::read_thermal_layers:
// name, type, thickness, thermal); a bad thickness there gets the message of the other three.
TEST(LayerGrammar, TheThermalViewOfADesignProjectReportsABadThicknessAsTheDesignReaderDoes) {
  for (const json& bad : {json(-0.084), json("-84 mm"), json(0), json("6 furlongs"), json(1e308), json("0.5 mm")}) {
    json d = design_doc();
    d["layers"][1]["thickness"] = bad;
    const Error thermal = error_of([&] { irme::climate::read_thermal_layers(d["layers"], "/layers"); });
    EXPECT_EQ(thermal, error_of([&] { irme::design::parse_design_project(d, kDesign.parent_path()); })) << bad.dump();
    EXPECT_EQ(thermal.first, "/layers/1/thickness") << bad.dump();
  }
  json d = design_doc();
  d["layers"][2]["name"] = "A\nB";
  const Error thermal = error_of([&] { irme::climate::read_thermal_layers(d["layers"], "/layers"); });
  EXPECT_EQ(thermal, error_of([&] { irme::design::parse_design_project(d, kDesign.parent_path()); }));
  EXPECT_EQ(thermal.first, "/layers/2/name");

}

// Where the file kinds differ by design: a name is required in projects (it labels outputs) and
// optional in respond files; Poisson's ratio defaults to 0.35 in projects and is required in
// respond files. null is "not given" everywhere, so an interface_below of null is bonded.
TEST(LayerGrammar, TheDocumentedDifferencesBetweenFileKinds) {
  json r = respond_doc(), h = hvs_doc();
  h["layers"][1].erase("name");
  EXPECT_EQ(error_of([&] { irme::simulate::parse_project(h, kHvs.parent_path()); }),
            (Error{"/layers/1/name", "missing required field"}));
  r["layers"][1]["name"] = "HMA bottom lift";  // accepted, and only a label
  EXPECT_EQ(seen_by_respond(r)[1].thickness_m, seen_by_respond(respond_doc())[1].thickness_m);

  r = respond_doc();
  h = hvs_doc();
  r["layers"][2].erase("poisson");
  h["layers"][2].erase("poisson");
  EXPECT_EQ(error_of([&] { irme::response::parse_respond_case(r, ""); }),
            (Error{"/layers/2/poisson", "missing required field"}));
  EXPECT_EQ(seen_by_hvs(h)[2].poisson, 0.35);

  r = respond_doc();
  h = hvs_doc();
  json d = design_doc();
  for (json* doc : {&r, &h, &d}) {
    (*doc)["layers"][2]["interface_below"] = nullptr;
    (*doc)["layers"][2]["poisson"] = nullptr;
    (*doc)["layers"][4]["interface_below"] = nullptr;
    (*doc)["layers"][4]["thickness"] = nullptr;
  }
  EXPECT_EQ(error_of([&] { irme::response::parse_respond_case(r, ""); }),
            (Error{"/layers/2/poisson", "missing required field"}));
  r["layers"][2]["poisson"] = 0.4;
  EXPECT_EQ(seen_by_respond(r)[2].kind, mat::InterfaceKind::bonded);
  EXPECT_EQ(seen_by_hvs(h)[2].kind, mat::InterfaceKind::bonded);
  EXPECT_EQ(seen_by_hvs(h)[2].poisson, 0.35);
  EXPECT_EQ(seen_by_design(d)[2].kind, mat::InterfaceKind::bonded);
  EXPECT_TRUE(std::isinf(seen_by_design(d)[4].thickness_m));
}

// The reader on its own: a respond file's slip table is read here (it is refused by respond,
// which has no traffic), and a layer that is not an object names its own pointer.
TEST(LayerGrammar, ReaderAlone) {
  const auto L = mat::read_layer_common(
      json::parse(R"({"thickness": "2 in", "interface_below": {"type": "slip_table", "points": [[0, 1e12], [1e6, 1e9]]}})"),
      "/x", false, mat::LayerRules{false, 0.35});
  EXPECT_DOUBLE_EQ(L.thickness_m, 0.0508);
  EXPECT_EQ(L.poisson, 0.35);
  EXPECT_EQ(L.interface_below.kind, mat::InterfaceKind::slip_table);
  ASSERT_EQ(L.interface_below.table.size(), 2u);
  EXPECT_EQ(L.interface_below.table[1].second, 1e9);
  EXPECT_EQ(error_of([] { mat::read_layer_common(json(3), "/layers/0", false, mat::kRespondLayerRules); }),
            (Error{"/layers/0", "expected a JSON object, got 3"}));
  json r = respond_doc();
  r["layers"][0]["interface_below"] = {{"type", "slip_table"}, {"points", {{0, 1e12}, {1e6, 1e9}}}};
  EXPECT_EQ(error_of([&] { irme::response::parse_respond_case(r, ""); }).first, "/layers/0/interface_below");
}

}  // namespace
