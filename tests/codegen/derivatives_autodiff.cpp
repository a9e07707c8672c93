// The generated derivative functions against Eigen::AutoDiffScalar pushed through the generated
// tau, G and forward dynamics of the same header (derivatives.hpp): 1e-12 relative to
// max(1, |AD|), 1e-10 for the forward dynamics (a linear solve). Compiled at -O0, as
// codegen_autodiff (tests/codegen/CMakeLists.txt).
#include "derivatives_robots.hpp"  // first: the generated headers compile on their own

#include <catch2/catch.hpp>

#include <unsupported/Eigen/AutoDiff>

#include "contract.hpp"
#include "symdyn/runtime/checks.hpp"

using namespace codegen_test;
namespace rt = symdyn::rt;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

// x_i with d x_i / d z_{offset + i} = 1.
template <int N>
std::vector<AD<N>> seeded(const VectorXd& x, int offset) {
  std::vector<AD<N>> v;
  for (Eigen::Index i = 0; i < x.size(); ++i) v.emplace_back(x(i), N, offset + static_cast<int>(i));
  return v;
}
template <int N>
std::vector<AD<N>> constant(const VectorXd& x) {
  std::vector<AD<N>> v;
  for (Eigen::Index i = 0; i < x.size(); ++i) v.emplace_back(x(i));
  return v;
}
// Rows: outputs; columns `from`..`from + cols` of the derivatives.
template <int N>
MatrixXd jacobian(const std::vector<AD<N>>& y, int from, int cols) {
  MatrixXd J(static_cast<Eigen::Index>(y.size()), cols);
  for (std::size_t i = 0; i < y.size(); ++i)
    for (int j = 0; j < cols; ++j) {
      const auto& d = y[i].derivatives();
      J(static_cast<Eigen::Index>(i), j) = d.size() == 0 ? 0.0 : d(from + j);
    }
  return J;
}
MatrixXd from_row_major(const std::vector<double>& a, int n) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(a.data(), n, n);
}

// N = 2 dof: q seeded as z_0..z_{n-1}, qd as z_n..z_{2n-1} (tau as z_0..z_{n-1} for Minv).
template <int N>
void check_autodiff(const Derivs<AD<N>>& fa, const Derivs<double>& f, const std::vector<State>& states) {
  const int n = f.dof;
  REQUIRE(2 * n == N);
  Worst id_q{"dtau/dq vs AutoDiffScalar through inverse_dynamics"},
      id_qd{"dtau/dqd vs AutoDiffScalar through inverse_dynamics"},
      g_q{"dG/dq vs AutoDiffScalar through gravity"},
      fd_q{"dqdd/dq vs AutoDiffScalar through forward_dynamics"},
      fd_qd{"dqdd/dqd vs AutoDiffScalar through forward_dynamics"},
      fd_tau{"Minv vs AutoDiffScalar d qdd/d tau through forward_dynamics"};
  std::vector<double> A(n * n), B(n * n), Mi(n * n), tau(n);
  std::vector<AD<N>> out(n);
  for (int k = 0; k < static_cast<int>(states.size()); ++k) {
    const State& s = states[static_cast<std::size_t>(k)];
    const auto q = seeded<N>(s.q, 0), qd = seeded<N>(s.qd, n), qdd = constant<N>(s.qdd);
    f.id_derivatives(s.q.data(), s.qd.data(), s.qdd.data(), A.data(), B.data());
    fa.inverse_dynamics(q.data(), qd.data(), qdd.data(), out.data());
    id_q.update(rt::max_relative_difference(from_row_major(A, n), jacobian(out, 0, n)), k, s);
    id_qd.update(rt::max_relative_difference(from_row_major(B, n), jacobian(out, n, n)), k, s);

    f.gravity_derivatives(s.q.data(), A.data());
    fa.gravity(q.data(), out.data());
    g_q.update(rt::max_relative_difference(from_row_major(A, n), jacobian(out, 0, n)), k, s);

    f.inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    f.fd_derivatives(s.q.data(), s.qd.data(), tau.data(), A.data(), B.data(), Mi.data());
    const auto tau_c = constant<N>(Eigen::Map<const VectorXd>(tau.data(), n));
    fa.forward_dynamics(q.data(), qd.data(), tau_c.data(), out.data());
    fd_q.update(rt::max_relative_difference(from_row_major(A, n), jacobian(out, 0, n)), k, s);
    fd_qd.update(rt::max_relative_difference(from_row_major(B, n), jacobian(out, n, n)), k, s);
    const auto q_c = constant<N>(s.q), qd_c = constant<N>(s.qd);
    const auto tau_s = seeded<N>(Eigen::Map<const VectorXd>(tau.data(), n), 0);
    fa.forward_dynamics(q_c.data(), qd_c.data(), tau_s.data(), out.data());
    fd_tau.update(rt::max_relative_difference(from_row_major(Mi, n), jacobian(out, 0, n)), k, s);
  }
  for (const Worst* w : {&id_q, &id_qd, &g_q}) check_below(f.name, *w, 1e-12);
  for (const Worst* w : {&fd_q, &fd_qd, &fd_tau}) check_below(f.name, *w, kTolExact);
}

template <int N>
void check_yaml(const Derivs<AD<N>>& fa, const Derivs<double>& f) {
  const Reference ref(f.name, kValues);
  check_autodiff(fa, f, ref.random_states(kStates, kSeed));
}

}  // namespace

TEST_CASE("craig_2r (symbolic): derivatives vs AutoDiffScalar through the header", "[codegen][derivatives][autodiff]") {
  check_yaml(derivs_craig_2r<AD<4>>(), derivs_craig_2r<double>());
}
TEST_CASE("lecture_2link (symbolic): derivatives vs AutoDiffScalar through the header",
          "[codegen][derivatives][autodiff]") {
  check_yaml(derivs_lecture_2link<AD<4>>(), derivs_lecture_2link<double>());
}
TEST_CASE("puma560 (friction): derivatives vs AutoDiffScalar through the header", "[codegen][derivatives][autodiff]") {
  check_yaml(derivs_puma560<AD<12>>(), derivs_puma560<double>());
}
TEST_CASE("puma560_akb: derivatives vs AutoDiffScalar through the header", "[codegen][derivatives][autodiff]") {
  check_yaml(derivs_puma560_akb<AD<12>>(), derivs_puma560_akb<double>());
}
TEST_CASE("stanford_arm: derivatives vs AutoDiffScalar through the header", "[codegen][derivatives][autodiff]") {
  check_yaml(derivs_stanford_arm<AD<12>>(), derivs_stanford_arm<double>());
}
TEST_CASE("panda.urdf: derivatives vs AutoDiffScalar through the header", "[codegen][derivatives][autodiff]") {
  const Oracle o = urdf_oracle(panda_urdf(), "panda_link0", "panda_link8", kStates);
  check_autodiff(derivs_panda<AD<14>>(), derivs_panda<double>(), o.states);
}
