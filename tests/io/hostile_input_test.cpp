// Issue 11, shared readers and writer: one regression test per defect class.
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "irme/core/error.hpp"
#include "irme/core/units.hpp"
#include "irme/core/utf8.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/io/json_output.hpp"
#include "support/error_message.hpp"

namespace irme::io {
namespace {

using irme::test::message_of;
namespace fs = std::filesystem;

struct Scratch {
  fs::path dir;
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("irme_io_hostile_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(dir)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string with_line_ends(std::string text, const std::string& eol) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += eol;
    else out += c;
  }
  return out;
}

// Item 1: a '\r'-only file lost every row after a blank or '#' line (the skip looked for '\n').
TEST(HostileInput, CsvLineEndsCrCrlfAndLfReadIdentically) {
  const std::string lf = "a,b\n1,2\n\n# comment\n3,\"x\ny\"\n4,5\n";
  const CsvTable ref = parse_csv(lf, "t.csv");
  ASSERT_EQ(ref.rows.size(), 3u);
  EXPECT_EQ(ref.line_numbers, (std::vector<std::size_t>{2, 5, 7}));
  for (const std::string eol : {"\r\n", "\r"}) {
    const CsvTable t = parse_csv(with_line_ends(lf, eol), "t.csv");
    ASSERT_EQ(t.rows.size(), 3u) << (eol == "\r" ? "CR" : "CRLF");
    EXPECT_EQ(t.line_numbers, ref.line_numbers);
    EXPECT_EQ(t.rows[0], ref.rows[0]);
    EXPECT_EQ(t.rows[2], ref.rows[2]);
    EXPECT_EQ(t.rows[1][1], "x" + eol + "y");  // a quoted line end is kept as written
  }
  // Errors give the same line whatever the line ends.
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    EXPECT_EQ(message_of([&] { parse_csv(with_line_ends("a,b\n\n1,2\n# c\n3\n", eol), "t.csv"); }),
              "t.csv:5: expected 2 cells, found 1");
  }
}

// Excel writes ",,," for rows it thinks are used; a line of spaces is blank too.
TEST(HostileInput, CsvRowsOfEmptyCellsAndWhitespaceLinesAreSkippedLikeBlankLines) {
  const CsvTable t = parse_csv(",,\na,b,c\n1,2,3\n  \t \n,,\n , ,\n4,5,6\n,,\n,,\n", "t.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{3, 7}));
  // A quoted empty cell is data, not a blank row.
  EXPECT_EQ(parse_csv("a\n\"\"\n", "t.csv").rows.size(), 1u);
}

// Item 7: Latin-1 bytes reached a JSON output and ended in type_error 316 (exit 4).
TEST(HostileInput, TextThatIsNotUtf8IsRefusedNamingWhere) {
  Scratch s;
  const fs::path csv = s.dir / "lab.csv";
  std::ofstream(csv, std::ios::binary) << "specimen,x\nok,1\nM\xFCller,2\n";
  EXPECT_EQ(message_of([&] { read_csv(csv); }),
            csv.string() + ":3:2: not valid UTF-8 (byte 0xFC); irme reads text files as UTF-8 only: save it as UTF-8 "
                           "(in Excel: \"CSV UTF-8\")");
  const fs::path js = s.dir / "p.json";
  std::ofstream(js, std::ios::binary) << "{\n  \"name\": \"caf\xE9\"\n}\n";
  EXPECT_EQ(message_of([&] { read_json_file(js); }).substr(0, js.string().size() + 42),
            js.string() + ":2:15: not valid UTF-8 (byte 0xE9); irme r");
  // UTF-16 is named as such; overlong forms and surrogates are not UTF-8 either.
  EXPECT_NE(message_of([&] { parse_csv(std::string("\xFF\xFE" "a\0", 4), "u.csv"); }).find("the file is UTF-16"),
            std::string::npos);
  EXPECT_FALSE(is_valid_utf8("\xC0\xAF"));
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));
  EXPECT_TRUE(is_valid_utf8("M\xC3\xBCller \xE2\x82\xAC \xF0\x9F\x98\x80"));
  EXPECT_EQ(to_valid_utf8("a\xE9z"), "a\xEF\xBF\xBDz");
  // A --set value.
  EXPECT_EQ(message_of([&] { parse_json_value("caf\xE9", "--set /name"); }),
            "--set /name: not valid UTF-8 (byte 0xE9 at byte 4 of \"caf\xEF\xBF\xBD\"); irme reads text as UTF-8 only");
}

// Item 8: 60 000 nested arrays overflowed the stack while the error message was built.
TEST(HostileInput, JsonNestingIsLimitedInFilesAndSetValues) {
  Scratch s;
  const fs::path js = s.dir / "deep.json";
  std::ofstream(js) << "{\"layers\": " << std::string(60000, '[') << std::string(60000, ']') << "}";
  EXPECT_EQ(message_of([&] { read_json_file(js); }),
            js.string() + ":1:111: JSON nested deeper than 100 levels of arrays and objects");
  EXPECT_EQ(message_of([&] { parse_json_value(std::string(60000, '['), "--set /x"); }),
            "--set /x: value is nested deeper than 100 levels of JSON arrays and objects");
  // Brackets inside strings do not count; 100 levels are fine.
  EXPECT_EQ(json_nesting_depth("{\"a\": \"[[[[\\\"[[\"}", 100, nullptr), 1u);
  EXPECT_NO_THROW(parse_json_text(std::string(99, '[') + "{}" + std::string(99, ']'), "ok.json"));
  EXPECT_EQ(parse_json_value("not json", "--set /x"), std::nullopt);
  EXPECT_EQ(*parse_json_value("[1, {\"a\": 2}]", "--set /x"), json::parse("[1, {\"a\": 2}]"));
}

// Item 2: "0.04 %" strain was taken as 0.0004 microstrain.
TEST(HostileInput, PercentMeansHundredthsOnlyWhereAFractionIsMeant) {
  EXPECT_DOUBLE_EQ(parse_strain_microstrain("0.04 %", "--strain"), 400.0);
  EXPECT_DOUBLE_EQ(parse_strain_microstrain("400", "--strain"), 400.0);
  EXPECT_DOUBLE_EQ(parse_strain_microstrain("400 \u00B5\u03B5", "--strain"), 400.0);
  EXPECT_DOUBLE_EQ(parse_fraction("20 %", "--damage"), 0.2);
  EXPECT_DOUBLE_EQ(parse_fraction("0.2", "--damage"), 0.2);
  EXPECT_EQ(message_of([] { parse_quantity("200 %", Dimension::dimensionless, "--shift-factor"); }),
            "--shift-factor: expected a plain number (no unit), got \"200 %\"");
  EXPECT_EQ(message_of([] { parse_quantity("5 mm/m", Dimension::dimensionless, "/x"); }),
            "/x: expected a plain number (no unit), got \"5 mm/m\"");
  EXPECT_EQ(message_of([] { parse_fraction("5 mm", "--damage"); }),
            "--damage: expected a fraction (a plain number, or a percentage such as \"20 %\"), got \"5 mm\"");
  EXPECT_EQ(message_of([] { parse_quantity("5 %", Dimension::length_m, "/t"); }), "/t: unknown unit '%' in \"5 %\"");
  EXPECT_DOUBLE_EQ(fraction_value(json("25 %"), "/s/0"), 0.25);
}

// Item 5: a nan row was written with exit 0. The shared writers refuse non-finite numbers.
TEST(HostileInput, WritersRefuseNonFiniteNumbers) {
  EXPECT_THROW(format_number(std::nan("")), NumericalError);
  EXPECT_THROW(format_number(HUGE_VAL), NumericalError);
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(describe_number(-HUGE_VAL), "-inf");
  json j = {{"a", {1.0, 2.0, std::nan("")}}};
  try {
    json_text(j);
    ADD_FAILURE() << "no exception";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()), "/a/2: a non-finite result (nan) was about to be written; nothing written");
  }
  EXPECT_EQ(json_text(json{{"s", "caf\xE9"}}, -1), "{\"s\":\"caf\xEF\xBF\xBD\"}\n");
  EXPECT_EQ(csv_escape("caf\xE9"), "caf\xEF\xBF\xBD");
}

// Item 10: -o replaced device nodes, FIFOs and symlinks with regular files.
TEST(HostileInput, WritesOnlyWhereTheTargetIsAbsentOrARegularFile) {
  Scratch s;
  const fs::path fifo = s.dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of([&] { write_file_atomically(fifo, "x"); }),
            fifo.string() + ": is a FIFO (named pipe), not a regular file; irme writes only regular files (\"-o -\" "
                            "writes to standard output where a command writes one file)");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(message_of([&] { check_output_target("/dev/null"); }),
            "/dev/null: is a character device, not a regular file; irme writes only regular files (\"-o -\" writes "
            "to standard output where a command writes one file)");
  // A link to a regular file is written through; the link stays a link.
  std::ofstream(s.dir / "real.csv") << "old\n";
  fs::create_symlink("real.csv", s.dir / "link.csv");
  write_file_atomically(s.dir / "link.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(s.dir / "link.csv"));
  EXPECT_EQ(slurp(s.dir / "real.csv"), "new\n");
  // Dangling links and links to other things are refused.
  fs::create_symlink("missing.csv", s.dir / "dangling.csv");
  EXPECT_EQ(message_of([&] { write_file_atomically(s.dir / "dangling.csv", "x"); }),
            (s.dir / "dangling.csv").string() + ": is a symbolic link that cannot be followed (No such file or "
                                                 "directory); irme writes through a link only to an existing regular file");
  fs::create_symlink("fifo", s.dir / "tofifo");
  EXPECT_EQ(message_of([&] { write_files_atomically(s.dir, {{"a.csv", "1"}, {"tofifo", "2"}}); }),
            (s.dir / "tofifo").string() + ": is a symbolic link to a FIFO (named pipe); irme writes only regular files");
  EXPECT_EQ(s.names(), (std::vector<std::string>{"dangling.csv", "fifo", "link.csv", "real.csv", "tofifo"}));
}

// Item 13: write failures said "cannot write file" without the reason; a valid 240-byte name
// failed because its temporary name passed 255 bytes.
TEST(HostileInput, WriteErrorsSayTheSystemReasonAndTemporaryNamesFitNameMax) {
  Scratch s;
  const std::string long_name(240, 'n');
  write_file_atomically(s.dir / long_name, "x\n");
  EXPECT_EQ(slurp(s.dir / long_name), "x\n");
  const std::string too_long(300, 'n');
  EXPECT_EQ(message_of([&] { write_file_atomically(s.dir / too_long, "x"); }),
            (s.dir / too_long).string() + ": cannot write file: File name too long");
  std::ofstream(s.dir / "plain") << "f";
  EXPECT_EQ(message_of([&] { write_file_atomically(s.dir / "plain" / "x.csv", "x"); }),
            (s.dir / "plain" / "x.csv").string() + ": cannot write file: Not a directory");
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directories(s.dir / "ro");
    fs::permissions(s.dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_EQ(message_of([&] { write_file_atomically(s.dir / "ro" / "x.csv", "x"); }),
              (s.dir / "ro" / "x.csv").string() + ": cannot write file: Permission denied");
    fs::permissions(s.dir / "ro", fs::perms::owner_all);
  }
  if (fs::exists("/dev/full")) {
    EXPECT_EQ(message_of([&] {
                FILE* saved = stdout;
                stdout = std::fopen("/dev/full", "w");
                try {
                  write_stdout("x\n");
                } catch (...) {
                  std::fclose(stdout);
                  stdout = saved;
                  throw;
                }
                std::fclose(stdout);
                stdout = saved;
              }),
              "standard output: write failed: No space left on device");
  }
}

// Item 12: Ctrl-C left ".history.csv.tmpPID-N" files, and could leave a new history.csv beside an
// old summary.json. A signal while staging removes the temporaries (old set kept); a signal
// during the renames is held back until the new set is complete.
int run_child_with_signal(const fs::path& dir, void (*hook_setter)(), const std::string& tag) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    remove_temporaries_on_signals();
    hook_setter();
    try {
      write_files_atomically(dir, {{"history.csv", tag + "\n"}, {"summary.json", tag + "\n"}, {"plot.svg", tag + "\n"}});
    } catch (...) {
      ::_exit(10);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) ? WTERMSIG(status) : -WEXITSTATUS(status);
}

TEST(HostileInput, SignalsLeaveTheCompleteOldOrTheCompleteNewSet) {
  Scratch s;
  write_files_atomically(s.dir, {{"history.csv", "old\n"}, {"summary.json", "old\n"}, {"plot.svg", "old\n"}});
  const std::vector<std::string> set{"history.csv", "plot.svg", "summary.json"};
  EXPECT_EQ(s.names(), set);  // the commit marker is gone
  // Interrupted before the renames: every temporary removed, the old set intact.
  EXPECT_EQ(run_child_with_signal(s.dir, [] { detail::after_staging_hook = [] { std::raise(SIGINT); }; }, "new1"), SIGINT);
  EXPECT_EQ(s.names(), set);
  for (const auto& n : set) EXPECT_EQ(slurp(s.dir / n), "old\n") << n;
  // Interrupted after the first rename: the signal waits, the new set is complete.
  EXPECT_EQ(run_child_with_signal(s.dir, [] { detail::after_first_rename_hook = [] { std::raise(SIGTERM); }; }, "new2"),
            SIGTERM);
  EXPECT_EQ(s.names(), set);
  for (const auto& n : set) EXPECT_EQ(slurp(s.dir / n), "new2\n") << n;
}

// A set that replaces an earlier run's set of another mode removes the earlier run's files it does
// not write (a Monte Carlo run's reliability.csv stayed beside a later deterministic run's
// outputs): only regular files of those exact names, in the same commit; a link, a directory or a
// name the set writes stays.
TEST(HostileInput, ObsoleteFilesOfAnEarlierSetAreRemovedWithTheCommit) {
  Scratch s;
  write_files_atomically(s.dir, {{"summary.json", "mc\n"}, {"reliability.csv", "mc\n"}, {"bands.svg", "mc\n"}});
  std::ofstream(s.dir / "target.txt") << "kept\n";
  fs::create_symlink(s.dir / "target.txt", s.dir / "realisations.csv");
  fs::create_directory(s.dir / "reliability.svg");
  write_files_atomically(s.dir, {{"summary.json", "det\n"}},
                         {"reliability.csv", "bands.svg", "realisations.csv", "reliability.svg", "summary.json", "absent.csv"});
  EXPECT_EQ(s.names(), (std::vector<std::string>{"realisations.csv", "reliability.svg", "summary.json", "target.txt"}));
  EXPECT_EQ(slurp(s.dir / "summary.json"), "det\n");
  EXPECT_EQ(slurp(s.dir / "target.txt"), "kept\n");
  // A failed set removes nothing: the old files stay with the old set.
  write_files_atomically(s.dir, {{"summary.json", "mc\n"}, {"reliability.csv", "mc\n"}});
  EXPECT_THROW(write_files_atomically(s.dir, {{"summary.json", "x\n"}, {"reliability.svg", "x\n"}}, {"reliability.csv"}),
               InputError);
  EXPECT_EQ(slurp(s.dir / "reliability.csv"), "mc\n");
  EXPECT_EQ(slurp(s.dir / "summary.json"), "mc\n");
}

}  // namespace
}  // namespace irme::io
