// branched_torso (a branching tree, tests/data/urdf_synthetic): generate --regressor (tests/codegen/regressor.hpp), header in namespace reg_branched_torso.
#include "branched_torso_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "regressor.hpp"

TEST_CASE("branched_torso: tau = Y beta, base parameters and the rank of the standard regressor", "[regressor][branched_torso]") {
  namespace ns = reg_branched_torso;
  codegen_test::RegressorUnderTest r;
  r.label = "branched_torso";
  r.load.path = std::string(SYMDYN_SOURCE_DIR) + "/tests/data/urdf_synthetic/branched_torso.urdf";
  r.tree = true;  // the whole tree: against the runtime RNEA
  r.dof = ns::dof;
  r.p = ns::num_base_parameters;
  r.s = ns::num_standard_parameters;
  r.base_names.assign(ns::base_parameter_names, ns::base_parameter_names + ns::num_base_parameters);
  r.standard_names.assign(ns::standard_parameter_names, ns::standard_parameter_names + ns::num_standard_parameters);
  r.regressor = [](const double* q, const double* qd, const double* qdd, double* Y) { ns::regressor(q, qd, qdd, Y); };
  r.regressor_state = [](const double* q, const double* qd, const double* qdd, double* Y) {
    ns::State<double> x;
    ns::make_state(q, x);
    ns::regressor(x, qd, qdd, Y);
  };
  r.inverse_dynamics = [](const double* q, const double* qd, const double* qdd, double* tau) { ns::inverse_dynamics(q, qd, qdd, tau); };
  r.base_parameters = [](double* beta) { ns::base_parameters(beta); };
  r.from_standard = [](const double* s, double* beta) { ns::base_parameters_from_standard(s, beta); };
  codegen_test::check_regressor(r);
}
