#pragma once
// A straight-line program: ordered assignments t_k = expr over the inputs and earlier t's,
// and a list of outputs. This is what the symbolic Newton-Euler produces for code generation.
//
// `ProgramBuilder` is the `bind` hook of the customized Newton-Euler: every non-trivial
// intermediate becomes a fresh symbol, and an expression that was bound before gets the same
// symbol back (common subexpressions are shared at bind time, across several runs of the
// iteration in one function). Exact zeros and ones never get a symbol: GiNaC folds them.

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace symdyn {

// GiNaC::is_a<T>(e), without its dynamic_cast (a walk of the class hierarchy and a string
// comparison per class: the generator's hottest type test). Every GiNaC class has one static
// registration record, so an exact match is a pointer comparison. Sums, products, powers,
// numbers and constants have no subclasses in GiNaC, and symbol's (realsymbol, possymbol) share
// its record;
// for any other T (function has fderivative), a mismatch falls back to is_a.
template <class T>
bool isa(const GiNaC::ex& e) {
  const GiNaC::basic& b = GiNaC::ex_to<GiNaC::basic>(e);
  if (&b.get_class_info() == &T::get_class_info_static()) return true;
  if constexpr (std::is_same_v<T, GiNaC::add> || std::is_same_v<T, GiNaC::mul> ||
                std::is_same_v<T, GiNaC::power> || std::is_same_v<T, GiNaC::numeric> ||
                std::is_same_v<T, GiNaC::symbol> || std::is_same_v<T, GiNaC::constant>)
    return false;
  else
    return GiNaC::is_a<T>(e);
}

struct Assignment {
  GiNaC::symbol lhs;
  GiNaC::ex rhs;
  std::string comment;  // e.g. "Link 2, outward"; printed before the first statement of a block
};

struct Program {
  std::vector<Assignment> body;
  std::vector<GiNaC::ex> outputs;
};

struct OpCount {
  int mul = 0, add = 0, div = 0, trig = 0, sqrt = 0;
  int total_arith() const { return mul + add + div; }
  OpCount& operator+=(const OpCount& o) {
    mul += o.mul, add += o.add, div += o.div, trig += o.trig, sqrt += o.sqrt;
    return *this;
  }
};

class ProgramBuilder {
 public:
  explicit ProgramBuilder(std::string prefix = "t") : prefix_(std::move(prefix)) {}

  // Names `e` (if it is not a number, a symbol or minus a symbol) and returns the name.
  GiNaC::ex operator()(const GiNaC::ex& e);
  // The comment attached to the next bound statement ("Link 2, outward").
  void section(const std::string& comment) { pending_comment_ = comment; }
  void section(int link, bool outward) {
    section("Link " + std::to_string(link + 1) + (outward ? ", outward" : ", inward"));
  }

  // Finishes the program with `outputs`: unused assignments are removed (dead code).
  Program finish(const std::vector<GiNaC::ex>& outputs) const;

 private:
  std::string prefix_;
  std::vector<Assignment> body_;
  // rhs -> its symbol; lookups only (never iterated)
  std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> seen_;
  std::string pending_comment_;
};

bool is_trivial(const GiNaC::ex& e);

// k.to_double(), bit for bit, about three times faster for the rationals the optimizer meets
// (numerator and denominator of at most 53 bits: one IEEE division of exact operands, which
// rounds correctly as CLN does); any other number takes to_double().
double to_double(const GiNaC::numeric& k);

// Removes the assignments that no output depends on and (if `rename_temps`) renames the
// temporaries t0, t1, ... in order.
Program eliminate_dead_code(const Program& p, const std::string& prefix = "t",
                            bool rename_temps = true);

// Operation count of the program as the C++ printer emits it.
OpCount count_ops(const Program& p);
OpCount count_ops(const GiNaC::ex& e);

}  // namespace symdyn
