#pragma once
// Self-verification of the generated functions before the header is written (issue 14, part 4).
//
// The optimized straight-line programs of a GeneratedModel (GeneratedFunction::program, the
// GiNaC statements the emitter prints) are compiled into a small register machine and run in
// long double at a few fixed pseudo-random states. What the emitted C++ does outside the
// program is applied by meaning, from the symbolic tree, not by reading C++: friction F(qd) is
// added to inverse_dynamics' outputs and taken off tau before forward_dynamics' program, and the
// mass matrix's upper triangle is its lower one. The values are compared with the runtime
// reference Newton-Euler (runtime/newton_euler.hpp, on the tree before regrouping, in long
// double), and the identities are checked on the programs themselves:
//   * M symmetric (the lower triangle against the reference's upper one) and positive definite
//     (an LDL^T in long double);
//   * tau = M qdd + V + G + F, when inverse_dynamics, mass_matrix, coriolis_centrifugal and
//     gravity are all generated;
//   * forward_dynamics(tau(qdd)) = qdd, with tau from inverse_dynamics when it is generated;
//   * dM/dt - 2 C skew-symmetric for coriolis_matrix, with dM/dt exact (dual numbers through the
//     mass_matrix program, or through the reference Newton-Euler when mass_matrix is not
//     generated), and C(q, qd) qd = V(q, qd).
// Symbolic parameters take fixed values in [0.5, 1.5]. Where M is singular (a massless chain)
// positive definiteness and forward dynamics are not checked; the banner says so.
//
// Everything is deterministic: fixed states, sums and products evaluated in an order that does
// not depend on GiNaC's hash order, and the worst error printed as a power-of-ten bound.

#include <string>
#include <vector>

#include "symdyn/codegen.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {

struct VerifyOptions {
  int states = 4;  // fixed pseudo-random states (q, qd, qdd)
};

struct VerifyResult {
  bool ok = true;
  std::string failure;          // on a mismatch: the function, the size of the discrepancy, the state
  double worst = 0;             // the largest relative error of every comparison
  std::vector<std::string> verified;  // what was checked, e.g. "M positive definite"
  std::vector<std::string> skipped;   // what could not be checked, and why
  double seconds = 0;           // processor time taken (std::clock)
  // The paragraph for the header's banner (GeneratedModel::verification).
  std::string banner(const VerifyOptions& options = {}) const;
};

// Checks the functions of `g` as described above. `symbols` and `tree` are the ones `g` was
// generated from (tree before regrouping, as build_tree returns it).
VerifyResult verify_generated(const GeneratedModel& g, const SymbolTable& symbols,
                              const SymTree& tree, const VerifyOptions& options = {});

// The power-of-ten bound printed for a relative error: "0", "<= 1e-17", ...
std::string error_bound(double relative_error);

// TEST ONLY (the CLI calls it when the environment variable SYMDYN_TEST_INJECT_FAULT names a
// function): perturbs the last output of that function's program by a relative 2^-10 plus
// 2^-10, so that the verification must refuse the header. Returns false when `g` has no such
// function or the function has no program output.
bool inject_fault_for_testing(GeneratedModel& g, const std::string& function);

}  // namespace symdyn
