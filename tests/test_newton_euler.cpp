// symdyn's Newton-Euler (the numeric runtime RNEA and the symbolic Terms) against the independent
// KDL oracle, for every bundled robot.
//
// The KDL chains are built from the model files' DH rows by tests/support/model_to_dh.hpp, which
// evaluates the YAML fields directly and does not use symdyn's kinematics (build_tree), so the
// frame placement, COM/inertia transforms and the recursion on the KDL side are all KDL's own.
// Armature (G^2 Jm of the PUMA's motor blocks) is given to KDL as Joint::inertia. Friction is not
// part of tau in symdyn nor in KDL.
//
// Tolerance: |ours - kdl| <= 1e-9 * max(1, |kdl|) for every entry (KDL and symdyn both work in
// double precision; the observed differences are ~1e-14).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "support/kdl_oracle.hpp"
#include "support/model_to_dh.hpp"
#include "symdyn/codegen.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/regroup.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/yaml_loader.hpp"

using symdyn::test::KdlOracle;
using symdyn::test::ParameterValues;
using Vec = std::vector<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-9;

// Values for the symbolic parameters of craig_2r.yaml and lecture_2link.yaml (ignored by the others).
const ParameterValues kValues = {{"m1", 1.5}, {"m2", 0.8}, {"l1", 0.7}, {"l2", 0.45}, {"g", 9.81}};

// The bundled robots, and two test models whose DH angles have no closed-form cosine (0.3, 1.5708,
// -72.5 degrees, a prismatic joint's constant theta 0.4), in both DH conventions.
const std::vector<std::string> kRobots = {"craig_2r",     "lecture_2link",          "puma560",
                                          "puma560_akb",  "stanford_arm",           "good/general_angles",
                                          "good/general_angles_std"};

// robots/NAME.yaml, or tests/data/NAME.yaml for a name with a folder.
std::string model_path(const std::string& name) {
  return name.find('/') == std::string::npos
             ? std::string(SYMDYN_SOURCE_DIR) + "/robots/" + name + ".yaml"
             : std::string(SYMDYN_SOURCE_DIR) + "/tests/data/" + name + ".yaml";
}

struct Robot {
  std::string name;
  symdyn::Model model;
  symdyn::SymbolTable sym;
  symdyn::rt::Tree<double> tree;  // numeric runtime tree
  KdlOracle kdl;
  std::vector<bool> prismatic;
  std::unique_ptr<symdyn::Terms> terms;  // computed on first use

  explicit Robot(const std::string& n)
      : name(n),
        model(symdyn::load_yaml_model(model_path(n))),
        sym(model),
        tree(symdyn::numeric_tree(model, kValues)),
        kdl(symdyn::test::oracle_from_model(model, kValues)) {
    for (const auto& l : model.links)
      if (l.joint != symdyn::JointType::Fixed) prismatic.push_back(l.joint == symdyn::JointType::Prismatic);
  }
  int dof() const { return static_cast<int>(prismatic.size()); }
  const symdyn::Terms& symbolic() {
    if (!terms) terms = std::make_unique<symdyn::Terms>(symdyn::compute_terms(symdyn::build_tree(model, sym), sym));
    return *terms;
  }
};

Robot& robot(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Robot>> cache;
  auto& r = cache[name];
  if (!r) r = std::make_unique<Robot>(name);
  return *r;
}

struct State {
  Vec q, qd, qdd;
};

// q in [-pi, pi] (revolute) or [0.1, 0.8] (prismatic), qd and qdd in [-2, 2]; fixed seed.
std::vector<State> random_states(const Robot& r, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), stroke(0.1, 0.8), rate(-2.0, 2.0);
  std::vector<State> out;
  for (int k = 0; k < count; ++k) {
    State s;
    for (int i = 0; i < r.dof(); ++i) {
      s.q.push_back(r.prismatic[i] ? stroke(gen) : angle(gen));
      s.qd.push_back(rate(gen));
      s.qdd.push_back(rate(gen));
    }
    out.push_back(s);
  }
  return out;
}

std::string show(const Vec& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  return os.str() + "]";
}

// Largest |ours_i - kdl_i| / max(1, |kdl_i|); one CHECK per vector, with the worst entry in the message.
void check_vs_kdl(const Vec& ours, const Vec& kdl, const std::string& what, const State& s) {
  INFO(what << " at q = " << show(s.q) << ", qd = " << show(s.qd) << ", qdd = " << show(s.qdd));
  REQUIRE(ours.size() == kdl.size());
  double worst = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const double e = std::abs(ours[i] - kdl[i]) / std::max(1.0, std::abs(kdl[i]));
    if (e > worst) worst = e, at = i;
  }
  INFO("worst entry " << at << ": ours " << ours[at] << ", KDL " << kdl[at] << ", relative error " << worst);
  CHECK(worst <= kRel);
}

Vec runtime_tau(const Robot& r, const Vec& q, const Vec& qd, const Vec& qdd, bool gravity = true) {
  Vec tau(r.dof());
  symdyn::rt::NewtonEulerOptions opt;
  opt.gravity = gravity;
  symdyn::rt::rnea(r.tree, q.data(), qd.data(), qdd.data(), tau.data(), opt);
  return tau;
}

// M from the runtime: column j = RNEA(q, 0, e_j) without gravity (armature included). Row-major.
Vec runtime_M(const Robot& r, const Vec& q) {
  const int n = r.dof();
  Vec M(n * n);
  const Vec zero(n, 0.0);
  for (int j = 0; j < n; ++j) {
    Vec e(n, 0.0);
    e[j] = 1.0;
    const Vec col = runtime_tau(r, q, zero, e, false);
    for (int i = 0; i < n; ++i) M[i * n + j] = col[i];
  }
  return M;
}

}  // namespace

TEST_CASE("model_to_dh reads the DH rows of the model files") {
  SECTION("lecture_2link: the massless tool row is skipped") {
    const auto rows = symdyn::test::model_to_dh(robot("lecture_2link").model, kValues);
    REQUIRE(rows.size() == 2);
    CHECK(rows[1].alpha == Approx(kPi / 2).epsilon(1e-15));
    CHECK(rows[1].a == 0.7);
    CHECK(rows[1].mass == 0.8);
    CHECK(rows[1].com[0] == 0.45);
  }
  SECTION("puma560: motor inertia becomes the armature G^2 Jm") {
    const auto rows = symdyn::test::model_to_dh(robot("puma560").model);
    REQUIRE(rows.size() == 6);
    CHECK(rows[0].armature == Approx(62.6111 * 62.6111 * 200e-6).epsilon(1e-14));
    CHECK(rows[2].I[1] == 0.086);
  }
  SECTION("stanford_arm: joint 3 is prismatic with theta = -pi/2") {
    const auto rows = symdyn::test::model_to_dh(robot("stanford_arm").model);
    REQUIRE(rows.size() == 6);
    CHECK_FALSE(rows[2].revolute);
    CHECK(rows[2].theta == Approx(-kPi / 2).epsilon(1e-15));
  }
  SECTION("a symbolic parameter without a value is an error") {
    CHECK_THROWS_WITH(symdyn::test::model_to_dh(robot("craig_2r").model, {{"m1", 1.0}}),
                      Catch::Contains("has no numeric value"));
  }
  SECTION("a fixed row with mass is rejected") {
    auto model = robot("lecture_2link").model;
    model.links[2].mass = symdyn::Expr("1");
    CHECK_THROWS_WITH(symdyn::test::model_to_dh(model, kValues), Catch::Contains("has mass or inertia"));
  }
}

TEST_CASE("runtime RNEA equals KDL: tau, M, C(q,qd) qd and G at 100 random states") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      Robot& r = robot(name);
      REQUIRE(r.kdl.dof() == r.dof());
      REQUIRE(r.tree.dof() == r.dof());
      const int n = r.dof();
      const Vec zero(n, 0.0);
      for (const State& s : random_states(r, 100, 20240611u)) {
        check_vs_kdl(runtime_tau(r, s.q, s.qd, s.qdd), r.kdl.tau(s.q, s.qd, s.qdd), name + " tau", s);
        check_vs_kdl(runtime_M(r, s.q), r.kdl.M(s.q), name + " M", s);
        check_vs_kdl(runtime_tau(r, s.q, s.qd, zero, false), r.kdl.Cqd(s.q, s.qd), name + " C(q,qd) qd", s);
        check_vs_kdl(runtime_tau(r, s.q, zero, zero), r.kdl.G(s.q), name + " G", s);
      }
    }
  }
}

TEST_CASE("symbolic Terms evaluated numerically equal KDL: tau, M, G, V at 10 random states") {
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      Robot& r = robot(name);
      const symdyn::Terms& t = r.symbolic();
      REQUIRE(t.n == r.dof());
      for (const State& s : random_states(r, 10, 777u)) {
        const GiNaC::exmap at = symdyn::test::state_substitution(r.model, r.sym, s.q, s.qd, s.qdd, kValues);
        check_vs_kdl(symdyn::test::evaluate(t.tau, at), r.kdl.tau(s.q, s.qd, s.qdd), name + " symbolic tau", s);
        check_vs_kdl(symdyn::test::evaluate(t.M, at), r.kdl.M(s.q), name + " symbolic M", s);
        check_vs_kdl(symdyn::test::evaluate(t.G, at), r.kdl.G(s.q), name + " symbolic G", s);
        check_vs_kdl(symdyn::test::evaluate(t.V, at), r.kdl.Cqd(s.q, s.qd), name + " symbolic V", s);
      }
    }
  }
}

TEST_CASE("consistency (symdyn vs symdyn): symbolic tau equals the runtime RNEA") {
  // Not an independent check (both are symdyn); it localises a disagreement with KDL to one of the
  // two paths.
  for (const std::string& name : kRobots) {
    DYNAMIC_SECTION(name) {
      Robot& r = robot(name);
      const symdyn::Terms& t = r.symbolic();
      for (const State& s : random_states(r, 5, 4242u)) {
        const GiNaC::exmap at = symdyn::test::state_substitution(r.model, r.sym, s.q, s.qd, s.qdd, kValues);
        check_vs_kdl(symdyn::test::evaluate(t.tau, at), runtime_tau(r, s.q, s.qd, s.qdd),
                     name + " symbolic tau vs runtime", s);
      }
    }
  }
}

TEST_CASE("DH angles without a closed-form cosine are exact points of the unit circle") {
  // alpha 0.3, 1.5708, -72.5 degrees and pi/6, a prismatic joint's theta 0.4 (the models'
  // numerics against KDL are in the tests above). Each constant rotation is exactly orthogonal,
  // so cos^2 + sin^2 = 1 cancels what it should, and the equations hold numbers, not cos(0.3).
  for (const std::string name : {"good/general_angles", "good/general_angles_std"}) {
    DYNAMIC_SECTION(name) {
      Robot& r = robot(name);
      const symdyn::SymTree tree = symdyn::build_tree(r.model, r.sym);
      REQUIRE(tree.bodies.size() == 5);
      for (size_t b = 0; b < tree.bodies.size(); ++b) {
        const auto& R = tree.bodies[b].R0;
        INFO("body " << b);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            CHECK(GiNaC::is_a<GiNaC::numeric>(R[3 * i + j]));
            GiNaC::ex dot = 0;
            for (int k = 0; k < 3; ++k) dot += R[3 * k + i] * R[3 * k + j];
            CHECK(dot.expand().is_equal(GiNaC::ex(i == j ? 1 : 0)));
          }
      }
      // Within 1e-18 of the rotations computed with the long double cos and sin of the table's
      // values (the exact entries taken to long double as a double and its remainder).
      const long double pi = 3.141592653589793238462643383279502884L;
      const std::vector<long double> alpha = {0, 0.3L, 1.5708L, -72.5L * pi / 180, pi / 6};
      const bool modified = r.model.convention == symdyn::Convention::Modified;
      for (size_t b = 1; b < tree.bodies.size(); ++b) {
        // Body b's R0 is Rx(alpha) of row b in modified DH (Craig's alpha_{i-1}) and of row b - 1
        // in standard DH (the parent's frame carries it), times Rz(0.4) for the prismatic row 3.
        const long double a = alpha[modified ? b : b - 1], th = b == 3 ? 0.4L : 0;
        const long double ca = std::cos(a), sa = std::sin(a), ct = std::cos(th), st = std::sin(th);
        const long double want[9] = {ct, -st, 0, ca * st, ca * ct, -sa, sa * st, sa * ct, ca};
        for (int k = 0; k < 9; ++k) {
          INFO("body " << b << " entry " << k);
          const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(tree.bodies[b].R0[k]);
          const double hi = x.to_double();
          const long double got = static_cast<long double>(hi) + (x - hi).to_double();
          CHECK(std::fabs(got - want[k]) <= 1e-18L);
        }
      }
      const symdyn::Terms& t = r.symbolic();
      for (const GiNaC::ex& e : t.tau) {
        CHECK_FALSE(e.has(GiNaC::cos(GiNaC::wild())));
        CHECK_FALSE(e.has(GiNaC::sin(GiNaC::wild())));
      }
      // inspect's JSON keeps GiNaC's exact cos(3/10), sin(3/10) (TreeOptions::unit_circle).
      symdyn::TreeOptions exact;
      exact.unit_circle = false;
      const symdyn::SymTree kept = symdyn::build_tree(r.model, r.sym, exact);
      const GiNaC::ex alpha2 = GiNaC::numeric(3, 10);
      const auto& R2 = kept.bodies[modified ? 1 : 2].R0;
      CHECK(R2[4].is_equal(GiNaC::cos(alpha2)));
      CHECK(R2[7].is_equal(GiNaC::sin(alpha2)));
    }
  }
}

TEST_CASE("the comparison can fail: a wrong mass is detected by KDL") {
  Robot& r = robot("puma560");
  auto model = r.model;
  model.links[2].mass = symdyn::Expr("4.9");  // 4.8 in the file
  const KdlOracle wrong = symdyn::test::oracle_from_model(model);
  const State s = random_states(r, 1, 99u).front();
  const Vec ours = runtime_tau(r, s.q, s.qd, s.qdd), kdl = wrong.tau(s.q, s.qd, s.qdd);
  double worst = 0;
  for (int i = 0; i < r.dof(); ++i) worst = std::max(worst, std::abs(ours[i] - kdl[i]) / std::max(1.0, std::abs(kdl[i])));
  CHECK(worst > 1e-3);
}

// ---------------------------------------------------------------------------------------------
// Fixed rows inside the chain: symdyn lumps a fixed link into the body it hangs from (masses add,
// COM is the weighted mean, inertias by rotation and the parallel-axis theorem). KDL does the same
// with a Joint::Fixed segment, so a hand-built KDL chain (segments typed in here, not converted from
// the model) is an independent check of the lumping. The fixed row has a rotated frame, an offset
// COM and products of inertia, and it is followed by a moving row.
namespace {

const char* const kFixedModified = R"(
name: fixed_modified
convention: modified
gravity: [0.5, -1.5, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: 0.3
    a: 0.1
    d: 0.2
    theta: 0.25
    mass: 1.2
    com: [0.1, 0.05, -0.02]
    inertia: {ixx: 0.02, iyy: 0.03, izz: 0.025, ixy: 0.001, ixz: -0.002, iyz: 0.0015}
  - name: bracket
    joint: fixed
    alpha: pi/2
    a: 0.35
    d: 0.12
    theta: 0.6
    mass: 0.7
    com: [0.04, -0.03, 0.06]
    inertia: {ixx: 0.01, iyy: 0.012, izz: 0.008, ixy: -0.0005, ixz: 0.0007, iyz: 0.0003}
  - name: link3
    joint: revolute
    alpha: -pi/3
    a: 0.25
    d: 0.05
    theta: -0.4
    mass: 0.9
    com: [0.2, 0.01, 0.03]
    inertia: {ixx: 0.015, iyy: 0.02, izz: 0.01, ixy: 0.0004, ixz: 0.0002, iyz: -0.0006}
  - name: link4
    joint: prismatic
    alpha: pi/2
    a: 0.05
    d: 0.1
    theta: 0.3
    mass: 0.4
    com: [0.0, 0.02, -0.1]
    inertia: {ixx: 0.004, iyy: 0.004, izz: 0.001}
)";

struct Row {
  bool fixed = false, revolute = true;
  double alpha, a, d, theta, m;
  KDL::Vector c;
  KDL::RotationalInertia I;
};

std::vector<Row> fixed_rows(bool first_prismatic) {
  return {{false, !first_prismatic, 0.3, 0.1, 0.2, 0.25, 1.2, KDL::Vector(0.1, 0.05, -0.02),
           KDL::RotationalInertia(0.02, 0.03, 0.025, 0.001, -0.002, 0.0015)},
          {true, false, kPi / 2, 0.35, 0.12, 0.6, 0.7, KDL::Vector(0.04, -0.03, 0.06),
           KDL::RotationalInertia(0.01, 0.012, 0.008, -0.0005, 0.0007, 0.0003)},
          {false, true, -kPi / 3, 0.25, 0.05, -0.4, 0.9, KDL::Vector(0.2, 0.01, 0.03),
           KDL::RotationalInertia(0.015, 0.02, 0.01, 0.0004, 0.0002, -0.0006)},
          {false, false, kPi / 2, 0.05, 0.1, 0.3, 0.4, KDL::Vector(0.0, 0.02, -0.1),
           KDL::RotationalInertia(0.004, 0.004, 0.001, 0, 0, 0)}};
}

// The same table as a KDL chain with a Fixed segment; the standard layout uses Frame::DH.
KDL::Chain fixed_chain(bool standard, bool first_prismatic) {
  KDL::Chain chain;
  int k = 0;
  for (const Row& r : fixed_rows(first_prismatic)) {
    const std::string id = std::to_string(++k);
    const KDL::RigidBodyInertia I(r.m, r.c, r.I);
    const KDL::Joint joint = r.fixed ? KDL::Joint("j" + id, KDL::Joint::Fixed)
                                     : KDL::Joint("j" + id, r.revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    if (standard) {
      chain.addSegment(KDL::Segment("l" + id, joint, KDL::Frame::DH(r.a, r.alpha, r.d, r.theta), I));
    } else if (r.fixed) {
      const KDL::Frame f = KDL::Frame(KDL::Rotation::RotX(r.alpha), KDL::Vector(r.a, 0, 0)) *
                           KDL::Frame(KDL::Rotation::RotZ(r.theta), KDL::Vector(0, 0, r.d));
      chain.addSegment(KDL::Segment("l" + id, joint, f, I));
    } else {
      chain.addSegment(KDL::Segment("p" + id, KDL::Joint("f" + id, KDL::Joint::Fixed),
                                    KDL::Frame(KDL::Rotation::RotX(r.alpha), KDL::Vector(r.a, 0, 0))));
      chain.addSegment(
          KDL::Segment("l" + id, joint, KDL::Frame(KDL::Rotation::RotZ(r.theta), KDL::Vector(0, 0, r.d)), I));
    }
  }
  return chain;
}

}  // namespace

TEST_CASE("fixed rows inside the chain are lumped like KDL's fixed segments") {
  // Also exercises nonzero theta offsets of revolute joints and a prismatic first joint.
  for (const bool standard : {false, true})
    for (const bool first_prismatic : {false, true}) {
      DYNAMIC_SECTION((standard ? "standard DH" : "modified DH") << (first_prismatic ? ", prismatic joint 1" : "")) {
        std::string text = kFixedModified;
        if (standard) text.replace(text.find("convention: modified"), 20, "convention: standard");
        if (first_prismatic) text.replace(text.find("joint: revolute"), 15, "joint: prismatic");
        const symdyn::Model model = symdyn::load_yaml_model_from_string(text, "fixed_rows.yaml");
        REQUIRE(model.dof() == 3);
        const symdyn::SymbolTable sym(model);
        const symdyn::Terms terms = symdyn::compute_terms(symdyn::build_tree(model, sym), sym);
        const symdyn::rt::Tree<double> tree = symdyn::numeric_tree(model);
        const KdlOracle kdl = KdlOracle::from_chain(fixed_chain(standard, first_prismatic), {0.5, -1.5, -9.81});
        REQUIRE(kdl.dof() == 3);
        std::mt19937 gen(8u);
        std::uniform_real_distribution<double> angle(-kPi, kPi), stroke(0.1, 0.8), rate(-2.0, 2.0);
        for (int k = 0; k < 50; ++k) {
          State s;
          s.q = {first_prismatic ? stroke(gen) : angle(gen), angle(gen), stroke(gen)};
          s.qd = {rate(gen), rate(gen), rate(gen)};
          s.qdd = {rate(gen), rate(gen), rate(gen)};
          Vec tau(3);
          symdyn::rt::rnea(tree, s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
          const Vec want = kdl.tau(s.q, s.qd, s.qdd);
          check_vs_kdl(tau, want, "runtime tau, fixed row", s);
          if (k < 5) {
            const GiNaC::exmap at = symdyn::test::state_substitution(model, sym, s.q, s.qd, s.qdd);
            check_vs_kdl(symdyn::test::evaluate(terms.tau, at), want, "symbolic tau, fixed row", s);
            check_vs_kdl(symdyn::test::evaluate(terms.M, at), kdl.M(s.q), "symbolic M, fixed row", s);
          }
        }
      }
    }
}

// Angle sums (rt::AngleSums, Craig's c23): for a run of parallel revolute joints, omega and
// omega_dot taken straight from the run's first parent with cos and sin of the angle sum give the
// same torques as the joint-by-joint iteration. The runs are written down by hand here: joints
// 2-3 of the modified-DH PUMA (alpha_2 = 0), joints 1-2-3 of a planar 3R arm followed by a
// joint that is not parallel, and joints 3-4-5 of a 6R arm (a run whose first joint's parent is
// not the root); the generator finds the same runs (the test after it). Inward, moments across
// the axis go by the sum's rotation too.
namespace {

const char* const kPlanar3R = R"(
name: planar3r
convention: modified
gravity: [0, -9.81, 0]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0, mass: 1.1, com: [0.2, 0.01, 0],
     inertia: {ixx: 0.01, iyy: 0.02, izz: 0.03, ixy: 0.001}}
  - {name: l2, joint: revolute, alpha: 0, a: 0.4, d: 0, mass: 0.9, com: [0.15, 0, 0.02],
     inertia: {ixx: 0.01, iyy: 0.015, izz: 0.02, iyz: -0.002}}
  - {name: l3, joint: revolute, alpha: 0, a: 0.3, d: 0.05, theta: 0.3, mass: 0.5,
     com: [0.1, 0.02, 0], inertia: {ixx: 0.004, iyy: 0.005, izz: 0.006}}
  - {name: l4, joint: revolute, alpha: pi/2, a: 0.2, d: 0, mass: 0.3, com: [0, 0, 0.05],
     inertia: {ixx: 0.002, iyy: 0.002, izz: 0.001}}
)";

// A run in the middle of the chain: joints 3-4-5 are parallel (alpha = 0) and follow joint 2,
// which is not the root, so the moment across the run's axis reaches joint 2 through the sum's
// rotation and every component of it is read there (tau_2 and, rotated on, tau_1); joint 6 hangs
// off the run's end.
const char* const kMiddleRun = R"(
name: middle_run
convention: modified
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0.3, mass: 2.0, com: [0.01, 0.02, -0.05],
     inertia: {ixx: 0.05, iyy: 0.04, izz: 0.03, ixy: 0.002, ixz: -0.001, iyz: 0.003}}
  - {name: l2, joint: revolute, alpha: -pi/2, a: 0.05, d: 0.1, mass: 1.5, com: [0.1, 0.03, 0.02],
     inertia: {ixx: 0.02, iyy: 0.03, izz: 0.025, ixy: -0.001, ixz: 0.002, iyz: 0.001}}
  - {name: l3, joint: revolute, alpha: pi/2, a: 0.02, d: 0.15, mass: 1.2, com: [0.12, -0.01, 0.03],
     inertia: {ixx: 0.015, iyy: 0.02, izz: 0.018, ixy: 0.001, ixz: -0.002, iyz: 0.0005}}
  - {name: l4, joint: revolute, alpha: 0, a: 0.3, d: -0.04, theta: 0.2, mass: 0.8,
     com: [0.1, 0.02, -0.01], inertia: {ixx: 0.008, iyy: 0.01, izz: 0.012, ixy: 0.0007, iyz: -0.001}}
  - {name: l5, joint: revolute, alpha: 0, a: 0.25, d: 0.03, mass: 0.6, com: [0.08, -0.02, 0.01],
     inertia: {ixx: 0.005, iyy: 0.006, izz: 0.007, ixz: 0.0004}}
  - {name: l6, joint: revolute, alpha: -pi/2, a: 0.05, d: 0.1, mass: 0.3, com: [0.01, 0.02, 0.04],
     inertia: {ixx: 0.002, iyy: 0.0025, izz: 0.001, ixy: 0.0002}}
)";

void check_angle_sums(const symdyn::rt::Tree<double>& tree, const std::vector<int>& top) {
  namespace rt = symdyn::rt;
  const int n = tree.dof();
  std::mt19937 gen(99);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    Vec q(n), qd(n), qdd(n), plain(n), summed(n);
    for (int i = 0; i < n; ++i) q[i] = u(gen), qd[i] = u(gen), qdd[i] = u(gen);
    std::vector<rt::JointPosition<double>> pos(n);
    for (int i = 0; i < n; ++i) pos[i] = rt::joint_position(tree.bodies[i], q[i]);
    rt::AngleSums<double> sums;
    sums.top = top;
    sums.pos.resize(n);
    for (int i = 0; i < n; ++i) {
      if (top[i] == i) continue;
      double angle = 0;
      for (int j = i; j != tree.bodies[top[i]].parent; j = tree.bodies[j].parent)
        angle += tree.bodies[j].offset + q[j];
      sums.pos[i].c = std::cos(angle);
      sums.pos[i].s = std::sin(angle);
    }
    for (bool first_moments : {false, true}) {
      rt::NewtonEulerOptions opt;
      opt.first_moments = first_moments;
      rt::newton_euler(tree, pos.data(), qd.data(), qdd.data(), plain.data(), rt::IdentityBind{}, opt);
      rt::newton_euler(tree, pos.data(), qd.data(), qdd.data(), summed.data(), rt::IdentityBind{},
                       opt, static_cast<std::vector<rt::LinkQuantities<double>>*>(nullptr), &sums);
      for (int i = 0; i < n; ++i)
        worst = std::max(worst, std::fabs(plain[i] - summed[i]) / (1 + std::fabs(plain[i])));
    }
  }
  CHECK(worst < 1e-12);
}

}  // namespace

TEST_CASE("angle sums for parallel joints give the same torques (PUMA joints 2-3, planar 3R)") {
  SECTION("PUMA 560, modified DH") {
    const auto& r = robot("puma560_akb");
    check_angle_sums(r.tree, {0, 1, 1, 3, 4, 5});
  }
  SECTION("planar 3R and a fourth joint") {
    const auto model = symdyn::load_yaml_model_from_string(kPlanar3R, "planar3r.yaml");
    check_angle_sums(symdyn::numeric_tree(model), {0, 0, 0, 3});
  }
  SECTION("a run after a non-root joint, with a joint after it") {
    const auto model = symdyn::load_yaml_model_from_string(kMiddleRun, "middle_run.yaml");
    check_angle_sums(symdyn::numeric_tree(model), {0, 1, 2, 2, 2, 5});
  }
  SECTION("the check can fail: a wrong run is detected") {
    const auto model = symdyn::load_yaml_model_from_string(kPlanar3R, "planar3r.yaml");
    const auto tree = symdyn::numeric_tree(model);
    // Joint 4 is not parallel to joint 3: treating it as part of the run changes the torques.
    std::vector<double> q = {0.3, -0.7, 1.1, 0.4}, qd = {0.5, -1, 0.8, 1.2}, qdd = {1, 0.2, -0.4, 0.6};
    std::vector<symdyn::rt::JointPosition<double>> pos(4);
    for (int i = 0; i < 4; ++i) pos[i] = symdyn::rt::joint_position(tree.bodies[i], q[i]);
    symdyn::rt::AngleSums<double> sums;
    sums.top = {0, 1, 2, 2};
    sums.pos.resize(4);
    sums.pos[3].c = std::cos(q[2] + 0.3 + q[3]);
    sums.pos[3].s = std::sin(q[2] + 0.3 + q[3]);
    Vec plain(4), wrong(4);
    symdyn::rt::newton_euler(tree, pos.data(), qd.data(), qdd.data(), plain.data(),
                             symdyn::rt::IdentityBind{});
    symdyn::rt::newton_euler(tree, pos.data(), qd.data(), qdd.data(), wrong.data(),
                             symdyn::rt::IdentityBind{}, {},
                             static_cast<std::vector<symdyn::rt::LinkQuantities<double>>*>(nullptr),
                             &sums);
    double diff = 0;
    for (int i = 0; i < 4; ++i) diff = std::max(diff, std::fabs(plain[i] - wrong[i]));
    CHECK(diff > 1e-3);
  }
}

TEST_CASE("the generator finds the runs of parallel joints and uses c23 where it is cheaper") {
  using Runs = std::vector<std::vector<int>>;
  auto runs = [](const symdyn::Model& model) {
    const symdyn::SymbolTable sym(model);
    return symdyn::generate_model(model, sym, symdyn::build_tree(model, sym), "");
  };
  const auto planar = runs(symdyn::load_yaml_model_from_string(kPlanar3R, "planar3r.yaml"));
  CHECK(planar.sums.joints == Runs{{0, 1}, {0, 1, 2}});
  CHECK(planar.sums.label[2] == "123");
  const auto puma = runs(robot("puma560_akb").model);
  CHECK(puma.sums.joints == Runs{{1, 2}});
  // Each function keeps the cheaper of its plain and angle-sum forms; for the PUMA some of them
  // (tau, V and forward dynamics, at this writing) take c23 = cos(q_2 + q_3), and only that sum.
  int with_sums = 0;
  for (const auto& f : puma.functions) {
    if (f.sum_cos.empty() && f.sum_sin.empty()) continue;
    ++with_sums;
    CHECK(f.sum_cos == std::vector<int>{2});
    CHECK(f.sum_sin == std::vector<int>{2});
  }
  CHECK(with_sums > 0);
  CHECK(runs(robot("stanford_arm").model).sums.joints.empty());  // no parallel neighbours
}

// At the default level, V, the Coriolis matrices, Craig's C and the forward dynamics take the
// angle-sum choice of tau when tau's won by more than 2%, and are optimized once instead of twice
// (codegen.cpp). Built alone (no tau to follow), a function still tries both forms: both ways it
// takes the same form, and its operations agree within the 2% that the shared builder's
// statement order can move them.
TEST_CASE("the functions of the velocity products follow tau's angle-sum choice") {
  const auto& puma = robot("puma560_akb");
  auto generate = [&](std::vector<std::string> functions, symdyn::OptimizeStats& stats) {
    symdyn::GenerateOptions options;
    options.functions = std::move(functions);
    options.stats = &stats;
    const symdyn::SymbolTable sym(puma.model);
    return symdyn::generate_model(puma.model, sym, symdyn::build_tree(puma.model, sym), "", options);
  };
  symdyn::OptimizeStats tau_only;
  const auto t = generate({"inverse_dynamics"}, tau_only);
  REQUIRE(!t.functions.front().sum_cos.empty());  // tau takes c23 ...
  for (const char* name : {"coriolis_matrix", "craig_coriolis", "forward_dynamics"}) {
    INFO(name);
    symdyn::OptimizeStats with_tau, by_itself;
    const auto g = generate({"inverse_dynamics", name}, with_tau);
    const auto a = generate({name}, by_itself);
    const auto& followed = g.functions.back();
    const auto& own = a.functions.back();
    REQUIRE(followed.name == name);
    REQUIRE(own.name == name);
    // ... so does the function, once (one variant: fewer optimizer runs than on its own) ...
    CHECK(followed.sum_cos == own.sum_cos);
    CHECK(!followed.sum_cos.empty());
    CHECK(with_tau.variants - tau_only.variants < by_itself.variants);
    // ... at the operations of its own choice.
    const int ops_followed = followed.ops.mul + followed.ops.add + followed.ops.div;
    const int ops_own = own.ops.mul + own.ops.add + own.ops.div;
    CHECK(std::abs(ops_followed - ops_own) * 50 <= ops_own);
  }
}

// The generator's programs (after the optimizer) evaluated with GiNaC at random states, against
// the numeric RNEA, for the arm with a run in the middle: its functions that take the angle sums
// exercise the moments that cross the run by the sum's rotation.
TEST_CASE("generated programs with a run after a non-root joint equal the RNEA") {
  namespace rt = symdyn::rt;
  const auto model = symdyn::load_yaml_model_from_string(kMiddleRun, "middle_run.yaml");
  const symdyn::SymbolTable sym(model);
  const auto g = symdyn::generate_model(model, sym, symdyn::build_tree(model, sym), "");
  CHECK(g.sums.joints == std::vector<std::vector<int>>{{2, 3}, {2, 3, 4}});
  const auto tree = symdyn::numeric_tree(model);
  const int n = tree.dof();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int with_sums = 0;
  for (const char* name : {"inverse_dynamics", "gravity", "coriolis_centrifugal"}) {
    const auto f = std::find_if(g.functions.begin(), g.functions.end(),
                                [&](const symdyn::GeneratedFunction& x) { return x.name == name; });
    REQUIRE(f != g.functions.end());
    if (!f->sum_cos.empty() || !f->sum_sin.empty()) ++with_sums;
    double worst = 0;
    for (int k = 0; k < 5; ++k) {
      std::vector<double> q(n), qd(n), qdd(n), ref(n);
      for (int i = 0; i < n; ++i) q[i] = u(gen), qd[i] = u(gen), qdd[i] = u(gen);
      const std::string which = name;
      if (which != "inverse_dynamics") std::fill(qdd.begin(), qdd.end(), 0.0);
      if (which == "gravity") std::fill(qd.begin(), qd.end(), 0.0);
      rt::rnea(tree, q.data(), qd.data(), qdd.data(), ref.data());
      if (which == "coriolis_centrifugal") {  // V = tau(q, qd, 0) - G(q)
        std::vector<double> zero(n, 0.0), grav(n);
        rt::rnea(tree, q.data(), zero.data(), zero.data(), grav.data());
        for (int i = 0; i < n; ++i) ref[i] -= grav[i];
      }
      GiNaC::exmap values;
      for (int i = 0; i < n; ++i) {
        const double angle = tree.bodies[i].offset + q[i];
        values[sym.c(i)] = std::cos(angle);
        values[sym.s(i)] = std::sin(angle);
        values[sym.q(i)] = q[i];
        values[sym.qd(i)] = qd[i];
        values[sym.qdd(i)] = qdd[i];
        if (g.sums.top[i] == i) continue;
        double sum = 0;
        for (int j = i; j != tree.bodies[g.sums.top[i]].parent; j = tree.bodies[j].parent)
          sum += tree.bodies[j].offset + q[j];
        values[g.sums.c[i]] = std::cos(sum);
        values[g.sums.s[i]] = std::sin(sum);
      }
      for (const auto& a : f->program.body) values[a.lhs] = GiNaC::evalf(a.rhs.subs(values));
      for (int i = 0; i < n; ++i) {
        const GiNaC::ex v = GiNaC::evalf(f->program.outputs[i].subs(values));
        REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
        const double got = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        worst = std::max(worst, std::fabs(got - ref[i]) / (1 + std::fabs(ref[i])));
      }
    }
    INFO(name);
    CHECK(worst < 1e-12);
  }
  CHECK(with_sums > 0);
}

// Regrouping is complete when no regrouped parameter could be absorbed by the others: tau is
// linear in the inertial parameters (mass, first moment and inertia about the link origin, 10
// per link), so the columns of the regressor (tau of a unit parameter at many random states)
// that belong to the regrouped model's nonzero parameters must be linearly independent; for a
// model with generic values their number must also be the rank of the whole regressor (the
// number of base parameters).
namespace {
struct RegressorCheck {
  int rank_all = 0;       // rank over all 10 n parameter slots
  int nonzero = 0;        // nonzero parameters of the regrouped model
  int rank_nonzero = 0;   // rank of their columns
};

RegressorCheck regressor_check(const symdyn::Model& model) {
  namespace rt = symdyn::rt;
  const symdyn::SymbolTable sym(model);
  const auto regrouped = symdyn::regroup(symdyn::build_tree(model, sym));
  const auto tree = symdyn::numeric_tree(model);
  const int n = tree.dof();
  auto num = [](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); };
  std::vector<double> values;  // the regrouped model's 10 n parameters
  for (const auto& b : regrouped.bodies) {
    values.push_back(num(b.mass));
    for (int k = 0; k < 3; ++k) values.push_back(num(b.h[k]));
    for (const auto& [r, c] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}})
      values.push_back(num(b.J[3 * r + c]));
  }
  // A tree whose only inertial parameter is slot `slot` = 1 (armature off, gravity on).
  auto unit_tree = [&](int slot) {
    rt::Tree<double> t = tree;
    for (auto& b : t.bodies) {
      b.has_moments = true;
      b.mass = 0;
      b.h = {0, 0, 0};
      b.J = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      b.armature = 0;
    }
    auto& b = t.bodies[slot / 10];
    const int k = slot % 10;
    const int rc[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    if (k == 0) b.mass = 1;
    else if (k < 4) b.h[k - 1] = 1;
    else b.J[3 * rc[k - 4][0] + rc[k - 4][1]] = b.J[3 * rc[k - 4][1] + rc[k - 4][0]] = 1;
    return t;
  };
  const int states = 30;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<std::vector<double>> q(states), qd(states), qdd(states);
  for (int s = 0; s < states; ++s)
    for (int i = 0; i < n; ++i) q[s].push_back(u(gen)), qd[s].push_back(u(gen)), qdd[s].push_back(u(gen));
  Eigen::MatrixXd W(states * n, 10 * n);
  rt::NewtonEulerOptions opt;
  opt.first_moments = true;
  opt.armature = false;
  for (int slot = 0; slot < 10 * n; ++slot) {
    const auto t = unit_tree(slot);
    for (int s = 0; s < states; ++s) {
      std::vector<rt::JointPosition<double>> pos(n);
      for (int i = 0; i < n; ++i) pos[i] = rt::joint_position(t.bodies[i], q[s][i]);
      std::vector<double> tau(n);
      rt::newton_euler(t, pos.data(), qd[s].data(), qdd[s].data(), tau.data(), rt::IdentityBind{}, opt);
      for (int i = 0; i < n; ++i) W(s * n + i, slot) = tau[i];
    }
  }
  auto rank = [](const Eigen::MatrixXd& m) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
    qr.setThreshold(1e-10);
    return static_cast<int>(qr.rank());
  };
  RegressorCheck r;
  r.rank_all = rank(W);
  std::vector<int> keep;
  for (int slot = 0; slot < 10 * n; ++slot)
    if (std::fabs(values[slot]) > 1e-14) keep.push_back(slot);
  r.nonzero = static_cast<int>(keep.size());
  Eigen::MatrixXd K(W.rows(), r.nonzero);
  for (int c = 0; c < r.nonzero; ++c) K.col(c) = W.col(keep[c]);
  r.rank_nonzero = rank(K);
  return r;
}
}  // namespace

TEST_CASE("regrouping leaves only parameters that no others can absorb") {
  SECTION("PUMA 560 (AKB values): 20 nonzero, all independent") {
    const auto r = regressor_check(robot("puma560_akb").model);
    CHECK(r.rank_nonzero == r.nonzero);
    CHECK(r.nonzero <= r.rank_all);
  }
  SECTION("Stanford arm: the prismatic link's inertia goes to its parent") {
    const auto r = regressor_check(robot("stanford_arm").model);
    CHECK(r.rank_nonzero == r.nonzero);
  }
  SECTION("a 6R arm with generic values keeps exactly the base parameters") {
    const auto r = regressor_check(symdyn::load_yaml_model_from_string(kMiddleRun, "middle_run.yaml"));
    CHECK(r.rank_nonzero == r.nonzero);
    CHECK(r.nonzero == r.rank_all);
  }
}

TEST_CASE("a last link symmetric about its axis needs no cos and sin of its angle") {
  auto free_leaves = [](const symdyn::Model& model) {
    const symdyn::SymbolTable sym(model);
    return symdyn::angle_free_leaves(symdyn::regroup(symdyn::build_tree(model, sym)));
  };
  auto uses = [](const symdyn::Model& model, int joint) {
    const symdyn::SymbolTable sym(model);
    const auto g = symdyn::generate_model(model, sym, symdyn::build_tree(model, sym), "");
    const auto& tau = g.functions.front();
    REQUIRE(tau.name == "inverse_dynamics");
    return std::count(tau.cos_joints.begin(), tau.cos_joints.end(), joint) +
           std::count(tau.sin_joints.begin(), tau.sin_joints.end(), joint);
  };
  // PUMA 560 (AKB): link 6 has its centre of mass on z6 and Ixx = Iyy. Links 4 and 5 are
  // symmetric too, but links beyond them move with their angles.
  symdyn::Model puma = robot("puma560_akb").model;
  CHECK(free_leaves(puma) == std::vector<bool>{false, false, false, false, false, true});
  CHECK(uses(puma, 5) == 0);
  SECTION("a product of inertia breaks the symmetry") {
    puma.links[5].inertia.ixy = symdyn::Expr("1e-6");
    CHECK(free_leaves(puma).back() == false);
    CHECK(uses(puma, 5) == 2);
  }
  SECTION("so does a centre of mass off the axis") {
    puma.links[5].com[0] = symdyn::Expr("0.001");
    CHECK(free_leaves(puma).back() == false);
  }
  SECTION("and unequal inertias across the axis") {
    puma.links[5].inertia.iyy = symdyn::Expr("0.16e-3");
    CHECK(free_leaves(puma).back() == false);
  }
  SECTION("the two-link arms: link 2's centre of mass is off the axis") {
    CHECK(free_leaves(robot("craig_2r").model) == std::vector<bool>{false, false});
  }
}
