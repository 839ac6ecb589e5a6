// The temperature model against closed forms and conservation laws: the damped, lagged wave in
// a homogeneous half-space with a convective surface (and with a prescribed surface), a two-layer
// steady state under constant forcing, energy conservation over a year, and convergence
// (halving the mesh and the time step) on the Sacramento year and the seed section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "irme/climate/climate.hpp"
#include "irme/climate/conduction.hpp"

namespace {

using namespace irme::climate;
using cd = std::complex<double>;

const std::filesystem::path kSacramento =
    std::filesystem::path(IRME_SOURCE_DIR) / "data/climate/tmy3_724839_sacramento_hourly.csv";

Weather weather_of(double (*air)(int), double wind, double ghi = 0.0, double cloud = 0.0) {
  Weather w;
  w.source = "synthetic";
  for (int r = 0; r < kHoursPerYear; ++r) {
    const CalendarHour c = standard_calendar(static_cast<std::size_t>(r));
    w.hours.push_back({c.month, c.day, c.hour_ending, air(r), wind, ghi, cloud});
  }
  return w;
}

// Air temperature 15 + 10·sin(2π r/24) held over hour r (the hour ending at r + 1).
constexpr double kMean = 15.0, kAmp = 10.0;
double sine_air(int r) { return kMean + kAmp * std::sin(2.0 * std::numbers::pi * (r % 24) / 24.0); }

// Fourier coefficients c_1..c_N of the 24-hour periodic boundary signal built from the hourly
// values v_r = sine_air(r): held over hour r (piecewise constant, `linear` false), or reached at
// the end of hour r linearly from v_{r-1} (`linear` true).
std::vector<cd> boundary_coefficients(bool linear, int harmonics) {
  std::vector<cd> c(static_cast<std::size_t>(harmonics) + 1);
  for (int n = 1; n <= harmonics; ++n) {
    const double w = 2.0 * std::numbers::pi * n / 24.0;  // rad/h
    const cd a(0.0, w);
    cd cn = 0.0;
    for (int r = 0; r < 24; ++r) {
      const cd e0 = std::exp(-a * double(r));
      const cd step = (e0 - std::exp(-a * double(r + 1))) / a;  // ∫_r^{r+1} e^{-iωt} dt
      if (!linear) {
        cn += sine_air(r) * step;
      } else {
        const double v0 = sine_air((r + 23) % 24), v1 = sine_air(r);
        const cd ramp = e0 * (1.0 - std::exp(-a) * (1.0 + a)) / (a * a);  // ∫_r^{r+1} (t−r) e^{-iωt} dt
        cn += v0 * step + (v1 - v0) * ramp;
      }
    }
    c[static_cast<std::size_t>(n)] = cn / 24.0;
  }
  return c;
}

// Periodic response of a half-space (k, κ) to that signal: term n multiplied by
// H_n(z) = transfer·exp(−m_n·z), m_n = (1 + i)/d_n, d_n = sqrt(2κ/ω_n); transfer = h/(h + k·m_n)
// for a convective surface (air at the signal), 1 for a prescribed surface temperature. The
// mean is kMean everywhere (the deep temperature). Value at time t (hours).
double periodic_response(const std::vector<cd>& c, double z, double t_h, double k, double kappa, double h,
                         bool convective) {
  double sum = kMean;
  for (std::size_t n = 1; n < c.size(); ++n) {
    if (std::abs(c[n]) < 1e-15) continue;
    const double w_h = 2.0 * std::numbers::pi * double(n) / 24.0;
    const double d = std::sqrt(2.0 * kappa / (w_h / 3600.0));
    const cd m = cd(1.0, 1.0) / d;
    const cd transfer = convective ? h / (h + k * m) : cd(1.0);
    sum += 2.0 * std::real(c[n] * transfer * std::exp(-m * z) * std::exp(cd(0, w_h * t_h)));
  }
  return sum;
}

TEST(ClimateModel, HalfSpaceConvectiveWaveMatchesClosedForm) {
  const double k = 1.5, C = 2.1e6, kappa = k / C, wind = 2.0, h = 5.6 + 4.0 * wind;
  ClimateSpec spec;
  spec.weather = weather_of(sine_air, wind);
  spec.emissivity = 0.0;    // no long-wave exchange; G = 0
  spec.deep_depth_m = 4.0;  // the daily wave is e^-28 of its surface value there
  const std::vector<ThermalLayer> layers{{"half-space", 1.0, {k, C}, std::nullopt}};
  const std::vector<double> depths{0.0, 0.01, 0.03, 0.07, 0.15, 0.3};
  const auto hist = compute_temperatures(layers, spec, 1, depths);
  const auto c = boundary_coefficients(false, 24000);
  double worst = 0.0;
  for (std::size_t hour = kHoursPerYear - 24; hour < kHoursPerYear; ++hour) {
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const double exact = periodic_response(c, depths[d], double(hour + 1), k, kappa, h, true);
      worst = std::max(worst, std::fabs(hist.at(hour, d) - exact));
    }
  }
  std::printf("half-space, convective: max deviation from the series %.4f C\n", worst);
  EXPECT_LT(worst, 0.02) << "max deviation from the closed form over the last day (C)";

  // The fundamental alone: amplitude ratio and lag at 70 mm from the transfer factor
  // h/(h + k(1+i)/d)·e^{-(1+i)z/d} (the harmonics of the hourly steps are gone there).
  const std::size_t iz = 3;
  cd fund = 0.0, fund_air = 0.0;
  for (int j = 0; j < 24; ++j) {
    const std::size_t hour = kHoursPerYear - 24 + j;
    const double t = 2.0 * std::numbers::pi * double(hour + 1) / 24.0;
    fund += hist.at(hour, iz) * std::exp(cd(0, -t)) / 12.0;
  }
  for (int r = 0; r < 24; ++r) {
    const double w = 2.0 * std::numbers::pi / 24.0;
    fund_air += sine_air(r) * (std::exp(cd(0, -w * r)) - std::exp(cd(0, -w * (r + 1)))) / cd(0, w) / 12.0;
  }
  const double d = std::sqrt(2.0 * kappa / (2.0 * std::numbers::pi / 86400.0));
  const cd m = cd(1.0, 1.0) / d;
  const cd expected = fund_air * h / (h + k * m) * std::exp(-m * depths[iz]);
  // Sampling the response at hour ends aliases harmonics 23 and 25 onto the fundamental; at
  // 70 mm they are below 1e-4 C.
  std::printf("fundamental at 70 mm: amplitude ratio %.5f, phase error %.2e rad\n", std::abs(fund) / std::abs(expected),
              std::arg(fund / expected));
  EXPECT_NEAR(std::abs(fund), std::abs(expected), 2e-3 * std::abs(expected));
  EXPECT_NEAR(std::arg(fund / expected), 0.0, 2e-3);
}

TEST(ClimateModel, PrescribedSurfaceWaveMatchesClosedForm) {
  const double k = 1.2, C = 2.0e6, kappa = k / C;
  ClimateSpec spec;
  spec.source = ClimateSpec::Source::surface_temperatures;
  for (int r = 0; r < kHoursPerYear; ++r) spec.surface_C.push_back(sine_air(r));
  spec.deep_depth_m = 3.0;
  const std::vector<ThermalLayer> layers{{"a", 0.1, {k, C}, std::nullopt}, {"b", 1.0, {k, C}, std::nullopt}};
  const std::vector<double> depths{0.0, 0.02, 0.05, 0.1, 0.2};
  const auto hist = compute_temperatures(layers, spec, 1, depths);
  const auto c = boundary_coefficients(true, 2400);
  double worst = 0.0;
  for (std::size_t hour = kHoursPerYear - 24; hour < kHoursPerYear; ++hour) {
    EXPECT_EQ(hist.at(hour, 0), spec.surface_C[hour]);  // the surface takes the file's value at the hour's end
    for (std::size_t d = 1; d < depths.size(); ++d)
      worst = std::max(
          worst, std::fabs(hist.at(hour, d) - periodic_response(c, depths[d], double(hour + 1), k, kappa, 0, false)));
  }
  std::printf("half-space, prescribed surface: max deviation from the series %.4f C\n", worst);
  EXPECT_LT(worst, 0.02);
}

// Constant weather: steady state with q(T_s) = (T_s − T_deep)/R, R = Σ thickness/k, and a
// linear profile in each layer.
TEST(ClimateModel, TwoLayerSteadyState) {
  const double k1 = 1.2, k2 = 2.0, t1 = 0.1, D = 1.0, T_deep = 10.0;
  ClimateSpec spec;
  spec.weather = weather_of([](int) { return 25.0; }, 3.0, 400.0, 5.0);
  spec.deep_depth_m = D;
  spec.deep_temperature_C = T_deep;
  const std::vector<ThermalLayer> layers{{"asphalt", t1, {k1, 2.1e6}, std::nullopt},
                                         {"base", 5.0, {k2, 2.0e6}, std::nullopt}};
  const std::vector<double> depths{0.0, 0.05, 0.1, 0.5, 1.0};
  const auto hist = compute_temperatures(layers, spec, 1, depths);

  // Independent surface balance solved by bisection.
  const double sigma = 5.670374419e-8, Ta = 25.0 + 273.15, c = 0.5, a = 0.85, eps = 0.9, hc = 5.6 + 4.0 * 3.0;
  const double Ld = sigma * std::pow(Ta, 4) * (9.2e-6 * Ta * Ta * (1 - 0.84 * c) + 0.84 * c);
  const double R = t1 / k1 + (D - t1) / k2;
  auto residual = [&](double Ts) {
    const double TK = Ts + 273.15;
    return a * 400.0 + eps * (Ld - sigma * std::pow(TK, 4)) + hc * (25.0 - Ts) - (Ts - T_deep) / R;
  };
  double lo = -50, hi = 150;
  for (int i = 0; i < 200; ++i) (residual(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double Ts = 0.5 * (lo + hi), F = (Ts - T_deep) / R;
  const double expected[] = {Ts, Ts - F * 0.05 / k1, Ts - F * t1 / k1, Ts - F * t1 / k1 - F * 0.4 / k2, T_deep};
  for (std::size_t d = 0; d < depths.size(); ++d)
    EXPECT_NEAR(hist.at(kHoursPerYear - 1, d), expected[d], 1e-6) << depths[d];
  EXPECT_GT(Ts, 30.0);  // a real test of the balance: absorbed sun heats the surface well above the air
}

// Over a year: heat entering at the surface = heat stored + heat leaving at the deep depth.
TEST(ClimateModel, EnergyIsConservedOverAYear) {
  const Weather w = read_weather(kSacramento);
  const std::vector<ThermalLayer> layers{{"top", 0.063, default_thermal(LayerMaterial::asphalt), std::nullopt},
                                         {"bottom", 0.084, default_thermal(LayerMaterial::asphalt), std::nullopt},
                                         {"AB", 0.274, default_thermal(LayerMaterial::unbound), std::nullopt},
                                         {"ASB", 0.215, default_thermal(LayerMaterial::unbound), std::nullopt},
                                         {"SG", 1.0, {1.3, 2.5e6}, std::nullopt}};
  const ConductionModel model(build_mesh(layers, 4.0, {}));
  const double T_deep = w.mean_air_C();
  auto st = model.uniform(T_deep);
  auto heat = [&](const ConductionState& s) {
    const Eigen::VectorXd T = model.node_temperatures(s);
    double H = 0.0;
    for (std::size_t i = 0; i < model.unknowns(); ++i) H += model.node_capacity()[i] * T(static_cast<Eigen::Index>(i));
    return H;
  };
  const double H0 = heat(st);
  // A finer discretisation of the same year: its surface input agrees (the flux is the model's).
  const ConductionModel fine(build_mesh(layers, 4.0, {}, 2), 4);
  auto st_fine = fine.uniform(T_deep);
  double in = 0.0, out = 0.0, gross = 0.0, in_fine = 0.0;
  for (int hour = 0; hour < kHoursPerYear; ++hour) {
    const auto f = surface_forcing(w.hours[hour], 0.85, 0.9);
    HourEnergy e, e_fine;
    model.step_hour(st, f, T_deep, &e);
    fine.step_hour(st_fine, f, T_deep, &e_fine);
    in += e.surface_J_per_m2;
    out += e.bottom_J_per_m2;
    gross += std::fabs(e.surface_J_per_m2);
    in_fine += e_fine.surface_J_per_m2;
  }
  const double stored = heat(st) - H0;
  std::printf(
      "energy: in %.6e, stored %.6e, out %.6e J/m2, imbalance %.2e of gross %.3e; fine-run input differs by %.2e\n", in,
      stored, out, (in - stored - out) / gross, gross, (in - in_fine) / std::fabs(in));
  EXPECT_NEAR(in, stored + out, 1e-9 * gross);
  EXPECT_GT(std::fabs(stored), 1e-3 * gross);  // the initially uniform ground (at the mean air temperature) changes
  EXPECT_NEAR(in, in_fine, 2e-3 * std::fabs(in));
}

// Halving the mesh and the time step changes no hourly temperature by more than 0.05 C; the
// changes shrink like a second-order method's.
TEST(ClimateModel, ConvergedOnTheSacramentoYear) {
  ClimateSpec spec;
  spec.weather = read_weather(kSacramento);
  const std::vector<ThermalLayer> layers{
      {"top", 0.063, default_thermal(LayerMaterial::asphalt), LayerMaterial::asphalt},
      {"bottom", 0.084, default_thermal(LayerMaterial::asphalt), LayerMaterial::asphalt},
      {"AB", 0.274, default_thermal(LayerMaterial::unbound), LayerMaterial::unbound},
      {"ASB", 0.215, default_thermal(LayerMaterial::unbound), LayerMaterial::unbound},
      {"SG", 1.0, default_thermal(LayerMaterial::unbound), LayerMaterial::unbound}};
  const auto depths = default_depths(layers, {0, 1}, 4.0);
  const std::vector<double> expected_depths{0.0, 0.021, 0.063, 0.091, 0.147, 0.421, 0.636};
  ASSERT_EQ(depths.size(), expected_depths.size());
  for (std::size_t i = 0; i < depths.size(); ++i) EXPECT_NEAR(depths[i], expected_depths[i], 1e-15);
  const auto h1 = compute_temperatures(layers, spec, 1, depths, {1, 1});
  const auto h2 = compute_temperatures(layers, spec, 1, depths, {2, 2});
  const auto h4 = compute_temperatures(layers, spec, 1, depths, {4, 4});
  double d12 = 0.0, d24 = 0.0, surface_max = -1e9;
  for (std::size_t t = 0; t < h1.hours(); ++t)
    for (std::size_t d = 0; d < depths.size(); ++d) {
      d12 = std::max(d12, std::fabs(h1.at(t, d) - h2.at(t, d)));
      d24 = std::max(d24, std::fabs(h2.at(t, d) - h4.at(t, d)));
      surface_max = std::max(surface_max, h1.at(t, 0));
    }
  std::printf("max |T(h) - T(h/2)| = %.4f C, max |T(h/2) - T(h/4)| = %.4f C, surface max %.2f C\n", d12, d24,
              surface_max);
  EXPECT_LE(d12, 0.05);
  EXPECT_GT(d12, 1e-4);                            // the refined run is a different discretisation
  EXPECT_GT(d12 / d24, 3.0) << d12 << " " << d24;  // ~4 for second order
  EXPECT_GT(surface_max, 55.0);                    // Sacramento summer surface near 60 C
  EXPECT_LT(surface_max, 70.0);
}

// Another climate and structure (thin asphalt on a stiff, conductive base over a clay): the same
// bound holds.
TEST(ClimateModel, ConvergedOnGreensboroAndAThinSection) {
  ClimateSpec spec;
  spec.weather =
      read_weather(std::filesystem::path(IRME_SOURCE_DIR) / "data/climate/tmy3_723170_greensboro_hourly.csv");
  const std::vector<ThermalLayer> layers{{"HMA", 0.025, {1.2, 2.0e6}, LayerMaterial::asphalt},
                                         {"base", 0.3, {2.0, 2.2e6}, LayerMaterial::unbound},
                                         {"clay", 1.0, {1.0, 2.6e6}, LayerMaterial::unbound}};
  const auto depths = default_depths(layers, {0}, 4.0);
  const auto h1 = compute_temperatures(layers, spec, 1, depths, {1, 1});
  const auto h2 = compute_temperatures(layers, spec, 1, depths, {2, 2});
  double d12 = 0.0, surface_min = 1e9;
  for (std::size_t t = 0; t < h1.hours(); ++t) {
    for (std::size_t d = 0; d < depths.size(); ++d) d12 = std::max(d12, std::fabs(h1.at(t, d) - h2.at(t, d)));
    surface_min = std::min(surface_min, h1.at(t, 0));
  }
  std::printf("Greensboro, thin section: max |T(h) - T(h/2)| = %.4f C, surface min %.2f C\n", d12, surface_min);
  EXPECT_LE(d12, 0.05);
  EXPECT_LT(surface_min, -10.0);  // freezing winters (air down to -16.7 C)
}

}  // namespace

namespace {

// Keeping only some hours (what the design run does) keeps exactly the full run's values at those
// hours and refuses the others.
TEST(ClimateModel, KeptHoursAreTheFullRunsValues) {
  ClimateSpec spec;
  spec.weather = weather_of(sine_air, 2.0);
  spec.deep_depth_m = 4.0;
  const std::vector<ThermalLayer> layers{{"asphalt", 0.15, {1.5, 2.1e6}, std::nullopt}, {"base", 1.0, {1.6, 2.0e6}, std::nullopt}};
  const std::vector<double> depths{0.0, 0.05, 0.15, 0.4};
  std::vector<bool> keep(2 * kHoursPerYear, false);
  for (std::size_t h = 100; h < 124; ++h) keep[h] = true;
  for (std::size_t h = kHoursPerYear + 5000; h < kHoursPerYear + 5048; ++h) keep[h] = true;
  const auto full = compute_temperatures(layers, spec, 2, depths);
  const auto some = compute_temperatures(layers, spec, 2, depths, {}, &keep);
  ASSERT_EQ(some.hours(), full.hours());
  std::size_t checked = 0;
  for (std::size_t h = 0; h < keep.size(); ++h) {
    EXPECT_EQ(some.kept(h), bool(keep[h]));
    if (!keep[h]) continue;
    for (std::size_t d = 0; d < depths.size(); ++d) EXPECT_EQ(some.at(h, d), full.at(h, d)) << h << " " << d;
    EXPECT_EQ(some.at_depth(h, 0.1), full.at_depth(h, 0.1));
    ++checked;
  }
  EXPECT_EQ(checked, 72u);
  EXPECT_NE(full.at(110, 0), full.at(kHoursPerYear + 5010, 0));  // not a constant field
  EXPECT_THROW(some.at(99, 0), std::out_of_range);
  EXPECT_THROW(some.at_depth(kHoursPerYear + 5048, 0.1), std::out_of_range);
}

// A window's statistics (what the design run keeps of its first year) are the full run's mean and
// minimum over the window at each depth, whether the window's hours are kept, stepped or copied
// from a converged year.
TEST(ClimateModel, WindowStatisticsAreTheFullRunsMeanAndMinimum) {
  ClimateSpec spec;
  spec.weather = read_weather(kSacramento);
  spec.deep_depth_m = 4.0;
  const std::vector<ThermalLayer> layers{{"asphalt", 0.15, {1.5, 2.1e6}, std::nullopt}, {"base", 1.0, {1.6, 2.0e6}, std::nullopt}};
  const std::vector<double> depths{0.0, 0.05, 0.15, 0.4};
  const int years = 6;
  const auto full = compute_temperatures(layers, spec, years, depths);
  ASSERT_LT(full.stepped_hours(), full.hours());  // later years are copies
  std::vector<bool> keep(full.hours(), false);
  for (std::size_t h = 4000; h < 4010; ++h) keep[h] = true;
  for (const std::size_t first : {std::size_t(3000), std::size_t(4 * kHoursPerYear + 1234)}) {
    WindowStatistics w;
    w.first_hour = first;
    w.hours = kHoursPerYear;
    const auto some = compute_temperatures(layers, spec, years, depths, {}, &keep, &w);
    ASSERT_EQ(w.mean_C.size(), depths.size());
    for (std::size_t d = 0; d < depths.size(); ++d) {
      double sum = 0.0, lowest = std::numeric_limits<double>::infinity();
      for (std::size_t h = first; h < first + kHoursPerYear; ++h) {
        sum += full.at(h, d);
        lowest = std::min(lowest, full.at(h, d));
      }
      EXPECT_EQ(w.mean_C[d], sum / double(kHoursPerYear)) << first << " " << d;
      EXPECT_EQ(w.min_C[d], lowest) << first << " " << d;
    }
    EXPECT_FALSE(some.kept(first));
    EXPECT_EQ(some.at(4005, 1), full.at(4005, 1));
  }
  EXPECT_LT(full.at(3000 + 24 * 200, 0) - full.at(3000 + 24 * 20, 0), -1.0);  // a year with seasons: the minimum is not trivial
}

}  // namespace

namespace {

// The weather year repeats, so once two successive years start from the same state (to
// periodic_tolerance_C) the later years are copies: the result equals stepping every hour to
// 1e-9 C over 12 years of the seed section in Sacramento, and only the first few years are stepped.
TEST(ClimateModel, ConvergedPeriodicYearsAreCopiedNotStepped) {
  ClimateSpec spec;
  spec.weather = read_weather(kSacramento);
  spec.deep_depth_m = 4.0;
  spec.spin_up_years = 0;  // from the uniform deep temperature: a transient that takes years to decay
  const std::vector<ThermalLayer> layers{
      {"top", 0.063, default_thermal(LayerMaterial::asphalt), LayerMaterial::asphalt},
      {"bottom", 0.084, default_thermal(LayerMaterial::asphalt), LayerMaterial::asphalt},
      {"AB", 0.274, default_thermal(LayerMaterial::unbound), LayerMaterial::unbound},
      {"SG", 1.0, default_thermal(LayerMaterial::unbound), LayerMaterial::unbound}};
  const std::vector<double> depths{0.0, 0.021, 0.091, 0.147, 0.5, 2.0};
  SolverOptions every_hour;
  every_hour.periodic_tolerance_C = -1.0;
  const auto stepped = compute_temperatures(layers, spec, 12, depths, every_hour);
  const auto copied = compute_temperatures(layers, spec, 12, depths);
  EXPECT_EQ(stepped.stepped_hours(), stepped.hours());
  EXPECT_LE(copied.stepped_hours(), 8u * kHoursPerYear);
  EXPECT_EQ(copied.stepped_hours() % kHoursPerYear, 0u);
  double worst = 0.0, year_change = 0.0;
  for (std::size_t t = 0; t < stepped.hours(); ++t)
    for (std::size_t d = 0; d < depths.size(); ++d) {
      worst = std::max(worst, std::fabs(stepped.at(t, d) - copied.at(t, d)));
      if (t >= kHoursPerYear) year_change = std::max(year_change, std::fabs(stepped.at(t, d) - stepped.at(t - kHoursPerYear, d)));
    }
  std::printf("stepped %zu of %zu hours; worst difference %.3g C; largest change between successive years %.3g C\n",
              copied.stepped_hours(), copied.hours(), worst, year_change);
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(year_change, 0.1);  // the first years do differ (the transient): copying them would fail
}

}  // namespace
