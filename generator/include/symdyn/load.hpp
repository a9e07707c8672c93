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
  // <dynamics damping friction> of moving joints as viscous and (symmetric) Coulomb friction
  // (`--urdf-friction`); by default they are left out, with a note.
  bool urdf_friction = false;
  // At most this many moving joints (symdyn/limits.hpp; `--max-joints N` on the command line).
  int max_joints = limits::kJoints;
  // rad: a numeric angle (a DH alpha or theta, a URDF rpy) within this of a multiple of pi/2 is
  // replaced by that exact multiple, with a note (`--snap-angles TOL`). The default only mends
  // round-off; 1e-4 also takes truncated values such as the Kinova Gen3's rpy="1.5708 0 0".
  double snap_angles = kDefaultSnapAngles;
  static constexpr double kDefaultSnapAngles = 1e-12;
  static constexpr double kMaxSnapAngles = 1e-2;  // beyond this it would change the robot
};

bool is_urdf_path(const std::string& path);

// The --snap-angles value to suggest for an angle `distance` rad from a multiple of pi/2: the
// smallest power of ten at or above it ("1e-05" for 3.7e-06).
std::string snap_angles_hint(double distance);

// Throws InputError on bad input (including URDF-only options given for a YAML model, and a
// model with more than options.max_joints moving joints).
Model load_model(const LoadOptions& options);

// Throws InputError at the first link beyond `max_joints` moving joints (symdyn/limits.hpp).
void check_joint_count(const Model& model, int max_joints);

}  // namespace symdyn
