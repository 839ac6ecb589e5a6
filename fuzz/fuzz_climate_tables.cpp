// The climate object's alternative sources (issue 7): `surface_temperatures` (CSV
// hour,temperature_C) and `temperatures_at_depth` (CSV hour,depth_m,temperature_C, the one
// temperature-table reader the HVS project's {"temperature": {"file": ...}} shares). The input
// is written to one file and read as both; an accepted depth table is then looked up for a
// reported year (irme temperatures' table path) and must give finite temperatures.
#include <cmath>

#include "fuzz_common.hpp"
#include "irme/climate/climate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace irme;
  const auto path = fuzz::write_scratch("table.csv", fuzz::bytes(data, size));
  fuzz::expect_only_input_errors([&] {
    (void)climate::read_climate({{"surface_temperatures", path.string()}}, fuzz::scratch(), "/climate");
  });
  fuzz::expect_only_input_errors([&] {
    const auto spec = climate::read_climate({{"temperatures_at_depth", path.string()}}, fuzz::scratch(), "/climate");
    const std::vector<climate::ThermalLayer> layers{{"AC", 0.1, {}, climate::LayerMaterial::asphalt},
                                                    {"SG", 0.0, {}, climate::LayerMaterial::unbound}};
    const auto hist = climate::compute_temperatures(layers, spec, 1, {0.0, 0.033, 0.1, 0.5});
    for (std::size_t h = 0; h < hist.hours(); h += 97)
      for (double z : {0.0, 0.02, 0.07, 1.0})
        if (!std::isfinite(hist.at_depth(h, z))) {
          std::fprintf(stderr, "accepted table gives a non-finite temperature at hour %zu, %g m\n", h, z);
          std::abort();
        }
  });
  return 0;
}
