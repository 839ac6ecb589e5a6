// Input files that are not what they claim: a number beyond the double range, a directory.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "support/error_message.hpp"

namespace irme::io {
namespace {

using irme::test::message_of;
namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("irme_io_robustness_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// nlohmann throws out_of_range (not parse_error) for 1e400; it escaped as an internal error.
TEST(IoRobustness, JsonNumberBeyondDoubleRangeIsAnInputErrorWithItsLocation) {
  const fs::path d = scratch();
  write_file_atomically(d / "big.json", "{\n  \"layers\": [{\"modulus\": 1e400}]\n}\n");
  EXPECT_EQ(message_of([&] { read_json_file(d / "big.json"); }),
            (d / "big.json").string() + ":2:26: number 1e400 is out of the range of a double (about 1.8e308)");
  fs::remove_all(d);
}

// A directory opened as a file reads as empty: it was reported as malformed JSON or as an
// empty CSV file.
TEST(IoRobustness, DirectoryGivenAsAFileIsNamedAsSuch) {
  const fs::path d = scratch();
  EXPECT_EQ(message_of([&] { read_json_file(d); }), d.string() + ": is a directory, not a file");
  EXPECT_EQ(message_of([&] { read_csv(d); }), d.string() + ": is a directory, not a file");
  fs::remove_all(d);
}

// nlohmann keeps the last of two equal keys: {"shift_factor": 3, "shift_factor": 2} ran with 2.
TEST(IoRobustness, DuplicateKeysAreRefusedWithTheirPointer) {
  const fs::path d = scratch();
  write_file_atomically(d / "dup.json", R"({"cases": [{"a": 1}, {"loads": [{"x": 1}, {"x": 1, "y": 2, "x": 3}]}]})");
  EXPECT_EQ(message_of([&] { read_json_file(d / "dup.json"); }),
            (d / "dup.json").string() + ": /cases/1/loads/1/x: duplicate key 'x' (a key may appear only once in an object)");
  write_file_atomically(d / "esc.json", R"({"a/b": {"k": [1, 2]}, "a/b": 0})");
  EXPECT_EQ(message_of([&] { read_json_file(d / "esc.json"); }),
            (d / "esc.json").string() + ": /a~1b: duplicate key 'a/b' (a key may appear only once in an object)");
  // The same key in different objects is fine.
  write_file_atomically(d / "ok.json", R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})");
  EXPECT_EQ(read_json_file(d / "ok.json").at("c").at(1).at("x"), 2);
  fs::remove_all(d);
}

// One target being a directory made the rename loop stop half-way: the files before it were
// replaced, those after it left as ".<name>.tmp<pid>-<n>" temporaries.
TEST(IoRobustness, SeveralFilesAreNotHalfReplacedWhenOneTargetIsADirectory) {
  const fs::path d = scratch();
  write_file_atomically(d / "a.csv", "old\n");
  fs::create_directories(d / "b.json");
  EXPECT_EQ(message_of([&] { write_files_atomically(d, {{"a.csv", "new\n"}, {"b.json", "{}"}, {"c.svg", "<svg/>"}}); }),
            (d / "b.json").string() + ": cannot replace file: it is a directory");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.csv", "b.json"}));
  std::ifstream in(d / "a.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old");
  fs::remove_all(d);
}

}  // namespace
}  // namespace irme::io
