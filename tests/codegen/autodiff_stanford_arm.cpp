// stanford_arm: the generated header instantiated with Eigen::AutoDiffScalar (checks in autodiff.hpp).
#include "stanford_arm_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "autodiff.hpp"
#include "robots.hpp"

using namespace codegen_test;

TEST_CASE("stanford_arm: AutoDiffScalar instantiation and derivatives match central differences", "[codegen][stanford_arm][autodiff]") {
  const StanfordArm robot{};
  const Reference ref(robot.name, robot.values);
  check_autodiff(functions<AD<StanfordArm::dof>>(robot), functions<double>(robot), ref);
}
