#pragma once
// C++ expression printer for generated code (never GiNaC's csrc printer).
//
//  * numbers print as `Scalar(v)` with the shortest decimal that reads back as the same double;
//  * x^2 prints as `x*x`, x^-1 as a division, sqrt(x) as `sqrt(x)`;
//  * operands are sorted by their printed text, so the output is deterministic.

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace symdyn {

class CppPrinter {
 public:
  // `names`: symbol name -> C++ text (e.g. "qd1" -> "qd[0]", "l1" -> "p.l1").
  explicit CppPrinter(std::map<std::string, std::string> names) : names_(std::move(names)) {}
  std::string print(const GiNaC::ex& e) const;

 private:
  struct Term {
    std::string text;
    bool negative = false;
  };
  Term term(const GiNaC::ex& e) const;
  std::string factor(const GiNaC::ex& e) const;  // parenthesised when needed
  std::string number(const GiNaC::numeric& n) const;
  std::map<std::string, std::string> names_;
};

}  // namespace symdyn
