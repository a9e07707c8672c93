// The generated derivative functions of every bundled robot, the Panda URDF and the symbolic
// models against central differences of the runtime RNEA and KDL, and the identities
// (derivatives.hpp).
#include "derivatives_robots.hpp"  // first: the generated headers compile on their own

#include <catch2/catch.hpp>

#include "contract.hpp"

using namespace codegen_test;

namespace {

void check_yaml(const Derivs<double>& f) {
  const Reference ref(f.name, kValues);
  check_derivatives(f, yaml_oracle(ref, kStates));
}

}  // namespace

TEST_CASE("craig_2r (symbolic): derivatives vs central differences of RNEA and KDL", "[codegen][derivatives]") {
  check_yaml(derivs_craig_2r<double>());
}
TEST_CASE("lecture_2link (symbolic): derivatives vs central differences of RNEA and KDL", "[codegen][derivatives]") {
  check_yaml(derivs_lecture_2link<double>());
}
TEST_CASE("puma560 (friction): derivatives vs central differences of RNEA and KDL", "[codegen][derivatives]") {
  check_yaml(derivs_puma560<double>());
}
TEST_CASE("puma560_akb: derivatives vs central differences of RNEA and KDL", "[codegen][derivatives]") {
  check_yaml(derivs_puma560_akb<double>());
}
TEST_CASE("stanford_arm (prismatic joint): derivatives vs central differences of RNEA and KDL",
          "[codegen][derivatives]") {
  check_yaml(derivs_stanford_arm<double>());
}
TEST_CASE("panda.urdf: derivatives vs central differences of RNEA and KDL", "[codegen][derivatives]") {
  check_derivatives(derivs_panda<double>(), urdf_oracle(panda_urdf(), "panda_link0", "panda_link8", kStates));
}

TEST_CASE("craig_2r: the derivatives take the Parameters (other values)", "[codegen][derivatives]") {
  // Another parameter set reaches the derivative functions too.
  const auto p = Craig2r(kOtherValues).params<double>();
  Derivs<double> f = derivs_craig_2r<double>();
  f.inverse_dynamics = [p](const double* q, const double* qd, const double* qdd, double* tau) {
    craig_2r::inverse_dynamics(p, q, qd, qdd, tau);
  };
  f.gravity = [p](const double* q, double* g) { craig_2r::gravity(p, q, g); };
  f.forward_dynamics = [p](const double* q, const double* qd, const double* tau, double* qdd) {
    craig_2r::forward_dynamics(p, q, qd, tau, qdd);
  };
  f.id_derivatives = f.id_derivatives_state = [p](const double* q, const double* qd, const double* qdd, double* a,
                                                  double* b) {
    craig_2r::inverse_dynamics_derivatives(p, q, qd, qdd, a, b);
  };
  f.fd_derivatives = f.fd_derivatives_state = [p](const double* q, const double* qd, const double* tau, double* a,
                                                  double* b, double* m) {
    craig_2r::forward_dynamics_derivatives(p, q, qd, tau, a, b, m);
  };
  f.gravity_derivatives = f.gravity_derivatives_state = [p](const double* q, double* g) {
    craig_2r::gravity_derivatives(p, q, g);
  };
  const Reference ref("craig_2r", kOtherValues);
  check_derivatives(f, yaml_oracle(ref, 20));
}
