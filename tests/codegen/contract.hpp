#pragma once
// The checks of the generated-header contract (issue 3, "Tests"), compiled once (contract.cpp)
// and called from the named test cases of contract_<robot>.cpp for every bundled robot.
//
// Expected values never come from the generated code itself: they come from the runtime RNEA and
// KDL (reference.hpp), or from identities (FD(ID(qdd)) = qdd, C qd = V, Mdot - 2C skew-symmetric,
// the Christoffel symbols of the reference M by central differences, B[qd qd] + C[qd^2] = V).
// Errors are relative to max(1, |reference|) (symdyn::rt::max_relative_difference). Each check
// runs over kStates random states from a fixed seed, and its CHECK reports the worst state.
//
// The helpers of runtime/ (eigen.hpp, integrate.hpp, checks.hpp) do the work, so they are tested
// here too.

#include "functions.hpp"
#include "reference.hpp"

namespace codegen_test {

constexpr int kStates = 100;
constexpr unsigned kSeed = 20250603u;

// Tolerances (relative to max(1, |reference|)).
constexpr double kTolExact = 1e-10;       // generated vs RNEA / KDL, and exact identities
constexpr double kTolForward = 1e-9;      // forward dynamics (a linear solve with M)
constexpr double kTolDifference = 1e-6;   // identities that need central differences

// dof, friction and symbolic parameters agree with the model.
void check_shape(const Functions<double>& f, const Reference& ref);
// inverse_dynamics = runtime RNEA + rt::joint_friction = KDL (+ armature) + friction by hand.
void check_inverse_dynamics(const Functions<double>& f, const Reference& ref);
// mass_matrix, gravity, coriolis_centrifugal, friction each vs RNEA and KDL; M symmetric positive
// definite; M qdd + V + G + F = reference tau.
void check_terms(const Functions<double>& f, const Reference& ref);
// forward_dynamics(inverse_dynamics(qdd)) = qdd, forward_dynamics(reference tau) = qdd, and
// rt::forward_dynamics_llt on the generated M and ID(q, qd, 0) agrees.
void check_forward_dynamics(const Functions<double>& f, const Reference& ref);
// coriolis_matrix: C qd = V (RNEA); Mdot - 2C skew-symmetric (Mdot of the generated M by central
// differences along qd); C = Christoffel-symbol matrix of the RNEA M.
void check_coriolis_matrix(const Functions<double>& f, const Reference& ref);
// craig_coriolis, craig_centrifugal: B[qd qd] + C[qd^2] = V (RNEA), and B(i, (j,k)) = 2 Gamma_ijk,
// C(i, j) = Gamma_ijj of the RNEA M.
void check_craig_form(const Functions<double>& f, const Reference& ref);
// Every function with Scalar S (float, long double) agrees with double at the same arguments:
// to `tol`, forward dynamics to `tol_fd` (its rounding error grows with the condition of M).
template <class S>
void check_scalar(const Functions<S>& fs, const Functions<double>& f, const Reference& ref, const char* scalar_name,
                  double tol, double tol_fd);
extern template void check_scalar<float>(const Functions<float>&, const Functions<double>&, const Reference&,
                                         const char*, double, double);
extern template void check_scalar<long double>(const Functions<long double>&, const Functions<double>&,
                                               const Reference&, const char*, double, double);

// The worst error of one comparison over the states, and the CHECK that reports it.
struct Worst {
  explicit Worst(std::string description);
  void update(double error, int index, const State& s);
  std::string what;
  double error = 0;
  int state = -1;
  std::string where;
};
void check_below(const std::string& robot, const Worst& w, double tolerance);

}  // namespace codegen_test
