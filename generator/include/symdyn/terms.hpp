#pragma once
// The equations of motion in Craig's form (eq. 6.63):
//
//   tau = M(q) qdd + B(q) [qd qd] + C(q) [qd^2] + G(q) + F(qd)
//
//  M  n x n           mass matrix, M_ij = d tau_i / d qdd_j (armature on the diagonal)
//  B  n x n(n-1)/2    Coriolis coefficients of qd_j qd_k, j < k, columns (1,2),(1,3)..(1,n),(2,3)..
//  C  n x n           centrifugal coefficients of qd_j^2
//  G  n               gravity, tau at qd = qdd = 0
//  V  n               V = B[qd qd] + C[qd^2] = tau - M qdd - G
//  F  n               joint friction (viscous + Coulomb), only when the model declares it
//
// Every expression is expanded and in canonical trigonometric form: a polynomial in the
// abbreviations c_i = cos(theta_i), s_i = sin(theta_i) with s_i of degree at most one
// (s_i^2 -> 1 - c_i^2), so that identities can be checked by expanding to exactly 0.

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symdyn/error.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {

// Canonical form: expand and replace s_i^2 by 1 - c_i^2 until s_i has degree <= 1.
GiNaC::ex canonical(const GiNaC::ex& e, const SymbolTable& symbols);

// The `bind` hook of the symbolic Newton-Euler for inspection: each intermediate is brought to
// canonical form (no new symbols).
// Expanded equations grow fast for arms whose joint axes are not aligned (dense rotations);
// past a limit of terms in one intermediate, compute_terms stops (ExpansionTooLarge) instead of
// running for minutes. This is its default limit; `inspect` passes kNamedFormTerms (1000) and
// prints the named form past it.
inline constexpr size_t kMaxInspectTerms = 20000;

// What CanonicalBind throws past its limit (an InputError, so that a caller that does not
// handle it stops with exit code 2); `inspect` catches it and prints the named form instead.
class ExpansionTooLarge : public InputError {
 public:
  ExpansionTooLarge(SourceLoc loc, const std::string& message, size_t limit, int link,
                    bool outward)
      : InputError(std::move(loc), message), limit(limit), link(link), outward(outward) {}
  size_t limit;  // the limit that was passed
  int link;      // 0-based link whose quantity passed it
  bool outward;
};

// Upper bound of the number of terms of e.expand() (sums add, products multiply), computed
// without expanding.
double expanded_terms_bound(const GiNaC::ex& e);

struct CanonicalBind {
  const SymbolTable& symbols;
  const std::string& source;  // model file, for the error message
  size_t max_terms = kMaxInspectTerms;
  // Throws ExpansionTooLarge when the canonical form of `e` has more than max_terms terms, or
  // (before expanding, so that one huge product does not take minutes) when the bound of its
  // expansion passes 20 max_terms.
  GiNaC::ex operator()(const GiNaC::ex& e) const;
  void section(int link, bool outward) { link_ = link, outward_ = outward; }
  int link_ = 0;
  bool outward_ = true;
};

struct Friction {
  GiNaC::ex viscous, coulomb_pos, coulomb_neg;  // per joint
};

struct Terms {
  int n = 0;
  std::vector<GiNaC::ex> tau;  // rigid body + armature, friction not included
  GiNaC::matrix M, B, C;
  std::vector<GiNaC::ex> G, V;
  bool has_friction = false;
  std::vector<Friction> F;
  std::vector<rt::LinkQuantities<GiNaC::ex>> steps;  // outward and inward quantities per link
};

// Runs the symbolic Newton-Euler on `tree` and splits tau into Craig's terms. Throws
// InputError (at `source`) when the expanded equations are too large to print.
Terms compute_terms(const SymTree& tree, const SymbolTable& symbols,
                    const std::string& source = "", size_t max_terms = kMaxInspectTerms);

// Column of B for the pair (j, k), 0-based, j < k.
int coriolis_column(int n, int j, int k);

}  // namespace symdyn
