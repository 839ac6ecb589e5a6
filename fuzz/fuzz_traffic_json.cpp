// Traffic objects and files of design projects (docs/traffic.md; traffic::read_traffic), with
// the derived quantities a design run asks for first (wander points, ESALs per pass).
#include <cmath>

#include "fuzz_common.hpp"
#include "irme/io/json_input.hpp"
#include "irme/traffic/traffic.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace irme;
  fuzz::expect_only_input_errors([&] {
    const auto doc = io::parse_json_text(fuzz::bytes(data, size), "traffic.json");
    const auto t = traffic::read_traffic(doc, "/traffic");
    double sum = 0.0;
    for (const auto& p : traffic::wander_points(t.wander)) sum += p.weight;
    if (!(std::fabs(sum - 1.0) < 1e-9)) {
      std::fprintf(stderr, "wander weights sum to %g\n", sum);
      std::abort();
    }
    // A design run's first questions (a traffic index is turned into daily trucks; trucks and
    // ESALs over the life), for the shortest and the longest life a design project allows.
    for (double life : {1.0 / 365.0, 20.0, 100.0}) {
      const double d = t.resolved_first_year_daily_trucks(life);
      const double trucks = t.trucks_between(0.0, life, d);
      if (!(d >= 0.0) || !std::isfinite(d) || !std::isfinite(trucks * t.esal_per_truck())) {
        std::fprintf(stderr, "accepted traffic gives daily trucks %g, trucks %g, ESAL per truck %g over %g years\n", d,
                     trucks, t.esal_per_truck(), life);
        std::abort();
      }
    }
  });
  return 0;
}
