// irme/materials/rutting.hpp — permanent deformation (rutting) laws, each with a
// strain-hardening state update, and their strict JSON readers.
//
// Source: the fully specified Pavement ME (MEPDG) laws of the shared spec design-mode.md §6
// (CalME's own rut equations are not public). Constants in data/models/mepdg-asphalt-rutting-2008.json
// and data/models/tseng-lytton-mepdg.json (tests check the built-in defaults equal those files).
//
// Sign and unit conventions (SI at the interface): strains are dimensionless (m/m) MAGNITUDES of
// the vertical compressive resilient strain (a tensile or zero vertical strain ruts nothing);
// thicknesses, depths and ruts in m; temperatures in °C (converted to °F inside); moduli in Pa;
// repetitions N are load applications (not millions).
//
// ---- Asphalt (MEPDG, 2008 global calibration) ----
//   ε_p/ε_r = k_z·β_r1·10^k1·T^(k2·β_r2)·N^(k3·β_r3),   T in °F at the sublayer mid-depth
//   k1 = −3.35412, k2 = 1.5606, k3 = 0.4791 (2004: −3.4488, 1.5606, 0.479244)
//   k_z = (C1 + C2·D)·0.328196^D, C1 = −0.1039·h² + 2.4868·h − 17.342,
//         C2 = 0.0172·h² − 1.7331·h + 27.428      (h total asphalt thickness, D depth, inches)
//   rut = Σ_sublayers ε_p·h_sub, ε_r at each sublayer's mid-depth.
// Clamp near the surface [irme's choice, documented]: k_z is negative for D below a fraction of
// an inch (D < −C1/C2, ≈ 0.35 in for h = 6 in); irme uses max(k_z, 0), so a sublayer whose
// mid-depth lies in that zone does not rut. (T_F ≤ 0 likewise gives no rate.)
// Sublayers [irme's choice, MEPDG-like]: from the top of the asphalt package the nominal
// thicknesses 12.5, 12.5, 25, 25 mm, then 50 mm repeated; every asphalt layer boundary is also a
// sublayer boundary; a piece thinner than 5 mm is merged into its neighbour in the same layer.
//
// Strain hardening: with a = ε_r·k_z·β_r1·10^k1·T^(k2β_r2) and k = k3·β_r3 the current conditions,
// the equivalent repetitions are N_eq = (ε_p/a)^(1/k) and a block of ΔN does
// ε_p ← a·(N_eq + ΔN)^k  — exact for constant conditions (a block may be split freely).
//
// ---- Unbound (Tseng–Lytton as in MEPDG) ----
//   δ(N) = β_s1·k_s·ε_v·h·(ε0/ε_r)·exp(−(ρ/N)^β)
//   log10 β = −0.61119 − 0.017638·W_c,  ρ = 10⁹·(C0/(1 − (10⁹)^β))^(1/β),  C0 = ln(a1/a9) = ln(0.15/20)
//   ε0/ε_r = (e^(ρ^β)·a1 + e^((ρ/10⁹)^β)·a9)/2,  a1 = 0.15, a9 = 20
//   W_c = 51.712·((M_r/2555)^(1/0.64))^(−0.3586·GWT^0.1192)   (%; M_r in psi, GWT in ft)
//   k_s = 1.673 granular base, 1.35 subgrade.
// Granular layer: ε_v at the layer's mid-depth, h its thickness. Subgrade: ε_v at its top and
// 6 in (0.1524 m) below, ε_v(z) = ε_top·e^(−k·z) with k = ln(ε_top/ε_6in)/0.1524 m, integrated
// over the subgrade's integration depth H (default 6.1 m = 20 ft, or the depth to bedrock):
//   ∫0^H ε_v dz = ε_top·(1 − e^(−kH))/k  (→ ε_top·H as k → 0; k < 0, strain growing with depth, is
//   taken as k = 0; ε_6in ≤ 0 is the limit k → ∞, integral 0).
// Strain hardening: with δ∞ = the N → ∞ limit under the current conditions, N_eq solves
// δ = δ∞·exp(−(ρ/N_eq)^β), i.e. N_eq = ρ·(ln(δ∞/δ))^(−1/β) (δ ≥ δ∞: saturated, no increment),
// then δ ← δ∞·exp(−(ρ/(N_eq + ΔN))^β).
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace irme::materials {

inline constexpr double kMetresPerInch = 0.0254;
inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kPaPerPsi = 6894.757293168361;

// =================================== asphalt (MEPDG) ===========================================

struct AsphaltRuttingConstants {
  double k1 = -3.35412;
  double k2 = 1.5606;
  double k3 = 0.4791;
  // C1 = c1_2·h² + c1_1·h + c1_0, C2 = c2_2·h² + c2_1·h + c2_0 (h in inches); k_z = (C1 + C2·D)·kz_base^D
  double c1_2 = -0.1039, c1_1 = 2.4868, c1_0 = -17.342;
  double c2_2 = 0.0172, c2_1 = -1.7331, c2_0 = 27.428;
  double kz_base = 0.328196;

  friend bool operator==(const AsphaltRuttingConstants&, const AsphaltRuttingConstants&) = default;
};

struct AsphaltRuttingModel {
  AsphaltRuttingConstants constants;
  double beta_r1 = 1.0;  // local calibration factors (default 1 = global)
  double beta_r2 = 1.0;
  double beta_r3 = 1.0;

  friend bool operator==(const AsphaltRuttingModel&, const AsphaltRuttingModel&) = default;
};

// k_z (unclamped) at depth D (m) below the surface, h (m) the total asphalt thickness.
template <class T>
T mepdg_kz_unclamped(const T& depth_m, const T& total_asphalt_thickness_m, const AsphaltRuttingConstants& c) {
  using std::pow;
  const T h = total_asphalt_thickness_m / kMetresPerInch;
  const T D = depth_m / kMetresPerInch;
  const T C1 = c.c1_2 * h * h + c.c1_1 * h + c.c1_0;
  const T C2 = c.c2_2 * h * h + c.c2_1 * h + c.c2_0;
  return (C1 + C2 * D) * pow(T(c.kz_base), D);
}
// k_z clamped at 0 from below (see the header comment).
template <class T>
T mepdg_kz(const T& depth_m, const T& total_asphalt_thickness_m, const AsphaltRuttingConstants& c) {
  const T k = mepdg_kz_unclamped(depth_m, total_asphalt_thickness_m, c);
  return k > T(0.0) ? k : T(0.0);
}

// The coefficient a of ε_p = a·N^k: a = ε_r·k_z·β_r1·10^k1·T_F^(k2·β_r2) (0 if ε_r ≤ 0 or T_F ≤ 0).
template <class T>
T mepdg_asphalt_coefficient(const AsphaltRuttingModel& m, const T& kz, const T& resilient_strain,
                            const T& temperature_C) {
  using std::pow;
  const T TF = T(1.8) * temperature_C + T(32.0);
  if (!(resilient_strain > T(0.0)) || !(TF > T(0.0)) || !(kz > T(0.0))) return T(0.0);
  return resilient_strain * kz * m.beta_r1 * pow(T(10.0), T(m.constants.k1)) * pow(TF, T(m.constants.k2 * m.beta_r2));
}
inline double mepdg_asphalt_exponent(const AsphaltRuttingModel& m) { return m.constants.k3 * m.beta_r3; }

// Closed form at constant conditions: ε_p after N repetitions.
template <class T>
T mepdg_asphalt_plastic_strain(const AsphaltRuttingModel& m, const T& kz, const T& resilient_strain,
                               const T& temperature_C, const T& N) {
  using std::pow;
  if (!(N > T(0.0))) return T(0.0);
  return mepdg_asphalt_coefficient(m, kz, resilient_strain, temperature_C) * pow(N, T(mepdg_asphalt_exponent(m)));
}

// Strain hardening: equivalent repetitions of `plastic_strain` under the current conditions
// (+∞ when the current conditions do not rut and plastic_strain > 0; 0 for plastic_strain ≤ 0).
double mepdg_asphalt_equivalent_repetitions(const AsphaltRuttingModel& m, double kz, double resilient_strain,
                                            double temperature_C, double plastic_strain);
// Plastic strain after `repetitions` more loads under the current conditions (unchanged if they
// do not rut).
double mepdg_asphalt_plastic_strain_after(const AsphaltRuttingModel& m, double kz, double resilient_strain,
                                          double temperature_C, double plastic_strain, double repetitions);

// One asphalt sublayer: which asphalt layer (index from the top) it belongs to and where it is.
struct AsphaltSublayer {
  std::size_t layer = 0;
  double top_m = 0.0;  // depth of its top below the surface
  double thickness_m = 0.0;
  double mid_depth_m() const { return top_m + 0.5 * thickness_m; }
};

// Nominal sublayer thicknesses from the top of the asphalt package (m); the last repeats.
inline std::vector<double> default_asphalt_sublayer_scheme_m() { return {0.0125, 0.0125, 0.025, 0.025, 0.05}; }
inline constexpr double kMinimumSublayerThickness_m = 0.005;

// Sublayers of the asphalt layers (thicknesses in m, from the top; the package starts at the
// surface) by the scheme above. Throws std::invalid_argument for a non-positive thickness or an
// empty/non-positive scheme.
std::vector<AsphaltSublayer> asphalt_sublayers(std::span<const double> asphalt_layer_thicknesses_m,
                                               std::span<const double> scheme_m = {});

// =================================== unbound (Tseng–Lytton) ====================================

enum class UnboundRutKind { granular, subgrade };

struct TsengLyttonConstants {
  double a1 = 0.15;
  double a9 = 20.0;
  double log_beta_0 = -0.61119;
  double log_beta_Wc = -0.017638;
  // W_c = wc_0·((M_r/wc_Mr_psi)^(1/wc_exp))^(wc_gwt_coef·GWT_ft^wc_gwt_exp)
  double wc_0 = 51.712;
  double wc_Mr_psi = 2555.0;
  double wc_exp = 0.64;
  double wc_gwt_coef = -0.3586;
  double wc_gwt_exp = 0.1192;
  double ks_granular = 1.673;
  double ks_subgrade = 1.35;
  double subgrade_second_depth_m = 0.1524;  // 6 in

  friend bool operator==(const TsengLyttonConstants&, const TsengLyttonConstants&) = default;
};

struct UnboundRuttingModel {
  UnboundRutKind kind = UnboundRutKind::granular;
  TsengLyttonConstants constants;
  double beta_s1 = 1.0;                         // local calibration factor (default 1)
  std::optional<double> groundwater_depth_m;    // GWT; needed unless water_content_percent is given
  std::optional<double> water_content_percent;  // W_c given directly (overrides the M_r–GWT estimate)
  double integration_depth_m = 6.096;           // subgrade only: depth to bedrock / integration limit (20 ft)

  double k_s() const { return kind == UnboundRutKind::granular ? constants.ks_granular : constants.ks_subgrade; }

  friend bool operator==(const UnboundRuttingModel&, const UnboundRuttingModel&) = default;
};

// The modulus-dependent coefficients of the law.
struct TsengLyttonCoefficients {
  double water_content_percent = 0.0;
  double beta = 0.0;
  double rho = 0.0;
  double eps0_over_epsr = 0.0;
};

// The water contents the law is evaluated at, % (irme's choice): (0, 80]. With the MEPDG constants
// ρ grows as 10^(1/β) and passes 10^140 at 80 % (ε0/ε_r ≈ 10^10), and overflows at about 96 %;
// the law's calibration soils lie far below (about 5–50 %).
inline constexpr double kTsengLyttonMaxWaterContentPercent = 80.0;

// W_c (%) from the resilient modulus (Pa) and the groundwater depth (m).
double tseng_lytton_water_content_percent(const TsengLyttonConstants& c, double modulus_Pa, double groundwater_depth_m);
// β, ρ, ε0/ε_r for a water content (%). Throws std::domain_error if W_c is outside
// (0, kTsengLyttonMaxWaterContentPercent] or the coefficients are not finite and positive (other
// constants), the message giving the value.
TsengLyttonCoefficients tseng_lytton_coefficients(const TsengLyttonConstants& c, double water_content_percent);
// The same for a layer at its current modulus (Pa): W_c given, or estimated from M_r and GWT
// (std::domain_error naming the modulus and the depth when that estimate is out of range).
// Throws std::invalid_argument if neither is available (the reader prevents that).
TsengLyttonCoefficients tseng_lytton_coefficients(const UnboundRuttingModel& m, double modulus_Pa);

// exp(−(ρ/N)^β) — the fraction of the asymptotic rut reached after N repetitions (0 for N ≤ 0).
template <class T>
T tseng_lytton_fraction(const T& rho, const T& beta, const T& N) {
  using std::exp;
  using std::pow;
  if (!(N > T(0.0))) return T(0.0);
  return exp(-pow(rho / N, beta));
}

// ∫ ε_v dz over a subgrade (m): ε_top·(1 − e^(−kH))/k, k = ln(ε_top/ε_6in)/0.1524 (k ≤ 0 → ε_top·H;
// ε_top ≤ 0 or ε_6in ≤ 0 → 0).
double subgrade_strain_integral_m(double strain_top, double strain_6in_below, double integration_depth_m,
                                  double second_depth_m = 0.1524);

// The N → ∞ rut (m) under the current conditions:
//   granular: β_s1·k_s·ε_v·h·(ε0/ε_r), ε_v at mid-depth, h the layer thickness (m);
//   subgrade: β_s1·k_s·(ε0/ε_r)·∫ε_v dz with strain_top and strain_6in_below.
double granular_rut_asymptote_m(const UnboundRuttingModel& m, const TsengLyttonCoefficients& k, double strain_mid,
                                double thickness_m);
double subgrade_rut_asymptote_m(const UnboundRuttingModel& m, const TsengLyttonCoefficients& k, double strain_top,
                                double strain_6in_below);

// Closed form at constant conditions: δ after N repetitions.
inline double tseng_lytton_rut_m(double asymptote_m, const TsengLyttonCoefficients& k, double N) {
  return asymptote_m * tseng_lytton_fraction(k.rho, k.beta, N);
}
// Strain hardening (see the header comment): equivalent repetitions of `rut_m` (0 for rut ≤ 0,
// +∞ if rut_m ≥ asymptote_m > 0 or the asymptote is 0 with rut > 0) ...
double tseng_lytton_equivalent_repetitions(double asymptote_m, const TsengLyttonCoefficients& k, double rut_m);
// ... and the rut after `repetitions` more loads (never decreases; a NaN asymptote or result is returned as NaN).
double tseng_lytton_rut_after(double asymptote_m, const TsengLyttonCoefficients& k, double rut_m, double repetitions);

// =================================== reading ===================================================
// The "rutting" block of an asphalt layer:
//   {"model": "mepdg", "beta_r1": 1, "beta_r2": 1, "beta_r3": 1,
//    "constants": {...} | "path/to/mepdg-asphalt-rutting-2008.json"}   (all optional but "model")
// and of an unbound layer:
//   {"model": "tseng_lytton", "kind": "granular" | "subgrade", "beta_s1": 1,
//    "groundwater_depth": "3 m" | "10 ft", "water_content_percent": 12,
//    "integration_depth": "6.096 m", "constants": {...} | "path"}
// "groundwater_depth" or "water_content_percent" is required: missing both is an InputError naming
// <where>/groundwater_depth. "kind" defaults to `default_kind` (the design engine passes subgrade
// for the last layer). Strict; `base_dir` resolves constants paths.
AsphaltRuttingModel read_asphalt_rutting(const nlohmann::json& value, const std::string& where,
                                         const std::filesystem::path& base_dir = {});
UnboundRuttingModel read_unbound_rutting(const nlohmann::json& value, const std::string& where,
                                         UnboundRutKind default_kind = UnboundRutKind::granular,
                                         const std::filesystem::path& base_dir = {});
// Constants objects: the bare object or a model file {"source", "generation", "constants": {...}};
// every constant required.
AsphaltRuttingConstants read_asphalt_rutting_constants(const nlohmann::json& value, const std::string& where);
TsengLyttonConstants read_tseng_lytton_constants(const nlohmann::json& value, const std::string& where);

}  // namespace irme::materials
