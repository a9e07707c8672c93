#pragma once
// `generate --regressor` (internal to the generator library): the functions regressor,
// base_parameters and base_parameters_from_standard of the header, and the names the emitter
// prints as constants (num_base_parameters, base_parameter_names, ...).

#include <functional>
#include <string>
#include <vector>

#include "symdyn/codegen.hpp"
#include "symdyn/identify.hpp"

namespace symdyn::identify {

// What codegen's finish() does for every function: optimize the outputs of `b` into a function.
using FinishFn = std::function<GeneratedFunction(
    std::string name, std::string doc, std::string args, const ProgramBuilder& b,
    const std::vector<GiNaC::ex>& outputs, std::vector<std::string> out_names)>;

// Appends the three functions to g.functions and fills g.base_parameter_names and
// g.standard_parameter_names. The regressor's column k is tau of a tree whose only inertial
// parameter is base parameter k's direction (one run of the customized Newton-Euler per column,
// into one ProgramBuilder, so the kinematics is derived once); the armature's column is qdd_j,
// the viscous one qd_j and the Coulomb ones 1 for qd_j > 0 (< 0), in row j. Built with and
// without angle sums where the robot has them; the cheaper is kept.
void add_functions(GeneratedModel& g, const Model& model, const SymbolTable& sym,
                   const SymTree& tree, const std::function<void(const std::string&)>& starting,
                   const FinishFn& finish);

}  // namespace symdyn::identify
