// craig_2r: generate --regressor (tests/codegen/regressor.hpp), header in namespace reg_craig_2r.
#include "craig_2r_dynamics.hpp"  // first: the generated header compiles on its own

#include <catch2/catch.hpp>

#include "regressor.hpp"

TEST_CASE("craig_2r: tau = Y beta, base parameters and the rank of the standard regressor", "[regressor][craig_2r]") {
  namespace ns = reg_craig_2r;
  codegen_test::RegressorUnderTest r;
  r.label = "craig_2r";
  r.load.path = std::string(SYMDYN_SOURCE_DIR) + "/robots/craig_2r.yaml";
  r.values = codegen_test::kRegressorValues;
  ns::Parameters<double> p{};
  p.m1 = r.values.at("m1");
  p.m2 = r.values.at("m2");
  p.l1 = r.values.at("l1");
  p.l2 = r.values.at("l2");
  p.g = r.values.at("g");
  r.dof = ns::dof;
  r.p = ns::num_base_parameters;
  r.s = ns::num_standard_parameters;
  r.base_names.assign(ns::base_parameter_names, ns::base_parameter_names + ns::num_base_parameters);
  r.standard_names.assign(ns::standard_parameter_names, ns::standard_parameter_names + ns::num_standard_parameters);
  r.regressor = [=](const double* q, const double* qd, const double* qdd, double* Y) { ns::regressor(p, q, qd, qdd, Y); };
  r.regressor_state = [=](const double* q, const double* qd, const double* qdd, double* Y) {
    ns::State<double> x;
    ns::make_state(q, x);
    ns::regressor(p, x, qd, qdd, Y);
  };
  r.inverse_dynamics = [=](const double* q, const double* qd, const double* qdd, double* tau) { ns::inverse_dynamics(p, q, qd, qdd, tau); };
  r.base_parameters = [=](double* beta) { ns::base_parameters(p, beta); };
  r.from_standard = [=](const double* s, double* beta) { ns::base_parameters_from_standard(p, s, beta); };
  codegen_test::check_regressor(r);
}
