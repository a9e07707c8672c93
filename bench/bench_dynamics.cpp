// Dynamics of the PUMA 560 (robots/puma560_akb.yaml: numeric parameters, rigid bodies) and of the
// UR5, Panda, iiwa 14 and Kinova Gen3 URDFs, timed three ways on the same 1,000 random states per
// robot, in one process:
//   generated     the header symdyn generates for the model (at build time, bench/CMakeLists.txt);
//   runtime RNEA  symdyn::rt::rnea on symdyn::numeric_tree(model); M takes one RNEA call per
//                 column, forward dynamics M and the bias by RNEA, then Eigen's LLT;
//   KDL 1.5.1     ChainIdSolver_RNE (tau), ChainDynParam::JntToMass / JntToGravity (M, G) and
//                 ChainFdSolver_RNE (forward dynamics), on the chain of kdl_chain.hpp, called
//                 through kdl_solvers.hpp (compiled without -march=native, like the library).
// Every benchmark iteration makes one call per state; the counter ns_per_call is the CPU time of
// one call. After the usual console output, a Markdown table of that time (the median when
// --benchmark_repetitions gives several) and the speed-up over KDL is printed.
//
// Before timing, the three implementations are checked against each other on every state; the
// program stops if they disagree.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gen3_dynamics.hpp"
#include "gen3_snapped_dynamics.hpp"
#include "iiwa14_dynamics.hpp"
#include "kdl_solvers.hpp"
#include "panda_dynamics.hpp"
#include "puma560_akb_dynamics.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "ur5_dynamics.hpp"

namespace {

namespace rt = symdyn::rt;

constexpr int kStates = 1000;
constexpr unsigned kSeed = 20240611;
constexpr double kPi = 3.14159265358979323846;

symdyn::LoadOptions model_file(const std::string& path, const std::string& base = "",
                               const std::string& tip = "") {
  symdyn::LoadOptions o;
  o.path = std::string(SYMDYN_BENCH_SOURCE_DIR) + "/" + path;
  o.base = base;
  o.tip = tip;
  return o;
}

// The robots: a generated header's functions and the model file they come from. `key` names the
// benchmarks (key/quantity/implementation). The URDF chains are those of bench/CMakeLists.txt.
struct Puma560 {
  static constexpr int dof = puma560_akb::dof;
  using State = puma560_akb::State<double>;
  static void make_state(const double* q, State& x) { puma560_akb::make_state(q, x); }
  static constexpr const char* key = "puma560";
  static constexpr const char* label = "PUMA 560";
  static symdyn::LoadOptions model() { return model_file("robots/puma560_akb.yaml"); }
  template <class... A>
  static void tau(A... a) {
    puma560_akb::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    puma560_akb::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    puma560_akb::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    puma560_akb::forward_dynamics(a...);
  }
};

struct Ur5 {
  static constexpr int dof = ur5::dof;
  using State = ur5::State<double>;
  static void make_state(const double* q, State& x) { ur5::make_state(q, x); }
  static constexpr const char* key = "ur5";
  static constexpr const char* label = "UR5";
  static symdyn::LoadOptions model() {
    return model_file("tests/data/urdf/ur5.urdf", "base_link", "ee_link");
  }
  template <class... A>
  static void tau(A... a) {
    ur5::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    ur5::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    ur5::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    ur5::forward_dynamics(a...);
  }
};

struct Panda {
  static constexpr int dof = panda::dof;
  using State = panda::State<double>;
  static void make_state(const double* q, State& x) { panda::make_state(q, x); }
  static constexpr const char* key = "panda";
  static constexpr const char* label = "Panda";
  static symdyn::LoadOptions model() {
    return model_file("tests/data/urdf/panda.urdf", "panda_link0", "panda_link8");
  }
  template <class... A>
  static void tau(A... a) {
    panda::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    panda::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    panda::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    panda::forward_dynamics(a...);
  }
};

struct Iiwa14 {
  static constexpr int dof = iiwa14::dof;
  using State = iiwa14::State<double>;
  static void make_state(const double* q, State& x) { iiwa14::make_state(q, x); }
  static constexpr const char* key = "iiwa14";
  static constexpr const char* label = "iiwa 14";
  static symdyn::LoadOptions model() {
    return model_file("tests/data/urdf/kuka_iiwa14.urdf", "base", "iiwa_link_7");
  }
  template <class... A>
  static void tau(A... a) {
    iiwa14::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    iiwa14::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    iiwa14::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    iiwa14::forward_dynamics(a...);
  }
};

// The Kinova Gen3 (7 DOF), generated with --name gen3: its <robot name> is GEN3_URDF_V12.
struct Gen3 {
  static constexpr int dof = gen3::dof;
  using State = gen3::State<double>;
  static void make_state(const double* q, State& x) { gen3::make_state(q, x); }
  static constexpr const char* key = "gen3";
  static constexpr const char* label = "Gen3";
  static symdyn::LoadOptions model() {
    return model_file("tests/data/urdf/kinova_gen3_7dof.urdf", "base_link", "EndEffector_Link");
  }
  template <class... A>
  static void tau(A... a) {
    gen3::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    gen3::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    gen3::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    gen3::forward_dynamics(a...);
  }
};

// The same Gen3 with --snap-angles 1e-5 (rpy 1.5708 -> pi/2, 3.1416 -> pi); KDL gets the same
// snapped model.
struct Gen3Snapped {
  static constexpr int dof = gen3_snapped::dof;
  using State = gen3_snapped::State<double>;
  static void make_state(const double* q, State& x) { gen3_snapped::make_state(q, x); }
  static constexpr const char* key = "gen3_snapped";
  static constexpr const char* label = "Gen3, --snap-angles 1e-5";
  static symdyn::LoadOptions model() {
    symdyn::LoadOptions o =
        model_file("tests/data/urdf/kinova_gen3_7dof.urdf", "base_link", "EndEffector_Link");
    o.snap_angles = 1e-5;
    return o;
  }
  template <class... A>
  static void tau(A... a) {
    gen3_snapped::inverse_dynamics(a...);
  }
  template <class... A>
  static void M(A... a) {
    gen3_snapped::mass_matrix(a...);
  }
  template <class... A>
  static void G(A... a) {
    gen3_snapped::gravity(a...);
  }
  template <class... A>
  static void fd(A... a) {
    gen3_snapped::forward_dynamics(a...);
  }
};

template <int n>
using Vec = std::array<double, n>;
template <int n>
using Mat = std::array<double, n * n>;  // row-major

// The runtime side: tau, G and the bias by RNEA calls, M one column per call, forward dynamics
// by Eigen's LLT of that M.
template <int n>
struct Runtime {
  rt::Tree<double> tree;

  void tau(const Vec<n>& q, const Vec<n>& qd, const Vec<n>& qdd, Vec<n>& out) const {
    rt::rnea(tree, q.data(), qd.data(), qdd.data(), out.data());
  }
  // Column j of M is RNEA(q, 0, e_j) without gravity.
  void M(const Vec<n>& q, Mat<n>& out) const {
    rt::NewtonEulerOptions no_gravity;
    no_gravity.gravity = false;
    const Vec<n> zero{};
    for (int j = 0; j < n; ++j) {
      Vec<n> e{}, col;
      e[j] = 1.0;
      rt::rnea(tree, q.data(), zero.data(), e.data(), col.data(), no_gravity);
      for (int i = 0; i < n; ++i) out[i * n + j] = col[i];
    }
  }
  void G(const Vec<n>& q, Vec<n>& out) const {
    const Vec<n> zero{};
    rt::rnea(tree, q.data(), zero.data(), zero.data(), out.data());
  }
  // qdd = M^-1 (tau - RNEA(q, qd, 0)).
  void fd(const Vec<n>& q, const Vec<n>& qd, const Vec<n>& tau, Vec<n>& qdd) const {
    Mat<n> m;
    M(q, m);
    Vec<n> bias;
    const Vec<n> zero{};
    rt::rnea(tree, q.data(), qd.data(), zero.data(), bias.data());
    const Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>> Mm(m.data());
    const Eigen::Map<const Eigen::Matrix<double, n, 1>> t(tau.data()), b(bias.data());
    Eigen::Map<Eigen::Matrix<double, n, 1>>(qdd.data()) = Mm.llt().solve(t - b);
  }
};

// One robot's random states, in the layout each implementation takes, its runtime and KDL
// solvers, and the outputs the timed calls write to.
template <class Robot>
struct Bench {
  static constexpr int n = Robot::dof;
  std::vector<Vec<n>> q, qd, qdd, tau;  // tau = ID(q, qd, qdd): a torque the arm really needs
  std::vector<typename Robot::State> states;  // make_state(q[k]), for "tau from a State"
  Runtime<n> runtime;
  symdyn::bench::KdlSolvers kdl;
  Vec<n> v{}, w{};
  Mat<n> m{};

  explicit Bench(rt::Tree<double> tree)
      : runtime{std::move(tree)},
        kdl(runtime.tree) {
    if (runtime.tree.dof() != n)
      throw std::runtime_error(std::string(Robot::key) + ": dof mismatch");
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-2.0, 2.0), accel(-5.0, 5.0);
    for (int k = 0; k < kStates; ++k) {
      Vec<n> a, b, c, t;
      for (int i = 0; i < n; ++i) {
        a[i] = angle(rng);
        b[i] = rate(rng);
        c[i] = accel(rng);
      }
      Robot::tau(a.data(), b.data(), c.data(), t.data());
      q.push_back(a);
      qd.push_back(b);
      qdd.push_back(c);
      tau.push_back(t);
      states.emplace_back();
      Robot::make_state(a.data(), states.back());
    }
    auto flat = [](const std::vector<Vec<n>>& v) {
      std::vector<double> f;
      for (const auto& x : v) f.insert(f.end(), x.begin(), x.end());
      return f;
    };
    kdl.set_states(flat(q), flat(qd), flat(qdd), flat(tau));
  }

  static Vec<n> vec(const double* p) {
    Vec<n> v;
    std::copy(p, p + n, v.begin());
    return v;
  }

  // Largest |a - b| / max(1, |b|) over the entries.
  template <std::size_t size>
  static double deviation(const std::array<double, size>& a, const std::array<double, size>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < size; ++i)
      d = std::max(d, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
    return d;
  }

  // Checks the three implementations against each other on every state; false on a disagreement.
  bool agree() {
    double worst[4] = {0, 0, 0, 0};
    for (int k = 0; k < kStates; ++k) {
      Vec<n> g, r;
      Mat<n> gm, rm, km;
      Robot::tau(q[k].data(), qd[k].data(), qdd[k].data(), g.data());
      runtime.tau(q[k], qd[k], qdd[k], r);
      kdl.tau(k);
      worst[0] = std::max({worst[0], deviation(g, r), deviation(g, vec(kdl.out()))});

      Robot::M(q[k].data(), gm.data());
      runtime.M(q[k], rm);
      kdl.mass(k);
      std::copy(kdl.mass(), kdl.mass() + n * n, km.begin());
      worst[1] = std::max({worst[1], deviation(gm, rm), deviation(gm, km)});

      Robot::G(q[k].data(), g.data());
      runtime.G(q[k], r);
      kdl.gravity(k);
      worst[2] = std::max({worst[2], deviation(g, r), deviation(g, vec(kdl.out2()))});

      Robot::fd(q[k].data(), qd[k].data(), tau[k].data(), g.data());
      runtime.fd(q[k], qd[k], tau[k], r);
      kdl.fd(k);
      worst[3] = std::max(
          {worst[3], deviation(g, r), deviation(g, vec(kdl.out())), deviation(g, qdd[k])});
    }
    const char* names[4] = {"tau", "M", "G", "forward dynamics"};
    bool ok = true;
    for (int i = 0; i < 4; ++i) {
      if (worst[i] > 1e-8) {
        std::fprintf(stderr, "bench_dynamics: %s: %s disagrees by %.3g (relative)\n", Robot::key,
                     names[i], worst[i]);
        ok = false;
      }
    }
    return ok;
  }

  // Registers key/what: each iteration calls body(k) for the 1,000 states k. A template, so that
  // the body is inlined into the timing loop.
  template <class Body>
  static void add(const std::string& what, Body body) {
    const std::string name = std::string(Robot::key) + "/" + what;
    benchmark::RegisterBenchmark(name.c_str(), [body](benchmark::State& st) {
      for (auto _ : st)
        for (int k = 0; k < kStates; ++k) body(k);
      st.counters["ns_per_call"] = benchmark::Counter(
          kStates, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    })->Unit(benchmark::kMicrosecond);
  }

  // DoNotOptimize makes every call's result observable. The KDL calls go out of line into
  // kdl_solvers.cpp, which keeps their outputs; ClobberMemory marks those as read.
  void register_all() {
    add("tau/generated", [this](int k) {
      Robot::tau(q[k].data(), qd[k].data(), qdd[k].data(), v.data());
      benchmark::DoNotOptimize(v);
    });
    add("tau/runtime", [this](int k) {
      runtime.tau(q[k], qd[k], qdd[k], v);
      benchmark::DoNotOptimize(v);
    });
    add("tau/kdl", [this](int k) {
      kdl.tau(k);
      benchmark::ClobberMemory();
    });

    add("M/generated", [this](int k) {
      Robot::M(q[k].data(), m.data());
      benchmark::DoNotOptimize(m);
    });
    add("M/runtime", [this](int k) {
      runtime.M(q[k], m);
      benchmark::DoNotOptimize(m);
    });
    add("M/kdl", [this](int k) {
      kdl.mass(k);
      benchmark::ClobberMemory();
    });

    add("G/generated", [this](int k) {
      Robot::G(q[k].data(), v.data());
      benchmark::DoNotOptimize(v);
    });
    add("G/runtime", [this](int k) {
      runtime.G(q[k], v);
      benchmark::DoNotOptimize(v);
    });
    add("G/kdl", [this](int k) {
      kdl.gravity(k);
      benchmark::ClobberMemory();
    });

    // The two halves of the generated tau: the sin/cos (make_state, every joint and angle sum)
    // and tau from a State made beforehand.
    add("state/generated", [this](int k) {
      typename Robot::State x;
      Robot::make_state(q[k].data(), x);
      benchmark::DoNotOptimize(x);
    });
    add("tauX/generated", [this](int k) {
      Robot::tau(states[k], qd[k].data(), qdd[k].data(), v.data());
      benchmark::DoNotOptimize(v);
    });

    // A controller's call: tau, M and G at one configuration. The generated code fills one
    // State (the sin/cos) and shares it; KDL and the runtime do each term separately.
    add("tMG/generated", [this](int k) {
      typename Robot::State x;
      Robot::make_state(q[k].data(), x);
      Robot::tau(x, qd[k].data(), qdd[k].data(), v.data());
      Robot::M(x, m.data());
      Robot::G(x, w.data());
      benchmark::DoNotOptimize(v);
      benchmark::DoNotOptimize(m);
      benchmark::DoNotOptimize(w);
    });
    add("tMG/runtime", [this](int k) {
      runtime.tau(q[k], qd[k], qdd[k], v);
      runtime.M(q[k], m);
      runtime.G(q[k], w);
      benchmark::DoNotOptimize(v);
      benchmark::DoNotOptimize(m);
      benchmark::DoNotOptimize(w);
    });
    add("tMG/kdl", [this](int k) {
      kdl.tau(k);
      kdl.mass(k);
      kdl.gravity(k);
      benchmark::ClobberMemory();
    });

    add("FD/generated", [this](int k) {
      Robot::fd(q[k].data(), qd[k].data(), tau[k].data(), v.data());
      benchmark::DoNotOptimize(v);
    });
    add("FD/runtime", [this](int k) {
      runtime.fd(q[k], qd[k], tau[k], v);
      benchmark::DoNotOptimize(v);
    });
    add("FD/kdl", [this](int k) {
      kdl.fd(k);
      benchmark::ClobberMemory();
    });
  }
};

// The console output, then a Markdown table of ns per call: the median aggregate where there is
// one, else the single run.
class MarkdownReporter : public benchmark::ConsoleReporter {
 public:
  struct Row {
    std::string key, label;
  };
  // Colours only on a terminal (the library's --benchmark_color applies to its own reporter).
  explicit MarkdownReporter(std::vector<Row> robots)
      : ConsoleReporter(isatty(fileno(stdout)) ? OO_ColorTabular : OO_Tabular),
        robots_(std::move(robots)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Aggregate && !median) continue;
      Entry& e = entries_[run.run_name.function_name];
      if (e.median && !median) continue;
      e.median = median;
      e.repetitions = run.repetitions;
      e.ns = run.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit) /
             kStates;
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::ostream& out = GetOutputStream();
    bool median = false;
    long repetitions = 1;
    for (const auto& entry : entries_) {
      median = median || entry.second.median;
      repetitions = std::max<long>(repetitions, entry.second.repetitions);
    }
    out << "\nCompiled with: " << SYMDYN_BENCH_FLAGS << " (KDL: the installed library).\n";
    out << "CPU ns per call over " << kStates << " random states"
        << (median ? ", median of " + std::to_string(repetitions) + " runs" : "")
        << "; speed-up = KDL time / time:\n\n"
        << "| robot | | generated | runtime RNEA | KDL 1.5.1 | generated speed-up | runtime "
           "speed-up |\n"
        << "|---|---|---:|---:|---:|---:|---:|\n";
    // The last two rows split the generated tau; their speed-up is against KDL's tau.
    const std::pair<const char*, const char*> quantities[] = {
        {"tau", "τ"}, {"M", "M"}, {"G", "G"}, {"FD", "q̈ (forward dynamics)"},
        {"tMG", "τ, M and G at one q"}, {"tauX", "τ from a precomputed State"},
        {"state", "make_state (the sin/cos alone)"}};
    for (const Row& robot : robots_) {
      for (const auto& [key, label] : quantities) {
        const std::string base = robot.key + "/" + key + "/";
        const bool split = std::string(key) == "tauX" || std::string(key) == "state";
        const double g = ns(base + "generated"), r = ns(base + "runtime"),
                     k = split ? ns(robot.key + "/tau/kdl") : ns(base + "kdl");
        if (g <= 0 && r <= 0 && k <= 0) continue;  // filtered out
        out << "| " << robot.label << " | " << label << " | " << cell(g, "%.1f") << " | "
            << cell(r, "%.0f") << " | " << (split ? std::string("–") : cell(k, "%.0f")) << " | "
            << (std::string(key) == "state" ? std::string("–") : ratio(k, g)) << " | "
            << ratio(k, r) << " |\n";
      }
    }
    out << "\nruntime RNEA: M by one RNEA call per column; forward dynamics by RNEA and Eigen "
           "LLT. \"τ, M and G at one q\": the generated code fills one State (make_state) and "
           "passes it to the three functions. \"τ from a precomputed State\" is compared with "
           "KDL's τ.\n";
    out.flush();
  }

 private:
  struct Entry {
    double ns = 0;
    bool median = false;
    long repetitions = 1;
  };
  std::vector<Row> robots_;
  std::map<std::string, Entry> entries_;

  double ns(const std::string& name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? 0.0 : it->second.ns;
  }
  static std::string cell(double ns, const char* format) {
    if (ns <= 0) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, ns);
    return buf;
  }
  static std::string ratio(double kdl, double x) {
    if (kdl <= 0 || x <= 0) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f×", kdl / x);
    return buf;
  }
};

template <class Robot>
std::unique_ptr<Bench<Robot>> make_bench() {
  auto b = std::make_unique<Bench<Robot>>(symdyn::numeric_tree(symdyn::load_model(Robot::model())));
  if (!b->agree()) return nullptr;
  b->register_all();
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  // Benchmarks run in registration order: the PUMA 560 first.
  const auto puma = make_bench<Puma560>();
  const auto ur = make_bench<Ur5>();
  const auto pa = make_bench<Panda>();
  const auto iiwa = make_bench<Iiwa14>();
  const auto g3 = make_bench<Gen3>();
  const auto g3s = make_bench<Gen3Snapped>();
  if (!puma || !ur || !pa || !iiwa || !g3 || !g3s) return 1;

  MarkdownReporter reporter({{Puma560::key, Puma560::label},
                             {Ur5::key, Ur5::label},
                             {Panda::key, Panda::label},
                             {Iiwa14::key, Iiwa14::label},
                             {Gen3::key, Gen3::label},
                             {Gen3Snapped::key, Gen3Snapped::label}});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
