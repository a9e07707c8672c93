// The runtime helpers the codegen tests rely on: symdyn/runtime/eigen.hpp (Eigen views over raw
// arrays), integrate.hpp (LLT forward dynamics, RK4) and checks.hpp (consistency checks).
//
// Expected values are analytic: a pendulum, a harmonic oscillator and Craig's planar 2R with
// point masses (Craig, Example 6.6, eq. 6.60), written out by hand here. The only generated code
// used is craig_2r's, and only through identities (energy conservation, the same result through
// different helpers).

#include "craig_2r_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "robots.hpp"
#include "symdyn/runtime/checks.hpp"
#include "symdyn/runtime/eigen.hpp"
#include "symdyn/runtime/integrate.hpp"

using namespace codegen_test;
namespace rt = symdyn::rt;

namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// Craig's planar 2R (eq. 6.60) with the test values; gravity along -Y0.
struct Analytic2R {
  double m1 = kValues.at("m1"), m2 = kValues.at("m2"), l1 = kValues.at("l1"), l2 = kValues.at("l2"),
         g = kValues.at("g");
  Mat2 M(const Vec2& q) const {
    const double c2 = std::cos(q(1));
    Mat2 m;
    m(0, 0) = l2 * l2 * m2 + 2 * l1 * l2 * m2 * c2 + l1 * l1 * (m1 + m2);
    m(0, 1) = m(1, 0) = l2 * l2 * m2 + l1 * l2 * m2 * c2;
    m(1, 1) = l2 * l2 * m2;
    return m;
  }
  Vec2 V(const Vec2& q, const Vec2& qd) const {
    const double s2 = std::sin(q(1));
    return {-m2 * l1 * l2 * s2 * qd(1) * qd(1) - 2 * m2 * l1 * l2 * s2 * qd(0) * qd(1),
            m2 * l1 * l2 * s2 * qd(0) * qd(0)};
  }
  Vec2 G(const Vec2& q) const {
    const double c1 = std::cos(q(0)), c12 = std::cos(q(0) + q(1));
    return {m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1, m2 * l2 * g * c12};
  }
  // The Christoffel-symbol Coriolis matrix: with h = -m2 l1 l2 s2,
  // C = [[h qd2, h (qd1 + qd2)], [-h qd1, 0]].
  Mat2 C(const Vec2& q, const Vec2& qd) const {
    const double h = -m2 * l1 * l2 * std::sin(q(1));
    Mat2 c;
    c << h * qd(1), h * (qd(0) + qd(1)), -h * qd(0), 0;
    return c;
  }
  double energy(const Vec2& q, const Vec2& qd) const {
    const double kinetic = 0.5 * qd.dot(M(q) * qd);
    const double potential = g * (m1 * l1 * std::sin(q(0)) + m2 * (l1 * std::sin(q(0)) + l2 * std::sin(q(0) + q(1))));
    return kinetic + potential;
  }
  // Raw-array callables, as a generated header has them.
  auto mass() const {
    return [this](const double* q, double* out) {
      Eigen::Map<Eigen::Matrix<double, 2, 2, Eigen::RowMajor>> m(out);
      m = M(Eigen::Map<const Vec2>(q));
    };
  }
  auto coriolis() const {
    return [this](const double* q, const double* qd, double* out) {
      Eigen::Map<Eigen::Matrix<double, 2, 2, Eigen::RowMajor>> c(out);
      c = C(Eigen::Map<const Vec2>(q), Eigen::Map<const Vec2>(qd));
    };
  }
  auto inverse() const {
    return [this](const double* q, const double* qd, const double* qdd, double* tau) {
      const Eigen::Map<const Vec2> Q(q), QD(qd), QDD(qdd);
      Eigen::Map<Vec2> t(tau);
      t = M(Q) * QDD + V(Q, QD) + G(Q);
    };
  }
  auto forward() const {
    return [this](const double* q, const double* qd, const double* tau, double* qdd) {
      const Eigen::Map<const Vec2> Q(q), QD(qd), T(tau);
      Eigen::Map<Vec2> a(qdd);
      a = M(Q).ldlt().solve(T - V(Q, QD) - G(Q));
    };
  }
};

// Frictionless pendulum: m l^2 qdd + m g l sin q = tau.
struct Pendulum {
  double m = 1.3, l = 0.8, g = 9.81;
  void forward(const double* q, const double* qd, const double* tau, double* qdd) const {
    (void)qd;
    qdd[0] = (tau[0] - m * g * l * std::sin(q[0])) / (m * l * l);
  }
  double energy(double q, double qd) const { return 0.5 * m * l * l * qd * qd + m * g * l * (1 - std::cos(q)); }
};

}  // namespace

TEST_CASE("rk4_step: energy drift of a frictionless pendulum over 1 s with dt = 1e-3", "[codegen][runtime][rk4]") {
  const Pendulum p;
  const auto fd = [&p](const double* q, const double* qd, const double* tau, double* qdd) { p.forward(q, qd, tau, qdd); };
  Vec1 q(1.2), qd(0.5);
  const Vec1 tau = Vec1::Zero();
  const double e0 = p.energy(q(0), qd(0));
  double drift = 0;
  for (int step = 0; step < 1000; ++step) {
    const auto next = rt::rk4_step(fd, q, qd, tau, 1e-3);
    q = next.q;
    qd = next.qd;
    drift = std::max(drift, std::abs(p.energy(q(0), qd(0)) - e0) / e0);
  }
  INFO("relative energy drift " << drift);
  CHECK(drift < 1e-9);
  CHECK(drift > 0);  // the state did move
  // A constant torque does work tau * (q1 - q0): the energy balance holds too.
  Vec1 qa(0.3), qda(0.0);
  const Vec1 push(0.7);
  const double ea = p.energy(qa(0), qda(0));
  for (int step = 0; step < 1000; ++step) {
    const auto next = rt::rk4_step(fd, qa, qda, push, 1e-3);
    qa = next.q;
    qda = next.qd;
  }
  CHECK(std::abs(p.energy(qa(0), qda(0)) - ea - push(0) * (qa(0) - 0.3)) < 1e-9);
}

TEST_CASE("rk4_step: fourth-order convergence on harmonic oscillators", "[codegen][runtime][rk4]") {
  // qdd_i = -w_i^2 q_i, exact q_i(t) = q0 cos(w t) + qd0 / w sin(w t); an Eigen-signature callable
  // and dynamic-size vectors.
  const Eigen::Vector2d w(2.0, 3.0);
  const auto qdd_fn = [&w](const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd& tau) {
    return Eigen::VectorXd(tau - w.cwiseProduct(w).cwiseProduct(q));
  };
  const Eigen::VectorXd q0 = Eigen::Vector2d(1.0, -0.4), qd0 = Eigen::Vector2d(0.3, 0.8);
  const auto error_at_1s = [&](int steps) {
    Eigen::VectorXd q = q0, qd = qd0;
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(2);
    for (int k = 0; k < steps; ++k) {
      auto next = rt::rk4_step(qdd_fn, q, qd, tau, 1.0 / steps);
      q = next.q;
      qd = next.qd;
    }
    double err = 0;
    for (int i = 0; i < 2; ++i)
      err = std::max(err, std::abs(q(i) - (q0(i) * std::cos(w(i)) + qd0(i) / w(i) * std::sin(w(i)))));
    return err;
  };
  const double e1 = error_at_1s(50), e2 = error_at_1s(100);
  INFO("errors " << e1 << ", " << e2 << ", ratio " << e1 / e2);
  CHECK(e1 / e2 > 14.0);
  CHECK(e1 / e2 < 18.0);
  CHECK(error_at_1s(1000) < 1e-11);
}

TEST_CASE("rk4_step with the generated craig_2r forward_dynamics conserves the analytic energy", "[codegen][runtime][rk4][craig_2r]") {
  const Craig2r robot{kValues};
  const Analytic2R a;
  Vec2 q(0.4, -1.1), qd(0.9, -0.6);
  const Vec2 tau = Vec2::Zero();
  // The same motion through the runtime's LLT forward dynamics on the generated M and ID.
  const auto bias = rt::bias_from_inverse_dynamics(id_fn(robot), 2);
  const auto llt_fd = [&](const Vec2& x, const Vec2& xd, const Vec2& u) {
    return rt::forward_dynamics_llt(mass_fn(robot), bias, x, xd, u);
  };
  Vec2 ql = q, qdl = qd;
  const double e0 = a.energy(q, qd);
  double drift = 0;
  for (int step = 0; step < 1000; ++step) {
    const auto next = rt::rk4_step(fd_fn(robot), q, qd, tau, 1e-3);
    q = next.q;
    qd = next.qd;
    const auto next_llt = rt::rk4_step(llt_fd, ql, qdl, tau, 1e-3);
    ql = next_llt.q;
    qdl = next_llt.qd;
    drift = std::max(drift, std::abs(a.energy(q, qd) - e0) / std::abs(e0));
  }
  INFO("relative energy drift " << drift << "; q " << q.transpose() << " vs LLT " << ql.transpose());
  CHECK(drift < 1e-8);
  CHECK(rt::max_relative_difference(ql, q) < 1e-10);
  CHECK(rt::max_relative_difference(qdl, qd) < 1e-10);
}

TEST_CASE("eigen.hpp: views over raw arrays with fixed and dynamic sizes", "[codegen][runtime][eigen]") {
  const Craig2r robot{kValues};
  const Analytic2R a;
  const Vec2 q(0.3, -0.8), qd(1.2, 0.4), qdd(-0.5, 2.0);
  const Eigen::VectorXd qx = q, qdx = qd, qddx = qdd;

  // Fixed and dynamic sizes, and expressions as arguments, give the same (analytic) values.
  const Mat2 M = rt::mass_matrix(mass_fn(robot), q);
  const Eigen::MatrixXd Mx = rt::mass_matrix(mass_fn(robot), qx);
  CHECK(rt::max_relative_difference(M, a.M(q)) < 1e-14);
  CHECK(rt::max_relative_difference(Mx, a.M(q)) < 1e-14);
  CHECK(rt::max_relative_difference(rt::mass_matrix(mass_fn(robot), q + 0.1 * qd), a.M(q + 0.1 * qd)) < 1e-14);
  CHECK(rt::max_relative_difference(rt::inverse_dynamics(id_fn(robot), qx, qdx, qddx),
                                    a.M(q) * qdd + a.V(q, qd) + a.G(q)) < 1e-13);
  CHECK(rt::max_relative_difference(rt::gravity(gravity_fn(robot), qx), a.G(q)) < 1e-14);
  CHECK(rt::max_relative_difference(rt::coriolis_centrifugal(coriolis_centrifugal_fn(robot), qx, qdx), a.V(q, qd)) <
        1e-14);
  CHECK(rt::max_relative_difference(rt::coriolis_matrix(coriolis_matrix_fn(robot), qx, qdx), a.C(q, qd)) < 1e-14);
  const Eigen::MatrixXd B = rt::craig_coriolis(craig_coriolis_fn(robot), qx);
  CHECK(B.rows() == 2);
  CHECK(B.cols() == 1);
  const Eigen::Matrix<double, 2, 1> Bf = rt::craig_coriolis(craig_coriolis_fn(robot), q);  // N x N(N-1)/2 fixed
  CHECK(rt::max_relative_difference(Bf, B) == 0.0);
  CHECK(rt::max_relative_difference(rt::forward_dynamics(fd_fn(robot), qx, qdx, Eigen::VectorXd(a.M(q) * qdd + a.V(q, qd) + a.G(q))),
                                    qdd) < 1e-12);

  // The forms the runtime headers document: generic lambdas forwarding to a generated function
  // (they also pick the raw-array overload when a header has several), binding the Parameters
  // for a symbolic model.
  const Puma560 puma{};
  const Eigen::Matrix<double, 6, 1> q6 = Eigen::Matrix<double, 6, 1>::LinSpaced(-0.5, 1.0);
  const Eigen::Matrix<double, 6, 1> qd6 = Eigen::Matrix<double, 6, 1>::LinSpaced(0.7, -0.2);
  const Eigen::Matrix<double, 6, 1> tau6 = Eigen::Matrix<double, 6, 1>::LinSpaced(3.0, 0.1);
  const auto gravity6 = [](auto*... x) { puma560::gravity(x...); };
  CHECK(rt::max_relative_difference(rt::gravity(gravity6, q6), rt::gravity(gravity_fn(puma), q6)) == 0.0);
  const auto mass6 = [](auto*... x) { puma560::mass_matrix(x...); };
  const auto fd6 = [](auto*... x) { puma560::forward_dynamics(x...); };
  const auto bias6 = rt::bias_from_inverse_dynamics([](auto*... x) { puma560::inverse_dynamics(x...); }, 6);
  CHECK(rt::max_relative_difference(rt::forward_dynamics_llt(mass6, bias6, q6, qd6, tau6),
                                    rt::forward_dynamics(fd6, q6, qd6, tau6)) < 1e-10);
  const auto step = rt::rk4_step(fd6, q6, qd6, tau6, 1e-3);
  const auto step_fn = rt::rk4_step(fd_fn(puma), q6, qd6, tau6, 1e-3);
  CHECK(step.q == step_fn.q);
  CHECK(step.qd == step_fn.qd);
  const craig_2r::Parameters<double> p = robot.params<double>();
  const auto mass = [&](auto*... x) { craig_2r::mass_matrix(p, x...); };
  CHECK(rt::max_relative_difference(rt::mass_matrix(mass, q), a.M(q)) < 1e-14);

  // Mismatched dynamic sizes are rejected.
  CHECK_THROWS_AS(rt::coriolis_centrifugal(coriolis_centrifugal_fn(robot), qx, Eigen::VectorXd::Zero(3)),
                  std::invalid_argument);

  // Row-major raw output becomes the right Eigen matrix.
  const auto counting = [](const double*, double* out) {
    for (int k = 0; k < 6; ++k) out[k] = k;
  };
  const Eigen::Matrix<double, 2, 3> R = rt::detail::call<double, 2, 3>(counting, 2, 3, Vec2(0, 0));
  CHECK(R(0, 0) == 0);
  CHECK(R(0, 2) == 2);
  CHECK(R(1, 0) == 3);
  CHECK(R(1, 2) == 5);
  // An entry the callable does not write stays NaN, which every comparison reports.
  const auto forgetful = [](const double*, double* out) { out[0] = out[1] = out[2] = 0; };
  const Mat2 bad = rt::mass_matrix(forgetful, q);
  CHECK(std::isnan(bad(1, 1)));
  CHECK(std::isinf(rt::max_relative_difference(bad, Mat2::Zero())));

  // Craig's B column order (1,2),(1,3)..(1,n),(2,3).. and the products it multiplies.
  CHECK(rt::craig_coriolis_columns(4) == 6);
  CHECK(rt::craig_coriolis_column(0, 1, 4) == 0);
  CHECK(rt::craig_coriolis_column(0, 3, 4) == 2);
  CHECK(rt::craig_coriolis_column(1, 2, 4) == 3);
  CHECK(rt::craig_coriolis_column(1, 3, 4) == 4);
  CHECK(rt::craig_coriolis_column(2, 3, 4) == 5);
  const Eigen::Vector4d v(2, 3, 5, 7);
  const Eigen::Matrix<double, 6, 1> products = rt::coriolis_products(v);
  CHECK(products == (Eigen::Matrix<double, 6, 1>() << 6, 10, 14, 15, 21, 35).finished());
  CHECK(rt::centrifugal_products(v) == Eigen::Vector4d(4, 9, 25, 49));
}

TEST_CASE("integrate.hpp: forward_dynamics_llt", "[codegen][runtime][llt]") {
  const Analytic2R a;
  const Vec2 q(-0.7, 1.9), qd(0.4, -1.5), qdd(2.5, -0.3);
  const Vec2 tau = a.M(q) * qdd + a.V(q, qd) + a.G(q);
  const auto bias = rt::bias_from_inverse_dynamics(a.inverse(), 2);
  CHECK(rt::max_relative_difference(rt::forward_dynamics_llt(a.mass(), bias, q, qd, tau), qdd) < 1e-12);
  const auto indefinite = [](const double*, double* M) {
    M[0] = 1;
    M[1] = M[2] = 2;
    M[3] = 1;
  };
  CHECK_THROWS_AS(rt::forward_dynamics_llt(indefinite, bias, q, qd, tau), std::domain_error);
}

TEST_CASE("checks.hpp: the checks accept correct dynamics and detect broken ones", "[codegen][runtime][checks]") {
  const Analytic2R a;
  const Vec2 q(0.9, -0.6), qd(-1.3, 0.7), qdd(0.2, 1.1);

  SECTION("max_relative_difference") {
    CHECK(rt::max_relative_difference(Vec2(1, 200), Vec2(1, 200)) == 0.0);
    CHECK(rt::max_relative_difference(Vec2(1.5, 200), Vec2(1, 200)) == Approx(0.5));  // absolute below 1
    CHECK(rt::max_relative_difference(Vec2(1, 202), Vec2(1, 200)) == Approx(0.01));   // relative above 1
    CHECK(rt::max_relative_difference(Vec2(1, 202), Vec2(1, 200), 1000.0) == Approx(0.002));
    CHECK(std::isinf(rt::max_relative_difference(Vec2(1, std::nan("")), Vec2(1, 2))));
    CHECK(std::isinf(rt::max_relative_difference(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3))));
    CHECK(rt::max_relative_difference(std::vector<double>{1, 2}, std::vector<double>{1, 2.5}) == Approx(0.2));
    CHECK(std::isinf(rt::max_relative_difference(std::vector<double>{1}, std::vector<double>{1, 2})));
  }
  SECTION("symmetric positive definite") {
    CHECK(rt::symmetry_error(a.M(q)) == 0.0);
    CHECK(rt::is_positive_definite(a.M(q)));
    CHECK(rt::min_eigenvalue(a.M(q)) > 0);
    Mat2 nonsym = a.M(q);
    nonsym(0, 1) += 0.01;
    CHECK(rt::symmetry_error(nonsym) > 1e-3);
    Mat2 indefinite;
    indefinite << 1, 2, 2, 1;
    CHECK_FALSE(rt::is_positive_definite(indefinite));
    CHECK(rt::min_eigenvalue(indefinite) == Approx(-1.0));
  }
  SECTION("Mdot - 2C skew-symmetric and Christoffel symbols") {
    CHECK(rt::skew_symmetry_error(a.mass(), a.coriolis(), q, qd) < 1e-9);
    const auto wrong = [&](const double* x, const double* xd, double* C) {
      a.coriolis()(x, xd, C);
      C[0] += 0.05;  // C + 0.05 e1 e1^T: still C qd != V, and Mdot - 2C no longer skew
    };
    CHECK(rt::skew_symmetry_error(a.mass(), wrong, q, qd) > 1e-3);
    const auto gamma = rt::christoffel_symbols(a.mass(), q);
    CHECK(rt::max_relative_difference(rt::christoffel_coriolis_matrix(gamma, qd), a.C(q, qd)) < 1e-9);
    CHECK(rt::max_relative_difference(Vec2(a.C(q, qd) * qd), a.V(q, qd)) < 1e-14);
  }
  SECTION("forward_inverse_error") {
    CHECK(rt::forward_inverse_error(a.inverse(), a.forward(), q, qd, qdd) < 1e-13);
    const auto off = [&](const double* x, const double* xd, const double* tau, double* out) {
      a.forward()(x, xd, tau, out);
      out[1] *= 1.01;
    };
    CHECK(rt::forward_inverse_error(a.inverse(), off, q, qd, qdd) > 1e-3);
  }
  SECTION("central_difference_jacobian") {
    const auto f = [](const Vec2& x) { return Eigen::Vector3d(std::sin(x(0)), x(0) * x(1), std::exp(x(1))); };
    const Eigen::MatrixXd J = rt::central_difference_jacobian(f, q);
    Eigen::Matrix<double, 3, 2> exact;
    exact << std::cos(q(0)), 0, q(1), q(0), 0, std::exp(q(1));
    CHECK(J.rows() == 3);
    CHECK(rt::max_relative_difference(J, exact) < 1e-9);
  }
}
