#pragma once
// The symbol table of one model: joint variables, trig abbreviations and parameters.
//
// GiNaC symbols are compared by identity, not by name, so every stage takes the same table by
// reference; nothing is looked up by name twice.
//
// Names:  q1..qn, qd1..qdn, qdd1..qddn  joint position, velocity, acceleration (1-based, as Craig)
//         c1..cn, s1..sn                 cos(theta_i), sin(theta_i) of revolute joint i
//         the model's symbolic parameters, by their own names (assumed real and positive).

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "symdyn/model.hpp"

namespace symdyn {

// Parses `e.text` as an expression over the names in `table` (plus `pi`, sin, cos, tan, sqrt,
// exp, log, atan2, abs). Decimal literals become exact rationals (0.4318 -> 2159/5000) so that
// cancellation is exact. Throws InputError at `e.loc` naming `field` if the text does not parse
// or uses an undeclared name.
GiNaC::ex parse_expression(const Expr& e, const GiNaC::symtab& table, const std::string& field);

// Names that models may not use for parameters (joint variables, trig abbreviations, functions).
bool is_reserved_name(const std::string& name);

class SymbolTable {
 public:
  // Creates the symbols of `model`: parameters are parsed in declaration order, so a numeric
  // parameter may refer to earlier ones. Throws InputError on a bad parameter.
  explicit SymbolTable(const Model& model);

  int dof() const { return static_cast<int>(q_.size()); }
  const GiNaC::symbol& q(int i) const { return q_.at(i); }  // 0-based index, name q{i+1}
  const GiNaC::symbol& qd(int i) const { return qd_.at(i); }
  const GiNaC::symbol& qdd(int i) const { return qdd_.at(i); }
  const GiNaC::symbol& c(int i) const { return c_.at(i); }
  const GiNaC::symbol& s(int i) const { return s_.at(i); }

  // Symbolic parameters in declaration order.
  const std::vector<GiNaC::possymbol>& parameters() const { return params_; }
  const std::vector<std::string>& parameter_names() const { return param_names_; }

  // name -> value: symbolic parameters map to their symbol, numeric ones to their exact value.
  const GiNaC::symtab& table() const { return table_; }
  GiNaC::ex parse(const Expr& e, const std::string& field) const {
    return parse_expression(e, table_, field);
  }

 private:
  std::vector<GiNaC::symbol> q_, qd_, qdd_, c_, s_;
  std::vector<GiNaC::possymbol> params_;
  std::vector<std::string> param_names_;
  GiNaC::symtab table_;
};

}  // namespace symdyn
