// Generated headers of the odd-but-legitimate models of issue "Trust" (tests/data/good), compiled
// with -Wall -Wextra -Wpedantic -Werror, against the runtime reference RNEA (rt::rnea on
// numeric_tree with the parameter values substituted) and the Orocos KDL oracle built from the
// same DH numbers:
//   angle_in_length      Craig's 2R with a = l1 cos(sin(l2)): a symbolic angle inside a length
//   parameter_functions  a symbolic twist, sqrt, a cube root, l2^k, exp, atan2 and abs
//   massless_link        a massless, inertia-free last link: no forward_dynamics (M singular)
//   massless_middle      a massless middle link: M positive definite, forward_dynamics as usual
#include "angle_in_length_dynamics.hpp"  // first: each generated header compiles on its own
#include "massless_link_dynamics.hpp"
#include "massless_middle_dynamics.hpp"
#include "parameter_functions_dynamics.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "support/kdl_oracle.hpp"
#include "support/model_to_dh.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/yaml_loader.hpp"

namespace {

namespace rt = symdyn::rt;
using Vec = std::vector<double>;
using Values = std::map<std::string, double>;

// The generated functions of one header, behind raw arrays (parameters bound).
struct Generated {
  int n = 0;
  std::function<void(const double*, const double*, const double*, double*)> tau;
  std::function<void(const double*, double*)> M, G;
  std::function<void(const double*, const double*, const double*, double*)> fd;  // may be empty
};

double norm(const Vec& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}
double diff(const Vec& a, const Vec& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// tau, M and G (and forward dynamics) against the RNEA and KDL at 30 fixed-seed states.
void check(const std::string& model_name, const Values& values, const Generated& g) {
  const symdyn::Model model =
      symdyn::load_yaml_model(std::string(SYMDYN_TEST_DATA) + "/good/" + model_name + ".yaml");
  const rt::Tree<double> tree = symdyn::numeric_tree(model, values);
  const symdyn::test::KdlOracle kdl = symdyn::test::oracle_from_model(model, values);
  const int n = g.n;
  REQUIRE(tree.dof() == n);
  REQUIRE(kdl.dof() == n);
  std::mt19937 rng(1414u);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), slide(0.1, 1), rate(-2, 2), accel(-3, 3);
  double worst_tau = 0, worst_M = 0, worst_G = 0, worst_kdl = 0, worst_fd = 0;
  for (int k = 0; k < 30; ++k) {
    Vec q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = tree.bodies[i].kind == rt::JointKind::Prismatic ? slide(rng) : angle(rng);
      qd[i] = rate(rng);
      qdd[i] = accel(rng);
    }
    Vec tau(n), ref(n), zero(n, 0.0);
    g.tau(q.data(), qd.data(), qdd.data(), tau.data());
    rt::rnea(tree, q.data(), qd.data(), qdd.data(), ref.data());
    const double scale = std::max(1.0, norm(ref));
    worst_tau = std::max(worst_tau, diff(tau, ref) / scale);
    worst_kdl = std::max(worst_kdl, diff(tau, kdl.tau(q, qd, qdd)) / scale);
    Vec G(n), G_ref(n);
    g.G(q.data(), G.data());
    rt::rnea(tree, q.data(), zero.data(), zero.data(), G_ref.data());
    worst_G = std::max(worst_G, diff(G, G_ref) / std::max(1.0, norm(G_ref)));
    Vec M(n * n), M_ref(n * n);
    g.M(q.data(), M.data());
    rt::NewtonEulerOptions no_gravity;
    no_gravity.gravity = false;
    for (int j = 0; j < n; ++j) {
      Vec e(n, 0.0), col(n);
      e[j] = 1;
      rt::rnea(tree, q.data(), zero.data(), e.data(), col.data(), no_gravity);
      for (int i = 0; i < n; ++i) M_ref[i * n + j] = col[i];
    }
    worst_M = std::max(worst_M, diff(M, M_ref) / std::max(1.0, norm(M_ref)));
    if (g.fd) {
      // qdd = M^-1 (tau - h) by Eigen, from the RNEA's M and h.
      Vec h(n), out(n);
      rt::rnea(tree, q.data(), qd.data(), zero.data(), h.data());
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Mr(
          M_ref.data(), n, n);
      Eigen::VectorXd rhs(n);
      for (int i = 0; i < n; ++i) rhs[i] = ref[i] - h[i];
      const Eigen::VectorXd expect = Mr.llt().solve(rhs);
      g.fd(q.data(), qd.data(), ref.data(), out.data());
      Vec e(expect.data(), expect.data() + n);
      worst_fd = std::max(worst_fd, diff(out, e) / std::max(1.0, norm(e)));
      worst_fd = std::max(worst_fd, diff(out, qdd) / std::max(1.0, norm(qdd)));
    }
  }
  INFO(model_name);
  CHECK(worst_tau < 1e-12);
  CHECK(worst_G < 1e-12);
  CHECK(worst_M < 1e-12);
  CHECK(worst_kdl < 1e-10);
  CHECK(worst_fd < 1e-9);
}

}  // namespace

TEST_CASE("a symbolic angle inside a length: tau, M, G, qdd as the RNEA and KDL",
          "[trust][codegen]") {
  namespace h = angle_in_length;
  h::Parameters<double> p{1.3, 0.7, 0.9, 0.55, 9.81};
  const Values v{{"m1", 1.3}, {"m2", 0.7}, {"l1", 0.9}, {"l2", 0.55}, {"g", 9.81}};
  Generated g;
  g.n = h::dof;
  g.tau = [&](const double* q, const double* qd, const double* qdd, double* t) { h::inverse_dynamics(p, q, qd, qdd, t); };
  g.M = [&](const double* q, double* M) { h::mass_matrix(p, q, M); };
  g.G = [&](const double* q, double* G) { h::gravity(p, q, G); };
  g.fd = [&](const double* q, const double* qd, const double* t, double* a) { h::forward_dynamics(p, q, qd, t, a); };
  check("angle_in_length", v, g);
  // The length is l1 cos(sin(l2)): with l2 = 0 (and g = 0) the arm is Craig's 2R with both
  // masses at distance l1 from joint 1, so tau1 at q = qd = 0, qdd = (1, 0) is M11 = (m1 + m2) l1^2
  // (Craig eq. 6.60).
  h::Parameters<double> p0{1.3, 0.7, 0.9, 0.0, 0.0};
  const double q[2] = {0, 0}, qd[2] = {0, 0}, qdd[2] = {1, 0};
  double tau[2];
  h::inverse_dynamics(p0, q, qd, qdd, tau);
  CHECK(tau[0] == Approx((1.3 + 0.7) * 0.9 * 0.9).epsilon(1e-14));
}

TEST_CASE("functions of the parameters (twist, sqrt, cube root, l2^k, exp, atan2, abs)",
          "[trust][codegen]") {
  namespace h = parameter_functions;
  h::Parameters<double> p{0.4, 0.8, 0.3, 1.7, 2.1, 9.81};
  const Values v{{"al1", 0.4}, {"l1", 0.8}, {"l2", 0.3}, {"k", 1.7}, {"m", 2.1}, {"g", 9.81}};
  Generated g;
  g.n = h::dof;
  g.tau = [&](const double* q, const double* qd, const double* qdd, double* t) { h::inverse_dynamics(p, q, qd, qdd, t); };
  g.M = [&](const double* q, double* M) { h::mass_matrix(p, q, M); };
  g.G = [&](const double* q, double* G) { h::gravity(p, q, G); };
  g.fd = [&](const double* q, const double* qd, const double* t, double* a) { h::forward_dynamics(p, q, qd, t, a); };
  check("parameter_functions", v, g);
  // Also in long double: the functions of the parameters are computed in the Scalar type.
  h::Parameters<long double> pl{0.4L, 0.8L, 0.3L, 1.7L, 2.1L, 9.81L};
  const long double ql[3] = {0.1L, -0.4L, 0.5L}, zl[3] = {0, 0, 0};
  long double Gl[3];
  double Gd[3];
  const double qd3[3] = {0.1, -0.4, 0.5};
  h::gravity(pl, ql, Gl);
  h::gravity(p, qd3, Gd);
  (void)zl;
  for (int i = 0; i < 3; ++i) CHECK(static_cast<double>(Gl[i]) == Approx(Gd[i]).epsilon(1e-13).margin(1e-13));
}

TEST_CASE("a massless last link: tau, M, G as the RNEA, and M is singular", "[trust][codegen]") {
  namespace h = massless_link;
  h::Parameters<double> p{1.2, 0.8, 0.5, 9.81};
  const Values v{{"m1", 1.2}, {"l1", 0.8}, {"l2", 0.5}, {"g", 9.81}};
  Generated g;
  g.n = h::dof;
  g.tau = [&](const double* q, const double* qd, const double* qdd, double* t) { h::inverse_dynamics(p, q, qd, qdd, t); };
  g.M = [&](const double* q, double* M) { h::mass_matrix(p, q, M); };
  g.G = [&](const double* q, double* G) { h::gravity(p, q, G); };
  check("massless_link", v, g);
  const double q[2] = {0.3, -1.1};
  double M[4];
  h::mass_matrix(p, q, M);
  CHECK(M[0] == Approx(1.2 * 0.8 * 0.8));
  CHECK(M[1] == 0);
  CHECK(M[2] == 0);
  CHECK(M[3] == 0);  // joint 2 moves nothing
}

TEST_CASE("a massless middle link: everything, forward dynamics included", "[trust][codegen]") {
  namespace h = massless_middle;
  Generated g;
  g.n = h::dof;
  g.tau = [](const double* q, const double* qd, const double* qdd, double* t) { h::inverse_dynamics(q, qd, qdd, t); };
  g.M = [](const double* q, double* M) { h::mass_matrix(q, M); };
  g.G = [](const double* q, double* G) { h::gravity(q, G); };
  g.fd = [](const double* q, const double* qd, const double* t, double* a) { h::forward_dynamics(q, qd, t, a); };
  check("massless_middle", {}, g);
}
