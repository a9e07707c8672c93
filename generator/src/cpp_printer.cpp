#include "symdyn/cpp_printer.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "symdyn/printer.hpp"
#include "symdyn/program.hpp"

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

const std::string& CppPrinter::decimal(double v) const {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  auto it = decimals_.find(bits);
  if (it == decimals_.end()) it = decimals_.emplace(bits, format_double(v)).first;
  return it->second;
}

std::string CppPrinter::number(const GiNaC::numeric& n) const {
  if (!n.is_real()) throw std::logic_error("complex number in generated code");
  // An integer that fits a long is printed exactly; a larger one (no integer literal holds it)
  // as the nearest double, as every other number.
  static const GiNaC::numeric kLong(1000000000000000000L);
  const std::string s = n.is_integer() && GiNaC::abs(n) < kLong ? std::to_string(n.to_long())
                                                                : decimal(symdyn::to_double(n));
  return "Scalar(" + s + ")";
}

std::string CppPrinter::factor(const ex& e) const {
  if (isa<GiNaC::add>(e)) return "(" + print(e) + ")";
  const std::string s = print(e);
  if (!s.empty() && s[0] == '-') return "(" + s + ")";
  return s;
}

namespace {

// A product as coefficient * (factors) / (denominators); the denominators with positive powers.
void split_product(const ex& e, GiNaC::numeric& k, std::vector<ex>& num, std::vector<ex>& den) {
  k = 1;
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex f = e.op(i);
    if (isa<GiNaC::numeric>(f)) {
      k *= ex_to<GiNaC::numeric>(f);
    } else if (isa<GiNaC::power>(f) && isa<GiNaC::numeric>(f.op(1)) &&
               ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
      den.push_back(GiNaC::pow(f.op(0), -f.op(1)));
    } else {
      num.push_back(f);
    }
  }
}

}  // namespace

CppPrinter::Term CppPrinter::term(const ex& e) const {
  if (isa<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    if (n.is_negative()) return {number(-n), true};
    return {number(n), false};
  }
  if (!isa<GiNaC::mul>(e)) return {print(e), false};
  GiNaC::numeric k;
  std::vector<ex> num_ex, den_ex;
  split_product(e, k, num_ex, den_ex);
  std::vector<std::string> num, den;
  for (const ex& f : num_ex) num.push_back(factor(f));
  for (const ex& f : den_ex) den.push_back(factor(f));
  Term t;
  t.negative = k.is_negative();
  if (t.negative) k = -k;
  std::sort(num.begin(), num.end());
  std::sort(den.begin(), den.end());
  if (k != 1 || num.empty()) num.insert(num.begin(), number(k));
  for (size_t i = 0; i < num.size(); ++i) t.text += (i ? "*" : "") + num[i];
  if (!den.empty()) {
    std::string d;
    for (size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
    t.text += "/" + (den.size() > 1 ? "(" + d + ")" : d);
  }
  return t;
}

std::string CppPrinter::print(const ex& e) const {
  if (isa<GiNaC::symbol>(e)) {
    const std::string name = ex_to<GiNaC::symbol>(e).get_name();
    auto it = names_.find(name);
    return it == names_.end() ? name : it->second;
  }
  if (isa<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    return n.is_negative() ? "-" + number(-n) : number(n);
  }
  if (isa<GiNaC::constant>(e) && e.is_equal(GiNaC::Pi)) return "Scalar(3.141592653589793)";
  if (isa<GiNaC::add>(e)) {
    std::vector<Term> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(term(e.op(i)));
    std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
      if (a.negative != b.negative) return !a.negative;  // a positive term first
      return a.text < b.text;
    });
    std::string out;
    for (const Term& t : terms) {
      if (out.empty())
        out = (t.negative ? "-" : "") + t.text;
      else
        out += (t.negative ? " - " : " + ") + t.text;
    }
    return out;
  }
  if (isa<GiNaC::mul>(e)) {
    const Term t = term(e);
    return (t.negative ? "-" : "") + t.text;
  }
  if (isa<GiNaC::power>(e)) {
    const ex b = e.op(0), x = e.op(1);
    if (x == GiNaC::numeric(1, 2)) return "sqrt(" + print(b) + ")";
    if (isa<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_integer()) {
      const int k = ex_to<GiNaC::numeric>(x).to_int();
      const std::string f = factor(b);
      std::string p;
      for (int i = 0; i < std::abs(k); ++i) p += (i ? "*" : "") + f;
      if (k > 0) return k > 1 ? "(" + p + ")" : p;
      return "Scalar(1)/" + (std::abs(k) > 1 ? "(" + p + ")" : p);
    }
    if (x == GiNaC::numeric(-1, 2)) return "Scalar(1)/sqrt(" + print(b) + ")";
    // Any other power (l1^(1/3), l1^l2): only in functions of the parameters.
    if (isa<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_rational())
      return "pow(" + print(b) + ", " + number(ex_to<GiNaC::numeric>(x).numer()) + "/" +
             number(ex_to<GiNaC::numeric>(x).denom()) + ")";
    return "pow(" + print(b) + ", " + print(x) + ")";
  }
  if (isa<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    std::string args;
    for (size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + print(e.op(i));
    if (name == "abs") return "abs(" + args + ")";
    return name + "(" + args + ")";
  }
  throw std::logic_error("unsupported expression in generated code");
}

// Combines operands pairwise, the two shallowest first (ties by text, for determinism).
CppPrinter::Node CppPrinter::huffman(std::vector<Node> nodes,
                                     const std::function<Node(const Node&, const Node&)>& combine) {
  auto less = [](const Node& a, const Node& b) {
    return a.depth != b.depth ? a.depth < b.depth : a.text < b.text;
  };
  while (nodes.size() > 1) {
    std::sort(nodes.begin(), nodes.end(), less);
    Node c = combine(nodes[0], nodes[1]);
    nodes.erase(nodes.begin(), nodes.begin() + 2);
    nodes.push_back(std::move(c));
  }
  return nodes.front();
}

std::string CppPrinter::signed_text(const Node& n) const {
  if (!n.negative) return n.text;
  return n.op == '+' ? "-(" + n.text + ")" : "-" + n.text;
}

CppPrinter::Node CppPrinter::schedule(const ex& e) const {
  if (isa<GiNaC::symbol>(e)) {
    const std::string name = ex_to<GiNaC::symbol>(e).get_name();
    auto d = depth_.find(name);
    return {print(e), d == depth_.end() ? 0 : d->second, false, 0};
  }
  if (isa<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    return {number(n.is_negative() ? -n : n), 0, n.is_negative(), 0};
  }
  if (isa<GiNaC::constant>(e)) return {print(e), 0, false, 0};
  auto operand = [](const Node& n, bool right, char op) {
    const bool wrap = n.op == '+' ? op != '+' || right : right && n.op != 0 && op != '+';
    return wrap ? "(" + n.text + ")" : n.text;
  };
  if (isa<GiNaC::add>(e)) {
    std::vector<Node> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(schedule(e.op(i)));
    return huffman(std::move(terms), [&](const Node& x, const Node& y) {
      // The later-ready operand on the left, so that a chain reads left to right.
      const Node& a = y.depth > x.depth ? y : x;
      const Node& b = y.depth > x.depth ? x : y;
      Node c;
      c.op = '+';
      c.depth = std::max(a.depth, b.depth) + 1;
      if (a.negative == b.negative) {
        c.text = operand(a, false, '+') + " + " + operand(b, true, '+');
        c.negative = a.negative;
      } else {
        const Node& pos = a.negative ? b : a;
        const Node& neg = a.negative ? a : b;
        c.text = operand(pos, false, '+') + " - " + operand(neg, true, '+');
      }
      return c;
    });
  }
  auto product = [&](const std::vector<Node>& factors) {
    return huffman(factors, [&](const Node& x, const Node& y) {
      const Node& a = y.depth > x.depth ? y : x;
      const Node& b = y.depth > x.depth ? x : y;
      return Node{operand(a, false, '*') + "*" + operand(b, true, '*'),
                  std::max(a.depth, b.depth) + 1, a.negative != b.negative, '*'};
    });
  };
  if (isa<GiNaC::mul>(e)) {
    GiNaC::numeric k;
    std::vector<ex> num_ex, den_ex;
    split_product(e, k, num_ex, den_ex);
    std::vector<Node> num, den;
    for (const ex& f : num_ex) num.push_back(schedule(f));
    for (const ex& f : den_ex) den.push_back(schedule(f));
    const bool negative = k.is_negative();
    if (negative) k = -k;
    if (k != 1 || num.empty()) num.push_back({number(k), 0, false, 0});
    Node r = product(num);
    if (!den.empty()) {
      const Node d = product(den);
      r = {operand(r, false, '/') + "/" + operand(d, true, '/'), std::max(r.depth, d.depth) + 4,
           r.negative != d.negative, '/'};
    }
    r.negative = r.negative != negative;
    return r;
  }
  if (isa<GiNaC::power>(e)) {
    const ex b = e.op(0), x = e.op(1);
    if (isa<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_pos_integer()) {
      const Node f = schedule(b);
      const int k = ex_to<GiNaC::numeric>(x).to_int();
      std::string p;
      for (int i = 0; i < k; ++i) p += (i ? "*" : "") + operand(f, i > 0, '*');
      return {k > 1 ? "(" + p + ")" : p, f.depth + k - 1, f.negative && k % 2 == 1, 0};
    }
  }
  // sqrt, reciprocal powers and functions: arguments scheduled, the call as print() has it.
  const std::string s = print(e);
  int d = 0;
  for (size_t i = 0; i < e.nops(); ++i) d = std::max(d, schedule(e.op(i)).depth);
  return {s, d + 8, false, 0};
}

// The depth schedule() gives, without the text: the pairing takes the two shallowest operands
// first, and the depths it makes do not depend on which of equally deep operands it takes.
int CppPrinter::depth(const ex& e) const {
  if (isa<GiNaC::symbol>(e)) {
    auto d = depth_.find(ex_to<GiNaC::symbol>(e).get_name());
    return d == depth_.end() ? 0 : d->second;
  }
  if (isa<GiNaC::numeric>(e) || isa<GiNaC::constant>(e)) return 0;
  auto paired = [](std::vector<int>& d) {  // huffman() on the depths alone
    std::make_heap(d.begin(), d.end(), std::greater<>());
    while (d.size() > 1) {
      std::pop_heap(d.begin(), d.end(), std::greater<>());
      d.pop_back();
      std::pop_heap(d.begin(), d.end(), std::greater<>());
      d.back() += 1;  // max of the two, the second being the deeper, + 1
      std::push_heap(d.begin(), d.end(), std::greater<>());
    }
    return d.front();
  };
  if (isa<GiNaC::add>(e)) {
    std::vector<int> d;
    for (size_t i = 0; i < e.nops(); ++i) d.push_back(depth(e.op(i)));
    return paired(d);
  }
  if (isa<GiNaC::mul>(e)) {
    GiNaC::numeric k;
    std::vector<ex> num_ex, den_ex;
    split_product(e, k, num_ex, den_ex);
    std::vector<int> num, den;
    for (const ex& f : num_ex) num.push_back(depth(f));
    for (const ex& f : den_ex) den.push_back(depth(f));
    if ((k.is_negative() ? -k : k) != 1 || num.empty()) num.push_back(0);
    int r = paired(num);
    if (!den.empty()) r = std::max(r, paired(den)) + 4;
    return r;
  }
  if (isa<GiNaC::power>(e)) {
    const ex x = e.op(1);
    if (isa<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_pos_integer())
      return depth(e.op(0)) + ex_to<GiNaC::numeric>(x).to_int() - 1;
  }
  int d = 0;
  for (size_t i = 0; i < e.nops(); ++i) d = std::max(d, depth(e.op(i)));
  return d + 8;
}

std::string CppPrinter::print_scheduled(const ex& e, int& depth) const {
  const Node n = schedule(e);
  depth = n.depth;
  return signed_text(n);
}

}  // namespace symdyn
