// The one temperature-table reader and interpolation (DepthTemperatureTable): the climate
// object's temperatures_at_depth and the HVS project's temperature file.
#include <algorithm>
#include <map>

#include "irme/climate/climate.hpp"
#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"

namespace irme::climate {
namespace {

// Linear in depth between a profile's points, constant beyond its first and last.
double profile_at(const std::vector<std::pair<double, double>>& prof, double z) {
  if (z <= prof.front().first) return prof.front().second;
  if (z >= prof.back().first) return prof.back().second;
  auto it = std::upper_bound(prof.begin(), prof.end(), z,
                             [](double d, const std::pair<double, double>& p) { return d < p.first; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double t = (z - lo.first) / (hi.first - lo.first);
  return lo.second + t * (hi.second - lo.second);
}

}  // namespace

double DepthTemperatureTable::at(double t, double z) const {
  const auto& h = hours;
  if (t <= h.front()) return profile_at(profiles.front(), z);
  if (t >= h.back()) return profile_at(profiles.back(), z);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), t) - h.begin());
  const double w = (t - h[i - 1]) / (h[i] - h[i - 1]);
  return (1.0 - w) * profile_at(profiles[i - 1], z) + w * profile_at(profiles[i], z);
}

DepthTemperatureTable read_depth_temperature_table(const std::filesystem::path& path) {
  const io::CsvTable t = io::read_csv(path);
  const std::size_t ch = t.require_column("hour"), cd = t.require_column("depth_m"),
                    ct = t.require_column("temperature_C");
  std::map<double, std::map<double, double>> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double h = t.number(r, ch);
    if (h < 0.0) throw InputError(t.where(r), "column 'hour': must be >= 0, got " + t.cell(r, ch));
    const double d = t.number(r, cd);
    if (d < 0.0) throw InputError(t.where(r), "column 'depth_m': must be >= 0, got " + t.cell(r, cd));
    const double T = t.number(r, ct);
    if (!(T > -273.15))
      throw InputError(t.where(r),
                       "column 'temperature_C': must be above absolute zero (-273.15), got " + t.cell(r, ct));
    // The physical range of pavement temperatures, as for surface temperature files: beyond it a
    // value is a unit or column mistake (1e300 C gave a silent result).
    if (!kPavementTemperatureRange_C.contains(T))
      throw InputError(t.where(r),
                       "column 'temperature_C': a pavement temperature must be -100 to 100 C, got " + t.cell(r, ct));
    if (!rows[h].emplace(d, T).second) throw InputError(t.where(r), "duplicate hour and depth");
  }
  if (rows.empty()) throw InputError(t.source, "has no rows (expected hour,depth_m,temperature_C)");
  DepthTemperatureTable out;
  out.source = path.string();
  for (auto& [h, prof] : rows) {
    out.hours.push_back(h);
    out.profiles.emplace_back(prof.begin(), prof.end());
  }
  return out;
}

}  // namespace irme::climate
