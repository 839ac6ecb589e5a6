// The README's C++ API example: the response engine called directly, then the cached model that
// the incremental-recursive loop uses when only the moduli change.
// Build: part of the irme build (target irme_example_api); run ./build/irme_example_api
#include <cstdio>
#include <vector>

#include "irme/response/layered_elastic.hpp"

int main() {
  using namespace irme::response;
  Structure s;
  s.layers = {{0.063, 6e9, 0.35},                               // thickness m, E Pa, Poisson's ratio
              {0.084, 8e9, 0.35, Interface::shear_spring(1e9)},  // 1 MPa/mm shear spring below
              {0.274, 3e8, 0.35, Interface::frictionless()},
              {kHalfSpace, 1e8, 0.35}};
  const std::vector<CircularLoad> loads = {CircularLoad::from_force_pressure(0, -0.1525, 20e3, 690e3),
                                           CircularLoad::from_force_pressure(0, 0.1525, 20e3, 690e3)};
  const std::vector<EvaluationPoint> points = {{0, 0.1525, 0.147, 2}};  // bottom of layer 2, under a wheel
  const auto r = solve(s, loads, points);
  std::printf("max principal strain %.6e, deflection %.6e m\n", r[0].principal_strain[2], r[0].displacement_m[2]);

  ResponseModel model(s, loads, points);  // geometry cached: a new set of moduli costs ~70 us
  s.layers[0].modulus_Pa = 9e9;
  const auto r2 = model.solve(s);
  std::printf("top layer at 9 GPa: max principal strain %.6e\n", r2[0].principal_strain[2]);
  return 0;
}
