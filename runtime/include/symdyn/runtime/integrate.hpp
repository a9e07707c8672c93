#pragma once
// Forward dynamics by Eigen's LLT of M, and a classical Runge-Kutta (RK4) step for simulation.
//
// Callables use the raw-array signatures of a generated header (see eigen.hpp):
//
//   // qdd = M(q)^-1 (tau - h(q, qd)), h = V + G + F, by Cholesky (LLT) of M:
//   auto mass = [](auto*... a) { puma560::mass_matrix(a...); };
//   auto bias = symdyn::rt::bias_from_inverse_dynamics([](auto*... a) { puma560::inverse_dynamics(a...); }, 6);
//   auto qdd  = symdyn::rt::forward_dynamics_llt(mass, bias, q, qd, tau);
//
//   // One RK4 step of length dt with tau held constant over the step:
//   auto fd   = [](auto*... a) { puma560::forward_dynamics(a...); };
//   auto next = symdyn::rt::rk4_step(fd, q, qd, tau, 1e-3);
//   q = next.q;  qd = next.qd;
//
// rk4_step takes either a raw forward-dynamics callable (const S* q, const S* qd, const S* tau,
// S* qdd), such as a generated `forward_dynamics`, or an Eigen one (q, qd, tau) -> qdd, such as
// a lambda around forward_dynamics_llt.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "symdyn/runtime/eigen.hpp"

namespace symdyn::rt {

// h(q, qd) = V(q, qd) + G(q) + F(qd) as a raw-array callable (const S* q, const S* qd, S* h),
// evaluated as inverse_dynamics(q, qd, 0) of an n-joint robot.
template <class Id>
auto bias_from_inverse_dynamics(Id inverse_dynamics, int n) {
  return [id = std::move(inverse_dynamics), n](const auto* q, const auto* qd, auto* h) {
    using S = std::remove_const_t<std::remove_pointer_t<decltype(q)>>;
    const std::vector<S> zero(static_cast<std::size_t>(n), S(0));
    id(q, qd, zero.data(), h);
  };
}

// qdd = M(q)^-1 (tau - h(q, qd)) with Eigen::LLT. mass: (const S* q, S* M), row-major N x N;
// bias: (const S* q, const S* qd, S* h), h = V + G + F. Throws std::domain_error if the
// Cholesky factorisation fails (M not positive definite).
template <class MassFn, class BiasFn, class Dq, class Dqd, class Dtau>
detail::PlainVector<Dq> forward_dynamics_llt(MassFn&& mass, BiasFn&& bias, const Eigen::MatrixBase<Dq>& q,
                                             const Eigen::MatrixBase<Dqd>& qd, const Eigen::MatrixBase<Dtau>& tau) {
  detail::check_sizes("forward_dynamics_llt", q, qd, tau);
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  const Eigen::Matrix<S, N, N> M = mass_matrix(std::forward<MassFn>(mass), q);
  const detail::PlainVector<Dq> h =
      detail::call<S, N, 1>(std::forward<BiasFn>(bias), q.size(), 1, detail::plain(q), detail::plain(qd));
  const Eigen::LLT<Eigen::Matrix<S, N, N>> llt(M);
  if (llt.info() != Eigen::Success)
    throw std::domain_error("symdyn::rt::forward_dynamics_llt: M(q) is not positive definite");
  return llt.solve(detail::plain(tau) - h);
}

// Joint positions and velocities.
template <class Scalar, int N>
struct JointState {
  Vector<Scalar, N> q;
  Vector<Scalar, N> qd;
};

namespace detail {

template <class F, class S, int N>
Vector<S, N> accelerations(F& f, const Vector<S, N>& q, const Vector<S, N>& qd, const Vector<S, N>& tau) {
  if constexpr (std::is_invocable_v<F&, const S*, const S*, const S*, S*>) {
    return forward_dynamics(f, q, qd, tau);
  } else {
    static_assert(std::is_invocable_v<F&, const Vector<S, N>&, const Vector<S, N>&, const Vector<S, N>&>,
                  "symdyn::rt::rk4_step: qdd_fn must be (const S*, const S*, const S*, S*) or (q, qd, tau) -> qdd");
    return Vector<S, N>(f(q, qd, tau));
  }
}

}  // namespace detail

// One classical RK4 step of x' = (qd, qdd(q, qd, tau)) over dt, with tau constant over the step.
template <class F, class Dq, class Dqd, class Dtau>
JointState<typename Dq::Scalar, Dq::RowsAtCompileTime> rk4_step(F&& qdd_fn, const Eigen::MatrixBase<Dq>& q,
                                                                const Eigen::MatrixBase<Dqd>& qd,
                                                                const Eigen::MatrixBase<Dtau>& tau,
                                                                const typename Dq::Scalar dt) {
  detail::check_sizes("rk4_step", q, qd, tau);
  using S = typename Dq::Scalar;
  using V = detail::PlainVector<Dq>;
  const V q0 = q, v0 = qd, u = tau;
  const S half = dt / S(2);
  const V a1 = detail::accelerations(qdd_fn, q0, v0, u);
  const V v2 = v0 + half * a1;
  const V a2 = detail::accelerations(qdd_fn, V(q0 + half * v0), v2, u);
  const V v3 = v0 + half * a2;
  const V a3 = detail::accelerations(qdd_fn, V(q0 + half * v2), v3, u);
  const V v4 = v0 + dt * a3;
  const V a4 = detail::accelerations(qdd_fn, V(q0 + dt * v3), v4, u);
  const S sixth = dt / S(6);
  return {V(q0 + sixth * (v0 + S(2) * v2 + S(2) * v3 + v4)), V(v0 + sixth * (a1 + S(2) * a2 + S(2) * a3 + a4))};
}

}  // namespace symdyn::rt
