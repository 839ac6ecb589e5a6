// Deflection plots: every (station, load) panel of a calibration plot carries the calculated
// lines, although the calculation is made once for one MDD position and labelled by one station.
#include "irme/simulate/outputs.hpp"

#include <gtest/gtest.h>

#include "irme/simulate/project.hpp"

namespace irme::simulate {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(DeflectionPlot, EveryMeasuredStationPanelShowsTheCalculatedLines) {
  const Project p = load_project(std::string(IRME_SOURCE_DIR) + "/tests/simulate/data/short-project.json");
  std::vector<DeflectionRow> calc, meas;
  for (double reps : {0.0, 1000.0, 2000.0}) {
    calc.push_back({reps, 40e3, "4", 0.0, 3e-4 + reps * 1e-8});
    for (const char* st : {"4", "12"}) meas.push_back({reps, 40e3, st, 0.0, 3.1e-4 + reps * 1e-8});
  }
  const std::string svg = deflection_plot(p, calc, meas);
  // Two panels (stations 4 and 12), each with one calculated line and three measured markers.
  EXPECT_EQ(count(svg, "MDD station 4, 40 kN"), 1);
  EXPECT_EQ(count(svg, "MDD station 12, 40 kN"), 1);
  EXPECT_EQ(count(svg, "<path d="), 2);
  EXPECT_EQ(count(svg, "<circle"), 6 + 2);  // data markers plus one legend marker per panel
}

}  // namespace
}  // namespace irme::simulate
