#pragma once
// Eigen views over the raw-array functions of a generated header (`symdyn generate`).
//
// A generated header has free function templates that read and write plain arrays: vectors of
// length N and row-major matrices (see "Generated header contract" in ARCHITECTURE.md). The
// helpers here call any callable with such a signature on Eigen column vectors and return Eigen
// objects (column-major, like every Eigen default):
//
//   Eigen::Matrix<double, 6, 1> q, qd, qdd;
//   auto M   = symdyn::rt::mass_matrix([](auto*... a) { puma560::mass_matrix(a...); }, q);      // 6x6
//   auto tau = symdyn::rt::inverse_dynamics([](auto*... a) { puma560::inverse_dynamics(a...); },
//                                           q, qd, qdd);                                       // 6x1
//
// * The scalar and the size N come from the argument vectors, fixed-size or Eigen::Dynamic. The
//   arguments may be any column-vector expression (`q + h * qd`); they are evaluated first.
// * The callable is anything invocable with the raw signature. A generic lambda as above
//   forwards to a generated function in one line and deduces the scalar; it also picks the
//   raw-array overload when a header has several (a name such as `puma560::gravity<double>` can
//   be passed directly only when it is not overloaded). For a model with symbolic parameters,
//   bind the `Parameters` argument in the lambda:
//       craig_2r::Parameters<double> p;  p.m1 = 1.5;  ...
//       auto M = symdyn::rt::mass_matrix([&](auto*... a) { craig_2r::mass_matrix(p, a...); }, q);
// * Outputs are filled with NaN (for scalars that have one) before the call, so an entry that a
//   generated function forgets to write shows up in every comparison.
// * Sizes of dynamic-size arguments are checked (std::invalid_argument on a mismatch).
//
// Also here: the column order of Craig's Coriolis matrix B and the products qd_j qd_k it multiplies.

#include <Eigen/Core>

#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace symdyn::rt {

template <class Scalar, int N>
using Vector = Eigen::Matrix<Scalar, N, 1>;

// Number of columns of Craig's B for n joints: n(n-1)/2 (Eigen::Dynamic stays Dynamic).
constexpr int craig_coriolis_columns(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : n * (n - 1) / 2; }

// The column of B that multiplies qd_j qd_k (0-based, j < k < n), in the contract's order
// (1,2),(1,3)..(1,n),(2,3).. in Craig's 1-based numbering.
constexpr int craig_coriolis_column(int j, int k, int n) { return j * (2 * n - j - 1) / 2 + (k - j - 1); }

namespace detail {

// Eigen forbids RowMajor column vectors; their storage is the same either way.
template <class S, int R, int C>
using RowMajorMatrix = Eigen::Matrix<S, R, C, (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

template <class D>
using PlainVector = Vector<typename D::Scalar, D::RowsAtCompileTime>;

template <class D>
PlainVector<D> plain(const Eigen::MatrixBase<D>& v) {
  static_assert(D::ColsAtCompileTime == 1, "symdyn::rt: arguments must be column vectors");
  return PlainVector<D>(v);
}

template <class D, class... Ds>
void check_sizes(const char* what, const Eigen::MatrixBase<D>& first, const Eigen::MatrixBase<Ds>&... rest) {
  constexpr int n = D::RowsAtCompileTime;
  static_assert(((int(Ds::RowsAtCompileTime) == n || int(Ds::RowsAtCompileTime) == Eigen::Dynamic ||
                  n == Eigen::Dynamic) && ...),
                "symdyn::rt: argument vectors have different fixed sizes");
  static_assert((std::is_same_v<typename Ds::Scalar, typename D::Scalar> && ...),
                "symdyn::rt: argument vectors have different scalar types");
  if (((rest.size() != first.size()) || ...))
    throw std::invalid_argument(std::string("symdyn::rt::") + what + ": argument vectors have different sizes");
}

// out(rows x cols) filled by f(in.data()..., out.data()), the raw output being row-major.
template <class S, int R, int C, class F, class... V>
Eigen::Matrix<S, R, C> call(F&& f, Eigen::Index rows, Eigen::Index cols, const V&... in) {
  RowMajorMatrix<S, R, C> out;
  out.resize(rows, cols);
  if constexpr (std::numeric_limits<S>::has_quiet_NaN)
    out.setConstant(std::numeric_limits<S>::quiet_NaN());
  else
    out.setZero();
  std::forward<F>(f)(in.data()..., out.data());
  return Eigen::Matrix<S, R, C>(out);
}

}  // namespace detail

// tau = inverse_dynamics(q, qd, qdd); f: (const S* q, const S* qd, const S* qdd, S* tau).
template <class F, class Dq, class Dqd, class Dqdd>
detail::PlainVector<Dq> inverse_dynamics(F&& f, const Eigen::MatrixBase<Dq>& q, const Eigen::MatrixBase<Dqd>& qd,
                                         const Eigen::MatrixBase<Dqdd>& qdd) {
  detail::check_sizes("inverse_dynamics", q, qd, qdd);
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, 1>(std::forward<F>(f), q.size(), 1, detail::plain(q), detail::plain(qd),
                               detail::plain(qdd));
}

// M(q), N x N; f: (const S* q, S* M).
template <class F, class Dq>
Eigen::Matrix<typename Dq::Scalar, Dq::RowsAtCompileTime, Dq::RowsAtCompileTime> mass_matrix(
    F&& f, const Eigen::MatrixBase<Dq>& q) {
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, N>(std::forward<F>(f), q.size(), q.size(), detail::plain(q));
}

// G(q); f: (const S* q, S* g).
template <class F, class Dq>
detail::PlainVector<Dq> gravity(F&& f, const Eigen::MatrixBase<Dq>& q) {
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, 1>(std::forward<F>(f), q.size(), 1, detail::plain(q));
}

// V(q, qd); f: (const S* q, const S* qd, S* v).
template <class F, class Dq, class Dqd>
detail::PlainVector<Dq> coriolis_centrifugal(F&& f, const Eigen::MatrixBase<Dq>& q, const Eigen::MatrixBase<Dqd>& qd) {
  detail::check_sizes("coriolis_centrifugal", q, qd);
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, 1>(std::forward<F>(f), q.size(), 1, detail::plain(q), detail::plain(qd));
}

// C(q, qd), N x N, with C qd = V; f: (const S* q, const S* qd, S* C).
template <class F, class Dq, class Dqd>
Eigen::Matrix<typename Dq::Scalar, Dq::RowsAtCompileTime, Dq::RowsAtCompileTime> coriolis_matrix(
    F&& f, const Eigen::MatrixBase<Dq>& q, const Eigen::MatrixBase<Dqd>& qd) {
  detail::check_sizes("coriolis_matrix", q, qd);
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, N>(std::forward<F>(f), q.size(), q.size(), detail::plain(q), detail::plain(qd));
}

// Craig's B(q), N x N(N-1)/2 (columns as craig_coriolis_column); f: (const S* q, S* B).
template <class F, class Dq>
Eigen::Matrix<typename Dq::Scalar, Dq::RowsAtCompileTime, craig_coriolis_columns(Dq::RowsAtCompileTime)>
craig_coriolis(F&& f, const Eigen::MatrixBase<Dq>& q) {
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  const Eigen::Index n = q.size();
  return detail::call<S, N, craig_coriolis_columns(N)>(std::forward<F>(f), n, n * (n - 1) / 2, detail::plain(q));
}

// Craig's centrifugal C(q), N x N (column j multiplies qd_j^2); f: (const S* q, S* C).
template <class F, class Dq>
Eigen::Matrix<typename Dq::Scalar, Dq::RowsAtCompileTime, Dq::RowsAtCompileTime> craig_centrifugal(
    F&& f, const Eigen::MatrixBase<Dq>& q) {
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, N>(std::forward<F>(f), q.size(), q.size(), detail::plain(q));
}

// F(qd); f: (const S* qd, S* f).
template <class F, class Dqd>
detail::PlainVector<Dqd> friction(F&& f, const Eigen::MatrixBase<Dqd>& qd) {
  using S = typename Dqd::Scalar;
  constexpr int N = Dqd::RowsAtCompileTime;
  return detail::call<S, N, 1>(std::forward<F>(f), qd.size(), 1, detail::plain(qd));
}

// qdd = forward_dynamics(q, qd, tau); f: (const S* q, const S* qd, const S* tau, S* qdd).
template <class F, class Dq, class Dqd, class Dtau>
detail::PlainVector<Dq> forward_dynamics(F&& f, const Eigen::MatrixBase<Dq>& q, const Eigen::MatrixBase<Dqd>& qd,
                                         const Eigen::MatrixBase<Dtau>& tau) {
  detail::check_sizes("forward_dynamics", q, qd, tau);
  using S = typename Dq::Scalar;
  constexpr int N = Dq::RowsAtCompileTime;
  return detail::call<S, N, 1>(std::forward<F>(f), q.size(), 1, detail::plain(q), detail::plain(qd),
                               detail::plain(tau));
}

// The products B multiplies: (qd_j qd_k) for j < k in craig_coriolis_column order, so that
// V = B(q) * coriolis_products(qd) + C(q) * centrifugal_products(qd).
template <class Dqd>
Vector<typename Dqd::Scalar, craig_coriolis_columns(Dqd::RowsAtCompileTime)> coriolis_products(
    const Eigen::MatrixBase<Dqd>& qd) {
  const auto v = detail::plain(qd);
  const int n = static_cast<int>(v.size());
  Vector<typename Dqd::Scalar, craig_coriolis_columns(Dqd::RowsAtCompileTime)> out;
  out.resize(n * (n - 1) / 2);
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) out(craig_coriolis_column(j, k, n)) = v(j) * v(k);
  return out;
}

// (qd_j^2), the products Craig's centrifugal matrix multiplies.
template <class Dqd>
detail::PlainVector<Dqd> centrifugal_products(const Eigen::MatrixBase<Dqd>& qd) {
  auto v = detail::plain(qd);
  return v.cwiseProduct(v);
}

}  // namespace symdyn::rt
