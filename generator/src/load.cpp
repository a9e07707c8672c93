#include "symdyn/load.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "symdyn/error.hpp"
#include "symdyn/urdf_loader.hpp"
#include "symdyn/yaml_loader.hpp"

namespace symdyn {

namespace {

// The file name's extension, lower case, without the dot ("" if none).
std::string extension(const std::string& path) {
  const auto dot = path.rfind('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// Whether the file's first character other than white space (and a UTF-8 byte-order mark) is
// '<', as in XML; false if it cannot be read.
bool starts_like_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[512];
  in.read(buf, sizeof buf);
  const std::string head(buf, static_cast<size_t>(in.gcount()));
  size_t i = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return i < head.size() && head[i] == '<';
}

}  // namespace

bool is_urdf_path(const std::string& path) {
  const std::string ext = extension(path);
  return ext == "urdf" || ext == "xml";
}

// The link count limit (symdyn/limits.hpp): the error is at the first moving joint beyond it.
void check_joint_count(const Model& m, int max_joints) {
  const int n = m.dof();
  if (n <= max_joints) return;
  int seen = 0;
  SourceLoc at{m.source_file, 0, 0};
  std::string which;
  for (const Link& l : m.links) {
    if (l.joint == JointType::Fixed) continue;
    if (++seen == max_joints + 1) {
      if (!l.loc.file.empty()) at = l.loc;
      which = "link '" + l.name + "' is moving joint " + std::to_string(seen) + " of " +
              std::to_string(n) + ": ";
      break;
    }
  }
  throw InputError(at, which + "the model has " + std::to_string(n) +
                           " moving joints, more than the limit of " +
                           std::to_string(max_joints) +
                           " (generation time grows about as n^3: 50 joints take about a minute "
                           "for tau, M, G and qdd); pass --max-joints " + std::to_string(n) +
                           " to generate it anyway, or use --functions to generate less");
}

std::string snap_angles_hint(double distance) {
  double p = 1e-12;
  for (int e = -12; e <= 0 && p < distance; ++e) p = std::pow(10.0, e);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", p);
  return buf;
}

Model load_model(const LoadOptions& o) {
  if (!(o.snap_angles >= 0 && o.snap_angles <= LoadOptions::kMaxSnapAngles))
    throw InputError({o.path, 0, 0}, "--snap-angles must be between 0 and 0.01 rad: a larger "
                                     "tolerance would change the robot, not mend its numbers");
  if (is_urdf_path(o.path)) {
    Model m = load_urdf_model(o);
    check_joint_count(m, o.max_joints);
    return m;
  }
  if (!o.base.empty() || !o.tip.empty() || !o.name.empty() || !o.gravity.empty() || o.urdf_friction)
    throw InputError({o.path, 0, 0},
                     "--base, --tip, --name, --gravity and --urdf-friction apply to URDF models "
                     "only; a YAML model declares its own name, gravity and friction");
  // Every other name is read as a YAML DH table. Two mistakes get their own message: a xacro
  // macro file, and a URDF under another name; and a YAML error in a file whose name does not
  // say YAML says how the file was read.
  const std::string ext = extension(o.path);
  if (ext == "xacro")
    throw InputError({o.path, 0, 0},
                     "a .xacro file is a macro that expands to URDF, not a URDF itself; "
                     "expand it first (with ROS: xacro " + o.path +
                         " > robot.urdf) and give symdyn the .urdf");
  try {
    return load_yaml_model(o.path, o.max_joints, o.snap_angles);
  } catch (const InputError& e) {
    if (ext == "yaml" || ext == "yml" || e.loc().line == 0) throw;
    if (starts_like_xml(o.path))
      throw InputError({o.path, 0, 0},
                       "this file looks like XML, but only names ending in .urdf or .xml are "
                       "read as URDF (others as a YAML DH table); rename it to end in .urdf");
    throw InputError(e.loc(), std::string(e.what()) +
                                  " (the file was read as a YAML DH table: names not ending in "
                                  ".urdf or .xml are)");
  }
}

}  // namespace symdyn
