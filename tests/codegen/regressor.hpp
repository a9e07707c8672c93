#pragma once
// Checks of `symdyn generate --regressor` (issue 12), compiled once for every robot
// (regressor.cpp); each regressor_<robot>.cpp instantiates its generated header (generated with
// --regressor into gen_regressor/, one namespace per robot) and fills a RegressorUnderTest.
//
// Expected values never come from the generator's own regrouping:
//   * tau = Y beta against the generated inverse_dynamics and against Orocos KDL (plus friction
//     by hand from the model's joint terms) at 100 random states; a branching tree against the
//     runtime RNEA instead of KDL;
//   * the standard regressor, built here from the runtime RNEA (runtime/newton_euler.hpp) with
//     one unit standard parameter at a time (moments about the link origin, armature) and
//     rt::joint_friction, stacked over 10 n random states: its numerical rank (SVD) equals
//     num_base_parameters, and each of its columns equals Y times base_parameters_from_standard
//     of that unit standard vector (so the grouping formulas are right for every parameter set);
//   * base_parameters_from_standard of the model's standard values (computed here from the
//     numeric tree: h = m c, J = I_c + m ((c.c) E - c c^T)) equals base_parameters();
//   * the State overload of regressor equals its q overload.

#include <functional>
#include <string>
#include <vector>

#include "functions.hpp"
#include "symdyn/load.hpp"

namespace codegen_test {

struct RegressorUnderTest {
  std::string label;
  symdyn::LoadOptions load;  // the model file the header was generated from
  std::string kdl_base, kdl_tip;  // URDF: the chain KDL builds; empty for a YAML model
  bool tree = false;  // a branching tree: the runtime RNEA instead of KDL (a chain oracle)
  ParameterValues values;         // symbolic parameters bound in the header's Parameters
  int dof = 0, p = 0, s = 0;
  std::vector<std::string> base_names, standard_names;
  std::function<void(const double*, const double*, const double*, double*)> regressor;
  std::function<void(const double*, const double*, const double*, double*)> regressor_state;
  std::function<void(const double*, const double*, const double*, double*)> inverse_dynamics;
  std::function<void(double*)> base_parameters;
  std::function<void(const double*, double*)> from_standard;
};

void check_regressor(const RegressorUnderTest& r);

// The values of the symbolic parameters of craig_2r and lecture_2link used here.
inline const ParameterValues kRegressorValues = {
    {"m1", 1.5}, {"m2", 0.8}, {"l1", 0.7}, {"l2", 0.45}, {"g", 9.81}};

}  // namespace codegen_test
