// puma560_akb: the generated header against the contract (checks in contract.hpp), instantiated
// with double, float and long double.
#include "puma560_akb_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "contract.hpp"
#include "robots.hpp"

using namespace codegen_test;

namespace {

const Puma560Akb robot{};

const Functions<double>& generated() {
  static const Functions<double> f = functions<double>(robot);
  return f;
}

const Reference& reference() {
  static const Reference ref(robot.name, robot.values);
  return ref;
}

}  // namespace

TEST_CASE("puma560_akb: the generated header matches the model's shape", "[codegen][puma560_akb]") {
  check_shape(generated(), reference());
}

TEST_CASE("puma560_akb: inverse_dynamics equals the runtime RNEA and KDL", "[codegen][puma560_akb]") {
  check_inverse_dynamics(generated(), reference());
}

TEST_CASE("puma560_akb: M qdd + V + G + F = tau and each term equals RNEA and KDL", "[codegen][puma560_akb]") {
  check_terms(generated(), reference());
}

TEST_CASE("puma560_akb: forward_dynamics inverts inverse_dynamics", "[codegen][puma560_akb]") {
  check_forward_dynamics(generated(), reference());
}

TEST_CASE("puma560_akb: coriolis_matrix gives C qd = V and skew-symmetric Mdot - 2C", "[codegen][puma560_akb]") {
  check_coriolis_matrix(generated(), reference());
}

TEST_CASE("puma560_akb: craig_coriolis and craig_centrifugal give B(qd qd) + C(qd^2) = V", "[codegen][puma560_akb]") {
  check_craig_form(generated(), reference());
}

TEST_CASE("puma560_akb: float and long double instantiations agree with double", "[codegen][puma560_akb]") {
  check_scalar(functions<float>(robot), generated(), reference(), "float", 1e-4, 1e-3);
  check_scalar(functions<long double>(robot), generated(), reference(), "long double", 1e-12, 1e-10);
}
