// Derivatives and batches (issue 13), side by side in one process, for the PUMA 560
// (robots/puma560.yaml: motor inertia, viscous and Coulomb friction) and the Panda
// (panda_link0 -> panda_link8):
//   tau                      the generated inverse_dynamics (from q)
//   derivatives              the generated inverse_dynamics_derivatives: d tau/dq and d tau/dqd
//   AutoDiff                 Eigen::AutoDiffScalar<Matrix<double, 2n, 1>> through the generated
//                            inverse_dynamics (q and qd seeded): the same two Jacobians
//   KDL finite differences   ChainIdSolver_RNE at q, qd and at each of q + h e_j, qd + h e_j
//                            (2n + 1 calls, forward differences; KDL has no friction)
//   G, dG/dq; forward dynamics, forward_dynamics_derivatives (d qdd/dq, d qdd/dqd and Minv)
//   batched tau, M           rt::batch<kSimdWidth> over structure-of-arrays states (simd.hpp),
//                            per configuration, against the scalar tau and M
// Custom harness: every round times each variant over the same 1,000 random states (one call per
// state; CPU time of the thread; passes over the states repeated to at least 0.2 ms, see timed()),
// in a fixed order; the table gives the median over the rounds of the time per call (per
// configuration for the batches) and the ratios of those medians. Interleaving the variants in
// every round keeps the ratios fair on a machine whose speed drifts. The batches' arrays are
// 64-byte aligned (rt::AlignedVector), as a user's SIMD arrays should be.
//
//   bench_derivatives [rounds [only]]   (default 31 rounds; `only`: just the variants whose name
//                                       contains it, with tau, M, G and q'' as baselines)
#include <time.h>
#include <unistd.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "kdl_solvers.hpp"
#include "panda_dynamics.hpp"
#include "puma560_dynamics.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/runtime/simd.hpp"

namespace {

namespace rt = symdyn::rt;

constexpr int kStates = 1000;
constexpr double kPi = 3.14159265358979323846;

volatile double g_sink = 0;  // keeps results alive

using rt::AlignedVector;  // the batches' arrays, 64-byte aligned

struct Puma {
  static constexpr int n = puma560::dof;
  static constexpr const char* label = "PUMA 560";
  static symdyn::LoadOptions model() {
    symdyn::LoadOptions o;
    o.path = std::string(SYMDYN_BENCH_SOURCE_DIR) + "/robots/puma560.yaml";
    return o;
  }
  template <class... A> static void tau(A... a) { puma560::inverse_dynamics(a...); }
  template <class... A> static void M(A... a) { puma560::mass_matrix(a...); }
  template <class... A> static void G(A... a) { puma560::gravity(a...); }
  template <class... A> static void fd(A... a) { puma560::forward_dynamics(a...); }
  template <class... A> static void dtau(A... a) { puma560::inverse_dynamics_derivatives(a...); }
  template <class... A> static void dqdd(A... a) { puma560::forward_dynamics_derivatives(a...); }
  template <class... A> static void dG(A... a) { puma560::gravity_derivatives(a...); }
};

struct Panda {
  static constexpr int n = panda::dof;
  static constexpr const char* label = "Panda";
  static symdyn::LoadOptions model() {
    symdyn::LoadOptions o;
    o.path = std::string(SYMDYN_BENCH_SOURCE_DIR) + "/tests/data/urdf/panda.urdf";
    o.base = "panda_link0";
    o.tip = "panda_link8";
    return o;
  }
  template <class... A> static void tau(A... a) { panda::inverse_dynamics(a...); }
  template <class... A> static void M(A... a) { panda::mass_matrix(a...); }
  template <class... A> static void G(A... a) { panda::gravity(a...); }
  template <class... A> static void fd(A... a) { panda::forward_dynamics(a...); }
  template <class... A> static void dtau(A... a) { panda::inverse_dynamics_derivatives(a...); }
  template <class... A> static void dqdd(A... a) { panda::forward_dynamics_derivatives(a...); }
  template <class... A> static void dG(A... a) { panda::gravity_derivatives(a...); }
};

// The variants of one robot: name -> one pass over the states, returning ns per call.
struct Variant {
  std::string name;
  std::function<double()> pass;
  std::vector<double> ns;
};

// CPU time of this thread: on a shared machine, time the process waits for a core is not counted.
double now_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

template <class Robot>
struct Bench {
  static constexpr int n = Robot::n;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * n, 1>>;
  std::vector<double> q, qd, qdd, tau;       // array of structures: state k at [k * n]
  AlignedVector sq, sqd, sqdd;               // structure of arrays: entry i of state k at [i * kStates + k]
  std::vector<double> out, out2, out3;
  AlignedVector soa_out;
  // The same arrays one double past a cache line: every vector load and store of the batch
  // then crosses one (what a plain std::vector may give).
  AlignedVector uq, uqd, uqdd, uout;
  symdyn::bench::KdlSolvers kdl;
  double h = 1e-7;

  explicit Bench(const rt::Tree<double>& tree) : kdl(tree) {
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-2.0, 2.0), accel(-5.0, 5.0);
    q.resize(n * kStates);
    qd.resize(n * kStates);
    qdd.resize(n * kStates);
    tau.resize(n * kStates);
    for (int k = 0; k < kStates; ++k)
      for (int i = 0; i < n; ++i) {
        q[k * n + i] = angle(rng);
        qd[k * n + i] = rate(rng);
        qdd[k * n + i] = accel(rng);
      }
    for (int k = 0; k < kStates; ++k) Robot::tau(&q[k * n], &qd[k * n], &qdd[k * n], &tau[k * n]);
    auto soa = [](const std::vector<double>& a) {
      AlignedVector s(a.size());
      for (int k = 0; k < kStates; ++k)
        for (int i = 0; i < n; ++i) s[i * kStates + k] = a[k * n + i];
      return s;
    };
    sq = soa(q);
    sqd = soa(qd);
    sqdd = soa(qdd);
    out.resize(n * n * kStates);
    out2.resize(n * n * kStates);
    out3.resize(n * n * kStates);
    soa_out.resize(n * n * kStates);
    auto shifted = [](const AlignedVector& a) {
      AlignedVector u(a.size() + 1);
      std::copy(a.begin(), a.end(), u.begin() + 1);
      return u;
    };
    uq = shifted(sq);
    uqd = shifted(sqd);
    uqdd = shifted(sqdd);
    uout.resize(n * kStates + 1);
    // KDL: state k and its 2n perturbations, at k * (2n + 1) + m.
    std::vector<double> kq, kqd, kqdd, ktau;
    for (int k = 0; k < kStates; ++k)
      for (int m = 0; m <= 2 * n; ++m) {
        for (int i = 0; i < n; ++i) {
          kq.push_back(q[k * n + i] + (m >= 1 && m <= n && i == m - 1 ? h : 0.0));
          kqd.push_back(qd[k * n + i] + (m > n && i == m - 1 - n ? h : 0.0));
          kqdd.push_back(qdd[k * n + i]);
          ktau.push_back(tau[k * n + i]);
        }
      }
    kdl.set_states(kq, kqd, kqdd, ktau);
  }

  // One untimed pass, then the timed ones: the variant before it in the round (KDL's finite
  // differences walk megabytes of states) otherwise leaves this one's data and code out of the
  // caches, which made the PUMA's scalar tau 86 ns instead of 50. The timed interval repeats the
  // pass until it is at least kMinInterval long: reading the thread's CPU time is a system call
  // (1.3 us on this VM), and about one call's worth falls inside every interval. Over a single
  // pass of 1,000 states that added 1.2 ns to every call, 16% of the PUMA's batched tau.
  static constexpr double kMinInterval = 200e3;  // ns: the clock's share below 1%
  template <class F>
  static double timed(F&& f) {
    const double t0 = now_ns();
    f();
    const double once = now_ns() - t0;
    const int passes =
        std::clamp(static_cast<int>(std::ceil(kMinInterval / std::max(once, 1.0))), 1, 1000);
    const double t1 = now_ns();
    for (int p = 0; p < passes; ++p) f();
    return (now_ns() - t1) / (static_cast<double>(passes) * kStates);
  }

  // Largest |a - b| / max(1, |b|) of the generated derivatives against AutoDiff and KDL; the
  // benchmark stops if they disagree.
  void check() {
    double worst_ad = 0, worst_kdl = 0;
    for (int k = 0; k < 50; ++k) {
      double A[n * n], B[n * n];
      Robot::dtau(&q[k * n], &qd[k * n], &qdd[k * n], A, B);
      AD aq[n], aqd[n], aqdd[n], at[n];
      for (int i = 0; i < n; ++i) {
        aq[i] = AD(q[k * n + i], 2 * n, i);
        aqd[i] = AD(qd[k * n + i], 2 * n, n + i);
        aqdd[i] = AD(qdd[k * n + i]);
      }
      Robot::tau(aq, aqd, aqdd, at);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          worst_ad = std::max({worst_ad, std::abs(A[i * n + j] - at[i].derivatives()(j)) / std::max(1.0, std::abs(A[i * n + j])),
                               std::abs(B[i * n + j] - at[i].derivatives()(n + j)) / std::max(1.0, std::abs(B[i * n + j]))});
        }
      double J[2 * n * n];
      kdl_fd(k, J);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          worst_kdl = std::max(worst_kdl, std::abs(A[i * n + j] - J[i * 2 * n + j]) / std::max(1.0, std::abs(A[i * n + j])));
    }
    std::printf("%s: generated d tau/dq vs AutoDiff %.1e, vs KDL forward differences (d tau/dq) %.1e\n",
                Robot::label, worst_ad, worst_kdl);
    if (worst_ad > 1e-10 || worst_kdl > 1e-4) {
      std::fprintf(stderr, "bench_derivatives: %s: the derivatives disagree\n", Robot::label);
      std::exit(1);
    }
  }

  // Forward differences by KDL at state k: J row-major n x 2n.
  void kdl_fd(int k, double* J) {
    const int base = k * (2 * n + 1);
    kdl.tau(base);
    double t0[n];
    std::copy(kdl.out(), kdl.out() + n, t0);
    for (int m = 1; m <= 2 * n; ++m) {
      kdl.tau(base + m);
      const double* t = kdl.out();
      for (int i = 0; i < n; ++i) J[i * 2 * n + (m - 1)] = (t[i] - t0[i]) / h;
    }
  }

  std::vector<Variant> variants() {
    std::vector<Variant> v;
    v.push_back({"tau", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) Robot::tau(&q[k * n], &qd[k * n], &qdd[k * n], &out[k * n]);
                   });
                 }, {}});
    v.push_back({"derivatives", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k)
                       Robot::dtau(&q[k * n], &qd[k * n], &qdd[k * n], &out[k * n * n], &out2[k * n * n]);
                   });
                 }, {}});
    v.push_back({"AutoDiff", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) {
                       AD aq[n], aqd[n], aqdd[n], at[n];
                       for (int i = 0; i < n; ++i) {
                         aq[i] = AD(q[k * n + i], 2 * n, i);
                         aqd[i] = AD(qd[k * n + i], 2 * n, n + i);
                         aqdd[i] = AD(qdd[k * n + i]);
                       }
                       Robot::tau(aq, aqd, aqdd, at);
                       for (int i = 0; i < n; ++i)
                         for (int j = 0; j < 2 * n; ++j) out[k * n * n + (i * 2 * n + j) % (n * n)] = at[i].derivatives()(j);
                     }
                   });
                 }, {}});
    v.push_back({"KDL finite differences", [this] {
                   return timed([&] {
                     double J[2 * n * n];
                     for (int k = 0; k < kStates; ++k) {
                       kdl_fd(k, J);
                       g_sink = g_sink + J[k % (2 * n * n)];
                     }
                   });
                 }, {}});
    v.push_back({"G", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) Robot::G(&q[k * n], &out[k * n]);
                   });
                 }, {}});
    v.push_back({"dG/dq", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) Robot::dG(&q[k * n], &out[k * n * n]);
                   });
                 }, {}});
    v.push_back({"forward dynamics", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) Robot::fd(&q[k * n], &qd[k * n], &tau[k * n], &out[k * n]);
                   });
                 }, {}});
    v.push_back({"forward dynamics derivatives", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k)
                       Robot::dqdd(&q[k * n], &qd[k * n], &tau[k * n], &out[k * n * n], &out2[k * n * n],
                                   &out3[k * n * n]);
                   });
                 }, {}});
    v.push_back({"M", [this] {
                   return timed([&] {
                     for (int k = 0; k < kStates; ++k) Robot::M(&q[k * n], &out[k * n * n]);
                   });
                 }, {}});
    v.push_back({"batched tau", [this] {
                   return timed([&] {
                     rt::batch(
                         kStates, [](const auto* a, const auto* b, const auto* c, auto* t) { Robot::tau(a, b, c, t); },
                         rt::in<n>(sq.data()), rt::in<n>(sqd.data()), rt::in<n>(sqdd.data()), rt::out<n>(soa_out.data()));
                   });
                 }, {}});
    v.push_back({"batched tau, unaligned", [this] {
                   return timed([&] {
                     rt::batch(
                         kStates, [](const auto* a, const auto* b, const auto* c, auto* t) { Robot::tau(a, b, c, t); },
                         rt::in<n>(uq.data() + 1), rt::in<n>(uqd.data() + 1), rt::in<n>(uqdd.data() + 1),
                         rt::out<n>(uout.data() + 1));
                   });
                 }, {}});
    v.push_back({"batched M", [this] {
                   return timed([&] {
                     rt::batch(kStates, [](const auto* a, auto* m) { Robot::M(a, m); }, rt::in<n>(sq.data()),
                               rt::out<n * n>(soa_out.data()));
                   });
                 }, {}});
    return v;
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

template <class Robot>
void run(int rounds, const std::string& only) {
  Bench<Robot> b(symdyn::numeric_tree(symdyn::load_model(Robot::model())));
  b.check();
  auto v = b.variants();
  if (!only.empty())  // the variants whose name contains `only`, and the scalar baselines
    v.erase(std::remove_if(v.begin(), v.end(),
                           [&](const Variant& x) {
                             return x.name.find(only) == std::string::npos && x.name != "tau" &&
                                    x.name != "M" && x.name != "G" && x.name != "forward dynamics";
                           }),
            v.end());
  for (auto& x : v) x.pass();  // warm-up
  for (int r = 0; r < rounds; ++r)
    for (auto& x : v) x.ns.push_back(x.pass());
  std::map<std::string, double> med;
  for (auto& x : v) med[x.name] = median(x.ns);
  std::printf("\n%s (dof %d), median of %d rounds of %d states, ns per call (per configuration for batches):\n\n",
              Robot::label, Robot::n, rounds, kStates);
  std::printf("| %s | | ns | ratio |\n|---|---|---:|---:|\n", Robot::label);
  auto row = [&](const char* what, const char* name, const char* against, const char* how) {
    if (!med.count(name)) return;
    std::printf("| %s | %s | %.1f | %.2f%s |\n", Robot::label, what, med[name], med[name] / med[against], how);
  };
  row("τ (generated)", "tau", "tau", "× τ");
  row("∂τ/∂q, ∂τ/∂q̇ (generated)", "derivatives", "tau", "× τ");
  row("∂τ/∂q, ∂τ/∂q̇ by AutoDiffScalar through the header", "AutoDiff", "derivatives", "× generated derivatives");
  row("∂τ/∂q, ∂τ/∂q̇ by KDL finite differences (2n+1 RNE)", "KDL finite differences", "derivatives",
      "× generated derivatives");
  row("G", "G", "G", "× G");
  row("∂G/∂q (generated)", "dG/dq", "G", "× G");
  row("q̈ (forward dynamics)", "forward dynamics", "forward dynamics", "× q̈");
  row("∂q̈/∂q, ∂q̈/∂q̇, M⁻¹ (generated)", "forward dynamics derivatives", "forward dynamics", "× q̈");
  char batched[64];
  std::snprintf(batched, sizeof batched, "τ batched, Simd<%d>, per configuration", rt::kSimdWidth);
  row(batched, "batched tau", "tau", "× scalar τ");
  row("τ batched, arrays 8 bytes off a cache line", "batched tau, unaligned", "tau", "× scalar τ");
  std::snprintf(batched, sizeof batched, "M batched, Simd<%d>, per configuration", rt::kSimdWidth);
  row("M (generated, scalar)", "M", "M", "× M");
  row(batched, "batched M", "M", "× scalar M");
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 31;
  const std::string only = argc > 2 ? argv[2] : "";
  std::printf("bench_derivatives: flags %s, rt::kSimdWidth %d\n", SYMDYN_BENCH_FLAGS, rt::kSimdWidth);
  run<Puma>(rounds, only);
  run<Panda>(rounds, only);
  return 0;
}
