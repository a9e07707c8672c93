#pragma once
// Numeric consistency checks of a robot's dynamics functions, as the tests use them.
//
// Every check returns a number (an error, 0 when exact) rather than a verdict, so that callers
// choose and report their own tolerance. Callables have the raw-array signatures of a generated
// header (see eigen.hpp), e.g. `puma560::mass_matrix<double>`.
//
//   max_relative_difference(a, ref)   max_i |a_i - ref_i| / max(1, |ref_i|) (NaN or a size mismatch: +inf)
//   symmetry_error(M)                 max |M - M^T| / max(1, max |M|)
//   is_positive_definite(M)           Eigen::LLT succeeds;  min_eigenvalue(M) of the symmetric part
//   skew_symmetry_error(M, C, q, qd)  Mdot - 2 C(q, qd) skew-symmetric, Mdot by central differences
//                                     along qd: M(q + h qd) - M(q - h qd) over 2h
//   christoffel_symbols(M, q)         Gamma[i](j, k) = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i),
//                                     derivatives by central differences
//   christoffel_coriolis_matrix(G,qd) C_ij = sum_k Gamma[i](j, k) qd_k
//   forward_inverse_error(ID, FD, q, qd, qdd)   FD(q, qd, ID(q, qd, qdd)) vs qdd
//   central_difference_jacobian(f, x) J(:, k) = (f(x + h e_k) - f(x - h e_k)) / 2h for an Eigen
//                                     function f: vector -> vector
//
// Central-difference steps default to 1e-5 (error ~1e-10 relative for smooth dynamics of unit
// scale: truncation h^2 against round-off eps / h).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "symdyn/runtime/eigen.hpp"

namespace symdyn::rt {

// max |m_ij| (0 for an empty matrix; +inf if an entry is NaN).
template <class D>
double max_abs(const Eigen::MatrixBase<D>& m) {
  double worst = 0;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      const double a = std::abs(static_cast<double>(m(i, j)));
      if (std::isnan(a)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, a);
    }
  return worst;
}

// max over entries of |value - reference| / max(floor, |reference|): relative error for large
// entries, absolute error below `floor`. +inf on a shape mismatch or a NaN anywhere.
template <class A, class B>
double max_relative_difference(const Eigen::MatrixBase<A>& value, const Eigen::MatrixBase<B>& reference,
                               double floor = 1.0) {
  if (value.rows() != reference.rows() || value.cols() != reference.cols())
    return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (Eigen::Index j = 0; j < value.cols(); ++j)
    for (Eigen::Index i = 0; i < value.rows(); ++i) {
      const double v = static_cast<double>(value(i, j));
      const double r = static_cast<double>(reference(i, j));
      const double d = std::abs(v - r) / std::max(floor, std::abs(r));
      if (std::isnan(d)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, d);
    }
  return worst;
}

inline double max_relative_difference(const std::vector<double>& value, const std::vector<double>& reference,
                                      double floor = 1.0) {
  using Map = Eigen::Map<const Eigen::VectorXd>;
  if (value.size() != reference.size()) return std::numeric_limits<double>::infinity();
  return max_relative_difference(Map(value.data(), static_cast<Eigen::Index>(value.size())),
                                 Map(reference.data(), static_cast<Eigen::Index>(reference.size())), floor);
}

// max |M - M^T| / max(1, max |M|); +inf for a non-square matrix.
template <class D>
double symmetry_error(const Eigen::MatrixBase<D>& M) {
  if (M.rows() != M.cols()) return std::numeric_limits<double>::infinity();
  return max_abs(M - M.transpose()) / std::max(1.0, max_abs(M));
}

// Cholesky (LLT) of M succeeds. Eigen's LLT reads the lower triangle only; check symmetry too.
template <class D>
bool is_positive_definite(const Eigen::MatrixBase<D>& M) {
  if (M.rows() != M.cols()) return false;
  const Eigen::LLT<typename D::PlainObject> llt(M.eval());
  return llt.info() == Eigen::Success;
}

// Smallest eigenvalue of the symmetric part (M + M^T) / 2.
template <class D>
double min_eigenvalue(const Eigen::MatrixBase<D>& M) {
  using P = typename D::PlainObject;
  const P sym = (M + M.transpose()) / typename D::Scalar(2);
  const Eigen::SelfAdjointEigenSolver<P> eig(sym, Eigen::EigenvaluesOnly);
  return static_cast<double>(eig.eigenvalues().minCoeff());
}

// Gamma[i](j, k) = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i), the Christoffel symbols of the
// first kind, with dM/dq_k = (M(q + h e_k) - M(q - h e_k)) / 2h. mass: (const S* q, S* M).
template <class MassFn, class Dq>
std::vector<Eigen::Matrix<typename Dq::Scalar, Dq::RowsAtCompileTime, Dq::RowsAtCompileTime>> christoffel_symbols(
    MassFn&& mass, const Eigen::MatrixBase<Dq>& q, const typename Dq::Scalar h = typename Dq::Scalar(1e-5)) {
  using S = typename Dq::Scalar;
  using Mat = Eigen::Matrix<S, Dq::RowsAtCompileTime, Dq::RowsAtCompileTime>;
  const auto q0 = detail::plain(q);
  const Eigen::Index n = q0.size();
  std::vector<Mat> dM(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    auto qp = q0, qm = q0;
    qp(k) += h;
    qm(k) -= h;
    dM[k] = (mass_matrix(mass, qp) - mass_matrix(mass, qm)) / (S(2) * h);
  }
  std::vector<Mat> gamma(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    gamma[i].resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < n; ++k) gamma[i](j, k) = (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) / S(2);
  }
  return gamma;
}

// C_ij = sum_k Gamma[i](j, k) qd_k: the Coriolis matrix of the Christoffel symbols.
template <class S, int N, class Dqd>
Eigen::Matrix<S, N, N> christoffel_coriolis_matrix(const std::vector<Eigen::Matrix<S, N, N>>& gamma,
                                                   const Eigen::MatrixBase<Dqd>& qd) {
  const Eigen::Index n = qd.size();
  Eigen::Matrix<S, N, N> C;
  C.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) C.row(i) = (gamma[i] * qd).transpose();
  return C;
}

// Mdot - 2 C(q, qd) is skew-symmetric: returns max |S + S^T| / max(1, max |Mdot|, 2 max |C|) for
// S = Mdot - 2 C, Mdot = (M(q + h qd) - M(q - h qd)) / 2h. mass: (const S* q, S* M);
// coriolis: (const S* q, const S* qd, S* C).
template <class MassFn, class CoriolisFn, class Dq, class Dqd>
double skew_symmetry_error(MassFn&& mass, CoriolisFn&& coriolis, const Eigen::MatrixBase<Dq>& q,
                           const Eigen::MatrixBase<Dqd>& qd, const typename Dq::Scalar h = typename Dq::Scalar(1e-5)) {
  using S = typename Dq::Scalar;
  const auto q0 = detail::plain(q);
  const auto v = detail::plain(qd);
  const auto Mdot = ((mass_matrix(mass, q0 + h * v) - mass_matrix(mass, q0 - h * v)) / (S(2) * h)).eval();
  const auto C = coriolis_matrix(coriolis, q0, v);
  const auto Sk = (Mdot - S(2) * C).eval();
  const double scale = std::max({1.0, max_abs(Mdot), 2 * max_abs(C)});
  return max_abs(Sk + Sk.transpose()) / scale;
}

// FD(q, qd, ID(q, qd, qdd)) against qdd, as max_relative_difference.
// id: (const S* q, const S* qd, const S* qdd, S* tau); fd: (const S* q, const S* qd, const S* tau, S* qdd).
template <class IdFn, class FdFn, class Dq, class Dqd, class Dqdd>
double forward_inverse_error(IdFn&& id, FdFn&& fd, const Eigen::MatrixBase<Dq>& q, const Eigen::MatrixBase<Dqd>& qd,
                             const Eigen::MatrixBase<Dqdd>& qdd) {
  const auto tau = inverse_dynamics(id, q, qd, qdd);
  return max_relative_difference(forward_dynamics(fd, q, qd, tau), qdd);
}

// Jacobian of an Eigen function f: x -> y (column vectors) by central differences of step h.
template <class F, class Dx>
Eigen::Matrix<typename Dx::Scalar, Eigen::Dynamic, Dx::RowsAtCompileTime> central_difference_jacobian(
    F&& f, const Eigen::MatrixBase<Dx>& x, const typename Dx::Scalar h = typename Dx::Scalar(1e-5)) {
  using S = typename Dx::Scalar;
  const auto x0 = detail::plain(x);
  Eigen::Matrix<S, Eigen::Dynamic, Dx::RowsAtCompileTime> J;
  for (Eigen::Index k = 0; k < x0.size(); ++k) {
    auto xp = x0, xm = x0;
    xp(k) += h;
    xm(k) -= h;
    const Eigen::Matrix<S, Eigen::Dynamic, 1> d = (f(xp) - f(xm)) / (S(2) * h);
    if (k == 0) J.resize(d.size(), x0.size());
    J.col(k) = d;
  }
  return J;
}

}  // namespace symdyn::rt
