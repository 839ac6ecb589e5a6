// Axis ranges at the edges of the doubles: ticks are found in bounded time, and the document
// contains no non-finite coordinate.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "irme/report/svg_plot.hpp"

namespace irme::report {
namespace {

std::string render_y(double a, double b, bool log = false) {
  Plot p;
  p.log_y = log;
  p.series.emplace_back("s", std::vector<double>{1.0, 2.0}, std::vector<double>{a, b});
  return render_svg(p);
}

bool has_non_finite(const std::string& svg) {
  return svg.find("nan") != std::string::npos || svg.find("inf") != std::string::npos;
}

TEST(SvgRobustness, HugeNearlyEqualValues) {
  const double a = 1e300, b = std::nextafter(1e300, 2e300);
  EXPECT_FALSE(has_non_finite(render_y(a, b)));
}

TEST(SvgRobustness, RangeAsWideAsTheDoubles) {
  const double m = std::numeric_limits<double>::max();
  EXPECT_FALSE(has_non_finite(render_y(-m, m)));
  EXPECT_FALSE(has_non_finite(render_y(std::numeric_limits<double>::denorm_min(), m, true)));
}

}  // namespace
}  // namespace irme::report
