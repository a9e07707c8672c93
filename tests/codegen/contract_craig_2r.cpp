// craig_2r: the generated header against the contract (checks in contract.hpp), instantiated
// with double, float and long double.
#include "craig_2r_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "contract.hpp"
#include "robots.hpp"

using namespace codegen_test;

namespace {

const Craig2r robot{kValues};

const Functions<double>& generated() {
  static const Functions<double> f = functions<double>(robot);
  return f;
}

const Reference& reference() {
  static const Reference ref(robot.name, robot.values);
  return ref;
}

}  // namespace

TEST_CASE("craig_2r: the generated header matches the model's shape", "[codegen][craig_2r]") {
  check_shape(generated(), reference());
}

TEST_CASE("craig_2r: inverse_dynamics equals the runtime RNEA and KDL", "[codegen][craig_2r]") {
  check_inverse_dynamics(generated(), reference());
}

TEST_CASE("craig_2r: M qdd + V + G + F = tau and each term equals RNEA and KDL", "[codegen][craig_2r]") {
  check_terms(generated(), reference());
}

TEST_CASE("craig_2r: forward_dynamics inverts inverse_dynamics", "[codegen][craig_2r]") {
  check_forward_dynamics(generated(), reference());
}

TEST_CASE("craig_2r: coriolis_matrix gives C qd = V and skew-symmetric Mdot - 2C", "[codegen][craig_2r]") {
  check_coriolis_matrix(generated(), reference());
}

TEST_CASE("craig_2r: craig_coriolis and craig_centrifugal give B(qd qd) + C(qd^2) = V", "[codegen][craig_2r]") {
  check_craig_form(generated(), reference());
}

TEST_CASE("craig_2r: float and long double instantiations agree with double", "[codegen][craig_2r]") {
  check_scalar(functions<float>(robot), generated(), reference(), "float", 1e-4, 1e-3);
  check_scalar(functions<long double>(robot), generated(), reference(), "long double", 1e-12, 1e-10);
}

// The model has symbolic parameters: the generated Parameters<Scalar> struct, filled by name,
// must give the same results as the numeric model built with the same values
// (numeric_tree(model, values) with the runtime RNEA, and KDL from the DH table), for two
// different sets of values.
TEST_CASE("craig_2r: Parameters results match the numeric model for the same values", "[codegen][craig_2r][parameters]") {
  for (const ParameterValues* values : {&kValues, &kOtherValues}) {
    const Functions<double> f = functions<double>(Craig2r{*values});
    const Reference ref(f.name, *values);
    REQUIRE(ref.has_symbolic_parameters());
    check_shape(f, ref);
    check_inverse_dynamics(f, ref);
    check_terms(f, ref);
    check_forward_dynamics(f, ref);
  }
  // The parameters do reach the code: the two sets give different torques.
  const Functions<double> a = functions<double>(Craig2r{kValues}), b = functions<double>(Craig2r{kOtherValues});
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(Craig2r::dof, 0.3), qd = Eigen::VectorXd::Constant(Craig2r::dof, -0.7),
                        qdd = Eigen::VectorXd::Constant(Craig2r::dof, 1.1);
  Eigen::VectorXd ta(Craig2r::dof), tb(Craig2r::dof);
  a.inverse_dynamics(q.data(), qd.data(), qdd.data(), ta.data());
  b.inverse_dynamics(q.data(), qd.data(), qdd.data(), tb.data());
  CHECK((ta - tb).cwiseAbs().maxCoeff() > 1e-3);
}
