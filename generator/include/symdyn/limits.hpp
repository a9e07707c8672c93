#pragma once
// Resource limits on input models (README "Bad input"). Exceeding one is a user error: exit 2
// with `FILE:LINE:COL: error: ...` at the field or link that exceeds it, never a crash or a run
// without end. The values are far above anything a real arm needs: the bundled robots, the URDF
// arms of tests/data and the 50-joint chain of scripts/scale_chains.sh are well inside them.

#include <cstddef>

namespace symdyn::limits {

// Characters in one scalar field's expression.
inline constexpr std::size_t kExpressionLength = 10000;
// Nesting of one expression: parentheses, function calls, unary signs and powers.
inline constexpr int kExpressionDepth = 100;
// |n| of a numeric exponent x^n of a non-numeric base (numerator and denominator of a
// fraction); a numeric base may have any exponent whose result stays within kNumberBits.
inline constexpr int kExponent = 64;
// Bits of a number while an expression is evaluated exactly (2^4096, about 1e1233); a field's
// final value must also be within the range of double (1.8e308).
inline constexpr int kNumberBits = 4096;
// Terms of one field's value when it is multiplied out (estimated before expanding it).
inline constexpr double kExpandedTerms = 1000;
// Moving joints (degrees of freedom) of a model, unless --max-joints raises it. Generation of
// the four main functions takes about a minute at 50 joints and grows as n^3.
inline constexpr int kJoints = 100;

}  // namespace symdyn::limits
