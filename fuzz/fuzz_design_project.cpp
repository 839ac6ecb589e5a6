// Design project files (irme design / reliability; design::parse_design_project): layers with
// thermal, seasonal and rutting keys, the climate object or a temperature source, the traffic
// object or file, time, distress, numerics. Relative names resolve in examples/design-sacramento
// (its materials, traffic.json and the shared weather year).
#include "fuzz_common.hpp"
#include "irme/design/design.hpp"
#include "irme/io/json_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace irme;
  const auto text = fuzz::bytes(data, size);
  if (fuzz::names_system_files(text)) return 0;
  fuzz::expect_only_input_errors([&] {
    const auto doc = io::parse_json_text(text, "project.json");
    (void)design::parse_design_project(doc, fuzz::source_dir() / "examples/design-sacramento");
  });
  return 0;
}
