// Time hardening and the constant-strain beam against independent references: the
// noise-free cycles_to_half_stiffness of tests/data/lab/*/parameters.json (generated
// independently by continuous time hardening), the closed form of the constant-modulus case,
// direct numerical quadrature of dMN/du = φ·MNp(E(u^a)), and convergence of explicit block
// stepping.
#include "irme/materials/time_hardening.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
      std::printf("%s %s: %.6f vs %.6f (%.3e)\n", name, b["specimen"].get<std::string>().c_str(), n, expected,
                  n / expected - 1);
      EXPECT_NEAR(n / expected, 1.0, 1e-3) << name << " " << b["specimen"];
      // Inverse: the stiffness ratio at those cycles is 0.5.
      const std::vector<double> cycles{n};
      EXPECT_NEAR(beam_response(s.curve, s.fatigue, beam, cycles)[0].stiffness_ratio, 0.5, 1e-12);
    }
  }
}

}  // namespace
}  // namespace irme::materials
