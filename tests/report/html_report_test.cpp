// The HTML report and provenance.json on a synthetic output folder: every plot inlined once with
// page-unique ids, text escaped, result values and input hashes shown, nothing external.
#include "irme/report/html_report.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/io/sha256.hpp"
#include "irme/report/provenance.hpp"
#include "irme/report/svg_plot.hpp"

namespace irme::report {
namespace {

namespace fs = std::filesystem;

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("irme_html_report_test_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
};

std::string plot_svg(const std::string& title) {
  Plot p;
  p.title = title;
  p.series.push_back({"s", {0, 1, 2}, {1, 2, 3}, SeriesStyle::line});
  return render_svg(p);
}

TEST(Provenance, HashesEachInputOnceAndRecordsTheCommand) {
  Folder f;
  f.write("in.json", "{\"a\": 1}\n");
  const auto in = f.dir / "in.json";
  const auto j = provenance_json({"irme", "simulate", "my project.json"}, {in, in}, {{"project", "P"}});
  EXPECT_EQ(j["irme_version"], irme_version());
  EXPECT_EQ(j["command"], "irme simulate 'my project.json'");
  ASSERT_EQ(j["input_files"].size(), 1u);
  EXPECT_EQ(j["input_files"][0]["sha256"], io::sha256_hex("{\"a\": 1}\n"));
  EXPECT_EQ(j["input_files"][0]["bytes"], 9);
  EXPECT_EQ(j["inputs"]["project"], "P");
  EXPECT_TRUE(std::regex_match(j["date_utc"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  EXPECT_THROW(provenance_json({"irme"}, {f.dir / "missing.json"}), InputError);
}

TEST(HtmlReport, InlinesEveryPlotWithUniqueIdsAndShowsResults) {
  Folder f;
  f.write("a.svg", plot_svg("first <plot>"));
  f.write("b.svg", plot_svg("second"));
  f.write("summary.json", R"({"project": "Sec & 1", "usable": true, "message": "completed", "hours": 12,
                              "layers": [{"name": "HMA", "final_damage": 0.25}, {"name": "SG"}]})");
  f.write("calibration.json", R"({"rmse_log10": 0.04, "parameters": {"/shift_factor": {"value": 2.5, "standard_error": 0.125}}})");
  f.write("history.csv", "hour,damage_HMA\n0,0\n1,0.125\n2,0.25\n");
  f.write("deflections.csv", "repetitions,load_kN,station,depth_m,deflection_m\n0,40,1,0,0.0003\n10,40,1,0,0.0004\n");
  const auto inputs = nlohmann::ordered_json::parse(
      R"({"project": "Sec & 1", "structure": [{"name": "HMA", "thickness_mm": 63}, {"name": "SG", "thickness_mm": null}]})");
  f.write("provenance.json", provenance_json({"irme", "simulate", "p.json"}, {}, inputs).dump(2));
  const std::string h = html_report(f.dir);
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(h, "<svg"), 2);
  EXPECT_EQ(count(h, "<?xml"), 0);
  // The two plots' clip paths no longer share an id.
  std::regex id_re("id=\"(p[0-9]+-[^\"]+)\"");
  std::set<std::string> ids;
  int n_ids = 0;
  for (auto it = std::sregex_iterator(h.begin(), h.end(), id_re); it != std::sregex_iterator(); ++it, ++n_ids)
    ids.insert((*it)[1]);
  EXPECT_GE(n_ids, 2);
  EXPECT_EQ(ids.size(), std::size_t(n_ids));
  EXPECT_NE(h.find("first &lt;plot&gt;"), std::string::npos);
  EXPECT_NE(h.find("<title>Sec &amp; 1 — irme simulate</title>"), std::string::npos);
  EXPECT_NE(h.find("/shift_factor"), std::string::npos);
  EXPECT_NE(h.find(">2.5<"), std::string::npos);
  EXPECT_NE(h.find(">0.125<"), std::string::npos);
  EXPECT_NE(h.find(">63<"), std::string::npos);
  EXPECT_NE(h.find("3 hours recorded"), std::string::npos);
  EXPECT_NE(h.find("last record (10 repetitions)"), std::string::npos);
  EXPECT_LT(h.find("summary.json"), h.find("calibration.json"));  // summary first
  // Within calibration.json the parameters (the result) come before the other values.
  ASSERT_NE(h.find("rmse log10"), std::string::npos);
  EXPECT_LT(h.find("/shift_factor"), h.find("rmse log10"));
  EXPECT_EQ(h.find("<script"), std::string::npos);
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_NE(h.find("@media print"), std::string::npos);
}

// A folder may hold SVG files irme did not write: only plain drawings are inlined (irme's plots,
// and a drawing with a local <use> reference), each of these is left out with a note naming what
// it holds, so that the page keeps no script, handler, style sheet or outside resource.
TEST(HtmlReport, InlinesOnlyPlainDrawings) {
  const std::string head = R"s(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="100" height="50">)s";
  const std::vector<std::pair<std::string, std::string>> hostile = {
      {"script", head + "<script>alert(1)</script></svg>"},
      {"handler", R"s(<svg xmlns="http://www.w3.org/2000/svg" onload="alert(2)"><rect width="5" height="5"/></svg>)s"},
      {"image", head + R"s(<image href="https://example.com/t.png" width="1" height="1"/></svg>)s"},
      {"style", head + "<style>@import url(https://example.com/x.css);</style></svg>"},
      {"link", head + R"s(<a xlink:href="javascript:alert(3)"><rect width="5" height="5"/></a></svg>)s"},
      {"use", head + R"s(<use href="https://example.com/s.svg#a"/></svg>)s"},
      {"fill", head + R"s(<rect width="5" height="5" fill="url(https://example.com/p)"/></svg>)s"},
      {"foreign", head + "<foreignObject><div>x</div></foreignObject></svg>"},
      {"doctype", R"s(<!DOCTYPE svg [<!ENTITY e "x">]><svg xmlns="http://www.w3.org/2000/svg"/>)s"},
      {"unterminated", head + R"s(<rect width="5)s"},
  };
  Folder f;
  f.write("summary.json", R"s({"usable": true})s");
  f.write("plot.svg", plot_svg("irme's own"));
  f.write("drawing.svg", head + R"s(<defs><path id="m" d="M0 0L1 1"/></defs><use xlink:href="#m" x="3"/><!-- a comment --></svg>)s");
  for (const auto& [name, svg] : hostile) f.write(name + ".svg", svg);
  const std::string h = html_report(f.dir);
  EXPECT_EQ(count(h, "<svg"), 2);
  EXPECT_NE(h.find("xlink:href=\"#p"), std::string::npos);  // the local reference follows the prefixed id
  EXPECT_EQ(count(h, "Not shown: it holds"), int(hostile.size()));
  for (const char* bad : {"<script", "onload=\"", "example.com", "javascript", "@import", "<foreignObject", "<!DOCTYPE svg", "<image"})
    EXPECT_EQ(h.find(bad), std::string::npos) << bad;
  EXPECT_NE(h.find("the element &lt;script&gt;"), std::string::npos);
  EXPECT_NE(h.find("the attribute onload= of &lt;svg&gt;"), std::string::npos);
}

TEST(HtmlReport, RefusesAFolderWithoutResultsAndOverwritingAnInput) {
  Folder f;
  EXPECT_THROW(html_report(f.dir), InputError);
  EXPECT_THROW(html_report(f.dir / "nope"), InputError);
  f.write("summary.json", "{\"usable\": false, \"message\": \"stopped at hour 3\"}");
  EXPECT_NE(html_report(f.dir).find("not usable"), std::string::npos);
  EXPECT_THROW(write_html_report(f.dir, f.dir / "summary.json"), InputError);
  f.write("bad.json", "{");
  EXPECT_THROW(html_report(f.dir), InputError);
}

}  // namespace
}  // namespace irme::report
