#include "symdyn/printer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <tuple>

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

std::string format_double(double v) {
  if (v == 0) return "0";
  char buf[64];
  // The shortest %.*g that reads back as v. No decimal with fewer significant digits than
  // the shortest round-trip one (std::to_chars) reads back, so the search starts there.
  int start;
  {
    char sci[64];
    const auto r = std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific);
    const char* e = std::find(sci, r.ptr, 'e');
    const char* first = sci;
    start = static_cast<int>(std::count_if(first, e, [](char c) { return c >= '0' && c <= '9'; }));
  }
  for (int prec = std::max(start, 1); prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string subscript(const std::string& digits) {
  static const char* const sub[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (char ch : digits) out += (ch >= '0' && ch <= '9') ? sub[ch - '0'] : std::string(1, ch);
  return out;
}

namespace {

// Exact decimal text of p/q when q = 2^a 5^b and the result is short; empty otherwise.
std::string terminating_decimal(const GiNaC::numeric& r) {
  const GiNaC::numeric num = r.numer(), den = r.denom();
  GiNaC::numeric d = den;
  int twos = 0, fives = 0;
  while (GiNaC::irem(d, 2).is_zero()) d = GiNaC::iquo(d, 2), ++twos;
  while (GiNaC::irem(d, 5).is_zero()) d = GiNaC::iquo(d, 5), ++fives;
  if (d != 1) return "";
  const int digits = std::max(twos, fives);
  if (digits > 18) return "";
  GiNaC::numeric scaled = num * GiNaC::numeric(10).power(digits) / den;  // an integer
  const bool neg = scaled.is_negative();
  if (neg) scaled = -scaled;
  std::ostringstream os;
  os << scaled;
  std::string s = os.str();
  if (digits > 0) {
    if (static_cast<int>(s.size()) <= digits) s = std::string(digits - s.size() + 1, '0') + s;
    s.insert(s.size() - digits, ".");
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return (neg ? "-" : "") + s;
}

bool is_negative_number(const ex& e) {
  return is_a<GiNaC::numeric>(e) && ex_to<GiNaC::numeric>(e).is_real() &&
         ex_to<GiNaC::numeric>(e).is_negative();
}

}  // namespace

std::string Printer::number(const GiNaC::numeric& n) const {
  if (n.is_integer()) {
    std::ostringstream os;
    os << n;
    return os.str();
  }
  if (n.is_rational()) {
    std::string dec = terminating_decimal(n);
    if (!dec.empty()) return dec;
    if (style_ == Style::Json) {
      std::ostringstream os;
      os << n.numer() << "/" << n.denom();
      return os.str();
    }
  }
  return format_double(n.to_double());
}

std::string Printer::symbol(const GiNaC::symbol& s) const {
  auto it = names_.find(s.get_name());
  if (it == names_.end()) return s.get_name();
  switch (style_) {
    case Style::Text: return it->second.text;
    case Style::Latex: return it->second.latex;
    case Style::Json: return it->second.json;
  }
  return s.get_name();
}

int Printer::rank(const ex& f) const {
  const ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
  if (is_a<GiNaC::symbol>(base)) {
    auto it = names_.find(ex_to<GiNaC::symbol>(base).get_name());
    return it == names_.end() ? 1 << 20 : it->second.rank;
  }
  if (is_a<GiNaC::function>(base)) return 1 << 19;
  if (is_a<GiNaC::add>(base)) {
    // (m1 + m2) l1 g c1 as Craig writes it, but m2 l2 s2 (l1 + l2 c2) as the lecture does: a
    // sum with trigonometric atoms goes last.
    bool trig = false;
    for (GiNaC::const_preorder_iterator it = base.preorder_begin(); it != base.preorder_end(); ++it)
      if (is_a<GiNaC::symbol>(*it)) {
        auto n = names_.find(ex_to<GiNaC::symbol>(*it).get_name());
        if (n != names_.end() && n->second.rank >= kTrigRank && n->second.rank < kJointRank)
          trig = true;
      }
    return trig ? kJointRank - 1 : -1;
  }
  return 1 << 21;
}

std::string Printer::power(const ex& base, const ex& expo) const {
  if (expo == GiNaC::numeric(1, 2)) {
    return style_ == Style::Latex ? "\\sqrt{" + print(base) + "}" : "sqrt(" + print(base) + ")";
  }
  std::string b = atom(base);
  std::string e = is_a<GiNaC::numeric>(expo) ? number(ex_to<GiNaC::numeric>(expo)) : atom(expo);
  if (style_ == Style::Text) {
    static const char* const sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    if (e.size() == 1 && e[0] >= '0' && e[0] <= '9') return b + sup[e[0] - '0'];
    return b + "^" + e;
  }
  if (style_ == Style::Latex) return b + "^{" + e + "}";
  return b + "^" + (e.find_first_of("/-") != std::string::npos ? "(" + e + ")" : e);
}

std::string Printer::atom(const ex& e) const {
  if (is_a<GiNaC::add>(e)) return (style_ == Style::Latex ? "\\left(" : "(") + print(e) +
                                  (style_ == Style::Latex ? "\\right)" : ")");
  if (is_a<GiNaC::mul>(e) || is_negative_number(e) ||
      (is_a<GiNaC::numeric>(e) && !ex_to<GiNaC::numeric>(e).is_integer() &&
       style_ == Style::Json && number(ex_to<GiNaC::numeric>(e)).find('/') != std::string::npos))
    return "(" + print(e) + ")";
  return print(e);
}

std::string Printer::product(const std::vector<ex>& factors) const {
  std::vector<std::tuple<int, std::string>> keyed;
  for (const ex& f : factors) keyed.emplace_back(rank(f), atom(f));
  std::sort(keyed.begin(), keyed.end());
  const std::string sep = style_ == Style::Json ? "*" : (style_ == Style::Latex ? "\\," : " ");
  std::string out;
  for (const auto& [r, s] : keyed) out += (out.empty() ? "" : sep) + s;
  return out;
}

Printer::Piece Printer::term(const ex& e) const {
  if (is_a<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    if (n.is_real() && n.is_negative()) return {number(-n), true};
    return {number(n), false};
  }
  // A product, or a lone power with a negative exponent (1/(l1 + l2)), which prints as the
  // one-factor quotient "1/(l1 + l2)": print() sends such a power here, so it must not go back.
  const bool quotient = is_a<GiNaC::power>(e) && is_negative_number(e.op(1));
  if (!is_a<GiNaC::mul>(e) && !quotient) return {print(e), false};
  GiNaC::numeric coeff = 1;
  std::vector<ex> num, den;
  const size_t factors = quotient ? 1 : e.nops();
  for (size_t i = 0; i < factors; ++i) {
    const ex f = quotient ? e : e.op(i);
    if (is_a<GiNaC::numeric>(f)) {
      coeff *= ex_to<GiNaC::numeric>(f);
    } else if (is_a<GiNaC::power>(f) && is_negative_number(f.op(1))) {
      den.push_back(GiNaC::pow(f.op(0), -f.op(1)));
    } else {
      num.push_back(f);
    }
  }
  Piece p;
  p.negative = coeff.is_real() && coeff.is_negative();
  if (p.negative) coeff = -coeff;
  std::string top;
  // A rational coefficient p/q with a short numerator prints as "p/q" in front only in JSON.
  if (coeff != 1 || num.empty()) {
    top = number(coeff);
    if (style_ == Style::Json && top.find('/') != std::string::npos && !num.empty())
      top = "(" + top + ")";
  }
  if (!num.empty()) {
    const std::string rest = product(num);
    const std::string sep = style_ == Style::Json ? "*" : (style_ == Style::Latex ? "\\," : " ");
    top = top.empty() ? rest : top + sep + rest;
  }
  if (den.empty()) {
    p.text = top;
  } else {
    const std::string bottom = den.size() == 1 && !is_a<GiNaC::mul>(den[0]) ? atom(den[0])
                                                                            : "(" + product(den) + ")";
    p.text = style_ == Style::Latex ? "\\frac{" + top + "}{" + product(den) + "}" : top + "/" + bottom;
  }
  return p;
}

std::string Printer::print_sum(const std::vector<ex>& terms) const {
  std::string out;
  for (const ex& t : terms) {
    if (t.is_zero()) continue;
    const Piece p = term(t);
    if (out.empty())
      out = (p.negative ? "-" : "") + p.text;
    else
      out += (p.negative ? " - " : " + ") + p.text;
  }
  return out.empty() ? "0" : out;
}

std::string Printer::print(const ex& e) const {
  if (is_a<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    return n.is_real() && n.is_negative() ? "-" + number(-n) : number(n);
  }
  if (is_a<GiNaC::symbol>(e)) return symbol(ex_to<GiNaC::symbol>(e));
  if (e == GiNaC::Pi) return style_ == Style::Latex ? "\\pi" : (style_ == Style::Text ? "π" : "pi");
  if (is_a<GiNaC::power>(e)) {
    if (is_negative_number(e.op(1))) return term(e).text;
    return power(e.op(0), e.op(1));
  }
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    std::string args;
    for (size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + print(e.op(i));
    if (style_ == Style::Latex) return "\\" + name + "\\left(" + args + "\\right)";
    return name + "(" + args + ")";
  }
  if (is_a<GiNaC::mul>(e)) {
    Piece p = term(e);
    return (p.negative ? "-" : "") + p.text;
  }
  if (is_a<GiNaC::add>(e)) {
    // Sort terms by (number of joint-variable factors, printed text) so that the order is fixed.
    std::vector<std::tuple<std::string, Piece>> pieces;
    for (size_t i = 0; i < e.nops(); ++i) {
      Piece p = term(e.op(i));
      pieces.emplace_back(p.text, p);
    }
    std::sort(pieces.begin(), pieces.end(),
              [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    // Constant terms last, the way Craig writes them.
    std::stable_partition(pieces.begin(), pieces.end(), [](const auto& a) {
      const std::string& t = std::get<0>(a);
      return t.find_first_not_of("0123456789./") != std::string::npos;
    });
    std::string out;
    for (const auto& [key, p] : pieces) {
      if (out.empty())
        out = (p.negative ? "-" : "") + p.text;
      else
        out += (p.negative ? " - " : " + ") + p.text;
    }
    return out;
  }
  std::ostringstream os;  // relational, lists: not expected in our expressions
  os << e;
  return os.str();
}

}  // namespace symdyn
