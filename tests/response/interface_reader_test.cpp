// The one interface reader (materials::read_interface) of respond, HVS and design files: every
// spelling gives the same interface, a respond file refuses only the slip table, and bad values
// name the member and the value.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/materials/interface_slip.hpp"
#include "irme/response/respond_io.hpp"
#include "support/error_message.hpp"

namespace irme {
namespace {

using materials::InterfaceKind;
using materials::read_interface;
using nlohmann::json;
using test::message_of;

TEST(InterfaceReader, EverySpellingGivesTheSameInterface) {
  EXPECT_EQ(read_interface("bonded", "/i").kind, InterfaceKind::bonded);
  EXPECT_EQ(read_interface(json{{"type", "bonded"}}, "/i").kind, InterfaceKind::bonded);
  EXPECT_EQ(read_interface("frictionless", "/i").kind, InterfaceKind::frictionless);
  EXPECT_EQ(read_interface(json{{"type", "frictionless"}}, "/i").kind, InterfaceKind::frictionless);
  const auto a = read_interface(json{{"shear_spring", "1 MPa/mm"}}, "/i");
  const auto b = read_interface(json{{"type", "spring"}, {"k", 1e9}}, "/i");
  EXPECT_EQ(a.kind, InterfaceKind::spring);
  EXPECT_EQ(b.kind, InterfaceKind::spring);
  EXPECT_DOUBLE_EQ(a.k_Pa_per_m, 1e9);  // 1 MPa/mm = 1e6 Pa / 1e-3 m
  EXPECT_EQ(a.k_Pa_per_m, b.k_Pa_per_m);
  const auto t = read_interface(json::parse(R"({"type": "slip_table", "points": [[0, "100000 MPa/mm"], [2e6, "1 MPa/mm"]]})"), "/i");
  ASSERT_EQ(t.kind, InterfaceKind::slip_table);
  ASSERT_EQ(t.table.size(), 2u);
  EXPECT_DOUBLE_EQ(t.table[0].second, 1e14);
  // log10 k linear in ESAL: halfway is the geometric mean.
  EXPECT_NEAR(std::log10(materials::slip_table_k(t.table, 1e6)), 11.5, 1e-12);
}

TEST(InterfaceReader, BadValuesNameTheMemberAndTheValue) {
  EXPECT_EQ(message_of([] { read_interface("glued", "/layers/0/interface_below"); }).rfind(
                "/layers/0/interface_below: unknown interface 'glued'; expected \"bonded\"", 0),
            0u);
  EXPECT_EQ(message_of([] { read_interface(json{{"shear_spring", -1.0}}, "/l"); }),
            "/l/shear_spring: the spring stiffness must be >= 0 (Pa/m), got -1.0");
  EXPECT_EQ(message_of([] { read_interface(json{{"type", "spring"}, {"k", -2}}, "/l"); }),
            "/l/k: the spring stiffness must be >= 0 (Pa/m), got -2");
  EXPECT_EQ(message_of([] { read_interface(json{{"shear_spring", 1.0}, {"k", 1.0}}, "/l"); }).rfind("/l/k: unknown key", 0), 0u);
  EXPECT_EQ(message_of([] { read_interface(json{{"type", "glue"}}, "/l"); }),
            "/l/type: expected bonded, frictionless, spring or slip_table, got \"glue\"");
  EXPECT_EQ(message_of([] { read_interface(json::parse("[1]"), "/l"); }).rfind("/l: expected \"bonded\"", 0), 0u);
}

// The respond format reads the same grammar: the project files' spring spelling gives the same
// response input, and the slip table, which needs traffic, is refused.
TEST(InterfaceReader, RespondReadsTheSameGrammar) {
  auto input = [](const json& itf) {
    json j = json::parse(R"({"layers": [{"thickness": 0.1, "modulus": 3e9, "poisson": 0.35},
        {"modulus": 1e8, "poisson": 0.4}], "loads": [{"force": 40000, "pressure": 690000}], "points": [{"z": 0.1}]})");
    j["layers"][0]["interface_below"] = itf;
    return j;
  };
  const auto a = response::parse_respond_input(input(json{{"shear_spring", 5e8}}));
  const auto b = response::parse_respond_input(input(json{{"type", "spring"}, {"k", "0.5 MPa/mm"}}));
  EXPECT_EQ(a.cases[0].structure.layers[0].interface_below.type, response::InterfaceType::shear_spring);
  EXPECT_EQ(a.cases[0].structure.layers[0].interface_below.spring_stiffness_Pa_per_m,
            b.cases[0].structure.layers[0].interface_below.spring_stiffness_Pa_per_m);
  EXPECT_EQ(response::parse_respond_input(input(json{{"type", "frictionless"}})).cases[0].structure.layers[0].interface_below.type,
            response::InterfaceType::frictionless);
  EXPECT_EQ(message_of([&] {
              response::parse_respond_input(input(json::parse(R"({"type": "slip_table", "points": [[0, 1e9]]})")));
            }).rfind("/layers/0/interface_below: a slip table (k over cumulative ESAL) needs traffic", 0),
            0u);
}

}  // namespace
}  // namespace irme
