// irme/engine/temperatures.hpp — the temperature source of the incremental-recursive engine.
//
// One interface for every source (the climate model's hourly history, climate::TemperatureHistory,
// which also holds tabulated values and interpolates them in depth; a hand-given table, a
// constant or a daily cycle): the pavement temperature (°C) at depth z (m, surface 0) for hour
// index h of the run. Hour h is the clock hour [h, h+1) counted from 00:00 of the run's first
// day; a source built from hour-ending data stores at index h the value at the end of that hour.
// Every implementation is immutable after construction and may be shared between threads and
// runs (Monte Carlo realisations share one, interpolating in depth).
#pragma once

#include <cstdint>
#include <memory>

namespace irme::engine {

class HourlyTemperatures {
 public:
  virtual ~HourlyTemperatures() = default;
  // Number of hours covered from hour 0 (INT64_MAX for a source without an end).
  virtual std::int64_t hours() const = 0;
  // Temperature (°C) at `depth_m` for hour `hour` (0 <= hour < hours(), has(hour)).
  virtual double at(std::int64_t hour, double depth_m) const = 0;
  // Whether hour `hour` can be asked for (a source may keep only the hours its run reads).
  virtual bool has(std::int64_t hour) const { return hour >= 0 && hour < hours(); }
  // Mean over hours first, first+1, ..., first+count-1.
  double mean(std::int64_t first, int count, double depth_m) const;
  // sums[k] += Σ_i at(hours[i], depths[k]), adding in the order of `hours` (a source may answer
  // faster, with the same sums to the last bit).
  virtual void add_sums(const std::int64_t* hours, std::size_t count, const double* depths, std::size_t n_depths,
                        double* sums) const;

  // The first year (hours 0 .. min(8760, hours()) − 1) at `depth_m`: its mean temperature and a
  // temperature no warmer than its coldest hour (°C). This scans every hour (the coldest is then
  // the coldest hour's); a source may answer from statistics it keeps instead.
  struct YearSummary {
    double mean_C = 0.0, coldest_C = 0.0;
  };
  virtual YearSummary first_year(double depth_m) const;
};

// A function of (hour, depth) with no end (constants, daily cycles).
class FunctionTemperatures : public HourlyTemperatures {
 public:
  using Fn = double (*)(const void* context, std::int64_t hour, double depth_m);
  FunctionTemperatures(std::shared_ptr<const void> context, Fn fn, std::int64_t hours);
  std::int64_t hours() const override { return hours_; }
  double at(std::int64_t hour, double depth_m) const override { return fn_(context_.get(), hour, depth_m); }

 private:
  std::shared_ptr<const void> context_;
  Fn fn_;
  std::int64_t hours_;
};

}  // namespace irme::engine
