// panda: generate --regressor (tests/codegen/regressor.hpp), header in namespace reg_panda.
#include "panda_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "regressor.hpp"

TEST_CASE("panda: tau = Y beta, base parameters and the rank of the standard regressor", "[regressor][panda]") {
  namespace ns = reg_panda;
  codegen_test::RegressorUnderTest r;
  r.label = "panda";
  r.load.path = std::string(SYMDYN_SOURCE_DIR) + "/tests/data/urdf/panda.urdf";
  r.load.base = "panda_link0";
  r.load.tip = "panda_link8";
  r.kdl_base = "panda_link0";
  r.kdl_tip = "panda_link8";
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
