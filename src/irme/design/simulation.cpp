// The design-life simulation (docs/design-simulation.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <thread>
#include <utility>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/fast_math.hpp"
#include "irme/core/ranges.hpp"
#include "irme/core/task_team.hpp"
#include "irme/design/design.hpp"
#include "irme/engine/bracket_strains.hpp"
#include "irme/engine/driver.hpp"
#include "irme/engine/group_response.hpp"
#include "irme/io/csv.hpp"
#include "irme/materials/time_hardening.hpp"
#include "irme/simulate/climate.hpp"
#include "irme/materials/interface_slip.hpp"
#include "irme/materials/unbound.hpp"

namespace irme::design {

namespace {

using simulate::LayerKind;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRutReferenceStrain = 1e-4;  // reference strain of the equivalent-repetition sums
// The wavenumber integrals' target accuracy in the design's solves (response::SolverOptions::
// relative_tolerance; respond and simulate use 1e-8): the cut-off's truncation at 1e-6 moves the
// example's final values by 7e-10, far below the 8 kernel nodes' 1e-6 (docs/design-simulation.md
// "Speed"), and saves a panel of wavenumbers at most stations.
constexpr double kDesignRelativeTolerance = 1e-6;

bool is_asphalt(const DesignLayer& l) { return l.spec.kind == LayerKind::asphalt; }

double spec_temperature(const void* ctx, std::int64_t hour, double z) {
  return simulate::temperature_C(*static_cast<const simulate::TemperatureSpec*>(ctx), z, double(hour));
}

// The tyres of one wheel path of a group (irme::traffic layout), relative to the evaluation line
// through the centre of the outer dual tyre at zero wander (y = +dual_spacing/2); one application
// per axle, evaluated under that axle.
engine::GroupGeometry group_geometry(const traffic::AxleGroup& g, const traffic::Geometry& geo) {
  engine::GroupGeometry G;
  const auto wheels = traffic::wheel_layout(g.type, 1.0, geo, 0.0);
  std::set<double> axles;
  for (const auto& w : wheels) {
    G.tyres.push_back({w.x_m, w.y_m - 0.5 * geo.dual_spacing_m});
    axles.insert(w.x_m);
  }
  G.application_x_m.assign(axles.begin(), axles.end());
  return G;
}

double tyre_load_N(const traffic::AxleGroup& g, double group_load_N) {
  return group_load_N / (2.0 * traffic::axles_per_group(g.type) * traffic::tyres_per_hub(g.type));
}

struct Sublayer {
  std::size_t layer = 0;
  double z_mid_m = 0.0;
  double thickness_m = 0.0;
  double kz = 0.0;
  std::size_t station = 0;
};

struct UnboundRut {
  std::size_t layer = 0;
  std::size_t station_top = 0;     // mid-depth (granular) or top (subgrade)
  std::size_t station_second = 0;  // subgrade: 6 in below its top
  bool subgrade = false;
};

// Run hour (from 00:00 of the start date) of hour j of period q on day dd of the run: a period
// starting earlier in the day than the first period belongs to the next calendar day.
std::int64_t period_run_hour(const DesignProject& p, std::size_t q, std::int64_t dd, int j) {
  const auto& per = p.time.periods[q];
  const std::int64_t day = dd + (per.start_hour < p.time.periods.front().start_hour ? 1 : 0);
  const int clock = per.start_hour + j;
  return (day + clock / 24) * 24 + clock % 24;
}

// Whether a project's period temperatures read every day of an increment (increment mean,
// classes) or only its middle day.
bool reads_every_day(const DesignProject& p) {
  return p.time.increment_mean_temperatures || p.time.temperature_classes > 0 || p.time.days_per_class > 0;
}

// The days [first, last) of increment `inc` whose periods the run reads.
std::pair<std::int64_t, std::int64_t> days_read(const DesignProject& p, std::size_t inc) {
  const std::int64_t d0 = std::int64_t(inc) * p.time.increment_days;
  const std::int64_t d1 = std::min<std::int64_t>(d0 + p.time.increment_days, p.life_days());
  if (reads_every_day(p)) return {d0, d1};
  const std::int64_t mid = d0 + (d1 - d0) / 2;
  return {mid, mid + 1};
}

}  // namespace

namespace {

// The climate model's history seen from the run: run hour h (from 00:00 of the start date) is
// climate hour (day_of_year(start) − 1)·24 + h (365-day years, as the climate model).
// The run's first year is not kept: its statistics per depth of the history are (first_year
// interpolates the mean linearly in depth, and takes the colder of the two depths' coldest hours,
// which no interpolated hour is colder than).
class ClimateTemperatures : public engine::HourlyTemperatures {
 public:
  ClimateTemperatures(std::shared_ptr<const climate::TemperatureHistory> h, std::int64_t offset, climate::WindowStatistics first_year)
      : history_(std::move(h)), offset_(offset), year_(std::move(first_year)) {}
  std::int64_t hours() const override { return static_cast<std::int64_t>(history_->hours()) - offset_; }
  double at(std::int64_t hour, double z) const override { return history_->at_depth(static_cast<std::size_t>(hour + offset_), z); }
  void add_sums(const std::int64_t* hours, std::size_t count, const double* depths, std::size_t n_depths, double* sums) const override {
    history_->add_at_depths(hours, count, offset_, depths, n_depths, sums);
  }
  bool has(std::int64_t hour) const override { return hour >= 0 && hour < hours() && history_->kept(static_cast<std::size_t>(hour + offset_)); }
  YearSummary first_year(double z) const override {
    const auto& d = history_->depths_m();
    if (z <= d.front()) return {year_.mean_C.front(), year_.min_C.front()};
    if (z >= d.back()) return {year_.mean_C.back(), year_.min_C.back()};
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(d.begin(), d.end(), z) - d.begin());
    const double w = (z - d[i - 1]) / (d[i] - d[i - 1]);
    return {year_.mean_C[i - 1] + w * (year_.mean_C[i] - year_.mean_C[i - 1]), std::min(year_.min_C[i - 1], year_.min_C[i])};
  }

 private:
  std::shared_ptr<const climate::TemperatureHistory> history_;
  std::int64_t offset_;
  climate::WindowStatistics year_;
};

}  // namespace

std::shared_ptr<const engine::HourlyTemperatures> precompute_temperatures(const DesignProject& p,
                                                                          const climate::SolverOptions& climate_options, bool shared) {
  if (p.temperature.kind == TemperatureInput::Kind::climate) {
    std::vector<climate::ThermalLayer> layers;
    double asphalt_bottom = 0.0;
    for (const auto& l : p.layers) {
      climate::ThermalLayer t;
      t.name = l.spec.name;
      t.thickness_m = l.spec.thickness_m;
      t.thermal = l.thermal;
      t.material = is_asphalt(l) ? climate::LayerMaterial::asphalt : climate::LayerMaterial::unbound;
      if (is_asphalt(l)) asphalt_bottom += l.spec.thickness_m;
      layers.push_back(t);
    }
    const bool every_day = reads_every_day(p);
    // Depths every 5 mm through the asphalt and 100 mm beyond (values are interpolated in depth, so
    // realisations with other thicknesses may share the history); a run of its own that reads
    // every day keeps only the depths it reads (one third of each asphalt layer, the asphalt
    // sublayers' middles): a sixth of the memory.
    std::vector<double> depths;
    const double deep = p.temperature.climate.deep_depth_m;
    if (every_day && !shared) {
      std::vector<double> th;
      for (std::size_t i = 0; i < p.layers.size() && is_asphalt(p.layers[i]); ++i) {
        th.push_back(p.layers[i].spec.thickness_m);
        depths.push_back(std::min(materials::layer_evaluation_depth_m(p.depth_of_top_m(i), th.back()), deep));
      }
      for (const auto& sl : materials::asphalt_sublayers(th)) depths.push_back(std::min(sl.mid_depth_m(), deep));
    } else {
      for (double z = 0.0; z < std::min(asphalt_bottom + 0.1, deep); z += 0.005) depths.push_back(z);
      depths.push_back(std::min(asphalt_bottom + 0.1, deep));
    }
    const std::int64_t offset = std::int64_t(day_of_year(p.time.start) - 1) * 24;
    const std::int64_t hours_needed = offset + (p.life_days() + 2) * 24;
    const int years = static_cast<int>((hours_needed + climate::kHoursPerYear - 1) / climate::kHoursPerYear);
    // Only the hours the run reads are kept (the model still steps through every hour): the hours
    // of every period on the days it reads — the representative day, or every day of the
    // increment for increment-mean temperatures and temperature classes (run_design's hour
    // rule); the first year (aging's driving temperature, the responders' layout) as statistics.
    const std::size_t reported = static_cast<std::size_t>(years) * climate::kHoursPerYear;
    std::vector<bool> keep(reported, false);
    const auto keep_hour = [&](std::int64_t run_hour) {
      const std::int64_t h = offset + run_hour;
      if (h >= 0 && h < std::int64_t(reported)) keep[static_cast<std::size_t>(h)] = true;
    };
    for (std::size_t inc = 0; inc < p.increments(); ++inc) {
      const auto [first, last] = days_read(p, inc);
      for (std::size_t q = 0; q < p.time.periods.size(); ++q)
        for (std::int64_t dd = first; dd < last; ++dd)
          for (int j = 0; j < p.time.periods[q].hours; ++j) keep_hour(period_run_hour(p, q, dd, j));
    }
    climate::WindowStatistics first_year;
    first_year.first_hour = static_cast<std::size_t>(offset);
    first_year.hours = 8760;
    auto history = std::make_shared<const climate::TemperatureHistory>(
        climate::compute_temperatures(layers, p.temperature.climate, years, depths, climate_options, &keep, &first_year));
    return std::make_shared<ClimateTemperatures>(std::move(history), offset, std::move(first_year));
  }
  auto spec = std::make_shared<simulate::TemperatureSpec>(p.temperature.spec);
  // A table's last hour may be any finite number (it covers the life; checked when read): only
  // one that fits converts to an hour count.
  const double last = spec->kind == simulate::TemperatureSpec::Kind::table ? spec->table.hours.back() : 1e300;
  const std::int64_t hours = last < 1e15 ? static_cast<std::int64_t>(last) + 1 : std::numeric_limits<std::int64_t>::max();
  return std::make_shared<engine::FunctionTemperatures>(std::shared_ptr<const void>(spec), &spec_temperature, hours);
}

DesignResult run_design(const DesignProject& p, const DesignRunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  DesignResult result;
  const auto& layers = p.layers;
  const std::size_t n = layers.size();
  const auto& tr = p.traffic;
  const auto& set = p.numerics.settings;
  const bool exact = options.exact || p.numerics.exact;
  std::size_t A = 0;
  while (A < n && is_asphalt(layers[A])) ++A;
  const auto temps = options.temperatures ? options.temperatures : precompute_temperatures(p);

  // ---- Geometry and the evaluation stations each distress model registers.
  std::vector<double> h(n), top(n);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = layers[i].spec.thickness_m;
    top[i] = p.depth_of_top_m(i);
  }
  const double asphalt_thickness = top[A - 1] + h[A - 1];
  std::vector<engine::StrainStation> stations;
  std::vector<std::size_t> fatigue_station(A);
  for (std::size_t a = 0; a < A; ++a) {  // fatigue: bottom of each asphalt layer
    fatigue_station[a] = stations.size();
    stations.push_back({top[a] + h[a], int(a) + 1, engine::StrainComponent::max_principal});
  }
  std::vector<Sublayer> sublayers;  // asphalt rutting: sublayer mid-depths
  {
    std::vector<double> th(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(A));
    for (const auto& sl : materials::asphalt_sublayers(th)) {
      if (!layers[sl.layer].asphalt_rutting) continue;
      Sublayer s;
      s.layer = sl.layer;
      s.thickness_m = sl.thickness_m;
      s.z_mid_m = sl.mid_depth_m();
      s.kz = materials::mepdg_kz(s.z_mid_m, asphalt_thickness, layers[sl.layer].asphalt_rutting->constants);
      if (!(s.kz > 0.0)) continue;  // k_z clamped to 0 near the surface: the sublayer does not rut
      s.station = stations.size();
      stations.push_back({s.z_mid_m, int(sl.layer) + 1, engine::StrainComponent::vertical_compression});
      sublayers.push_back(s);
    }
  }
  std::vector<UnboundRut> unbound_ruts;  // unbound rutting: mid-depth, or subgrade top and 6 in below
  for (std::size_t i = A; i < n; ++i) {
    if (!layers[i].unbound_rutting) continue;
    UnboundRut u;
    u.layer = i;
    u.subgrade = layers[i].unbound_rutting->kind == materials::UnboundRutKind::subgrade;
    u.station_top = stations.size();
    if (u.subgrade) {
      stations.push_back({top[i], int(i) + 1, engine::StrainComponent::vertical_compression});
      u.station_second = stations.size();
      const double z2 = top[i] + layers[i].unbound_rutting->constants.subgrade_second_depth_m;
      const bool inside = i + 1 == n || z2 < top[i] + h[i];
      stations.push_back({z2, inside ? int(i) + 1 : 0, engine::StrainComponent::vertical_compression});
    } else {
      stations.push_back({top[i] + 0.5 * h[i], int(i) + 1, engine::StrainComponent::vertical_compression});
    }
    unbound_ruts.push_back(u);
  }

  // ---- Loads: tyre load of every bracket; reference tyre loads (every distinct one when exact).
  const std::size_t G = tr.groups.size();
  std::vector<engine::GroupGeometry> geometry;
  for (const auto& g : tr.groups) geometry.push_back(group_geometry(g, tr.geometry));
  const auto wander = p.wander_override.empty() ? traffic::wander_points(tr.wander) : p.wander_override;
  const std::size_t W = wander.size();
  std::vector<double> offsets;
  for (const auto& w : wander) offsets.push_back(w.offset_m);
  std::set<double> distinct;
  std::vector<std::vector<double>> tyre_load(G);
  for (std::size_t g = 0; g < G; ++g)
    for (const auto& b : tr.groups[g].brackets) {
      tyre_load[g].push_back(tyre_load_N(tr.groups[g], b.load_N));
      distinct.insert(tyre_load[g].back());
    }
  std::size_t K = static_cast<std::size_t>(p.numerics.reference_loads);
  if (K == 0) {  // auto: neighbours at most kMaxReferenceLoadRatio apart, at least 5 (the accuracy measured on narrower spectra)
    const double span = std::log(*distinct.rbegin() / *distinct.begin());
    K = std::clamp<std::size_t>(1 + static_cast<std::size_t>(std::min(1e6, std::ceil(span / std::log(kMaxReferenceLoadRatio) - 1e-12))), 5,
                                kMaxAutoReferenceLoads);
  }
  std::vector<double> refs;
  if (exact || distinct.size() <= K) {
    refs.assign(distinct.begin(), distinct.end());
  } else {
    const double lo = std::log(*distinct.begin()), hi = std::log(*distinct.rbegin());
    for (std::size_t k = 0; k < K; ++k) refs.push_back(std::exp(lo + (hi - lo) * double(k) / double(K - 1)));
    refs.front() = *distinct.begin();
    refs.back() = *distinct.rbegin();
  }
  const std::size_t R = refs.size();
  result.reference_loads = R;
  engine::BracketStrains brackets(refs, tyre_load);
  // Per group: the brackets' shares, and per output column (wander × application) the wander weight.
  std::vector<Eigen::VectorXd> share(G), column_weight(G);
  std::vector<double> pass_weight(G);  // Σ shares × Σ column weights: a group pass's repetitions
  for (std::size_t g = 0; g < G; ++g) {
    const auto& br = tr.groups[g].brackets;
    share[g].resize(static_cast<Eigen::Index>(br.size()));
    for (std::size_t b = 0; b < br.size(); ++b) share[g][static_cast<Eigen::Index>(b)] = br[b].share;
    const std::size_t apps = geometry[g].application_x_m.size();
    column_weight[g].resize(static_cast<Eigen::Index>(W * apps));
    for (std::size_t w = 0; w < W; ++w)
      for (std::size_t ap = 0; ap < apps; ++ap) column_weight[g][static_cast<Eigen::Index>(w * apps + ap)] = wander[w].weight;
    pass_weight[g] = share[g].sum() * column_weight[g].sum();
  }
  // x = e^x elementwise (core/fast_math: several times faster than Eigen's exp here).
  const auto exp_of = [](Eigen::ArrayXXd& x) -> const Eigen::ArrayXXd& {
    exp_in_place(x.data(), static_cast<std::size_t>(x.size()));
    return x;
  };
  // Σ_b share_b·Σ_c weight_c·X(b, c), and the largest X of the brackets with a positive share.
  // (X any array expression of brackets × outputs: evaluated coefficient by coefficient.)
  const auto weighted_sum = [&](std::size_t g, const auto& X) {
    const Eigen::VectorXd& sh = share[g];
    const Eigen::VectorXd& w = column_weight[g];
    double total = 0.0;
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      double s = 0.0;
      for (Eigen::Index b = 0; b < X.rows(); ++b) s += sh[b] * X(b, c);
      total += w[c] * s;
    }
    return total;
  };
  const auto largest = [&](std::size_t g, const auto& X) {
    double m = -std::numeric_limits<double>::infinity();
    for (Eigen::Index b = 0; b < X.rows(); ++b)
      if (share[g][b] > 0.0) m = std::max(m, X.row(b).maxCoeff());
    return m;
  };

  // ---- Traffic volume and the periods' shares of each group's daily passes.
  const std::int64_t life_days = p.life_days();
  double daily0 = 0.0;
  try {
    daily0 = tr.resolved_first_year_daily_trucks(double(life_days) / 365.0);
  } catch (const std::invalid_argument& e) {
    throw InputError("/traffic/volume", e.what());
  }
  const auto& periods = p.time.periods;
  std::vector<std::vector<double>> passes(periods.size(), std::vector<double>(G));  // per truck of the day
  std::vector<double> period_truck_share(periods.size());
  for (std::size_t q = 0; q < periods.size(); ++q) {
    const double s0 = periods[q].start_hour, s1 = std::fmod(periods[q].start_hour + periods[q].hours, 24.0);
    const bool whole_day = periods[q].hours == 24;
    period_truck_share[q] = whole_day ? 1.0 : tr.share_in_window(s0, s1);
    for (std::size_t g = 0; g < G; ++g)
      passes[q][g] = tr.groups[g].per_truck * (whole_day ? 1.0 : tr.share_in_window(s0, s1, g));
  }
  std::vector<std::vector<double>> esal_pass(G);
  for (std::size_t g = 0; g < G; ++g)
    for (const auto& b : tr.groups[g].brackets) esal_pass[g].push_back(traffic::esal_per_group_pass(tr.groups[g].type, b.load_N, tr.esal));

  const auto structure_of = [&](const std::vector<double>& E_MPa, const std::vector<double>& k) {
    response::Structure st;
    for (std::size_t i = 0; i < n; ++i) {
      response::Layer L;
      L.thickness_m = i + 1 == n ? response::kHalfSpace : h[i];
      L.modulus_Pa = E_MPa[i] * 1e6;
      L.poisson = layers[i].spec.poisson;
      if (i + 1 < n) {
        if (layers[i].spec.interface_below.kind == materials::InterfaceKind::bonded || k[i] >= set.full_bond_Pa_per_m)
          L.interface_below = response::Interface::bonded();
        else if (k[i] <= 0.0)
          L.interface_below = response::Interface::frictionless();
        else
          L.interface_below = response::Interface::shear_spring(k[i]);
      }
      st.layers.push_back(L);
    }
    return st;
  };

  // ---- The first year at one third of each asphalt layer: its mean (aging's driving
  // temperature) and its coldest hour (the responders' layout, below).
  std::vector<double> z_third(A), first_year_mean(A), first_year_min(A);
  for (std::size_t a = 0; a < A; ++a) {
    z_third[a] = materials::layer_evaluation_depth_m(top[a], h[a]);
    const auto year = temps->first_year(z_third[a]);
    first_year_mean[a] = year.mean_C;
    first_year_min[a] = year.coldest_C;
  }
  // ---- Aging laws.
  std::vector<materials::AgingLaw> aging(A);
  for (std::size_t a = 0; a < A; ++a) {
    if (p.aging.model == materials::AgingModelKind::none) continue;
    double drive = p.aging.driving_temperature_C;
    if (p.aging.driving == materials::AgingDrivingTemperature::layer_mean) {
      drive = first_year_mean[a];
    } else if (p.aging.driving == materials::AgingDrivingTemperature::air_mean) {
      throw InputError("/distress/aging/driving_temperature", "\"air_mean\" needs the climate model's weather; give \"layer_mean\" or a temperature");
    }
    try {
      aging[a] = materials::AgingLaw(p.aging, layers[a].spec.asphalt.master_curve, drive);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("/layers/{}/material", a), std::string("aging: ") + e.what());
    }
  }

  // ---- Response models, one per reference tyre load. The response engine lays a model's
  // wavenumber grid out again when a structure is much stiffer than its layout (equivalent depth
  // 25 % deeper), so the models are laid out on the stiffest asphalt the run can see: the master
  // curve at the coldest hour of the first year at one third of the layer, aged to the end of the
  // life, undamaged (unbound moduli and interfaces of the first period).
  std::vector<std::unique_ptr<engine::GroupResponder>> responders;
  std::vector<double> E_stiff(A);
  for (std::size_t a = 0; a < A; ++a) {
    const double aged = aging[a].active() ? aging[a].factor(materials::age_months_from_days(double(life_days))) : 1.0;
    const double lt = materials::pavement_loading_time_s(z_third[a], tr.speed_m_per_s);
    E_stiff[a] = layers[a].modulus_factor * aged * layers[a].spec.asphalt.master_curve.modulus_MPa(first_year_min[a], lt, 0.0);
  }

  // ---- Committed state: each distress model's part.
  struct State {
    std::vector<double> damage;   // fatigue, per layer
    std::vector<double> eps_p;    // asphalt rutting, per sublayer
    std::vector<double> delta_m;  // unbound rutting, per model
    double trucks = 0.0, esal = 0.0;
  };
  State committed;
  committed.damage.assign(n, 0.0);
  committed.eps_p.assign(sublayers.size(), 0.0);
  committed.delta_m.assign(unbound_ruts.size(), 0.0);

  const std::size_t NI = p.increments();
  // Temperature classes per period: 0 = the middle day; "increment_mean" = one class of all the
  // days; C ≥ 2 classes; −1 classes of days_per_class days.
  const int n_classes = p.time.days_per_class > 0 ? -1
                        : p.time.temperature_classes > 0 ? p.time.temperature_classes
                                                         : (p.time.increment_mean_temperatures ? 1 : 0);
  if (n_classes == 0 && p.time.increment_days > kLongestSampledIncrementDays)
    result.warnings.push_back(fmt::format(
        "each increment of {} days takes the temperatures of its middle day only, so the seasons are sampled {} days apart; "
        "use increments of at most {} days or \"period_temperatures\" that read every day (docs/design-simulation.md \"Time\")",
        p.time.increment_days, p.time.increment_days, kLongestSampledIncrementDays));
  const std::int64_t start_day = days_from_civil(p.time.start);
  std::vector<std::vector<double>> strains(R);
  std::vector<response::Structure> ref_structure(R);
  // The loops of a period on threads (DesignRunOptions::threads): the reference solves, then the
  // axle groups; every task writes its own outputs, so the run does not depend on the count.
  // (At most one thread per core: the team's workers spin between loops.)
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  TaskTeam team(options.threads == 0 ? cores : std::min(options.threads, cores));
  std::vector<std::size_t> group_order(G);  // groups with the most outputs first
  for (std::size_t g = 0; g < G; ++g) group_order[g] = g;
  std::stable_sort(group_order.begin(), group_order.end(), [&](std::size_t x, std::size_t y) {
    return column_weight[x].size() > column_weight[y].size();
  });
  struct GroupTerms {  // one group's terms of the period's distress sums
    std::vector<double> fatigue, fatigue_critical;                 // per asphalt layer
    std::vector<double> rut;                                       // per sublayer
    std::vector<double> unbound_critical, unbound_top, unbound_second;  // per unbound rutting model
    Eigen::ArrayXXd scratch;                                       // brackets × outputs
  };
  // The distress laws' constants in log strain (per asphalt layer, per sublayer).
  const double log_strain_floor = std::log(set.strain_floor_microstrain), log_rut_ref = std::log(kRutReferenceStrain * 1e6);
  std::vector<double> log_fatigue_ref(A), rut_inv_k(sublayers.size());
  for (std::size_t a = 0; a < A; ++a) log_fatigue_ref[a] = std::log(layers[a].spec.asphalt.fatigue.strain_ref_microstrain);
  for (std::size_t j = 0; j < sublayers.size(); ++j)
    rut_inv_k[j] = 1.0 / materials::mepdg_asphalt_exponent(*layers[sublayers[j].layer].asphalt_rutting);
  std::vector<GroupTerms> terms(G);
  for (auto& t : terms) {
    t.fatigue.assign(A, 0.0);
    t.fatigue_critical.assign(A, 0.0);
    t.rut.assign(sublayers.size(), 0.0);
    t.unbound_critical.assign(unbound_ruts.size(), 0.0);
    t.unbound_top.assign(unbound_ruts.size(), 0.0);
    t.unbound_second.assign(unbound_ruts.size(), 0.0);
  }
  std::vector<double> E(n), Ei(n), T(n), k(n - 1), bond(n - 1), T_sub(sublayers.size());
  // Per asphalt layer: log10 of its loading time and of the binder viscosity at the master curve's
  // reference temperature (the moduli of every class from the same bits as modulus_MPa).
  std::vector<double> log10_lt(A), log10_eta_ref(A);
  for (std::size_t a = 0; a < A; ++a) {
    const auto& mc = layers[a].spec.asphalt.master_curve;
    log10_lt[a] = std::log10(materials::pavement_loading_time_s(z_third[a], tr.speed_m_per_s));
    log10_eta_ref[a] = materials::log10_viscosity_cP(mc.A, mc.VTS, mc.reference_temperature_C);
  }
  // Tseng–Lytton coefficients of the layers with a given water content (the others' follow the modulus).
  std::vector<materials::TsengLyttonCoefficients> tl_fixed(unbound_ruts.size());
  for (std::size_t j = 0; j < unbound_ruts.size(); ++j) {
    const auto& law = *layers[unbound_ruts[j].layer].unbound_rutting;
    if (!law.water_content_percent) continue;
    try {
      tl_fixed[j] = materials::tseng_lytton_coefficients(law, 0.0);
    } catch (const std::domain_error& e) {  // the water content is checked on reading: the constants
      throw InputError(fmt::format("/layers/{}/rutting", unbound_ruts[j].layer), e.what());
    }
  }
  // The depths of a class's temperatures (one third of each asphalt layer, then the sublayers)
  // and the run hour of period q's hour j on day dd.
  std::vector<double> class_depths(z_third), class_sums, class_seasonal;
  for (const auto& sl : sublayers) class_depths.push_back(sl.z_mid_m);
  const auto checked_hour = [&](std::size_t qq, std::int64_t dd, int j) {
    const std::int64_t hr = period_run_hour(p, qq, dd, j);
    if (hr >= temps->hours())
      throw InputError("/temperature", fmt::format("the temperatures end at hour {}, the run needs hour {}", temps->hours() - 1, hr));
    return hr;
  };
  // Each day's sums over each period's hours at the class depths, [(day·periods + q)·depths + k],
  // for the days the run reads (every day, or each increment's middle day), read from the source
  // once (a Monte Carlo's shared history is large: its rows are read once, not once per rank and
  // class); a class adds its days' sums.
  const std::size_t n_periods = p.time.periods.size(), n_depths = class_depths.size();
  std::vector<double> day_sums(std::size_t(p.life_days()) * n_periods * n_depths, 0.0);
  const auto day_sum = [&](std::int64_t dd, std::size_t qq) { return &day_sums[(std::size_t(dd) * n_periods + qq) * n_depths]; };
  std::vector<std::int64_t> hours;
  for (std::size_t inc = 0; inc < p.increments(); ++inc) {
    const auto [first, last] = days_read(p, inc);
    for (std::int64_t dd = first; dd < last; ++dd)
      for (std::size_t qq = 0; qq < n_periods; ++qq) {
        hours.clear();
        for (int j = 0; j < p.time.periods[qq].hours; ++j) hours.push_back(checked_hour(qq, dd, j));
        temps->add_sums(hours.data(), hours.size(), class_depths.data(), n_depths, day_sum(dd, qq));
      }
  }
  const double inf = std::numeric_limits<double>::infinity();

  // ---- The steps on the engine's driver: step = increment (its representative day), substep =
  // period of the day; the driver commits each increment and shows it to the recorders.
  struct Record {
    IncrementRecord increment;
    std::vector<PeriodRecord> periods;
  };
  struct Increment {  // the increment being computed (set by begin)
    std::int64_t d0 = 0, d1 = 0, mid = 0;
    Date mid_date;
    int doy = 0;
    double age_months = 0.0, trucks = 0.0;
    double esal0 = 0.0;            // the cumulative ESAL at the increment's start
    std::vector<double> seasonal;  // per layer: the seasonal factor of the representative day (unbound layers)
  } cur;
  // Per load (the 40 kN dual wheel, then 2 × each reference tyre load) and unbound layer: (P/P_ref)^n.
  std::vector<std::vector<double>> load_factor(R + 1, std::vector<double>(n, 1.0));
  for (std::size_t k = 0; k <= R; ++k)
    for (std::size_t i = A; i < n; ++i)
      load_factor[k][i] = materials::unbound_load_factor(layers[i].spec.unbound, k == 0 ? 40e3 : 2.0 * refs[k - 1]);
  const auto period_where = [&](std::int64_t inc, int per) {
    return fmt::format("increment {} ({}), period {}", inc + 1, format_date(cur.mid_date), per + 1);
  };
  engine::Steps<State, Record> steps;
  steps.count = static_cast<std::int64_t>(NI);
  steps.substeps = [&](std::int64_t) { return static_cast<int>(periods.size()); };
  steps.where = [&](const engine::Location& loc) {
    return loc.substep >= 0 ? period_where(loc.step, loc.substep)
                            : fmt::format("increment {} ({})", loc.step + 1, format_date(cur.mid_date));
  };
  steps.begin = [&](std::int64_t inc, const State& start, Record& r) {
    cur.esal0 = start.esal;
    cur.d0 = inc * p.time.increment_days;
    cur.d1 = std::min<std::int64_t>(cur.d0 + p.time.increment_days, life_days);
    cur.mid = cur.d0 + (cur.d1 - cur.d0) / 2;  // the representative (middle) day
    cur.mid_date = civil_from_days(start_day + cur.mid);
    cur.doy = day_of_year(cur.mid_date);
    cur.age_months = materials::age_months_from_days(double(cur.mid) + 0.5);
    cur.seasonal.assign(n, 1.0);
    for (std::size_t i = A; i < n; ++i) cur.seasonal[i] = materials::seasonal_factor(layers[i].seasonal, cur.doy);
    cur.trucks = tr.trucks_between(double(cur.d0) / 365.0, double(cur.d1) / 365.0, daily0);
    auto& rec = r.increment;
    rec.increment = static_cast<std::size_t>(inc) + 1;
    rec.E_min_MPa.assign(n, inf);
    rec.E_max_MPa.assign(n, -inf);
    rec.aging_factor.assign(n, 1.0);
    for (std::size_t a = 0; a < A; ++a) rec.aging_factor[a] = aging[a].active() ? aging[a].factor(cur.age_months) : 1.0;
  };
  // One period of the increment: its temperature classes in turn (one class: the representative
  // day, or every day of the increment), each from the state at its start.
  steps.advance = [&](std::int64_t inc_, int per_, State& trial, Record& r) {
    const auto inc = static_cast<std::size_t>(inc_);
    const auto per = static_cast<std::size_t>(per_);
    auto& rec = r.increment;
    const std::int64_t d0 = cur.d0, d1 = cur.d1, mid = cur.mid;
    const double inc_trucks = cur.trucks;
    const auto& q = periods[per];
    // The classes' days, each class in day order: the representative day; every day of the
    // increment; or the days ranked by the period's mean temperature at one third of the top
    // asphalt layer (ties by day) and cut into C runs of ⌊c·N/C⌋ … ⌊(c+1)·N/C⌋ − 1, coldest first.
    std::vector<std::vector<std::int64_t>> class_days;
    if (n_classes == 0) {
      class_days.push_back({mid});
    } else {
      std::vector<std::int64_t> days;
      for (std::int64_t dd = d0; dd < d1; ++dd) days.push_back(dd);
      if (n_classes == 1) {
        class_days.push_back(days);
      } else {
        const std::size_t N = days.size();
        const std::size_t C = n_classes > 0 ? std::min(static_cast<std::size_t>(n_classes), N)
                                            : (N + static_cast<std::size_t>(p.time.days_per_class) - 1) / static_cast<std::size_t>(p.time.days_per_class);
        std::vector<double> t_ref(N);
        for (std::size_t i = 0; i < N; ++i) t_ref[i] = day_sum(days[i], per)[0] / double(q.hours);
        std::vector<std::size_t> order(N);
        for (std::size_t i = 0; i < N; ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t_ref[a] < t_ref[b] || (t_ref[a] == t_ref[b] && a < b); });
        for (std::size_t c = 0; c < C; ++c) {
          std::vector<std::int64_t> cd;
          for (std::size_t i = c * N / C; i < (c + 1) * N / C; ++i) cd.push_back(days[order[i]]);
          std::sort(cd.begin(), cd.end());
          class_days.push_back(std::move(cd));
        }
      }
    }
    const double days_total = n_classes == 0 ? 1.0 : double(d1 - d0);
    // The period's record: damage and rut increments summed over the classes; temperatures,
    // moduli and critical strains their traffic-weighted means (weights = the classes' days).
    PeriodRecord prec;
    prec.increment = inc + 1;
    prec.period = per + 1;
    prec.trucks = inc_trucks * period_truck_share[per];
    prec.temperature_C.assign(n, 0.0);
    prec.modulus_MPa.assign(n, 0.0);
    prec.critical_microstrain.assign(n, std::vector<double>(G, 0.0));
    prec.damage_increment.assign(n, 0.0);
    prec.rut_increment_m.assign(n, 0.0);
    double f_sum = 0.0;
    PeriodRecord cp;  // a class (reused: its vectors keep their storage)
    std::vector<double> E_unbound_40;
    for (std::size_t c = 0; c < class_days.size(); ++c) {
      const auto& cdays = class_days[c];
      const double wc = n_classes == 0 ? 1.0 : double(cdays.size()) / days_total;  // the class's share of the period's traffic
      const auto where = [&](const std::string& what) {
        return period_where(inc_, per_) + (class_days.size() > 1 ? fmt::format(", temperature class {}", c + 1) : std::string()) + ": " + what;
      };
      // The period's mean temperatures over the class's days at the class depths.
      class_sums.assign(n_depths, 0.0);
      for (const std::int64_t dd : cdays)
        for (std::size_t kk = 0; kk < n_depths; ++kk) class_sums[kk] += day_sum(dd, per)[kk];
      const double class_hours_n = double(q.hours * static_cast<std::int64_t>(cdays.size()));
      const State& s = trial;  // the state at the start of the class (an alias: each quantity is read before the trial takes its new value)
      cp.temperature_C.assign(n, kNaN);
      // Asphalt moduli: master curve at the period temperature and loading time, damage, aging.
      for (std::size_t a = 0; a < A; ++a) {
        T[a] = class_sums[a] / class_hours_n;
        const double f = layers[a].modulus_factor * rec.aging_factor[a];
        double intact = 0.0, damaged = 0.0;
        layers[a].spec.asphalt.master_curve.moduli_MPa(T[a], log10_lt[a], log10_eta_ref[a], s.damage[a], intact, damaged);
        Ei[a] = f * intact;
        E[a] = f * damaged;
        cp.temperature_C[a] = T[a];
      }
      for (std::size_t j = 0; j < sublayers.size(); ++j) T_sub[j] = class_sums[A + j] / class_hours_n;
      const double day_trucks = inc_trucks * wc;  // the class's trucks of the increment; the period takes its shares
      double esal = 0.0;  // the class's ESAL (traffic does not depend on the state)
      for (std::size_t g = 0; g < G; ++g)
        for (std::size_t b = 0; b < tr.groups[g].brackets.size(); ++b)
          esal += day_trucks * passes[per][g] * tr.groups[g].brackets[b].share * esal_pass[g][b];
      // A class of days_per_class sits at its days' mean day: the seasonal factors of that day and
      // the interfaces at the cumulative ESAL there (in time, not in the order the classes run).
      double esal_k = p.numerics.interface_esal_at_middle ? s.esal + 0.5 * esal : s.esal;
      class_seasonal = cur.seasonal;
      if (n_classes < 0) {
        double m = 0.0;
        for (const std::int64_t dd : cdays) m += double(dd);
        const double t = m / double(cdays.size()) + 0.5;  // days from the start of the life
        const int doy = day_of_year(civil_from_days(start_day + static_cast<std::int64_t>(t)));
        for (std::size_t i = A; i < n; ++i) class_seasonal[i] = materials::seasonal_factor(layers[i].seasonal, doy);
        esal_k = cur.esal0 + tr.trucks_between(double(d0) / 365.0, t / 365.0, daily0) * tr.esal_per_truck();
      }
      for (std::size_t i = 0; i + 1 < n; ++i) {
        k[i] = materials::interface_k(layers[i].spec.interface_below, esal_k);
        bond[i] = materials::bond_degree(k[i], set.full_slip_Pa_per_m, set.full_bond_Pa_per_m);
      }
      // A computed modulus outside the materials' range (core/ranges.hpp) stops the run.
      const auto modulus_failure = [&](std::size_t i, double E_MPa) {
        return engine::StepFailure(
            fmt::format("the modulus of layer \"{}\" is {:.6g} MPa; it must be {}", layers[i].spec.name, E_MPa, kModulusRange_Pa.text));
      };
      // Unbound moduli top down at dual-wheel load P (= 2 × tyre load: load_factor[k] of load k,
      // the 40 kN reference and the reference loads) × the seasonal factor.
      const auto unbound_into = [&](std::vector<double>& Ev, std::size_t load) {
        for (std::size_t i = A; i < n; ++i) {
          const double S = materials::bending_stiffness_Nmm(h, Ev, bond, i);
          Ev[i] = materials::unbound_modulus_MPa_at(layers[i].spec.unbound, S, load_factor[load][i]) * class_seasonal[i];
          if (!kModulusRange_Pa.contains(Ev[i] * 1e6)) throw modulus_failure(i, Ev[i]);
        }
      };
      const auto unbound = [&](std::size_t load) {
        unbound_into(E, load);
        for (std::size_t i = A; i < n; ++i) Ei[i] = E[i];
      };
      unbound(0);
      cp.modulus_MPa = E;
      for (std::size_t i = 0; i < n; ++i) {
        if (!kModulusRange_Pa.contains(E[i] * 1e6)) throw modulus_failure(i, E[i]);
        rec.E_min_MPa[i] = std::min(rec.E_min_MPa[i], E[i]);
        rec.E_max_MPa[i] = std::max(rec.E_max_MPa[i], E[i]);
      }
      E_unbound_40 = E;
      // The reference structures (unbound moduli at each reference load), solved on the team.
      for (std::size_t r = 0; r < R; ++r) {
        unbound(r + 1);
        ref_structure[r] = structure_of(E, k);
      }
      if (responders.empty()) {
        // Laid out on the stiffest asphalt of the run (see E_stiff), so that a colder period
        // later does not lay the wavenumber grid out again.
        std::vector<response::Structure> layout(R);
        for (std::size_t r = 0; r < R; ++r) {
          std::vector<double> El = E;
          for (std::size_t a = 0; a < A; ++a) El[a] = std::max(E[a], E_stiff[a]);
          unbound_into(El, r + 1);
          layout[r] = structure_of(El, k);
        }
        responders.resize(R);
        SharedGrids* shared = options.grids.get();
        const bool given = shared && shared->reference_depth_m.size() == R;
        try {
          team.run(R, [&](std::size_t r) {
            response::SolverOptions so;
            so.kernel_order = p.numerics.kernel_order;
            so.relative_tolerance = kDesignRelativeTolerance;
            if (shared) so.radial_weight_cache = shared->weights;
            if (given) so.reference_depth_m = shared->reference_depth_m[r];
            responders[r] = std::make_unique<engine::GroupResponder>(layout[r], stations, geometry, offsets, refs[r],
                                                                     tr.geometry.tyre_pressure_Pa, so);
          });
        } catch (const engine::StationError& e) {  // the layer whose evaluation point it is (its depth; the engine says why)
          responders.clear();
          const auto& st = stations[e.station()];
          const std::size_t li = static_cast<std::size_t>(std::max(st.layer, 1) - 1);
          throw InputError(fmt::format("/layers/{}", li),
                           fmt::format("in the strain model of the design run, computed from the project: the evaluation "
                                       "point of layer \"{}\" at depth {:.6g} m: {}",
                                       layers[li].spec.name, st.z_m, e.message()));
        } catch (const InputError& e) {
          responders.clear();
          throw InputError(e.where(), std::string("in the strain model of the design run, computed from the project: ") + e.message());
        }
        if (shared && shared->reference_depth_m.empty())
          for (const auto& g : responders) shared->reference_depth_m.push_back(g->reference_depth_m());
      }
      try {
        // Whole solves on the threads, as many as divide evenly among them; each of the others
        // in parts (its wavenumber nodes alongside the whole solves, then its stations).
        const std::size_t parts = team.size(), whole = R - R % parts, split = R - whole;
        for (std::size_t r = whole; r < R; ++r) responders[r]->begin(ref_structure[r], strains[r]);
        team.run(whole + split * parts, [&](std::size_t t) {
          if (t < whole) responders[t]->solve(ref_structure[t], strains[t]);
          else responders[whole + (t - whole) / parts]->nodes((t - whole) % parts, parts);
        });
        if (split > 0)
          team.run(split * parts, [&](std::size_t t) { responders[whole + t / parts]->stations(t % parts, parts, strains[whole + t / parts]); });
      } catch (const InputError& e) {
        throw InputError(e.where(), where(std::string("the structure computed from the project: ") + e.message()));
      }
      result.solves += R;
      cp.critical_microstrain.assign(n, std::vector<double>(G, kNaN));
      cp.damage_increment.assign(n, 0.0);
      cp.rut_increment_m.assign(n, 0.0);

      // Each group's brackets and its terms of the distress sums (on the team, groups with the
      // most outputs first); the sums below add the groups in their order.
      std::vector<std::size_t> fatigue_from(A);  // each asphalt layer: the bottom of its bonded asphalt group
      for (std::size_t a = 0; a < A; ++a) {
        std::size_t gb = a;
        while (gb + 1 < A && !(k[gb] < set.slipped_below_Pa_per_m)) ++gb;
        fatigue_from[a] = gb;
      }
      std::vector<double> group_passes(G);  // the class's passes of each group
      for (std::size_t g = 0; g < G; ++g) group_passes[g] = day_trucks * passes[per][g];
      brackets.prepare(strains, *responders[0]);
      team.run(G, [&](std::size_t task) {
        const std::size_t g = group_order[task];
        brackets.update_group(g);
        if (!(group_passes[g] > 0.0)) return;
        auto& t = terms[g];
        Eigen::ArrayXXd& x = t.scratch;  // reused: no allocation once sized
        // Fatigue (time hardening): the loads as equivalent loads at the reference strain (MNp ∝ ε^β).
        for (std::size_t a = 0; a < A; ++a) {
          const auto le = brackets.log_strain(fatigue_station[fatigue_from[a]], g).max(log_strain_floor);
          x = -layers[a].spec.asphalt.fatigue.beta * (le - log_fatigue_ref[a]);
          t.fatigue[a] = weighted_sum(g, exp_of(x));
          t.fatigue_critical[a] = std::exp(largest(g, le));
        }
        // Asphalt rutting (MEPDG, strain hardening): ε_p^(1/k) is additive over loads, so the
        // loads are equivalent repetitions at the reference strain.
        for (std::size_t j = 0; j < sublayers.size(); ++j) {
          const auto le = brackets.log_strain(sublayers[j].station, g);
          x = rut_inv_k[j] * (le - log_rut_ref);
          t.rut[j] = weighted_sum(g, (le > -inf).select(exp_of(x), 0.0));
        }
        // Unbound rutting: the repetition-weighted resilient strains.
        for (std::size_t j = 0; j < unbound_ruts.size(); ++j) {
          const auto& u = unbound_ruts[j];
          brackets.strain(u.station_top, g, x);
          t.unbound_critical[j] = largest(g, x);
          t.unbound_top[j] = weighted_sum(g, x.max(0.0));
          if (u.subgrade) {
            brackets.strain(u.station_second, g, x);
            t.unbound_second[j] = weighted_sum(g, x.max(0.0));
          }
        }
      });

      for (std::size_t a = 0; a < A; ++a) {
        const auto& fat = layers[a].spec.asphalt.fatigue;
        double dMN_eq = 0.0;
        for (std::size_t g = 0; g < G; ++g) {
          const double passes_g = group_passes[g] * 1e-6;  // million passes of the group
          if (!(passes_g > 0.0)) {
            cp.critical_microstrain[a][g] = 0.0;
            continue;
          }
          dMN_eq += passes_g * terms[g].fatigue[a];
          cp.critical_microstrain[a][g] = terms[g].fatigue_critical[a];
        }
        const double w1 = materials::damage_after_block(fat, s.damage[a], dMN_eq, fat.strain_ref_microstrain, E[a], Ei[a], T[a],
                                                        p.shift_factor, set.max_damage);
        cp.damage_increment[a] = w1 - s.damage[a];
        trial.damage[a] = w1;
      }
      for (std::size_t j = 0; j < sublayers.size(); ++j) {
        const auto& sl = sublayers[j];
        const auto& law = *layers[sl.layer].asphalt_rutting;
        double N_eq = 0.0;
        for (std::size_t g = 0; g < G; ++g) {
          const double passes_g = group_passes[g];
          if (!(passes_g > 0.0)) continue;
          N_eq += passes_g * terms[g].rut[j];
        }
        const double e1 = materials::mepdg_asphalt_plastic_strain_after(law, sl.kz, kRutReferenceStrain, T_sub[j], s.eps_p[j], N_eq);
        cp.rut_increment_m[sl.layer] += (e1 - s.eps_p[j]) * sl.thickness_m;  // before the trial (= s) takes e1
        trial.eps_p[j] = e1;
      }
      // Unbound rutting (Tseng–Lytton, strain hardening): the period's loads as one block at their
      // repetition-weighted mean resilient strain.
      for (std::size_t j = 0; j < unbound_ruts.size(); ++j) {
        const auto& u = unbound_ruts[j];
        const auto& law = *layers[u.layer].unbound_rutting;
        double nsum = 0.0, e_top = 0.0, e_2 = 0.0;
        for (std::size_t g = 0; g < G; ++g) {
          const double passes_g = group_passes[g];
          if (!(passes_g > 0.0)) {
            cp.critical_microstrain[u.layer][g] = 0.0;  // as the asphalt layers': no pass, no strain
            continue;
          }
          cp.critical_microstrain[u.layer][g] = terms[g].unbound_critical[j];
          e_top += passes_g * terms[g].unbound_top[j] * 1e-6;
          if (u.subgrade) e_2 += passes_g * terms[g].unbound_second[j] * 1e-6;
          nsum += passes_g * pass_weight[g];
        }
        if (!(nsum > 0.0)) continue;
        materials::TsengLyttonCoefficients coef;
        try {
          coef = law.water_content_percent ? tl_fixed[j] : materials::tseng_lytton_coefficients(law, E_unbound_40[u.layer] * 1e6);
        } catch (const std::domain_error& e) {
          throw engine::StepFailure(fmt::format("the rutting of layer \"{}\": {}", layers[u.layer].spec.name, e.what()));
        }
        const double asym = u.subgrade ? materials::subgrade_rut_asymptote_m(law, coef, e_top / nsum, e_2 / nsum)
                                       : materials::granular_rut_asymptote_m(law, coef, e_top / nsum, h[u.layer]);
        const double d1 = materials::tseng_lytton_rut_after(asym, coef, s.delta_m[j], nsum);  // NaN/inf: the class's check below
        cp.rut_increment_m[u.layer] += d1 - s.delta_m[j];
        trial.delta_m[j] = d1;
      }
      trial.esal += esal;
      // Checks; the class's result is the next class's (period's) start.
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(trial.damage[i]) || trial.damage[i] < 0.0)
          throw engine::StepFailure(fmt::format("the damage of layer \"{}\" is {}", layers[i].spec.name, trial.damage[i]));
      for (std::size_t j = 0; j < sublayers.size(); ++j)
        if (!std::isfinite(trial.eps_p[j]))
          throw engine::StepFailure(fmt::format("the permanent strain of layer \"{}\" at depth {} m is {}",
                                                layers[sublayers[j].layer].spec.name, sublayers[j].z_mid_m, trial.eps_p[j]));
      for (std::size_t j = 0; j < unbound_ruts.size(); ++j)
        if (!std::isfinite(trial.delta_m[j]))
          throw engine::StepFailure(fmt::format("the permanent deformation of layer \"{}\" is {}",
                                                layers[unbound_ruts[j].layer].spec.name, trial.delta_m[j]));
      f_sum += wc;
      for (std::size_t i = 0; i < n; ++i) {
        prec.temperature_C[i] += wc * cp.temperature_C[i];
        prec.modulus_MPa[i] += wc * cp.modulus_MPa[i];
        for (std::size_t g = 0; g < G; ++g) prec.critical_microstrain[i][g] += wc * cp.critical_microstrain[i][g];
        prec.damage_increment[i] += cp.damage_increment[i];
        prec.rut_increment_m[i] += cp.rut_increment_m[i];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      prec.temperature_C[i] /= f_sum;
      prec.modulus_MPa[i] /= f_sum;
      for (std::size_t g = 0; g < G; ++g) prec.critical_microstrain[i][g] /= f_sum;
    }
    trial.trucks += prec.trucks;
    if (!std::isfinite(trial.esal) || !std::isfinite(trial.trucks)) throw engine::StepFailure("the traffic is not finite");
    r.periods.push_back(std::move(prec));
  };
  // The committed increment's record: dates and distresses of the state at its end.
  steps.finish = [&](std::int64_t, const State& committed, Record& r) {
    auto& rec = r.increment;
    rec.date = civil_from_days(start_day + cur.d1 - 1);
    rec.age_years = double(cur.d1) / 365.0;
    rec.cumulative_trucks = committed.trucks;
    rec.cumulative_esal = committed.esal;
    rec.damage = committed.damage;
    rec.rut_m.assign(n, 0.0);
    for (std::size_t j = 0; j < sublayers.size(); ++j) rec.rut_m[sublayers[j].layer] += committed.eps_p[j] * sublayers[j].thickness_m;
    for (std::size_t j = 0; j < unbound_ruts.size(); ++j) rec.rut_m[unbound_ruts[j].layer] += committed.delta_m[j];
    rec.rut_total_m = 0.0;
    for (double x : rec.rut_m) rec.rut_total_m += x;
    rec.pwc_percent = materials::pwc_percent(p.cracking, committed.damage[0]);
  };

  // The recorder of the result: committed increments and their periods, and the ages at which
  // cracking and rutting reach their limits (interpolated linearly in age within the increment).
  class ResultRecorder : public engine::StepRecorder<State, Record> {
   public:
    ResultRecorder(DesignResult& result, const DesignProject& p, const std::vector<double>& h)
        : result_(result), p_(p), h_(h), deeper_(h.size(), false) {}
    void committed(std::int64_t, const State&, const Record& r) override {
      const auto& rec = r.increment;
      for (std::size_t i = 0; i < h_.size(); ++i)
        if (!deeper_[i] && std::isfinite(h_[i]) && rec.rut_m[i] > h_[i]) {
          deeper_[i] = true;
          result_.warnings.push_back(fmt::format(
              "the rut of layer \"{}\" ({:.4g} mm) exceeds its thickness ({:.4g} mm) from increment {} (age {:.3g} years): the "
              "rutting law is far outside its range there",
              p_.layers[i].spec.name, rec.rut_m[i] * 1e3, h_[i] * 1e3, rec.increment, rec.age_years));
        }
      const auto crossing = [&](double prev, double now, double limit) {
        const double t = now > prev ? (limit - prev) / (now - prev) : 1.0;
        return age_prev_ + std::clamp(t, 0.0, 1.0) * (rec.age_years - age_prev_);
      };
      if (!fail_crack && rec.pwc_percent >= p_.limits.pwc_percent) fail_crack = crossing(pwc_prev_, rec.pwc_percent, p_.limits.pwc_percent);
      if (!fail_rut && rec.rut_total_m >= p_.limits.rut_m) fail_rut = crossing(rut_prev_, rec.rut_total_m, p_.limits.rut_m);
      age_prev_ = rec.age_years;
      pwc_prev_ = rec.pwc_percent;
      rut_prev_ = rec.rut_total_m;
      result_.periods.insert(result_.periods.end(), r.periods.begin(), r.periods.end());
      result_.increments.push_back(rec);
    }
    std::optional<double> fail_crack, fail_rut;

   private:
    DesignResult& result_;
    const DesignProject& p_;
    const std::vector<double>& h_;  // layer thicknesses, m (the half-space's infinite)
    std::vector<bool> deeper_;      // layers already warned of
    double age_prev_ = 0.0, pwc_prev_ = 0.0, rut_prev_ = 0.0;
  } recorder(result, p, h);

  engine::Progress progress;
  if (options.progress)
    progress = [&](std::int64_t done, std::int64_t total) {
      options.progress(static_cast<std::size_t>(done), static_cast<std::size_t>(total));
    };
  const auto outcome = engine::drive<State, Record>(steps, committed, {&recorder}, progress);
  result.usable = outcome.usable;
  result.message = outcome.message;
  const auto fail_crack = recorder.fail_crack, fail_rut = recorder.fail_rut;
  result.failures.push_back({"cracking", p.limits.pwc_percent, fail_crack});
  result.failures.push_back({"rutting", p.limits.rut_m, fail_rut});
  for (std::size_t i = 0; i < n; ++i) result.temperature_depths_m.push_back(i < A ? z_third[i] : kNaN);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace irme::design
