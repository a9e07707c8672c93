// The double checks of derivatives.hpp, and the oracles.

#include "derivatives.hpp"

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <memory>
#include <random>

#include "contract.hpp"
#include "support/kdl_oracle.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/runtime/checks.hpp"
#include "symdyn/runtime/newton_euler.hpp"

namespace codegen_test {

namespace rt = symdyn::rt;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

namespace {

std::vector<double> stdvec(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
VectorXd eigvec(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
MatrixXd from_row_major(const double* a, int n) { return Eigen::Map<const RowMajor>(a, n, n); }

}  // namespace

Oracle yaml_oracle(const Reference& ref, int states) {
  Oracle o;
  o.name = ref.robot();
  o.dof = ref.tree_dof();
  o.rnea_tau = [&ref](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) { return ref.tau(q, qd, qdd); };
  o.kdl_tau = [&ref](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) { return ref.kdl_tau(q, qd, qdd); };
  o.rnea_G = [&ref](const VectorXd& q) { return ref.G(q); };
  o.kdl_G = [&ref](const VectorXd& q) { return ref.kdl_G(q); };
  o.kdl_M = [&ref](const VectorXd& q) { return ref.kdl_M(q); };
  o.states = ref.random_states(states, kSeed);
  return o;
}

Oracle urdf_oracle(const std::string& path, const std::string& base, const std::string& tip, int states) {
  symdyn::LoadOptions load;
  load.path = path;
  load.base = base;
  load.tip = tip;
  const auto tree = std::make_shared<rt::Tree<double>>(symdyn::numeric_tree(symdyn::load_model(load)));
  const auto kdl = std::make_shared<symdyn::test::KdlOracle>(
      symdyn::test::KdlOracle::from_urdf_chain(path, base, tip, {0, 0, -9.81}));
  Oracle o;
  o.name = path.substr(path.find_last_of('/') + 1);
  o.dof = tree->dof();
  REQUIRE(kdl->dof() == o.dof);
  REQUIRE_FALSE(tree->has_friction);
  auto rnea = [tree](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, bool gravity) {
    rt::NewtonEulerOptions opt;
    opt.gravity = gravity;
    VectorXd tau(q.size());
    rt::rnea(*tree, q.data(), qd.data(), qdd.data(), tau.data(), opt);
    return tau;
  };
  o.rnea_tau = [rnea](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) { return rnea(q, qd, qdd, true); };
  o.rnea_G = [rnea](const VectorXd& q) {
    const VectorXd zero = VectorXd::Zero(q.size());
    return rnea(q, zero, zero, true);
  };
  o.kdl_tau = [kdl](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
    return eigvec(kdl->tau(stdvec(q), stdvec(qd), stdvec(qdd)));
  };
  o.kdl_G = [kdl](const VectorXd& q) { return eigvec(kdl->G(stdvec(q))); };
  const int n = o.dof;
  o.kdl_M = [kdl, n](const VectorXd& q) { return from_row_major(kdl->M(stdvec(q)).data(), n); };
  const double pi = 3.14159265358979323846;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> angle(-pi, pi), rate(-2.0, 2.0), accel(-3.0, 3.0);
  for (int k = 0; k < states; ++k) {
    State s{VectorXd(n), VectorXd(n), VectorXd(n)};
    for (int i = 0; i < n; ++i) {
      s.q(i) = angle(rng);
      s.qd(i) = rate(rng);
      s.qdd(i) = accel(rng);
    }
    o.states.push_back(s);
  }
  return o;
}

void check_derivatives(const Derivs<double>& f, const Oracle& o) {
  const int n = o.dof;
  REQUIRE(f.dof == n);
  const double h = 1e-5;
  Worst dq_rnea{"dtau/dq vs central differences of RNEA tau + friction"},
      dq_kdl{"dtau/dq vs central differences of KDL tau + friction"},
      dqd_rnea{"dtau/dqd vs central differences of RNEA tau + friction"},
      dqd_kdl{"dtau/dqd vs central differences of KDL tau + friction"},
      dg_rnea{"dG/dq vs central differences of RNEA G"}, dg_kdl{"dG/dq vs central differences of KDL G"},
      dg_sym{"dG/dq symmetric"}, minv{"Minv vs the inverse of KDL's M"}, minv_m{"Minv M - I"},
      fd_qdd{"qdd of forward_dynamics vs KDL's M^-1 (tau - KDL tau(q, qd, 0))"},
      fdq{"dqdd/dq vs -Minv dtau/dq (KDL M, central differences of KDL tau) at the FD solution"},
      fdqd{"dqdd/dqd vs -Minv dtau/dqd (KDL) at the FD solution"},
      fdq_cd{"dqdd/dq vs central differences of KDL's forward dynamics"},
      fdq_gen{"dqdd/dq = -Minv dtau/dq of the generated functions at the generated FD solution"},
      state_id{"inverse_dynamics_derivatives: State overload vs q overload"},
      state_fd{"forward_dynamics_derivatives: State overload vs q overload"},
      state_g{"gravity_derivatives: State overload vs q overload"};
  std::vector<double> A(n * n), B(n * n), C(n * n), A2(n * n), B2(n * n), C2(n * n), qdd(n);
  for (int k = 0; k < static_cast<int>(o.states.size()); ++k) {
    const State& s = o.states[static_cast<std::size_t>(k)];
    // inverse_dynamics_derivatives
    f.id_derivatives(s.q.data(), s.qd.data(), s.qdd.data(), A.data(), B.data());
    const MatrixXd dq = from_row_major(A.data(), n), dqd = from_row_major(B.data(), n);
    auto tau_q = [&](const auto& tau) { return [&](const VectorXd& x) { return tau(x, s.qd, s.qdd); }; };
    auto tau_qd = [&](const auto& tau) { return [&](const VectorXd& x) { return tau(s.q, x, s.qdd); }; };
    dq_rnea.update(rt::max_relative_difference(dq, rt::central_difference_jacobian(tau_q(o.rnea_tau), s.q, h)), k, s);
    dq_kdl.update(rt::max_relative_difference(dq, rt::central_difference_jacobian(tau_q(o.kdl_tau), s.q, h)), k, s);
    dqd_rnea.update(rt::max_relative_difference(dqd, rt::central_difference_jacobian(tau_qd(o.rnea_tau), s.qd, h)),
                    k, s);
    dqd_kdl.update(rt::max_relative_difference(dqd, rt::central_difference_jacobian(tau_qd(o.kdl_tau), s.qd, h)), k,
                   s);
    f.id_derivatives_state(s.q.data(), s.qd.data(), s.qdd.data(), A2.data(), B2.data());
    state_id.update(std::max(rt::max_relative_difference(A2, A), rt::max_relative_difference(B2, B)), k, s);

    // gravity_derivatives
    f.gravity_derivatives(s.q.data(), C.data());
    const MatrixXd dg = from_row_major(C.data(), n);
    dg_rnea.update(rt::max_relative_difference(dg, rt::central_difference_jacobian(o.rnea_G, s.q, h)), k, s);
    dg_kdl.update(rt::max_relative_difference(dg, rt::central_difference_jacobian(o.kdl_G, s.q, h)), k, s);
    dg_sym.update(rt::symmetry_error(dg), k, s);
    f.gravity_derivatives_state(s.q.data(), C2.data());
    state_g.update(rt::max_relative_difference(C2, C), k, s);

    // forward_dynamics_derivatives at tau = KDL's inverse dynamics of the state.
    const VectorXd tau = o.kdl_tau(s.q, s.qd, s.qdd);
    std::vector<double> Mi(n * n), Mi2(n * n);
    f.fd_derivatives(s.q.data(), s.qd.data(), tau.data(), A.data(), B.data(), Mi.data());
    const MatrixXd fd_dq = from_row_major(A.data(), n), fd_dqd = from_row_major(B.data(), n),
                   Minv = from_row_major(Mi.data(), n);
    const MatrixXd M_kdl = o.kdl_M(s.q);
    const MatrixXd Minv_kdl = M_kdl.inverse();
    minv.update(rt::max_relative_difference(Minv, Minv_kdl), k, s);
    minv_m.update(rt::max_relative_difference(MatrixXd(Minv * M_kdl), MatrixXd::Identity(n, n)), k, s);
    // KDL's forward dynamics: qdd = M^-1 (tau - tau_kdl(q, qd, 0)).
    auto kdl_fd = [&](const VectorXd& q, const VectorXd& qd) -> VectorXd {
      return o.kdl_M(q).ldlt().solve(tau - o.kdl_tau(q, qd, VectorXd::Zero(n)));
    };
    const VectorXd qdd_kdl = kdl_fd(s.q, s.qd);
    f.forward_dynamics(s.q.data(), s.qd.data(), tau.data(), qdd.data());
    fd_qdd.update(rt::max_relative_difference(eigvec(qdd), qdd_kdl), k, s);
    // At the solution (qdd_kdl = s.qdd up to rounding), by KDL.
    const MatrixXd dtau_dq_kdl = rt::central_difference_jacobian(
        [&](const VectorXd& x) { return o.kdl_tau(x, s.qd, qdd_kdl); }, s.q, h);
    const MatrixXd dtau_dqd_kdl = rt::central_difference_jacobian(
        [&](const VectorXd& x) { return o.kdl_tau(s.q, x, qdd_kdl); }, s.qd, h);
    fdq.update(rt::max_relative_difference(fd_dq, MatrixXd(-Minv_kdl * dtau_dq_kdl)), k, s);
    fdqd.update(rt::max_relative_difference(fd_dqd, MatrixXd(-Minv_kdl * dtau_dqd_kdl)), k, s);
    fdq_cd.update(rt::max_relative_difference(
                      fd_dq, rt::central_difference_jacobian([&](const VectorXd& x) { return kdl_fd(x, s.qd); }, s.q, h)),
                  k, s);
    // The identity with the generated functions only: -Minv dtau/dq at qdd = FD(q, qd, tau).
    f.id_derivatives(s.q.data(), s.qd.data(), qdd.data(), A2.data(), B2.data());
    fdq_gen.update(rt::max_relative_difference(fd_dq, MatrixXd(-Minv * from_row_major(A2.data(), n))), k, s);
    f.fd_derivatives_state(s.q.data(), s.qd.data(), tau.data(), A2.data(), B2.data(), Mi2.data());
    state_fd.update(std::max({rt::max_relative_difference(A2, A), rt::max_relative_difference(B2, B),
                              rt::max_relative_difference(Mi2, Mi)}),
                    k, s);
  }
  for (const Worst* w : {&dq_rnea, &dq_kdl, &dqd_rnea, &dqd_kdl, &dg_rnea, &dg_kdl, &fdq, &fdqd, &fdq_cd})
    check_below(o.name, *w, kTolDifference);
  for (const Worst* w : {&dg_sym, &minv, &minv_m, &fd_qdd, &fdq_gen}) check_below(o.name, *w, kTolForward);
  // Both take their sines and cosines from detail::sin_cos: bit for bit.
  for (const Worst* w : {&state_id, &state_fd, &state_g}) check_below(o.name, *w, 0.0);
}

}  // namespace codegen_test
