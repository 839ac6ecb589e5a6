// Hourly weather CSV files (issue 7: read_weather and the "climate" object's weather_columns
// mapping), read through climate::read_climate as irme temperatures and irme design do.
//
// Input layout: an optional first line starting with '{' is the rest of the "climate" object
// (weather_columns, absorptivity, ...; its "weather" is replaced by the scratch file); the
// remaining bytes are the weather file. When they start with '+' they are rows spliced over the
// first rows of the shared Sacramento year (after its header), so that a whole 8 760-row year,
// and what the surface balance makes of its values, is reached too.
#include <cmath>
#include <sstream>

#include "fuzz_common.hpp"
#include "irme/climate/climate.hpp"
#include "irme/climate/conduction.hpp"
#include "irme/io/json_input.hpp"

namespace {

// The shared year as header + rows (read once).
struct Year {
  std::string header;
  std::vector<std::string> rows;
};

const Year& sacramento() {
  static const Year y = [] {
    std::ifstream in(irme::fuzz::source_dir() / "data/climate/tmy3_724839_sacramento_hourly.csv");
    Year out;
    std::getline(in, out.header);
    for (std::string line; std::getline(in, line);) out.rows.push_back(line);
    return out;
  }();
  return y;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace irme;
  std::string_view text = fuzz::bytes(data, size);
  nlohmann::json climate = nlohmann::json::object();
  if (!text.empty() && text.front() == '{') {
    const auto eol = text.find('\n');
    const auto first = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    try {
      climate = io::parse_json_text(first, "climate");
    } catch (const InputError&) {
      return 0;
    }
    if (!climate.is_object()) return 0;
  }
  std::string file;
  if (!text.empty() && text.front() == '+') {
    // Splice: the fuzzed rows replace as many rows at the start of the year.
    const Year& y = sacramento();
    std::string rows(text.substr(1));
    if (!rows.empty() && rows.back() != '\n') rows += '\n';
    std::size_t n = 0;
    for (char c : rows) n += c == '\n' || c == '\r';
    file = y.header + "\n" + rows;
    for (std::size_t r = std::min(n, y.rows.size()); r < y.rows.size(); ++r) file += y.rows[r] + "\n";
  } else {
    file = std::string(text);
  }
  const auto path = fuzz::write_scratch("weather.csv", file);
  climate["weather"] = path.string();
  fuzz::expect_only_input_errors([&] {
    const auto spec = climate::read_climate(climate, fuzz::scratch(), "/climate");
    // What the reader accepted must give a finite surface balance with a root (the conduction
    // model's Newton solve relies on it): q(T) finite and decreasing over the physical range.
    for (const auto& h : spec.weather.hours) {
      const auto f = climate::surface_forcing(h, spec.absorptivity, spec.emissivity);
      if (!std::isfinite(f.A) || !std::isfinite(f.B) || !std::isfinite(f.h) || !std::isfinite(f.flux(-100.0)) ||
          !std::isfinite(f.flux(150.0)) || !(f.flux(-100.0) > f.flux(150.0))) {
        std::fprintf(stderr, "accepted weather hour gives a non-finite surface balance (air %g C)\n", h.air_C);
        std::abort();
      }
    }
    if (!std::isfinite(spec.deep_temperature())) std::abort();
  });
  return 0;
}
