#pragma once
// Emission of the generated header from templates/dynamics.hpp.mustache (kainjow mustache, with
// escaping set to identity: C++ is not HTML). The template holds the layout only; every line of
// code comes from the generator and our C++ printer.

#include <string>

#include "symdyn/codegen.hpp"

namespace symdyn {

// The header text for `g` (deterministic: no timestamp).
std::string emit_header(const GeneratedModel& g);

// "<name>_dynamics.hpp"
std::string header_file_name(const GeneratedModel& g);

// The op-count table printed by `symdyn generate --stats`.
std::string stats_table(const GeneratedModel& g);

// The time each function took and, per optimizer pass, its runs, time and the operations it
// saved (printed after stats_table by `--stats`).
std::string timing_table(const GeneratedModel& g, const OptimizeStats& stats);

// Writes `text` to `path` through a temporary file renamed into place, so that a failure never
// leaves a half-written or truncated file. Throws std::runtime_error on failure.
void write_file_atomically(const std::string& path, const std::string& text);

// Whether `ns` is a valid C++ namespace name (identifiers separated by ::, no keywords).
bool is_valid_namespace(const std::string& ns);

}  // namespace symdyn
