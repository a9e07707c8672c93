#pragma once
// Model -> kinematic tree of moving bodies (fixed joints merged into their parent).
//
// Both DH conventions and URDF placements become the same form (symdyn/runtime/tree.hpp):
//  * modified DH row i:  R0 = Rx(alpha_{i-1}), p0 = (a_{i-1}, 0, 0) + Rx(alpha_{i-1}) (0, 0, d_i)
//    for a revolute joint (theta_i is the joint angle offset); prismatic rows put Rz(theta_i)
//    into R0 and d_i into the offset.
//  * standard DH row i: body i's frame is the joint frame J_i = {i-1} Rz(theta_i) Dz(d_i); the
//    standard link frame {i} = J_i Dx(a_i) Rx(alpha_i), so the COM and inertia given in {i} are
//    moved into J_i, and row i's (a_i, alpha_i) become the placement of body i+1.
//  * fixed links are lumped into the body they hang from: masses add, the COM is the weighted
//    mean and inertias combine by the parallel-axis theorem after rotation into the body frame.

#include <ginac/ginac.h>

#include <map>
#include <string>

#include "symdyn/model.hpp"
#include "symdyn/runtime/tree.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {

using SymTree = rt::Tree<GiNaC::ex>;

struct TreeOptions {
  // cos and sin of a constant DH angle with no closed form (0.3, 1.5708) as the exact rational
  // point of the unit circle within about 1e-19 of them (kinematics.cpp), so that
  // cos^2 + sin^2 = 1 cancels exactly; false keeps GiNaC's cos(3/10), sin(3/10) (inspect's
  // JSON, whose expressions are exact).
  bool unit_circle = true;
};

// Exact symbolic tree. Throws InputError on a field that does not parse.
SymTree build_tree(const Model& model, const SymbolTable& symbols, const TreeOptions& options = {});

// Numeric tree. Symbolic parameters take their values from `values`; a missing value throws
// InputError naming the parameter.
rt::Tree<double> numeric_tree(const Model& model,
                              const std::map<std::string, double>& values = {});

// The tree with every entry evaluated to double (all parameters must already be numbers).
rt::Tree<double> to_double(const SymTree& tree, const GiNaC::exmap& values = {});

}  // namespace symdyn
