// compute_temperatures(): spin-up and reported years of the conduction model (or the table
// source), kept at the requested depths; TemperatureHistory lookups.
#include <fmt/core.h>

#include <algorithm>
#include <limits>
#include <cmath>

#include "irme/climate/climate.hpp"
#include "irme/climate/conduction.hpp"
#include "irme/core/error.hpp"

namespace irme::climate {
namespace {

std::vector<CalendarHour> year_calendar(const ClimateSpec& spec) {
  std::vector<CalendarHour> c(kHoursPerYear);
  for (std::size_t h = 0; h < c.size(); ++h) {
    if (spec.source == ClimateSpec::Source::weather) {
      const auto& w = spec.weather.hours[h];
      c[h] = {w.month, w.day, w.hour_ending};
    } else {
      c[h] = standard_calendar(h);
    }
  }
  return c;
}

}  // namespace

TemperatureHistory::TemperatureHistory(std::vector<double> depths_m, std::size_t hours, std::vector<double> values_C,
                                       std::vector<CalendarHour> calendar_of_year)
    : depths_(std::move(depths_m)),
      hours_(hours),
      values_(std::move(values_C)),
      calendar_(std::move(calendar_of_year)) {
  if (values_.size() != hours_ * depths_.size() || calendar_.size() != static_cast<std::size_t>(kHoursPerYear))
    throw std::logic_error("TemperatureHistory: inconsistent sizes");
}

TemperatureHistory::TemperatureHistory(std::vector<double> depths_m, std::size_t hours, std::vector<std::size_t> kept_hours,
                                       std::vector<double> values_C, std::vector<CalendarHour> calendar_of_year)
    : depths_(std::move(depths_m)),
      hours_(hours),
      row_(hours, kNotKept),
      values_(std::move(values_C)),
      calendar_(std::move(calendar_of_year)) {
  if (values_.size() != kept_hours.size() * depths_.size() || calendar_.size() != static_cast<std::size_t>(kHoursPerYear) ||
      kept_hours.size() >= kNotKept)
    throw std::logic_error("TemperatureHistory: inconsistent sizes");
  for (std::size_t r = 0; r < kept_hours.size(); ++r) {
    if (kept_hours[r] >= hours_ || (r > 0 && kept_hours[r] <= kept_hours[r - 1]))
      throw std::logic_error("TemperatureHistory: kept hours must be ascending and inside the history");
    row_[kept_hours[r]] = static_cast<std::uint32_t>(r);
  }
}

void TemperatureHistory::throw_not_kept(std::size_t hour) const {
  throw std::out_of_range(fmt::format("TemperatureHistory: hour {} was not kept (history of {} hours)", hour, hours_));
}

double TemperatureHistory::at_depth(std::size_t hour, double z) const {
  const double* p = profile(hour);
  const std::size_t n = depths_.size();
  if (n == 1 || z <= depths_.front()) return p[0];
  if (z >= depths_.back()) return p[n - 1];
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(depths_.begin(), depths_.end(), z) - depths_.begin());
  const double w = (z - depths_[i - 1]) / (depths_[i] - depths_[i - 1]);
  return p[i - 1] + w * (p[i] - p[i - 1]);
}

void TemperatureHistory::add_at_depths(const std::int64_t* hours, std::size_t count, std::int64_t offset,
                                       const double* depths, std::size_t n_depths, double* sums) const {
  const std::size_t n = depths_.size();
  // Per depth: the bracket i (0: the first value, n: the last) and the weight, as at_depth.
  thread_local std::vector<std::size_t> bracket;
  thread_local std::vector<double> weight;
  bracket.resize(n_depths);
  weight.resize(n_depths);
  for (std::size_t k = 0; k < n_depths; ++k) {
    const double z = depths[k];
    if (n == 1 || z <= depths_.front()) {
      bracket[k] = 0;
    } else if (z >= depths_.back()) {
      bracket[k] = n;
    } else {
      const std::size_t i = static_cast<std::size_t>(std::upper_bound(depths_.begin(), depths_.end(), z) - depths_.begin());
      bracket[k] = i;
      weight[k] = (z - depths_[i - 1]) / (depths_[i] - depths_[i - 1]);
    }
  }
  for (std::size_t h = 0; h < count; ++h) {
    const double* p = profile(static_cast<std::size_t>(hours[h] + offset));
    for (std::size_t k = 0; k < n_depths; ++k) {
      const std::size_t i = bracket[k];
      sums[k] += i == 0 ? p[0] : i == n ? p[n - 1] : p[i - 1] + weight[k] * (p[i] - p[i - 1]);
    }
  }
}

CalendarHour TemperatureHistory::calendar(std::size_t hour) const { return calendar_[hour % calendar_.size()]; }

std::vector<double> default_depths(const std::vector<ThermalLayer>& layers, const std::vector<std::size_t>& thirds,
                                   double deep) {
  std::vector<double> z{0.0};
  double top = 0.0;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const bool last = i + 1 == layers.size();
    const double bottom = last ? deep : top + layers[i].thickness_m;
    if (std::find(thirds.begin(), thirds.end(), i) != thirds.end())
      z.push_back(top + (std::min(bottom, deep) - top) / 3.0);
    if (!last && bottom < deep) z.push_back(bottom);
    top = bottom;
  }
  std::sort(z.begin(), z.end());
  z.erase(std::unique(z.begin(), z.end()), z.end());
  return z;
}

TemperatureHistory compute_temperatures(const std::vector<ThermalLayer>& layers, const ClimateSpec& spec, int years,
                                        const std::vector<double>& depths_in, const SolverOptions& options,
                                        const std::vector<bool>* keep_hour, WindowStatistics* window) {
  if (years < 1 || years > 200) throw InputError("--years", fmt::format("must be 1..200, got {}", years));
  if (depths_in.empty()) throw InputError("--depths", "no depth to report");
  std::vector<double> depths = depths_in;
  std::sort(depths.begin(), depths.end());
  depths.erase(std::unique(depths.begin(), depths.end()), depths.end());
  for (double z : depths)
    if (!(z >= 0.0) || !std::isfinite(z)) throw InputError("--depths", fmt::format("depths must be >= 0, got {}", z));
  const std::size_t hours = static_cast<std::size_t>(years) * kHoursPerYear;
  const std::size_t nd = depths.size();
  if (keep_hour && keep_hour->size() != hours)
    throw std::logic_error(fmt::format("compute_temperatures: {} hour flags for {} hours", keep_hour->size(), hours));
  // Row of each reported hour in `values` (all hours, or the flagged ones).
  std::vector<std::size_t> kept_hours;
  if (keep_hour)
    for (std::size_t h = 0; h < hours; ++h)
      if ((*keep_hour)[h]) kept_hours.push_back(h);
  const auto result = [&](std::vector<double>&& values) {
    if (!keep_hour) return TemperatureHistory(std::move(depths), hours, std::move(values), year_calendar(spec));
    return TemperatureHistory(std::move(depths), hours, std::move(kept_hours), std::move(values), year_calendar(spec));
  };
  const auto wanted = [&](std::size_t h) { return !keep_hour || (*keep_hour)[h]; };
  std::vector<double> values((keep_hour ? kept_hours.size() : hours) * nd);
  std::size_t next_row = 0;  // row of the next kept hour
  // The window's statistics, from every reported hour's row in hour order.
  const std::size_t w0 = window ? window->first_hour : 0, w1 = window ? std::min(hours, w0 + window->hours) : 0;
  if (window) {
    if (w1 <= w0) throw std::logic_error("compute_temperatures: an empty statistics window");
    window->mean_C.assign(nd, 0.0);
    window->min_C.assign(nd, std::numeric_limits<double>::infinity());
  }
  const auto in_window = [&](std::size_t h) { return h >= w0 && h < w1; };
  const auto account = [&](std::size_t h, const double* row) {
    if (!in_window(h)) return;
    for (std::size_t d = 0; d < nd; ++d) {
      window->mean_C[d] += row[d];
      window->min_C[d] = std::min(window->min_C[d], row[d]);
    }
    if (h + 1 == w1)
      for (double& m : window->mean_C) m /= double(w1 - w0);
  };

  if (spec.source == ClimateSpec::Source::temperatures_at_depth) {
    const auto& table = spec.depth_table;
    const auto& th = table.hours;
    const double last = th.back();
    // Every whole hour 0 .. 8760·k − 1 listed (sizes compared as doubles: a huge last hour
    // must not reach an integer conversion).
    const bool whole_years = th.front() == 0.0 && std::fmod(last + 1.0, double(kHoursPerYear)) == 0.0 &&
                             double(th.size()) == last + 1.0;
    if (!whole_years && double(hours - 1) > last)
      throw InputError(spec.file.string(),
                       fmt::format("covers hours {} to {} but the run reports hours 0 to {} (a table of whole "
                                   "years, hours 0 .. 8760*k-1, repeats)",
                                   th.front(), last, hours - 1));
    const std::size_t period = whole_years ? th.size() : hours;
    std::vector<double> scratch(nd);
    for (std::size_t h = 0; h < hours; ++h) {
      if (!wanted(h) && !in_window(h)) continue;
      const double t = double(h % period);
      double* row = wanted(h) ? values.data() + (next_row++) * nd : scratch.data();
      for (std::size_t d = 0; d < nd; ++d) row[d] = table.at(t, depths[d]);
      account(h, row);
    }
    return result(std::move(values));
  }

  const double deep = spec.deep_depth_m;
  for (double z : depths)
    if (z > deep)
      throw InputError("--depths",
                       fmt::format("depth {} m is below the deep depth {} m (/climate/deep_depth)", z, deep));
  double top_of_last = 0.0;
  for (std::size_t i = 0; i + 1 < layers.size(); ++i) top_of_last += layers[i].thickness_m;
  if (!(deep > top_of_last))
    throw InputError("/climate/deep_depth",
                     fmt::format("{} m is not below the top of the last layer ({} m)", deep, top_of_last));
  const ConductionModel model(build_mesh(layers, deep, depths, options.mesh_refinement), options.step_refinement);
  std::vector<std::size_t> kept;
  for (double z : depths) kept.push_back(model.mesh().node_at(z));
  const double T_deep = spec.deep_temperature();
  ConductionState T = model.uniform(T_deep);
  const std::size_t n = model.unknowns();
  // Rows of V for the kept nodes below the surface (the surface is the state's own value).
  std::vector<std::size_t> interior;
  for (std::size_t d = 0; d < nd; ++d)
    if (kept[d] > 0 && kept[d] < n) interior.push_back(d);
  Eigen::MatrixXd Vsel(static_cast<Eigen::Index>(interior.size()), static_cast<Eigen::Index>(n));
  for (std::size_t r = 0; r < interior.size(); ++r) {
    Vsel.row(static_cast<Eigen::Index>(r)) = model.node_row(kept[interior[r]]);
  }
  Eigen::VectorXd sel(Vsel.rows());
  // The temperatures of the current state at the reported depths.
  const auto row_of_state = [&](double* out) {
    sel.noalias() = Vsel * T.modes;
    for (std::size_t d = 0; d < nd; ++d) out[d] = kept[d] == 0 ? T.surface_C : T_deep;
    for (std::size_t r = 0; r < interior.size(); ++r) out[interior[r]] = sel(static_cast<Eigen::Index>(r));
  };
  const std::size_t spin = static_cast<std::size_t>(spec.spin_up_years) * kHoursPerYear;
  // The forcing repeats with a period of P hours (the weather year, or the surface series). The
  // model is a contraction (every mode decays), so the state at the start of successive cycles
  // converges to the periodic solution; once two cycles start from states that differ by no more
  // than options.periodic_tolerance_C at any node, the remaining cycles repeat the last one and
  // are copied from it instead of being stepped (docs/climate.md "Numerics").
  const bool weather = spec.source == ClimateSpec::Source::weather;
  const std::size_t P = weather ? static_cast<std::size_t>(kHoursPerYear) : spec.surface_C.size();
  std::vector<SurfaceForcing> forcings;
  const auto step = [&](std::size_t h) {
    if (weather) model.step_hour(T, forcings[h % P], T_deep);
    else model.step_hour_fixed_surface(T, spec.surface_C[h % P], T_deep);
  };
  if (weather) {
    forcings.reserve(kHoursPerYear);
    for (const auto& w : spec.weather.hours) forcings.push_back(surface_forcing(w, spec.absorptivity, spec.emissivity));
  }
  for (std::size_t s = 0; s < spin; ++s) step(s);
  const bool reuse = options.periodic_tolerance_C >= 0.0 && hours > P;
  // The reported temperatures of the current cycle's hours at the positions c (hour mod P) a
  // later cycle may copy: those of a kept or window hour after the first cycle (P_used × nd).
  std::vector<std::size_t> slot;  // cycle position -> row of `cycle`, or kNone
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> cycle;
  if (reuse) {
    slot.assign(P, kNone);
    std::size_t used = 0;
    for (std::size_t h = P; h < hours; ++h)
      if ((wanted(h) || in_window(h)) && slot[h % P] == kNone) slot[h % P] = used++;
    cycle.resize(used * nd);
  }
  std::vector<double> scratch(nd);
  ConductionState cycle_start = T;
  std::size_t stepped = hours;
  for (std::size_t h = 0; h < hours; ++h) {
    step(h);
    const std::size_t c = reuse ? h % P : 0;
    double* row = reuse && slot[c] != kNone ? cycle.data() + slot[c] * nd : wanted(h) ? values.data() + next_row * nd : scratch.data();
    const bool needed = wanted(h) || in_window(h) || (reuse && slot[c] != kNone);
    if (needed) row_of_state(row);
    if (wanted(h)) {
      double* out = values.data() + (next_row++) * nd;
      if (out != row) std::copy(row, row + nd, out);
    }
    if (needed) account(h, row);
    if (!reuse || c + 1 < P) continue;
    const double change = std::max((model.node_temperatures(T) - model.node_temperatures(cycle_start)).cwiseAbs().maxCoeff(),
                                   std::fabs(T.surface_C - cycle_start.surface_C));
    if (change <= options.periodic_tolerance_C) {
      for (std::size_t k = h + 1; k < hours; ++k) {
        if (!wanted(k) && !in_window(k)) continue;
        const double* from = cycle.data() + slot[k % P] * nd;
        if (wanted(k)) std::copy(from, from + nd, values.data() + (next_row++) * nd);
        account(k, from);
      }
      stepped = h + 1;
      break;
    }
    cycle_start = T;
  }
  auto history = result(std::move(values));
  history.set_stepped_hours(stepped);
  return history;
}

}  // namespace irme::climate
