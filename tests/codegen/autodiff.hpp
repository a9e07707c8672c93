#pragma once
// The generated functions instantiated with Eigen::AutoDiffScalar<Eigen::Vector<double, N>>
// (forward-mode derivatives with respect to N seeded inputs). Every function of the contract is
// called with it; the values must equal the double results (1e-12), and the derivatives must
// match the REFERENCE (runtime RNEA + friction, KDL's M, reference.hpp):
//   d tau / dq   vs central differences of RNEA tau + friction in q      (1e-6 relative)
//   d tau / dqd  vs central differences of RNEA tau + friction in qd     (1e-6)
//   d tau / dqdd = M (KDL JntToMass, armature included)                  (1e-10)
//   d G / dq     vs central differences of RNEA G (1e-6), and symmetric (G is the gradient of
//                the potential energy; 1e-10)
//   d M / dq_k   vs central differences of the RNEA M                    (1e-6)
// check_autodiff is compiled once per N in autodiff.cpp (N = 2 and 6, the bundled robots).
// The per-robot files autodiff_<robot>.cpp instantiate the generated header with AD<N>; they
// are compiled at -O0 (tests/codegen/CMakeLists.txt): the AutoDiff expression templates make
// optimised builds very slow to compile for the 6-joint arms.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "functions.hpp"
#include "reference.hpp"

namespace codegen_test {

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Vector<double, N>>;

template <int N>
void check_autodiff(const Functions<AD<N>>& fa, const Functions<double>& f, const Reference& ref);
extern template void check_autodiff<2>(const Functions<AD<2>>&, const Functions<double>&, const Reference&);
extern template void check_autodiff<6>(const Functions<AD<6>>&, const Functions<double>&, const Reference&);

}  // namespace codegen_test
