#pragma once
// Trigonometric presentation, as Craig writes the equations by hand:
//  * abbreviations c_i = cos(theta_i), s_i = sin(theta_i);
//  * where consecutive revolute joint axes are parallel, sums of angles: c_12 = c_1 c_2 - s_1 s_2
//    and s_12 = s_1 c_2 + c_1 s_2 are recognised term by term and replaced (also c_123, ...);
//  * each expression is grouped by its trigonometric monomial, with the coefficient factored.
//
// This only changes how an expression looks; the canonical form (terms.hpp) stays what the
// identities are checked in.

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "symdyn/kinematics.hpp"
#include "symdyn/printer.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {

class Presentation {
 public:
  // `inertial`: names of the parameters that tau is linear in (masses, inertias); they are
  // collected per group, as Craig does.
  Presentation(const SymTree& tree, const SymbolTable& symbols,
               const std::vector<std::string>& inertial = {});

  // Angle sums combined, then grouped by trig monomial: the terms of the sum, in print order.
  std::vector<GiNaC::ex> present(const GiNaC::ex& canonical) const;

  // Symbol names for the printer (joint variables, trig atoms, parameters).
  const std::map<std::string, SymbolNames>& names() const { return names_; }

  // "c1 = cos(θ1)" lines for the atoms that occur in `used` (in atom order).
  std::vector<std::string> abbreviations(const std::vector<GiNaC::ex>& used, Style style) const;

  // Groups of consecutive joints with parallel axes, 0-based, as {first, last}.
  const std::vector<std::pair<int, int>>& parallel_groups() const { return groups_; }

 private:
  struct Atom {
    GiNaC::ex c, s;
    int first = 0, last = 0;  // joints covered, 0-based
    std::string label;         // "1", "23"
  };
  struct Combination {
    int a, b, ab;  // atoms_[a] + atoms_[b] = atoms_[ab]
  };
  GiNaC::ex combine_sums(const GiNaC::ex& e) const;
  bool is_trig_factor(const GiNaC::ex& f) const;

  const SymbolTable& symbols_;
  std::vector<Atom> atoms_;
  std::vector<GiNaC::symbol> owned_;  // symbols of the angle-sum atoms
  std::vector<Combination> combos_;
  std::vector<std::pair<int, int>> groups_;
  std::map<std::string, SymbolNames> names_;
  std::set<GiNaC::ex, GiNaC::ex_is_less> inertial_;
  Printer json_{Style::Json, {}};  // deterministic keys for iteration order
};

// Symbolic parameters that occur in a link's mass or inertia fields.
std::vector<std::string> inertial_parameters(const Model& model, const SymbolTable& symbols);

}  // namespace symdyn
