// The generated headers' detail::sin_cos(double) against std::sin and std::cos: within 1 ulp
// of 1 (2.2e-16 absolute) and 2 ulp of the result over the range it handles, exact at the
// special angles, and deferring to libm outside |x| <= 1e5. The array overload the generated
// functions call gives the same bits as the one-angle version, also when some angles are out
// of range.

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

namespace {
// |a - b| in units of the ulp of b.
double ulps(double a, double b) {
  const double m = std::fabs(b);
  return std::fabs(a - b) / (std::nextafter(m, std::numeric_limits<double>::infinity()) - m);
}
}  // namespace

TEST_CASE("sin_cos is within 2 ulp of the result, small angles included") {
  std::mt19937_64 rng(11);
  for (double limit : {1e-9, 1e-4, 0.5, 3.5, 1e5}) {
    std::uniform_real_distribution<double> angle(-limit, limit);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
      const double x = angle(rng);
      double s, c;
      puma560_akb::detail::sin_cos(x, s, c);
      worst = std::fmax(worst, std::fmax(ulps(s, std::sin(x)), ulps(c, std::cos(x))));
    }
    INFO("|x| <= " << limit);
    CHECK(worst <= 2.0);
  }
}

TEST_CASE("the array sin_cos gives the bits of the one-angle version") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int round = 0; round < 3; ++round) {
    double x[5];
    for (double& v : x) v = angle(rng);
    if (round == 1) x[3] = 3e5;  // one angle out of range: libm for it, same bits for the rest
    if (round == 2) x[0] = nan;
    double s[5], c[5];
    puma560_akb::detail::sin_cos(x, s, c);
    for (int i = 0; i < 5; ++i) {
      double s1, c1;
      puma560_akb::detail::sin_cos(x[i], s1, c1);
      INFO("round " << round << ", angle " << i << " = " << x[i]);
      if (std::isnan(x[i])) {
        CHECK((std::isnan(s[i]) && std::isnan(c[i])));
      } else {
        CHECK(s[i] == s1);
        CHECK(c[i] == c1);
      }
    }
  }
}
