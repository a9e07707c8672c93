#pragma once
// The independent references of one bundled robot for one set of parameter values. Expected
// values in the codegen tests come from here, never from the generated code:
//   * the runtime reference RNEA: symdyn::rt::rnea on symdyn::numeric_tree(model, values), with
//     rt::joint_friction;
//   * the Orocos KDL oracle (tests/support/kdl_oracle.hpp), built from the model's DH table by
//     tests/support/model_to_dh.hpp (armature as KDL joint inertia), with friction added by
//     hand from the model's joint terms.
// Vectors are Eigen::VectorXd, matrices Eigen::MatrixXd. The implementation (GiNaC, KDL) is
// compiled once in reference.cpp.

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "functions.hpp"

namespace codegen_test {

struct State {
  Eigen::VectorXd q, qd, qdd;
};

// "q = {..}, qd = {..}, qdd = {..}" with full precision, to reproduce a failing state.
std::string describe(const State& s);

class Reference {
 public:
  // robots/<robot>.yaml with the symbolic parameters set from `values`.
  Reference(const std::string& robot, const ParameterValues& values);
  ~Reference();
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;

  const std::string& robot() const;
  int model_dof() const;  // the loaded Model's dof()
  int tree_dof() const;   // numeric_tree's bodies
  int kdl_dof() const;
  bool has_friction() const;             // numeric_tree's has_friction
  bool has_symbolic_parameters() const;  // the Model's

  // Fixed-seed random states: revolute q in [-pi, pi], prismatic q in [0.1, 1] m, qd in [-2, 2],
  // qdd in [-3, 3].
  std::vector<State> random_states(int count, unsigned seed) const;

  // Runtime RNEA (armature included) + joint_friction.
  Eigen::VectorXd tau(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;
  Eigen::MatrixXd M(const Eigen::VectorXd& q) const;                            // columns RNEA(q, 0, e_j), no gravity
  Eigen::VectorXd G(const Eigen::VectorXd& q) const;                            // RNEA(q, 0, 0)
  Eigen::VectorXd V(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;  // RNEA(q, qd, 0), no gravity
  Eigen::VectorXd F(const Eigen::VectorXd& qd) const;                           // rt::joint_friction
  // M as a raw-array callable (const double* q, double* M row-major), for central differences.
  std::function<void(const double*, double*)> mass_fn() const;

  // KDL (armature in the joint inertia); kdl_tau adds hand_friction.
  Eigen::VectorXd kdl_tau(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;
  Eigen::MatrixXd kdl_M(const Eigen::VectorXd& q) const;
  Eigen::VectorXd kdl_G(const Eigen::VectorXd& q) const;
  Eigen::VectorXd kdl_Cqd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  // Friction by hand from the model's joint terms: viscous qd + (Fc+ if qd > 0, Fc- if qd < 0).
  Eigen::VectorXd hand_friction(const Eigen::VectorXd& qd) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace codegen_test
