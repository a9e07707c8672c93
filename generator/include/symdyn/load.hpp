#pragma once
// Loads any model file: YAML DH tables by default, URDF files by their extension.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "symdyn/model.hpp"

namespace symdyn {

struct LoadOptions {
  std::string path;
  // URDF only.
  std::string base;                // root link; default: the URDF's root
  std::string tip;                 // tip link; default: the whole tree
  std::string name;                // model name; default: the robot's name
  std::vector<double> gravity;     // physical gravity; default (0, 0, -9.81)
};

bool is_urdf_path(const std::string& path);

// Throws InputError on bad input (including URDF-only options given for a YAML model).
Model load_model(const LoadOptions& options);

}  // namespace symdyn
