// Generated code under bad numbers (issue "Trust", part 6; README "Bad input"): NaN and +-Inf
// inputs and a singular M(q). The generated functions are straight-line IEEE 754 arithmetic
// with sin/cos (detail::sin_cos falls back to std::sin/std::cos outside |x| <= 1e5 and for NaN),
// with no branches on values except the Coulomb friction's sign test and no conversion to an
// integer, so there is no undefined behaviour: a NaN input makes every output that depends on it
// NaN, an infinite one makes them Inf or NaN, and a singular M makes forward_dynamics divide by a
// zero pivot, which gives Inf and NaN (IEEE 754 division by zero; GCC and Clang define it, and
// -fsanitize=undefined does not include float-divide-by-zero), never a trap or an exception.
#include "craig_2r_dynamics.hpp"
#include "puma560_dynamics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

static_assert(std::numeric_limits<double>::is_iec559, "the documented behaviour is IEEE 754's");

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Craig's 2R with physical values.
craig_2r::Parameters<double> craig(double m2 = 0.7) { return {1.3, m2, 0.9, 0.55, 9.81}; }

}  // namespace

TEST_CASE("a NaN input makes every output that depends on it NaN, and only those",
          "[trust][bad_numbers]") {
  const auto p = craig();
  double tau[2], M[4], G[2], qdd[2];
  SECTION("q") {
    const double q[2] = {0.3, kNaN}, qd[2] = {0.5, -0.2}, a[2] = {1, 2};
    craig_2r::inverse_dynamics(p, q, qd, a, tau);
    CHECK(std::isnan(tau[0]));
    CHECK(std::isnan(tau[1]));
    craig_2r::mass_matrix(p, q, M);
    CHECK(std::isnan(M[0]));  // M11 = ... + 2 m2 l1 l2 c2
    CHECK(std::isnan(M[1]));
    CHECK(M[3] == Approx(0.7 * 0.55 * 0.55));  // M22 = m2 l2^2 does not depend on q2
    // q1 = NaN: M depends on q2 only, so it stays finite; G depends on both.
    const double q1[2] = {kNaN, 0.4};
    craig_2r::mass_matrix(p, q1, M);
    for (double m : M) CHECK(std::isfinite(m));
    craig_2r::gravity(p, q1, G);
    CHECK(std::isnan(G[0]));
    CHECK(std::isnan(G[1]));
  }
  SECTION("qd, qdd and tau") {
    const double q[2] = {0.3, 0.4}, qd[2] = {kNaN, 0.1}, a[2] = {1, kNaN};
    craig_2r::inverse_dynamics(p, q, qd, a, tau);
    CHECK(std::isnan(tau[0]));
    CHECK(std::isnan(tau[1]));
    const double t[2] = {kNaN, 1.0}, qd0[2] = {0.1, 0.2};
    craig_2r::forward_dynamics(p, q, qd0, t, qdd);  // the LDL^T solve couples both joints
    CHECK(std::isnan(qdd[0]));
    CHECK(std::isnan(qdd[1]));
  }
  SECTION("a parameter") {
    auto bad = p;
    bad.g = kNaN;
    const double q[2] = {0.3, 0.4};
    craig_2r::gravity(bad, q, G);
    CHECK(std::isnan(G[0]));
    CHECK(std::isnan(G[1]));
    craig_2r::mass_matrix(bad, q, M);  // M does not depend on g
    for (double m : M) CHECK(std::isfinite(m));
  }
  SECTION("a model with friction (PUMA 560): Coulomb friction of a NaN velocity is 0") {
    double q[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6}, qd[6] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1},
           a[6] = {0, 0, 0, 0, 0, 0}, t[6], f[6];
    qd[2] = kNaN;
    puma560::inverse_dynamics(q, qd, a, t);
    CHECK(std::isnan(t[2]));
    puma560::friction(qd, f);
    CHECK(std::isnan(f[2]));  // the viscous term B qd
    for (int i : {0, 1, 3, 4, 5}) CHECK(std::isfinite(f[i]));
  }
}

TEST_CASE("an infinite input gives Inf or NaN in the outputs that depend on it",
          "[trust][bad_numbers]") {
  const auto p = craig();
  double tau[2], s[2], c[2];
  SECTION("q: sin and cos of Inf are NaN") {
    const double x[2] = {kInf, -kInf};
    craig_2r::detail::sin_cos(x, s, c);
    for (int i = 0; i < 2; ++i) CHECK((std::isnan(s[i]) && std::isnan(c[i])));
    const double q[2] = {0.3, kInf}, qd[2] = {0.5, -0.2}, a[2] = {1, 2};
    craig_2r::inverse_dynamics(p, q, qd, a, tau);
    CHECK(std::isnan(tau[0]));
    CHECK(std::isnan(tau[1]));
  }
  SECTION("qd: Inf (qd1^2) and NaN (Inf * 0)") {
    const double q[2] = {0.3, 0.4}, qd[2] = {kInf, 0}, a[2] = {0, 0};
    craig_2r::inverse_dynamics(p, q, qd, a, tau);
    CHECK_FALSE(std::isfinite(tau[0]));
    CHECK_FALSE(std::isfinite(tau[1]));
  }
  SECTION("huge finite angles are still finite (std::sin beyond |q| = 1e5)") {
    const double q[2] = {1e300, -1e17}, qd[2] = {0.5, -0.2}, a[2] = {1, 2};
    craig_2r::inverse_dynamics(p, q, qd, a, tau);
    CHECK(std::isfinite(tau[0]));
    CHECK(std::isfinite(tau[1]));
  }
}

TEST_CASE("forward_dynamics with a singular M returns Inf or NaN, without trapping",
          "[trust][bad_numbers]") {
  double qdd[2];
  const double q[2] = {0.3, 0.4}, qd[2] = {0.5, -0.2};
  SECTION("m2 = 0: joint 2 moves no mass (the zero pivot is D2)") {
    const auto p = craig(0.0);
    double M[4];
    craig_2r::mass_matrix(p, q, M);
    CHECK(M[3] == 0);
    const double tau[2] = {1.0, 0.5};
    craig_2r::forward_dynamics(p, q, qd, tau, qdd);
    CHECK_FALSE(std::isfinite(qdd[1]));  // (tau2 - h2) / 0 = +-Inf
    CHECK(std::isnan(qdd[0]));           // qdd1 = ... - L21 qdd2 with L21 = 0: 0 * Inf = NaN
    // tau consistent with the singular M (tau2 = h2 = 0): 0 / 0 = NaN.
    const double consistent[2] = {1.0, 0.0};
    craig_2r::forward_dynamics(p, q, qd, consistent, qdd);
    CHECK(std::isnan(qdd[1]));
  }
  SECTION("m1 = m2 = 0: a massless chain") {
    auto p = craig(0.0);
    p.m1 = 0;
    const double tau[2] = {1.0, 0.5};
    craig_2r::forward_dynamics(p, q, qd, tau, qdd);
    CHECK_FALSE(std::isfinite(qdd[0]));
    CHECK_FALSE(std::isfinite(qdd[1]));
  }
}
