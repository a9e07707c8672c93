// The State overloads of the generated functions: make_state(q, x) followed by f(x, ...) gives
// what f(q, ...) gives, and the angle sums in the State are the cosine and sine of the sums of
// joint angles (Craig's c23). Numeric models with and without angle sums; a test model whose sum
// carries a DH offset against the runtime RNEA.
#include "offset_elbow_dynamics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "robots.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/yaml_loader.hpp"

using namespace codegen_test;

namespace {

double relative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::fabs(a[i] - b[i]) / std::max(1.0, std::fabs(b[i])));
  return worst;
}

// The q overloads come through the robot's adaptor (robots.hpp); make_state and the State
// overloads are found by argument-dependent lookup from the State type of the robot's header.
template <class State, class Robot>
void check_state_overloads(const Robot& robot, const std::vector<bool>& prismatic) {
  const Functions<double> f = functions<double>(robot);
  const int n = f.dof;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0), stroke(0.1, 0.8);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    std::vector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = prismatic[i] ? stroke(gen) : u(gen), qd[i] = u(gen), qdd[i] = u(gen);
    State x;
    make_state(q.data(), x);
    std::vector<double> a(n * n * (n + 1)), b(a.size());
    f.inverse_dynamics(q.data(), qd.data(), qdd.data(), a.data());
    inverse_dynamics(x, qd.data(), qdd.data(), b.data());
    worst = std::max(worst, relative(b, a));
    f.mass_matrix(q.data(), a.data());
    mass_matrix(x, b.data());
    worst = std::max(worst, relative(b, a));
    f.gravity(q.data(), a.data());
    gravity(x, b.data());
    worst = std::max(worst, relative(b, a));
    f.coriolis_matrix(q.data(), qd.data(), a.data());
    coriolis_matrix(x, qd.data(), b.data());
    worst = std::max(worst, relative(b, a));
    f.craig_coriolis(q.data(), a.data());
    craig_coriolis(x, b.data());
    worst = std::max(worst, relative(b, a));
    f.forward_dynamics(q.data(), qd.data(), qdd.data(), a.data());
    forward_dynamics(x, qd.data(), qdd.data(), b.data());
    worst = std::max(worst, relative(b, a));
  }
  INFO(robot.name);
  CHECK(worst <= 1e-14);
}

}  // namespace

TEST_CASE("make_state and the State overloads give what the q overloads give", "[codegen]") {
  check_state_overloads<puma560_akb::State<double>>(Puma560Akb{}, std::vector<bool>(6, false));
  check_state_overloads<puma560::State<double>>(Puma560{}, std::vector<bool>(6, false));
  check_state_overloads<stanford_arm::State<double>>(StanfordArm{},
                                                     {false, false, true, false, false, false});
}

TEST_CASE("make_state stores the angle sums: c23 and s23 of the modified-DH PUMA", "[codegen]") {
  // Joints 2 and 3 are parallel (alpha_2 = 0): cos and sin of q_2 + q_3 are stored at index 2,
  // made by the addition formulas from the joints' cos and sin (each within 1 ulp of 1): the
  // error bound is 2 sqrt(2) * 2^-52 for the four products plus three roundings of 2^-53,
  // about 9.6e-16.
  std::mt19937 gen(6);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    double q[6];
    for (double& v : q) v = u(gen);
    puma560_akb::State<double> x;
    puma560_akb::make_state(q, x);
    worst = std::max({worst, std::fabs(x.c_sum[2] - std::cos(q[1] + q[2])),
                      std::fabs(x.s_sum[2] - std::sin(q[1] + q[2]))});
  }
  CHECK(worst <= 9.6e-16);
}

TEST_CASE("an angle sum with a DH offset: generated tau, M and G equal the runtime RNEA", "[codegen]") {
  const auto model =
      symdyn::load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/tests/data/good/offset_elbow.yaml");
  const auto tree = symdyn::numeric_tree(model);
  constexpr int n = offset_elbow::dof;
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    double q[n], qd[n], qdd[n], zero[n] = {}, tau[n], ref[n], M[n * n], g[n];
    for (int i = 0; i < n; ++i) q[i] = u(gen), qd[i] = u(gen), qdd[i] = u(gen);
    offset_elbow::State<double> x;
    offset_elbow::make_state(q, x);
    CHECK(std::fabs(x.c_sum[2] - std::cos(q[1] + q[2] + 0.3)) <= 9.6e-16);
    offset_elbow::inverse_dynamics(q, qd, qdd, tau);
    symdyn::rt::rnea(tree, q, qd, qdd, ref);
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(tau[i] - ref[i]) / std::max(1.0, std::fabs(ref[i])));
    offset_elbow::gravity(q, g);
    symdyn::rt::rnea(tree, q, zero, zero, ref);
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(g[i] - ref[i]) / std::max(1.0, std::fabs(ref[i])));
    offset_elbow::mass_matrix(q, M);
    symdyn::rt::NewtonEulerOptions no_gravity;
    no_gravity.gravity = false;
    for (int j = 0; j < n; ++j) {
      double e[n] = {};
      e[j] = 1;
      symdyn::rt::rnea(tree, q, zero, e, ref, no_gravity);
      for (int i = 0; i < n; ++i)
        worst = std::max(worst, std::fabs(M[i * n + j] - ref[i]) / std::max(1.0, std::fabs(ref[i])));
    }
  }
  CHECK(worst <= 1e-12);
}
