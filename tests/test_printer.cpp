// The C++ printer's balanced form (CppPrinter::print_scheduled): the same value as the
// expression, checked by parsing the printed text back into GiNaC, and the shorter chain it
// promises. And the equation printer (symdyn::Printer, inspect's) on a lone reciprocal.
#include <catch2/catch.hpp>

#include <ginac/ginac.h>

#include <regex>
#include <vector>
#include <string>

#include "symdyn/cpp_printer.hpp"
#include "symdyn/printer.hpp"

namespace {

using GiNaC::ex;

const GiNaC::symbol a("a"), b("b"), c("c"), d("d"), t("t"), u("u");

// The printed C++ back as an expression: Scalar(k) is k.
ex parse_back(const std::string& text) {
  GiNaC::symtab table;
  for (const auto& s : {a, b, c, d, t, u}) table[s.get_name()] = s;
  GiNaC::parser reader(table, true);
  return reader(std::regex_replace(text, std::regex("Scalar\\("), "("));
}

struct Printed {
  std::string text;
  int depth;
};

Printed scheduled(const ex& e, int t_depth = 0) {
  symdyn::CppPrinter pr({});
  pr.set_depth("t", t_depth);
  Printed p;
  p.text = pr.print_scheduled(e, p.depth);
  return p;
}

}  // namespace

TEST_CASE("the scheduled printer keeps the value and balances sums and products") {
  SECTION("four ready operands: two levels instead of a chain of three") {
    const auto p = scheduled(a + b + c + d);
    CHECK(p.text == "a + b + (c + d)");
    CHECK(p.depth == 2);
  }
  SECTION("an operand that is ready late is added last (printed first, as the left operand)") {
    const auto p = scheduled(a + b + c + t, 5);
    CHECK(p.depth == 6);
    CHECK(p.text == "t + (a + b + c)");
  }
  SECTION("signs: subtractions where a term is negative, one minus for an all-negative sum") {
    CHECK(scheduled(a - b - c - d).text == "a - b - (c + d)");
    CHECK(scheduled(-a - b).text == "-(a + b)");
    CHECK(scheduled(-2 * a * b).text == "-Scalar(2)*a*b");
  }
  SECTION("products: the coefficient meets the first-ready factor") {
    const auto p = scheduled(3 * a * b * t, 4);
    CHECK(p.depth == 5);
    CHECK(p.text == "t*(Scalar(3)*a*b)");
  }
  SECTION("every printed form parses back to the same expression") {
    const ex cases[] = {
        a + b + c + d,
        a - b - c - d,
        -a - b + 2 * c * d,
        -(a + b) * (c - d),
        ex(3) / 8 * a * (b - c) * (c + 2 * d) - t,
        GiNaC::pow(a - b, 2) * c - GiNaC::pow(-a - b, 3),
        a / (b + c) - d / (t * u),
        -GiNaC::pow(c + d, -1) + GiNaC::sqrt(a * a + b),
        (a + b) * (c + d) * (t - u) - (a - b) * u,
    };
    for (const ex& e : cases)
      for (int depth : {0, 3, 9}) {
        const auto p = scheduled(e, depth);
        INFO(e << " printed as " << p.text);
        CHECK((parse_back(p.text) - e).expand().is_zero());
      }
  }
}

TEST_CASE("CppPrinter::depth is the depth print_scheduled reports, without printing") {
  // Sums, products with coefficients and denominators, powers, sqrt, functions and symbols
  // that are ready late, nested.
  const std::vector<ex> cases = {
      a + b + c + d,
      a + b + c + t,
      3 * a * b * t,
      -2 * a * b + c * d - t,
      (a + b) * (c - d) * t + u * u * u,
      (a + t) / (b * c) + GiNaC::sqrt(a * b + c),
      GiNaC::pow(a + b, 2) * c - GiNaC::pow(t, -1) + GiNaC::sin(a * b + t) * d,
      ((a * b + c) * (t * u + d) + a) * ((b - c) * u + 7 * t) / (a + u),
      5 * (a * (b * (c * (d * (t + u) + 1) + 2) + 3) + 4),
  };
  for (int t_depth : {0, 1, 3, 9})
    for (const ex& e : cases) {
      symdyn::CppPrinter pr({});
      pr.set_depth("t", t_depth);
      pr.set_depth("u", t_depth / 2);
      int printed = -1;
      pr.print_scheduled(e, printed);
      INFO(e << " with t at depth " << t_depth);
      CHECK(pr.depth(e) == printed);
    }
}

TEST_CASE("the equation printer prints a lone reciprocal as a quotient in every style") {
  // print() of a power with a negative exponent and term() sent it to each other without end (a
  // stack overflow: `inspect` of a model with com: [1/(l1 + l2), 0, 0] crashed). Expected texts
  // written by hand.
  const GiNaC::symbol l1("l1"), l2("l2");
  const ex r = GiNaC::pow(l1 + l2, -1), r2 = GiNaC::pow(l1 + l2, -2), s = GiNaC::pow(l1, GiNaC::numeric(-1, 2));
  const symdyn::Printer json(symdyn::Style::Json, {}), text(symdyn::Style::Text, {}),
      latex(symdyn::Style::Latex, {});
  CHECK(json.print(r) == "1/(l1 + l2)");
  CHECK(json.print(r2) == "1/(l1 + l2)^2");
  CHECK(json.print(s) == "1/sqrt(l1)");
  CHECK(json.print(-r) == "-1/(l1 + l2)");
  CHECK(json.print(0.01 + r2).find("1/(l1 + l2)^2") != std::string::npos);  // in GiNaC's order
  CHECK(latex.print(r) == "\\frac{1}{\\left(l1 + l2\\right)}");  // no names given: l1 as it is
  CHECK(text.print(r) == "1/(l1 + l2)");
}
