#pragma once
// `symdyn inspect`: the equations of motion in Craig's form, as text, LaTeX or JSON, optionally
// with the link-by-link Newton-Euler derivation.

#include <string>

#include "symdyn/model.hpp"
#include "symdyn/terms.hpp"

namespace symdyn {

enum class InspectFormat { Text, Latex, Json };

// Past this many terms in one expanded quantity (any intermediate of the Newton-Euler
// iteration, or tau), the expanded equations are no longer readable (the PUMA 560's largest
// has 465 terms; a general 7R arm's pass 1000 within a fraction of a second, on the way to
// more than 14,000), and `inspect` prints them through named intermediates instead.
inline constexpr size_t kNamedFormTerms = 1000;

struct InspectOptions {
  InspectFormat format = InspectFormat::Text;
  bool steps = false;  // print omega, omega_dot, v_dot, v_dot_c, F, N, then f, n, tau per link
  // Expanded form up to this many terms per quantity, the named form above; 0 always prints
  // the named form.
  size_t named_above = kNamedFormTerms;
};

// The whole output of `symdyn inspect` for `model` (deterministic: same model, same bytes).
std::string inspect(const Model& model, const InspectOptions& options);

// The named form (customized Newton-Euler, each intermediate named once): tau, then G(q) from
// a run with qd = qdd = 0 and M(q) column by column from runs with qd = 0, qdd = e_j, g = 0.
// `reason` is the header note's explanation.
std::string inspect_named(const Model& model, const SymTree& tree, const SymbolTable& symbols,
                          const InspectOptions& options, const std::string& reason);

// Same, from terms already computed (always the expanded form).
std::string inspect(const Model& model, const SymTree& tree, const SymbolTable& symbols,
                    const Terms& terms, const InspectOptions& options);

}  // namespace symdyn
