// Symbolic identities of the equations of motion, for every bundled robot, and the equivalence of
// standard-DH and modified-DH descriptions of the same arm.
//
// Identities checked exactly (canonical(lhs - rhs) is 0; s_i^2 + c_i^2 = 1 is applied by canonical):
//   * M is symmetric;
//   * tau = M qdd + B [qd qd] + C [qd^2] + G, with B's columns ordered by coriolis_column;
//   * V = B [qd qd] + C [qd^2], and M, B, C, G contain no joint rate;
//   * qd . V = 1/2 qd^T Mdot qd  (the power identity, i.e. qd^T (Mdot - 2 C(q,qd)) qd = 0);
//   * dG_i/dq_j = dG_j/dq_i  (G is the gradient of a potential);
//   * M and V do not depend on q1 (rotating the whole arm about the fixed first axis changes no
//     kinetic energy).
// Numerically: M is positive definite at 20 random configurations (Eigen LLT and eigenvalues).
//
// Equivalent descriptions (tests/data/equivalent/, converted by hand, see the comments in the files):
// puma560.yaml (std) vs puma560_mdh.yaml, stanford_arm.yaml (std, prismatic joint with theta =
// -pi/2) vs stanford_arm_mdh.yaml, craig_2r.yaml (mdh) vs craig_2r_std.yaml. Each model has its own
// SymbolTable, so the taus are compared (a) exactly, after mapping the symbols of one table onto the
// other by name, and (b) numerically at 50 random states to 1e-12. The hand-made files are also
// checked against KDL chains of the original files (independent of symdyn).
//
// Each kind of check is also run on a deliberately broken input to show that it can fail.

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "support/kdl_oracle.hpp"
#include "support/model_to_dh.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/yaml_loader.hpp"

using GiNaC::ex;
using symdyn::test::ParameterValues;
using Vec = std::vector<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;

const ParameterValues kValues = {{"m1", 1.5}, {"m2", 0.8}, {"l1", 0.7}, {"l2", 0.45}, {"g", 9.81}};

const std::vector<std::string> kRobots = {"craig_2r", "lecture_2link", "puma560", "puma560_akb", "stanford_arm"};

std::string robot_path(const std::string& name) { return std::string(SYMDYN_SOURCE_DIR) + "/robots/" + name + ".yaml"; }
std::string equivalent_path(const std::string& name) { return std::string(SYMDYN_TEST_DATA) + "/equivalent/" + name + ".yaml"; }

struct Analysed {
  symdyn::Model model;
  symdyn::SymbolTable sym;
  symdyn::Terms terms;
  std::vector<bool> prismatic;

  explicit Analysed(symdyn::Model m)
      : model(std::move(m)), sym(model), terms(symdyn::compute_terms(symdyn::build_tree(model, sym), sym)) {
    for (const auto& l : model.links)
      if (l.joint != symdyn::JointType::Fixed) prismatic.push_back(l.joint == symdyn::JointType::Prismatic);
  }
  int n() const { return terms.n; }
  bool zero(const ex& e) const { return symdyn::canonical(e, sym).is_zero(); }
};

const Analysed& analysed(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Analysed>> cache;
  auto& a = cache[path];
  if (!a) a = std::make_unique<Analysed>(symdyn::load_yaml_model(path));
  return *a;
}

// --- the identity checks, written once and used on the real terms and on broken ones ----------

// tau_i - (M qdd + B[qd qd] + C[qd^2] + G)_i, canonical.
ex decomposition_residual(const Analysed& a, const std::vector<ex>& tau, int i) {
  const auto& t = a.terms;
  const int n = a.n();
  ex rhs = t.G[i];
  for (int j = 0; j < n; ++j) rhs += t.M(i, j) * a.sym.qdd(j) + t.C(i, j) * GiNaC::pow(a.sym.qd(j), 2);
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) rhs += t.B(i, symdyn::coriolis_column(n, j, k)) * a.sym.qd(j) * a.sym.qd(k);
  return symdyn::canonical(tau[i] - rhs, a.sym);
}

bool symmetric(const Analysed& a, const GiNaC::matrix& M) {
  for (int i = 0; i < a.n(); ++i)
    for (int j = i + 1; j < a.n(); ++j)
      if (!a.zero(M(i, j) - M(j, i))) return false;
  return true;
}

// d e / d q_k: for a revolute joint through c_k, s_k (dc/dtheta = -s, ds/dtheta = c).
ex d_dq(const Analysed& a, const ex& e, int k) {
  if (a.prismatic[k]) return e.diff(a.sym.q(k));
  return -a.sym.s(k) * e.diff(a.sym.c(k)) + a.sym.c(k) * e.diff(a.sym.s(k));
}

// qd . V - 1/2 qd^T Mdot qd, canonical.
ex power_residual(const Analysed& a, const std::vector<ex>& V) {
  const int n = a.n();
  ex lhs = 0, rhs = 0;
  for (int i = 0; i < n; ++i) lhs += a.sym.qd(i) * V[i];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      ex mdot = 0;
      for (int k = 0; k < n; ++k) mdot += d_dq(a, a.terms.M(i, j), k) * a.sym.qd(k);
      rhs += a.sym.qd(i) * mdot * a.sym.qd(j);
    }
  return symdyn::canonical(lhs - rhs / 2, a.sym);
}

bool has_rate(const Analysed& a, const ex& e) {
  for (int i = 0; i < a.n(); ++i)
    if (e.has(a.sym.qd(i)) || e.has(a.sym.qdd(i))) return true;
  return false;
}

// Symbols of `from` -> the symbols of the same name in `to`.
GiNaC::exmap map_by_name(const Analysed& from, const Analysed& to) {
  REQUIRE(from.n() == to.n());
  GiNaC::exmap m;
  for (int i = 0; i < from.n(); ++i) {
    m[from.sym.q(i)] = to.sym.q(i);
    m[from.sym.qd(i)] = to.sym.qd(i);
    m[from.sym.qdd(i)] = to.sym.qdd(i);
    m[from.sym.c(i)] = to.sym.c(i);
    m[from.sym.s(i)] = to.sym.s(i);
  }
  for (std::size_t k = 0; k < from.sym.parameters().size(); ++k)
    m[from.sym.parameters()[k]] = to.sym.table().at(from.sym.parameter_names()[k]);
  return m;
}

struct State {
  Vec q, qd, qdd;
};

std::vector<State> random_states(const std::vector<bool>& prismatic, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), stroke(0.1, 0.8), rate(-2.0, 2.0);
  std::vector<State> out;
  for (int k = 0; k < count; ++k) {
    State s;
    for (bool p : prismatic) {
      s.q.push_back(p ? stroke(gen) : angle(gen));
      s.qd.push_back(rate(gen));
      s.qdd.push_back(rate(gen));
    }
    out.push_back(s);
  }
  return out;
}

double max_rel_diff(const Vec& x, const Vec& y) {
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(x[i] - y[i]) / std::max(1.0, std::abs(y[i])));
  return worst;
}

// Largest relative difference of the symbolic taus of two descriptions at `count` random states.
double numeric_tau_difference(const Analysed& a, const Analysed& b, int count, unsigned seed) {
  double worst = 0;
  for (const State& s : random_states(a.prismatic, count, seed)) {
    const auto at_a = symdyn::test::state_substitution(a.model, a.sym, s.q, s.qd, s.qdd, kValues);
    const auto at_b = symdyn::test::state_substitution(b.model, b.sym, s.q, s.qd, s.qdd, kValues);
    worst = std::max(worst, max_rel_diff(symdyn::test::evaluate(a.terms.tau, at_a),
                                         symdyn::test::evaluate(b.terms.tau, at_b)));
  }
  return worst;
}

}  // namespace

TEST_CASE("identities of M, B, C, G, V hold exactly for every bundled robot") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      const Analysed& a = analysed(robot_path(name));
      const auto& t = a.terms;
      const int n = a.n();
      REQUIRE(t.M.rows() == static_cast<unsigned>(n));
      REQUIRE(t.B.cols() == static_cast<unsigned>(n * (n - 1) / 2));

      CHECK(symmetric(a, t.M));
      for (int i = 0; i < n; ++i) {
        INFO("joint " << i + 1);
        CHECK(decomposition_residual(a, t.tau, i).is_zero());
        ex bc = 0;
        for (int j = 0; j < n; ++j) {
          bc += t.C(i, j) * GiNaC::pow(a.sym.qd(j), 2);
          for (int k = j + 1; k < n; ++k) bc += t.B(i, symdyn::coriolis_column(n, j, k)) * a.sym.qd(j) * a.sym.qd(k);
        }
        CHECK(a.zero(t.V[i] - bc));
        CHECK_FALSE(has_rate(a, t.G[i]));
        for (int j = 0; j < n; ++j) {
          CHECK_FALSE(has_rate(a, t.M(i, j)));
          CHECK_FALSE(has_rate(a, t.C(i, j)));
        }
        for (unsigned k = 0; k < t.B.cols(); ++k) CHECK_FALSE(has_rate(a, t.B(i, k)));
      }
    }
  }
}

TEST_CASE("power identity qd.V = 1/2 qd^T Mdot qd, and G is a gradient") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      const Analysed& a = analysed(robot_path(name));
      CHECK(power_residual(a, a.terms.V).is_zero());
      for (int i = 0; i < a.n(); ++i)
        for (int j = i + 1; j < a.n(); ++j) {
          INFO("dG_" << i + 1 << "/dq_" << j + 1);
          CHECK(a.zero(d_dq(a, a.terms.G[i], j) - d_dq(a, a.terms.G[j], i)));
        }
    }
  }
}

TEST_CASE("M and V do not depend on the first joint angle") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      const Analysed& a = analysed(robot_path(name));
      REQUIRE_FALSE(a.prismatic[0]);
      const ex c1 = a.sym.c(0), s1 = a.sym.s(0), q1 = a.sym.q(0);
      for (int i = 0; i < a.n(); ++i) {
        const ex v = symdyn::canonical(a.terms.V[i], a.sym);
        CHECK_FALSE((v.has(c1) || v.has(s1) || v.has(q1)));
        for (int j = 0; j < a.n(); ++j) {
          const ex m = symdyn::canonical(a.terms.M(i, j), a.sym);
          CHECK_FALSE((m.has(c1) || m.has(s1) || m.has(q1)));
        }
      }
    }
  }
}

TEST_CASE("M is positive definite at 20 random configurations") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      const Analysed& a = analysed(robot_path(name));
      const int n = a.n();
      for (const State& s : random_states(a.prismatic, 20, 31337u)) {
        const auto at = symdyn::test::state_substitution(a.model, a.sym, s.q, s.qd, s.qdd, kValues);
        const Vec m = symdyn::test::evaluate(a.terms.M, at);
        Eigen::MatrixXd M(n, n);
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) M(i, j) = m[i * n + j];
        const Eigen::LLT<Eigen::MatrixXd> llt(M);
        CHECK(llt.info() == Eigen::Success);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
        INFO("eigenvalues " << eig.eigenvalues().transpose());
        CHECK(eig.eigenvalues().minCoeff() > 0.0);
      }
    }
  }
}

TEST_CASE("the identity checks can fail") {
  const Analysed& a = analysed(robot_path("puma560"));
  const auto& sym = a.sym;

  SECTION("a perturbed tau does not decompose into M, B, C, G") {
    std::vector<ex> tau = a.terms.tau;
    tau[1] += ex(1) / 1000 * sym.c(2) * sym.qd(0) * sym.qd(2);  // a Coriolis term that B does not have
    CHECK_FALSE(decomposition_residual(a, tau, 1).is_zero());
    CHECK(decomposition_residual(a, tau, 0).is_zero());
  }
  SECTION("a perturbed M is not symmetric") {
    GiNaC::matrix M = a.terms.M;
    M(0, 1) = M(0, 1) + sym.s(1) / 1000;
    CHECK_FALSE(symmetric(a, M));
  }
  SECTION("a perturbed V violates the power identity") {
    std::vector<ex> V = a.terms.V;
    V[2] += ex(1) / 1000 * sym.s(2) * GiNaC::pow(sym.qd(1), 2);
    CHECK_FALSE(power_residual(a, V).is_zero());
  }
}

TEST_CASE("the hand-made equivalent descriptions match the originals in KDL") {
  // Independent of symdyn: two KDL chains (standard vs modified DH) from the two YAML files.
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {robot_path("puma560"), equivalent_path("puma560_mdh")},
      {robot_path("stanford_arm"), equivalent_path("stanford_arm_mdh")},
      {robot_path("craig_2r"), equivalent_path("craig_2r_std")}};
  for (const auto& [orig, equiv] : pairs) {
    DYNAMIC_SECTION(equiv) {
      const symdyn::Model mo = symdyn::load_yaml_model(orig), me = symdyn::load_yaml_model(equiv);
      REQUIRE(mo.convention != me.convention);
      const auto ko = symdyn::test::oracle_from_model(mo, kValues), ke = symdyn::test::oracle_from_model(me, kValues);
      std::vector<bool> prismatic;
      for (const auto& l : mo.links) prismatic.push_back(l.joint == symdyn::JointType::Prismatic);
      for (const State& s : random_states(prismatic, 20, 5u)) {
        CHECK(max_rel_diff(ke.tau(s.q, s.qd, s.qdd), ko.tau(s.q, s.qd, s.qdd)) <= 1e-9);
        CHECK(max_rel_diff(ke.M(s.q), ko.M(s.q)) <= 1e-9);
      }
    }
  }
}

TEST_CASE("standard-DH and modified-DH descriptions of the same arm give the same torques") {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {robot_path("puma560"), equivalent_path("puma560_mdh")},
      {robot_path("stanford_arm"), equivalent_path("stanford_arm_mdh")},
      {robot_path("craig_2r"), equivalent_path("craig_2r_std")}};
  for (const auto& [orig, equiv] : pairs) {
    DYNAMIC_SECTION(equiv) {
      const Analysed& a = analysed(orig);
      const Analysed& b = analysed(equiv);
      REQUIRE(a.n() == b.n());
      REQUIRE(a.prismatic == b.prismatic);

      // (a) exactly, with b's symbols renamed to a's.
      const GiNaC::exmap to_a = map_by_name(b, a);
      for (int i = 0; i < a.n(); ++i) {
        INFO("joint " << i + 1);
        CHECK(a.zero(a.terms.tau[i] - b.terms.tau[i].subs(to_a)));
        CHECK(a.zero(a.terms.F[i].viscous - b.terms.F[i].viscous));
        CHECK(a.zero(a.terms.F[i].coulomb_pos - b.terms.F[i].coulomb_pos));
        CHECK(a.zero(a.terms.F[i].coulomb_neg - b.terms.F[i].coulomb_neg));
      }
      // (b) numerically, each with its own symbol table.
      CHECK(numeric_tau_difference(a, b, 50, 2718u) <= 1e-12);
    }
  }
}

TEST_CASE("the equivalence check can fail: a wrong COM in the modified-DH file is detected") {
  const Analysed& a = analysed(robot_path("stanford_arm"));
  symdyn::Model wrong = symdyn::load_yaml_model(equivalent_path("stanford_arm_mdh"));
  // Forget to rotate link 5's COM by Rx(alpha_5): the standard-DH vector, not the modified one.
  wrong.links[4].com = {symdyn::Expr("0"), symdyn::Expr("0.0566"), symdyn::Expr("0.003")};
  const Analysed b(wrong);
  const GiNaC::exmap to_a = map_by_name(b, a);
  bool all_zero = true;
  for (int i = 0; i < a.n(); ++i) all_zero = all_zero && a.zero(a.terms.tau[i] - b.terms.tau[i].subs(to_a));
  CHECK_FALSE(all_zero);
  CHECK(numeric_tau_difference(a, b, 5, 2718u) > 1e-6);
}
