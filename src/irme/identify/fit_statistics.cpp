#include "irme/identify/fit_statistics.hpp"

#include <cmath>

namespace irme::identify {

nlohmann::json outcome_to_json(const FitOutcome& o) {
  return {{"termination", o.termination}, {"usable", o.usable},         {"message", o.message},
          {"iterations", o.iterations},   {"starts", o.starts},         {"starts_converged", o.starts_converged}};
}

nlohmann::json statistics_to_json(const FitStatistics& s, const std::string& residual_suffix) {
  using nlohmann::json;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["n"] = s.n;
  j["parameters_fitted"] = s.p;
  j["rmse" + residual_suffix] = num(s.rmse);
  j["residual_standard_error" + residual_suffix] = num(s.residual_standard_error);
  j["r2"] = num(s.r2);
  json se = json::object();
  json at_bounds = json::array();
  json names = json::array();
  for (const auto& p : s.parameters) {
    se[p.name] = num(p.standard_error);
    names.push_back(p.name);
    if (p.at_bound) at_bounds.push_back(p.name);
  }
  j["standard_errors"] = se;
  if (s.covariance_available) {
    json m = json::array();
    for (const auto& row : s.covariance) {
      json r = json::array();
      for (double v : row) r.push_back(num(v));
      m.push_back(r);
    }
    j["covariance"] = {{"parameters", names}, {"matrix", m}};
  } else {
    j["covariance"] = nullptr;
  }
  j["parameters_at_bounds"] = at_bounds;
  return j;
}

}  // namespace irme::identify
