#pragma once
// Small helpers shared by the loaders' validation and error messages.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace symdyn {

// Levenshtein distance between two words.
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `word` if it is at most `max_edits` edits away (the first on ties),
// for "did you mean ...?" hints.
std::optional<std::string> closest_name(const std::string& word,
                                        const std::vector<std::string>& candidates,
                                        size_t max_edits);

// Shortest decimal text that reads back as the same double ("0.333", "1e-05", "-0.5"; "0" for
// both zeros).
std::string number_text(double v);

// Eigenvalues of a symmetric 3x3 matrix (cyclic Jacobi rotations), ascending: the principal
// moments of an inertia tensor.
std::array<double, 3> symmetric_eigenvalues(std::array<std::array<double, 3>, 3> A);

}  // namespace symdyn
