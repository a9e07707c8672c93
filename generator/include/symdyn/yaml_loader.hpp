#pragma once
// Loads a model file in format v1 (YAML DH table; see README "Model format").

#include <string>

#include "symdyn/limits.hpp"
#include "symdyn/model.hpp"

namespace symdyn {

// Reads and validates `path`. Throws InputError (with file, line and column) on any problem:
// unreadable file, YAML syntax, missing/unknown/mistyped field, unknown joint type, bad or
// undeclared expression, negative mass, impossible inertia, zero links, misused degrees.
// DH angles may be in degrees (`angles: degrees`, or a value like `-90deg`); numeric angles at
// round-off distance from a multiple of pi/2 are snapped to it exactly. Both, and near misses,
// are reported in Model::notes (see the top of yaml_loader.cpp).
// A model with more than `max_joints` moving joints is refused at the first link beyond the
// limit (symdyn/limits.hpp).
// `snap_angles` (rad) is the snapping tolerance (LoadOptions::snap_angles, `--snap-angles`).
Model load_yaml_model(const std::string& path, int max_joints = limits::kJoints,
                      double snap_angles = 1e-12);

// Same, from text already in memory; `path` is used for messages only.
Model load_yaml_model_from_string(const std::string& text, const std::string& path,
                                  int max_joints = limits::kJoints, double snap_angles = 1e-12);

}  // namespace symdyn
