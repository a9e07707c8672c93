// The composite-rigid-body mass matrix (runtime/crba.hpp) against M from the numeric
// Newton-Euler, column by column (qd = 0, qdd = e_j, no gravity, armature on): every bundled
// robot, URDF arms and trees, and random trees with revolute and prismatic joints about arbitrary
// axes; with the model's own parameters (COM and inertia about it) and with the regrouped
// parameters about the link origins (symdyn::regroup, first_moments) that the generator uses.
// Tolerance: |crba - ne| <= 1e-12 * max(1, max |M|) for every entry.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/regroup.hpp"
#include "symdyn/runtime/crba.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/symbols.hpp"

namespace rt = symdyn::rt;
using Vec = std::vector<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-12;

const std::map<std::string, double> kValues = {
    {"m1", 1.5}, {"m2", 0.8}, {"l1", 0.7}, {"l2", 0.45}, {"g", 9.81}};

// M by Newton-Euler columns: column j = tau(q, 0, e_j) without gravity.
Vec ne_mass_matrix(const rt::Tree<double>& tree, const Vec& q, bool first_moments) {
  const int n = tree.dof();
  rt::NewtonEulerOptions opt;
  opt.gravity = false;
  opt.armature = true;
  opt.first_moments = first_moments;
  Vec M(static_cast<size_t>(n) * n), zero(n, 0.0), tau(n);
  for (int j = 0; j < n; ++j) {
    Vec e(n, 0.0);
    e[j] = 1;
    rt::rnea(tree, q.data(), zero.data(), e.data(), tau.data(), opt);
    for (int i = 0; i < n; ++i) M[i * n + j] = tau[i];
  }
  return M;
}

Vec random_q(const rt::Tree<double>& tree, std::mt19937& gen) {
  std::uniform_real_distribution<double> angle(-kPi, kPi), stroke(0.1, 0.8);
  Vec q;
  for (const auto& b : tree.bodies) q.push_back(b.kind == rt::JointKind::Revolute ? angle(gen) : stroke(gen));
  return q;
}

// CRBA against NE at `count` random states; returns the worst relative difference.
double worst_difference(const rt::Tree<double>& tree, bool first_moments, int count, unsigned seed) {
  std::mt19937 gen(seed);
  const int n = tree.dof();
  double worst = 0;
  for (int k = 0; k < count; ++k) {
    const Vec q = random_q(tree, gen);
    const Vec ne = ne_mass_matrix(tree, q, first_moments);
    const Vec cr = rt::mass_matrix_crba(tree, q.data());
    double scale = 1;
    for (double v : ne) scale = std::max(scale, std::abs(v));
    for (int i = 0; i < n * n; ++i) worst = std::max(worst, std::abs(cr[i] - ne[i]) / scale);
    // Exactly symmetric by construction.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) REQUIRE(cr[i * n + j] == cr[j * n + i]);
  }
  return worst;
}

struct Source {
  std::string path;  // relative to the source dir
  std::string tip;
};

const std::vector<Source> kModels = {
    {"robots/craig_2r.yaml", ""},
    {"robots/lecture_2link.yaml", ""},
    {"robots/puma560.yaml", ""},
    {"robots/puma560_akb.yaml", ""},
    {"robots/stanford_arm.yaml", ""},
    {"tests/data/urdf/panda.urdf", "panda_link8"},
    {"tests/data/urdf/kinova_gen3_7dof.urdf", ""},
    {"tests/data/urdf/ur5.urdf", ""},
    {"tests/data/urdf/kuka_iiwa14.urdf", ""},
    {"tests/data/urdf/cartpole.urdf", ""},
    {"tests/data/urdf/acrobot.urdf", ""},
    {"tests/data/urdf_synthetic/branched_torso.urdf", ""},
    {"tests/data/urdf_synthetic/panda_tree.urdf", ""},
};

symdyn::Model load(const Source& s) {
  symdyn::LoadOptions lo;
  lo.path = std::string(SYMDYN_SOURCE_DIR) + "/" + s.path;
  lo.tip = s.tip;
  return symdyn::load_model(lo);
}

// Values of the model's symbolic parameters (craig_2r, lecture_2link), as GiNaC substitutions.
GiNaC::exmap parameter_values(const symdyn::SymbolTable& sym) {
  GiNaC::exmap values;
  for (const auto& p : sym.parameters()) values[p] = kValues.at(p.get_name());
  return values;
}

// The regrouped tree in double: to_double() carries the placements; the moments about the origin
// (has_moments, h, J), which it leaves out, are evaluated here.
rt::Tree<double> regrouped_double(const symdyn::SymTree& t, const GiNaC::exmap& values) {
  rt::Tree<double> out = symdyn::to_double(t, values);
  auto num = [&](const GiNaC::ex& e) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(values))).to_double();
  };
  for (size_t i = 0; i < t.bodies.size(); ++i) {
    auto& d = out.bodies[i];
    const auto& b = t.bodies[i];
    d.has_moments = b.has_moments;
    d.mass = num(b.mass);
    for (int k = 0; k < 3; ++k) d.h[k] = num(b.h[k]);
    for (int k = 0; k < 9; ++k) d.J[k] = num(b.J[k]);
  }
  return out;
}

// A random tree: parents anywhere before the child, joints revolute or prismatic about random
// axes, random placements and positive-definite inertias, armature on some joints.
rt::Tree<double> random_tree(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 2.0);
  auto unit = [&] {
    rt::Vec3<double> a{u(gen), u(gen), u(gen)};
    const double l = std::sqrt(rt::dot(a, a));
    return rt::Vec3<double>{a[0] / l, a[1] / l, a[2] / l};
  };
  rt::Tree<double> t;
  t.gravity = {0, 0, -9.81};
  t.has_armature = true;
  for (int i = 0; i < n; ++i) {
    rt::Body<double> b;
    b.name = "b" + std::to_string(i);
    b.parent = i == 0 ? -1 : static_cast<int>(gen() % static_cast<unsigned>(i + 1)) - 1;
    b.kind = gen() % 3 == 0 ? rt::JointKind::Prismatic : rt::JointKind::Revolute;
    const double th = u(gen) * kPi;
    b.R0 = rt::axis_rotation(unit(), std::cos(th), std::sin(th));
    b.p0 = {u(gen), u(gen), u(gen)};
    b.axis = unit();
    b.offset = u(gen);
    b.mass = pos(gen);
    b.com = {u(gen), u(gen), u(gen)};
    // I = A A^T + 0.1 E: symmetric positive definite.
    rt::Mat3<double> A{};
    for (auto& a : A) a = u(gen);
    b.inertia = rt::mul(A, rt::transpose(A));
    for (int k = 0; k < 3; ++k) b.inertia[4 * k] += 0.1;
    b.armature = gen() % 2 ? pos(gen) : 0.0;
    t.bodies.push_back(b);
  }
  return t;
}

}  // namespace

TEST_CASE("CRBA equals Newton-Euler columns on every bundled robot and URDF, model parameters") {
  for (const auto& s : kModels) {
    SECTION(s.path) {
      const symdyn::Model model = load(s);
      const rt::Tree<double> tree = symdyn::numeric_tree(model, kValues);
      INFO(s.path << ", " << tree.dof() << " joints");
      CHECK(worst_difference(tree, false, 20, 17u) <= kRel);
      CHECK(worst_difference(tree, true, 5, 18u) <= kRel);
    }
  }
}

TEST_CASE("CRBA equals Newton-Euler columns with the regrouped parameters about the link origins") {
  for (const auto& s : kModels) {
    SECTION(s.path) {
      const symdyn::Model model = load(s);
      const symdyn::SymbolTable sym(model);
      const symdyn::SymTree regrouped = symdyn::regroup(symdyn::build_tree(model, sym));
      const rt::Tree<double> tree = regrouped_double(regrouped, parameter_values(sym));
      INFO(s.path << ", " << tree.dof() << " joints");
      for (const auto& b : tree.bodies) REQUIRE(b.has_moments);
      CHECK(worst_difference(tree, true, 20, 19u) <= kRel);
    }
  }
}

TEST_CASE("CRBA equals Newton-Euler columns on random trees with prismatic joints and armature") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const rt::Tree<double> tree = random_tree(1 + static_cast<int>(seed % 9), seed);
    INFO("seed " << seed << ", " << tree.dof() << " bodies");
    CHECK(worst_difference(tree, false, 5, seed + 100) <= kRel);
  }
}

TEST_CASE("CRBA leaves M_ij = 0 for joints on different branches and drops armature on request") {
  rt::Tree<double> tree = random_tree(6, 7u);
  // Two branches from the root: 0 -> 1 -> 2 and 0 -> 3 -> 4 -> 5.
  const int parents[] = {-1, 0, 1, 0, 3, 4};
  for (int i = 0; i < 6; ++i) tree.bodies[i].parent = parents[i];
  std::mt19937 gen(3u);
  const Vec q = random_q(tree, gen);
  const Vec M = rt::mass_matrix_crba(tree, q.data());
  for (int i : {1, 2})
    for (int j : {3, 4, 5}) {
      CHECK(M[i * 6 + j] == 0.0);
      CHECK(M[j * 6 + i] == 0.0);
    }
  CHECK(worst_difference(tree, false, 5, 4u) <= kRel);
  rt::CrbaOptions no_armature;
  no_armature.armature = false;
  const Vec M0 = rt::mass_matrix_crba(tree, q.data(), no_armature);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      CHECK(M[i * 6 + j] - M0[i * 6 + j] == Approx(i == j ? tree.bodies[i].armature : 0.0).margin(1e-15));
}
