#pragma once
// Our own deterministic expression printer.
//
// GiNaC orders the operands of sums and products by hash values that change from run to run, so
// nothing is ever printed in GiNaC's order: every sum and product is sorted here by a key that
// depends only on the printed text and the symbol table. Same input, same bytes.

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "symdyn/symbols.hpp"

namespace symdyn {

enum class Style {
  Text,   // terminal: θ̈₁, c₁₂, m₂ l₁², products by spaces
  Latex,  // \ddot{\theta}_{1}, c_{12}
  Json,   // any CAS: qdd1, cos(q1 + q2), '*' and '^'
};

// Shortest decimal text that reads back as the same double ("%.17g" shortened).
std::string format_double(double v);

// Ranks order the factors of a product: parameters first, then trig atoms, then joint
// variables.
inline constexpr int kTrigRank = 5000;
inline constexpr int kJointRank = 9000;

// How a symbol prints in each style (joint variables, trig abbreviations, parameters).
struct SymbolNames {
  std::string text, latex, json;
  int rank = 0;  // order inside a product: parameters, then trig atoms, then joint variables
};

class Printer {
 public:
  Printer(Style style, std::map<std::string, SymbolNames> names) : style_(style), names_(std::move(names)) {}
  std::string print(const GiNaC::ex& e) const;
  // Prints the terms in the order given (each term's sign is pulled out), "0" if all are zero.
  std::string print_sum(const std::vector<GiNaC::ex>& terms) const;
  Style style() const { return style_; }

 private:
  struct Piece {
    std::string text;
    bool negative = false;  // a leading minus sign was pulled out of `text`
  };
  Piece term(const GiNaC::ex& e) const;
  std::string atom(const GiNaC::ex& e) const;  // parenthesised when needed
  std::string number(const GiNaC::numeric& n) const;
  std::string symbol(const GiNaC::symbol& s) const;
  std::string power(const GiNaC::ex& base, const GiNaC::ex& expo) const;
  std::string product(const std::vector<GiNaC::ex>& factors) const;
  int rank(const GiNaC::ex& factor) const;

  Style style_;
  std::map<std::string, SymbolNames> names_;
};

// Unicode subscript digits for text style: "12" -> "₁₂".
std::string subscript(const std::string& digits);

}  // namespace symdyn
