// PUMA 560 published values (tests/data/reference/reference_cases_puma560.json) reproduced
// through the GENERATED functions of robots/puma560.yaml (standard DH, Corke & Armstrong-
// Helouvry parameters with motor inertia and friction referred to the link side).
//
// The published values are the Robotics Toolbox's (Python: rtbpy_*, MATLAB: rtbm_*), rounded to
// about 4 decimals, so they are compared to 1e-4 absolute; C(q, qd) qd to 0.5e-4 * sum |qd| (the
// toolbox multiplies a 4-decimal C by qd). The same cases carry KDL values at full precision,
// compared to 1e-9 relative.
//
// Each case states what its value includes: armature (G^2 Jm qdd) and friction. The generated
// inverse_dynamics includes both and gravity, so
//   tau_case = inverse_dynamics(q, qd, qdd) - [gravity(q) if the case has zero gravity]
//                                           - [friction(qd) if the case excludes friction].
// rtbpy_rne_t5 is skipped: it has an external wrench, which is not part of the contract.
// The RTB-MATLAB model has d1 = 0 instead of the 0.67183 m pedestal; d1 changes no torque.
//
// The puma560_akb (modified DH, rigid body) cases akb_* have no published values; their stored
// KDL values are checked the same way.

#include "puma560_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "robots.hpp"
#include "support/reference_data.hpp"
#include "symdyn/runtime/checks.hpp"
#include "symdyn/runtime/eigen.hpp"

using namespace codegen_test;
namespace rt = symdyn::rt;
using symdyn::test::ReferenceCase;
using symdyn::test::ReferenceFile;

namespace {

constexpr int N = 6;
using Vec6 = Eigen::Matrix<double, N, 1>;
using Mat6 = Eigen::Matrix<double, N, N>;

constexpr double kPublishedTol = 1e-4;  // absolute: the published values have ~4 decimals
constexpr double kKdlTol = 1e-9;        // relative to max(1, |value|)

Vec6 vec6(const std::vector<double>& v) {
  REQUIRE(v.size() == 6u);
  return Eigen::Map<const Vec6>(v.data());
}
Mat6 mat6(const std::vector<double>& rowmajor) {
  REQUIRE(rowmajor.size() == 36u);
  return Eigen::Map<const Eigen::Matrix<double, N, N, Eigen::RowMajor>>(rowmajor.data());
}

const ReferenceFile& file() {
  static const ReferenceFile f = ReferenceFile::load_reference("reference_cases_puma560.json");
  return f;
}

// Published PUMA 560 cases (the Robotics Toolbox for Python and for MATLAB).
std::vector<ReferenceCase> published_cases() {
  std::vector<ReferenceCase> out = file().cases_with_prefix("rtbpy_");
  for (const ReferenceCase& c : file().cases_with_prefix("rtbm_")) out.push_back(c);
  return out;
}

bool is_zero(const std::array<double, 3>& g) { return g[0] == 0 && g[1] == 0 && g[2] == 0; }

// The generated torque that corresponds to what the case includes.
template <class R>
Vec6 generated_tau(const R& robot, const ReferenceCase& c, bool with_friction) {
  const Vec6 q = vec6(c.vec("q")), qd = vec6(c.vec("qd")), qdd = vec6(c.vec("qdd"));
  const std::array<double, 3> g = c.gravity();
  INFO("case " << c.id() << ": gravity (" << g[0] << ", " << g[1] << ", " << g[2] << ")");
  // The generated code has the model's gravity (0, 0, -9.81) built in; a case can only have that
  // gravity or none.
  REQUIRE((is_zero(g) || (g[0] == 0 && g[1] == 0 && g[2] == -9.81)));
  Vec6 tau = rt::inverse_dynamics(id_fn(robot), q, qd, qdd);
  if (is_zero(g)) tau -= rt::gravity(gravity_fn(robot), q);
  if constexpr (R::has_friction) {
    if (!with_friction) tau -= rt::friction(friction_fn(robot), qd);
  }
  return tau;
}

}  // namespace

TEST_CASE("puma560: published inverse dynamics through the generated inverse_dynamics", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  int checked = 0;
  for (const ReferenceCase& c : published_cases()) {
    if (c.str("quantity") != "tau = inverse dynamics" || !c.has("published_expected")) continue;
    if (c.id() == "rtbpy_rne_t5") continue;  // external wrench: outside the contract
    INFO("case " << c.id() << " (" << c.str("source") << ")");
    const bool with_armature = c.flag("published_includes_armature_G2Jm");
    const bool with_friction = c.flag("published_includes_friction");
    // The generated inverse_dynamics always includes the armature: a case without it must have qdd = 0.
    if (!with_armature) REQUIRE(vec6(c.vec("qdd")).isZero(0.0));
    const Vec6 tau = generated_tau(robot, c, with_friction);
    const Vec6 published = vec6(c.vec("published_expected"));
    INFO("generated " << tau.transpose() << "\npublished " << published.transpose());
    CHECK(rt::max_abs(tau - published) <= kPublishedTol);
    const char* kdl_key = with_friction ? "kdl_plus_armature_plus_rtb_friction" : "kdl_plus_armature";
    INFO("KDL (" << kdl_key << ") " << vec6(c.vec(kdl_key)).transpose());
    CHECK(rt::max_relative_difference(tau, vec6(c.vec(kdl_key))) <= kKdlTol);
    ++checked;
  }
  CHECK(checked == 11);
}

TEST_CASE("puma560: published gravity load through the generated gravity", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  int checked = 0;
  for (const ReferenceCase& c : published_cases()) {
    if (c.id().find("gravload") == std::string::npos) continue;
    INFO("case " << c.id() << " (" << c.str("source") << ")");
    REQUIRE(vec6(c.vec("qd")).isZero(0.0));
    REQUIRE(vec6(c.vec("qdd")).isZero(0.0));
    const Vec6 G = rt::gravity(gravity_fn(robot), vec6(c.vec("q")));
    INFO("generated " << G.transpose() << "\npublished " << vec6(c.vec("published_expected")).transpose());
    CHECK(rt::max_abs(G - vec6(c.vec("published_expected"))) <= kPublishedTol);
    CHECK(rt::max_relative_difference(G, vec6(c.vec("kdl_rigid_body_only"))) <= kKdlTol);
    ++checked;
  }
  CHECK(checked == 3);
}

TEST_CASE("puma560: published inertia matrices through the generated mass_matrix", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  int checked = 0;
  for (const ReferenceCase& c : published_cases()) {
    if (c.str("quantity") != "M(q) joint-space inertia") continue;
    INFO("case " << c.id() << " (" << c.str("source") << ")");
    REQUIRE(c.flag("published_includes_armature_G2Jm"));
    const Mat6 M = rt::mass_matrix(mass_fn(robot), vec6(c.vec("q")));
    INFO("generated\n" << M << "\npublished\n" << mat6(c.mat("published_expected")));
    CHECK(rt::max_abs(M - mat6(c.mat("published_expected"))) <= kPublishedTol);
    CHECK(rt::max_relative_difference(M, mat6(c.mat("kdl_plus_armature"))) <= kKdlTol);
    ++checked;
  }
  CHECK(checked == 3);
}

// The toolbox's C(q, qd) comes from the symmetric split of the velocity terms
// (C_ij = sum_k c_ijk qd_k, c_ijk = c_ikj), which is unique and equals the Christoffel form the
// contract asks of coriolis_matrix; its product with qd is V.
TEST_CASE("puma560: published Coriolis terms through coriolis_centrifugal and coriolis_matrix", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  int checked = 0;
  for (const ReferenceCase& c : published_cases()) {
    if (!c.has("published_C_times_qd")) continue;
    INFO("case " << c.id() << " (" << c.str("source") << ")");
    const Vec6 q = vec6(c.vec("q")), qd = vec6(c.vec("qd"));
    const Vec6 V = rt::coriolis_centrifugal(coriolis_centrifugal_fn(robot), q, qd);
    const Mat6 C = rt::coriolis_matrix(coriolis_matrix_fn(robot), q, qd);
    INFO("generated V " << V.transpose() << "\npublished C qd " << vec6(c.vec("published_C_times_qd")).transpose());
    CHECK(rt::max_abs(V - vec6(c.vec("published_C_times_qd"))) <= 0.5e-4 * qd.cwiseAbs().sum());
    CHECK(rt::max_relative_difference(V, vec6(c.vec("kdl_Cqd"))) <= kKdlTol);
    INFO("generated C\n" << C << "\npublished C (4 decimals)\n" << mat6(c.mat("published_C_matrix_4dp")));
    CHECK(rt::max_abs(C - mat6(c.mat("published_C_matrix_4dp"))) <= kPublishedTol);
    ++checked;
  }
  CHECK(checked == 2);
}

TEST_CASE("puma560: published forward dynamics through the generated forward_dynamics", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  const ReferenceCase c = file().get("rtbpy_accel");
  INFO("case " << c.id() << " (" << c.str("source") << ")");
  const std::array<double, 3> g = c.gravity();
  REQUIRE((g[0] == 0 && g[1] == 0 && g[2] == -9.81));
  const Vec6 qdd = rt::forward_dynamics(fd_fn(robot), vec6(c.vec("q")), vec6(c.vec("qd")), vec6(c.vec("tau")));
  INFO("generated " << qdd.transpose() << "\npublished " << vec6(c.vec("published_expected_qdd")).transpose());
  CHECK(rt::max_abs(qdd - vec6(c.vec("published_expected_qdd"))) <= kPublishedTol);
  CHECK(rt::max_relative_difference(qdd, vec6(c.vec("kdl_qdd"))) <= 1e-8);
}

TEST_CASE("puma560: stored KDL torque of a generic state through inverse_dynamics", "[codegen][puma560][reference]") {
  const Puma560 robot{};
  const ReferenceCase c = file().get("rtbpy_generic_state");
  const Vec6 tau = generated_tau(robot, c, true);
  INFO("generated " << tau.transpose());
  CHECK(rt::max_relative_difference(tau, vec6(c.vec("kdl_plus_armature_plus_rtb_friction"))) <= kKdlTol);
}

TEST_CASE("puma560_akb: stored KDL values through the generated functions", "[codegen][puma560_akb][reference]") {
  const Puma560Akb robot{};
  int checked = 0;
  for (const ReferenceCase& c : file().cases_with_prefix("akb_")) {
    INFO("case " << c.id() << " (" << c.str("source") << ")");
    if (c.str("quantity") == "M(q) joint-space inertia") {
      const Mat6 M = rt::mass_matrix(mass_fn(robot), vec6(c.vec("q")));
      CHECK(rt::max_relative_difference(M, mat6(c.mat("kdl_rigid_body_only"))) <= kKdlTol);
    } else {
      REQUIRE(c.str("quantity") == "tau = inverse dynamics");
      // puma560_akb.yaml is the rigid-body model (no motor terms).
      const Vec6 tau = generated_tau(robot, c, false);
      INFO("generated " << tau.transpose());
      CHECK(rt::max_relative_difference(tau, vec6(c.vec("kdl_rigid_body_only"))) <= kKdlTol);
    }
    ++checked;
  }
  CHECK(checked == 5);
}
