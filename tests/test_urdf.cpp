// URDF input (generator/src/urdf_loader.cpp) against the independent KDL oracle, the closed-form
// reference cases, hand-folded fixed links, and bad input; plus export_urdf round trips.
//
// The KDL chains and trees are built by tests/support/kdl_oracle.cpp straight from urdfdom, the way
// ROS kdl_parser does; nothing on the KDL side uses symdyn's loader or kinematics.
//
// Tolerance: |ours - ref| <= 1e-10 * max(1, |ref|) for every entry.

#include <ginac/ginac.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/kdl_oracle.hpp"
#include "support/process.hpp"
#include "support/reference_data.hpp"
#include "symdyn/error.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/sha256.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/urdf_loader.hpp"
#include "symdyn/yaml_loader.hpp"

using symdyn::InputError;
using symdyn::JointType;
using symdyn::Model;
using symdyn::test::KdlOracle;
using symdyn::test::KdlTreeOracle;
using Vec = std::vector<double>;

namespace {

constexpr double kRel = 1e-10;
constexpr double kPi = 3.14159265358979323846;
const std::array<double, 3> kGravity{0, 0, -9.81};

std::string urdf_file(const std::string& f) { return symdyn::test::urdf_path(f); }
std::string synthetic(const std::string& f) {
  return symdyn::test::test_data_dir() + "/urdf_synthetic/" + f;
}
std::string bad_file(const std::string& f) {
  return symdyn::test::test_data_dir() + "/urdf_bad/" + f;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

Model load(const std::string& path, const std::string& base = "", const std::string& tip = "",
           std::vector<double> gravity = {}) {
  symdyn::LoadOptions o;
  o.path = path;
  o.base = base;
  o.tip = tip;
  o.gravity = std::move(gravity);
  return symdyn::load_urdf_model(o);
}

std::vector<bool> prismatic_joints(const Model& m) {
  std::vector<bool> out;
  for (const auto& l : m.links)
    if (l.joint != JointType::Fixed) out.push_back(l.joint == JointType::Prismatic);
  return out;
}
std::vector<std::string> moving_joint_names(const Model& m) {
  std::vector<std::string> out;
  for (const auto& l : m.links)
    if (l.joint != JointType::Fixed) out.push_back(l.joint_name);
  return out;
}

struct State {
  Vec q, qd, qdd;
};

std::vector<State> random_states(const std::vector<bool>& prismatic, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), slide(-0.5, 0.5), rate(-2, 2),
      acc(-3, 3);
  std::vector<State> out;
  for (int k = 0; k < count; ++k) {
    State s;
    for (bool p : prismatic) {
      s.q.push_back(p ? slide(rng) : angle(rng));
      s.qd.push_back(rate(rng));
      s.qdd.push_back(acc(rng));
    }
    out.push_back(s);
  }
  return out;
}

// tau, M (row-major), Cqd and G from the runtime RNEA.
struct Dynamics {
  Vec tau, M, Cqd, G;
};

Dynamics runtime_dynamics(const symdyn::rt::Tree<double>& t, const State& s, bool armature = true) {
  const int n = t.dof();
  Dynamics d;
  d.tau.resize(n);
  symdyn::rt::NewtonEulerOptions opt;
  opt.armature = armature;
  symdyn::rt::rnea(t, s.q.data(), s.qd.data(), s.qdd.data(), d.tau.data(), opt);
  const Vec zero(n, 0.0);
  symdyn::rt::NewtonEulerOptions no_gravity = opt;
  no_gravity.gravity = false;
  d.M.assign(n * n, 0.0);
  for (int j = 0; j < n; ++j) {
    Vec e(n, 0.0), col(n);
    e[j] = 1.0;
    symdyn::rt::rnea(t, s.q.data(), zero.data(), e.data(), col.data(), no_gravity);
    for (int i = 0; i < n; ++i) d.M[i * n + j] = col[i];
  }
  d.Cqd.resize(n);
  symdyn::rt::rnea(t, s.q.data(), s.qd.data(), zero.data(), d.Cqd.data(), no_gravity);
  d.G.resize(n);
  symdyn::rt::rnea(t, s.q.data(), zero.data(), zero.data(), d.G.data(), opt);
  return d;
}

// Largest relative error seen, and where.
struct Worst {
  double err = 0;
  std::string where = "nowhere";
  void add(const Vec& ours, const Vec& ref, const std::string& what) {
    REQUIRE(ours.size() == ref.size());
    for (size_t i = 0; i < ours.size(); ++i) {
      const double e = std::abs(ours[i] - ref[i]) / std::max(1.0, std::abs(ref[i]));
      if (!(e <= err)) {  // also catches NaN
        err = std::isnan(e) ? 1e300 : e;
        std::ostringstream os;
        os << what << "[" << i << "]: ours " << ours[i] << ", reference " << ref[i];
        where = os.str();
      }
    }
  }
};

// Substitution of a state into symbolic terms of a URDF model (joint offsets are 0).
GiNaC::exmap state_subs(const symdyn::SymbolTable& sym, const std::vector<bool>& prismatic,
                        const State& s) {
  GiNaC::exmap m;
  for (int j = 0; j < sym.dof(); ++j) {
    if (!prismatic[j]) {
      m[sym.c(j)] = std::cos(s.q[j]);
      m[sym.s(j)] = std::sin(s.q[j]);
    }
    m[sym.q(j)] = s.q[j];
    m[sym.qd(j)] = s.qd[j];
    m[sym.qdd(j)] = s.qdd[j];
  }
  return m;
}

double value(const GiNaC::ex& e, const GiNaC::exmap& at) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(at));
  REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Dynamics symbolic_dynamics(const symdyn::Terms& t, const symdyn::SymbolTable& sym,
                           const std::vector<bool>& prismatic, const State& s) {
  const GiNaC::exmap at = state_subs(sym, prismatic, s);
  const int n = t.n;
  Dynamics d;
  for (int i = 0; i < n; ++i) {
    d.tau.push_back(value(t.tau[i], at));
    d.Cqd.push_back(value(t.V[i], at));
    d.G.push_back(value(t.G[i], at));
    for (int j = 0; j < n; ++j) d.M.push_back(value(t.M(i, j), at));
  }
  return d;
}

struct ChainCase {
  std::string file, base, tip;
  std::string oracle_file;  // the file KDL reads (urdfdom must accept it)
  int dof;
  int symbolic_states;  // 0: the fully expanded symbolic terms are too large to check here
};

const std::vector<ChainCase>& chain_cases() {
  static const std::vector<ChainCase> cases = {
      {"panda.urdf", "panda_link0", "panda_link8", "panda.urdf", 7, 5},
      {"panda.urdf", "panda_link0", "panda_hand", "panda.urdf", 7, 5},
      {"ur5.urdf", "base_link", "ee_link", "ur5.urdf", 6, 5},
      {"ur10.urdf", "base_link", "ee_link", "ur10.urdf", 6, 5},
      {"kuka_iiwa14.urdf", "base", "iiwa_link_7", "kuka_iiwa14_mg_benchmark_urdfdom.urdf", 7, 5},
      // Truncated rpy values (1.5708) leave every rotation dense, and the fully expanded
      // canonical form of 7 dense joints is too large to build in a test (minutes, GBs).
      {"kinova_gen3_7dof.urdf", "base_link", "EndEffector_Link", "kinova_gen3_7dof.urdf", 7, 0},
      // ... so the symbolic check covers its first four joints (two continuous, truncated rpy).
      {"kinova_gen3_7dof.urdf", "base_link", "ForeArm_Link", "kinova_gen3_7dof.urdf", 4, 5},
      {"acrobot.urdf", "base_link", "lower_link", "acrobot.urdf", 2, 5},
      {"cartpole.urdf", "slideBar", "pole", "cartpole.urdf", 2, 5},
      {"double_pendulum_simple.urdf", "base_link", "link3", "double_pendulum_simple.urdf", 2, 5},
  };
  return cases;
}

std::string label(const ChainCase& c) { return c.file + " " + c.base + " -> " + c.tip; }

// 1-based line of the `occurrence`-th (1-based; -1: last) occurrence of `needle` in the file.
int line_of(const std::string& path, const std::string& needle, int occurrence = 1) {
  const std::string text = read_text(path);
  std::vector<size_t> hits;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1))
    hits.push_back(p);
  REQUIRE(!hits.empty());
  const size_t at = occurrence < 0 ? hits.back() : hits.at(occurrence - 1);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The InputError of loading `o` (fails the test if it loads).
InputError load_error(const symdyn::LoadOptions& o) {
  try {
    (void)symdyn::load_model(o);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError for " << o.path);
  return InputError({}, "");
}

// A scratch directory for this process, removed at exit.
std::string temp_dir() {
  struct Dir {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("symdyn_test_urdf_" + std::to_string(::getpid())))
                           .string();
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Chains against KDL

TEST_CASE("URDF chains: runtime RNEA on the loaded model equals KDL at 100 random states",
          "[urdf][kdl]") {
  for (const ChainCase& c : chain_cases()) {
    DYNAMIC_SECTION(label(c)) {
      const Model model = load(urdf_file(c.file), c.base, c.tip);
      REQUIRE(model.dof() == c.dof);
      const KdlOracle kdl =
          KdlOracle::from_urdf_chain(urdf_file(c.oracle_file), c.base, c.tip, kGravity);
      REQUIRE(kdl.dof() == c.dof);
      CHECK(moving_joint_names(model) == kdl.joint_names());
      const auto tree = symdyn::numeric_tree(model);
      Worst tau, M, Cqd, G;
      for (const State& s : random_states(prismatic_joints(model), 100, 1234)) {
        const Dynamics d = runtime_dynamics(tree, s);
        tau.add(d.tau, kdl.tau(s.q, s.qd, s.qdd), "tau");
        M.add(d.M, kdl.M(s.q), "M");
        Cqd.add(d.Cqd, kdl.Cqd(s.q, s.qd), "Cqd");
        G.add(d.G, kdl.G(s.q), "G");
      }
      INFO(tau.where);
      CHECK(tau.err <= kRel);
      INFO(M.where);
      CHECK(M.err <= kRel);
      INFO(Cqd.where);
      CHECK(Cqd.err <= kRel);
      INFO(G.where);
      CHECK(G.err <= kRel);
    }
  }
}

TEST_CASE("URDF chains: the symbolic terms (tau, M, V, G) equal KDL", "[urdf][kdl][symbolic]") {
  for (const ChainCase& c : chain_cases()) {
    if (c.symbolic_states == 0) continue;
    DYNAMIC_SECTION(label(c)) {
      const Model model = load(urdf_file(c.file), c.base, c.tip);
      const symdyn::SymbolTable sym(model);
      const symdyn::Terms terms = symdyn::compute_terms(symdyn::build_tree(model, sym), sym);
      const KdlOracle kdl =
          KdlOracle::from_urdf_chain(urdf_file(c.oracle_file), c.base, c.tip, kGravity);
      const auto prismatic = prismatic_joints(model);
      Worst tau, M, V, G;
      for (const State& s : random_states(prismatic, c.symbolic_states, 99)) {
        const Dynamics d = symbolic_dynamics(terms, sym, prismatic, s);
        tau.add(d.tau, kdl.tau(s.q, s.qd, s.qdd), "tau");
        M.add(d.M, kdl.M(s.q), "M");
        V.add(d.Cqd, kdl.Cqd(s.q, s.qd), "V");
        G.add(d.G, kdl.G(s.q), "G");
      }
      INFO(tau.where);
      CHECK(tau.err <= kRel);
      INFO(M.where);
      CHECK(M.err <= kRel);
      INFO(V.where);
      CHECK(V.err <= kRel);
      INFO(G.where);
      CHECK(G.err <= kRel);
    }
  }
}

TEST_CASE("acrobot and cart-pole reproduce the closed-form reference cases", "[urdf][reference]") {
  const auto file = symdyn::test::ReferenceFile::load_reference("reference_cases_closed_form.json");
  const std::vector<std::array<std::string, 4>> robots = {
      {"acrobot_", "acrobot.urdf", "base_link", "lower_link"},
      {"cartpole_", "cartpole.urdf", "slideBar", "pole"}};
  for (const auto& r : robots) {
    const auto cases = file.cases_with_prefix(r[0]);
    REQUIRE(cases.size() >= 4);
    for (const auto& c : cases) {
      INFO(c.id());
      const auto g = c.gravity();
      const Model model = load(urdf_file(r[1]), r[2], r[3], {g[0], g[1], g[2]});
      const auto tree = symdyn::numeric_tree(model);
      const State s{c.vec("q"), c.vec("qd"), c.vec("qdd")};
      const Dynamics d = runtime_dynamics(tree, s);
      Worst tau, M;
      tau.add(d.tau, c.vec("reference_tau"), "tau");
      M.add(d.M, c.mat("kdl_M"), "M");
      INFO(tau.where);
      CHECK(tau.err <= kRel);
      INFO(M.where);
      CHECK(M.err <= kRel);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Trees

namespace {

// Runtime tau of a tree model against KDL's TreeIdSolver_RNE, joints matched by name.
void check_tree_against_kdl(const std::string& path, int expected_dof) {
  const Model model = load(path);
  REQUIRE(model.dof() == expected_dof);
  const KdlTreeOracle kdl = KdlTreeOracle::from_urdf(path, kGravity);
  REQUIRE(kdl.dof() == expected_dof);
  std::vector<int> to_kdl;
  for (const auto& name : moving_joint_names(model)) to_kdl.push_back(kdl.joint_index(name));
  const auto tree = symdyn::numeric_tree(model);
  Worst tau;
  for (const State& s : random_states(prismatic_joints(model), 100, 77)) {
    const int n = model.dof();
    Vec q(n), qd(n), qdd(n), ours(n);
    for (int i = 0; i < n; ++i) {
      q[to_kdl[i]] = s.q[i];
      qd[to_kdl[i]] = s.qd[i];
      qdd[to_kdl[i]] = s.qdd[i];
    }
    symdyn::rt::rnea(tree, s.q.data(), s.qd.data(), s.qdd.data(), ours.data());
    const Vec k = kdl.tau(q, qd, qdd);
    Vec theirs(n);
    for (int i = 0; i < n; ++i) theirs[i] = k[to_kdl[i]];
    tau.add(ours, theirs, "tau");
  }
  INFO(tau.where);
  CHECK(tau.err <= kRel);
}

}  // namespace

TEST_CASE("the Panda with its fingers (whole tree) equals KDL's TreeIdSolver_RNE", "[urdf][tree]") {
  // panda.urdf's finger_joint2 is a <mimic>, which the loader refuses (see the bad-input tests);
  // urdf_synthetic/panda_tree.urdf is the same file without the <mimic> element.
  const std::string path = synthetic("panda_tree.urdf");
  check_tree_against_kdl(path, 9);

  const Model model = load(path);
  const auto names = moving_joint_names(model);
  const auto f1 = std::find(names.begin(), names.end(), "panda_finger_joint1") - names.begin();
  const auto f2 = std::find(names.begin(), names.end(), "panda_finger_joint2") - names.begin();
  REQUIRE(f1 < 9);
  REQUIRE(f2 < 9);
  // The fingers are on different branches: their mass-matrix coupling is exactly zero.
  const auto tree = symdyn::numeric_tree(model);
  for (const State& s : random_states(prismatic_joints(model), 5, 5)) {
    const Dynamics d = runtime_dynamics(tree, s);
    CHECK(d.M[f1 * 9 + f2] == 0.0);
    CHECK(d.M[f2 * 9 + f1] == 0.0);
  }
}

TEST_CASE("a synthetic branched robot (torso, two arms, fixed sensor with mass) equals KDL",
          "[urdf][tree]") {
  const std::string path = synthetic("branched_torso.urdf");
  check_tree_against_kdl(path, 5);

  const Model model = load(path);
  CHECK(model.name == "branched_torso");
  const auto names = moving_joint_names(model);
  REQUIRE(names == std::vector<std::string>{"torso_joint", "left_shoulder", "left_elbow",
                                            "right_shoulder", "right_slide"});
  const symdyn::SymbolTable sym(model);
  const symdyn::Terms terms = symdyn::compute_terms(symdyn::build_tree(model, sym), sym);
  // Joints on different branches: exact symbolic zeros in M; on the same branch, not.
  for (int l : {1, 2})
    for (int r : {3, 4}) {
      INFO("M(" << l << ", " << r << ")");
      CHECK(terms.M(l, r).is_zero());
      CHECK(terms.M(r, l).is_zero());
    }
  CHECK(!terms.M(1, 2).is_zero());
  CHECK(!terms.M(3, 4).is_zero());
  CHECK(!terms.M(0, 4).is_zero());

  // The symbolic tau at a few states equals KDL's tree solver.
  const KdlTreeOracle kdl = KdlTreeOracle::from_urdf(path, kGravity);
  const auto prismatic = prismatic_joints(model);
  Worst tau;
  for (const State& s : random_states(prismatic, 3, 8)) {
    Vec q(5), qd(5), qdd(5);
    for (int i = 0; i < 5; ++i) {
      const int k = kdl.joint_index(names[i]);
      q[k] = s.q[i];
      qd[k] = s.qd[i];
      qdd[k] = s.qdd[i];
    }
    const Vec k = kdl.tau(q, qd, qdd);
    Vec theirs;
    for (int i = 0; i < 5; ++i) theirs.push_back(k[kdl.joint_index(names[i])]);
    tau.add(symbolic_dynamics(terms, sym, prismatic, s).tau, theirs, "tau");
  }
  INFO(tau.where);
  CHECK(tau.err <= kRel);
}

TEST_CASE("a trailing fixed link with mass is lumped exactly (same torques as folded by hand)",
          "[urdf][fixed]") {
  const Model lumped = load(synthetic("fixed_tip.urdf"));
  const Model lumped_chain = load(synthetic("fixed_tip.urdf"), "base", "tool");
  const Model folded = load(synthetic("fixed_folded.urdf"));
  REQUIRE(lumped.dof() == 2);
  REQUIRE(lumped_chain.dof() == 2);
  REQUIRE(folded.dof() == 2);
  const auto a = symdyn::numeric_tree(lumped);
  const auto b = symdyn::numeric_tree(lumped_chain);
  const auto c = symdyn::numeric_tree(folded);
  REQUIRE(a.dof() == 2);  // the tool is merged, not a body of its own
  const KdlOracle kdl =
      KdlOracle::from_urdf_chain(synthetic("fixed_tip.urdf"), "base", "tool", kGravity);
  Worst vs_folded, vs_chain, vs_kdl;
  for (const State& s : random_states({false, false}, 100, 3)) {
    const Dynamics da = runtime_dynamics(a, s), db = runtime_dynamics(b, s),
                   dc = runtime_dynamics(c, s);
    vs_folded.add(da.tau, dc.tau, "tau");
    vs_folded.add(da.M, dc.M, "M");
    vs_chain.add(db.tau, da.tau, "tau");
    vs_kdl.add(da.tau, kdl.tau(s.q, s.qd, s.qdd), "tau");
  }
  INFO(vs_folded.where);
  CHECK(vs_folded.err <= kRel);
  INFO(vs_chain.where);
  CHECK(vs_chain.err <= kRel);
  INFO(vs_kdl.where);
  CHECK(vs_kdl.err <= kRel);

  // A chain that stops before the tool leaves it out (as KDL's getChain does) and says so.
  const Model short_chain = load(synthetic("fixed_tip.urdf"), "base", "link2");
  const bool noted = std::any_of(
      short_chain.notes.begin(), short_chain.notes.end(),
      [](const std::string& n) { return contains(n, "'tool'") && contains(n, "--tip tool"); });
  CHECK(noted);
}

// ---------------------------------------------------------------------------------------------
// Geometry: snapping and axes

TEST_CASE("rotation entries at round-off level are snapped and reported; rounded pi/2 is kept",
          "[urdf][snap]") {
  SECTION("synthetic: rpy residual 1e-17 snapped, 1.5708 kept, axes exact") {
    const Model m = load(synthetic("snap_test.urdf"));
    REQUIRE(m.links.size() == 2);
    const auto& j1 = *m.links[0].placement;
    const auto& j2 = *m.links[1].placement;
    // Rx(1e-17): R[1][2] = -sin, R[2][1] = sin are 1e-17 and become exact zeros.
    CHECK(j1.R[5].text == "0");
    CHECK(j1.R[7].text == "0");
    CHECK(j1.R[0].text == "1");
    CHECK(j1.R[4].text == "1");
    CHECK(j1.R[8].text == "1");
    // One note for the origin's entries, grouped by the value they snap to, with the line of
    // the <origin> element.
    const std::string origin_note =
        "line " + std::to_string(line_of(synthetic("snap_test.urdf"), "rpy=\"1e-17 0 0\"")) +
        ": joint 'j1' origin: R[1][2] = -1e-17, R[2][1] = 1e-17 snapped to 0";
    const bool noted = std::count(m.notes.begin(), m.notes.end(), origin_note) == 1;
    INFO("notes: " << [&] {
      std::string all;
      for (const auto& n : m.notes) all += n + " | ";
      return all;
    }());
    CHECK(noted);
    // Rx(1.5708): cos(1.5708) = -3.67e-06 stays a number.
    CHECK(std::abs(std::stod(j2.R[4].text) - std::cos(1.5708)) == 0.0);
    CHECK(j2.R[4].text != "0");
    // The only note on j2: how to make it exact.
    for (const auto& n : m.notes)
      if (contains(n, "joint 'j2' origin"))
        CHECK(n == "line " +
                       std::to_string(line_of(synthetic("snap_test.urdf"), "rpy=\"1.5708 0 0\"")) +
                       ": joint 'j2' origin: rpy roll 1.5708 is 3.67e-06 from pi/2; --snap-angles "
                       "1e-05 makes it exact (sparser, faster code)");
    // Axes: (0 0 2) -> exactly (0, 0, 1); (0 -1 0) exact.
    CHECK(j1.axis[0].text == "0");
    CHECK(j1.axis[1].text == "0");
    CHECK(j1.axis[2].text == "1");
    CHECK(j2.axis[0].text == "0");
    CHECK(j2.axis[1].text == "-1");
    CHECK(j2.axis[2].text == "0");
    // A revolute joint without <limit> loaded (j1).
    CHECK(m.links[0].joint == JointType::Revolute);
  }
  SECTION("ur5: rpy 1.57079632679 is not snapped, zero rpy is exact") {
    const Model m = load(urdf_file("ur5.urdf"), "base_link", "ee_link");
    const auto it = std::find_if(m.links.begin(), m.links.end(), [](const symdyn::Link& l) {
      return l.joint_name == "shoulder_lift_joint";
    });
    REQUIRE(it != m.links.end());
    const auto& R = it->placement->R;
    // Ry(1.57079632679): R[0][0] = cos = 4.9e-12, larger than the 1e-12 snapping tolerance.
    CHECK(R[0].text != "0");
    CHECK(std::stod(R[0].text) == std::cos(1.57079632679));
    CHECK(std::stod(R[0].text) > 1e-12);
    CHECK(R[4].text == "1");
    CHECK(R[1].text == "0");
    for (const auto& n : m.notes)
      if (contains(n, "shoulder_lift_joint' origin"))
        CHECK(contains(n, "rpy pitch 1.57079632679 is 4.9e-12 from pi/2; --snap-angles 1e-11"));
    const auto& pan = m.links[0].placement;
    for (int k = 0; k < 9; ++k) CHECK(pan->R[k].text == (k % 4 == 0 ? "1" : "0"));
    CHECK(pan->axis[2].text == "1");
  }
  SECTION("kinova: truncated residuals like 2.7629E-18 are snapped and reported, 3.1416 kept") {
    const Model m = load(urdf_file("kinova_gen3_7dof.urdf"), "base_link", "EndEffector_Link");
    CHECK(std::any_of(m.notes.begin(), m.notes.end(), [](const std::string& n) {
      return contains(n, "joint 'Actuator1' origin") && contains(n, "snapped to 0");
    }));
    const auto& R = m.links[0].placement->R;
    CHECK(std::stod(R[4].text) == std::cos(3.1416));  // Rx(3.1416): not snapped to -1
  }
  SECTION("kinova with --snap-angles 1e-5: the model of the same file with exact rpy values") {
    symdyn::LoadOptions o;
    o.path = urdf_file("kinova_gen3_7dof.urdf");
    o.base = "base_link";
    o.tip = "EndEffector_Link";
    o.snap_angles = 1e-5;
    const Model snapped = symdyn::load_urdf_model(o);
    // The same text with the truncated values written as the doubles nearest pi and pi/2.
    std::ifstream in(o.path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::string exact_text = text.str();
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"rpy=\"3.1416 ", "rpy=\"3.141592653589793 "},
             {"rpy=\"1.5708 ", "rpy=\"1.5707963267948966 "},
             {"rpy=\"-1.5708 ", "rpy=\"-1.5707963267948966 "}}) {
      int replaced = 0;
      for (size_t at = exact_text.find(from); at != std::string::npos; at = exact_text.find(from, at)) {
        exact_text.replace(at, from.size(), to);
        ++replaced;
      }
      CHECK(replaced > 0);
    }
    o.snap_angles = symdyn::LoadOptions::kDefaultSnapAngles;
    const Model exact = symdyn::load_urdf_model_from_string(exact_text, o);
    REQUIRE(snapped.links.size() == exact.links.size());
    for (size_t i = 0; i < exact.links.size(); ++i) {
      REQUIRE(bool(snapped.links[i].placement) == bool(exact.links[i].placement));
      if (!exact.links[i].placement) continue;
      for (int k = 0; k < 9; ++k) CHECK(snapped.links[i].placement->R[k].text == exact.links[i].placement->R[k].text);
      for (int k = 0; k < 3; ++k) CHECK(snapped.links[i].placement->p[k].text == exact.links[i].placement->p[k].text);
    }
    CHECK(snapped.links[0].placement->R[4].text == "-1");  // Rx(pi)
    CHECK(std::count_if(snapped.notes.begin(), snapped.notes.end(), [](const std::string& n) {
            return contains(n, "snapped to pi/2 (--snap-angles 1e-05)") ||
                   contains(n, "snapped to -pi/2 (--snap-angles 1e-05)");
          }) == 6);
    CHECK(std::any_of(snapped.notes.begin(), snapped.notes.end(), [](const std::string& n) {
      return n ==
             "line " +
                 std::to_string(line_of(urdf_file("kinova_gen3_7dof.urdf"), "rpy=\"3.1416 ")) +
                 ": joint 'Actuator1' origin: rpy roll 3.1416 snapped to pi (--snap-angles 1e-05)";
    }));
  }
}

// ---------------------------------------------------------------------------------------------
// Joint friction from <dynamics> (--urdf-friction)

TEST_CASE(
    "URDF <dynamics damping friction> becomes viscous and Coulomb friction with --urdf-friction",
    "[urdf][friction]") {
  // The synthetic chain with <dynamics> on both joints: damping 0.2 and friction 0.7 on j1,
  // damping 0.05 alone on j2.
  std::string text = read_text(synthetic("snap_test.urdf"));
  const std::string axis1 = "<axis xyz=\"0 0 2\"/>", axis2 = "<axis xyz=\"0 -1 0\"/>";
  REQUIRE(text.find(axis1) != std::string::npos);
  REQUIRE(text.find(axis2) != std::string::npos);
  text.replace(text.find(axis1), axis1.size(),
               axis1 + "<dynamics damping=\"0.2\" friction=\"0.7\"/>");
  text.replace(text.find(axis2), axis2.size(), axis2 + "<dynamics damping=\"0.05\"/>");
  symdyn::LoadOptions o;
  o.path = "friction.urdf";
  SECTION("by default: rigid-body dynamics, and a note naming the option") {
    const Model m = symdyn::load_urdf_model_from_string(text, o);
    for (const auto& l : m.links) CHECK(l.terms.empty());
    CHECK(std::count_if(m.notes.begin(), m.notes.end(), [](const std::string& n) {
            return contains(n,
                            "ignored (rigid-body dynamics; --urdf-friction loads it as joint "
                            "friction)");
          }) == 2);
  }
  SECTION("with it: B = damping, Coulomb +-friction (symmetric), each with a note") {
    o.urdf_friction = true;
    const Model m = symdyn::load_urdf_model_from_string(text, o);
    REQUIRE(m.links.size() == 2);
    REQUIRE(m.links[0].terms.viscous);
    CHECK(m.links[0].terms.viscous->text == "0.2");
    REQUIRE(m.links[0].terms.coulomb);
    CHECK((*m.links[0].terms.coulomb)[0].text == "0.7");
    CHECK((*m.links[0].terms.coulomb)[1].text == "-0.7");
    CHECK_FALSE(m.links[0].terms.armature);
    REQUIRE(m.links[1].terms.viscous);
    CHECK(m.links[1].terms.viscous->text == "0.05");
    CHECK_FALSE(m.links[1].terms.coulomb);
    CHECK(std::count(m.notes.begin(), m.notes.end(),
                     "line 12: joint 'j1': <dynamics damping=\"0.2\" friction=\"0.7\"> loaded as "
                     "viscous friction 0.2 and Coulomb friction +-0.7 (--urdf-friction)") == 1);
  }
  SECTION("with it, a negative damping is a located error") {
    o.urdf_friction = true;
    const std::string from = "damping=\"0.05\"";
    const std::string bad =
        std::string(text).replace(text.find(from), from.size(), "damping=\"-0.05\"");
    o.path = temp_dir() + "/negative_damping.urdf";
    std::ofstream(o.path) << bad;
    const InputError e = load_error(o);
    INFO(e.formatted());
    CHECK(e.loc().line == 25);  // the <axis> line of j2, where the <dynamics> element is
    CHECK(contains(e.what(), "joint 'j2'"));
    CHECK(contains(e.what(), "must be finite and not negative"));
  }
  SECTION("the Panda: 0.003 on each of its seven joints, no Coulomb term") {
    symdyn::LoadOptions p;
    p.path = urdf_file("panda.urdf");
    p.tip = "panda_link8";
    p.urdf_friction = true;
    const Model m = symdyn::load_model(p);
    int moving = 0;
    for (const auto& l : m.links) {
      if (l.joint == JointType::Fixed) continue;
      ++moving;
      REQUIRE(l.terms.viscous);
      CHECK(l.terms.viscous->text == "0.003");  // damping="0.003" in the file
      CHECK_FALSE(l.terms.coulomb);             // friction="0.0"
    }
    CHECK(moving == 7);
  }
  SECTION("a YAML model refuses the option") {
    symdyn::LoadOptions y;
    y.path = symdyn::test::test_data_dir() + "/good/minimal.yaml";
    y.urdf_friction = true;
    CHECK(contains(load_error(y).what(), "--urdf-friction apply to URDF models only"));
  }
}

// ---------------------------------------------------------------------------------------------
// Options, metadata and dispatch

TEST_CASE("URDF options: defaults, name, gravity, sha256, load_model dispatch", "[urdf][options]") {
  SECTION("defaults: the root as base, the whole tree, the robot's name as an identifier") {
    const Model m = load(urdf_file("double_pendulum_simple.urdf"));
    CHECK(m.name == "robot_2dof_planar");  // "2dof_planar" is not an identifier
    CHECK(m.dof() == 2);
    CHECK(m.gravity[0].text == "0");
    CHECK(m.gravity[1].text == "0");
    CHECK(m.gravity[2].text == "-9.81");
    CHECK(m.source_file == urdf_file("double_pendulum_simple.urdf"));
    CHECK(m.source_sha256 ==
          symdyn::sha256_hex(read_text(urdf_file("double_pendulum_simple.urdf"))));
    CHECK(m.links[0].parent == -1);
    CHECK(m.links[1].parent == 0);
  }
  SECTION("--name and --gravity") {
    symdyn::LoadOptions o;
    o.path = urdf_file("ur5.urdf");
    o.tip = "ee_link";
    o.name = "my_ur5";
    o.gravity = {0, -9.81, 0};
    const Model m = symdyn::load_model(o);
    CHECK(m.name == "my_ur5");
    CHECK(m.dof() == 6);
    CHECK(m.gravity[1].text == "-9.81");
    CHECK(m.gravity[2].text == "0");
  }
  SECTION("a bad --name or --gravity is refused") {
    symdyn::LoadOptions o;
    o.path = urdf_file("ur5.urdf");
    o.name = "2 bad";
    CHECK(contains(load_error(o).what(), "--name '2 bad'"));
    o.name = "";
    o.gravity = {0, -9.81};
    CHECK(contains(load_error(o).what(), "--gravity needs 3 values"));
  }
  SECTION("a YAML model still refuses the URDF-only options") {
    symdyn::LoadOptions o;
    o.path = std::string(SYMDYN_SOURCE_DIR) + "/robots/craig_2r.yaml";
    o.tip = "link2";
    CHECK(contains(load_error(o).what(), "URDF models only"));
  }
  SECTION("iiwa: revolute joints without <limit> load (urdfdom alone refuses the file)") {
    const Model m = load(urdf_file("kuka_iiwa14.urdf"));
    CHECK(m.dof() == 7);
    CHECK(m.name == "iiwa14");
  }
}

// ---------------------------------------------------------------------------------------------
// Bad input

TEST_CASE("bad URDF input: a clear error naming the element, at its line", "[urdf][errors]") {
  struct Bad {
    std::string file;
    std::string tip;
    std::string needle;  // text on the expected line
    int occurrence;
    std::vector<std::string> words;  // all must appear in the message
  };
  const std::vector<Bad> cases = {
      {"malformed.urdf", "", "</joint>", -1, {"malformed XML", "</joint>", "<link>", "line 12"}},
      {"missing_link.urdf",
       "",
       "<child link=\"l2\"/>",
       1,
       {"joint 'j2'", "'l2'", "not declared", "<link name=\"l2\"/>"}},
      {"zero_axis.urdf", "", "<axis xyz=\"0 0 0\"/>", 1, {"joint 'j2'", "axis", "nonzero"}},
      {"closed_loop.urdf",
       "",
       "<child link=\"l1\"/>",
       -1,
       {"link 'l1'", "'j1'", "'loop_joint'", "closed loop"}},
      {"cycle.urdf", "", "name=\"jb\"", 1, {"closed loop", "l1", "l2"}},
      {"negative_mass.urdf",
       "",
       "<mass value=\"-0.5\"/>",
       1,
       {"mass of link 'l2'", "-0.5", ">= 0"}},
      {"inertia_not_psd.urdf",
       "",
       "ixy=\"0.02\"",
       1,
       {"inertia of link 'l2'", "positive semi-definite", "negative"}},
      {"inertia_triangle.urdf",
       "",
       "izz=\"0.05\"",
       1,
       {"inertia of link 'l2'", "triangle inequality"}},
      {"mimic.urdf", "", "<mimic", 1, {"joint 'j3'", "mimic", "--tip l2"}},
      {"floating.urdf",
       "",
       "name=\"float_joint\"",
       1,
       {"joint 'float_joint'", "floating", "not support"}},
      {"all_fixed.urdf", "", "<link name=\"base\"/>", 1, {"no moving joints"}},
      {"two_roots.urdf", "", "name=\"orphan\"", 1, {"'orphan'", "no parent joint", "connected"}},
      {"unknown_type.urdf",
       "",
       "name=\"ball_joint\"",
       1,
       {"joint 'ball_joint'", "unknown type 'ball'"}},
      {"urdfdom_error.urdf", "", "<link name=\"l2\">", 1, {"urdfdom", "[l2]", "mass"}},
  };
  for (const Bad& b : cases) {
    DYNAMIC_SECTION(b.file) {
      symdyn::LoadOptions o;
      o.path = bad_file(b.file);
      o.tip = b.tip;
      const InputError e = load_error(o);
      INFO(e.formatted());
      CHECK(e.loc().file == o.path);
      CHECK(e.loc().line == line_of(o.path, b.needle, b.occurrence));
      CHECK(e.loc().col > 0);
      for (const auto& w : b.words) CHECK(contains(e.what(), w));
      CHECK(e.formatted().rfind(o.path + ":" + std::to_string(e.loc().line) + ":", 0) == 0);
    }
  }
  SECTION("an unknown --tip lists valid links") {
    symdyn::LoadOptions o;
    o.path = urdf_file("double_pendulum_simple.urdf");
    o.tip = "link4";
    const InputError e = load_error(o);
    INFO(e.formatted());
    CHECK(e.loc().file == o.path);
    CHECK(contains(e.what(), "unknown --tip link 'link4'"));
    CHECK(contains(e.what(), "base_link, link1, link2, link3"));
  }
  SECTION("an unknown --base") {
    symdyn::LoadOptions o;
    o.path = urdf_file("ur5.urdf");
    o.base = "base_lnk";
    const InputError e = load_error(o);
    CHECK(contains(e.what(), "unknown --base link 'base_lnk'"));
    CHECK(contains(e.what(), "did you mean 'base_link'?"));
  }
  SECTION("a tip that is not below the base") {
    symdyn::LoadOptions o;
    o.path = urdf_file("double_pendulum_simple.urdf");
    o.base = "link2";
    o.tip = "link1";
    const InputError e = load_error(o);
    INFO(e.formatted());
    CHECK(contains(e.what(), "not below the base 'link2'"));
    CHECK(e.loc().line == line_of(o.path, "<link\n    name=\"link1\""));  // the element's '<'
    CHECK(e.loc().col == 3);
  }
  SECTION(
      "the Panda's mimic finger joint is refused with a --tip suggestion, unless outside the "
      "chain") {
    symdyn::LoadOptions o;
    o.path = urdf_file("panda.urdf");
    const InputError e = load_error(o);
    INFO(e.formatted());
    CHECK(contains(e.what(), "panda_finger_joint2"));
    CHECK(contains(e.what(), "--tip panda_hand"));
    CHECK(e.loc().line == line_of(o.path, "<mimic joint=\"panda_finger_joint1\"/>"));
    CHECK(load(o.path, "", "panda_hand").dof() == 7);
    CHECK(load(o.path, "", "panda_leftfinger").dof() == 8);  // finger_joint1 is not a mimic
  }
  SECTION("a missing file") {
    symdyn::LoadOptions o;
    o.path = bad_file("does_not_exist.urdf");
    CHECK(contains(load_error(o).what(), "does not exist"));
  }
  SECTION("the CLI: exit 2, one FILE:LINE:COL error line, nothing written") {
    const std::string out = temp_dir() + "/cli_out";
    std::filesystem::remove_all(out);
    const std::string path = bad_file("zero_axis.urdf");
    const auto r = symdyn_test::run_process({SYMDYN_CLI, "generate", path, "--out", out});
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind(path + ":" + std::to_string(line_of(path, "<axis xyz=\"0 0 0\"/>")) + ":",
                      0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK((!std::filesystem::exists(out) || std::filesystem::is_empty(out)));
  }
}

// ---------------------------------------------------------------------------------------------
// Export

TEST_CASE("export_urdf: DH models round-trip through URDF with the same dynamics",
          "[urdf][export]") {
  // puma560 (standard DH) adds motor armature, which URDF cannot carry (the export says so in a
  // comment), and the "consensus" link 3 inertia that violates the triangle inequality (marked
  // with symdyn:allow_nonphysical_inertia); it is compared without armature.
  for (const std::string name : {"puma560_akb", "stanford_arm", "puma560"}) {
    DYNAMIC_SECTION(name) {
      const bool armature = name != "puma560";
      const Model yaml =
          symdyn::load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/robots/" + name + ".yaml");
      const std::string text = symdyn::export_urdf(yaml);
      CHECK(text == symdyn::export_urdf(yaml));  // deterministic
      CHECK(contains(text, "symdyn:allow_nonphysical_inertia") == !armature);
      CHECK(contains(text, "armature") == !armature);
      const std::string path = temp_dir() + "/" + name + ".urdf";
      {
        std::ofstream out(path, std::ios::binary);
        out << text;
      }
      const Model back = load(path);
      CHECK(back.name == yaml.name);
      REQUIRE(back.dof() == yaml.dof());
      CHECK(prismatic_joints(back) == prismatic_joints(yaml));
      const auto ta = symdyn::numeric_tree(yaml);
      const auto tb = symdyn::numeric_tree(back);
      // Independent check of the exported file: KDL reads it with urdfdom.
      const KdlOracle kdl = KdlOracle::from_urdf_chain(path, "base_link", "link6", kGravity);
      Worst same, vs_kdl;
      for (const State& s : random_states(prismatic_joints(yaml), 20, 11)) {
        const Dynamics a = runtime_dynamics(ta, s, armature), b = runtime_dynamics(tb, s, armature);
        same.add(b.tau, a.tau, "tau");
        same.add(b.M, a.M, "M");
        vs_kdl.add(kdl.tau(s.q, s.qd, s.qdd), a.tau, "tau");
      }
      INFO(same.where);
      CHECK(same.err <= kRel);
      INFO(vs_kdl.where);
      CHECK(vs_kdl.err <= kRel);
      std::filesystem::remove(path);
    }
  }
  SECTION("general rows: alpha and theta both nonzero, prismatic, a trailing fixed row with mass") {
    for (const std::string convention : {"modified", "standard"}) {
      INFO(convention);
      const std::string yaml_text =
          "name: general_rows\nconvention: " + convention +
          "\n"
          "gravity: [0.5, -1, -9.81]\n"
          "parameters: {l: 0.4}\n"
          "links:\n"
          "  - {name: a, joint: revolute, alpha: 0.3, a: 0.1, d: 0.2,\n"
          "     theta: 0.4, mass: 2, com: [0.1, 0.02, -0.03],\n"
          "     inertia: {ixx: 0.03, iyy: 0.02, izz: 0.04, ixy: 0.001}}\n"
          "  - {name: b, joint: prismatic, alpha: -2.5, a: l, d: 0.1,\n"
          "     theta: 1.2, mass: 1, com: [0, 0.1, 0.2],\n"
          "     inertia: {ixx: 0.01, iyy: 0.012, izz: 0.009, iyz: 0.001}}\n"
          "  - {name: c, joint: revolute, alpha: pi/2, a: 0, d: 0,\n"
          "     theta: -pi/2, mass: 0.5, com: [0.05, 0, 0],\n"
          "     inertia: {ixx: 0.002, iyy: 0.002, izz: 0.001}}\n"
          "  - {name: tool, joint: fixed, alpha: 0.7, a: 0.1, d: 0.05,\n"
          "     theta: 0.2, mass: 0.3, com: [0, 0, 0.02],\n"
          "     inertia: {ixx: 0.0004, iyy: 0.0004, izz: 0.0002}}\n";
      const Model yaml = symdyn::load_yaml_model_from_string(yaml_text, "general_rows.yaml");
      const std::string path = temp_dir() + "/general_rows_" + convention + ".urdf";
      {
        std::ofstream out(path, std::ios::binary);
        out << symdyn::export_urdf(yaml);
      }
      const Model back = load(path, "", "", {0.5, -1, -9.81});
      REQUIRE(back.dof() == 3);
      const auto ta = symdyn::numeric_tree(yaml);
      const auto tb = symdyn::numeric_tree(back);
      Worst same;
      for (const State& s : random_states(prismatic_joints(yaml), 20, 12)) {
        const Dynamics a = runtime_dynamics(ta, s), b = runtime_dynamics(tb, s);
        same.add(b.tau, a.tau, "tau");
        same.add(b.M, a.M, "M");
      }
      INFO(same.where);
      CHECK(same.err <= kRel);
      std::filesystem::remove(path);
    }
  }
  SECTION("symbolic parameters or a URDF model cannot be exported") {
    const Model craig =
        symdyn::load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/robots/craig_2r.yaml");
    CHECK_THROWS_AS(symdyn::export_urdf(craig), InputError);
    CHECK_THROWS_AS(symdyn::export_urdf(load(urdf_file("acrobot.urdf"))), InputError);
  }
}
