// A general 25-joint chain (tests/data/urdf_synthetic/chain25.urdf = chain_urdf(25) of
// tests/support/chain_urdf.hpp: alternating +-90 degree twists, offsets in x and z, COM off every
// axis, full inertia tensors), generated with only
//   --functions inverse_dynamics,mass_matrix,gravity,forward_dynamics
// (tests/codegen/CMakeLists.txt), against the KDL oracle built from the same URDF by urdfdom
// (ChainIdSolver_RNE for tau and G, ChainDynParam for M). Gravity is the URDF default, (0, 0, -9.81).
#include "chain25_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/chain_urdf.hpp"
#include "support/kdl_oracle.hpp"

namespace {

using Vec = std::vector<double>;
constexpr int n = chain25::dof;

const std::string kUrdf = std::string(SYMDYN_TEST_DATA) + "/urdf_synthetic/chain25.urdf";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const symdyn::test::KdlOracle& kdl() {
  static const symdyn::test::KdlOracle oracle =
      symdyn::test::KdlOracle::from_urdf_chain(kUrdf, "base", "l25", {0, 0, -9.81});
  return oracle;
}

struct State {
  Vec q, qd, qdd;
};

// 20 fixed-seed states: q in [-pi, pi], qd in [-2, 2], qdd in [-3, 3].
std::vector<State> states() {
  std::mt19937 rng(20250611u);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2), accel(-3, 3);
  std::vector<State> out(20);
  for (auto& s : out) {
    for (int i = 0; i < n; ++i) {
      s.q.push_back(angle(rng));
      s.qd.push_back(rate(rng));
      s.qdd.push_back(accel(rng));
    }
  }
  return out;
}

double norm(const Vec& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

// The error criterion: ||ours - theirs||_2 / max(1, ||theirs||_2), the Euclidean (for M, the
// Frobenius) norm over all entries. An entrywise relative error would be meaningless for the
// entries of a 25-joint chain's M and tau near the tip, which are orders of magnitude below those
// near the base and carry the base entries' absolute rounding error; measured against the norm,
// every entry's error counts at the scale of the quantity. The floor of 1 keeps a near-zero
// quantity from dividing by almost nothing.
double relative_error(const Vec& ours, const Vec& theirs) {
  Vec d(ours.size());
  for (size_t i = 0; i < ours.size(); ++i) d[i] = ours[i] - theirs[i];
  return norm(d) / std::max(1.0, norm(theirs));
}

constexpr double kTol = 1e-9;

}  // namespace

TEST_CASE("chain25: the committed URDF is chain_urdf(25)", "[codegen][chain]") {
  // Regenerate after changing chain_urdf.cpp: scripts/scale_chains.sh compiles its helper into
  // build/scale_chains/; then build/scale_chains/scale_chains urdf 25 tests/data/urdf_synthetic/chain25.urdf
  CHECK(read(kUrdf) == symdyn::test::chain_urdf(25));
}

TEST_CASE("chain25: the header has only the functions asked for", "[codegen][chain]") {
  const std::string header = read(CHAIN25_HEADER);
  REQUIRE(!header.empty());
  CHECK(chain25::dof == 25);
  for (const char* f : {"void inverse_dynamics(", "void mass_matrix(", "void gravity(", "void forward_dynamics("})
    CHECK(header.find(f) != std::string::npos);
  for (const char* f : {"coriolis_matrix", "coriolis_centrifugal", "craig_coriolis", "craig_centrifugal",
                        "void friction("})
    CHECK(header.find(f) == std::string::npos);
}

TEST_CASE("chain25: tau, M, G and forward dynamics equal KDL at 20 random states", "[codegen][chain][kdl]") {
  REQUIRE(kdl().dof() == n);
  double worst_tau = 0, worst_M = 0, worst_G = 0, worst_fd = 0, worst_fd_residual = 0;
  for (const State& s : states()) {
    Vec tau(n), M(n * n), G(n), qdd(n);
    chain25::inverse_dynamics(s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    chain25::mass_matrix(s.q.data(), M.data());
    chain25::gravity(s.q.data(), G.data());
    const Vec kdl_tau = kdl().tau(s.q, s.qd, s.qdd);
    worst_tau = std::max(worst_tau, relative_error(tau, kdl_tau));
    worst_M = std::max(worst_M, relative_error(M, kdl().M(s.q)));
    worst_G = std::max(worst_G, relative_error(G, kdl().G(s.q)));
    // Forward dynamics of KDL's tau: its residual in KDL's inverse dynamics (a backward error,
    // independent of the condition of M) and the difference from the qdd that made tau (a forward
    // error, which the condition of M amplifies: measured 4e-13, against 2e-15 for the residual).
    chain25::forward_dynamics(s.q.data(), s.qd.data(), kdl_tau.data(), qdd.data());
    worst_fd_residual = std::max(worst_fd_residual, relative_error(kdl().tau(s.q, s.qd, qdd), kdl_tau));
    worst_fd = std::max(worst_fd, relative_error(qdd, s.qdd));
  }
  INFO("worst norm-relative errors: tau " << worst_tau << ", M " << worst_M << ", G " << worst_G
                                          << ", FD residual " << worst_fd_residual << ", FD qdd " << worst_fd);
  CHECK(worst_tau < kTol);
  CHECK(worst_M < kTol);
  CHECK(worst_G < kTol);
  CHECK(worst_fd_residual < kTol);
  CHECK(worst_fd < kTol);
}
