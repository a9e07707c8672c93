// craig_2r: the generated header instantiated with Eigen::AutoDiffScalar (checks in autodiff.hpp).
#include "craig_2r_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "autodiff.hpp"
#include "robots.hpp"

using namespace codegen_test;

TEST_CASE("craig_2r: AutoDiffScalar instantiation and derivatives match central differences", "[codegen][craig_2r][autodiff]") {
  const Craig2r robot{kValues};
  const Reference ref(robot.name, robot.values);
  check_autodiff(functions<AD<Craig2r::dof>>(robot), functions<double>(robot), ref);
}
