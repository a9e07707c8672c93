// puma560_akb: the generated header instantiated with Eigen::AutoDiffScalar (checks in autodiff.hpp).
#include "puma560_akb_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "autodiff.hpp"
#include "robots.hpp"

using namespace codegen_test;

TEST_CASE("puma560_akb: AutoDiffScalar instantiation and derivatives match central differences", "[codegen][puma560_akb][autodiff]") {
  const Puma560Akb robot{};
  const Reference ref(robot.name, robot.values);
  check_autodiff(functions<AD<Puma560Akb::dof>>(robot), functions<double>(robot), ref);
}
