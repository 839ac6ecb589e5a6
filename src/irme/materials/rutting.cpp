#include "irme/materials/rutting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/detail/model_constants.hpp"

namespace irme::materials {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
std::string num(double v) { return detail::number_text(v); }
}  // namespace

// ======================================= asphalt =================================================

double mepdg_asphalt_equivalent_repetitions(const AsphaltRuttingModel& m, double kz, double eps_r, double T_C,
                                            double plastic_strain) {
  if (!(plastic_strain > 0.0)) return 0.0;
  const double a = mepdg_asphalt_coefficient(m, kz, eps_r, T_C);
  if (!(a > 0.0)) return kInf;
  return std::pow(plastic_strain / a, 1.0 / mepdg_asphalt_exponent(m));
}

double mepdg_asphalt_plastic_strain_after(const AsphaltRuttingModel& m, double kz, double eps_r, double T_C,
                                          double plastic_strain, double repetitions) {
  const double a = mepdg_asphalt_coefficient(m, kz, eps_r, T_C);
  if (!(a > 0.0) || !(repetitions > 0.0)) return plastic_strain;
  const double k = mepdg_asphalt_exponent(m);
  const double n_eq = plastic_strain > 0.0 ? std::pow(plastic_strain / a, 1.0 / k) : 0.0;
  return a * std::pow(n_eq + repetitions, k);
}

std::vector<AsphaltSublayer> asphalt_sublayers(std::span<const double> layers, std::span<const double> scheme_in) {
  std::vector<double> scheme(scheme_in.begin(), scheme_in.end());
  if (scheme.empty()) scheme = default_asphalt_sublayer_scheme_m();
  for (double s : scheme)
    if (!(s > 0.0)) throw std::invalid_argument("asphalt_sublayers: sublayer thicknesses must be positive");
  // Nominal boundaries (depths from the surface) of the scheme, up to the package bottom.
  double total = 0.0;
  for (double h : layers) {
    if (!(h > 0.0)) throw std::invalid_argument("asphalt_sublayers: layer thicknesses must be positive");
    total += h;
  }
  std::vector<double> nominal;
  double z = 0.0;
  for (std::size_t i = 0; z < total; ++i) {
    z += scheme[std::min(i, scheme.size() - 1)];
    if (z < total) nominal.push_back(z);
  }
  std::vector<AsphaltSublayer> out;
  double top = 0.0;
  for (std::size_t L = 0; L < layers.size(); ++L) {
    const double bottom = top + layers[L];
    std::vector<double> cuts{top};
    for (double b : nominal)
      if (b > top && b < bottom) cuts.push_back(b);
    cuts.push_back(bottom);
    // Merge a piece thinner than the minimum into a neighbour: the one above, the one below for
    // the layer's first piece.
    std::vector<double> merged = cuts;
    while (merged.size() > 2) {
      std::size_t thin = merged.size();
      for (std::size_t i = 0; i + 1 < merged.size(); ++i) {
        if (merged[i + 1] - merged[i] < kMinimumSublayerThickness_m) {
          thin = i;
          break;
        }
      }
      if (thin == merged.size()) break;
      merged.erase(merged.begin() + static_cast<std::ptrdiff_t>(thin == 0 ? 1 : thin));
    }
    for (std::size_t i = 0; i + 1 < merged.size(); ++i) out.push_back({L, merged[i], merged[i + 1] - merged[i]});
    top = bottom;
  }
  return out;
}

// ======================================= unbound =================================================

double tseng_lytton_water_content_percent(const TsengLyttonConstants& c, double modulus_Pa, double gwt_m) {
  const double Mr_psi = modulus_Pa / kPaPerPsi;
  const double gwt_ft = gwt_m / kMetresPerFoot;
  return c.wc_0 *
         std::pow(std::pow(Mr_psi / c.wc_Mr_psi, 1.0 / c.wc_exp), c.wc_gwt_coef * std::pow(gwt_ft, c.wc_gwt_exp));
}

TsengLyttonCoefficients tseng_lytton_coefficients(const TsengLyttonConstants& c, double Wc) {
  if (!(Wc > 0.0 && Wc <= kTsengLyttonMaxWaterContentPercent))
    throw std::domain_error(fmt::format("the water content {:.6g} % is outside the Tseng-Lytton law's range (0, {:g}] %", Wc,
                                        kTsengLyttonMaxWaterContentPercent));
  TsengLyttonCoefficients k;
  k.water_content_percent = Wc;
  k.beta = std::pow(10.0, c.log_beta_0 + c.log_beta_Wc * Wc);
  const double C0 = std::log(c.a1 / c.a9);
  k.rho = 1e9 * std::pow(C0 / (1.0 - std::pow(1e9, k.beta)), 1.0 / k.beta);
  k.eps0_over_epsr = 0.5 * (std::exp(std::pow(k.rho, k.beta)) * c.a1 + std::exp(std::pow(k.rho / 1e9, k.beta)) * c.a9);
  for (const double v : {k.beta, k.rho, k.eps0_over_epsr})
    if (!(std::isfinite(v) && v > 0.0))
      throw std::domain_error(fmt::format("the Tseng-Lytton coefficients at the water content {:.6g} % are not finite and positive "
                                          "(beta {:.6g}, rho {:.6g}, eps0/eps_r {:.6g})",
                                          Wc, k.beta, k.rho, k.eps0_over_epsr));
  return k;
}

TsengLyttonCoefficients tseng_lytton_coefficients(const UnboundRuttingModel& m, double modulus_Pa) {
  if (m.water_content_percent) return tseng_lytton_coefficients(m.constants, *m.water_content_percent);
  if (!m.groundwater_depth_m) {
    throw std::invalid_argument("tseng_lytton_coefficients: neither a water content nor a groundwater depth");
  }
  const double Wc = tseng_lytton_water_content_percent(m.constants, modulus_Pa, *m.groundwater_depth_m);
  try {
    return tseng_lytton_coefficients(m.constants, Wc);
  } catch (const std::domain_error& e) {
    throw std::domain_error(fmt::format("{} (estimated from the modulus {:.6g} MPa and the groundwater depth {:.6g} m)", e.what(),
                                        modulus_Pa * 1e-6, *m.groundwater_depth_m));
  }
}

double subgrade_strain_integral_m(double top, double below, double H, double d) {
  if (!(top > 0.0)) return 0.0;
  const double k = below > 0.0 ? std::log(top / below) / d : kInf;  // no strain at 6 in: the limit k → ∞
  if (k <= 0.0) return top * H;
  if (std::isinf(k)) return 0.0;
  return top * (-std::expm1(-k * H)) / k;
}

double granular_rut_asymptote_m(const UnboundRuttingModel& m, const TsengLyttonCoefficients& k, double strain_mid,
                                double thickness_m) {
  if (!(strain_mid > 0.0)) return 0.0;
  return m.beta_s1 * m.k_s() * strain_mid * thickness_m * k.eps0_over_epsr;
}

double subgrade_rut_asymptote_m(const UnboundRuttingModel& m, const TsengLyttonCoefficients& k, double top,
                                double below) {
  return m.beta_s1 * m.k_s() * k.eps0_over_epsr *
         subgrade_strain_integral_m(top, below, m.integration_depth_m, m.constants.subgrade_second_depth_m);
}

double tseng_lytton_equivalent_repetitions(double asymptote_m, const TsengLyttonCoefficients& k, double rut_m) {
  if (!(rut_m > 0.0)) return 0.0;
  if (!(asymptote_m > rut_m)) return kInf;
  // δ = δ∞·exp(−(ρ/N)^β)  ⇒  N = ρ·(ln(δ∞/δ))^(−1/β)
  return k.rho * std::pow(std::log(asymptote_m / rut_m), -1.0 / k.beta);
}

double tseng_lytton_rut_after(double asymptote_m, const TsengLyttonCoefficients& k, double rut_m, double repetitions) {
  if (std::isnan(asymptote_m)) return asymptote_m;  // a NaN is passed on, never hidden by the comparisons
  if (!(repetitions > 0.0) || !(asymptote_m > rut_m)) return rut_m;
  const double n_eq = tseng_lytton_equivalent_repetitions(asymptote_m, k, rut_m);
  const double next = asymptote_m * tseng_lytton_fraction(k.rho, k.beta, n_eq + repetitions);
  return std::isnan(next) ? next : std::max(rut_m, next);
}

// ======================================= reading =================================================

namespace {

using nlohmann::json;

using detail::constants_object;


template <class Reader>
auto constants_from(const json& c, const std::string& cw, const std::filesystem::path& base_dir, Reader reader) {
  if (c.is_string()) {
    const std::filesystem::path path = base_dir / c.get<std::string>();
    try {
      return reader(io::read_json_file(path), path.string() + ":");
    } catch (const InputError& e) {
      throw InputError(cw, e.what());
    }
  }
  return reader(c, cw);
}

double positive_number(const json& o, std::string_view key, const std::string& where, double fallback) {
  const auto v = io::optional_number(o, key, where);
  if (!v) return fallback;
  if (!(*v > 0.0)) throw InputError(io::child_pointer(where, key), "must be positive, got " + num(*v));
  return *v;
}

}  // namespace

AsphaltRuttingConstants read_asphalt_rutting_constants(const json& value, const std::string& where) {
  std::string w;
  const json& c = constants_object(value, where, w);
  io::check_keys(c, {"k1", "k2", "k3", "c1_2", "c1_1", "c1_0", "c2_2", "c2_1", "c2_0", "kz_base"}, w);
  AsphaltRuttingConstants k;
  k.k1 = io::number(c, "k1", w);
  k.k2 = io::number(c, "k2", w);
  k.k3 = io::number(c, "k3", w);
  k.c1_2 = io::number(c, "c1_2", w);
  k.c1_1 = io::number(c, "c1_1", w);
  k.c1_0 = io::number(c, "c1_0", w);
  k.c2_2 = io::number(c, "c2_2", w);
  k.c2_1 = io::number(c, "c2_1", w);
  k.c2_0 = io::number(c, "c2_0", w);
  k.kz_base = io::number(c, "kz_base", w);
  if (!(k.k3 > 0.0)) throw InputError(io::child_pointer(w, "k3"), "must be positive, got " + num(k.k3));
  if (!(k.kz_base > 0.0)) throw InputError(io::child_pointer(w, "kz_base"), "must be positive, got " + num(k.kz_base));
  return k;
}

TsengLyttonConstants read_tseng_lytton_constants(const json& value, const std::string& where) {
  std::string w;
  const json& c = constants_object(value, where, w);
  io::check_keys(c,
                 {"a1", "a9", "log_beta_0", "log_beta_Wc", "wc_0", "wc_Mr_psi", "wc_exp", "wc_gwt_coef", "wc_gwt_exp",
                  "ks_granular", "ks_subgrade", "subgrade_second_depth_m"},
                 w);
  TsengLyttonConstants k;
  k.a1 = io::number(c, "a1", w);
  k.a9 = io::number(c, "a9", w);
  k.log_beta_0 = io::number(c, "log_beta_0", w);
  k.log_beta_Wc = io::number(c, "log_beta_Wc", w);
  k.wc_0 = io::number(c, "wc_0", w);
  k.wc_Mr_psi = io::number(c, "wc_Mr_psi", w);
  k.wc_exp = io::number(c, "wc_exp", w);
  k.wc_gwt_coef = io::number(c, "wc_gwt_coef", w);
  k.wc_gwt_exp = io::number(c, "wc_gwt_exp", w);
  k.ks_granular = io::number(c, "ks_granular", w);
  k.ks_subgrade = io::number(c, "ks_subgrade", w);
  k.subgrade_second_depth_m = io::number(c, "subgrade_second_depth_m", w);
  for (const char* key : {"a1", "a9", "ks_granular", "ks_subgrade", "subgrade_second_depth_m", "wc_Mr_psi", "wc_exp"})
    if (!(io::number(c, key, w) > 0.0))
      throw InputError(io::child_pointer(w, key), "must be positive, got " + c.at(key).dump());
  return k;
}

AsphaltRuttingModel read_asphalt_rutting(const json& value, const std::string& where,
                                         const std::filesystem::path& base_dir) {
  io::check_keys(value, {"model", "beta_r1", "beta_r2", "beta_r3", "constants"}, where);
  const std::string model = io::string_field(value, "model", where);
  if (model != "mepdg") {
    throw InputError(io::child_pointer(where, "model"), "expected \"mepdg\" (asphalt rutting), got \"" + model + "\"");
  }
  AsphaltRuttingModel m;
  m.beta_r1 = positive_number(value, "beta_r1", where, 1.0);
  m.beta_r2 = positive_number(value, "beta_r2", where, 1.0);
  m.beta_r3 = positive_number(value, "beta_r3", where, 1.0);
  if (value.contains("constants")) {
    m.constants =
        constants_from(value.at("constants"), io::child_pointer(where, "constants"), base_dir,
                       [](const json& j, const std::string& w) { return read_asphalt_rutting_constants(j, w); });
  }
  return m;
}

UnboundRuttingModel read_unbound_rutting(const json& value, const std::string& where, UnboundRutKind default_kind,
                                         const std::filesystem::path& base_dir) {
  io::check_keys(
      value,
      {"model", "kind", "beta_s1", "groundwater_depth", "water_content_percent", "integration_depth", "constants"},
      where);
  const std::string model = io::string_field(value, "model", where);
  if (model != "tseng_lytton") {
    throw InputError(io::child_pointer(where, "model"),
                     "expected \"tseng_lytton\" (unbound rutting), got \"" + model + "\"");
  }
  UnboundRuttingModel m;
  m.kind = default_kind;
  if (value.contains("kind")) {
    const std::string k = io::string_field(value, "kind", where);
    if (k == "granular")
      m.kind = UnboundRutKind::granular;
    else if (k == "subgrade")
      m.kind = UnboundRutKind::subgrade;
    else
      throw InputError(io::child_pointer(where, "kind"), "expected \"granular\" or \"subgrade\", got \"" + k + "\"");
  }
  m.beta_s1 = positive_number(value, "beta_s1", where, 1.0);
  if (auto g = io::optional_quantity(value, "groundwater_depth", Dimension::length_m, where)) {
    if (!(*g > 0.0))
      throw InputError(io::child_pointer(where, "groundwater_depth"), "must be positive, got " + num(*g));
    m.groundwater_depth_m = *g;
  }
  if (auto w = io::optional_number(value, "water_content_percent", where)) {
    if (!(*w > 0.0 && *w <= kTsengLyttonMaxWaterContentPercent)) {
      throw InputError(io::child_pointer(where, "water_content_percent"),
                       fmt::format("must be in (0, {:g}] (the law's range), got {}", kTsengLyttonMaxWaterContentPercent, num(*w)));
    }
    m.water_content_percent = *w;
  }
  if (!m.groundwater_depth_m && !m.water_content_percent) {
    throw InputError(io::child_pointer(where, "groundwater_depth"),
                     "missing required field (Tseng-Lytton rutting needs the groundwater depth, or "
                     "\"water_content_percent\")");
  }
  if (auto h = io::optional_quantity(value, "integration_depth", Dimension::length_m, where)) {
    if (!(*h > 0.0))
      throw InputError(io::child_pointer(where, "integration_depth"), "must be positive, got " + num(*h));
    m.integration_depth_m = *h;
  }
  if (value.contains("constants")) {
    m.constants = constants_from(value.at("constants"), io::child_pointer(where, "constants"), base_dir,
                                 [](const json& j, const std::string& w) { return read_tseng_lytton_constants(j, w); });
  }
  return m;
}

}  // namespace irme::materials
