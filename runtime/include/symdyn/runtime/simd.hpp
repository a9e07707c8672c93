#pragma once
// A SIMD scalar for the generated headers, and batches of configurations.
//
// symdyn::rt::Simd<W> holds W doubles and behaves as one scalar for the generated templates: the
// arithmetic operators (lane by lane, also with a double on either side), construction from a
// double (all lanes), unary minus, and sin, cos, sqrt found by argument-dependent lookup (the
// headers call them unqualified after `using std::sin;`). So `ns::inverse_dynamics<Simd<W>>`
// evaluates W states in one call, unchanged.
//
//   kSimdWidth  8 with AVX-512 (-march=native on this machine), 4 with AVX, 2 otherwise (SSE2,
//               or any other target: GCC and Clang split a vector type into what the target has)
//   sin, cos    the generated headers' own double kernel (detail::sin_cos: one reduction by pi/2,
//               minimax polynomials, the quadrant applied by exact multiplications), written on
//               whole vectors, so each lane gives the same bits as the double kernel; lanes with
//               |x| > 1e5 or NaN take std::sin and std::cos, as the double kernel does. The
//               headers' sin_cos of an array of angles finds sin_cos_array here, which checks the
//               range of all of them with one branch.
//   comparisons give a Mask; select(mask, a, b) picks lane by lane. The generated friction calls
//               coulomb_friction(v, pos, neg) unqualified; the overload here is a select, so the
//               lanes need no branch.
//
// Batches: rt::batch<W>(count, f, rt::in<N>(q), ..., rt::out<M>(tau)) calls f on blocks of W
// states, with const Simd<W>* for each input and Simd<W>* for each output. The arrays are STRUCTURE
// OF ARRAYS: entry i of state k is array[i * count + k] (joint 1 of every state, then joint 2,
// ...), so a block is one vector load per entry; rt::in<N>(array, stride) and rt::out<N>(array,
// stride) take rows `stride` >= count doubles apart instead (for example count rounded up to a
// multiple of W, so that every row of an aligned array is aligned). A last block of fewer than W
// states (count not a multiple of W) is padded with copies of its first state, computed, and only
// its real lanes are stored. Each block is one call of a function into which f, and everything f
// calls, is inlined (GCC's and Clang's flatten; functions marked noinline stay calls): the block's
// vectors then go from the arrays straight into the generated code (GCC keeps the ones it has no
// register for in stack slots), and the generated function's constants are loaded once per block,
// where they are used, instead of being hoisted out of the loop of blocks to stay live across it.
// Arrays may have any alignment; rt::AlignedVector gives 64-byte aligned ones, whose rows are then
// aligned too when count is a multiple of W, or with a stride (the PUMA 560's batched tau is 5-8%
// faster on them here: no load or store crosses a cache line). Built with AddressSanitizer, the
// block function is not flattened (f stays a call): ASan's instrumentation of one function holding
// a whole inlined header made GCC take about 11 minutes for one test file in CI's sanitizer build
// (under 5 without flatten); the results are the same. Example:
//
//   auto tau_fn = [](const auto* q, const auto* qd, const auto* qdd, auto* tau) {
//     puma560::inverse_dynamics(q, qd, qdd, tau);
//   };
//   rt::batch(count, tau_fn, rt::in<6>(q), rt::in<6>(qd), rt::in<6>(qdd), rt::out<6>(tau));
//
// Without GCC vector extensions (another compiler) Simd<W> is a plain array with loops.

#include <algorithm>
#include <cmath>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
#include <cstddef>
#include <cstring>
#include <new>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace symdyn::rt {

#if defined(__AVX512F__)
inline constexpr int kSimdWidth = 8;
#elif defined(__AVX__)
inline constexpr int kSimdWidth = 4;
#else
inline constexpr int kSimdWidth = 2;
#endif

#if defined(__GNUC__)
#define SYMDYN_SIMD_VECTOR_EXTENSIONS 1
// Every operation is forced inline: in a generated function of thousands of operations GCC
// otherwise stops inlining them (its growth limits), and each becomes a call through memory.
#define SYMDYN_SIMD_INLINE inline __attribute__((always_inline))
#define SYMDYN_SIMD_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#define SYMDYN_SIMD_INLINE inline
#define SYMDYN_SIMD_UNLIKELY(x) (x)
#endif

// 1 when built with AddressSanitizer (GCC defines __SANITIZE_ADDRESS__, Clang has the feature).
#if defined(__SANITIZE_ADDRESS__)
#define SYMDYN_SIMD_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SYMDYN_SIMD_ASAN 1
#endif
#endif
#ifndef SYMDYN_SIMD_ASAN
#define SYMDYN_SIMD_ASAN 0
#endif

template <int W>
struct Simd;

namespace simd_detail {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
template <int W>
struct Types {
  typedef double D __attribute__((vector_size(W * sizeof(double))));
  typedef __INT64_TYPE__ I __attribute__((vector_size(W * 8)));  // what a comparison gives
  typedef __UINT64_TYPE__ U __attribute__((vector_size(W * 8)));
};
#endif
}  // namespace simd_detail

// Lane-wise truth values of a comparison of two Simd<W>.
template <int W>
struct Mask {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
  typename simd_detail::Types<W>::I m;  // -1 (all bits) where true, 0 where false
  bool operator[](int i) const { return m[i] != 0; }
#else
  bool m[W];
  bool operator[](int i) const { return m[i]; }
#endif
  // Whether any lane / every lane is true (a reduction of the lanes' bits: no branch per lane).
  bool any() const {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
    __INT64_TYPE__ r = 0;
    for (int i = 0; i < W; ++i) r |= m[i];
    return r != 0;
#else
    bool r = false;
    for (int i = 0; i < W; ++i) r = r || m[i];
    return r;
#endif
  }
  bool all() const {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
    __INT64_TYPE__ r = -1;
    for (int i = 0; i < W; ++i) r &= m[i];
    return r != 0;
#else
    bool r = true;
    for (int i = 0; i < W; ++i) r = r && m[i];
    return r;
#endif
  }
  friend SYMDYN_SIMD_INLINE Mask operator&(const Mask& a, const Mask& b) {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
    return {a.m & b.m};
#else
    Mask r;
    for (int i = 0; i < W; ++i) r.m[i] = a.m[i] && b.m[i];
    return r;
#endif
  }
};

template <int W>
struct Simd {
  static_assert(W >= 1 && (W & (W - 1)) == 0, "Simd<W>: W must be a power of two");
  static constexpr int width = W;
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
  using Vec = typename simd_detail::Types<W>::D;
  Vec v;

  Simd() = default;
  SYMDYN_SIMD_INLINE Simd(double x) : v(x - Vec{}) {}  // NOLINT: implicit, as for a scalar type; x - 0 keeps -0
  Simd(int x) : Simd(static_cast<double>(x)) {}  // NOLINT
  SYMDYN_SIMD_INLINE explicit Simd(Vec x) : v(x) {}
  double operator[](int i) const { return v[i]; }
  void set(int i, double x) { v[i] = x; }

  friend SYMDYN_SIMD_INLINE Simd operator+(const Simd& a, const Simd& b) { return Simd(a.v + b.v); }
  friend SYMDYN_SIMD_INLINE Simd operator-(const Simd& a, const Simd& b) { return Simd(a.v - b.v); }
  friend SYMDYN_SIMD_INLINE Simd operator*(const Simd& a, const Simd& b) { return Simd(a.v * b.v); }
  friend SYMDYN_SIMD_INLINE Simd operator/(const Simd& a, const Simd& b) { return Simd(a.v / b.v); }
  friend SYMDYN_SIMD_INLINE Simd operator-(const Simd& a) { return Simd(-a.v); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator<(const Simd& a, const Simd& b) { return {a.v < b.v}; }
  friend SYMDYN_SIMD_INLINE Mask<W> operator>(const Simd& a, const Simd& b) { return {a.v > b.v}; }
  friend SYMDYN_SIMD_INLINE Mask<W> operator<=(const Simd& a, const Simd& b) { return {a.v <= b.v}; }
  friend SYMDYN_SIMD_INLINE Mask<W> operator>=(const Simd& a, const Simd& b) { return {a.v >= b.v}; }
  friend SYMDYN_SIMD_INLINE Mask<W> operator==(const Simd& a, const Simd& b) { return {a.v == b.v}; }
  friend SYMDYN_SIMD_INLINE Mask<W> operator!=(const Simd& a, const Simd& b) { return {a.v != b.v}; }
  // Lane i of a where mask is true, of b where it is false.
  friend SYMDYN_SIMD_INLINE Simd select(const Mask<W>& mask, const Simd& a, const Simd& b) { return Simd(mask.m ? a.v : b.v); }
#else
  double v[W];

  Simd() = default;
  Simd(double x) {  // NOLINT
    for (int i = 0; i < W; ++i) v[i] = x;
  }
  Simd(int x) : Simd(static_cast<double>(x)) {}  // NOLINT
  double operator[](int i) const { return v[i]; }
  void set(int i, double x) { v[i] = x; }

  template <class Op>
  static Simd map(const Simd& a, const Simd& b, Op op) {
    Simd r;
    for (int i = 0; i < W; ++i) r.v[i] = op(a.v[i], b.v[i]);
    return r;
  }
  template <class Op>
  static Mask<W> compare(const Simd& a, const Simd& b, Op op) {
    Mask<W> r;
    for (int i = 0; i < W; ++i) r.m[i] = op(a.v[i], b.v[i]);
    return r;
  }
  friend SYMDYN_SIMD_INLINE Simd operator+(const Simd& a, const Simd& b) { return map(a, b, [](double x, double y) { return x + y; }); }
  friend SYMDYN_SIMD_INLINE Simd operator-(const Simd& a, const Simd& b) { return map(a, b, [](double x, double y) { return x - y; }); }
  friend SYMDYN_SIMD_INLINE Simd operator*(const Simd& a, const Simd& b) { return map(a, b, [](double x, double y) { return x * y; }); }
  friend SYMDYN_SIMD_INLINE Simd operator/(const Simd& a, const Simd& b) { return map(a, b, [](double x, double y) { return x / y; }); }
  friend SYMDYN_SIMD_INLINE Simd operator-(const Simd& a) { return map(a, a, [](double x, double) { return -x; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator<(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x < y; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator>(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x > y; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator<=(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x <= y; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator>=(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x >= y; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator==(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x == y; }); }
  friend SYMDYN_SIMD_INLINE Mask<W> operator!=(const Simd& a, const Simd& b) { return compare(a, b, [](double x, double y) { return x != y; }); }
  friend SYMDYN_SIMD_INLINE Simd select(const Mask<W>& mask, const Simd& a, const Simd& b) {
    Simd r;
    for (int i = 0; i < W; ++i) r.v[i] = mask.m[i] ? a.v[i] : b.v[i];
    return r;
  }
#endif

  SYMDYN_SIMD_INLINE Simd& operator+=(const Simd& b) { return *this = *this + b; }
  SYMDYN_SIMD_INLINE Simd& operator-=(const Simd& b) { return *this = *this - b; }
  SYMDYN_SIMD_INLINE Simd& operator*=(const Simd& b) { return *this = *this * b; }
  SYMDYN_SIMD_INLINE Simd& operator/=(const Simd& b) { return *this = *this / b; }

  // W consecutive doubles from / to p (any alignment).
  static Simd load(const double* p) {
    Simd r;
    std::memcpy(&r.v, p, sizeof(r.v));
    return r;
  }
  void store(double* p) const { std::memcpy(p, &v, sizeof(v)); }

  // sin and cos of every lane: the kernel, then libm for the lanes out of its range.
  friend SYMDYN_SIMD_INLINE void sin_cos(const Simd& x, Simd& s, Simd& c) {
    sin_cos_kernel(x, s, c);
    if (SYMDYN_SIMD_UNLIKELY(!in_kernel_range(x).all())) {
      const Simd xc = x;  // a copy, so that x may stay in a register (see sin_cos_array)
      sin_cos_libm(xc, s, c);
    }
  }
  // n angles (the generated headers' detail::sin_cos of an array calls this by ADL): the kernel on
  // each, and one range check for all of them. A branch per angle costs more than it seems: every
  // call to libm on its path makes the compiler keep the live vectors in memory around it. For
  // the same reason the rare path gets a copy of the angles, made element by element with
  // constant indices: the angles passed by address (or indexed in a loop, which a cold path does
  // not unroll) would be stored to memory on the hot path too. s and c are passed as they are:
  // they are in memory anyway (the body keeps most of them there until it uses them), and
  // copies would be one more store each, for the values before and after the rare path.
  template <int n>
  friend SYMDYN_SIMD_INLINE void sin_cos_array(const Simd (&x)[n], Simd (&s)[n], Simd (&c)[n]) {
    for (int i = 0; i < n; ++i) sin_cos_kernel(x[i], s[i], c[i]);
    if (SYMDYN_SIMD_UNLIKELY(!all_in_kernel_range(x))) sin_cos_libm_copies(x, s, c, std::make_index_sequence<n>{});
  }
  template <int n, std::size_t... I>
  friend SYMDYN_SIMD_INLINE void sin_cos_libm_copies(const Simd (&x)[n], Simd (&s)[n], Simd (&c)[n],
                                                     std::index_sequence<I...>) {
    const Simd xc[n] = {x[I]...};
    sin_cos_libm_array(xc, s, c);
  }
  template <int n>
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
  [[gnu::noinline, gnu::cold]]
#endif
  friend void sin_cos_libm_array(const Simd (&x)[n], Simd (&s)[n], Simd (&c)[n]) {
    for (int i = 0; i < n; ++i) sin_cos_libm(x[i], s[i], c[i]);
  }
  // Whether every lane of every angle is in the kernel's range. With AVX-512: |x| as the bits
  // with the sign cleared, which as unsigned integers are ordered as the values and put NaN above
  // infinity, so that their largest over the angles (lane by lane), compared once with the bits of
  // 1e5 into a mask register, decides for all of them (the masks of two comparisons per angle
  // would be turned into vectors, and their lanes reduced). Elsewhere the comparisons per angle.
  template <int n>
  friend SYMDYN_SIMD_INLINE bool all_in_kernel_range(const Simd (&x)[n]) {
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS) && defined(__AVX512F__)
    if constexpr (W == 8) {
      using U = typename simd_detail::Types<W>::U;
      const U magnitude = U{} + 0x7fffffffffffffffull;
      U largest = __builtin_bit_cast(U, x[0].v) & magnitude;
      for (int i = 1; i < n; ++i) {
        const U a = __builtin_bit_cast(U, x[i].v) & magnitude;
        largest = largest > a ? largest : a;
      }
      const U limit = U{} + __builtin_bit_cast(__UINT64_TYPE__, 1e5);
      return _mm512_cmpgt_epu64_mask(__builtin_bit_cast(__m512i, largest), __builtin_bit_cast(__m512i, limit)) == 0;
    }
#endif
    Mask<W> ok = in_kernel_range(x[0]);
    for (int i = 1; i < n; ++i) ok = ok & in_kernel_range(x[i]);
    return ok.all();
  }
  // Lanes where the kernel applies: |x| <= 1e5 (false for NaN), as in the double kernel.
  friend SYMDYN_SIMD_INLINE Mask<W> in_kernel_range(const Simd& x) {
    return (x >= Simd(-1e5)) & (x <= Simd(1e5));
  }
  // Outside |x| <= 1e5 (or NaN): std::sin and std::cos, lane by lane (rare; out of line).
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
  [[gnu::noinline, gnu::cold]]
#endif
  friend void sin_cos_libm(const Simd& x, Simd& s, Simd& c) {
    for (int i = 0; i < W; ++i)
      if (!(x[i] >= -1e5 && x[i] <= 1e5)) {
        s.set(i, std::sin(x[i]));
        c.set(i, std::cos(x[i]));
      }
  }
  // The generated headers' double kernel (detail::sin_cos_reduced), on whole vectors.
  friend SYMDYN_SIMD_INLINE void sin_cos_kernel(const Simd& x, Simd& s, Simd& c) {
    const Simd round(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to an integer
    const Simd t = x * Simd(0.6366197723675814) + round;
    const Simd k = t - round;
    const Simd r = ((x - k * Simd(1.5707963267341256)) - k * Simd(6.077100506303966e-11)) -
                   k * Simd(2.0222662487959506e-21);
    const Simd z = r * r, z2 = z * z;
    const Simd sp = (Simd(-0.16666666666666666) + z * Simd(0.00833333333333095)) +
                    z2 * ((Simd(-0.00019841269836761008) + z * Simd(2.7557316103657487e-06)) +
                          z2 * (Simd(-2.505113204972727e-08) + z * Simd(1.5918142569704652e-10)));
    const Simd cp = (Simd(-0.5) + z * Simd(0.04166666666666664)) +
                    z2 * ((Simd(-0.001388888888888078) + z * Simd(2.480158729369649e-05)) +
                          z2 * ((Simd(-2.755731556728916e-07) + z * Simd(2.0875886874543603e-09)) +
                                z2 * Simd(-1.1368006029792228e-11)));
#if defined(SYMDYN_SIMD_VECTOR_EXTENSIONS)
    // The quadrant by integer operations on the bits, with the double kernel's results: t is
    // 1.5 * 2^52 + k, so m = k mod 4 is the two low bits of its mantissa. With sr = r + r z sp and
    // cr = 1 + z cp, sin is sr, cr, -sr, -cr and cos is cr, -sr, -cr, sr for m = 0, 1, 2, 3: each
    // lane uses each of sr and cr once, sr negated for m = 1, 2 and cr for m = 2, 3. The signs go
    // into the inputs, (-r) + (-r) z sp and (-1) + (-z) cp, which round to exactly -sr and -cr
    // (rounding is symmetric; with or without a fused multiply-add), so that the end is only a
    // swap where m is odd. Where r is +-0 either form of sr gives +0, as the kernel's a sr + b cr
    // does (cr is never 0). The sign bits come from t, early; r and z take one xor each, off the
    // critical path.
    using U = typename simd_detail::Types<W>::U;
    const U sign = U{} + 0x8000000000000000ull;
    const U tb = __builtin_bit_cast(U, t.v);
    const U sr_sign = ((tb + 1) << 62) & sign;  // m = 1, 2
    const U cr_sign = (tb << 62) & sign;        // m = 2, 3
    const Simd rs(__builtin_bit_cast(Vec, __builtin_bit_cast(U, r.v) ^ sr_sign));
    const Simd zs(__builtin_bit_cast(Vec, __builtin_bit_cast(U, z.v) ^ cr_sign));
    const Simd one(__builtin_bit_cast(Vec, __builtin_bit_cast(U, Simd(1.0).v) | cr_sign));
    const Simd sr = rs + rs * z * sp;
    const Simd cr = one + zs * cp;
    const auto odd = (tb & 1) != 0;
    s = Simd(odd ? cr.v : sr.v);
    c = Simd(odd ? sr.v : cr.v);
#else
    const Simd sr = r + r * z * sp;
    const Simd cr = Simd(1.0) + z * cp;
    const Simd q = ((k * Simd(0.25) - Simd(0.375)) + round) - round;
    const Simd m = k - Simd(4.0) * q;
    const Simd h = ((m * Simd(0.5) - Simd(0.25)) + round) - round;
    const Simd odd = m - Simd(2.0) * h;
    const Simd a = (Simd(1.0) - odd) * (Simd(1.0) - m);
    const Simd b = odd * (Simd(2.0) - m);
    s = a * sr + b * cr;
    c = a * cr - b * sr;
#endif
  }
  friend SYMDYN_SIMD_INLINE Simd sin(const Simd& x) {
    Simd s, c;
    sin_cos(x, s, c);
    return s;
  }
  friend SYMDYN_SIMD_INLINE Simd cos(const Simd& x) {
    Simd s, c;
    sin_cos(x, s, c);
    return c;
  }
  friend SYMDYN_SIMD_INLINE Simd sqrt(const Simd& x) {
    Simd r;
    for (int i = 0; i < W; ++i) r.set(i, std::sqrt(x[i]));
    return r;
  }
  friend SYMDYN_SIMD_INLINE Simd abs(const Simd& x) {
    Simd r;
    for (int i = 0; i < W; ++i) r.set(i, std::fabs(x[i]));
    return r;
  }
  // The generated friction's Coulomb term: pos where v > 0, neg where v < 0, 0 at rest.
  friend SYMDYN_SIMD_INLINE Simd coulomb_friction(const Simd& v, const Simd& pos, const Simd& neg) {
    return select(v > Simd(0.0), pos, select(v < Simd(0.0), neg, Simd(0.0)));
  }
};

#undef SYMDYN_SIMD_VECTOR_EXTENSIONS
#undef SYMDYN_SIMD_INLINE
#undef SYMDYN_SIMD_UNLIKELY

#if defined(__GNUC__)
#define SYMDYN_BATCH_INLINE inline __attribute__((always_inline))
#else
#define SYMDYN_BATCH_INLINE inline
#endif

// ----- batches (structure of arrays) --------------------------------------------------------------

// Memory aligned to 64 bytes (a cache line, and an AVX-512 vector), for std::vector: the arrays
// of a batch. AlignedVector is a std::vector<double> whose data() is 64-byte aligned.
template <class T>
struct AlignedAllocator {
  using value_type = T;
  static constexpr std::size_t alignment = 64;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept {}  // NOLINT: converting, as std::allocator's
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{alignment}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{alignment}); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const AlignedAllocator<U>&) const noexcept {
    return false;
  }
};
using AlignedVector = std::vector<double, AlignedAllocator<double>>;

// N entries per state (e.g. dof for q, dof * dof for M), of `count` states: entry i of state k at
// data[i * count + k], or at data[i * stride + k] with a stride (rows `stride` >= count doubles
// apart: count rounded up to a multiple of W keeps every row of an aligned array aligned).
template <int N>
struct In {
  const double* data;
  long stride = 0;  // 0: count
};
template <int N>
struct Out {
  double* data;
  long stride = 0;  // 0: count
};
template <int N>
In<N> in(const double* data, long stride = 0) {
  return {data, stride};
}
template <int N>
Out<N> out(double* data, long stride = 0) {
  return {data, stride};
}

namespace simd_detail {

template <int W, class A>
struct Slot;

// An input: its array with its rows `ld` doubles apart, and a block's vectors of it (entry i of
// the block's W states, from data[i * ld + k] on).
template <int W, int N>
struct Slot<W, In<N>> {
  const double* data;
  long ld;
  struct Block {
    Simd<W> v[N];
    const Simd<W>* arg() const { return v; }
  };
  SYMDYN_BATCH_INLINE void load(Block& b, long k) const {
    for (int i = 0; i < N; ++i) b.v[i] = Simd<W>::load(data + i * ld + k);
  }
  SYMDYN_BATCH_INLINE void store(const Block&, long) const {}
  // The last block, `lanes` < W states, into `scratch` (N * W doubles, a block of W states with
  // rows W apart), padded with copies of its first state; the slot returned reads the scratch.
  Slot part(double* scratch, long k, int lanes) const {
    for (int i = 0; i < N; ++i)
      for (int l = 0; l < W; ++l) scratch[i * W + l] = data[i * ld + k + (l < lanes ? l : 0)];
    return {scratch, W};
  }
  void unpart(const Slot&, long, int) const {}
};

template <int W, int N>
struct Slot<W, Out<N>> {
  double* data;
  long ld;
  struct Block {
    Simd<W> v[N];
    Simd<W>* arg() { return v; }
  };
  SYMDYN_BATCH_INLINE void load(Block&, long) const {}
  SYMDYN_BATCH_INLINE void store(const Block& b, long k) const {
    double* const p = data + k;  // locals: read through `this` they would be reloaded after each store
    const long stride = ld;
    for (int i = 0; i < N; ++i) b.v[i].store(p + i * stride);
  }
  Slot part(double* scratch, long, int) const { return {scratch, W}; }
  // The real lanes of the last block, from the scratch of part().
  void unpart(const Slot& s, long k, int lanes) const {
    for (int i = 0; i < N; ++i)
      for (int l = 0; l < lanes; ++l) data[i * ld + k + l] = s.data[i * W + l];
  }
};

// A block's vectors, left uninitialized (std::tuple<Block...> would value-initialize them: a
// memset of every output's vectors per block where they stay in memory).
template <class B>
struct Uninitialized {
  B block;
  Uninitialized() {}  // NOLINT: deliberately leaves `block` uninitialized
};

template <class... S>
constexpr std::size_t scratch_size() {
  return (std::size_t{0} + ... + (sizeof(typename S::Block) / sizeof(double)));
}

// One block: the loads, f and the stores, with f (and what it calls) inlined here, so that the
// block's vectors go from the arrays straight into registers and back; one call per block, out
// of line, so that the constants f broadcasts are not hoisted out of the loop of blocks (they
// would then stay live in registers across f and crowd out its own values).
template <int W, class F, class... S, std::size_t... I>
#if SYMDYN_SIMD_ASAN
[[gnu::noinline]]  // not flattened under ASan (see the top of this file)
#elif defined(__clang__)
[[gnu::noinline, gnu::flatten]]
#elif defined(__GNUC__)
[[gnu::noinline, gnu::noclone, gnu::flatten]]  // noclone: the last block's call is the same code
#endif
void run_block(F& f, const std::tuple<S...>& slots, long k, std::index_sequence<I...>) {
  std::tuple<Uninitialized<typename S::Block>...> blocks;
  (std::get<I>(slots).load(std::get<I>(blocks).block, k), ...);
  f(std::get<I>(blocks).block.arg()...);
  (std::get<I>(slots).store(std::get<I>(blocks).block, k), ...);
}

// The full blocks, then the last, partial one through scratch arrays of one block (the same
// run_block: one instance of f's code).
template <int W, class F, class... S, std::size_t... I>
void run_blocks(int count, F& f, const std::tuple<S...>& slots, std::index_sequence<I...> seq) {
  const long n = count;
  long k = 0;
  for (; k + W <= n; k += W) run_block<W>(f, slots, k, seq);
  if (k < n) {
    const int lanes = static_cast<int>(n - k);
    double scratch[scratch_size<S...>()];
    std::size_t offsets[sizeof...(S) + 1] = {0, (sizeof(typename S::Block) / sizeof(double))...};
    for (std::size_t i = 1; i <= sizeof...(S); ++i) offsets[i] += offsets[i - 1];
    const std::tuple<S...> parts{std::get<I>(slots).part(scratch + offsets[I], k, lanes)...};
    run_block<W>(f, parts, 0, seq);
    (std::get<I>(slots).unpart(std::get<I>(parts), k, lanes), ...);
  }
}

// The distance of one array's rows: its stride, or count without one. A stride below count
// would make the rows overlap.
template <class A>
long leading_dimension(const A& array, int count) {
  if (array.stride == 0) return count;
  if (array.stride < count)
    throw std::invalid_argument("symdyn::rt::batch: an array's stride must be 0 (count) or at least count");
  return array.stride;
}

}  // namespace simd_detail

// f(args...) for every block of W of the `count` states, structure of arrays (see the top).
template <int W = kSimdWidth, class F, class... A>
void batch(int count, F&& f, const A&... arrays) {
  const std::tuple<simd_detail::Slot<W, A>...> slots{
      simd_detail::Slot<W, A>{arrays.data, simd_detail::leading_dimension(arrays, count)}...};
  simd_detail::run_blocks<W>(count, f, slots, std::index_sequence_for<A...>{});
}

}  // namespace symdyn::rt

#undef SYMDYN_BATCH_INLINE
#undef SYMDYN_SIMD_ASAN
