// Bracket strains from reference-load solves against closed forms: with R reference loads the
// Lagrange interpolation in log load is exact for log strains that are polynomials of degree
// R − 1 in log load, and the linear branch (a reference strain not positive) is exact for strains
// linear in log load; a bracket at a reference load takes that solve bit for bit.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "irme/engine/bracket_strains.hpp"

namespace {

using namespace irme;

// A small responder: the layout (stations × groups × wander × applications) is all the test uses.
engine::GroupResponder layout() {
  response::Structure s;
  s.layers = {{0.15, 5e9, 0.35}, {response::kHalfSpace, 1e8, 0.4}};
  engine::GroupGeometry tandem{{{-0.6, 0.0}, {0.6, 0.0}}, {-0.6, 0.6}};
  engine::GroupGeometry single{{{0.0, 0.0}}, {0.0}};
  const std::vector<engine::StrainStation> stations = {{0.15, 1, engine::StrainComponent::max_principal},
                                                       {0.3, 2, engine::StrainComponent::vertical_compression}};
  response::SolverOptions o;
  o.kernel_order = 8;
  return engine::GroupResponder(s, stations, {tandem, single}, {-0.1, 0.0, 0.1}, 20e3, 700e3, o);
}

TEST(BracketStrains, InterpolationIsExactForPolynomialsInLogLoadAndTheLinearBranch) {
  const auto L = layout();
  const std::vector<double> refs = {8e3, 20e3, 45e3};  // R = 3: exact up to quadratics in ln F
  const std::vector<std::vector<double>> brackets = {{5e3, 8e3, 13e3, 30e3, 45e3, 60e3}, {11e3, 20e3, 37e3}};
  engine::BracketStrains bs(refs, brackets);
  // Output i: ln ε = c_i + p_i ln F + q_i (ln F)² (positive), except every fifth output, where
  // ε = α_i + β_i ln F changes sign inside the range of loads.
  const auto is_linear = [](std::size_t i) { return i % 5 == 3; };
  const auto truth = [&](std::size_t i, double F) {
    const double x = std::log(F), c = 0.3 + 0.01 * double(i), p = 0.7 + 0.02 * double(i % 7), q = -0.03 * double(i % 3);
    if (is_linear(i)) return 40.0 * (x - 9.9) * (1.0 + 0.1 * double(i % 4));
    return std::exp(c + p * x + q * x * x);
  };
  std::vector<std::vector<double>> solved(refs.size(), std::vector<double>(L.size()));
  for (std::size_t r = 0; r < refs.size(); ++r)
    for (std::size_t i = 0; i < L.size(); ++i) solved[r][i] = truth(i, refs[r]);
  bs.update(solved, L);
  int linear_positive = 0, linear_negative = 0;
  for (std::size_t s = 0; s < L.stations(); ++s)
    for (std::size_t g = 0; g < L.groups(); ++g) {
      const auto le = bs.log_strain(s, g);
      const auto e = bs.strain(s, g);
      ASSERT_EQ(static_cast<std::size_t>(le.rows()), brackets[g].size());
      ASSERT_EQ(static_cast<std::size_t>(le.cols()), L.block_size(g));
      for (std::size_t b = 0; b < brackets[g].size(); ++b)
        for (std::size_t c = 0; c < L.block_size(g); ++c) {
          const std::size_t i = L.index(s, g, 0, 0) + c;
          const double want = truth(i, brackets[g][b]);
          const auto bi = static_cast<Eigen::Index>(b), ci = static_cast<Eigen::Index>(c);
          EXPECT_NEAR(e(bi, ci), want, 1e-12 * std::max(1.0, std::fabs(want))) << s << " " << g << " " << b << " " << c;
          if (want > 0.0) {
            EXPECT_NEAR(le(bi, ci), std::log(want), 1e-12 * std::max(1.0, std::fabs(std::log(want))));
          } else {
            EXPECT_EQ(le(bi, ci), -std::numeric_limits<double>::infinity());
          }
          if (is_linear(i)) ++(want > 0.0 ? linear_positive : linear_negative);
        }
    }
  EXPECT_GT(linear_positive, 0);  // the sign change happens inside the spectrum
  EXPECT_GT(linear_negative, 0);
  // A bracket at a reference load is that solve, bit for bit (group 0, bracket 1 = reference 0).
  const auto e = bs.strain(0, 0);
  for (std::size_t c = 0; c < L.block_size(0); ++c) EXPECT_EQ(e(1, static_cast<Eigen::Index>(c)), solved[0][L.index(0, 0, 0, 0) + c]);
}

// With many references (a wide spectrum: 16 loads from 100 N to 40 kN) each bracket takes the
// five nearest: exact for quartics in ln F, and within 0.02 in ln ε of a strain with a sharp knee
// in ln F, which one polynomial through all 16 misses by up to 0.97 (a factor 2.6).
TEST(BracketStrains, ManyReferencesInterpolateLocally) {
  const auto L = layout();
  std::vector<double> refs;
  for (int r = 0; r < 16; ++r) refs.push_back(100.0 * std::pow(400.0, r / 15.0));
  std::vector<double> loads;
  for (int b = 0; b <= 60; ++b) loads.push_back(101.0 * std::pow(395.0, b / 60.0));
  engine::BracketStrains bs(refs, {loads, {5e3}});
  ASSERT_EQ(engine::kInterpolationNodes, 5u);
  const double knee = std::log(2000.0);
  const auto quartic = [](double x) { return 0.2 + 0.9 * x - 0.05 * x * x + 0.004 * x * x * x - 1e-4 * x * x * x * x; };
  const auto kneed = [&](double x) { return 0.9 * x + 0.5 * std::log1p(std::exp(6.0 * (x - knee))); };
  std::vector<std::vector<double>> solved(refs.size(), std::vector<double>(L.size()));
  for (std::size_t r = 0; r < refs.size(); ++r)
    for (std::size_t i = 0; i < L.size(); ++i) solved[r][i] = std::exp(i % 2 ? quartic(std::log(refs[r])) : kneed(std::log(refs[r])));
  bs.update(solved, L);
  double worst_quartic = 0.0, worst_knee = 0.0;
  for (std::size_t s = 0; s < L.stations(); ++s) {
    const auto le = bs.log_strain(s, 0);
    for (std::size_t b = 0; b < loads.size(); ++b)
      for (std::size_t c = 0; c < L.block_size(0); ++c) {
        const std::size_t i = L.index(s, 0, 0, 0) + c;
        const double x = std::log(loads[b]);
        const double err = std::fabs(le(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(c)) - (i % 2 ? quartic(x) : kneed(x)));
        (i % 2 ? worst_quartic : worst_knee) = std::max(i % 2 ? worst_quartic : worst_knee, err);
      }
  }
  EXPECT_LT(worst_quartic, 1e-11);
  EXPECT_LT(worst_knee, 0.02);
  EXPECT_GT(worst_knee, 1e-4);  // the knee is not a quartic: the bound above is the method's, not a formality
}

TEST(BracketStrains, RefusesLoadsThatAreNotPositiveOrRepeated) {
  EXPECT_THROW(engine::BracketStrains({10e3, 10e3}, {{10e3}}), std::invalid_argument);
  EXPECT_THROW(engine::BracketStrains({10e3, 20e3}, {{0.0}}), std::invalid_argument);
  EXPECT_THROW(engine::BracketStrains({-1.0, 20e3}, {{15e3}}), std::invalid_argument);
  EXPECT_THROW(engine::BracketStrains({}, {{15e3}}), std::invalid_argument);
  const auto L = layout();
  engine::BracketStrains bs({10e3, 20e3}, {{15e3}, {15e3}});
  EXPECT_THROW(bs.update({std::vector<double>(L.size())}, L), std::invalid_argument);  // one solve for two loads
}

}  // namespace
