// The two-link arm of the seed lecture (robots/lecture_2link.yaml; notes in /work/shared/seeds/).
//
// Modified DH (Craig):   i | alpha_{i-1} | a_{i-1} | d_i | theta_i
//                        1 |     0       |   0     |  0  | theta_1     joint 1 vertical (Z0)
//                        2 |    90 deg   |   l1    |  0  | theta_2
//                        3 |     0       |   l2    |  0  | 0           tool frame, massless
// Point masses m1 at l1 X1 and m2 at l2 X2, zero inertia tensors; gravity along -Z0.
//
// ---- Derivation by hand (Lagrange), independent of the Newton-Euler recursion -----------------
// Frames: X1 = (c1, s1, 0), Z1 = Z0. The origin of {2} is l1 X1 (Dx(a1) along X1), and
//   ^1_2R = Rx(90) Rz(theta2) = [c2 -s2 0; 0 0 -1; s2 c2 0], so X2 = c2 X1 + s2 Z1 and Z2 = -Y1.
// Mass positions in {0}:
//   p1 = l1 (c1, s1, 0),
//   p2 = l1 (c1, s1, 0) + l2 (c1 c2, s1 c2, s2)
//      = cylindrical coordinates (r, phi, z) = (l1 + l2 c2, theta1, l2 s2).
// Kinetic energy: |p1dot|^2 = l1^2 qd1^2,
//   |p2dot|^2 = rdot^2 + r^2 qd1^2 + zdot^2 = l2^2 s2^2 qd2^2 + (l1 + l2 c2)^2 qd1^2 + l2^2 c2^2 qd2^2
//             = (l1 + l2 c2)^2 qd1^2 + l2^2 qd2^2,
//   T = 1/2 [m1 l1^2 + m2 (l1 + l2 c2)^2] qd1^2 + 1/2 m2 l2^2 qd2^2.
// Potential energy (gravity along -Z0): U = m2 g l2 s2 (m1 stays at z = 0).
// Hence M = diag(M11, m2 l2^2) with M11 = m1 l1^2 + m2 (l1 + l2 c2)^2
//         = m1 l1^2 + m2 l1^2 + m2 l2^2 c2^2 + 2 m2 l1 l2 c2,
// and with dM11/dtheta2 = -2 m2 l2 s2 (l1 + l2 c2):
//   tau1 = d/dt(dT/dqd1) - dT/dq1 = M11 qdd1 + (dM11/dtheta2) qd2 qd1
//        = (m1 l1^2 + m2 l1^2 + m2 l2^2 c2^2 + 2 m2 l1 l2 c2) qdd1 - 2 m2 l2 s2 (l1 + l2 c2) qd1 qd2,
//   tau2 = m2 l2^2 qdd2 - 1/2 (dM11/dtheta2) qd1^2 + dU/dtheta2
//        = m2 l2^2 qdd2 + m2 l2 s2 (l1 + l2 c2) qd1^2 + m2 g l2 c2.
// This is the seed's result.
//
// ---- The lecture's Newton-Euler intermediates (frame {2}), rederived ----------------------------
// ^2_1R = (^1_2R)^T = [c2 0 s2; -s2 0 c2; 0 -1 0]; base acceleration ^0vdot_0 = (0, 0, g).
//   ^2w2     = ^2_1R (0, 0, qd1) + qd2 Z2 = (s2 qd1, c2 qd1, qd2)
//   ^2wdot2  = ^2_1R (0, 0, qdd1) + ^2_1R w1 x qd2 Z2 + qdd2 Z2
//            = (s2 qdd1 + c2 qd1 qd2, c2 qdd1 - s2 qd1 qd2, qdd2)
//   ^1vdot2  = wdot1 x P2 + w1 x (w1 x P2) + vdot1 = (-l1 qd1^2, l1 qdd1, g),  P2 = (l1, 0, 0)
//   ^2vdot2  = ^2_1R ^1vdot2 = (-l1 c2 qd1^2 + s2 g, l1 s2 qd1^2 + c2 g, -l1 qdd1)
//   ^2vdotc2 = wdot2 x r + w2 x (w2 x r) + vdot2, r = (l2, 0, 0), w2 x (w2 x r) = w2 (w2.r) - r |w2|^2:
//            = (-(l1 c2 + l2 c2^2) qd1^2 - l2 qd2^2 + s2 g,
//               (l1 s2 + l2 s2 c2) qd1^2 + l2 qdd2 + c2 g,
//               2 l2 s2 qd1 qd2 - (l1 + l2 c2) qdd1).
//   (The handwritten z component is hard to read; -(l1 + l2 c2) qdd1 is what the derivation gives,
//    and it is what tau1 needs: tau1 = m1 l1^2 qdd1 - m2 (l1 + l2 c2) ^2vdotc2_z.)
//   ^1vdotc1 = (-l1 qd1^2, l1 qdd1, g), F1 = m1 ^1vdotc1;   N1 = N2 = 0.
//   tau2 = (r x m2 vdotc2)_z = m2 l2 ^2vdotc2_y, which reproduces tau2 above.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "support/kdl_oracle.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/yaml_loader.hpp"

using GiNaC::ex;
using symdyn::test::Dh;
using symdyn::test::DhRow;
using symdyn::test::KdlOracle;
using Vec = std::vector<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Lecture {
  symdyn::Model model = symdyn::load_yaml_model(SYMDYN_SOURCE_DIR "/robots/lecture_2link.yaml");
  symdyn::SymbolTable sym{model};
  symdyn::Terms terms = symdyn::compute_terms(symdyn::build_tree(model, sym), sym);
  ex p(const char* name) const { return sym.table().at(name); }
  bool zero(const ex& e) const { return symdyn::canonical(e, sym).is_zero(); }
};

// The hand-derived closed form, in doubles.
struct Params {
  double m1 = 1.5, m2 = 0.8, l1 = 0.7, l2 = 0.45, g = 9.81;
};

Vec closed_form_tau(const Params& p, const Vec& q, const Vec& qd, const Vec& qdd) {
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double m11 = p.m1 * p.l1 * p.l1 + p.m2 * p.l1 * p.l1 + p.m2 * p.l2 * p.l2 * c2 * c2 + 2 * p.m2 * p.l1 * p.l2 * c2;
  return {m11 * qdd[0] - 2 * p.m2 * p.l2 * s2 * (p.l1 + p.l2 * c2) * qd[0] * qd[1],
          p.m2 * p.l2 * p.l2 * qdd[1] + p.m2 * p.l2 * s2 * (p.l1 + p.l2 * c2) * qd[0] * qd[0] + p.m2 * p.g * p.l2 * c2};
}

// KDL chain typed in from the DH table above (not read from the model file).
KdlOracle lecture_kdl(const Params& p) {
  DhRow r1, r2;
  r1.alpha = 0;
  r1.a = 0;
  r1.mass = p.m1;
  r1.com = {p.l1, 0, 0};
  r2.alpha = kPi / 2;
  r2.a = p.l1;
  r2.mass = p.m2;
  r2.com = {p.l2, 0, 0};
  return KdlOracle::from_dh(Dh::Modified, {r1, r2}, {0, 0, -p.g});
}

void check_close(const Vec& ours, const Vec& kdl, double rtol = 1e-9) {
  REQUIRE(ours.size() == kdl.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    INFO("entry " << i << ": hand formula " << ours[i] << ", KDL " << kdl[i]);
    CHECK(std::abs(ours[i] - kdl[i]) <= rtol * std::max(1.0, std::abs(kdl[i])));
  }
}

}  // namespace

TEST_CASE("lecture arm: symdyn's tau equals the hand-derived (seed) result exactly") {
  const Lecture r;
  REQUIRE(r.terms.n == 2);
  const ex m1 = r.p("m1"), m2 = r.p("m2"), l1 = r.p("l1"), l2 = r.p("l2"), g = r.p("g");
  const ex c2 = r.sym.c(1), s2 = r.sym.s(1);
  const ex qd1 = r.sym.qd(0), qd2 = r.sym.qd(1), qdd1 = r.sym.qdd(0), qdd2 = r.sym.qdd(1);

  const ex tau1 = (m1 * l1 * l1 + m2 * l1 * l1 + m2 * l2 * l2 * c2 * c2 + 2 * m2 * l1 * l2 * c2) * qdd1 -
                  2 * m2 * l2 * s2 * (l1 + l2 * c2) * qd1 * qd2;
  const ex tau2 = m2 * l2 * l2 * qdd2 + m2 * l2 * s2 * (l1 + l2 * c2) * qd1 * qd1 + m2 * g * l2 * c2;
  CHECK(r.zero(r.terms.tau[0] - tau1));
  CHECK(r.zero(r.terms.tau[1] - tau2));
  // The check can fail: the seed's first coefficient with c2 instead of c2^2 is not tau1.
  CHECK_FALSE(r.zero(r.terms.tau[0] - tau1 + m2 * l2 * l2 * (c2 * c2 - c2) * qdd1));

  SECTION("M, B, C, G term by term") {
    const auto& t = r.terms;
    CHECK(r.zero(t.M(0, 0) - (m1 * l1 * l1 + m2 * GiNaC::pow(l1 + l2 * c2, 2))));
    CHECK(r.zero(t.M(0, 1)));
    CHECK(r.zero(t.M(1, 0)));
    CHECK(r.zero(t.M(1, 1) - m2 * l2 * l2));
    CHECK(r.zero(t.B(0, 0) - (-2 * m2 * l2 * s2 * (l1 + l2 * c2))));
    CHECK(r.zero(t.B(1, 0)));
    CHECK(r.zero(t.C(0, 0)));
    CHECK(r.zero(t.C(0, 1)));
    CHECK(r.zero(t.C(1, 0) - m2 * l2 * s2 * (l1 + l2 * c2)));
    CHECK(r.zero(t.C(1, 1)));
    CHECK(r.zero(t.G[0]));
    CHECK(r.zero(t.G[1] - m2 * g * l2 * c2));
  }

  SECTION("the lecture's Newton-Euler intermediates in frame {2} (and {1})") {
    const auto& L = r.terms.steps;
    REQUIRE(L.size() == 2);
    auto check3 = [&](const symdyn::rt::Vec3<ex>& got, const std::array<ex, 3>& want, const char* what) {
      for (int k = 0; k < 3; ++k) {
        INFO(what << " component " << k << ": got " << got[k] << ", want " << want[k]);
        CHECK(r.zero(got[k] - want[k]));
      }
    };
    check3(L[1].omega, {s2 * qd1, c2 * qd1, qd2}, "^2w2");
    check3(L[1].omega_dot, {s2 * qdd1 + c2 * qd1 * qd2, c2 * qdd1 - s2 * qd1 * qd2, qdd2}, "^2wdot2");
    check3(L[1].v_dot, {-l1 * c2 * qd1 * qd1 + s2 * g, l1 * s2 * qd1 * qd1 + c2 * g, -l1 * qdd1}, "^2vdot2");
    check3(L[1].v_dot_c,
           {-(l1 * c2 + l2 * c2 * c2) * qd1 * qd1 - l2 * qd2 * qd2 + s2 * g,
            (l1 * s2 + l2 * s2 * c2) * qd1 * qd1 + l2 * qdd2 + c2 * g, 2 * l2 * s2 * qd1 * qd2 - (l1 + l2 * c2) * qdd1},
           "^2vdotc2");
    check3(L[0].v_dot_c, {-l1 * qd1 * qd1, l1 * qdd1, g}, "^1vdotc1");
    check3(L[0].F, {-m1 * l1 * qd1 * qd1, m1 * l1 * qdd1, m1 * g}, "^1F1");
    check3(L[1].N, {0, 0, 0}, "^2N2");
  }
}

TEST_CASE("lecture arm: the hand-derived formula agrees with KDL at 20 random states") {
  const Params p;
  const KdlOracle kdl = lecture_kdl(p);
  REQUIRE(kdl.dof() == 2);
  std::mt19937 gen(1115u);  // the lecture's date, 11/15
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-2.0, 2.0);
  for (int k = 0; k < 20; ++k) {
    const Vec q = {angle(gen), angle(gen)}, qd = {rate(gen), rate(gen)}, qdd = {rate(gen), rate(gen)};
    INFO("q = (" << q[0] << ", " << q[1] << "), qd = (" << qd[0] << ", " << qd[1] << "), qdd = (" << qdd[0] << ", "
                 << qdd[1] << ")");
    check_close(closed_form_tau(p, q, qd, qdd), kdl.tau(q, qd, qdd));
    // G and C(q,qd) qd of the formula: tau at qd = qdd = 0, and tau - G at qdd = 0.
    const Vec zero = {0, 0};
    const Vec G = closed_form_tau(p, q, zero, zero);
    check_close(G, kdl.G(q));
    const Vec tq = closed_form_tau(p, q, qd, zero);
    check_close({tq[0] - G[0], tq[1] - G[1]}, kdl.Cqd(q, qd));
    // M column by column: tau(q, 0, e_j) - G.
    const Vec M = kdl.M(q);
    for (int j = 0; j < 2; ++j) {
      Vec e = {0, 0};
      e[j] = 1;
      const Vec col = closed_form_tau(p, q, zero, e);
      check_close({col[0] - G[0], col[1] - G[1]}, {M[0 * 2 + j], M[1 * 2 + j]});
    }
  }
}
