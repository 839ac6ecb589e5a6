// Time hardening and the constant-strain beam against independent references: the
// noise-free cycles_to_half_stiffness of tests/data/lab/*/parameters.json (generated
// independently by continuous time hardening), the closed form of the constant-modulus case,
// direct numerical quadrature of dMN/du = φ·MNp(E(u^a)), and convergence of explicit block
// stepping.
#include "irme/materials/time_hardening.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/error_message.hpp"

namespace irme::materials {
namespace {

struct LabSet {
  MasterCurve curve;
  FatigueModel fatigue;
  nlohmann::json beams;
};

LabSet read_lab(const std::string& name) {
  std::ifstream in(std::filesystem::path(IRME_TEST_DATA_DIR) / "lab" / name / "parameters.json");
  const auto j = nlohmann::json::parse(in);
  LabSet s;
  const auto& m = j["master_curve"];
  s.curve.delta = m["delta"];
  s.curve.alpha = m["alpha"];
  s.curve.beta = m["beta"];
  s.curve.gamma = m["gamma"];
  s.curve.aT = m["aT"];
  s.curve.A = m["A"];
  s.curve.VTS = m["VTS"];
  s.curve.reference_temperature_C = m["reference_temperature_C"];
  const auto& f = j["fatigue"];
  s.fatigue.A = f["A"];
  s.fatigue.alpha0 = f["alpha0"];
  s.fatigue.alpha1 = f["alpha1"];
  s.fatigue.beta = f["beta"];
  s.fatigue.gamma = f["gamma"];
  s.fatigue.delta = f["delta"];
  s.fatigue.strain_ref_microstrain = f["strain_ref_microstrain"];
  s.fatigue.E_ref_MPa = f["E_ref_MPa"];
  s.beams = j["beams"];
  return s;
}

BeamTest beam_of(const nlohmann::json& b) {
  return BeamTest{b["temperature_C"].get<double>(), b["frequency_Hz"].get<double>(),
                  b["strain_microstrain"].get<double>(), 1.0};
}

TEST(Beam, CyclesToHalfStiffnessMatchReferenceData) {
  for (const char* name : {"top-lift", "bottom-lift"}) {
    const LabSet s = read_lab(name);
    for (const auto& b : s.beams) {
      const BeamTest beam = beam_of(b);
      const BeamCondition cond = beam_condition(s.curve, beam);
      EXPECT_NEAR(cond.intact_modulus_MPa, b["initial_modulus_MPa"].get<double>(),
                  1e-9 * cond.intact_modulus_MPa);
      const double expected = b["cycles_to_half_stiffness"];
      const double n = cycles_to_stiffness_ratio(s.curve, s.fatigue, beam, 0.5);
      // Both are the continuous limit; we agree to ~1e-12 (the brief asks for 0.1 %).
      EXPECT_NEAR(n / expected, 1.0, 1e-9) << name << " " << b["specimen"];
      // Inverse: the stiffness ratio at those cycles is 0.5.
      const std::vector<double> cycles{n};
      EXPECT_NEAR(beam_response(s.curve, s.fatigue, beam, cycles)[0].stiffness_ratio, 0.5, 1e-12);
    }
  }
}

MasterCurve top_curve() { return read_lab("top-lift").curve; }
FatigueModel top_fatigue() { return read_lab("top-lift").fatigue; }

// MN to reach `damage` by direct quadrature of dMN/du = φ·MNp(E(u^a)), u = ω^(1/a), with E from
// the master curve's damaged modulus (not from the closed form's algebra). The substitution
// u = U·s^4 makes the integrand smooth at 0 (u^a = U^a·s^(4a)); composite 8-point Gauss–Legendre.
double quadrature_MN(const MasterCurve& m, const FatigueModel& f, const BeamTest& b, double damage) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  const double lt = m.loading_time_at_frequency_s(b.frequency_Hz);
  const double Ei = m.modulus_MPa(b.temperature_C, lt);
  const double a = damage_exponent(f, b.temperature_C);
  const double U = std::pow(damage, 1.0 / a);
  const int panels = 64;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    for (int k = 0; k < 8; ++k) {
      const double s = (p + 0.5 + 0.5 * x[k]) / panels;
      const double u = U * std::pow(s, 4.0);
      const double du_ds = 4.0 * U * std::pow(s, 3.0);
      const double E = m.modulus_MPa(b.temperature_C, lt, std::pow(u, a));
      sum += 0.5 / panels * w[k] * du_ds * b.shift_factor * allowable_MN(f, b.strain_microstrain, E, Ei);
    }
  }
  return sum;
}

TEST(Beam, ClosedFormMatchesQuadrature) {
  const MasterCurve m = top_curve();
  FatigueModel general = top_fatigue();
  general.delta = 0.4;
  general.alpha1 = 0.01;
  FatigueModel stiffening = top_fatigue();
  stiffening.gamma = 0.8;  // γ > 0: MNp falls as the beam softens (the series' alternating branch)
  for (const FatigueModel& f : {top_fatigue(), general, stiffening}) {
    for (const BeamTest& b : {BeamTest{20.0, 10.0, 205.0, 1.0}, BeamTest{10.0, 5.0, 400.0, 3.0},
                              BeamTest{30.0, 15.0, 300.0, 1.0}}) {
      const BeamCondition cond = beam_condition(m, b);
      for (double damage : {1e-6, 0.01, 0.2, 0.5, 0.9}) {
        const double closed = beam_MN_at_damage(cond, fatigue_parameters(f), b, damage);
        EXPECT_NEAR(closed / quadrature_MN(m, f, b, damage), 1.0, 1e-9)
            << "T " << b.temperature_C << " damage " << damage << " gamma " << f.gamma;
      }
    }
  }
}

TEST(Beam, ConstantModulusCaseIsAnalytic) {
  // With γ = 0, MNp does not change as the beam softens: MN = φ·MNp0·ω^(1/a) exactly.
  const MasterCurve m = top_curve();
  FatigueModel f = top_fatigue();
  f.gamma = 0.0;
  f.delta = 0.35;
  f.alpha1 = -0.02;
  const BeamTest b{15.0, 10.0, 300.0, 3.0};
  const double Ei = m.modulus_at_frequency_MPa(15.0, 10.0);
  const double a = std::exp(f.alpha0 + f.alpha1 * 15.0);
  const double MNp0 = f.A * std::pow(300.0 / 200.0, f.beta) * std::pow(Ei / 3000.0, f.delta);
  for (double ratio : {0.9, 0.5, 0.2}) {
    const double damage = -std::log10(ratio) / (std::log10(Ei) - m.delta);
    const double expected = 1e6 * 3.0 * MNp0 * std::pow(damage, 1.0 / a);
    EXPECT_NEAR(cycles_to_stiffness_ratio(m, f, b, ratio) / expected, 1.0, 1e-13);
    const std::vector<double> cycles{expected};
    EXPECT_NEAR(beam_response(m, f, b, cycles)[0].stiffness_ratio, ratio, 1e-12);
  }
}

TEST(Beam, SteppedSimulationConvergesToTheContinuousLimit) {
  // Explicit blocks (MNp at each block's starting modulus) converge at first order. The error is
  // measured as the relative change in cycles that the continuous limit needs for the stepped
  // damage. Measured: 6.3e-2, 6.2e-3, 6.2e-4, 6.2e-5 at 10, 100, 1000, 10000 blocks per decade
  // (205 µε, ratio 0.5).
  const MasterCurve m = top_curve();
  const FatigueModel f = top_fatigue();
  for (const BeamTest& b : {BeamTest{20.0, 10.0, 205.0, 1.0}, BeamTest{20.0, 10.0, 411.0, 1.0}}) {
    const BeamCondition cond = beam_condition(m, b);
    const double n_half = cycles_to_stiffness_ratio(m, f, b, 0.5);
    const std::vector<double> cycles{n_half};
    double previous_error = 0.0;
    for (double per_decade : {10.0, 100.0, 1000.0, 10000.0}) {
      const double damage = beam_response_stepped(m, f, b, cycles, per_decade)[0].damage;
      const double error = 1e6 * beam_MN_at_damage(cond, fatigue_parameters(f), b, damage) / n_half - 1.0;
      EXPECT_GT(error, 0.0);  // starting-modulus MNp is too small: stepping over-predicts damage
      if (previous_error > 0.0) {
        EXPECT_NEAR(previous_error / error, 10.0, 1.0) << per_decade;  // first order
      }
      if (per_decade >= 1000.0) {
        EXPECT_LT(error, 1e-3);
      }
      previous_error = error;
    }
  }
}

TEST(Beam, ResponseIsMonotoneAndOrderIndependent) {
  const MasterCurve m = top_curve();
  const FatigueModel f = top_fatigue();
  const BeamTest b{20.0, 10.0, 400.0, 1.0};
  std::vector<double> cycles;
  for (int k = 0; k <= 140; ++k) cycles.push_back(std::pow(10.0, k / 20.0));
  const auto points = beam_response(m, f, b, cycles);
  for (std::size_t i = 1; i < points.size(); ++i) {
    EXPECT_GT(points[i].damage, points[i - 1].damage);
    EXPECT_LT(points[i].stiffness_MPa, points[i - 1].stiffness_MPa);
  }
  const std::vector<double> reversed(cycles.rbegin(), cycles.rend());
  const auto back = beam_response(m, f, b, reversed);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(back[points.size() - 1 - i].damage, points[i].damage, 1e-13 * points[i].damage);
  }
  EXPECT_NEAR(points[0].stiffness_MPa / points[0].stiffness_ratio, m.modulus_at_frequency_MPa(20.0, 10.0), 1e-6);
}

TEST(Beam, DamageDivergesInFiniteCyclesWhenMNpFallsWithStiffness) {
  // γ > 0: MN(ω→∞) = φ·MNp0·Γ(1/a + 1)/|c|^(1/a) is finite; beyond it the beam is destroyed.
  const MasterCurve m = top_curve();
  FatigueModel f = top_fatigue();
  f.gamma = 1.0;
  const BeamTest b{20.0, 10.0, 205.0, 1.0};
  const BeamCondition cond = beam_condition(m, b);
  const double MNp0 = allowable_MN(f, 205.0, cond.intact_modulus_MPa, cond.intact_modulus_MPa);
  const double a = std::exp(f.alpha0), c = f.gamma * cond.span * std::log(10.0);
  const double sup_cycles = 1e6 * MNp0 * std::tgamma(1.0 / a + 1.0) / std::pow(c, 1.0 / a);
  EXPECT_TRUE(std::isinf(beam_damage_at_cycles(cond, fatigue_parameters(f), b, 1.001 * sup_cycles)));
  const double w = beam_damage_at_cycles(cond, fatigue_parameters(f), b, 0.5 * sup_cycles);
  EXPECT_NEAR(1e6 * quadrature_MN(m, f, b, w) / (0.5 * sup_cycles), 1.0, 1e-9);
}

TEST(Beam, InversionRoundTripsOverAWideParameterRange) {
  // Damage at N cycles, fed back into MN(ω), returns N: a ∈ [0.22, 4.5], MNp0 over 12 decades,
  // fatigue γ from −6 to +3 (both signs of c), 1 to 10^8 cycles. Diverged beams (γ > 0) are +∞.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int finite = 0;
  for (int i = 0; i < 3000; ++i) {
    FatigueParameters<double> f{std::pow(10.0, -6.0 + 12.0 * u(rng)), -1.5 + 3.0 * u(rng), 0.0,
                                -5.0 + 3.0 * u(rng), -6.0 + 9.0 * u(rng), -1.0 + 2.0 * u(rng)};
    const BeamTest b{20.0, 10.0, 100.0 + 400.0 * u(rng), 1.0 + 4.0 * u(rng)};
    const BeamCondition cond{0.0159, 1000.0 + 15000.0 * u(rng), 0.5 + 1.5 * u(rng)};
    const double cycles = std::pow(10.0, 8.0 * u(rng));
    const double w = beam_damage_at_cycles(cond, f, b, cycles, u(rng) < 0.5 ? 0.0 : u(rng));
    if (std::isinf(w)) {
      EXPECT_GT(f.gamma, 0.0);
      continue;
    }
    ++finite;
    EXPECT_NEAR(1e6 * beam_MN_at_damage(cond, f, b, w) / cycles, 1.0, 1e-10) << i;
  }
  EXPECT_GT(finite, 2000);
}

TEST(TimeHardening, SplittingABlockChangesNothingUnderConstantConditions) {
  const double MNp = 0.37, a = 1.1, phi = 3.0;
  const double one = damage_after_block(0.05, 0.2, MNp, a, phi);
  double w = 0.05;
  for (int k = 0; k < 7; ++k) w = damage_after_block(w, 0.2 / 7, MNp, a, phi);
  EXPECT_NEAR(w, one, 1e-14);
  EXPECT_NEAR(one, std::pow(std::pow(0.05, 1 / a) + 0.2 / (phi * MNp), a), 1e-15);
  // The equivalent MN of a damage brings it back.
  EXPECT_NEAR(damage_after_block(0.0, equivalent_MN(one, MNp, a, phi), MNp, a, phi), one, 1e-14);
  EXPECT_DOUBLE_EQ(equivalent_MN(0.0, MNp, a, phi), 0.0);
}

TEST(TimeHardening, PavementBlockUsesTheStartingModulus) {
  const FatigueModel f = top_fatigue();
  const double Ei = 9000.0, E = 6000.0, strain = 150.0, T = 20.0;
  const double MNp = f.A * std::pow(strain / 200.0, f.beta) * std::pow(E / 3000.0, f.gamma);
  const double a = std::exp(f.alpha0);
  const double expected = std::pow(std::pow(0.1, 1 / a) + 0.05 / (3.0 * MNp), a);
  EXPECT_NEAR(damage_after_block(f, 0.1, 0.05, strain, E, Ei, T, 3.0), expected, 1e-15);
  EXPECT_DOUBLE_EQ(damage_after_block(f, 0.1, 0.05, -20.0, E, Ei, T, 3.0), 0.1);  // compression
  EXPECT_DOUBLE_EQ(damage_after_block(f, 0.1, 1e6, strain, E, Ei, T, 3.0), kDefaultMaxDamage);
  EXPECT_DOUBLE_EQ(damage_after_block(f, 0.1, 1e6, strain, E, Ei, T, 3.0, 0.9), 0.9);
}

// A forward-mode dual number with the interface of a Ceres Jet that the templates use.
struct Dual {
  double a = 0.0;
  double v = 0.0;
  Dual() = default;
  Dual(double x) : a(x) {}  // NOLINT: implicit like ceres::Jet
  Dual(double x, double d) : a(x), v(d) {}
};
inline Dual operator+(Dual x, Dual y) { return {x.a + y.a, x.v + y.v}; }
inline Dual operator-(Dual x, Dual y) { return {x.a - y.a, x.v - y.v}; }
inline Dual operator-(Dual x) { return {-x.a, -x.v}; }
inline Dual operator*(Dual x, Dual y) { return {x.a * y.a, x.v * y.a + x.a * y.v}; }
inline Dual operator/(Dual x, Dual y) { return {x.a / y.a, (x.v * y.a - x.a * y.v) / (y.a * y.a)}; }
inline Dual operator+(Dual x, double y) { return x + Dual(y); }
inline Dual operator+(double x, Dual y) { return Dual(x) + y; }
inline Dual operator-(Dual x, double y) { return x - Dual(y); }
inline Dual operator-(double x, Dual y) { return Dual(x) - y; }
inline Dual operator*(Dual x, double y) { return x * Dual(y); }
inline Dual operator*(double x, Dual y) { return Dual(x) * y; }
inline Dual operator/(Dual x, double y) { return x / Dual(y); }
inline Dual operator/(double x, Dual y) { return Dual(x) / y; }
inline Dual exp(Dual x) { return {std::exp(x.a), std::exp(x.a) * x.v}; }
inline Dual log(Dual x) { return {std::log(x.a), x.v / x.a}; }
inline Dual pow(Dual x, Dual y) { return exp(y * log(x)); }
inline Dual pow(double x, Dual y) { return exp(y * std::log(x)); }
inline Dual pow(Dual x, double y) { return {std::pow(x.a, y), y * std::pow(x.a, y - 1) * x.v}; }

TEST(Beam, TemplatedDamageHasExactDerivatives) {
  const MasterCurve m = top_curve();
  const FatigueModel f0 = top_fatigue();
  const BeamTest b{20.0, 10.0, 300.0, 1.0};
  const BeamCondition cond = beam_condition(m, b);
  FatigueModel base = f0;
  base.delta = 0.2;
  base.alpha1 = 0.003;
  for (int k = 0; k < 6; ++k) {
    auto params = [&](double h) {
      FatigueParameters<double> p = fatigue_parameters(base);
      double* fields[6] = {&p.A, &p.alpha0, &p.alpha1, &p.beta, &p.gamma, &p.delta};
      *fields[k] += h;
      return p;
    };
    FatigueParameters<Dual> pd{base.A, base.alpha0, base.alpha1, base.beta, base.gamma, base.delta, 200.0, 3000.0};
    Dual* dfields[6] = {&pd.A, &pd.alpha0, &pd.alpha1, &pd.beta, &pd.gamma, &pd.delta};
    dfields[k]->v = 1.0;
    for (double cycles : {1e3, 1e5, 3e5}) {
      const Dual w = beam_damage_at_cycles(cond, pd, b, cycles);
      const double h = 1e-6;
      const double fd = (beam_damage_at_cycles(cond, params(h), b, cycles) -
                         beam_damage_at_cycles(cond, params(-h), b, cycles)) / (2 * h);
      EXPECT_NEAR(w.a, beam_damage_at_cycles(cond, fatigue_parameters(base), b, cycles), 1e-15);
      EXPECT_NEAR(w.v, fd, 1e-6 * std::abs(fd) + 1e-12) << "parameter " << k << " cycles " << cycles;
    }
  }
}

// The checked beam functions (the rules of `irme fatigue-test`, for the Python module): the
// damage stays below 1, i.e. the stiffness above the master curve's floor 10^delta.
TEST(Beam, CheckedFunctionsRefuseADamageOfOneOrMore) {
  using irme::test::message_of;
  const MasterCurve m = top_curve();
  const FatigueModel f = top_fatigue();
  const BeamTest b{20.0, 10.0, 400.0, 1.0};
  const BeamCondition cond = beam_condition(m, b);
  const double floor_ratio = std::pow(10.0, -cond.span);  // E/Ei at damage 1
  // above the floor: the unchecked value
  const double ok = 1.01 * floor_ratio;
  EXPECT_EQ(checked_cycles_to_stiffness_ratio(m, f, b, ok), cycles_to_stiffness_ratio(m, f, b, ok));
  // at and below it: refused, naming the field
  for (double ratio : {0.999 * floor_ratio, 0.5 * floor_ratio}) {
    const std::string msg = message_of([&] { checked_cycles_to_stiffness_ratio(m, f, b, ratio); });
    EXPECT_EQ(msg.rfind("--until-stiffness-ratio: stiffness ratio ", 0), 0u) << msg;
    EXPECT_NE(msg.find(">= 1 at 20 C and 10 Hz: the damaged master curve cannot fall below 10^delta"),
              std::string::npos) << msg;
  }
  // the curve: up to the count at damage 1, not past it
  const double n1 = 1e6 * beam_MN_at_damage(cond, fatigue_parameters(f), b, 1.0);
  const std::vector<double> below{1.0, 0.999 * n1};
  const auto pts = checked_beam_response(m, f, b, below);
  EXPECT_LT(pts.back().damage, 1.0);
  EXPECT_GE(pts.back().stiffness_MPa, std::pow(10.0, m.delta));
  const std::vector<double> past{1.0, 1.001 * n1};
  BeamTestFields fields;
  fields.cycles = "cycles";
  const std::string msg = message_of([&] { checked_beam_response(m, f, b, past, fields); });
  EXPECT_EQ(msg.rfind("cycles: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("the beam reaches damage 1 after"), std::string::npos) << msg;
  // the conditions, with the caller's field names
  fields.temperature = "temperature_C";
  EXPECT_EQ(message_of([&] { check_beam_test(f, BeamTest{400.0, 10.0, 400.0, 1.0}, fields); }),
            "temperature_C: temperature must be between -100 C and 300 C, got 400");
  EXPECT_EQ(message_of([&] { check_beam_test(f, BeamTest{20.0, 10.0, 400.0, 0.0}); }),
            "--shift-factor: shift factor must be positive, got 0");
  FatigueModel steep = f;
  steep.alpha0 = 5.0;
  steep.alpha1 = 0.5;
  EXPECT_EQ(message_of([&] { check_beam_test(steep, BeamTest{20.0, 10.0, 400.0, 1.0}); })
                .rfind("/fatigue/alpha0: the damage exponent a = exp(alpha0 + alpha1*T)", 0),
            0u);
}

}  // namespace
}  // namespace irme::materials
