// The identification regressor Y(q, qd, qdd) (symdyn generate --regressor) against tau from the
// same header, on the same 1,000 random states per robot: the PUMA 560 (robots/puma560_akb.yaml,
// rigid bodies; and robots/puma560.yaml, with armature and friction) and the Panda
// (panda_link0 -> panda_link8). Rows per robot:
//   tau        inverse_dynamics(q, qd, qdd, tau)
//   regressor  regressor(q, qd, qdd, Y), dof x num_base_parameters
//   Y beta     regressor, then tau = Y beta (a dense matrix-vector product)
// Every iteration makes one call per state; ns_per_call is the CPU time of one call. Before
// timing, Y beta is checked against tau on every state. After the console output, a Markdown
// table (median over --benchmark_repetitions) is printed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "panda_dynamics.hpp"
#include "puma560_akb_dynamics.hpp"
#include "puma560_dynamics.hpp"

namespace {

constexpr int kStates = 1000;
constexpr double kPi = 3.14159265358979323846;

#define SYMDYN_ROBOT(Name, ns, label_text)                                           \
  struct Name {                                                                      \
    static constexpr int dof = ns::dof;                                              \
    static constexpr int p = ns::num_base_parameters;                                \
    static constexpr const char* key = #ns;                                          \
    static constexpr const char* label = label_text;                                 \
    static void tau(const double* q, const double* qd, const double* qdd, double* t) { \
      ns::inverse_dynamics(q, qd, qdd, t);                                           \
    }                                                                                \
    static void Y(const double* q, const double* qd, const double* qdd, double* y) { \
      ns::regressor(q, qd, qdd, y);                                                  \
    }                                                                                \
    static void beta(double* b) { ns::base_parameters(b); }                          \
  };
SYMDYN_ROBOT(PumaAkb, breg_puma560_akb, "PUMA 560 (AKB, rigid)")
SYMDYN_ROBOT(Puma, breg_puma560, "PUMA 560 (armature, friction)")
SYMDYN_ROBOT(Panda, breg_panda, "Panda")
#undef SYMDYN_ROBOT

template <class R>
struct Data {
  static constexpr int n = R::dof, p = R::p;
  std::vector<std::array<double, n>> q, qd, qdd;
  std::array<double, n> out{};
  std::array<double, n * p> Y{};
  std::array<double, p> beta{};
  Data() {
    std::mt19937_64 rng(20240612);
    std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-2.0, 2.0), accel(-5.0, 5.0);
    for (int k = 0; k < kStates; ++k) {
      std::array<double, n> a, b, c;
      for (int i = 0; i < n; ++i) a[i] = angle(rng), b[i] = rate(rng), c[i] = accel(rng);
      q.push_back(a), qd.push_back(b), qdd.push_back(c);
    }
    R::beta(beta.data());
    double worst = 0;
    for (int k = 0; k < kStates; ++k) {
      R::tau(q[k].data(), qd[k].data(), qdd[k].data(), out.data());
      R::Y(q[k].data(), qd[k].data(), qdd[k].data(), Y.data());
      for (int i = 0; i < n; ++i) {
        double t = 0;
        for (int j = 0; j < p; ++j) t += Y[i * p + j] * beta[j];
        worst = std::max(worst, std::fabs(t - out[i]) / (1 + std::fabs(out[i])));
      }
    }
    if (worst > 1e-10) throw std::runtime_error(std::string(R::key) + ": Y beta differs from tau");
  }
};

template <class R>
Data<R>& data() {
  static Data<R> d;
  return d;
}

template <class R, int what>
void run(benchmark::State& state) {
  auto& d = data<R>();
  constexpr int n = R::dof, p = R::p;
  for (auto _ : state) {
    for (int k = 0; k < kStates; ++k) {
      if (what == 0) {
        R::tau(d.q[k].data(), d.qd[k].data(), d.qdd[k].data(), d.out.data());
        benchmark::DoNotOptimize(d.out.data());
      } else {
        R::Y(d.q[k].data(), d.qd[k].data(), d.qdd[k].data(), d.Y.data());
        if (what == 2)
          for (int i = 0; i < n; ++i) {
            double t = 0;
            for (int j = 0; j < p; ++j) t += d.Y[i * p + j] * d.beta[j];
            d.out[i] = t;
          }
        benchmark::DoNotOptimize(d.Y.data());
        benchmark::DoNotOptimize(d.out.data());
      }
      benchmark::ClobberMemory();
    }
  }
  state.counters["ns_per_call"] = benchmark::Counter(
      static_cast<double>(kStates), benchmark::Counter::kIsIterationInvariantRate |
                                        benchmark::Counter::kInvert);
}

const char* const kWhat[3] = {"tau", "regressor", "Y beta"};

template <class R>
void register_robot() {
  benchmark::RegisterBenchmark((std::string(R::key) + "/tau").c_str(), run<R, 0>);
  benchmark::RegisterBenchmark((std::string(R::key) + "/regressor").c_str(), run<R, 1>);
  benchmark::RegisterBenchmark((std::string(R::key) + "/Y beta").c_str(), run<R, 2>);
}

// Collects the ns_per_call of each run (the median aggregate when there is one).
class Table : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const auto it = r.counters.find("ns_per_call");
      if (it == r.counters.end()) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const std::string name = r.run_name.function_name;
      if (median || !ns.count(name) || r.run_type != Run::RT_Aggregate) {
        if (r.run_type == Run::RT_Aggregate && !median) continue;
        ns[name] = it->second * 1e9;  // seconds per call (kInvert) -> ns
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

template <class R>
void row(const Table& t) {
  auto at = [&](int what) {
    const auto it = t.ns.find(std::string(R::key) + "/" + kWhat[what]);
    return it == t.ns.end() ? NAN : it->second;
  };
  std::printf("| %s | %d x %d | %.1f | %.1f | %.1f | %.2f |\n", R::label, R::dof, R::p, at(0),
              at(1), at(2), at(1) / at(0));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  register_robot<PumaAkb>();
  register_robot<Puma>();
  register_robot<Panda>();
  Table table;
  benchmark::RunSpecifiedBenchmarks(&table);
  std::printf("\n| robot | Y | tau [ns] | regressor [ns] | Y beta [ns] | regressor / tau |\n");
  std::printf("|---|---|---:|---:|---:|---:|\n");
  row<PumaAkb>(table);
  row<Puma>(table);
  row<Panda>(table);
  benchmark::Shutdown();
  return 0;
}
