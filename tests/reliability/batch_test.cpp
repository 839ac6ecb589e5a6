// The batch driver with a stand-in row runner: statuses, byte-identical results for any thread
// count, and resumption after an interruption (records, half-written folders) redoing only the
// rows that were not done.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/reliability/batch.hpp"

namespace rl = irme::reliability;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("irme_batch_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write_manifest(const std::string& text) {
    std::ofstream(dir_ / "manifest.csv") << text;
    return dir_ / "manifest.csv";
  }
  fs::path dir_;
};

// A runner whose values follow from the row (set = "x" gives an input error, "boom" a failure).
std::atomic<int> calls{0};
rl::RowResult fake(const rl::Manifest&, const rl::ManifestRow& row) {
  ++calls;
  if (row.set == "x") throw irme::InputError("--set", "bad item");
  if (row.set == "boom") throw std::runtime_error("exploded");
  rl::RowResult r;
  r.life_cracking_years = 1.0 + double(row.id.size()) / 3.0;
  r.final_pwc_percent = 12.5;
  r.final_rut_mm = double(row.line);
  r.files = {{"out.txt", row.id + "\n"}, {"sub/more.txt", row.project}};
  return r;
}

const char* kManifest =
    "id,project,set\n"
    "r1,p.json,\n"
    "r2,p.json,x\n"
    "r3,p.json,boom\n"
    "r1,p.json,\n"
    "r4,p.json,\n"
    "r5,p.json,\n"
    ",p.json,\n"
    "r6,p.json,\n";

}  // namespace

TEST_F(BatchTest, StatusesAndResultsIndependentOfThreads) {
  const auto m = rl::read_manifest(write_manifest(kManifest));
  ASSERT_EQ(m.rows.size(), 8u);
  std::string first;
  for (unsigned t : {1u, 3u}) {
    rl::BatchOptions o;
    o.outdir = dir_ / ("out" + std::to_string(t));
    o.threads = t;
    const auto s = rl::run_batch(m, o, fake);
    EXPECT_EQ(s.rows, 8u);
    EXPECT_EQ(s.ok, 4u);  // r1, r4, r5, r6
    EXPECT_EQ(s.input_errors, 2u + 1u);  // x, the duplicate r1, the empty id
    EXPECT_EQ(s.failed, 1u);
    const std::string res = slurp(o.outdir / "results.csv");
    if (first.empty()) first = res;
    EXPECT_EQ(res, first);
    EXPECT_EQ(slurp(o.outdir / "r4" / "out.txt"), "r4\n");
    EXPECT_EQ(slurp(o.outdir / "r4" / "sub" / "more.txt"), "p.json");
  }
  const auto t = irme::io::parse_csv(first, "results.csv");
  ASSERT_EQ(t.rows.size(), 8u);
  EXPECT_EQ(t.header.front(), "id");
  EXPECT_EQ(t.rows[0][1], "ok");
  EXPECT_EQ(t.rows[0][2], "1.666666667");  // 1 + 2/3 to 10 digits
  EXPECT_EQ(t.rows[1][1], "input-error");
  EXPECT_EQ(t.rows[1][7], "--set: bad item");
  EXPECT_EQ(t.rows[2][1], "failed");
  EXPECT_EQ(t.rows[2][7], "exploded");
  EXPECT_EQ(t.rows[3][1], "input-error");
  EXPECT_NE(t.rows[3][7].find("duplicate id \"r1\" (first at line 2)"), std::string::npos);
  EXPECT_EQ(t.rows[6][1], "input-error");
  EXPECT_NE(t.rows[6][7].find("empty id"), std::string::npos);
}

TEST_F(BatchTest, ResumeRedoesOnlyTheRowsNotDone) {
  const auto m = rl::read_manifest(write_manifest(kManifest));
  rl::BatchOptions full;
  full.outdir = dir_ / "full";
  rl::run_batch(m, full, fake);
  // An interrupted batch: rows 0 and 4 done and recorded; row 5's folder in place but not
  // recorded (killed between the rename and the record); a half-written temporary of row 7.
  rl::BatchOptions o;
  o.outdir = dir_ / "cut";
  rl::prepare_batch(m, o);
  for (std::size_t i : {0u, 4u}) {
    const auto r = rl::run_row(m, i, fake, o);
    rl::record_row(i, rl::results_line(m.rows[i].id, r), o);
  }
  rl::run_row(m, 5, fake, o);
  fs::create_directories(o.outdir / ".irme-batch" / "tmp" / "row-7");
  std::ofstream(o.outdir / ".irme-batch" / "tmp" / "row-7" / "out.txt") << "half";
  std::ofstream(o.outdir / "r5" / "stale.txt") << "from the killed attempt";
  // A new batch into it is refused; resuming with another manifest is refused.
  EXPECT_THROW(rl::run_batch(m, o, fake), irme::InputError);
  rl::BatchOptions resume = o;
  resume.resume = true;
  const auto other = rl::read_manifest(write_manifest(std::string(kManifest) + "r7,p.json,\n"));
  EXPECT_THROW(rl::run_batch(other, resume, fake), irme::InputError);
  std::set<std::string> ran;
  const auto counting = [&](const rl::Manifest& mm, const rl::ManifestRow& row) {
    ran.insert(row.id);
    return fake(mm, row);
  };
  const auto s = rl::run_batch(m, resume, counting);
  EXPECT_EQ(s.resumed, 2u);
  EXPECT_EQ(ran, (std::set<std::string>{"r2", "r3", "r5", "r6"}));  // not r1, r4; not the id errors
  EXPECT_EQ(slurp(o.outdir / "results.csv"), slurp(full.outdir / "results.csv"));
  EXPECT_FALSE(fs::exists(o.outdir / "r5" / "stale.txt"));
  EXPECT_EQ(slurp(o.outdir / "r6" / "out.txt"), "r6\n");
  // Resuming a finished batch runs nothing and writes the same results.
  ran.clear();
  rl::run_batch(m, resume, counting);
  EXPECT_TRUE(ran.empty());
  EXPECT_EQ(slurp(o.outdir / "results.csv"), slurp(full.outdir / "results.csv"));
  rl::BatchOptions nothing;
  nothing.outdir = dir_ / "never";
  nothing.resume = true;
  EXPECT_THROW(rl::run_batch(m, nothing, fake), irme::InputError);
}

TEST_F(BatchTest, ManifestProblemsAreInputErrors) {
  EXPECT_THROW(rl::read_manifest(write_manifest("id,project,colour\na,p.json,red\n")), irme::InputError);
  EXPECT_THROW(rl::read_manifest(write_manifest("id,set\na,\n")), irme::InputError);
  EXPECT_THROW(rl::read_manifest(write_manifest("id,project\n")), irme::InputError);
  EXPECT_THROW(rl::read_manifest(dir_ / "none.csv"), irme::InputError);
  try {
    rl::read_manifest(write_manifest("id,project,colour\na,p.json,red\n"));
  } catch (const irme::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown column 'colour'"), std::string::npos);
  }
  EXPECT_EQ(rl::split_set(" /a=1 ; /b=\"x y\";;"), (std::vector<std::string>{"/a=1", "/b=\"x y\""}));
}

// A manifest's realisations column goes through the variability block's rule (0 .. 10^7), as
// `irme design --realisations` does: 20000000 was accepted (days of work).
TEST(BatchRow, RealisationsFollowTheVariabilityBlocksRule) {
  rl::Manifest m;
  m.directory = ".";
  for (const auto& [text, message] :
       {std::pair<std::string, std::string>{"20000000", "realisations: must be 0 (deterministic) or a positive number up to 10000000, got 20000000"},
        {"-1", "realisations: must be 0 (deterministic) or a positive number up to 10000000, got -1"},
        {"2.5", "realisations: expected a whole number of realisations (>= 0), got 2.5"},
        {"many", "realisations: expected a whole number of realisations (>= 0), got \"many\""}}) {
    rl::ManifestRow row;
    row.id = "r";
    row.project = "missing.json";
    row.realisations = text;
    try {
      rl::run_design_row(m, row);
      ADD_FAILURE() << text << ": no error";
    } catch (const irme::InputError& e) {
      EXPECT_EQ(std::string(e.what()), message) << text;
    }
  }
}
