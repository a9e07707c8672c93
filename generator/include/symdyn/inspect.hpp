#pragma once
// `symdyn inspect`: the equations of motion in Craig's form, as text, LaTeX or JSON, optionally
// with the link-by-link Newton-Euler derivation.

#include <string>

#include "symdyn/model.hpp"
#include "symdyn/terms.hpp"

namespace symdyn {

enum class InspectFormat { Text, Latex, Json };

struct InspectOptions {
  InspectFormat format = InspectFormat::Text;
  bool steps = false;  // print omega, omega_dot, v_dot, v_dot_c, F, N, then f, n, tau per link
};

// The whole output of `symdyn inspect` for `model` (deterministic: same model, same bytes).
std::string inspect(const Model& model, const InspectOptions& options);

// Same, from terms already computed.
std::string inspect(const Model& model, const SymTree& tree, const SymbolTable& symbols,
                    const Terms& terms, const InspectOptions& options);

}  // namespace symdyn
