// SVG charts: well-formed documents whose marks land where the axis mapping puts them.
#include "irme/report/svg_plot.hpp"

#include <cmath>
#include <regex>

#include <gtest/gtest.h>

namespace irme::report {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(SvgPlot, LinearAxesPlaceMarkersProportionally) {
  Plot p;
  p.title = "T <&>";
  p.series.push_back({"data", {0, 5, 10}, {0, 50, 100}, SeriesStyle::markers});
  const std::string svg = render_svg(p);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("T &lt;&amp;&gt;"), std::string::npos);
  // Three data markers plus one legend marker.
  EXPECT_EQ(count(svg, "<circle"), 4);
  // Collect the first three circles' cx: equally spaced, the middle one halfway.
  std::regex cx("<circle cx=\"([0-9.]+)\" cy=\"([0-9.]+)\"");
  std::vector<double> x, y;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cx); it != std::sregex_iterator(); ++it) {
    x.push_back(std::stod((*it)[1]));
    y.push_back(std::stod((*it)[2]));
  }
  ASSERT_GE(x.size(), 3u);
  EXPECT_NEAR(x[1] - x[0], x[2] - x[1], 0.02);
  EXPECT_NEAR(y[0] - y[1], y[1] - y[2], 0.02);
  EXPECT_LT(y[2], y[0]);  // larger values higher up
}

TEST(SvgPlot, LogAxesSkipNonPositiveAndNonFinitePoints) {
  Plot p;
  p.log_x = p.log_y = true;
  p.series.push_back({"", {1, 10, 100, -1, NAN}, {1, 10, 100, 5, 5}, SeriesStyle::line_and_markers});
  const std::string svg = render_svg(p);
  EXPECT_EQ(count(svg, "<circle"), 3);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find(">100<"), std::string::npos);  // decade tick label
}

TEST(SvgPlot, PanelsAreLaidOutInAGrid) {
  Plot p;
  p.series.push_back({"a", {0, 1}, {0, 1}});
  const std::string svg = render_svg_panels({p, p, p}, 2, "grid");
  EXPECT_NE(svg.find("width=\"1280\" height=\"880\""), std::string::npos);
  EXPECT_EQ(count(svg, "<g transform="), 3);
}

}  // namespace
}  // namespace irme::report

namespace irme::report {
namespace {

TEST(SvgPlot, OutputDependsOnlyOnTheInput) {
  Plot p;
  p.series.emplace_back("a", std::vector<double>{0, 1}, std::vector<double>{0, 1});
  const std::string first = render_svg(p);
  render_svg_panels({p, p}, 2);
  EXPECT_EQ(render_svg(p), first);  // no hidden state between calls
}

}  // namespace
}  // namespace irme::report
