// Craig's planar 2R arm (Example 6.6): the symbolic result must equal Craig's closed form,
// eq. (6.60), exactly: tau, and M, B, C, G term by term.

#include <catch2/catch.hpp>

#include "symdyn/inspect.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/terms.hpp"
#include "symdyn/yaml_loader.hpp"

using GiNaC::ex;

namespace {

struct Craig2R {
  symdyn::Model model = symdyn::load_yaml_model(SYMDYN_SOURCE_DIR "/robots/craig_2r.yaml");
  symdyn::SymbolTable sym{model};
  symdyn::SymTree tree = symdyn::build_tree(model, sym);
  symdyn::Terms terms = symdyn::compute_terms(tree, sym);
  ex p(const char* name) const { return sym.table().at(name); }
  bool zero(const ex& e) const { return symdyn::canonical(e, sym).is_zero(); }
};

}  // namespace

TEST_CASE("Craig 2R: tau equals eq. (6.60) exactly") {
  const Craig2R r;
  const ex m1 = r.p("m1"), m2 = r.p("m2"), l1 = r.p("l1"), l2 = r.p("l2"), g = r.p("g");
  const ex c1 = r.sym.c(0), s1 = r.sym.s(0), c2 = r.sym.c(1), s2 = r.sym.s(1);
  const ex qd1 = r.sym.qd(0), qd2 = r.sym.qd(1), qdd1 = r.sym.qdd(0), qdd2 = r.sym.qdd(1);
  const ex c12 = c1 * c2 - s1 * s2;
  const ex tau1 = m2 * l2 * l2 * (qdd1 + qdd2) + m2 * l1 * l2 * c2 * (2 * qdd1 + qdd2) +
                  (m1 + m2) * l1 * l1 * qdd1 - m2 * l1 * l2 * s2 * qd2 * qd2 -
                  2 * m2 * l1 * l2 * s2 * qd1 * qd2 + m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1;
  const ex tau2 = m2 * l1 * l2 * c2 * qdd1 + m2 * l1 * l2 * s2 * qd1 * qd1 + m2 * l2 * g * c12 +
                  m2 * l2 * l2 * (qdd1 + qdd2);
  CHECK(r.zero(r.terms.tau[0] - tau1));
  CHECK(r.zero(r.terms.tau[1] - tau2));
  // The check itself can fail: a wrong sign is not zero.
  CHECK_FALSE(r.zero(r.terms.tau[0] - tau1 + 2 * m2 * l2 * g * c12));

  SECTION("M, B, C, G term by term (Craig eqs. 6.60-6.63)") {
    const auto& t = r.terms;
    CHECK(r.zero(t.M(0, 0) - (m2 * l2 * l2 + 2 * m2 * l1 * l2 * c2 + (m1 + m2) * l1 * l1)));
    CHECK(r.zero(t.M(0, 1) - (m2 * l2 * l2 + m2 * l1 * l2 * c2)));
    CHECK(r.zero(t.M(1, 0) - (m2 * l2 * l2 + m2 * l1 * l2 * c2)));
    CHECK(r.zero(t.M(1, 1) - m2 * l2 * l2));
    CHECK(r.zero(t.B(0, 0) - (-2 * m2 * l1 * l2 * s2)));
    CHECK(r.zero(t.B(1, 0)));
    CHECK(r.zero(t.C(0, 0)));
    CHECK(r.zero(t.C(0, 1) - (-m2 * l1 * l2 * s2)));
    CHECK(r.zero(t.C(1, 0) - m2 * l1 * l2 * s2));
    CHECK(r.zero(t.C(1, 1)));
    CHECK(r.zero(t.G[0] - (m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1)));
    CHECK(r.zero(t.G[1] - m2 * l2 * g * c12));
  }
}

TEST_CASE("Craig 2R: inspect prints c12 and the textbook grouping") {
  const Craig2R r;
  const std::string text = symdyn::inspect(r.model, r.tree, r.sym, r.terms, {});
  CHECK(text.find("c₁₂") != std::string::npos);
  CHECK(text.find("G₂ = m₂ l₂ g c₁₂") != std::string::npos);
  CHECK(text.find("B₁,₁₂ = -2 m₂ l₁ l₂ s₂") != std::string::npos);
}
