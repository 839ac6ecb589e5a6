// irme/materials/interface_slip.hpp — interface shear stiffness over a test, and its bond degree.
//
// An interface is bonded, frictionless, a constant Goodman spring k (Pa/m), or a slip table of
// (cumulative ESAL, k) points with log10 k linear in ESAL between points and constant beyond the
// ends (shared decisions "Interfaces and slip"; the seed paper's decrease from a slip value of
// 100000 to 1.0 MPa/mm by 2 MESAL). ESAL per pass = (P/40 kN)^4.2 for a dual-wheel load P.
//
// Bond degree (used for the unbound layers' bending stiffness, unbound.hpp):
//   b = clamp((log10 k − log10 k_slip)/(log10 k_bond − log10 k_slip), 0, 1)
// with k_slip = 1 MPa/mm and k_bond = 100000 MPa/mm by default (CalME's slip-value range), so a
// log-linear slip table gives a bond degree linear in ESAL. Bonded: b = 1, frictionless: b = 0.
// An interface "has slipped" for the damage rule when k < 10 MPa/mm (default).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace irme::materials {

enum class InterfaceKind { bonded, frictionless, spring, slip_table };

// The interface below a layer. For a slip table, log10 k is linear in cumulative ESAL between
// points and constant beyond the ends.
struct InterfaceSpec {
  InterfaceKind kind = InterfaceKind::bonded;
  double k_Pa_per_m = 0.0;                          // spring
  std::vector<std::pair<double, double>> table;     // slip table: (ESAL, k Pa/m), ESAL ascending
};

// The one reader of an "interface_below" value, for respond, HVS and design files alike:
//   "bonded" | "frictionless"
//   {"shear_spring": k}                        a Goodman spring, k >= 0 (Pa/m or a unit string)
//   {"type": "bonded"} | {"type": "frictionless"} | {"type": "spring", "k": k}
//   {"type": "slip_table", "points": [[esal, k], ...]}   ESAL >= 0 increasing, k > 0
// Throws InputError naming `where` (or the member below it) and the value.
InterfaceSpec read_interface(const nlohmann::json& value, const std::string& where);

// Interpolated k (Pa/m) of a slip table at cumulative ESAL.
inline double slip_table_k(const std::vector<std::pair<double, double>>& table, double esal) {
  if (esal <= table.front().first) return table.front().second;
  if (esal >= table.back().first) return table.back().second;
  auto it = std::upper_bound(table.begin(), table.end(), esal,
                             [](double e, const std::pair<double, double>& p) { return e < p.first; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double t = (esal - lo.first) / (hi.first - lo.first);
  return std::pow(10.0, std::log10(lo.second) + t * (std::log10(hi.second) - std::log10(lo.second)));
}

// Shear stiffness k (Pa/m) of an interface at cumulative ESAL: +inf bonded, 0 frictionless.
inline double interface_k(const InterfaceSpec& s, double esal) {
  switch (s.kind) {
    case InterfaceKind::bonded: return std::numeric_limits<double>::infinity();
    case InterfaceKind::frictionless: return 0.0;
    case InterfaceKind::spring: return s.k_Pa_per_m;
    case InterfaceKind::slip_table: return slip_table_k(s.table, esal);
  }
  return 0.0;
}

// Bond degree in [0, 1] of an interface with stiffness k (Pa/m).
inline double bond_degree(double k_Pa_per_m, double full_slip_Pa_per_m, double full_bond_Pa_per_m) {
  if (!(k_Pa_per_m > full_slip_Pa_per_m)) return 0.0;
  if (k_Pa_per_m >= full_bond_Pa_per_m) return 1.0;
  const double lo = std::log10(full_slip_Pa_per_m), hi = std::log10(full_bond_Pa_per_m);
  return std::clamp((std::log10(k_Pa_per_m) - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace irme::materials
