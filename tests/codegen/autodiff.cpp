// The AutoDiffScalar checks of autodiff.hpp.

#include "autodiff.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

#include "contract.hpp"
#include "symdyn/runtime/checks.hpp"
#include "symdyn/runtime/eigen.hpp"

namespace codegen_test {

namespace rt = symdyn::rt;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

template <int N>
using ADVec = Eigen::Matrix<AD<N>, Eigen::Dynamic, 1>;

// x with d x_i / d x_j = delta_ij.
template <int N>
ADVec<N> seeded(const VectorXd& x) {
  REQUIRE(x.size() == N);
  ADVec<N> v(N);
  for (int i = 0; i < N; ++i) v(i) = AD<N>(x(i), N, i);
  return v;
}
// x with zero derivatives.
template <int N>
ADVec<N> constant(const VectorXd& x) {
  ADVec<N> v(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) v(i) = AD<N>(x(i));
  return v;
}
template <class D>
MatrixXd values(const Eigen::MatrixBase<D>& m) {
  MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).value();
  return out;
}
// Row i = the derivatives of y_i.
template <int N>
MatrixXd jacobian(const ADVec<N>& y) {
  MatrixXd J(y.size(), N);
  for (Eigen::Index i = 0; i < y.size(); ++i) J.row(i) = y(i).derivatives().transpose();
  return J;
}

}  // namespace

template <int N>
void check_autodiff(const Functions<AD<N>>& fa, const Functions<double>& f, const Reference& ref) {
  REQUIRE(f.dof == N);
  REQUIRE(fa.dof == N);
  REQUIRE(static_cast<bool>(fa.friction) == static_cast<bool>(f.friction));
  constexpr double kValueTol = 1e-12;
  const double h = 1e-5;
  Worst val_id{"AD inverse_dynamics value vs double"}, val_m{"AD mass_matrix value vs double"},
      val_g{"AD gravity value vs double"}, val_v{"AD coriolis_centrifugal value vs double"},
      val_cm{"AD coriolis_matrix value vs double"}, val_b{"AD craig_coriolis value vs double"},
      val_cc{"AD craig_centrifugal value vs double"}, val_f{"AD friction value vs double"},
      val_fd{"AD forward_dynamics value vs double"};
  Worst dq{"AD d tau/dq vs central differences of RNEA tau + friction"};
  Worst dqd{"AD d tau/dqd vs central differences of RNEA tau + friction"};
  Worst dqdd{"AD d tau/dqdd vs KDL M"};
  Worst dg{"AD dG/dq vs central differences of RNEA G"}, dg_sym{"AD dG/dq symmetric"};
  Worst dm{"AD dM/dq_k vs central differences of RNEA M"};
  const auto all = ref.random_states(kStates, kSeed);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const ADVec<N> q = seeded<N>(s.q), qd = constant<N>(s.qd), qdd = constant<N>(s.qdd);

    // The values of every function of the contract.
    const VectorXd tau = rt::inverse_dynamics(f.inverse_dynamics, s.q, s.qd, s.qdd);
    const ADVec<N> tau_q = rt::inverse_dynamics(fa.inverse_dynamics, q, qd, qdd);
    val_id.update(rt::max_relative_difference(values(tau_q), tau), i, s);
    const auto M_q = rt::mass_matrix(fa.mass_matrix, q);
    val_m.update(rt::max_relative_difference(values(M_q), rt::mass_matrix(f.mass_matrix, s.q)), i, s);
    const ADVec<N> G_q = rt::gravity(fa.gravity, q);
    val_g.update(rt::max_relative_difference(values(G_q), rt::gravity(f.gravity, s.q)), i, s);
    val_v.update(rt::max_relative_difference(values(rt::coriolis_centrifugal(fa.coriolis_centrifugal, q, qd)),
                                             rt::coriolis_centrifugal(f.coriolis_centrifugal, s.q, s.qd)),
                 i, s);
    val_cm.update(rt::max_relative_difference(values(rt::coriolis_matrix(fa.coriolis_matrix, q, qd)),
                                              rt::coriolis_matrix(f.coriolis_matrix, s.q, s.qd)),
                  i, s);
    val_b.update(rt::max_relative_difference(values(rt::craig_coriolis(fa.craig_coriolis, q)),
                                             rt::craig_coriolis(f.craig_coriolis, s.q)),
                 i, s);
    val_cc.update(rt::max_relative_difference(values(rt::craig_centrifugal(fa.craig_centrifugal, q)),
                                              rt::craig_centrifugal(f.craig_centrifugal, s.q)),
                  i, s);
    if (f.friction)
      val_f.update(rt::max_relative_difference(values(rt::friction(fa.friction, qd)), rt::friction(f.friction, s.qd)),
                   i, s);
    val_fd.update(rt::max_relative_difference(values(rt::forward_dynamics(fa.forward_dynamics, q, qd, constant<N>(tau))),
                                              rt::forward_dynamics(f.forward_dynamics, s.q, s.qd, tau)),
                  i, s);

    // d tau / dq, d tau / dqd, d tau / dqdd.
    const auto tau_of_q = [&](const VectorXd& x) { return ref.tau(x, s.qd, s.qdd); };
    dq.update(rt::max_relative_difference(jacobian<N>(tau_q), rt::central_difference_jacobian(tau_of_q, s.q, h)), i, s);
    const ADVec<N> tau_qd = rt::inverse_dynamics(fa.inverse_dynamics, constant<N>(s.q), seeded<N>(s.qd), qdd);
    const auto tau_of_qd = [&](const VectorXd& x) { return ref.tau(s.q, x, s.qdd); };
    dqd.update(rt::max_relative_difference(jacobian<N>(tau_qd), rt::central_difference_jacobian(tau_of_qd, s.qd, h)), i,
               s);
    const ADVec<N> tau_qdd = rt::inverse_dynamics(fa.inverse_dynamics, constant<N>(s.q), qd, seeded<N>(s.qdd));
    dqdd.update(rt::max_relative_difference(jacobian<N>(tau_qdd), ref.kdl_M(s.q)), i, s);

    // dG / dq.
    const MatrixXd dG = jacobian<N>(G_q);
    const auto g_of_q = [&](const VectorXd& x) { return ref.G(x); };
    dg.update(rt::max_relative_difference(dG, rt::central_difference_jacobian(g_of_q, s.q, h)), i, s);
    dg_sym.update(rt::symmetry_error(dG), i, s);

    // dM / dq_k.
    double dm_err = 0;
    for (int k = 0; k < N; ++k) {
      MatrixXd dM_ad(N, N);
      for (int a = 0; a < N; ++a)
        for (int c = 0; c < N; ++c) dM_ad(a, c) = M_q(a, c).derivatives()(k);
      VectorXd qp = s.q, qm = s.q;
      qp(k) += h;
      qm(k) -= h;
      const MatrixXd dM_cd = (ref.M(qp) - ref.M(qm)) / (2 * h);
      dm_err = std::max(dm_err, rt::max_relative_difference(dM_ad, dM_cd));
    }
    dm.update(dm_err, i, s);
  }
  for (const Worst* w : {&val_id, &val_m, &val_g, &val_v, &val_cm, &val_b, &val_cc, &val_fd})
    check_below(f.name, *w, kValueTol);
  if (f.friction) check_below(f.name, val_f, kValueTol);
  for (const Worst* w : {&dq, &dqd, &dg, &dm}) check_below(f.name, *w, kTolDifference);
  check_below(f.name, dqdd, kTolExact);
  check_below(f.name, dg_sym, kTolExact);
}

template void check_autodiff<2>(const Functions<AD<2>>&, const Functions<double>&, const Reference&);
template void check_autodiff<6>(const Functions<AD<6>>&, const Functions<double>&, const Reference&);

}  // namespace codegen_test
