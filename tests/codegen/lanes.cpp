// The 8- and 4-lane bodies of inverse_dynamics_derivatives (lanes_wide.cpp, lanes_avx.cpp)
// against the body of the build type's flags (2 lanes with SSE2; codegen_derivatives checks it
// against KDL and the runtime RNEA) and against central differences of the generated tau, for
// the PUMA 560 (friction, angle sums), the Panda and a 10-joint chain (more joints than lanes:
// two vectors of outputs with 8 lanes, three with 4, five with 2). Each build reports the width its
// flags select, which must be the widest the CPU runs (-march=native).
#include "lanes.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "lanes2/chain10_dynamics.hpp"
#include "panda_dynamics.hpp"
#include "puma560_dynamics.hpp"

using lanes_test::Build;
using lanes_test::Derivatives;

namespace {

using Tau = void (*)(const double* q, const double* qd, const double* qdd, double* tau);

int cpu_width(bool avx512) {
  __builtin_cpu_init();
  if (avx512 && __builtin_cpu_supports("avx512f")) return 8;
  return __builtin_cpu_supports("avx") ? 4 : 2;
}

// Largest |a - b| / max(1, |b|) over the entries.
double worst(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (size_t k = 0; k < a.size(); ++k)
    w = std::max(w, std::abs(a[k] - b[k]) / std::max(1.0, std::abs(b[k])));
  return w;
}

void compare(int n, Derivatives wide, Derivatives reference, Tau tau) {
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2, 2);
  for (int state = 0; state < 200; ++state) {
    std::vector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = rate(rng);
    }
    std::vector<double> a(2 * n * n), b(2 * n * n);
    wide(q.data(), qd.data(), qdd.data(), a.data(), a.data() + n * n);
    reference(q.data(), qd.data(), qdd.data(), b.data(), b.data() + n * n);
    INFO("state " << state);
    CHECK(worst(a, b) <= 1e-12);
    // Central differences of tau, column by column (q, then qd): truncation about h^2.
    std::vector<double> fd(2 * n * n);
    const double h = 1e-5;
    for (int j = 0; j < 2 * n; ++j) {
      std::vector<double> qp = q, qm = q, qdp = qd, qdm = qd, tp(n), tm(n);
      (j < n ? qp[j] : qdp[j - n]) += h;
      (j < n ? qm[j] : qdm[j - n]) -= h;
      tau(qp.data(), qdp.data(), qdd.data(), tp.data());
      tau(qm.data(), qdm.data(), qdd.data(), tm.data());
      for (int i = 0; i < n; ++i)
        fd[(j < n ? 0 : n * n) + i * n + j % n] = (tp[i] - tm[i]) / (2 * h);
    }
    CHECK(worst(a, fd) <= 1e-6);
    CHECK(worst(b, fd) <= 1e-6);
  }
}

}  // namespace

TEST_CASE("the 8- and 4-lane derivatives equal the 2-lane ones and central differences of tau",
          "[codegen][derivatives]") {
  const Build builds[] = {lanes_test::wide_build(), lanes_test::avx_build()};
  CHECK(builds[0].width == cpu_width(true));
  CHECK(builds[1].width == cpu_width(false));
  for (const Build& b : builds) {
    INFO("width " << b.width);
    // The PUMA's Coulomb friction has no derivative at qd = 0: no state has a zero rate.
    compare(puma560::dof, b.puma560, &puma560::inverse_dynamics_derivatives<double>,
            &puma560::inverse_dynamics<double>);
    compare(panda::dof, b.panda, &panda::inverse_dynamics_derivatives<double>,
            &panda::inverse_dynamics<double>);
    compare(lanes2_chain10::dof, b.chain10, &lanes2_chain10::inverse_dynamics_derivatives<double>,
            &lanes2_chain10::inverse_dynamics<double>);
  }
}
