// J0/J1 (glibc below 25, Hankel asymptotics above) against libstdc++'s independent
// std::cyl_bessel_j, relative to the envelope sqrt(2/(πx)).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "irme/response/detail/bessel.hpp"

TEST(Bessel, J0J1MatchStdCylBesselJ) {
  double worst = 0.0;
  for (double x = 0.01; x < 3000.0; x *= 1.003) {
    double j0, j1;
    irme::response::detail::bessel_j01(x, j0, j1);
    const double scale = std::min(1.0, std::sqrt(2.0 / (std::numbers::pi * x)));
    worst = std::max(worst, std::fabs(j0 - std::cyl_bessel_j(0.0, x)) / scale);
    worst = std::max(worst, std::fabs(j1 - std::cyl_bessel_j(1.0, x)) / scale);
  }
  EXPECT_LT(worst, 1e-10);  // std::cyl_bessel_j itself is good to ~1e-11 at large x
}
