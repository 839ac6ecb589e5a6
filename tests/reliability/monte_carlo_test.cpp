// Monte Carlo design on a small project (tests/data/design-mc): byte-identical outputs for any
// thread count, samples applied to the right fields, statistics consistent with the realisations'
// own ages at failure.
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/reliability/monte_carlo.hpp"

namespace rl = irme::reliability;

namespace {
const std::string kProject = std::string(IRME_TEST_DATA_DIR) + "/design-mc/project.json";
// 4 years keep the suite fast; 8 realisations.
const std::vector<std::string> kSets = {"/time/design_life_years=4", "/variability/realisations=8",
                                        "/traffic/volume/first_year_daily_trucks=4000"};

std::map<std::string, std::string> files_of(const std::vector<irme::io::OutputFile>& f) {
  std::map<std::string, std::string> m;
  for (const auto& x : f) m[x.name.string()] = x.content;
  return m;
}
}  // namespace

TEST(MonteCarlo, OutputsAreByteIdenticalForAnyThreadCount) {
  const auto rp = rl::read_reliability_project(kProject, kSets);
  ASSERT_TRUE(rp.variability.has_value());
  EXPECT_EQ(rp.variability->realisations, 8);
  rl::MonteCarloOptions o;
  o.realisations = 8;
  o.seed = 11;
  std::map<std::string, std::string> first;
  for (unsigned t : {1u, 2u, 3u}) {
    o.threads = t;
    const auto r = rl::run_monte_carlo(rp.design, *rp.variability, o);
    ASSERT_TRUE(r.usable) << r.message;
    const auto files = files_of(rl::monte_carlo_outputs(rp.design, r));
    for (const char* name : {"reliability.csv", "realisations.csv", "summary.json", "reliability.svg", "bands.svg", "distress.csv"})
      ASSERT_TRUE(files.count(name)) << name;
    if (first.empty()) first = files;
    else EXPECT_EQ(files, first) << "threads " << t;
  }
  // Another seed gives other samples.
  o.seed = 12;
  o.threads = 2;
  const auto other = files_of(rl::monte_carlo_outputs(rp.design, rl::run_monte_carlo(rp.design, *rp.variability, o)));
  EXPECT_NE(other.at("realisations.csv"), first.at("realisations.csv"));
}

TEST(MonteCarlo, StatisticsAgreeWithTheRealisations) {
  const auto rp = rl::read_reliability_project(kProject, kSets);
  rl::MonteCarloOptions o;
  o.realisations = 8;
  o.seed = 3;
  o.threads = 2;
  const auto r = rl::run_monte_carlo(rp.design, *rp.variability, o);
  ASSERT_TRUE(r.usable) << r.message;
  const auto& rep = r.report;
  ASSERT_EQ(rep.outcomes.size(), 8u);
  // Each realisation rerun on its own, on the mean run's grids, gives the same outcome (nothing
  // depends on the other realisations); on its own grids, the same to 1e-5.
  irme::design::DesignRunOptions mean_grids;
  mean_grids.grids = std::make_shared<irme::design::SharedGrids>();
  ASSERT_TRUE(irme::design::run_design(rp.design, mean_grids).usable);
  for (std::size_t i : {0u, 5u}) {
    const auto pi = rl::realisation_project(rp.design, rl::sample_realisation(*rp.variability, {0.11, 0.3, INFINITY}, 3, i));
    const auto alone = rl::outcome_of(irme::design::run_design(pi, mean_grids));
    EXPECT_EQ(alone.pwc_percent, rep.outcomes[i].pwc_percent) << i;
    EXPECT_EQ(alone.life_cracking_years, rep.outcomes[i].life_cracking_years) << i;
    const auto own = rl::outcome_of(irme::design::run_design(pi));
    ASSERT_EQ(own.pwc_percent.size(), alone.pwc_percent.size());
    for (std::size_t k = 0; k < own.pwc_percent.size(); ++k)
      EXPECT_NEAR(own.pwc_percent[k], alone.pwc_percent[k], 1e-5 * std::fabs(own.pwc_percent[k])) << i << " " << k;
  }
  // The failure fraction at each increment is the share of realisations whose PWC or rut
  // reached its limit by then.
  std::size_t failing = 0;
  for (std::size_t k = 0; k < rep.age_years.size(); ++k) {
    std::size_t n = 0;
    for (const auto& out : rep.outcomes) {
      bool f = false;
      for (std::size_t j = 0; j <= k; ++j) f = f || out.pwc_percent[j] >= 10.0 || out.rut_m[j] >= 0.0125;
      n += f;
    }
    EXPECT_DOUBLE_EQ(rep.statistics.p_either[k], n / 8.0) << k;
    failing = n;
  }
  EXPECT_GT(failing, 0u);  // the case is meant to fail in some realisations
  EXPECT_LT(failing, 8u);
  EXPECT_DOUBLE_EQ(rep.statistics.either.reliability_at_design_life, 1.0 - failing / 8.0);
  // The samples went into the realisations' projects.
  const auto& s = rep.samples[2];
  const auto p2 = rl::realisation_project(rp.design, s);
  EXPECT_EQ(p2.layers[0].spec.thickness_m, s.thickness_m[0]);
  EXPECT_NE(s.thickness_m[0], 0.11);
  EXPECT_DOUBLE_EQ(p2.layers[0].modulus_factor, rp.design.layers[0].modulus_factor * s.modulus_factor[0]);
  EXPECT_DOUBLE_EQ(p2.layers[2].spec.unbound.E0_Pa, rp.design.layers[2].spec.unbound.E0_Pa * s.modulus_factor[2]);
  EXPECT_EQ(p2.layers[2].spec.thickness_m, rp.design.layers[2].spec.thickness_m);
  EXPECT_EQ(p2.shift_factor, rp.design.shift_factor);  // no shift_factor_sdf in the project
  // reliability.csv has the columns.
  const auto t = irme::io::parse_csv(files_of(rl::reliability_outputs(rep)).at("reliability.csv"), "reliability.csv");
  const std::vector<std::string> head = {"increment", "date", "age_years", "p_cracking", "p_rutting", "p_either",
                                         "pwc_percent_q10", "pwc_percent_q50", "pwc_percent_q90", "rut_mm_q10", "rut_mm_q50", "rut_mm_q90"};
  EXPECT_EQ(t.header, head);
  EXPECT_EQ(t.rows.size(), rep.age_years.size());
}

TEST(MonteCarlo, BadVariabilityIsAnInputError) {
  EXPECT_THROW(rl::read_reliability_project(kProject, {"/variability/layers/AC/thickness_cov=-0.1"}), irme::InputError);
  EXPECT_THROW(rl::read_reliability_project(kProject, {"/variability/realisations=-3"}), irme::InputError);
  EXPECT_THROW(rl::read_reliability_project(kProject, {"/variability/extra=1"}), irme::InputError);
  // The test project carries the block.
  const auto plain = rl::read_reliability_project(kProject, {});
  EXPECT_TRUE(plain.variability.has_value());
}
