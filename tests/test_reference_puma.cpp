// The PUMA 560 reference cases of tests/data/reference/reference_cases_puma560.json, reproduced
// through symdyn (robots/puma560.yaml and robots/puma560_akb.yaml).
//
// Two kinds of reference values per case:
//   * `published_*`: copied from the Robotics Toolbox test files (see the JSON's `source`). They are
//     rounded to 4 decimals (or 6 significant digits, which for |x| < 100 is at least as fine), so they
//     are compared to within half a unit of the 4th decimal, 0.5e-4 (kPublished). The RTB values
//     include armature G^2 Jm qdd and friction G^2 B qd + |G| Tc(sign qd) where the case's flags say
//     so; symdyn's tau contains armature, and friction is added from Terms::F / rt::joint_friction
//     with the RTB sign rule (qd > 0: Tc+, qd < 0: Tc-, qd = 0: no Coulomb term).
//   * `kdl_*`: Orocos KDL 1.5.1 at full precision, compared to 1e-9 relative (|d| <= 1e-9 max(1, |kdl|)).
//
// Both symdyn paths are checked: the numeric runtime RNEA (rt::rnea on numeric_tree) and the exact
// symbolic Terms evaluated numerically (subs + evalf).
//
// Notes: the RTB-MATLAB cases (rtbm_*) use d1 = 0 and the python ones d1 = 0.67183; d1 does not
// change any torque (puma560.md, note to table A), so robots/puma560.yaml serves both. The akb_*
// values are not published (KDL, cross-checked in the reference data); robots/puma560_akb.yaml has
// no motor terms, so only `kdl_rigid_body_only` applies to it.

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "support/model_to_dh.hpp"
#include "support/reference_data.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/yaml_loader.hpp"

using GiNaC::ex;
using symdyn::test::ReferenceCase;
using symdyn::test::ReferenceFile;
using Vec = std::vector<double>;

namespace {

constexpr double kRel = 1e-9;
constexpr double kPublished = 0.5e-4 * (1 + 1e-9);  // half a unit of the 4th decimal

const ReferenceFile& reference() {
  static const ReferenceFile f = ReferenceFile::load_reference("reference_cases_puma560.json");
  return f;
}

struct Puma {
  symdyn::Model model;
  symdyn::SymbolTable sym;
  symdyn::SymTree symtree;
  symdyn::rt::Tree<double> tree;
  symdyn::Terms terms;

  explicit Puma(const std::string& file)
      : model(symdyn::load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/robots/" + file)),
        sym(model),
        symtree(symdyn::build_tree(model, sym)),
        tree(symdyn::numeric_tree(model)),
        terms(symdyn::compute_terms(symtree, sym)) {}
  int n() const { return terms.n; }
};

const Puma& puma560() {
  static const Puma p("puma560.yaml");
  return p;
}
const Puma& puma560_akb() {
  static const Puma p("puma560_akb.yaml");
  return p;
}
const Puma& robot_of(const ReferenceCase& c) {
  return c.id().rfind("akb_", 0) == 0 ? puma560_akb() : puma560();
}

// Gravity of a case: the model's (0, 0, -9.81) or none. Returns false for "no gravity".
bool case_gravity(const ReferenceCase& c) {
  const auto g = c.gravity();
  if (g[0] == 0 && g[1] == 0 && g[2] == 0) return false;
  REQUIRE(g[0] == 0);
  REQUIRE(g[1] == 0);
  REQUIRE(g[2] == -9.81);  // the bundled models' gravity
  return true;
}

void check_rel(const Vec& ours, const Vec& want, const std::string& what) {
  INFO(what);
  REQUIRE(ours.size() == want.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    INFO("entry " << i << ": ours " << ours[i] << ", reference " << want[i]);
    CHECK(std::abs(ours[i] - want[i]) <= kRel * std::max(1.0, std::abs(want[i])));
  }
}

void check_abs(const Vec& ours, const Vec& want, const std::string& what, double tol) {
  INFO(what << " (tolerance " << tol << ")");
  REQUIRE(ours.size() == want.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    INFO("entry " << i << ": ours " << ours[i] << ", published " << want[i]);
    CHECK(std::abs(ours[i] - want[i]) <= tol);
  }
}

Vec add(Vec a, const Vec& b) {
  for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  return a;
}

// --- runtime path ---------------------------------------------------------------------------------
Vec rt_tau(const Puma& p, const Vec& q, const Vec& qd, const Vec& qdd, bool gravity, bool armature) {
  Vec tau(p.n());
  symdyn::rt::NewtonEulerOptions opt;
  opt.gravity = gravity;
  opt.armature = armature;
  symdyn::rt::rnea(p.tree, q.data(), qd.data(), qdd.data(), tau.data(), opt);
  return tau;
}
Vec rt_friction(const Puma& p, const Vec& qd) {
  Vec f(p.n());
  symdyn::rt::joint_friction(p.tree, qd.data(), f.data());
  return f;
}
Vec rt_M(const Puma& p, const Vec& q, bool armature) {
  const int n = p.n();
  Vec M(n * n);
  const Vec zero(n, 0.0);
  for (int j = 0; j < n; ++j) {
    Vec e(n, 0.0);
    e[j] = 1;
    const Vec col = rt_tau(p, q, zero, e, false, armature);
    for (int i = 0; i < n; ++i) M[i * n + j] = col[i];
  }
  return M;
}

// --- symbolic path (Terms evaluated numerically) ----------------------------------------------------
GiNaC::exmap at(const Puma& p, const Vec& q, const Vec& qd, const Vec& qdd) {
  return symdyn::test::state_substitution(p.model, p.sym, q, qd, qdd);
}
Vec zeros(const Puma& p) { return Vec(p.n(), 0.0); }

Vec sym_armature(const Puma& p) {
  Vec a;
  for (const auto& b : p.symtree.bodies) a.push_back(symdyn::test::evaluate(b.armature, {}));
  return a;
}
// tau from Terms: gravity optional (tau - G), armature optional (tau - armature qdd).
Vec sym_tau(const Puma& p, const Vec& q, const Vec& qd, const Vec& qdd, bool gravity, bool armature) {
  const auto s = at(p, q, qd, qdd);
  Vec tau = symdyn::test::evaluate(p.terms.tau, s);
  const Vec G = symdyn::test::evaluate(p.terms.G, s), arm = sym_armature(p);
  for (int i = 0; i < p.n(); ++i) {
    if (!gravity) tau[i] -= G[i];
    if (!armature) tau[i] -= arm[i] * qdd[i];
  }
  return tau;
}
// Terms::F with the RTB sign rule.
Vec sym_friction(const Puma& p, const Vec& qd) {
  Vec f(p.n(), 0.0);
  for (int i = 0; i < p.n(); ++i) {
    const auto& F = p.terms.F[i];
    f[i] = symdyn::test::evaluate(F.viscous, {}) * qd[i];
    if (qd[i] > 0) f[i] += symdyn::test::evaluate(F.coulomb_pos, {});
    if (qd[i] < 0) f[i] += symdyn::test::evaluate(F.coulomb_neg, {});
  }
  return f;
}
Vec sym_M(const Puma& p, const Vec& q, bool armature) {
  const Vec z = zeros(p);
  Vec M = symdyn::test::evaluate(p.terms.M, at(p, q, z, z));
  if (!armature) {
    const Vec arm = sym_armature(p);
    for (int i = 0; i < p.n(); ++i) M[i * p.n() + i] -= arm[i];
  }
  return M;
}

// The Robotics Toolbox's coriolis() matrix: RNE with unit rates gives the centrifugal columns
// Csq(:, j) and the products Cp(:, jk) = tau(e_j + e_k) - Csq(:, j) - Csq(:, k); then
// C(:, j) = Csq(:, j) qd_j + 1/2 sum_{k != j} Cp(:, jk) qd_k. In Craig's terms Csq = C and Cp = B.
Vec rtb_coriolis_matrix(const Puma& p, const Vec& q, const Vec& qd) {
  const int n = p.n();
  const Vec z = zeros(p);
  const auto s = at(p, q, z, z);
  const Vec B = symdyn::test::evaluate(p.terms.B, s), C = symdyn::test::evaluate(p.terms.C, s);
  const int nb = n * (n - 1) / 2;
  Vec out(n * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double v = C[i * n + j] * qd[j];
      for (int k = 0; k < n; ++k)
        if (k != j) v += 0.5 * B[i * nb + symdyn::coriolis_column(n, std::min(j, k), std::max(j, k))] * qd[k];
      out[i * n + j] = v;
    }
  return out;
}

// qdd = M^-1 (tau - V - G - F), M with armature.
Vec forward(const Vec& M, const Vec& rhs) {
  const int n = static_cast<int>(rhs.size());
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    b(i) = rhs[i];
    for (int j = 0; j < n; ++j) A(i, j) = M[i * n + j];
  }
  const Eigen::VectorXd x = A.llt().solve(b);
  return Vec(x.data(), x.data() + n);
}

bool is_tau_case(const ReferenceCase& c) { return c.str("quantity").rfind("tau", 0) == 0; }
bool is_inertia_case(const ReferenceCase& c) { return c.str("quantity").rfind("M(q)", 0) == 0; }
bool is_coriolis_case(const ReferenceCase& c) { return c.has("published_C_matrix_4dp"); }
bool is_accel_case(const ReferenceCase& c) { return c.has("kdl_qdd"); }

// rtbpy_rne_t5 applies an external wrench at the tool (fext = [1 2 3 1 2 3]); symdyn's inverse
// dynamics has no external-force input, so the case is not reproducible here.
const std::set<std::string> kSkipped = {"rtbpy_rne_t5"};

}  // namespace

TEST_CASE("every reference case is covered or explicitly skipped") {
  int tau = 0, inertia = 0, coriolis = 0, accel = 0;
  for (const auto& c : reference().cases()) {
    INFO(c.id());
    const int kinds = is_tau_case(c) + is_inertia_case(c) + is_coriolis_case(c) + is_accel_case(c);
    CHECK(kinds == 1);
    if (kSkipped.count(c.id())) continue;
    tau += is_tau_case(c);
    inertia += is_inertia_case(c);
    coriolis += is_coriolis_case(c);
    accel += is_accel_case(c);
  }
  CHECK(tau == 16);
  CHECK(inertia == 4);
  CHECK(coriolis == 2);
  CHECK(accel == 1);
  CHECK(reference().cases().size() == 24);
}

TEST_CASE("published link-side motor terms (puma560.md, section A)") {
  // G^2 Jm and G^2 B as tabulated in the reference notes (6 decimals): armature and viscous friction.
  const Vec g2jm = {0.78403, 2.324815, 0.576873, 0.190791, 0.170706, 0.194065};
  const Vec g2b = {5.801822, 9.496869, 3.980426, 0.411645, 0.427283, 0.215823};
  const Puma& p = puma560();
  Vec arm, visc, rt_arm, rt_visc;
  for (int i = 0; i < p.n(); ++i) {
    visc.push_back(symdyn::test::evaluate(p.terms.F[i].viscous, {}));
    rt_arm.push_back(p.tree.bodies[i].armature);
    rt_visc.push_back(p.tree.bodies[i].viscous);
  }
  arm = sym_armature(p);
  check_abs(arm, g2jm, "symbolic armature G^2 Jm", 0.5e-6);
  check_abs(rt_arm, g2jm, "runtime armature G^2 Jm", 0.5e-6);
  check_abs(visc, g2b, "symbolic viscous G^2 B", 0.5e-6);
  check_abs(rt_visc, g2b, "runtime viscous G^2 B", 0.5e-6);
  // Coulomb |G| Tc: sign of the gear ratio must not leak into the friction (joints 1 and 3 have G < 0).
  CHECK(p.tree.bodies[0].coulomb_pos == Approx(62.6111 * 0.395).epsilon(1e-14));
  CHECK(p.tree.bodies[0].coulomb_neg == Approx(-62.6111 * 0.435).epsilon(1e-14));
  CHECK(p.tree.bodies[2].coulomb_neg == Approx(-53.7063 * 0.105).epsilon(1e-14));
}

TEST_CASE("inverse dynamics cases: published values and KDL") {
  for (const auto& c : reference().cases()) {
    if (!is_tau_case(c)) continue;
    if (kSkipped.count(c.id())) continue;  // see kSkipped
    DYNAMIC_SECTION(c.id()) {
      const Puma& p = robot_of(c);
      const Vec q = c.vec("q"), qd = c.vec("qd"), qdd = c.vec("qdd");
      const bool g = case_gravity(c);
      const bool akb = c.id().rfind("akb_", 0) == 0;

      // Runtime RNEA.
      const Vec rigid = rt_tau(p, q, qd, qdd, g, false);
      const Vec arm = rt_tau(p, q, qd, qdd, g, true);
      const Vec full = add(arm, rt_friction(p, qd));
      check_rel(rigid, c.vec("kdl_rigid_body_only"), "runtime, rigid body only vs KDL");
      // Symbolic Terms.
      const Vec s_rigid = sym_tau(p, q, qd, qdd, g, false);
      const Vec s_arm = sym_tau(p, q, qd, qdd, g, true);
      const Vec s_full = add(s_arm, sym_friction(p, qd));
      check_rel(s_rigid, c.vec("kdl_rigid_body_only"), "symbolic, rigid body only vs KDL");

      if (!akb) {
        check_rel(arm, c.vec("kdl_plus_armature"), "runtime, plus armature vs KDL");
        check_rel(full, c.vec("kdl_plus_armature_plus_rtb_friction"), "runtime, plus armature and friction vs KDL");
        check_rel(s_arm, c.vec("kdl_plus_armature"), "symbolic, plus armature vs KDL");
        check_rel(s_full, c.vec("kdl_plus_armature_plus_rtb_friction"), "symbolic, plus armature and friction vs KDL");
      }
      if (c.has("published_expected")) {
        REQUIRE_FALSE(akb);
        const bool with_arm = c.flag("published_includes_armature_G2Jm");
        const bool with_fric = c.flag("published_includes_friction");
        const Vec ours = with_fric ? full : (with_arm ? arm : rigid);
        const Vec s_ours = with_fric ? s_full : (with_arm ? s_arm : s_rigid);
        check_abs(ours, c.vec("published_expected"), "runtime vs published (" + c.str("source") + ")", kPublished);
        check_abs(s_ours, c.vec("published_expected"), "symbolic vs published (" + c.str("source") + ")", kPublished);
      }
    }
  }
}

TEST_CASE("mass matrix cases: published values and KDL") {
  for (const auto& c : reference().cases()) {
    if (!is_inertia_case(c)) continue;
    DYNAMIC_SECTION(c.id()) {
      const Puma& p = robot_of(c);
      const Vec q = c.vec("q");
      const bool akb = c.id().rfind("akb_", 0) == 0;
      check_rel(rt_M(p, q, false), c.mat("kdl_rigid_body_only"), "runtime M, rigid body only vs KDL");
      check_rel(sym_M(p, q, false), c.mat("kdl_rigid_body_only"), "symbolic M, rigid body only vs KDL");
      if (!akb) {
        check_rel(rt_M(p, q, true), c.mat("kdl_plus_armature"), "runtime M plus armature vs KDL");
        check_rel(sym_M(p, q, true), c.mat("kdl_plus_armature"), "symbolic M plus armature vs KDL");
        REQUIRE(c.flag("published_includes_armature_G2Jm"));
        check_abs(sym_M(p, q, true), c.mat("published_expected"), "symbolic M vs published (" + c.str("source") + ")",
                  kPublished);
        check_abs(rt_M(p, q, true), c.mat("published_expected"), "runtime M vs published", kPublished);
      }
    }
  }
}

TEST_CASE("Coriolis/centrifugal cases: V(q, qd) and the toolbox's C matrix") {
  for (const auto& c : reference().cases()) {
    if (!is_coriolis_case(c)) continue;
    DYNAMIC_SECTION(c.id()) {
      const Puma& p = robot_of(c);
      const Vec q = c.vec("q"), qd = c.vec("qd"), z = zeros(p);
      const Vec V = symdyn::test::evaluate(p.terms.V, at(p, q, qd, z));
      const Vec rtV = rt_tau(p, q, qd, z, false, true);
      check_rel(V, c.vec("kdl_Cqd"), "symbolic V vs KDL");
      check_rel(rtV, c.vec("kdl_Cqd"), "runtime C(q,qd) qd vs KDL");
      // published_C_times_qd is the published 4-decimal matrix times qd: each of its entries carries up
      // to 0.5e-4 * sum_j |qd_j| of rounding.
      double sum = 0;
      for (double v : qd) sum += std::abs(v);
      check_abs(V, c.vec("published_C_times_qd"), "symbolic V vs published C qd", kPublished * sum);
      check_abs(rtV, c.vec("published_C_times_qd"), "runtime V vs published C qd", kPublished * sum);
      // The published matrix itself, entry by entry, from Craig's B and C (a check of B and C separately).
      check_abs(rtb_coriolis_matrix(p, q, qd), c.mat("published_C_matrix_4dp"),
                "toolbox C matrix from B, C vs published", kPublished);
    }
  }
}

TEST_CASE("forward dynamics case: M qdd = tau - V - G - F") {
  const ReferenceCase c = reference().get("rtbpy_accel");
  const Puma& p = puma560();
  const Vec q = c.vec("q"), qd = c.vec("qd"), tau = c.vec("tau"), z = zeros(p);
  REQUIRE(case_gravity(c));

  // Runtime: V + G = RNEA(q, qd, 0), M by unit accelerations (armature included), F by the sign rule.
  {
    const Vec vg = rt_tau(p, q, qd, z, true, true), F = rt_friction(p, qd);
    Vec rhs(p.n());
    for (int i = 0; i < p.n(); ++i) rhs[i] = tau[i] - vg[i] - F[i];
    const Vec qdd = forward(rt_M(p, q, true), rhs);
    check_rel(qdd, c.vec("kdl_qdd"), "runtime qdd vs KDL");
    check_abs(qdd, c.vec("published_expected_qdd"), "runtime qdd vs published (" + c.str("source") + ")", kPublished);
  }
  // Symbolic terms.
  {
    const auto s = at(p, q, qd, z);
    const Vec V = symdyn::test::evaluate(p.terms.V, s), G = symdyn::test::evaluate(p.terms.G, s),
              F = sym_friction(p, qd);
    Vec rhs(p.n());
    for (int i = 0; i < p.n(); ++i) rhs[i] = tau[i] - V[i] - G[i] - F[i];
    const Vec qdd = forward(sym_M(p, q, true), rhs);
    check_rel(qdd, c.vec("kdl_qdd"), "symbolic qdd vs KDL");
    check_abs(qdd, c.vec("published_expected_qdd"), "symbolic qdd vs published", kPublished);
  }
}

TEST_CASE("the published comparison can fail: without friction rtbpy_rne_t3 is far off") {
  const ReferenceCase c = reference().get("rtbpy_rne_t3");
  const Puma& p = puma560();
  const Vec arm = rt_tau(p, c.vec("q"), c.vec("qd"), c.vec("qdd"), true, true);
  const Vec pub = c.vec("published_expected");
  double worst = 0;
  for (int i = 0; i < p.n(); ++i) worst = std::max(worst, std::abs(arm[i] - pub[i]));
  CHECK(worst > 1.0);
}
