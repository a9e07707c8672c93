// lecture_2link: the generated header instantiated with Eigen::AutoDiffScalar (checks in autodiff.hpp).
#include "lecture_2link_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "autodiff.hpp"
#include "robots.hpp"

using namespace codegen_test;

TEST_CASE("lecture_2link: AutoDiffScalar instantiation and derivatives match central differences", "[codegen][lecture_2link][autodiff]") {
  const Lecture2link robot{kValues};
  const Reference ref(robot.name, robot.values);
  check_autodiff(functions<AD<Lecture2link::dof>>(robot), functions<double>(robot), ref);
}
