// The operation-count optimizer (symdyn::optimize) on small programs whose best form is known
// by hand: the value must stay the same and the count must reach that form.
#include <catch2/catch.hpp>

#include <ginac/ginac.h>

#include <vector>

#include "symdyn/optimize.hpp"
#include "symdyn/program.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

const GiNaC::symbol a("a"), b("b"), c("c"), s("s"), x("x"), y("y");

symdyn::Program program(const std::vector<std::pair<GiNaC::symbol, ex>>& body,
                        const std::vector<ex>& outputs) {
  symdyn::Program p;
  for (const auto& [lhs, rhs] : body) p.body.push_back({lhs, rhs, ""});
  p.outputs = outputs;
  return p;
}

// The outputs with every temporary substituted, at the given input values (exact rationals).
std::vector<ex> evaluate(const symdyn::Program& p, const GiNaC::exmap& inputs) {
  GiNaC::exmap values = inputs;
  for (const auto& st : p.body) values[st.lhs] = st.rhs.subs(values).expand();
  std::vector<ex> out;
  for (const ex& o : p.outputs) out.push_back(o.subs(values).expand());
  return out;
}

int total(const symdyn::Program& p) {
  const auto ops = symdyn::count_ops(p);
  return ops.mul + ops.add + ops.div;
}

// Both programs agree at several points with c^2 + s^2 = 1 exactly (Pythagorean triples).
void require_same_values(const symdyn::Program& p, const symdyn::Program& q) {
  const std::vector<std::pair<numeric, numeric>> angles = {
      {numeric(3, 5), numeric(4, 5)}, {numeric(-5, 13), numeric(12, 13)},
      {numeric(8, 17), numeric(-15, 17)}, {numeric(1), numeric(0)}};
  int k = 0;
  for (const auto& [cv, sv] : angles) {
    ++k;
    const GiNaC::exmap at = {{c, cv}, {s, sv}, {a, numeric(2 + k, 7)}, {b, numeric(-3, 11 + k)},
                             {x, numeric(5, 3 + k)}, {y, numeric(-7, 2 * k + 1)}};
    const auto want = evaluate(p, at), got = evaluate(q, at);
    REQUIRE(want.size() == got.size());
    for (size_t i = 0; i < want.size(); ++i) CHECK((want[i] - got[i]).is_zero());
  }
}

}  // namespace

TEST_CASE("optimize: cos^2 + sin^2 = 1 shortens sums over the unit pairs it is given") {
  const GiNaC::symbol t0("t0"), t1("t1");
  // t0 = c x and t1 = s x are used twice each, so they are named; 3 t0^2 + 3 t1^2 is 3 x^2.
  const auto p = program({{t0, c * x}, {t1, s * x}},
                         {3 * t0 * t0 + 3 * t1 * t1 + y, t0 * y - t1 * a});
  const auto plain = symdyn::optimize(p);
  const auto reduced = symdyn::optimize(p, "t", {{c, s}});
  require_same_values(p, reduced);
  // 3 x^2 + y (2 mul, 1 add) and c x y - s x a (4 mul, 1 add at most).
  CHECK(total(reduced) < total(plain));
  CHECK(symdyn::count_ops(reduced.outputs[0]).mul + symdyn::count_ops(reduced.outputs[0]).add <= 3);

  // k m c^2 - k m = -k m s^2, and k1 m c^2 + k2 m s^2 + k3 m = (k1 + k3) m + (k2 - k1) m s^2.
  const auto q = program({}, {5 * a * c * c - 5 * a + b, 2 * x * c * c + 7 * x * s * s + 4 * x});
  const auto q_reduced = symdyn::optimize(q, "t", {{c, s}});
  require_same_values(q, q_reduced);
  CHECK(total(q_reduced) < total(symdyn::optimize(q)));

  // Without the pair nothing changes the value: c and s are then independent symbols.
  const GiNaC::exmap free_values = {{c, numeric(2)}, {s, numeric(3)}, {a, numeric(5)},
                                    {b, numeric(7)}, {x, numeric(11)}, {y, numeric(13)}};
  const auto want = evaluate(p, free_values), got = evaluate(plain, free_values);
  for (size_t i = 0; i < want.size(); ++i) CHECK((want[i] - got[i]).is_zero());
}

TEST_CASE("optimize: a sum whose terms all share one coefficient costs one multiplication for it") {
  const GiNaC::symbol t0("t0");
  // t0 = 3 a c + 3 b s, used twice. Best: t0 = 3 (a c + b s) (3 mul, 1 add), then t0 x and
  // t0 y + 2 (2 mul, 1 add): 7 operations (8 with the coefficient on every term).
  const auto p = program({{t0, 3 * a * c + 3 * b * s}}, {t0 * x, t0 * y + 2});
  const auto q = symdyn::optimize(p);
  require_same_values(p, q);
  CHECK(total(q) <= 7);
}

TEST_CASE("optimize: a named sum goes back into users that absorb its terms") {
  const GiNaC::symbol t0("t0");
  // t0 = 40 s + a is used twice, and both users already have an a term (and s merges into one
  // new term): x - a/5 + t0/2 = x + (3/10) a + 20 s, y + 2 a + 3 t0 = y + 5 a + 120 s. Best: no
  // t0 and two sums of three terms (2 mul, 2 add each) = 8 operations; with t0 named, 10.
  const auto p = program({{t0, 40 * s + a}},
                         {x - a / 5 + t0 / 2, y + 2 * a + 3 * t0, t0 * t0 * b});
  const auto q = symdyn::optimize(p, "t", {{c, s}});
  require_same_values(p, q);
  // The third output needs t0 (a square): it stays named there, so only the first two count.
  symdyn::Program first_two = p;
  first_two.outputs.pop_back();
  const auto q2 = symdyn::optimize(first_two, "t", {{c, s}});
  require_same_values(first_two, q2);
  CHECK(total(q2) <= 8);
  CHECK(total(q) <= total(symdyn::optimize(p)));
}

TEST_CASE("optimize: cos^2 + sin^2 = 1 between named squares lets a named sum take two terms") {
  const GiNaC::symbol t0("t0"), t1("t1");
  // t0 = c x, t1 = s x; (c x)^2, (s x)^2 and x^2 each occur twice, so they are named, and so is
  // Q = (c x)^2 + y^2 (a factor of two products). 3 x^2 + y^2 - (s x)^2 is 2 x^2 + (c x)^2 +
  // y^2 = 2 x^2 + Q: 2 operations instead of 4.
  const auto p = program({{t0, c * x}, {t1, s * x}},
                         {(t0 * t0 + y * y) * a, (t0 * t0 + y * y) * b,
                          3 * x * x + y * y - t1 * t1, t1 * t1 * a + x * x * b});
  const auto q = symdyn::optimize(p, "t", {{c, s}});
  require_same_values(p, q);
  const auto out = symdyn::count_ops(q.outputs[2]);
  CHECK(out.mul + out.add <= 2);
  CHECK(total(q) <= 14);
}

TEST_CASE("to_double: bit for bit GiNaC's numeric::to_double, in the fast range and beyond it") {
  // The oracle is GiNaC's own conversion (CLN's correctly rounded double_approx).
  long compared = 0;
  auto same = [&](const numeric& k) {
    ++compared;
    const double fast = symdyn::to_double(k), slow = k.to_double();
    if (fast != slow) FAIL_CHECK(k << ": " << fast << " vs " << slow);
  };
  for (long p = -600; p <= 600; ++p)
    for (long q = 1; q <= 600; q += 7) same(numeric(p) / numeric(q));
  // Decimals as the loaders read them (0.0023 -> 23/10000), near 2^53 and beyond.
  for (const char* text : {"23/10000", "-1/3", "9007199254740991/9007199254740993",
                           "9007199254740993/3", "1/9007199254740992", "123456789012345678901/7",
                           "3/123456789012345678901", "5"})
    same(numeric(text));
  uint64_t state = 88172645463325252ull;  // xorshift: deterministic
  for (int i = 0; i < 200000; ++i) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    const long p = static_cast<long>(state >> (11 + state % 45)) * (state & 1 ? 1 : -1);
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    const long q = static_cast<long>(state >> (11 + state % 45)) + 1;
    same(numeric(p) / numeric(q));
  }
  CHECK(compared > 250000);
}
