// Validates the KDL oracle itself (tests/support/kdl_oracle.*) against PUBLISHED or closed-form values,
// so that other tests can trust it as an independent reference for symdyn.
//
// Data: tests/data/reference/ (see SOURCES.md there). Tolerances:
//   * full-precision reference values (KDL 1.5.1 values in the JSON, closed forms): 1e-9 relative,
//   * published Robotics Toolbox numbers (rounded to 4 decimals / 6 significant digits): 1e-4 absolute.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <console_bridge/console.h>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

#include "support/kdl_oracle.hpp"
#include "support/reference_data.hpp"

using symdyn::test::Dh;
using symdyn::test::DhRow;
using symdyn::test::KdlOracle;
using symdyn::test::KdlTreeOracle;
using symdyn::test::ReferenceCase;
using symdyn::test::ReferenceFile;
using symdyn::test::urdf_path;
using Vec = std::vector<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-9;        // full-precision comparisons
constexpr double kPublished = 1e-4;  // published values rounded to 4 decimals

// |got_i - want_i| <= rtol * |want_i| + rtol * 1e-3 * max(1, ||want||_inf)
// (relative, with a small floor so that entries that are round-off zeros, e.g. 4.7e-15 next to 31.6, compare).
void check_rel(const Vec& got, const Vec& want, const std::string& what, double rtol = kRel) {
  INFO(what);
  REQUIRE(got.size() == want.size());
  double scale = 1.0;
  for (double w : want) scale = std::max(scale, std::abs(w));
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("index " << i << ": got " << got[i] << ", want " << want[i]);
    CHECK(std::abs(got[i] - want[i]) <= rtol * std::abs(want[i]) + rtol * 1e-3 * scale);
  }
}

void check_abs(const Vec& got, const Vec& want, const std::string& what, double atol) {
  INFO(what);
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("index " << i << ": got " << got[i] << ", want " << want[i]);
    CHECK(std::abs(got[i] - want[i]) <= atol);
  }
}

double max_abs_diff(const Vec& a, const Vec& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

Vec add(Vec a, const Vec& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  return a;
}

bool all_zero(const Vec& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
}

// ----------------------------------------------------------------------------------------------
// PUMA 560, standard DH: tests/data/reference/puma560.md section A (RTB-python models/DH/Puma560.py,
// Corke & Armstrong-Helouvry 1994 "consensus" parameters). RTB inertia order [Ixx Iyy Izz Ixy Iyz Ixz];
// all products are zero so the KDL order (Ixx Iyy Izz Ixy Ixz Iyz) gets the same three diagonal numbers.
// ----------------------------------------------------------------------------------------------
struct PumaMotor {
  double Jm, G, B, TcPos, TcNeg;
};
const std::array<PumaMotor, 6> kPumaMotor = {{
    {200e-6, -62.6111, 1.48e-3, 0.395, -0.435},
    {200e-6, 107.815, 0.817e-3, 0.126, -0.071},
    {200e-6, -53.7063, 1.38e-3, 0.132, -0.105},
    {33e-6, 76.0364, 71.2e-6, 11.2e-3, -16.9e-3},
    {33e-6, 71.923, 82.6e-6, 9.26e-3, -14.5e-3},
    {33e-6, 76.686, 36.7e-6, 3.96e-3, -10.5e-3},
}};

std::vector<DhRow> puma560_std(bool with_armature, double d1) {
  std::vector<DhRow> r(6);
  //        revolute alpha      a       d        theta  mass   com                       I (Ixx Iyy Izz Ixy Ixz Iyz)
  r[0] = {true, kPi / 2, 0.0, d1, 0.0, 0.0, {0, 0, 0}, {0, 0.35, 0, 0, 0, 0}, 0};
  r[1] = {true, 0.0, 0.4318, 0.0, 0.0, 17.4, {-0.3638, 0.006, 0.2275}, {0.13, 0.524, 0.539, 0, 0, 0}, 0};
  r[2] = {true, -kPi / 2, 0.0203, 0.15005, 0.0, 4.8, {-0.0203, -0.0141, 0.070}, {0.066, 0.086, 0.0125, 0, 0, 0}, 0};
  r[3] = {true, kPi / 2, 0.0, 0.4318, 0.0, 0.82, {0, 0.019, 0}, {1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0}, 0};
  r[4] = {true, -kPi / 2, 0.0, 0.0, 0.0, 0.34, {0, 0, 0}, {0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0}, 0};
  r[5] = {true, 0.0, 0.0, 0.0, 0.0, 0.09, {0, 0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0}, 0};
  if (with_armature)
    for (int j = 0; j < 6; ++j) r[j].armature = kPumaMotor[j].G * kPumaMotor[j].G * kPumaMotor[j].Jm;
  return r;
}

// RTB motor friction at the link side (puma560.md section A; Link.friction()):
//   G^2 B qd + |G| Tc+ (qd > 0) or |G| Tc- (qd < 0), 0 for qd == 0.
Vec puma_friction(const Vec& qd) {
  Vec f(6, 0.0);
  for (int j = 0; j < 6; ++j) {
    const PumaMotor& m = kPumaMotor[j];
    f[j] = m.G * m.G * m.B * qd[j];
    if (qd[j] > 0) f[j] += std::abs(m.G) * m.TcPos;
    if (qd[j] < 0) f[j] += std::abs(m.G) * m.TcNeg;
  }
  return f;
}

// RTB-python's model puts the 0.67183 m pedestal into d1; RTB-MATLAB's mdl_puma560 has d1 = 0.
double puma_d1_for(const ReferenceCase& c) {
  const std::string robot = c.str("robot");
  if (robot.find("d1=0.67183") != std::string::npos) return 0.67183;
  if (robot.find("d1=0)") != std::string::npos) return 0.0;
  FAIL("unexpected PUMA robot description: " << robot);
  return 0.0;
}

// ----------------------------------------------------------------------------------------------
// PUMA 560 AKB, modified DH: puma560.md section B (RTB-MATLAB mdl_puma560akb.m). alpha/a are alpha_{i-1}/a_{i-1}.
// ----------------------------------------------------------------------------------------------
std::vector<DhRow> puma560_akb(bool with_armature) {
  std::vector<DhRow> r(6);
  r[0] = {true, 0.0, 0.0, 0.0, 0.0, 0.0, {0, 0, 0}, {0, 0, 0.35, 0, 0, 0}, 0};
  r[1] = {true, -kPi / 2, 0.0, 0.2435, 0.0, 17.4, {0.068, 0.006, -0.016}, {0.13, 0.524, 0.539, 0, 0, 0}, 0};
  r[2] = {true, 0.0, 0.4318, -0.0934, 0.0, 4.8, {0, -0.070, 0.014}, {0.066, 0.0125, 0.066, 0, 0, 0}, 0};
  r[3] = {true, kPi / 2, -0.0203, 0.4331, 0.0, 0.82, {0, 0, -0.019}, {1.8e-3, 1.8e-3, 1.3e-3, 0, 0, 0}, 0};
  r[4] = {true, -kPi / 2, 0.0, 0.0, 0.0, 0.34, {0, 0, 0}, {0.3e-3, 0.3e-3, 0.4e-3, 0, 0, 0}, 0};
  r[5] = {true, kPi / 2, 0.0, 0.0, 0.0, 0.09, {0, 0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0}, 0};
  const std::array<double, 6> Jm = {291e-6, 409e-6, 299e-6, 35e-6, 35e-6, 35e-6};
  if (with_armature)
    for (int j = 0; j < 6; ++j) r[j].armature = kPumaMotor[j].G * kPumaMotor[j].G * Jm[j];
  return r;
}

const std::array<double, 3> kG0 = {0.0, 0.0, -9.81};

}  // namespace

// ==============================================================================================
// KDL conventions the oracle relies on
// ==============================================================================================

TEST_CASE("KDL Frame::DH(a, alpha, d, theta) is Rz(theta) Tz(d) Tx(a) Rx(alpha)", "[kdl_oracle]") {
  const double a = 0.31, alpha = -0.7, d = 0.12, theta = 1.9;
  const KDL::Frame want = KDL::Frame(KDL::Rotation::RotZ(theta)) * KDL::Frame(KDL::Vector(0, 0, d)) *
                          KDL::Frame(KDL::Vector(a, 0, 0)) * KDL::Frame(KDL::Rotation::RotX(alpha));
  CHECK(KDL::Equal(KDL::Frame::DH(a, alpha, d, theta), want, 1e-14));
  // And a segment applies the joint before f_tip: pose(q) = Rz(q) * f_tip.
  const KDL::Segment s(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a, alpha, d, theta));
  const KDL::Frame want_q = KDL::Frame::DH(a, alpha, d, theta + 0.4);
  CHECK(KDL::Equal(s.pose(0.4), want_q, 1e-14));
}

TEST_CASE("Modified-DH chain has the Craig frames, including prismatic offsets", "[kdl_oracle]") {
  // T = Rx(alpha) Tx(a) Rz(theta_i) Tz(d_i), with theta_i = theta + q (revolute) or d_i = d + q (prismatic).
  auto craig = [](double alpha, double a, double theta, double d) {
    return KDL::Frame(KDL::Rotation::RotX(alpha)) * KDL::Frame(KDL::Vector(a, 0, 0)) *
           KDL::Frame(KDL::Rotation::RotZ(theta)) * KDL::Frame(KDL::Vector(0, 0, d));
  };
  DhRow rev;
  rev.alpha = 0.3, rev.a = 0.2, rev.d = 0.15, rev.theta = -0.4;
  DhRow pri = rev;
  pri.revolute = false;
  const KdlOracle o = KdlOracle::from_dh(Dh::Modified, {rev, pri}, kG0);
  REQUIRE(o.dof() == 2);
  REQUIRE(o.chain().getNrOfSegments() == 4);
  const double q1 = 0.8, q2 = -0.25;
  const KDL::Frame got = o.chain().getSegment(0).pose(0) * o.chain().getSegment(1).pose(q1) *
                         o.chain().getSegment(2).pose(0) * o.chain().getSegment(3).pose(q2);
  const KDL::Frame want = craig(rev.alpha, rev.a, rev.theta + q1, rev.d) * craig(pri.alpha, pri.a, pri.theta, pri.d + q2);
  CHECK(KDL::Equal(got, want, 1e-14));

  const KdlOracle s = KdlOracle::from_dh(Dh::Standard, {rev, pri}, kG0);
  REQUIRE(s.chain().getNrOfSegments() == 2);
  const KDL::Frame got_s = s.chain().getSegment(0).pose(q1) * s.chain().getSegment(1).pose(q2);
  const KDL::Frame want_s = KDL::Frame::DH(rev.a, rev.alpha, rev.d, rev.theta + q1) *
                            KDL::Frame::DH(pri.a, pri.alpha, pri.d + q2, pri.theta);
  CHECK(KDL::Equal(got_s, want_s, 1e-14));
  CHECK(s.joint_names() == std::vector<std::string>{"joint1", "joint2"});
}

// ==============================================================================================
// PUMA 560, standard DH, against the Robotics Toolbox (published) and full-precision KDL values
// ==============================================================================================

TEST_CASE("PUMA 560 armature G^2 Jm equals the values in puma560.md", "[kdl_oracle][puma560]") {
  const std::array<double, 6> listed = {0.78403, 2.324815, 0.576873, 0.190791, 0.170706, 0.194065};
  const auto rows = puma560_std(true, 0.0);
  // The listed values are rounded to 6 decimals.
  for (int j = 0; j < 6; ++j) CHECK(rows[j].armature == Approx(listed[j]).margin(5e-7));
  // Listed G^2 B as well (the viscous part of puma_friction()).
  const std::array<double, 6> g2b = {5.801822, 9.496869, 3.980426, 0.411645, 0.427283, 0.215823};
  for (int j = 0; j < 6; ++j) {
    const PumaMotor& m = kPumaMotor[j];
    CHECK(m.G * m.G * m.B == Approx(g2b[j]).margin(5e-7));
  }
}

TEST_CASE("PUMA 560 std DH inverse dynamics reproduces the reference cases", "[kdl_oracle][puma560]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  int n_cases = 0, n_published = 0;
  for (const ReferenceCase& c : file.cases()) {
    const std::string id = c.id();
    if (id.rfind("rtbpy_", 0) != 0 && id.rfind("rtbm_", 0) != 0) continue;
    if (c.str("quantity").rfind("tau", 0) != 0) continue;
    INFO("case " << id);
    const double d1 = puma_d1_for(c);
    const KdlOracle rigid = KdlOracle::from_dh(Dh::Standard, puma560_std(false, d1), c.gravity());
    const KdlOracle arm = KdlOracle::from_dh(Dh::Standard, puma560_std(true, d1), c.gravity());
    const Vec q = c.vec("q"), qd = c.vec("qd"), qdd = c.vec("qdd");

    Vec t_rigid, t_arm;
    if (c.has("fext_exerted_by_tool_on_env_in_frame6_[f;m]")) {
      // rtbpy_rne_t5: RTB's fext is the wrench the tool exerts ON the environment, in frame 6. KDL's f_ext is
      // the wrench the environment exerts on the segment (tip frame 6, reference point at its origin): negate.
      const Vec f = c.vec("fext_exerted_by_tool_on_env_in_frame6_[f;m]");
      REQUIRE(f.size() == 6);
      const std::array<double, 6> on_tool = {-f[0], -f[1], -f[2], -f[3], -f[4], -f[5]};
      t_rigid = rigid.tau_with_tip_wrench(q, qd, qdd, on_tool);
      t_arm = arm.tau_with_tip_wrench(q, qd, qdd, on_tool);
    } else {
      t_rigid = rigid.tau(q, qd, qdd);
      t_arm = arm.tau(q, qd, qdd);
    }
    const Vec t_full = add(t_arm, puma_friction(qd));
    check_rel(t_rigid, c.vec("kdl_rigid_body_only"), id + " kdl_rigid_body_only");
    check_rel(t_arm, c.vec("kdl_plus_armature"), id + " kdl_plus_armature");
    check_rel(t_full, c.vec("kdl_plus_armature_plus_rtb_friction"), id + " kdl_plus_armature_plus_rtb_friction");
    ++n_cases;

    if (c.has("published_expected")) {
      // Published RTB values include armature where the flag says so, friction where the flag says so.
      Vec model = c.flag("published_includes_armature_G2Jm") ? t_arm : t_rigid;
      if (c.flag("published_includes_friction")) model = add(model, puma_friction(qd));
      const Vec pub = c.vec("published_expected");
      check_abs(model, pub, id + " published_expected", kPublished);
      // The file records the max deviation its author saw; our oracle must see the same one.
      CHECK(max_abs_diff(model, pub) == Approx(c.num("max_abs_kdl_minus_published")).margin(1e-9));
      ++n_published;
    }
  }
  CHECK(n_cases == 13);
  CHECK(n_published == 12);
}

TEST_CASE("PUMA 560 std DH G(q) equals the static torques", "[kdl_oracle][puma560]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  for (const char* id : {"rtbpy_gravload", "rtbm_gravload_qn1", "rtbm_gravload_qn2", "rtbpy_rne_t0"}) {
    const ReferenceCase c = file.get(id);
    INFO("case " << id);
    REQUIRE(all_zero(c.vec("qd")));
    REQUIRE(all_zero(c.vec("qdd")));
    const KdlOracle o = KdlOracle::from_dh(Dh::Standard, puma560_std(true, puma_d1_for(c)), c.gravity());
    check_rel(o.G(c.vec("q")), c.vec("kdl_rigid_body_only"), std::string(id) + " G");
    check_abs(o.G(c.vec("q")), c.vec("published_expected"), std::string(id) + " G vs published", kPublished);
  }
}

TEST_CASE("PUMA 560 std DH mass matrix reproduces the reference cases", "[kdl_oracle][puma560]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  int n = 0;
  for (const ReferenceCase& c : file.cases()) {
    const std::string id = c.id();
    if (id.rfind("rtbpy_", 0) != 0 && id.rfind("rtbm_", 0) != 0) continue;
    if (c.str("quantity").rfind("M(q)", 0) != 0) continue;
    INFO("case " << id);
    const double d1 = puma_d1_for(c);
    const Vec q = c.vec("q");
    // The gravity vector does not enter M.
    const Vec M_rigid = KdlOracle::from_dh(Dh::Standard, puma560_std(false, d1), kG0).M(q);
    const Vec M_arm = KdlOracle::from_dh(Dh::Standard, puma560_std(true, d1), kG0).M(q);
    check_rel(M_rigid, c.mat("kdl_rigid_body_only"), id + " M rigid");
    check_rel(M_arm, c.mat("kdl_plus_armature"), id + " M + armature");
    REQUIRE(c.flag("published_includes_armature_G2Jm"));
    check_abs(M_arm, c.mat("published_expected"), id + " M published", kPublished);
    CHECK(max_abs_diff(M_arm, c.mat("published_expected")) == Approx(c.num("max_abs_kdl_minus_published")).margin(1e-9));
    ++n;
  }
  CHECK(n == 3);
}

TEST_CASE("PUMA 560 std DH C(q,qd) qd reproduces the reference cases", "[kdl_oracle][puma560]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  for (const char* id : {"rtbpy_coriolis_qn", "rtbm_coriolis_qn1"}) {
    const ReferenceCase c = file.get(id);
    INFO("case " << id);
    const KdlOracle o = KdlOracle::from_dh(Dh::Standard, puma560_std(true, puma_d1_for(c)), kG0);
    const Vec q = c.vec("q"), qd = c.vec("qd");
    const Vec cqd = o.Cqd(q, qd);
    check_rel(cqd, c.vec("kdl_Cqd"), std::string(id) + " kdl_Cqd");
    // The published C matrix is rounded to 4 decimals, so C*qd computed from it carries up to
    // 0.5e-4 * sum|qd| of rounding error (6e-4 for qd = [1 2 3 1 2 3]).
    double sum_abs_qd = 0;
    for (double v : qd) sum_abs_qd += std::abs(v);
    check_abs(cqd, c.vec("published_C_times_qd"), std::string(id) + " published C*qd", 0.5e-4 * sum_abs_qd + 1e-12);
    // Also published C matrix times qd, computed here.
    const Vec C = c.mat("published_C_matrix_4dp");
    REQUIRE(C.size() == 36);
    Vec Cq(6, 0.0);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) Cq[i] += C[i * 6 + j] * qd[j];
    check_abs(Cq, c.vec("published_C_times_qd"), std::string(id) + " published_C_times_qd consistent", 1e-9);
    // Cqd is the velocity-only part of RNE: tau(q, qd, 0) with zero gravity.
    const KdlOracle o0 = KdlOracle::from_dh(Dh::Standard, puma560_std(true, puma_d1_for(c)), {0, 0, 0});
    check_rel(o0.tau(q, qd, Vec(6, 0.0)), cqd, std::string(id) + " Cqd == RNE(q, qd, 0), g = 0");
  }
}

TEST_CASE("PUMA 560 std DH forward dynamics (rtbpy_accel) with armature and friction", "[kdl_oracle][puma560]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  const ReferenceCase c = file.get("rtbpy_accel");
  const KdlOracle o = KdlOracle::from_dh(Dh::Standard, puma560_std(true, puma_d1_for(c)), c.gravity());
  const Vec q = c.vec("q"), qd = c.vec("qd"), tau = c.vec("tau");
  // (M + diag(G^2 Jm)) qdd = tau - C qd - G - friction(qd); M() already carries the armature.
  const Vec Mv = o.M(q), cqd = o.Cqd(q, qd), g = o.G(q), fr = puma_friction(qd);
  const Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> M(Mv.data());
  Eigen::Matrix<double, 6, 1> rhs;
  for (int i = 0; i < 6; ++i) rhs[i] = tau[i] - cqd[i] - g[i] - fr[i];
  const Eigen::Matrix<double, 6, 1> qdd_e = M.ldlt().solve(rhs);
  const Vec qdd(qdd_e.data(), qdd_e.data() + 6);
  check_rel(qdd, c.vec("kdl_qdd"), "rtbpy_accel kdl_qdd", 1e-8);
  check_abs(qdd, c.vec("published_expected_qdd"), "rtbpy_accel published", kPublished);
  CHECK(max_abs_diff(qdd, c.vec("published_expected_qdd")) == Approx(c.num("max_abs_kdl_minus_published")).margin(1e-8));
  // Closing the loop: the inverse dynamics of the solution gives back tau.
  check_rel(add(o.tau(q, qd, qdd), fr), tau, "tau(q, qd, qdd) + friction == tau", 1e-9);
}

TEST_CASE("PUMA 560 oracle is self-consistent: tau = M qdd + C qd + G", "[kdl_oracle][puma560]") {
  const KdlOracle o = KdlOracle::from_dh(Dh::Standard, puma560_std(true, 0.67183), kG0);
  const Vec q = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, qd = {0.6, -0.5, 0.4, -0.3, 0.2, -0.1}, qdd = {1, 2, 3, 4, 5, 6};
  const Vec Mv = o.M(q);
  Vec t = add(o.Cqd(q, qd), o.G(q));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) t[i] += Mv[i * 6 + j] * qdd[j];
  check_rel(o.tau(q, qd, qdd), t, "tau == M qdd + Cqd + G");
  // M is symmetric.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) CHECK(Mv[i * 6 + j] == Approx(Mv[j * 6 + i]).margin(1e-15));
}

// ==============================================================================================
// PUMA 560 AKB, modified DH (values computed by KDL + an independent MDH Newton-Euler; no published numbers)
// ==============================================================================================

TEST_CASE("PUMA 560 AKB modified DH reproduces the akb_* cases", "[kdl_oracle][puma560][mdh]") {
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_puma560.json");
  int n = 0;
  for (const ReferenceCase& c : file.cases_with_prefix("akb_")) {
    const std::string id = c.id();
    INFO("case " << id);
    const Vec q = c.vec("q");
    if (c.str("quantity").rfind("M(q)", 0) == 0) {
      check_rel(KdlOracle::from_dh(Dh::Modified, puma560_akb(false), kG0).M(q), c.mat("kdl_rigid_body_only"), id);
      check_rel(KdlOracle::from_dh(Dh::Modified, puma560_akb(true), kG0).M(q), c.mat("kdl_plus_armature"), id);
    } else {
      const Vec qd = c.vec("qd"), qdd = c.vec("qdd");
      const KdlOracle rigid = KdlOracle::from_dh(Dh::Modified, puma560_akb(false), c.gravity());
      const KdlOracle arm = KdlOracle::from_dh(Dh::Modified, puma560_akb(true), c.gravity());
      check_rel(rigid.tau(q, qd, qdd), c.vec("kdl_rigid_body_only"), id + " rigid");
      check_rel(arm.tau(q, qd, qdd), c.vec("kdl_plus_armature"), id + " + armature");
      // AKB friction is "unknown" (zero) in mdl_puma560akb.m.
      check_rel(arm.tau(q, qd, qdd), c.vec("kdl_plus_armature_plus_rtb_friction"), id + " + friction(=0)");
      if (all_zero(qd) && all_zero(qdd)) check_rel(rigid.G(q), c.vec("kdl_rigid_body_only"), id + " G");
    }
    ++n;
  }
  CHECK(n == 5);
  // The two examples quoted in puma560.md section B.
  const KdlOracle o = KdlOracle::from_dh(Dh::Modified, puma560_akb(false), kG0);
  check_rel(o.G(Vec(6, 0.0)), {0, -36.98580915, 0.24892875, 0, 0, 0}, "AKB qz static (puma560.md)", 1e-9);
  check_rel(o.G({0, 0, kPi / 2, 0, 0, 0}), {0, -45.71719965, -8.48246175, 0, -0.0282528, 0}, "AKB qstretch static", 1e-9);
}

// ==============================================================================================
// Closed-form cases (reference_cases_closed_form.json)
// ==============================================================================================

namespace {
void check_closed_form_case(const KdlOracle& o, const ReferenceCase& c) {
  const std::string id = c.id();
  INFO("case " << id << " (" << c.str("case") << ")");
  const Vec q = c.vec("q"), qd = c.vec("qd"), qdd = c.vec("qdd");
  REQUIRE(o.dof() == static_cast<int>(q.size()));
  check_rel(o.tau(q, qd, qdd), c.vec("reference_tau"), id + " reference_tau");
  check_rel(o.tau(q, qd, qdd), c.vec("kdl_tau"), id + " kdl_tau");
  check_rel(o.M(q), c.mat("kdl_M"), id + " kdl_M");
  check_rel(o.G(q), c.vec("kdl_G"), id + " kdl_G");
  check_rel(o.Cqd(q, qd), c.vec("kdl_Cqd"), id + " kdl_Cqd");
}
}  // namespace

TEST_CASE("Craig planar 2R (Example 6.6) in standard and modified DH", "[kdl_oracle][closed_form]") {
  const double m1 = 1.5, m2 = 0.8, l1 = 0.7, l2 = 0.45;
  const ReferenceFile file = ReferenceFile::load_reference("reference_cases_closed_form.json");
  // Standard DH: a = (l1, l2), alpha = d = 0; point mass at the origin of frame i (the distal end).
  std::vector<DhRow> std_rows(2);
  std_rows[0].a = l1, std_rows[0].mass = m1;
  std_rows[1].a = l2, std_rows[1].mass = m2;
  // Craig modified DH: a0 = 0, a1 = l1, alpha = d = 0; ^iP_Ci = (l_i, 0, 0).
  std::vector<DhRow> mdh_rows(2);
  mdh_rows[0].mass = m1, mdh_rows[0].com = {l1, 0, 0};
  mdh_rows[1].a = l1, mdh_rows[1].mass = m2, mdh_rows[1].com = {l2, 0, 0};
  int n_std = 0, n_mdh = 0;
  for (const ReferenceCase& c : file.cases_with_prefix("craig2r_stddh_")) {
    check_closed_form_case(KdlOracle::from_dh(Dh::Standard, std_rows, c.gravity()), c);
    ++n_std;
  }
  for (const ReferenceCase& c : file.cases_with_prefix("craig2r_mdh_")) {
    check_closed_form_case(KdlOracle::from_dh(Dh::Modified, mdh_rows, c.gravity()), c);
    ++n_mdh;
  }
  CHECK(n_std == 4);
  CHECK(n_mdh == 4);
}

TEST_CASE("RTB-MATLAB mdl_twolink (standard DH, COM behind the joint)", "[kdl_oracle][closed_form]") {
  // a1 = a2 = 1, alpha = d = 0, m = 1, r = [-0.5 0 0], I = 0. The JSON gives gravity in the robot base frame.
  std::vector<DhRow> rows(2);
  for (DhRow& r : rows) r.a = 1.0, r.mass = 1.0, r.com = {-0.5, 0, 0};
  int n = 0;
  for (const ReferenceCase& c :
       ReferenceFile::load_reference("reference_cases_closed_form.json").cases_with_prefix("rtbm_twolink_")) {
    check_closed_form_case(KdlOracle::from_dh(Dh::Standard, rows, c.gravity()), c);
    ++n;
  }
  CHECK(n == 4);
}

TEST_CASE("RTB-python ERobot Spong 2-link (Ry joints) via a hand-built KDL chain", "[kdl_oracle][closed_form]") {
  // ETS: link1 = Ry(q1), link2 = tx(1) Ry(q2); m = 1 each, COM (0.5, 0, 0) in each link frame, I = 0.
  // KDL applies the joint before f_tip, so segment 1 = RotY joint + f_tip tx(1), and link 1's COM in that tip
  // frame is (0.5 - 1, 0, 0).
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("link1", KDL::Joint("q1", KDL::Joint::RotY), KDL::Frame(KDL::Vector(1, 0, 0)),
                                KDL::RigidBodyInertia(1.0, KDL::Vector(-0.5, 0, 0))));
  chain.addSegment(KDL::Segment("link2", KDL::Joint("q2", KDL::Joint::RotY), KDL::Frame::Identity(),
                                KDL::RigidBodyInertia(1.0, KDL::Vector(0.5, 0, 0))));
  int n = 0;
  for (const ReferenceCase& c :
       ReferenceFile::load_reference("reference_cases_closed_form.json").cases_with_prefix("rtbpy_erobot_invdyn_")) {
    check_closed_form_case(KdlOracle::from_chain(chain, c.gravity()), c);
    ++n;
  }
  CHECK(n == 10);
}

TEST_CASE("Polar RP arm with prismatic theta/d offsets and armature: closed form, both DH conventions",
          "[kdl_oracle][closed_form][prismatic]") {
  // Joint 1 revolute about the vertical z0, joint 2 prismatic along the horizontal radial direction
  // (cos q1, sin q1, 0). Link 2: mass m2, COM at (0, 0, c) in frame 2, so the COM radius is r = d + q2 + c;
  // inertia (Ixx, Iyy, Izz, Ixy) about its COM in frame 2, which is rotated about the radial axis by the
  // constant theta offset th2. In frame 2 the vertical is (-sin th2, -cos th2, 0), so link 2's moment
  // about the vertical is I2v = s^2 Ixx + c^2 Iyy + 2 s c Ixy.
  // Lagrange (T = 1/2 (I1 + I2v) q1d^2 + 1/2 m2 (rd^2 + r^2 q1d^2), V = -m2 g.(r cos q1, r sin q1, .)):
  //   tau1 = (I1 + I2v + m2 r^2 + arm1) q1dd + 2 m2 r rd q1d + m2 r (gx sin q1 - gy cos q1)
  //   f2   = (m2 + arm2) rdd - m2 r q1d^2 - m2 (gx cos q1 + gy sin q1)
  const double I1 = 0.3, m1 = 1.3, m2 = 2.0, d = 0.2, c = 0.05, th2 = 0.3;
  const double Ixx = 0.05, Iyy = 0.02, Izz = 0.04, Ixy = 0.01, arm1 = 0.1, arm2 = 0.7;
  const std::array<double, 3> g = {1.5, -2.0, -9.81};

  // Standard DH. Row 1: theta offset -pi/2 and alpha -pi/2 make z1 = (cos q1, sin q1, 0); vertical = -y1.
  DhRow s1;
  s1.theta = -kPi / 2, s1.alpha = -kPi / 2, s1.mass = m1, s1.I = {0.11, I1, 0.07, 0, 0, 0}, s1.armature = arm1;
  DhRow s2;
  s2.revolute = false, s2.theta = th2, s2.d = d, s2.mass = m2, s2.com = {0, 0, c}, s2.I = {Ixx, Iyy, Izz, Ixy, 0, 0};
  s2.armature = arm2;
  // Modified DH. Row 1: theta offset -pi/2, frame 1 has z1 vertical. Row 2: alpha_1 = -pi/2 turns z to y1 = radial.
  // Frame 2 is the same frame as in the standard-DH chain, so link 2's data are identical.
  DhRow m1r = s1;
  m1r.alpha = 0, m1r.I = {0.11, 0.07, I1, 0, 0, 0};
  DhRow m2r = s2;
  m2r.alpha = -kPi / 2;

  const Vec q = {0.4, 0.15}, qd = {0.7, -0.3}, qdd = {1.2, 0.5};
  const double r = d + q[1] + c, rd = qd[1], rdd = qdd[1];
  const double sn = std::sin(th2), cs = std::cos(th2);
  const double I2v = sn * sn * Ixx + cs * cs * Iyy + 2 * sn * cs * Ixy;
  const Vec tau_want = {
      (I1 + I2v + m2 * r * r + arm1) * qdd[0] + 2 * m2 * r * rd * qd[0] +
          m2 * r * (g[0] * std::sin(q[0]) - g[1] * std::cos(q[0])),
      (m2 + arm2) * rdd - m2 * r * qd[0] * qd[0] - m2 * (g[0] * std::cos(q[0]) + g[1] * std::sin(q[0]))};
  const Vec M_want = {I1 + I2v + m2 * r * r + arm1, 0.0, 0.0, m2 + arm2};
  const Vec G_want = {m2 * r * (g[0] * std::sin(q[0]) - g[1] * std::cos(q[0])),
                      -m2 * (g[0] * std::cos(q[0]) + g[1] * std::sin(q[0]))};
  const Vec C_want = {2 * m2 * r * rd * qd[0], -m2 * r * qd[0] * qd[0]};

  for (Dh conv : {Dh::Standard, Dh::Modified}) {
    INFO((conv == Dh::Standard ? "standard DH" : "modified DH"));
    const KdlOracle o = conv == Dh::Standard ? KdlOracle::from_dh(conv, {s1, s2}, g) : KdlOracle::from_dh(conv, {m1r, m2r}, g);
    check_rel(o.tau(q, qd, qdd), tau_want, "tau");
    check_rel(o.M(q), M_want, "M");
    check_rel(o.G(q), G_want, "G");
    check_rel(o.Cqd(q, qd), C_want, "Cqd");
  }
}

TEST_CASE("Acrobot URDF (Drake/Spong benchmark) via from_urdf_chain", "[kdl_oracle][closed_form][urdf]") {
  int n = 0;
  for (const ReferenceCase& c :
       ReferenceFile::load_reference("reference_cases_closed_form.json").cases_with_prefix("acrobot_")) {
    const KdlOracle o = KdlOracle::from_urdf_chain(urdf_path("acrobot.urdf"), "base_link", "lower_link", c.gravity());
    CHECK(o.joint_names() == std::vector<std::string>{"shoulder", "elbow"});
    check_closed_form_case(o, c);
    ++n;
  }
  CHECK(n == 6);
}

TEST_CASE("Cart-pole URDF (prismatic + continuous) via from_urdf_chain", "[kdl_oracle][closed_form][urdf]") {
  int n = 0;
  for (const ReferenceCase& c :
       ReferenceFile::load_reference("reference_cases_closed_form.json").cases_with_prefix("cartpole_")) {
    check_closed_form_case(KdlOracle::from_urdf_chain(urdf_path("cartpole.urdf"), "slideBar", "pole", c.gravity()), c);
    ++n;
  }
  CHECK(n == 4);
}

// ==============================================================================================
// URDF conversion details
// ==============================================================================================

namespace {
std::string write_temp_urdf(const std::string& name, const std::string& xml) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(std::random_device{}()) + ".urdf");
  std::ofstream(p) << xml;
  return p.string();
}
}  // namespace

TEST_CASE("URDF inertia is rotated by the inertial origin's rpy (I_link = R I R^T)", "[kdl_oracle][urdf]") {
  // One body, COM on the joint axis n = (1, 1, 0)/sqrt(2), inertia diag(1, 2, 3) in a frame yawed by +30 deg.
  // With g = 0, qd = 0, qdd = 1: tau = n^T R D R^T n = (R^T n)^T D (R^T n), R^T n = (cos 15deg, sin 15deg, 0):
  //   tau = cos^2(15) + 2 sin^2(15). (The wrong rotation direction would give angle 75 deg.)
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="rot_inertia">
  <link name="base"/>
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0.5235987755982988"/>
      <mass value="2.0"/>
      <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j" type="continuous">
    <parent link="base"/>
    <child link="body"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0.7071067811865476 0.7071067811865476 0"/>
  </joint>
</robot>)";
  const std::string path = write_temp_urdf("symdyn_rot_inertia", xml);
  const KdlOracle o = KdlOracle::from_urdf_chain(path, "base", "body", {0, 0, 0});
  std::filesystem::remove(path);
  const double a = 15.0 * kPi / 180.0;
  const double want = std::cos(a) * std::cos(a) + 2 * std::sin(a) * std::sin(a);
  check_rel(o.tau({0.7}, {0.0}, {1.0}), {want}, "tau");
  check_rel(o.M({-1.1}), {want}, "M");
}

TEST_CASE("URDF error handling", "[kdl_oracle][urdf]") {
  // urdfdom rejects Drake's iiwa file (revolute joints without <limit>); use the _urdfdom variant instead.
  // (Silence urdfdom's expected console error while doing so.)
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  CHECK_THROWS_AS(KdlOracle::from_urdf_chain(urdf_path("kuka_iiwa14.urdf"), "base", "iiwa_link_7", kG0),
                  std::runtime_error);
  console_bridge::setLogLevel(level);
  const KdlOracle iiwa =
      KdlOracle::from_urdf_chain(urdf_path("kuka_iiwa14_mg_benchmark_urdfdom.urdf"), "base", "iiwa_link_7", kG0);
  CHECK(iiwa.dof() == 7);
  CHECK_THROWS_AS(KdlOracle::from_urdf_chain(urdf_path("acrobot.urdf"), "base_link", "no_such_link", kG0),
                  std::runtime_error);
  CHECK_THROWS_AS(KdlOracle::from_urdf_chain(urdf_path("acrobot.urdf"), "lower_link", "base_link", kG0),
                  std::runtime_error);
  CHECK_THROWS_AS(iiwa.tau(Vec(6, 0.0), Vec(7, 0.0), Vec(7, 0.0)), std::runtime_error);
}

// ==============================================================================================
// Tree oracle
// ==============================================================================================

namespace {
Vec random_vec(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Vec v(n);
  for (double& x : v) x = u(rng);
  return v;
}
}  // namespace

TEST_CASE("Tree oracle equals the chain oracle on an unbranched URDF (double pendulum)", "[kdl_oracle][tree]") {
  const std::string path = urdf_path("double_pendulum_simple.urdf");
  const KdlTreeOracle tree = KdlTreeOracle::from_urdf(path, kG0);
  const KdlOracle chain = KdlOracle::from_urdf_chain(path, "base_link", "link3", kG0);
  REQUIRE(tree.dof() == 2);
  REQUIRE(tree.joint_names() == chain.joint_names());
  std::mt19937 rng(12345);
  for (int k = 0; k < 5; ++k) {
    const Vec q = random_vec(rng, 2, -3, 3), qd = random_vec(rng, 2, -2, 2), qdd = random_vec(rng, 2, -5, 5);
    check_rel(tree.tau(q, qd, qdd), chain.tau(q, qd, qdd), "tree tau == chain tau");
  }
}

TEST_CASE("Tree oracle on the branched Panda: superposition of the three root-to-leaf chains", "[kdl_oracle][tree]") {
  // Inverse dynamics is linear in the inertial parameters, and a body only loads the joints on its path to the
  // root. So for the arm joints, tau_tree = tau(chain -> leftfinger) + tau(chain -> rightfinger) - tau(chain -> hand)
  // (the bodies up to the hand are counted twice), and each finger joint sees only its own chain.
  const std::string path = urdf_path("panda.urdf");
  const KdlTreeOracle tree = KdlTreeOracle::from_urdf(path, kG0);
  REQUIRE(tree.dof() == 9);
  const KdlOracle hand = KdlOracle::from_urdf_chain(path, "panda_link0", "panda_hand", kG0);
  const KdlOracle left = KdlOracle::from_urdf_chain(path, "panda_link0", "panda_leftfinger", kG0);
  const KdlOracle right = KdlOracle::from_urdf_chain(path, "panda_link0", "panda_rightfinger", kG0);
  REQUIRE(hand.dof() == 7);
  REQUIRE(left.dof() == 8);
  REQUIRE(right.dof() == 8);
  const std::vector<std::string> arm = hand.joint_names();
  const std::string lf = left.joint_names().back(), rf = right.joint_names().back();
  CHECK(lf == "panda_finger_joint1");
  CHECK(rf == "panda_finger_joint2");

  std::mt19937 rng(4242);
  for (int k = 0; k < 3; ++k) {
    const Vec qa = random_vec(rng, 7, -2, 2), qda = random_vec(rng, 7, -1.5, 1.5), qdda = random_vec(rng, 7, -4, 4);
    const Vec qf = random_vec(rng, 2, 0, 0.04), qdf = random_vec(rng, 2, -0.1, 0.1), qddf = random_vec(rng, 2, -1, 1);
    Vec q(9), qd(9), qdd(9);
    for (int j = 0; j < 7; ++j) {
      const int t = tree.joint_index(arm[j]);
      q[t] = qa[j], qd[t] = qda[j], qdd[t] = qdda[j];
    }
    const int tl = tree.joint_index(lf), tr = tree.joint_index(rf);
    q[tl] = qf[0], qd[tl] = qdf[0], qdd[tl] = qddf[0];
    q[tr] = qf[1], qd[tr] = qdf[1], qdd[tr] = qddf[1];
    auto ext = [](Vec v, double x) { v.push_back(x); return v; };
    const Vec tl_ = left.tau(ext(qa, qf[0]), ext(qda, qdf[0]), ext(qdda, qddf[0]));
    const Vec tr_ = right.tau(ext(qa, qf[1]), ext(qda, qdf[1]), ext(qdda, qddf[1]));
    const Vec th_ = hand.tau(qa, qda, qdda);
    const Vec t_tree = tree.tau(q, qd, qdd);
    Vec got(9), want(9);
    for (int j = 0; j < 7; ++j) {
      got[j] = t_tree[tree.joint_index(arm[j])];
      want[j] = tl_[j] + tr_[j] - th_[j];
    }
    got[7] = t_tree[tl], want[7] = tl_[7];
    got[8] = t_tree[tr], want[8] = tr_[7];
    check_rel(got, want, "panda tree vs chain superposition");
  }
}
