// stanford_arm: the generated header against the contract (checks in contract.hpp), instantiated
// with double, float and long double.
#include "stanford_arm_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "contract.hpp"
#include "robots.hpp"

using namespace codegen_test;

namespace {

const StanfordArm robot{};

const Functions<double>& generated() {
  static const Functions<double> f = functions<double>(robot);
  return f;
}

const Reference& reference() {
  static const Reference ref(robot.name, robot.values);
  return ref;
}

}  // namespace

TEST_CASE("stanford_arm: the generated header matches the model's shape", "[codegen][stanford_arm]") {
  check_shape(generated(), reference());
}

TEST_CASE("stanford_arm: inverse_dynamics equals the runtime RNEA and KDL", "[codegen][stanford_arm]") {
  check_inverse_dynamics(generated(), reference());
}

TEST_CASE("stanford_arm: M qdd + V + G + F = tau and each term equals RNEA and KDL", "[codegen][stanford_arm]") {
  check_terms(generated(), reference());
}

TEST_CASE("stanford_arm: forward_dynamics inverts inverse_dynamics", "[codegen][stanford_arm]") {
  check_forward_dynamics(generated(), reference());
}

TEST_CASE("stanford_arm: coriolis_matrix gives C qd = V and skew-symmetric Mdot - 2C", "[codegen][stanford_arm]") {
  check_coriolis_matrix(generated(), reference());
}

TEST_CASE("stanford_arm: craig_coriolis and craig_centrifugal give B(qd qd) + C(qd^2) = V", "[codegen][stanford_arm]") {
  check_craig_form(generated(), reference());
}

TEST_CASE("stanford_arm: float and long double instantiations agree with double", "[codegen][stanford_arm]") {
  check_scalar(functions<float>(robot), generated(), reference(), "float", 1e-4, 1e-3);
  check_scalar(functions<long double>(robot), generated(), reference(), "long double", 1e-12, 1e-10);
}
