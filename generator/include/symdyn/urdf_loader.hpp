#pragma once
// Loads a URDF file (urdfdom) into a Model: a chain (--base/--tip) or the whole tree.

#include <array>
#include <string>

#include "symdyn/load.hpp"
#include "symdyn/model.hpp"

namespace symdyn {

// Throws InputError naming the element and line on bad input.
Model load_urdf_model(const LoadOptions& options);

// Same, from URDF text already in memory (the fuzz harnesses); `options.path` is used for
// messages only.
Model load_urdf_model_from_string(const std::string& text, const LoadOptions& options);

// A URDF description of a DH model (numeric parameters only); loading it back gives the same
// dynamics.
std::string export_urdf(const Model& model);

}  // namespace symdyn
