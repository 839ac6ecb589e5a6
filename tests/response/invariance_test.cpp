// Properties the brief requires besides the reference values: results independent of the other
// points of the run and of the unit system; identical layers equal the half-space; ResponseModel
// equals solve(); ν = 0.5 and 1:1000 modulus ratios stay finite and satisfy the interface
// conditions; closed forms of the homogeneous half-space on the load axis.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "reference_cases.hpp"

namespace {

using namespace irme::test;

// |a − b| ≤ tol·max(|b|, 1 % of `scale`) for every quantity of every family.
void expect_same(const std::vector<r::PointResponse>& a, const std::vector<r::PointResponse>& b, double tol,
                 const std::string& what, const double unit[3] = nullptr) {
  ASSERT_EQ(a.size(), b.size());
  for (int f = 0; f < 3; ++f) {
    const double u = unit ? unit[f] : 1.0;
    double scale = 0.0;
    for (const auto& p : b) for (double v : family_values(p, f)) scale = std::max(scale, std::fabs(v));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto va = family_values(a[i], f), vb = family_values(b[i], f);
      for (std::size_t k = 0; k < va.size(); ++k) {
        const double x = va[k] * u, y = vb[k];
        EXPECT_LE(std::fabs(x - y), tol * std::max(std::fabs(y), 0.01 * scale))
            << what << " point " << i << " family " << f << " item " << k << ": " << x << " vs " << y;
      }
    }
  }
}

ReferenceCase reference(const std::string& id) {
  const json all = load_reference_json();
  for (const auto& c : all.at("cases")) {
    if (c.at("id").get<std::string>() == id) return to_case(c);
  }
  throw std::runtime_error("no case " + id);
}

TEST(Invariance, OtherPointsDoNotChangeResults) {
  for (const char* id : {"C03_hvs_5layer_dual", "C09_hvs_full_slip_hma", "C10a_partial_slip_k1e9"}) {
    const ReferenceCase rc = reference(id);
    const auto all = r::solve(rc.structure, rc.loads, rc.points);
    for (std::size_t p = 0; p < rc.points.size(); ++p) {
      // Each point alone, and together with a far, shallow point that needs a fine grid.
      std::vector<r::EvaluationPoint> pts = {rc.points[p]};
      const auto alone = r::solve(rc.structure, rc.loads, pts);
      pts.push_back({3.0, 0.7, 0.004, 0});
      const auto with_other = r::solve(rc.structure, rc.loads, pts);
      expect_same(alone, {all[p]}, 1e-9, std::string(id) + " alone");
      expect_same({with_other[0]}, {all[p]}, 1e-9, std::string(id) + " with another point");
    }
  }
}

// Every double of a response, for a bit-for-bit comparison.
std::vector<double> all_values(const r::PointResponse& p) {
  std::vector<double> v;
  for (int f = 0; f < 3; ++f) for (double x : family_values(p, f)) v.push_back(x);
  return v;
}

void expect_bit_identical(const r::PointResponse& a, const r::PointResponse& b, const std::string& what) {
  const auto va = all_values(a), vb = all_values(b);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t k = 0; k < va.size(); ++k) {
    // EXPECT_EQ on doubles is exact (not ULP-tolerant); -0.0 == 0.0 is accepted.
    EXPECT_EQ(va[k], vb[k]) << what << " item " << k;
  }
  EXPECT_EQ(a.layer, b.layer) << what;
}

// Each point's answer is the same to the last bit whichever other points are solved with it:
// deeper points (which need a narrower first wavenumber panel), far shallow points, points at the
// surface and on interfaces, in a one-shot solve and in a ResponseModel with new moduli.
TEST(Invariance, AddedPointsLeaveEachAnswerBitIdentical) {
  for (const char* id : {"C01_boussinesq", "C03_hvs_5layer_dual", "C08_thin_layers", "C09_hvs_full_slip_hma",
                         "C10a_partial_slip_k1e9"}) {
    const ReferenceCase rc = reference(id);
    double depth = 0.0;
    for (std::size_t i = 0; i + 1 < rc.structure.layers.size(); ++i) depth += rc.structure.layers[i].thickness_m;
    const std::vector<r::EvaluationPoint> extra = {
        {0.1, 0.0, 12.0, 0},                    // far below the structure (old grid followed it)
        {0.0, 0.3, 3.0 + 4.0 * depth, 0},       // another deep one
        {3.0, 0.7, 0.004, 0},                   // far and shallow
        {0.5, 0.0, 0.0, 0},                     // surface
        {2.0, 0.1, 2e-4, 0},                    // near-surface split pair
        {0.05, 0.02, depth, 0}};                // on the last interface
    const auto all = r::solve(rc.structure, rc.loads, rc.points);
    auto more = rc.points;
    more.insert(more.begin(), extra.begin(), extra.end());
    const auto with_more = r::solve(rc.structure, rc.loads, more);
    for (std::size_t p = 0; p < rc.points.size(); ++p) {
      const auto alone = r::solve(rc.structure, rc.loads, {rc.points[p]});
      expect_bit_identical(alone[0], all[p], std::string(id) + " alone, point " + std::to_string(p));
      expect_bit_identical(with_more[extra.size() + p], all[p],
                           std::string(id) + " with deep and far points, point " + std::to_string(p));
    }
    // The extra points themselves do not depend on the case's points either.
    for (std::size_t e = 0; e < extra.size(); ++e) {
      const auto alone = r::solve(rc.structure, rc.loads, {extra[e]});
      expect_bit_identical(alone[0], with_more[e], std::string(id) + " extra point " + std::to_string(e));
    }
    // A ResponseModel with new moduli (including a grid laid out again: asphalt × 20).
    for (double f : {0.5, 20.0}) {
      r::Structure u = rc.structure;
      u.layers[0].modulus_Pa *= f;
      const r::ResponseModel m_all(rc.structure, rc.loads, rc.points), m_more(rc.structure, rc.loads, more);
      const auto a = m_all.solve(u), b = m_more.solve(u);
      for (std::size_t p = 0; p < rc.points.size(); ++p) {
        expect_bit_identical(b[extra.size() + p], a[p],
                             std::string(id) + " model x" + std::to_string(f) + ", point " + std::to_string(p));
      }
    }
  }
}

TEST(Invariance, UnitSystemDoesNotChangeResults) {
  // The same problem in mm, N, MPa (N/mm²) and MPa/mm.
  for (const char* id : {"C03_hvs_5layer_dual", "C08_thin_layers", "C10a_partial_slip_k1e9"}) {
    const ReferenceCase rc = reference(id);
    ReferenceCase mm = rc;
    for (auto& L : mm.structure.layers) {
      L.thickness_m *= 1e3;
      L.modulus_Pa *= 1e-6;
      L.interface_below.spring_stiffness_Pa_per_m *= 1e-9;
    }
    for (auto& l : mm.loads) {
      l.x_m *= 1e3;
      l.y_m *= 1e3;
      l.radius_m *= 1e3;
      l.pressure_Pa *= 1e-6;
    }
    for (auto& p : mm.points) {
      p.x_m *= 1e3;
      p.y_m *= 1e3;
      p.z_m *= 1e3;
    }
    const auto si = r::solve(rc.structure, rc.loads, rc.points);
    const auto in_mm = r::solve(mm.structure, mm.loads, mm.points);
    const double to_si[3] = {1e-3, 1e6, 1.0};  // mm -> m, MPa -> Pa, strain
    expect_same(in_mm, si, 1e-9, std::string(id) + " in mm/MPa", to_si);
  }
}

TEST(Invariance, ResponseModelEqualsSolveAndFollowsNewModuli) {
  const ReferenceCase rc = reference("C03_hvs_5layer_dual");
  const r::ResponseModel model(rc.structure, rc.loads, rc.points);
  expect_same(model.solve(rc.structure), r::solve(rc.structure, rc.loads, rc.points), 1e-12, "same moduli");
  // New moduli and interfaces: the cached geometry must give what a fresh solve gives.
  r::Structure s = rc.structure;
  s.layers[0].modulus_Pa = 2.0e9;
  s.layers[1].modulus_Pa = 12.0e9;
  s.layers[3].poisson = 0.45;
  s.layers[0].interface_below = r::Interface::shear_spring(5e8);
  expect_same(model.solve(s), r::solve(s, rc.loads, rc.points), 1e-8, "new moduli");
  // Much stiffer and much softer asphalt than at construction (hot to cold days).
  for (double f : {20.0, 0.05, 3.0, 60.0}) {
    r::Structure u = rc.structure;
    u.layers[0].modulus_Pa *= f;
    u.layers[1].modulus_Pa *= f;
    // ×60 (360 GPa) reuses the grid laid out for ×20: still within the brief's 1e-6.
    expect_same(model.solve(u), r::solve(u, rc.loads, rc.points), f > 50.0 ? 1e-6 : 1e-7,
                "asphalt moduli x" + std::to_string(f));
  }
  r::Structure t = s;
  t.layers[2].thickness_m += 0.01;
  EXPECT_THROW(model.solve(t), irme::InputError);
}

// Strains-only models (no displacement integrals, no principal values; what the design engine
// uses) give the stresses and strains of the full model to the last bit, also when the output
// buffer is reused; the full model's values are checked against the references elsewhere.
TEST(Invariance, StrainsOnlyModelGivesTheSameStrainsToTheLastBit) {
  const ReferenceCase rc = reference("C03_hvs_5layer_dual");
  r::SolverOptions o;
  o.displacements = false;
  o.principal_values = false;
  const r::ResponseModel full(rc.structure, rc.loads, rc.points), lean(rc.structure, rc.loads, rc.points, o);
  std::vector<r::PointResponse> buffer;
  r::Structure s = rc.structure;
  for (double f : {1.0, 0.3, 4.0}) {
    s.layers[0].modulus_Pa = rc.structure.layers[0].modulus_Pa * f;
    const auto a = full.solve(s);
    lean.solve(s, buffer);
    ASSERT_EQ(a.size(), buffer.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto& x = a[i].strain;
      const auto& y = buffer[i].strain;
      for (auto [u, v] : {std::pair{x.xx, y.xx}, {x.yy, y.yy}, {x.zz, y.zz}, {x.xy, y.xy}, {x.xz, y.xz}, {x.yz, y.yz}})
        EXPECT_EQ(u, v) << "point " << i << " x" << f;
      EXPECT_EQ(a[i].stress_Pa.zz, buffer[i].stress_Pa.zz);
      EXPECT_EQ(buffer[i].displacement_m[2], 0.0);
      EXPECT_NE(a[i].strain.zz, 0.0);
    }
  }
}

// evaluate_strains (the group responder's path) gives solve()'s strains to the last bit, over
// point ranges in any order, for full and vertical-only points.
TEST(Invariance, EvaluateStrainsGivesTheSolvesStrainsToTheLastBit) {
  const ReferenceCase rc = reference("C03_hvs_5layer_dual");
  auto points = rc.points;
  for (std::size_t i = 0; i < points.size(); i += 2) points[i].vertical_only = true;
  r::SolverOptions o;
  o.displacements = false;
  o.principal_values = false;
  const r::ResponseModel model(rc.structure, rc.loads, points, o);
  r::Structure s = rc.structure;
  for (double f : {1.0, 0.3}) {
    s.layers[0].modulus_Pa = rc.structure.layers[0].modulus_Pa * f;
    const auto a = model.solve(s);
    model.begin(s);
    model.nodes(0, 1);
    std::vector<r::SymmetricTensor> strains;
    const std::size_t half = points.size() / 2;
    model.evaluate_strains(half, points.size(), strains);
    model.evaluate_strains(0, half, strains);
    ASSERT_EQ(strains.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto& x = a[i].strain;
      const auto& y = strains[i];
      for (auto [u, v] : {std::pair{x.xx, y.xx}, {x.yy, y.yy}, {x.zz, y.zz}, {x.xy, y.xy}, {x.xz, y.xz}, {x.yz, y.yz}})
        EXPECT_EQ(u, v) << "point " << i << " x" << f;
      EXPECT_NE(y.zz, 0.0) << i;
    }
  }
}

// Vertical-only points (the design engine's rutting stations) give the full point's vertical
// stress and strain to rounding, at the surface, in the top layer (split and direct), on
// interfaces and in the half-space; the other components are zero.
TEST(Invariance, VerticalOnlyPointsGiveTheFullPointsVerticalStrain) {
  const ReferenceCase rc = reference("C03_hvs_5layer_dual");
  std::vector<r::EvaluationPoint> pts = rc.points;
  for (auto p : rc.points) {
    p.vertical_only = true;
    pts.push_back(p);
  }
  const auto res = r::solve(rc.structure, rc.loads, pts);
  const std::size_t n = rc.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& full = res[i];
    const auto& v = res[n + i];
    EXPECT_NEAR(v.strain.zz, full.strain.zz, 1e-13 * std::fabs(full.strain.zz) + 1e-22) << "point " << i;
    EXPECT_NEAR(v.stress_Pa.zz, full.stress_Pa.zz, 1e-13 * std::fabs(full.stress_Pa.zz) + 1e-9) << "point " << i;
    EXPECT_EQ(v.strain.xx, 0.0);
    EXPECT_EQ(v.strain.xz, 0.0);
    EXPECT_EQ(v.principal_strain[2], 0.0);
    EXPECT_EQ(v.displacement_m[2], full.displacement_m[2]);
  }
}

TEST(Invariance, IdenticalLayersEqualTheHalfSpace) {
  const ReferenceCase rc = reference("C01_boussinesq");
  const auto half = r::solve(rc.structure, rc.loads, rc.points);
  r::Structure stack;
  for (double h : {0.05, 0.1, 0.2, 0.4}) stack.layers.push_back({h, 1e8, 0.35, r::Interface::bonded()});
  stack.layers.push_back({r::kHalfSpace, 1e8, 0.35, {}});
  auto pts = rc.points;
  for (auto& p : pts) p.layer = 0;
  expect_same(r::solve(stack, rc.loads, pts), half, 1e-8, "stack of identical layers");
}

// Homogeneous half-space on the load axis (Timoshenko & Goodier §138), ν = 0.5 included.
TEST(ClosedForm, HalfSpaceOnTheAxisIncludingIncompressible) {
  for (double nu : {0.2, 0.35, 0.5}) {
    const double E = 2e8, p = 700e3, a = 0.15;
    r::Structure s;
    s.layers = {{r::kHalfSpace, E, nu, {}}};
    std::vector<r::EvaluationPoint> pts;
    for (double z : {0.0, 0.02, 0.1, 0.3, 1.0, 3.0}) pts.push_back({0.0, 0.0, z, 0});
    const auto res = r::solve(s, {{0.0, 0.0, p, a}}, pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double z = pts[i].z_m, R = std::hypot(a, z);
      const double szz = -p * (1.0 - z * z * z / (R * R * R));
      const double srr = -0.5 * p * ((1.0 + 2.0 * nu) - 2.0 * (1.0 + nu) * z / R + z * z * z / (R * R * R));
      const double uz = (1.0 + nu) * p / E * (2.0 * (1.0 - nu) * (R - z) + z * (1.0 - z / R));
      EXPECT_NEAR(res[i].stress_Pa.zz, szz, 1e-7 * p) << "nu " << nu << " z " << z;
      EXPECT_NEAR(res[i].stress_Pa.xx, srr, 1e-7 * p) << "nu " << nu << " z " << z;
      EXPECT_NEAR(res[i].stress_Pa.yy, srr, 1e-7 * p) << "nu " << nu << " z " << z;
      EXPECT_NEAR(res[i].displacement_m[2], uz, 1e-7 * (2.0 * p * a / E)) << "nu " << nu << " z " << z;
    }
  }
}

// 1:1000 modulus ratios either way, ν = 0.5, frictionless and spring interfaces: results are
// finite, bonded interfaces transmit u and (σ_zz, σ_xz), frictionless ones carry no shear, springs
// obey τ = k·(u_x,lower − u_x,upper), and the result is converged (tighter tolerance agrees).
TEST(Extremes, ModulusRatiosAndInterfaces) {
  const double p = 700e3, a = 0.15;
  const std::vector<r::CircularLoad> loads = {{0.0, 0.0, p, a}, {0.35, 0.0, p, a}};
  struct Variant { double E1, E2, E3, nu; r::Interface i1; };
  const std::vector<Variant> variants = {
      {1e10, 1e7, 1e7, 0.35, r::Interface::bonded()},     // 1000:1 stiff over soft
      {1e7, 1e10, 1e10, 0.35, r::Interface::bonded()},    // 1:1000 soft over stiff
      {1e10, 1e7, 1e10, 0.5, r::Interface::bonded()},     // incompressible sandwich
      {5e9, 5e6, 5e6, 0.5, r::Interface::frictionless()},
      {5e9, 1e8, 5e7, 0.4, r::Interface::shear_spring(2e8)}};
  for (const auto& v : variants) {
    r::Structure s;
    s.layers = {{0.12, v.E1, v.nu, v.i1}, {0.3, v.E2, v.nu, {}}, {r::kHalfSpace, v.E3, v.nu, {}}};
    std::vector<r::EvaluationPoint> pts;
    for (double x : {0.0, 0.2, 0.6}) {
      pts.push_back({x, 0.1, 0.12, 1});
      pts.push_back({x, 0.1, 0.12, 2});
      pts.push_back({x, 0.1, 0.42, 2});
      pts.push_back({x, 0.1, 0.42, 3});
      pts.push_back({x, 0.1, 0.0, 1});
      pts.push_back({x, 0.1, 0.06, 1});
    }
    const auto res = r::solve(s, loads, pts);
    r::SolverOptions tight;
    tight.relative_tolerance = 1e-12;
    expect_same(res, r::solve(s, loads, pts, tight), 1e-6, "converged");
    double ds = 0, du = 0;
    for (const auto& x : res) {
      for (int f = 0; f < 3; ++f) for (double y : family_values(x, f)) ASSERT_TRUE(std::isfinite(y));
      ds = std::max(ds, std::fabs(x.stress_Pa.zz));
      du = std::max(du, std::fabs(x.displacement_m[2]));
    }
    for (std::size_t i = 0; i < pts.size(); i += 6) {
      for (std::size_t j : {i, i + 2}) {  // upper side j, lower side j + 1
        const auto &up = res[j], &lo = res[j + 1];
        EXPECT_NEAR(up.stress_Pa.zz, lo.stress_Pa.zz, 1e-6 * ds);
        EXPECT_NEAR(up.stress_Pa.xz, lo.stress_Pa.xz, 1e-6 * ds);
        EXPECT_NEAR(up.displacement_m[2], lo.displacement_m[2], 1e-6 * du);
        const r::Interface& itf = s.layers[j == i ? 0 : 1].interface_below;
        if (itf.type == r::InterfaceType::bonded) {
          EXPECT_NEAR(up.displacement_m[0], lo.displacement_m[0], 1e-6 * du);
        } else if (itf.type == r::InterfaceType::frictionless) {
          EXPECT_NEAR(up.stress_Pa.xz, 0.0, 1e-6 * ds);
        } else {
          const double slip = lo.displacement_m[0] - up.displacement_m[0];
          EXPECT_NEAR(lo.stress_Pa.xz, itf.spring_stiffness_Pa_per_m * slip, 1e-6 * ds);
        }
      }
    }
  }
}

TEST(Extremes, SpringLimitsAreBondedAndFrictionless) {
  const ReferenceCase rc = reference("C10a_partial_slip_k1e9");
  r::Structure s = rc.structure;
  s.layers[0].interface_below = r::Interface::bonded();
  const auto bonded = r::solve(s, rc.loads, rc.points);
  s.layers[0].interface_below = r::Interface::frictionless();
  const auto slip = r::solve(s, rc.loads, rc.points);
  s.layers[0].interface_below = r::Interface::shear_spring(0.0);
  expect_same(r::solve(s, rc.loads, rc.points), slip, 1e-12, "k = 0");
  s.layers[0].interface_below = r::Interface::shear_spring(1e20);
  expect_same(r::solve(s, rc.loads, rc.points), bonded, 1e-6, "k = 1e20");
}

TEST(Validation, BadInputNamesTheField) {
  r::Structure s;
  s.layers = {{0.1, 3e9, 0.35, {}}, {r::kHalfSpace, 1e8, 0.35, {}}};
  const std::vector<r::CircularLoad> loads = {r::CircularLoad::from_force_pressure(0, 0, 40e3, 700e3)};
  const auto fails_with = [&](const r::Structure& st, const std::vector<r::CircularLoad>& ld,
                              const std::vector<r::EvaluationPoint>& pts, const std::string& where) {
    try {
      r::solve(st, ld, pts);
      ADD_FAILURE() << "no error for " << where;
    } catch (const irme::InputError& e) {
      EXPECT_EQ(e.where(), where) << e.what();
    }
  };
  r::Structure bad = s;
  bad.layers[0].poisson = 0.6;
  fails_with(bad, loads, {{0, 0, 0.1, 0}}, "/layers/0/poisson");
  bad = s;
  bad.layers[0].thickness_m = -0.1;
  fails_with(bad, loads, {{0, 0, 0.1, 0}}, "/layers/0/thickness");
  bad = s;
  bad.layers[1].modulus_Pa = 0.0;
  fails_with(bad, loads, {{0, 0, 0.1, 0}}, "/layers/1/modulus");
  fails_with(s, {}, {{0, 0, 0.1, 0}}, "/loads");
  fails_with(s, loads, {{0, 0, -0.01, 0}}, "/points/0/z");
  fails_with(s, loads, {{0, 0, 0.05, 2}}, "/points/0/layer");
  // On the interface both layers are allowed, and the material follows the choice.
  const auto r2 = r::solve(s, loads, {{0, 0, 0.1 + 5e-10, 1}, {0, 0, 0.1, 2}});
  EXPECT_EQ(r2[0].layer, 1);
  EXPECT_EQ(r2[1].layer, 2);
  EXPECT_NEAR(r2[0].stress_Pa.zz, r2[1].stress_Pa.zz, 1e-6 * 700e3);
}

}  // namespace

namespace {

// Points very close to the surface (interpolated below 1e-4·min(a, h1)) join continuously the
// directly integrated ones just deeper and the exact surface values, and cost no more.
TEST(NearSurface, ContinuousAcrossTheInterpolationDepth) {
  const ReferenceCase rc = reference("C03_hvs_5layer_dual");
  std::vector<r::EvaluationPoint> pts;
  for (double y : {0.1525, 0.0, 0.3}) {
    for (double z : {0.0, 1e-8, 5e-6, 7e-6, 1e-5}) pts.push_back({0.02, y, z, 0});
  }
  const auto res = r::solve(rc.structure, rc.loads, pts);
  for (std::size_t i = 0; i < pts.size(); i += 5) {
    for (std::size_t k = 1; k < 5; ++k) {
      const double dz = pts[i + k].z_m;
      // σ_zz at the surface is exact; nearby it may change by O(dz/a)·p only.
      EXPECT_NEAR(res[i + k].stress_Pa.zz, res[i].stress_Pa.zz, 690e3 * 20.0 * dz / 0.096 + 1e-3);
      EXPECT_NEAR(res[i + k].stress_Pa.xx, res[i].stress_Pa.xx, 1.2e6 * 50.0 * dz / 0.096 + 1e-3);
      EXPECT_NEAR(res[i + k].displacement_m[2], res[i].displacement_m[2], 2e-4 * 10.0 * dz / 0.096 + 1e-12);
    }
  }
}

}  // namespace

namespace {

// Loads of different radii superpose: the response to both equals the sum of the responses to
// each alone (displacements and stresses are linear in the loads).
TEST(Superposition, LoadsOfDifferentRadii) {
  const ReferenceCase rc = reference("C04_4layer_single");
  const auto l1 = r::CircularLoad::from_force_radius(0.0, 0.0, 40e3, 0.12);
  const auto l2 = r::CircularLoad::from_force_pressure(0.3, 0.2, 25e3, 900e3);
  EXPECT_NEAR(l1.force_N(), 40e3, 1e-9);
  EXPECT_NEAR(l2.force_N(), 25e3, 1e-9);
  const auto both = r::solve(rc.structure, {l1, l2}, rc.points);
  const auto a = r::solve(rc.structure, {l1}, rc.points);
  const auto b = r::solve(rc.structure, {l2}, rc.points);
  for (std::size_t i = 0; i < both.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(both[i].displacement_m[k], a[i].displacement_m[k] + b[i].displacement_m[k], 1e-15);
    }
    EXPECT_NEAR(both[i].stress_Pa.xx, a[i].stress_Pa.xx + b[i].stress_Pa.xx, 1e-6);
    EXPECT_NEAR(both[i].stress_Pa.xy, a[i].stress_Pa.xy + b[i].stress_Pa.xy, 1e-6);
    EXPECT_NEAR(both[i].stress_Pa.yz, a[i].stress_Pa.yz + b[i].stress_Pa.yz, 1e-6);
  }
}

}  // namespace
