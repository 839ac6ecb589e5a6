#include "irme/identify/fatigue_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>

#include <ceres/ceres.h>
#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/identify/least_squares.hpp"
#include "irme/materials/time_hardening.hpp"

namespace irme::identify {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where each fatigue parameter sits in the fitted vector (−1: tied or fixed).
// Order: ln A, beta, alpha0, then the freed ones in the order gamma, delta, alpha1.
struct Layout {
  int gamma = -1, delta = -1, alpha1 = -1;
  int size = 3;
};

Layout layout_of(const FatigueFitOptions& o) {
  Layout l;
  if (o.free_gamma) l.gamma = l.size++;
  if (o.free_delta) l.delta = l.size++;
  if (o.free_alpha1) l.alpha1 = l.size++;
  return l;
}

template <class T>
materials::FatigueParameters<T> parameters_from(const T* p, const Layout& l, const FatigueFitOptions& o) {
  using std::exp;
  materials::FatigueParameters<T> f;
  f.A = exp(p[0]);
  f.beta = p[1];
  f.alpha0 = p[2];
  f.gamma = l.gamma >= 0 ? p[l.gamma] : T(0.5) * p[1];
  f.delta = l.delta >= 0 ? p[l.delta] : T(0.0);
  f.alpha1 = l.alpha1 >= 0 ? p[l.alpha1] : T(0.0);
  f.strain_ref_microstrain = o.strain_ref_microstrain;
  f.E_ref_MPa = o.E_ref_MPa;
  return f;
}

materials::FatigueModel model_from(const std::vector<double>& x, const Layout& l, const FatigueFitOptions& o) {
  return materials::fatigue_model(parameters_from(x.data(), l, o));
}

// One beam's prepared data.
struct PreparedBeam {
  materials::BeamTest test;
  materials::BeamCondition condition;
  std::vector<double> cycles;  // used points (ratio ≥ cutoff), ascending
  std::vector<double> ratio;
};

// Residuals of one beam: measured ratio − E(N)/Ei, for all its used points.
template <int N>
struct BeamResidual {
  const PreparedBeam* beam;
  Layout layout;
  FatigueFitOptions options;
  template <class T>
  bool operator()(const T* p, T* residuals) const {
    using std::pow;
    const auto f = parameters_from(p, layout, options);
    const std::size_t m = beam->cycles.size();
    double guess = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const T w = materials::beam_damage_at_cycles(beam->condition, f, beam->test, beam->cycles[i], guess);
      const double ws = materials::scalar_part(w);
      if (!std::isfinite(ws)) return false;  // the model destroys the beam: reject the step
      guess = ws > 0.0 ? ws : 0.0;
      residuals[i] = T(beam->ratio[i]) - pow(T(10.0), T(-beam->condition.span) * w);
    }
    return true;
  }
};

template <int N>
ceres::CostFunction* make_cost(const PreparedBeam* b, const Layout& l, const FatigueFitOptions& o) {
  return new ceres::AutoDiffCostFunction<BeamResidual<N>, ceres::DYNAMIC, N>(new BeamResidual<N>{b, l, o},
                                                                             static_cast<int>(b->cycles.size()));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void FatigueFitOptions::validate() const {
  if (!(stiffness_ratio_cutoff >= 0.0 && stiffness_ratio_cutoff < 1.0)) {
    throw InputError("--stiffness-ratio-cutoff", fmt::format("must be in [0, 1), got {}", stiffness_ratio_cutoff));
  }
  if (!(initial_cycle >= 1.0) || !std::isfinite(initial_cycle)) {
    throw InputError("--initial-cycle", fmt::format("must be at least 1, got {}", initial_cycle));
  }
  if (!(strain_ref_microstrain > 0)) throw InputError("strain_ref_microstrain", "must be positive");
  if (!(E_ref_MPa > 0)) throw InputError("E_ref_MPa", "must be positive");
  if (max_iterations < 1) throw InputError("--max-iterations", fmt::format("must be at least 1, got {}", max_iterations));
}

void parse_free_parameters(const std::string& list, FatigueFitOptions& o) {
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    std::string name = list.substr(start, end - start);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name == "gamma") {
      o.free_gamma = true;
    } else if (name == "delta") {
      o.free_delta = true;
    } else if (name == "alpha1") {
      o.free_alpha1 = true;
    } else {
      throw InputError("--free", fmt::format("unknown parameter '{}' in \"{}\"; expected a comma-separated list of "
                                             "gamma, delta, alpha1",
                                             name, list));
    }
    start = end + 1;
  }
}

std::optional<double> measured_cycles_to_ratio(const std::vector<double>& cycles, const std::vector<double>& ratios,
                                               double ratio) {
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    if (ratios[i] < ratio && ratios[i - 1] >= ratio) {
      const double x0 = std::log10(cycles[i - 1]), x1 = std::log10(cycles[i]);
      const double t = (ratios[i - 1] - ratio) / (ratios[i - 1] - ratios[i]);
      return std::pow(10.0, x0 + t * (x1 - x0));
    }
  }
  return std::nullopt;
}

FatigueFitSummary fit_fatigue(const FatigueData& data, const materials::MasterCurve& mc, const FatigueFitOptions& o) {
  o.validate();
  if (data.beams.empty()) throw InputError(data.source, "no beams");
  const Layout layout = layout_of(o);

  // Measured ratios, model conditions, used points.
  std::vector<PreparedBeam> prepared;
  FatigueFitSummary s;
  s.options = o;
  std::set<double> temperatures;
  std::set<std::pair<double, double>> conditions;
  std::size_t n_used = 0;
  for (const auto& b : data.beams) {
    std::vector<double> early;
    for (std::size_t i = 0; i < b.cycles.size(); ++i) {
      if (b.cycles[i] <= o.initial_cycle) early.push_back(b.stiffness_MPa[i]);
    }
    if (early.empty()) {
      throw InputError(b.location, fmt::format("specimen '{}': no stiffness logged up to cycle {} (its first cycle is "
                                               "{}); set --initial-cycle",
                                               b.specimen, o.initial_cycle, b.cycles.front()));
    }
    PreparedBeam p;
    p.test.temperature_C = b.temperature_C;
    p.test.frequency_Hz = b.frequency_Hz;
    p.test.strain_microstrain = b.strain_microstrain;
    p.test.shift_factor = 1.0;
    p.condition = materials::beam_condition(mc, p.test);
    if (!(p.condition.span > 0.0) || !std::isfinite(p.condition.span)) {
      throw InputError(b.location, fmt::format("specimen '{}': the master curve gives no damage span at {} °C, {} Hz",
                                               b.specimen, b.temperature_C, b.frequency_Hz));
    }
    BeamFitResult r;
    r.specimen = b.specimen;
    r.temperature_C = b.temperature_C;
    r.frequency_Hz = b.frequency_Hz;
    r.strain_microstrain = b.strain_microstrain;
    r.initial_stiffness_MPa = median(early);
    r.model_initial_modulus_MPa = p.condition.intact_modulus_MPa;
    r.cycles = b.cycles;
    for (std::size_t i = 0; i < b.cycles.size(); ++i) {
      const double ratio = b.stiffness_MPa[i] / r.initial_stiffness_MPa;
      r.measured_ratio.push_back(ratio);
      if (ratio >= o.stiffness_ratio_cutoff) {
        p.cycles.push_back(b.cycles[i]);
        p.ratio.push_back(ratio);
      }
    }
    r.points_used = p.cycles.size();
    r.measured_cycles_to_half_stiffness = measured_cycles_to_ratio(r.cycles, r.measured_ratio, 0.5);
    n_used += p.cycles.size();
    temperatures.insert(b.temperature_C);
    conditions.insert({b.temperature_C, b.frequency_Hz});
    prepared.push_back(std::move(p));
    s.beams.push_back(std::move(r));
  }
  if (o.free_alpha1 && temperatures.size() < 2) {
    throw InputError("--free", fmt::format("alpha1 cannot be identified: all beams are at one temperature ({} °C); "
                                           "it needs beams at two or more temperatures",
                                           *temperatures.begin()));
  }
  if (o.free_delta && conditions.size() < 2) {
    throw InputError("--free", "delta cannot be identified: all beams have the same intact modulus (one temperature "
                               "and frequency); it needs beams at two or more conditions");
  }
  {
    double emin = 1e300, emax = 0;
    for (const auto& b : data.beams) {
      emin = std::min(emin, b.strain_microstrain);
      emax = std::max(emax, b.strain_microstrain);
    }
    if (emax < 1.2 * emin) {  // replicates at one nominal level differ by a few percent
      throw InputError(data.source, fmt::format("beta cannot be identified: all beams are at one strain level ({:g} to "
                                                "{:g} microstrain); it needs beams at two or more strain levels",
                                                emin, emax));
    }
  }
  if (n_used < static_cast<std::size_t>(layout.size) + 1) {
    throw InputError(data.source, fmt::format("too few points with stiffness ratio ≥ {}: {} (need at least {} for {} "
                                              "parameters)",
                                              o.stiffness_ratio_cutoff, n_used, layout.size + 1, layout.size));
  }

  LeastSquaresProblem problem;
  problem.names = {"A", "beta", "alpha0"};
  problem.lower = {std::log(1e-8), -15.0, -3.0};
  problem.upper = {std::log(1e10), 2.0, 3.0};
  problem.log_parameter = {true, false, false};
  if (layout.gamma >= 0) {
    problem.names.push_back("gamma");
    problem.lower.push_back(-10.0);
    problem.upper.push_back(5.0);
    problem.log_parameter.push_back(false);
  }
  if (layout.delta >= 0) {
    problem.names.push_back("delta");
    problem.lower.push_back(-10.0);
    problem.upper.push_back(10.0);
    problem.log_parameter.push_back(false);
  }
  if (layout.alpha1 >= 0) {
    problem.names.push_back("alpha1");
    problem.lower.push_back(-0.5);
    problem.upper.push_back(0.5);
    problem.log_parameter.push_back(false);
  }
  problem.add_residuals = [&](ceres::Problem& pb, double* x) {
    for (const auto& b : prepared) {
      if (b.cycles.empty()) continue;
      ceres::CostFunction* cost = nullptr;
      switch (layout.size) {
        case 3: cost = make_cost<3>(&b, layout, o); break;
        case 4: cost = make_cost<4>(&b, layout, o); break;
        case 5: cost = make_cost<5>(&b, layout, o); break;
        default: cost = make_cost<6>(&b, layout, o); break;
      }
      pb.AddResidualBlock(cost, nullptr, x);
    }
  };
  problem.max_iterations = o.max_iterations;
  problem.function_tolerance = o.function_tolerance;
  problem.gradient_tolerance = o.gradient_tolerance;
  problem.parameter_tolerance = o.parameter_tolerance;

  // Data-driven starts. For each beam, its most damaged used point gives (MN_k, ω_k) with
  // ω_k = −log10(SR_k)/span. For trial α0 and β (freed parameters at their tied/zero values),
  // A_b = MN_k / MN_model(ω_k; A = 1) is the A that fits that beam's point exactly (MN is
  // proportional to A). β is chosen to make the A_b most alike, A is their geometric mean.
  struct Anchor {
    const PreparedBeam* beam;
    double MN, damage;
  };
  std::vector<Anchor> anchors;
  for (const auto& b : prepared) {
    if (b.cycles.empty()) continue;
    const auto k = std::min_element(b.ratio.begin(), b.ratio.end()) - b.ratio.begin();
    const double damage = -std::log10(std::min(b.ratio[k], 0.999)) / b.condition.span;
    anchors.push_back({&b, b.cycles[k] * 1e-6, damage});
  }
  std::vector<std::vector<double>> starts;
  for (double alpha0 : {-0.5, 0.1, 0.7}) {
    double best_beta = -4.0, best_spread = std::numeric_limits<double>::infinity(), best_logA = 0.0;
    for (double beta = -10.0; beta <= -0.5 + 1e-9; beta += 0.25) {
      std::vector<double> x(layout.size, 0.0);
      x[0] = 0.0;
      x[1] = beta;
      x[2] = alpha0;
      if (layout.gamma >= 0) x[layout.gamma] = 0.5 * beta;
      const auto f = parameters_from(x.data(), layout, o);
      std::vector<double> logA;
      for (const auto& a : anchors) {
        const double mn1 = materials::beam_MN_at_damage(a.beam->condition, f, a.beam->test, a.damage);
        if (mn1 > 0 && std::isfinite(mn1)) logA.push_back(std::log(a.MN / mn1));
      }
      if (logA.empty()) continue;
      double mean = 0, var = 0;
      for (double v : logA) mean += v / logA.size();
      for (double v : logA) var += (v - mean) * (v - mean);
      if (var < best_spread - 1e-12) {
        best_spread = var;
        best_beta = beta;
        best_logA = mean;
      }
    }
    std::vector<double> x(layout.size, 0.0);
    x[0] = best_logA;
    x[1] = best_beta;
    x[2] = alpha0;
    if (layout.gamma >= 0) x[layout.gamma] = 0.5 * best_beta;
    starts.push_back(x);
  }

  const LeastSquaresResult r = solve_multistart(problem, starts);
  static_cast<FitOutcome&>(s) = r;
  {  // the damage law needs stiffness loss: a measured ratio (of those used) at most 1 − kMinFatigueLoss
    double lowest = 1.0;
    for (const auto& b : prepared)
      for (double v : b.ratio) lowest = std::min(lowest, v);
    if (s.usable && !(lowest <= 1.0 - kMinFatigueLoss)) {
      s.usable = false;
      s.message = fmt::format("the data do not determine the parameters: no beam has lost {:g} % of its initial stiffness "
                              "(the lowest stiffness ratio used is {:.4g}); the damage law needs beams taken further (to 50 % "
                              "as usual)",
                              100.0 * kMinFatigueLoss, lowest);
    }
  }
  s.statistics = r.statistics;
  s.fatigue = model_from(r.internal, layout, o);

  // R² of the stiffness ratios used; per-beam RMSE, fitted Nf and curves.
  double sum = 0, sst = 0;
  for (const auto& b : prepared)
    for (double v : b.ratio) sum += v;
  const double mean = sum / static_cast<double>(n_used);
  for (const auto& b : prepared)
    for (double v : b.ratio) sst += (v - mean) * (v - mean);
  s.statistics.r2 = sst > 0 ? 1.0 - s.statistics.ssr / sst : kNaN;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    const auto& p = prepared[k];
    auto& br = s.beams[k];
    double ss = 0;
    for (std::size_t i = 0; i < p.cycles.size(); ++i) ss += r.residuals[offset + i] * r.residuals[offset + i];
    offset += p.cycles.size();
    br.rmse = p.cycles.empty() ? kNaN : std::sqrt(ss / static_cast<double>(p.cycles.size()));
    br.fitted_cycles_to_half_stiffness = materials::cycles_to_stiffness_ratio(mc, s.fatigue, p.test, 0.5);
    const double n_initial = std::min(o.initial_cycle, br.cycles.back());
    br.model_ratio_at_initial_cycle =
        materials::beam_response(mc, s.fatigue, p.test, std::vector<double>{n_initial}).front().stiffness_ratio;
    if (br.model_ratio_at_initial_cycle < 0.98) {
      s.warnings.push_back(fmt::format("specimen '{}': the fitted model has lost {:.1f} % of the stiffness by cycle {:g}, "
                                       "so the measured initial stiffness (median up to that cycle) is biased; "
                                       "consider a smaller --initial-cycle",
                                       br.specimen, 100.0 * (1.0 - br.model_ratio_at_initial_cycle), n_initial));
    }
    // Fitted curve from the first logged cycle to 3× the last, 60 points per beam.
    const double n0 = br.cycles.front(), n1 = 3.0 * br.cycles.back();
    for (int i = 0; i <= 60; ++i) br.curve_cycles.push_back(n0 * std::pow(n1 / n0, i / 60.0));
    const auto pts = materials::beam_response(mc, s.fatigue, p.test, br.curve_cycles);
    for (const auto& pt : pts) br.curve_ratio.push_back(pt.stiffness_ratio);
  }
  return s;
}

nlohmann::json FatigueFitSummary::to_json() const {
  using nlohmann::json;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["method"] = "bounded Levenberg-Marquardt least squares on the stiffness ratio E/Ei of constant-strain beams "
                "simulated with continuous time hardening, phi = 1 (Ceres Solver, exact derivatives)";
  json fitted = json::array({"A", "beta", "alpha0"});
  if (options.free_gamma) fitted.push_back("gamma");
  if (options.free_delta) fitted.push_back("delta");
  if (options.free_alpha1) fitted.push_back("alpha1");
  j["fitted"] = fitted;
  json fixed = json::object();
  if (!options.free_gamma) fixed["gamma"] = "beta/2";
  if (!options.free_delta) fixed["delta"] = 0.0;
  if (!options.free_alpha1) fixed["alpha1"] = 0.0;
  fixed["shift_factor"] = 1.0;
  j["fixed"] = fixed;
  j["stiffness_ratio_cutoff"] = options.stiffness_ratio_cutoff;
  j["initial_cycle"] = options.initial_cycle;
  j.update(outcome_to_json(*this));
  j.update(statistics_to_json(statistics, ""));
  json beams_json = json::array();
  for (const auto& b : beams) {
    json e;
    e["specimen"] = b.specimen;
    e["temperature_C"] = b.temperature_C;
    e["frequency_Hz"] = b.frequency_Hz;
    e["strain_microstrain"] = b.strain_microstrain;
    e["initial_stiffness_MPa"] = b.initial_stiffness_MPa;
    e["model_initial_modulus_MPa"] = b.model_initial_modulus_MPa;
    e["points_used"] = b.points_used;
    e["model_ratio_at_initial_cycle"] = num(b.model_ratio_at_initial_cycle);
    e["rmse"] = num(b.rmse);
    e["measured_cycles_to_half_stiffness"] =
        b.measured_cycles_to_half_stiffness ? json(*b.measured_cycles_to_half_stiffness) : json(nullptr);
    e["fitted_cycles_to_half_stiffness"] = num(b.fitted_cycles_to_half_stiffness);
    beams_json.push_back(e);
  }
  j["beams"] = beams_json;
  j["warnings"] = warnings;
  return j;
}

}  // namespace irme::identify
