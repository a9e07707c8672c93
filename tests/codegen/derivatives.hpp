#pragma once
// Tests of the generated derivative functions (issue 13): inverse_dynamics_derivatives,
// forward_dynamics_derivatives and gravity_derivatives, for every bundled robot, the Panda URDF
// and the symbolic-parameter models. Expected values come from elsewhere:
//   * central differences of the runtime RNEA (+ friction) and of KDL (+ friction by hand),
//     1e-6 relative to max(1, |reference|);
//   * Eigen::AutoDiffScalar pushed through the generated tau, G and forward dynamics (a different
//     computation of the same derivatives: the chain rule applied at run time to the optimized
//     tau program, not the generated derivative program), 1e-12 (1e-10 for the forward
//     dynamics, a linear solve);
//   * identities: dqdd/dq = -Minv dtau/dq at the forward-dynamics solution (with Minv the
//     inverse of KDL's M and dtau/dq by central differences of KDL), Minv M = I, dG/dq
//     symmetric, every State overload equal to its q overload (bit for bit).
// Derivs<S> type-erases the generated functions of one header (derivatives_robots.hpp fills
// it); the checks are compiled once (derivatives.cpp, derivatives_autodiff.cpp).

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

#include "reference.hpp"

namespace codegen_test {

template <class S>
struct Derivs {
  std::string name;
  int dof = 0;
  std::function<void(const S* q, const S* qd, const S* qdd, S* tau)> inverse_dynamics;
  std::function<void(const S* q, S* g)> gravity;
  std::function<void(const S* q, const S* qd, const S* tau, S* qdd)> forward_dynamics;
  std::function<void(const S* q, const S* qd, const S* qdd, S* dtau_dq, S* dtau_dqd)> id_derivatives;
  std::function<void(const S* q, const S* qd, const S* tau, S* dqdd_dq, S* dqdd_dqd, S* Minv)> fd_derivatives;
  std::function<void(const S* q, S* dG_dq)> gravity_derivatives;
  // The same three through make_state and the State overloads.
  std::function<void(const S* q, const S* qd, const S* qdd, S* dtau_dq, S* dtau_dqd)> id_derivatives_state;
  std::function<void(const S* q, const S* qd, const S* tau, S* dqdd_dq, S* dqdd_dqd, S* Minv)> fd_derivatives_state;
  std::function<void(const S* q, S* dG_dq)> gravity_derivatives_state;
};

// The independent references of one robot: runtime RNEA and KDL, both with friction.
struct Oracle {
  std::string name;
  int dof = 0;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&)> rnea_tau,
      kdl_tau;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> rnea_G, kdl_G;
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> kdl_M;
  std::vector<State> states;
};

// From robots/<robot>.yaml (Reference, reference.hpp). `ref` must outlive the oracle.
Oracle yaml_oracle(const Reference& ref, int states);
// From a URDF chain: the runtime RNEA on symdyn's numeric tree of the file, and KDL built from
// the file by urdfdom (tests/support/kdl_oracle.hpp), gravity (0, 0, -9.81).
Oracle urdf_oracle(const std::string& path, const std::string& base, const std::string& tip, int states);

// The double checks against central differences and identities (see the top of this file).
void check_derivatives(const Derivs<double>& f, const Oracle& o);

}  // namespace codegen_test
