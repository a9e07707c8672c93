// cartpole: generate --regressor (tests/codegen/regressor.hpp), header in namespace reg_cartpole.
#include "cartpole_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "regressor.hpp"

TEST_CASE("cartpole: tau = Y beta, base parameters and the rank of the standard regressor", "[regressor][cartpole]") {
  namespace ns = reg_cartpole;
  codegen_test::RegressorUnderTest r;
  r.label = "cartpole";
  r.load.path = std::string(SYMDYN_SOURCE_DIR) + "/tests/data/urdf/cartpole.urdf";
  r.load.base = "slideBar";
  r.load.tip = "pole";
  r.kdl_base = "slideBar";
  r.kdl_tip = "pole";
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
