// The planar 2R arm's base parameters against a hand derivation, and `generate --identify`.
#include "craig_2r_dynamics.hpp"           // --regressor (namespace reg_craig_2r)
#include "identify/craig_2r_dynamics.hpp"  // --identify --regressor (namespace ident_craig_2r)

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "regressor.hpp"

namespace {

// Craig's Example 6.6 arm (robots/craig_2r.yaml): two revolute joints with parallel z axes,
// frame {2} at (l1, 0, 0) in {1}, gravity g along -y0. Standard parameters about the link origins.
//
// Hand derivation (Lagrange). Link 1 turns about z0: T1 = 1/2 ZZ1 qd1^2. Link 2's origin moves
// with v = l1 qd1 (-s1, c1, 0) and it turns at (qd1 + qd2) about z; with h2 = (MX2, MY2, MZ2) in
// {2} (MZ2 lies along the axis and drops out),
//   T2 = 1/2 M2 l1^2 qd1^2 + v . (omega x h2) + 1/2 ZZ2 (qd1 + qd2)^2,
//   v . (omega x h2) = l1 (MX2 c2 - MY2 s2) qd1 (qd1 + qd2).
// The heights: U = g [(MX1 + l1 M2) s1 + MY1 c1 + MX2 s12 + MY2 c12].
// So tau depends on the standard parameters only through six combinations,
//   ZZR1 = ZZ1 + l1^2 M2,  MXR1 = MX1 + l1 M2,  MY1,  ZZ2,  MX2,  MY2,
// the other 14 (XX, XY, XZ, YY, YZ, MZ and M1) have no effect, and the equations are
//   tau1 = ZZR1 qdd1 + g c1 MXR1 - g s1 MY1 + (qdd1 + qdd2) ZZ2
//          + [l1 (c2 (2 qdd1 + qdd2) - s2 (2 qd1 qd2 + qd2^2)) + g c12] MX2
//          + [-l1 (s2 (2 qdd1 + qdd2) + c2 (2 qd1 qd2 + qd2^2)) - g s12] MY2,
//   tau2 = (qdd1 + qdd2) ZZ2 + [l1 (c2 qdd1 + s2 qd1^2) + g c12] MX2
//          + [l1 (c2 qd1^2 - s2 qdd1) - g s12] MY2.
// With point masses (MX2 = m2 l2, MY2 = 0, ZZ2 = m2 l2^2, ZZR1 = (m1 + m2) l1^2) this is Craig's
// eq. (6.60). In a horizontal plane (gravity along z) the columns of MXR1 and MY1 vanish and the
// arm has four base parameters, ZZR1, ZZ2, MX2, MY2; with the centre of mass of link 2 on its
// x axis (MY2 = 0) they are the textbook's three (Spong, Hutchinson and Vidyasagar, "Robot
// Modeling and Control", sec. 9.6: theta1 = ZZR1 + ZZ2, theta2 = MX2 l1, theta3 = ZZ2).
std::vector<double> hand_row(int row, const double* q, const double* qd, const double* qdd, double l1,
                             double g) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
  const double a = qdd[0] + qdd[1];
  if (row == 0)
    return {qdd[0],
            g * c1,
            -g * s1,
            a,
            l1 * (c2 * (2 * qdd[0] + qdd[1]) - s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1])) + g * c12,
            -l1 * (s2 * (2 * qdd[0] + qdd[1]) + c2 * (2 * qd[0] * qd[1] + qd[1] * qd[1])) - g * s12};
  return {0, 0, 0, a, l1 * (c2 * qdd[0] + s2 * qd[0] * qd[0]) + g * c12,
          l1 * (c2 * qd[0] * qd[0] - s2 * qdd[0]) - g * s12};
}

}  // namespace

TEST_CASE("craig_2r: the six base parameters and the regressor equal the hand derivation",
          "[regressor][craig_2r]") {
  namespace ns = reg_craig_2r;
  const std::vector<std::string> names(ns::base_parameter_names,
                                       ns::base_parameter_names + ns::num_base_parameters);
  REQUIRE(names == std::vector<std::string>{"ZZR1", "MXR1", "MY1", "ZZ2", "MX2", "MY2"});
  const auto& v = codegen_test::kRegressorValues;
  ns::Parameters<double> p{};
  p.m1 = v.at("m1"), p.m2 = v.at("m2"), p.l1 = v.at("l1"), p.l2 = v.at("l2"), p.g = v.at("g");
  // The grouping formulas: beta of each unit standard vector.
  REQUIRE(ns::num_standard_parameters == 20);
  auto index = [](const std::string& n) {
    for (int k = 0; k < ns::num_standard_parameters; ++k)
      if (ns::standard_parameter_names[k] == n) return k;
    FAIL("no standard parameter " << n);
    return -1;
  };
  for (int k = 0; k < ns::num_standard_parameters; ++k) {
    double e[20] = {}, beta[6];
    e[k] = 1;
    ns::base_parameters_from_standard(p, e, beta);
    const std::string s = ns::standard_parameter_names[k];
    const double l1 = p.l1;
    const std::vector<double> want =
        s == "ZZ1"   ? std::vector<double>{1, 0, 0, 0, 0, 0}
        : s == "MX1" ? std::vector<double>{0, 1, 0, 0, 0, 0}
        : s == "MY1" ? std::vector<double>{0, 0, 1, 0, 0, 0}
        : s == "M2"  ? std::vector<double>{l1 * l1, l1, 0, 0, 0, 0}
        : s == "ZZ2" ? std::vector<double>{0, 0, 0, 1, 0, 0}
        : s == "MX2" ? std::vector<double>{0, 0, 0, 0, 1, 0}
        : s == "MY2" ? std::vector<double>{0, 0, 0, 0, 0, 1}
                     : std::vector<double>{0, 0, 0, 0, 0, 0};
    INFO(s);
    for (int b = 0; b < 6; ++b) CHECK(beta[b] == Approx(want[b]).margin(1e-15));
  }
  CHECK(index("M2") == 19);
  // Y against the hand regressor at random states.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int t = 0; t < 100; ++t) {
    const double q[2] = {u(rng), u(rng)}, qd[2] = {u(rng), u(rng)}, qdd[2] = {u(rng), u(rng)};
    double Y[12];
    ns::regressor(p, q, qd, qdd, Y);
    for (int i = 0; i < 2; ++i) {
      const auto want = hand_row(i, q, qd, qdd, p.l1, p.g);
      for (int k = 0; k < 6; ++k) worst = std::max(worst, std::fabs(Y[6 * i + k] - want[k]));
    }
  }
  CHECK(worst < 1e-13);
  // The model's own values: point masses at the link ends.
  double beta[6];
  ns::base_parameters(p, beta);
  const double m1 = p.m1, m2 = p.m2, l1 = p.l1, l2 = p.l2;
  CHECK(beta[0] == Approx((m1 + m2) * l1 * l1));
  CHECK(beta[1] == Approx((m1 + m2) * l1));
  CHECK(beta[2] == 0);
  CHECK(beta[3] == Approx(m2 * l2 * l2));
  CHECK(beta[4] == Approx(m2 * l2));
  CHECK(beta[5] == 0);
}

TEST_CASE("generate --identify: the standard parameters are members of Parameters",
          "[regressor][identify]") {
  namespace id = ident_craig_2r;
  namespace ns = reg_craig_2r;
  const auto& v = codegen_test::kRegressorValues;
  const double m1 = v.at("m1"), m2 = v.at("m2"), l1 = v.at("l1"), l2 = v.at("l2");
  ns::Parameters<double> p{};
  p.m1 = m1, p.m2 = m2, p.l1 = l1, p.l2 = l2, p.g = v.at("g");
  // The same arm as standard parameters: a point mass m at (l, 0, 0) has MX = m l,
  // YY = ZZ = m l^2 about the origin; and some values no torque depends on (XX, M1, ...).
  id::Parameters<double> s{};
  s.l1 = l1, s.l2 = l2, s.g = v.at("g"), s.m1 = 7, s.m2 = 9;  // m1, m2 are unused now
  s.XX1 = 0.3, s.XY1 = -0.1, s.YY1 = m1 * l1 * l1, s.ZZ1 = m1 * l1 * l1, s.MX1 = m1 * l1, s.M1 = m1;
  s.XX2 = 0.2, s.YZ2 = 0.05, s.YY2 = m2 * l2 * l2, s.ZZ2 = m2 * l2 * l2, s.MX2 = m2 * l2;
  s.MZ2 = 0.4, s.M2 = m2;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int t = 0; t < 100; ++t) {
    const double q[2] = {u(rng), u(rng)}, qd[2] = {u(rng), u(rng)}, qdd[2] = {u(rng), u(rng)};
    double a[2], b[2], Y[2 * id::num_base_parameters], beta[id::num_base_parameters];
    ns::inverse_dynamics(p, q, qd, qdd, a);
    id::inverse_dynamics(s, q, qd, qdd, b);
    id::regressor(s, q, qd, qdd, Y);
    id::base_parameters(s, beta);
    for (int i = 0; i < 2; ++i) {
      double yb = 0;
      for (int k = 0; k < id::num_base_parameters; ++k) yb += Y[i * id::num_base_parameters + k] * beta[k];
      worst = std::max({worst, std::fabs(a[i] - b[i]) / (1 + std::fabs(a[i])),
                        std::fabs(yb - b[i]) / (1 + std::fabs(a[i]))});
    }
  }
  CHECK(id::num_base_parameters == ns::num_base_parameters);
  CHECK(worst < 1e-13);
}
