// The State overloads of the generated functions: make_state(q, x) followed by f(x, ...) gives
// what f(q, ...) gives, and the angle sums in the State are the cosine and sine of the sums of
// joint angles (Craig's c23). Numeric models with and without angle sums; a test model whose sum
// carries a DH offset against the runtime RNEA.
#include "offset_elbow_dynamics.hpp"
#include "puma560_akb_dynamics.hpp"
#include "puma560_dynamics.hpp"
#include "stanford_arm_dynamics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/yaml_loader.hpp"

namespace {

double relative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::fabs(a[i] - b[i]) / std::max(1.0, std::fabs(b[i])));
  return worst;
}

template <class Header, class State>
void check_state_overloads(const char* name) {
  constexpr int n = Header::dof;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0), stroke(0.1, 0.8);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    std::vector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = Header::prismatic(i) ? stroke(gen) : u(gen), qd[i] = u(gen), qdd[i] = u(gen);
    State x;
    Header::make_state(q.data(), x);
    std::vector<double> a(n * n * (n + 1)), b(a.size());
    Header::inverse_dynamics(q.data(), qd.data(), qdd.data(), a.data());
    Header::inverse_dynamics(x, qd.data(), qdd.data(), b.data());
    worst = std::max(worst, relative(b, a));
    Header::mass_matrix(q.data(), a.data());
    Header::mass_matrix(x, b.data());
    worst = std::max(worst, relative(b, a));
    Header::gravity(q.data(), a.data());
    Header::gravity(x, b.data());
    worst = std::max(worst, relative(b, a));
    Header::coriolis_matrix(q.data(), qd.data(), a.data());
    Header::coriolis_matrix(x, qd.data(), b.data());
    worst = std::max(worst, relative(b, a));
    Header::craig_coriolis(q.data(), a.data());
    Header::craig_coriolis(x, b.data());
    worst = std::max(worst, relative(b, a));
    Header::forward_dynamics(q.data(), qd.data(), qdd.data(), a.data());
    Header::forward_dynamics(x, qd.data(), qdd.data(), b.data());
    worst = std::max(worst, relative(b, a));
    Header::check_sums(q, x);
  }
  INFO(name);
  CHECK(worst <= 1e-14);
}

struct Akb {
  static constexpr int dof = puma560_akb::dof;
  static bool prismatic(int) { return false; }
  template <class... A> static void make_state(A&&... a) { puma560_akb::make_state(a...); }
  template <class... A> static void inverse_dynamics(A&&... a) { puma560_akb::inverse_dynamics(a...); }
  template <class... A> static void mass_matrix(A&&... a) { puma560_akb::mass_matrix(a...); }
  template <class... A> static void gravity(A&&... a) { puma560_akb::gravity(a...); }
  template <class... A> static void coriolis_matrix(A&&... a) { puma560_akb::coriolis_matrix(a...); }
  template <class... A> static void craig_coriolis(A&&... a) { puma560_akb::craig_coriolis(a...); }
  template <class... A> static void forward_dynamics(A&&... a) { puma560_akb::forward_dynamics(a...); }
  // Joints 2 and 3 are parallel (alpha_2 = 0): c23 and s23 are stored at index 2.
  static void check_sums(const std::vector<double>& q, const puma560_akb::State<double>& x) {
    CHECK(std::fabs(x.c_sum[2] - std::cos(q[1] + q[2])) <= 4e-16);
    CHECK(std::fabs(x.s_sum[2] - std::sin(q[1] + q[2])) <= 4e-16);
  }
};

struct Puma {
  static constexpr int dof = puma560::dof;
  static bool prismatic(int) { return false; }
  template <class... A> static void make_state(A&&... a) { puma560::make_state(a...); }
  template <class... A> static void inverse_dynamics(A&&... a) { puma560::inverse_dynamics(a...); }
  template <class... A> static void mass_matrix(A&&... a) { puma560::mass_matrix(a...); }
  template <class... A> static void gravity(A&&... a) { puma560::gravity(a...); }
  template <class... A> static void coriolis_matrix(A&&... a) { puma560::coriolis_matrix(a...); }
  template <class... A> static void craig_coriolis(A&&... a) { puma560::craig_coriolis(a...); }
  template <class... A> static void forward_dynamics(A&&... a) { puma560::forward_dynamics(a...); }
  static void check_sums(const std::vector<double>&, const puma560::State<double>&) {}
};

struct Stanford {
  static constexpr int dof = stanford_arm::dof;
  static bool prismatic(int i) { return i == 2; }
  template <class... A> static void make_state(A&&... a) { stanford_arm::make_state(a...); }
  template <class... A> static void inverse_dynamics(A&&... a) { stanford_arm::inverse_dynamics(a...); }
  template <class... A> static void mass_matrix(A&&... a) { stanford_arm::mass_matrix(a...); }
  template <class... A> static void gravity(A&&... a) { stanford_arm::gravity(a...); }
  template <class... A> static void coriolis_matrix(A&&... a) { stanford_arm::coriolis_matrix(a...); }
  template <class... A> static void craig_coriolis(A&&... a) { stanford_arm::craig_coriolis(a...); }
  template <class... A> static void forward_dynamics(A&&... a) { stanford_arm::forward_dynamics(a...); }
  static void check_sums(const std::vector<double>&, const stanford_arm::State<double>&) {}
};

}  // namespace

TEST_CASE("make_state and the State overloads give what the q overloads give", "[codegen]") {
  check_state_overloads<Akb, puma560_akb::State<double>>("puma560_akb");
  check_state_overloads<Puma, puma560::State<double>>("puma560");
  check_state_overloads<Stanford, stanford_arm::State<double>>("stanford_arm");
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
    CHECK(std::fabs(x.c_sum[2] - std::cos(q[1] + q[2] + 0.3)) <= 4e-16);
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
