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
#include <vector>

namespace symdyn {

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
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> seen_;  // rhs -> its symbol
  std::string pending_comment_;
};

bool is_trivial(const GiNaC::ex& e);

// Removes the assignments that no output depends on and (if `rename_temps`) renames the
// temporaries t0, t1, ... in order.
Program eliminate_dead_code(const Program& p, const std::string& prefix = "t",
                            bool rename_temps = true);

// Operation count of the program as the C++ printer emits it.
OpCount count_ops(const Program& p);
OpCount count_ops(const GiNaC::ex& e);

}  // namespace symdyn
