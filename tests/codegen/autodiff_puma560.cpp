// puma560: the generated header instantiated with Eigen::AutoDiffScalar (checks in autodiff.hpp).
#include "puma560_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "autodiff.hpp"
#include "robots.hpp"

using namespace codegen_test;

TEST_CASE("puma560: AutoDiffScalar instantiation and derivatives match central differences", "[codegen][puma560][autodiff]") {
  const Puma560 robot{};
  const Reference ref(robot.name, robot.values);
  check_autodiff(functions<AD<Puma560::dof>>(robot), functions<double>(robot), ref);
}
