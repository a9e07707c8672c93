#pragma once
// Loads any model file: YAML DH tables by default, URDF files by their extension.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "symdyn/limits.hpp"
#include "symdyn/model.hpp"

namespace symdyn {

struct LoadOptions {
  std::string path;
  // URDF only.
  std::string base;                // root link; default: the URDF's root
  std::string tip;                 // tip link; default: the whole tree
  std::string name;                // model name; default: the robot's name
  std::vector<double> gravity;     // physical gravity; default (0, 0, -9.81)
  // At most this many moving joints (symdyn/limits.hpp; `--max-joints N` on the command line).
  int max_joints = limits::kJoints;
};

bool is_urdf_path(const std::string& path);

// Throws InputError on bad input (including URDF-only options given for a YAML model, and a
// model with more than options.max_joints moving joints).
Model load_model(const LoadOptions& options);

// Throws InputError at the first link beyond `max_joints` moving joints (symdyn/limits.hpp).
void check_joint_count(const Model& model, int max_joints);

}  // namespace symdyn
