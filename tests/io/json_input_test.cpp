// Strict JSON input: unit conversion, unknown keys and malformed files name the field or location.
#include "irme/io/json_input.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "support/error_message.hpp"
#include "irme/io/atomic_file.hpp"

namespace irme::io {
namespace {

using irme::test::message_of;

TEST(JsonInput, QuantitiesAcceptNumbersAndUnitStrings) {
  auto j = json::parse(R"({"t": "63 mm", "E": 6e9, "k": "1 MPa/mm"})");
  EXPECT_DOUBLE_EQ(quantity(j, "t", Dimension::length_m, "/layers/0"), 0.063);
  EXPECT_DOUBLE_EQ(quantity(j, "E", Dimension::stress_Pa, "/layers/0"), 6e9);
  EXPECT_DOUBLE_EQ(quantity(j, "k", Dimension::spring_Pa_per_m, ""), 1e9);
  EXPECT_FALSE(optional_quantity(j, "nu", Dimension::dimensionless, "").has_value());
  EXPECT_EQ(message_of([&] { quantity(j, "h", Dimension::length_m, "/layers/0"); }),
            "/layers/0/h: missing required field");
  EXPECT_EQ(message_of([&] { quantity(j, "t", Dimension::stress_Pa, "/layers/0"); }),
            "/layers/0/t: unit 'mm' in \"63 mm\" is not a unit of Pa");
}

// A label that names CSV columns may not hold a control character (a NUL or a newline went into
// distress.csv's header); the message shows the value escaped, on one line.
TEST(JsonInput, LabelsRefuseControlCharactersShowingTheValueEscaped) {
  EXPECT_EQ(check_label("HMA top lift", "/layers/0/name"), "HMA top lift");
  EXPECT_EQ(check_label("Fahrbahn \u00fc \"quoted\"", "/x"), "Fahrbahn \u00fc \"quoted\"");  // non-ASCII and quotes are fine
  EXPECT_EQ(message_of([&] { check_label(std::string("HMA \0 top", 9), "/layers/0/name"); }),
            "/layers/0/name: must not contain control characters (U+0000-U+001F, U+007F), got \"HMA \\u0000 top\"");
  EXPECT_EQ(message_of([&] { check_label("a\nb\tc\rd\x1f" "e\x7f", "/n"); }),
            "/n: must not contain control characters (U+0000-U+001F, U+007F), got \"a\\nb\\tc\\rd\\u001Fe\\u007F\"");
  EXPECT_EQ(escaped("say \"hi\" \\ bye"), "\"say \\\"hi\\\" \\\\ bye\"");
}

TEST(JsonInput, UnknownKeysAreErrorsNamingThePointer) {
  auto j = json::parse(R"({"modulus": 1, "poison": 0.3})");
  EXPECT_EQ(message_of([&] { check_keys(j, {"modulus", "poisson"}, "/layers/3"); }),
            "/layers/3/poison: unknown key 'poison'; expected one of: modulus, poisson");
}

TEST(JsonInput, MalformedFileReportsLineAndColumn) {
  const auto dir = std::filesystem::temp_directory_path() / "irme_json_input_test";
  write_file_atomically(dir / "bad.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  const std::string m = message_of([&] { read_json_file(dir / "bad.json"); });
  EXPECT_NE(m.find("bad.json:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed JSON"), std::string::npos) << m;
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, ReplacesContentAndRefusesToOverwriteInputs) {
  const auto dir = std::filesystem::temp_directory_path() / "irme_atomic_test";
  std::filesystem::remove_all(dir);
  write_file_atomically(dir / "sub" / "a.txt", "one");
  write_file_atomically(dir / "sub" / "a.txt", "two");
  std::ifstream in(dir / "sub" / "a.txt");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "two");
  // No temporary left behind.
  int files = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(ensure_not_input(dir / "sub" / "a.txt", {dir / "sub" / ".." / "sub" / "a.txt"}), InputError);
  EXPECT_NO_THROW(ensure_not_input(dir / "sub" / "b.txt", {dir / "sub" / "a.txt"}));
  write_files_atomically(dir, {{"x/1.csv", "1"}, {"2.csv", "2"}});
  EXPECT_TRUE(std::filesystem::exists(dir / "x" / "1.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "2.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace irme::io
