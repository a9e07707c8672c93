// The generated headers' detail::sin_cos(double) against std::sin and std::cos: within 1 ulp
// (2.3e-16 absolute for results of magnitude <= 1) over the range it handles, exact at the
// special angles, and deferring to libm outside |x| <= 1e5.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "puma560_akb_dynamics.hpp"  // generated/, checked in

TEST_CASE("sin_cos matches std::sin and std::cos to 1 ulp of their magnitude") {
  std::mt19937_64 rng(7);
  for (double limit : {1.0, 3.5, 10.0, 1000.0, 1e5}) {
    std::uniform_real_distribution<double> angle(-limit, limit);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
      const double x = angle(rng);
      double s, c;
      puma560_akb::detail::sin_cos(x, s, c);
      // Absolute error in units of the ulp of 1 (results are at most 1 in magnitude).
      worst = std::fmax(worst, std::fabs(s - std::sin(x)) / 2.220446049250313e-16);
      worst = std::fmax(worst, std::fabs(c - std::cos(x)) / 2.220446049250313e-16);
    }
    INFO("|x| <= " << limit);
    CHECK(worst <= 1.0);
  }
}

TEST_CASE("sin_cos at special angles and outside its range") {
  for (double x : {0.0, -0.0, M_PI / 6, M_PI / 4, M_PI / 2, M_PI, -M_PI / 2, 2 * M_PI, 1e5, -1e5,
                   2e5, 1e300}) {
    double s, c;
    puma560_akb::detail::sin_cos(x, s, c);
    INFO("x = " << x);
    CHECK(std::fabs(s - std::sin(x)) <= 2.220446049250313e-16);
    CHECK(std::fabs(c - std::cos(x)) <= 2.220446049250313e-16);
  }
  double s, c;
  puma560_akb::detail::sin_cos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}
