// symdyn/runtime/simd.hpp: the generated headers instantiated with rt::Simd<W> and run through
// rt::batch (structure of arrays) must give the scalar double results within 2 ulp, lane by
// lane, including the lanes of a last, partial block. The expected values are the double
// instantiation of the same header, one state at a time. Built twice (tests/codegen/
// CMakeLists.txt): with the build type's flags (SSE2: kSimdWidth 2) and, where the compiler
// takes it, with -march=native -ffp-contract=off (AVX-512 here: kSimdWidth 8). Without -ffp-contract=off a compiler may contract a*b + c into an
// FMA differently in the scalar and the vector code, and the results then differ by rounding
// (see the README). The build's own width runs for every robot, Simd<2>, <4> and <8> for the
// PUMA 560.
#include "derivatives_robots.hpp"  // first: the generated headers compile on their own

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "symdyn/runtime/simd.hpp"

using namespace codegen_test;
namespace rt = symdyn::rt;

namespace {

// The distance in units in the last place between two doubles (0 for equal, also -0 and +0;
// NaN against NaN counts as equal; NaN against a number as infinitely far).
std::uint64_t ulp_distance(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : UINT64_MAX;
  if (a == b) return 0;
  auto key = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;  // monotone in x
  };
  const std::int64_t ka = key(a), kb = key(b);
  return ka > kb ? static_cast<std::uint64_t>(ka) - static_cast<std::uint64_t>(kb)
                 : static_cast<std::uint64_t>(kb) - static_cast<std::uint64_t>(ka);
}

// count states, structure of arrays: entry i of state k at [i * count + k].
struct Batch {
  int n, count;
  std::vector<double> q, qd, qdd;
};

Batch random_batch(int n, int count, unsigned seed) {
  Batch b{n, count, std::vector<double>(n * count), std::vector<double>(n * count), std::vector<double>(n * count)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2.0, 2.0), accel(-3.0, 3.0);
  for (int k = 0; k < count; ++k)
    for (int i = 0; i < n; ++i) {
      b.q[i * count + k] = angle(rng);
      // every 7th velocity exactly 0: the Coulomb friction's select at rest
      b.qd[i * count + k] = (k + i) % 7 == 0 ? 0.0 : rate(rng);
      b.qdd[i * count + k] = accel(rng);
    }
  return b;
}

// State k of the batch, one entry array at a time.
std::vector<double> state(const std::vector<double>& soa, int n, int count, int k) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = soa[i * count + k];
  return v;
}

struct Worst {
  std::uint64_t ulps = 0;
  std::string where;
  void update(const std::vector<double>& batched, const std::vector<double>& scalar, int entries, int count, int k,
              const char* what) {
    for (int i = 0; i < entries; ++i) {
      const std::uint64_t d = ulp_distance(batched[i * count + k], scalar[i]);
      if (d > ulps || where.empty()) {
        if (d > ulps) ulps = d;
        where = std::string(what) + " entry " + std::to_string(i) + " of state " + std::to_string(k);
      }
    }
  }
};

// tau, M, G, forward dynamics and the three derivative functions of `Robot` through
// rt::batch<W>, against the double functions state by state.
template <int W, class Robot>
void check_batch(const Robot& robot, const std::string& name, int count) {
  constexpr int n = Robot::dof;
  const Batch b = random_batch(n, count, 20261216u + static_cast<unsigned>(count));
  std::vector<double> tau(n * count), M(n * n * count), G(n * count), qdd(n * count), A(n * n * count),
      B(n * n * count), C(n * n * count), Mi(n * n * count), Gd(n * n * count);
  rt::batch<W>(
      count, [&](const auto* q, const auto* qd, const auto* qdd_in, auto* t) { robot.tau(q, qd, qdd_in, t); },
      rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(b.qdd.data()), rt::out<n>(tau.data()));
  rt::batch<W>(count, [&](const auto* q, auto* m) { robot.M(q, m); }, rt::in<n>(b.q.data()),
               rt::out<n * n>(M.data()));
  rt::batch<W>(count, [&](const auto* q, auto* g) { robot.G(q, g); }, rt::in<n>(b.q.data()), rt::out<n>(G.data()));
  // forward dynamics at the batched tau
  rt::batch<W>(
      count, [&](const auto* q, const auto* qd, const auto* t, auto* a) { robot.fd(q, qd, t, a); },
      rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(tau.data()), rt::out<n>(qdd.data()));
  rt::batch<W>(
      count, [&](const auto* q, const auto* qd, const auto* a, auto* x, auto* y) { robot.id_d(q, qd, a, x, y); },
      rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(b.qdd.data()), rt::out<n * n>(A.data()),
      rt::out<n * n>(B.data()));
  rt::batch<W>(
      count,
      [&](const auto* q, const auto* qd, const auto* t, auto* x, auto* y, auto* m) { robot.fd_d(q, qd, t, x, y, m); },
      rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(tau.data()), rt::out<n * n>(C.data()),
      rt::out<n * n>(Gd.data()), rt::out<n * n>(Mi.data()));
  std::vector<double> Gq(n * n * count);
  rt::batch<W>(count, [&](const auto* q, auto* g) { robot.G_d(q, g); }, rt::in<n>(b.q.data()),
               rt::out<n * n>(Gq.data()));

  Worst w;
  for (int k = 0; k < count; ++k) {
    const auto q = state(b.q, n, count, k), qd = state(b.qd, n, count, k), a = state(b.qdd, n, count, k);
    std::vector<double> t(n), m(n * n), g(n), f(n), x(n * n), y(n * n), u(n * n), v(n * n), mi(n * n), gq(n * n);
    robot.tau(q.data(), qd.data(), a.data(), t.data());
    robot.M(q.data(), m.data());
    robot.G(q.data(), g.data());
    const auto tk = state(tau, n, count, k);
    robot.fd(q.data(), qd.data(), tk.data(), f.data());
    robot.id_d(q.data(), qd.data(), a.data(), x.data(), y.data());
    robot.fd_d(q.data(), qd.data(), tk.data(), u.data(), v.data(), mi.data());
    robot.G_d(q.data(), gq.data());
    w.update(tau, t, n, count, k, "tau");
    w.update(M, m, n * n, count, k, "M");
    w.update(G, g, n, count, k, "G");
    w.update(qdd, f, n, count, k, "forward dynamics");
    w.update(A, x, n * n, count, k, "dtau/dq");
    w.update(B, y, n * n, count, k, "dtau/dqd");
    w.update(C, u, n * n, count, k, "dqdd/dq");
    w.update(Gd, v, n * n, count, k, "dqdd/dqd");
    w.update(Mi, mi, n * n, count, k, "Minv");
    w.update(Gq, gq, n * n, count, k, "dG/dq");
  }
  INFO(name << ", Simd<" << W << ">, " << count << " states (" << count % W << " in the last block): worst "
            << w.ulps << " ulp at " << w.where);
  CHECK(w.ulps <= 2);
}

// Generic forwarding of one header's functions (any scalar).
#define SYMDYN_TEST_ROBOT(NAME, NS, P)                                                                          \
  struct NAME {                                                                                                \
    static constexpr int dof = NS::dof;                                                                        \
    template <class S> void tau(const S* q, const S* qd, const S* a, S* t) const { NS::inverse_dynamics(P q, qd, a, t); } \
    template <class S> void M(const S* q, S* m) const { NS::mass_matrix(P q, m); }                               \
    template <class S> void G(const S* q, S* g) const { NS::gravity(P q, g); }                                   \
    template <class S> void fd(const S* q, const S* qd, const S* t, S* a) const { NS::forward_dynamics(P q, qd, t, a); } \
    template <class S> void id_d(const S* q, const S* qd, const S* a, S* x, S* y) const {                       \
      NS::inverse_dynamics_derivatives(P q, qd, a, x, y);                                                      \
    }                                                                                                          \
    template <class S> void fd_d(const S* q, const S* qd, const S* t, S* x, S* y, S* m) const {                 \
      NS::forward_dynamics_derivatives(P q, qd, t, x, y, m);                                                   \
    }                                                                                                          \
    template <class S> void G_d(const S* q, S* g) const { NS::gravity_derivatives(P q, g); }                     \
  }
#define SYMDYN_TEST_COMMA2 ,
template <class S>
craig_2r::Parameters<S> craig_params() {
  return Craig2r(kValues).params<S>();
}
SYMDYN_TEST_ROBOT(Puma, puma560, );
SYMDYN_TEST_ROBOT(PumaAkb, puma560_akb, );
SYMDYN_TEST_ROBOT(Stanford, stanford_arm, );
SYMDYN_TEST_ROBOT(Panda, panda, );
SYMDYN_TEST_ROBOT(Craig, craig_2r, craig_params<S>() SYMDYN_TEST_COMMA2);
#undef SYMDYN_TEST_ROBOT
#undef SYMDYN_TEST_COMMA2

// The build's own width (kSimdWidth) for every robot; the other widths for the PUMA 560 only
// (each width instantiates every function again, which costs compile time).
template <class Robot, int... W>
void check_widths(const std::string& name) {
  const Robot r{};
  for (int count : {1, 5, 8, 13, 64, 203}) (check_batch<W>(r, name, count), ...);
}

}  // namespace

TEST_CASE("Simd sin_cos equals the header's double kernel bit for bit, libm beyond 1e5", "[codegen][simd]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-50, 50);
  for (int t = 0; t < 2000; ++t) {
    rt::Simd<8> a, s, c;
    double xs[8];
    for (int i = 0; i < 8; ++i) xs[i] = x(rng);
    xs[t % 8] = t % 3 == 0 ? 3e5 : (t % 3 == 1 ? -1e7 : std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < 8; ++i) a.set(i, xs[i]);
    sin_cos(a, s, c);
    double ss[8], cs[8];
    puma560::detail::sin_cos(xs, ss, cs);
    for (int i = 0; i < 8; ++i) {
      INFO("x = " << xs[i]);
      CHECK(ulp_distance(s[i], ss[i]) == 0);
      CHECK(ulp_distance(c[i], cs[i]) == 0);
    }
  }
  INFO("kSimdWidth = " << rt::kSimdWidth);
  CHECK(rt::kSimdWidth >= 2);
}

// The same bits, -0 and +0 told apart (ulp_distance counts them equal).
bool same_bits(double a, double b) {
  std::uint64_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  return ia == ib || (std::isnan(a) && std::isnan(b));
}

TEST_CASE("Simd sin_cos: quadrant edges, signed zeros and the array overload, bit for bit", "[codegen][simd]") {
  // Angles where the quadrant changes or the reduced argument is 0: k pi/2 for k in -9..9 (and
  // the doubles next to them), -0 and +0, odd multiples of pi/4 and their neighbours.
  const double half_pi = 1.5707963267948966;
  std::vector<double> xs = {0.0, -0.0, 1e5, -1e5, std::nextafter(1e5, 2e5), 5e-324, -5e-324};
  for (int k = -9; k <= 9; ++k)
    for (double x : {k * half_pi, (k + 0.5) * half_pi}) {
      xs.push_back(x);
      xs.push_back(std::nextafter(x, 1e9));
      xs.push_back(std::nextafter(x, -1e9));
    }
  while (xs.size() % 8 != 0) xs.push_back(0.25);
  // Simd<8> one at a time, and arrays of angles through the header's detail::sin_cos (which
  // finds rt::sin_cos_array by ADL); in the array, one angle out of range in some blocks.
  constexpr int n = 3;
  for (std::size_t b = 0; b < xs.size(); b += 8) {
    rt::Simd<8> a[n], s[n], c[n], s1, c1;
    double x[n][8];
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < 8; ++i) {
        x[j][i] = xs[(b + 8 * j + i) % xs.size()];
        if (b % 24 == 8 && j == 1 && i == 3) x[j][i] = 4e5;  // libm for one lane of one angle
        a[j].set(i, x[j][i]);
      }
    puma560::detail::sin_cos(a, s, c);
    for (int j = 0; j < n; ++j) {
      sin_cos(a[j], s1, c1);
      double ss[8], cs[8];
      puma560::detail::sin_cos(x[j], ss, cs);
      for (int i = 0; i < 8; ++i) {
        INFO("x = " << x[j][i]);
        CHECK(same_bits(s[j][i], ss[i]));
        CHECK(same_bits(c[j][i], cs[i]));
        CHECK(same_bits(s1[i], ss[i]));
        CHECK(same_bits(c1[i], cs[i]));
      }
    }
  }
}

TEST_CASE("Simd batches: PUMA 560 (friction) within 2 ulp of double, remainders included", "[codegen][simd]") {
  check_widths<Puma, 2, 4, 8>("puma560");
}
TEST_CASE("Simd batches: PUMA 560 AKB within 2 ulp of double", "[codegen][simd]") { check_widths<PumaAkb, rt::kSimdWidth>("puma560_akb"); }
TEST_CASE("Simd batches: Stanford arm (prismatic) within 2 ulp of double", "[codegen][simd]") {
  check_widths<Stanford, rt::kSimdWidth>("stanford_arm");
}
TEST_CASE("Simd batches: Panda within 2 ulp of double", "[codegen][simd]") { check_widths<Panda, rt::kSimdWidth>("panda"); }
TEST_CASE("Simd batches: craig_2r (Parameters<Simd>) within 2 ulp of double", "[codegen][simd]") {
  check_widths<Craig, rt::kSimdWidth>("craig_2r");
}

TEST_CASE("rt::AlignedVector: 64-byte aligned storage, and batches over it give the same bits", "[codegen][simd]") {
  auto aligned = [](const double* p) { return reinterpret_cast<std::uintptr_t>(p) % 64 == 0; };
  for (std::size_t size : {1u, 7u, 8u, 1000u, 6u * 203u}) {
    rt::AlignedVector v(size, 1.5);
    INFO("size " << size);
    CHECK(aligned(v.data()));
    v.push_back(2.0);  // may reallocate: the new block is aligned too
    CHECK(aligned(v.data()));
    const rt::AlignedVector copy = v;
    CHECK(aligned(copy.data()));
    CHECK(copy == v);
  }
  static_assert(rt::AlignedAllocator<double>::alignment == 64, "one cache line, one AVX-512 vector");
  // A size whose bytes overflow std::size_t is refused, as std::allocator refuses it.
  CHECK_THROWS_AS(rt::AlignedAllocator<double>().allocate(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);

  // The PUMA 560's tau over 203 states (25 full blocks of 8 and a partial one), from
  // std::vector arrays and from AlignedVector copies of them.
  constexpr int n = puma560::dof, count = 203;
  const Batch b = random_batch(n, count, 7u);
  const rt::AlignedVector q(b.q.begin(), b.q.end()), qd(b.qd.begin(), b.qd.end()), qdd(b.qdd.begin(), b.qdd.end());
  std::vector<double> plain(n * count);
  rt::AlignedVector tau(n * count);
  auto tau_fn = [](const auto* x, const auto* xd, const auto* xdd, auto* t) { puma560::inverse_dynamics(x, xd, xdd, t); };
  rt::batch(count, tau_fn, rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(b.qdd.data()), rt::out<n>(plain.data()));
  rt::batch(count, tau_fn, rt::in<n>(q.data()), rt::in<n>(qd.data()), rt::in<n>(qdd.data()), rt::out<n>(tau.data()));
  CHECK(aligned(tau.data()));
  CHECK(std::memcmp(plain.data(), tau.data(), sizeof(double) * n * count) == 0);
}

TEST_CASE("rt::batch with strides: rows padded to a multiple of W, the same bits as without", "[codegen][simd]") {
  constexpr int n = puma560::dof, count = 203, stride = 208;  // 203 rounded up to a multiple of 8
  const Batch b = random_batch(n, count, 11u);
  auto padded = [&](const std::vector<double>& soa) {  // rows `stride` apart, the padding -7.0
    rt::AlignedVector p(static_cast<std::size_t>(n) * stride, -7.0);
    for (int i = 0; i < n; ++i) std::copy(soa.begin() + i * count, soa.begin() + (i + 1) * count, p.begin() + i * stride);
    return p;
  };
  const rt::AlignedVector q = padded(b.q), qd = padded(b.qd), qdd = padded(b.qdd);
  auto tau_fn = [](const auto* x, const auto* xd, const auto* xdd, auto* t) { puma560::inverse_dynamics(x, xd, xdd, t); };
  std::vector<double> plain(n * count);
  rt::batch(count, tau_fn, rt::in<n>(b.q.data()), rt::in<n>(b.qd.data()), rt::in<n>(b.qdd.data()), rt::out<n>(plain.data()));

  // Strided inputs and outputs: the real entries equal the unstrided batch, the padding of the
  // output rows is left as it was.
  rt::AlignedVector tau(static_cast<std::size_t>(n) * stride, -7.0);
  rt::batch(count, tau_fn, rt::in<n>(q.data(), stride), rt::in<n>(qd.data(), stride), rt::in<n>(qdd.data(), stride),
            rt::out<n>(tau.data(), stride));
  int differ = 0, padding_written = 0;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < count; ++k) differ += std::memcmp(&tau[i * stride + k], &plain[i * count + k], sizeof(double)) != 0;
    for (int k = count; k < stride; ++k) padding_written += tau[i * stride + k] != -7.0;
  }
  CHECK(differ == 0);
  CHECK(padding_written == 0);

  // Strided inputs, an unstrided output; a stride equal to count is the same as none.
  std::vector<double> mixed(n * count);
  rt::batch(count, tau_fn, rt::in<n>(q.data(), stride), rt::in<n>(qd.data(), stride), rt::in<n>(qdd.data(), stride),
            rt::out<n>(mixed.data(), count));
  CHECK(std::memcmp(mixed.data(), plain.data(), sizeof(double) * n * count) == 0);

  // A stride below count would make rows overlap: refused before anything is written.
  std::vector<double> untouched(n * count, -7.0);
  CHECK_THROWS_AS(rt::batch(count, tau_fn, rt::in<n>(b.q.data()), rt::in<n>(b.qd.data(), count - 1), rt::in<n>(b.qdd.data()),
                            rt::out<n>(untouched.data())),
                  std::invalid_argument);
  CHECK(std::all_of(untouched.begin(), untouched.end(), [](double x) { return x == -7.0; }));
}
