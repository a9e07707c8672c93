#pragma once
// The robot model: plain, immutable data produced by a loader (YAML DH table or URDF).
//
// No GiNaC here. Every scalar is an `Expr`: the source text of a number or of an expression in
// the model's parameters (`pi/2`, `0.5*l2`), together with where it came from, so that later
// stages can report errors at the right file, line and column.
//
// Conventions (the single place they are stated; see also README "Conventions"):
//  * Modified DH (Craig, the default):  ^{i-1}_iT = Rx(alpha_{i-1}) Dx(a_{i-1}) Rz(theta_i) Dz(d_i).
//  * Standard DH:                       ^{i-1}_iT = Rz(theta_i) Dz(d_i) Dx(a_i) Rx(alpha_i).
//  * Revolute joint i: theta_i = theta + q_i.  Prismatic joint i: d_i = d + q_i.
//  * `gravity` is the physical gravity acceleration in the base frame {0}; Newton-Euler uses the
//    base acceleration ^0vdot_0 = -gravity.
//  * `com` and `inertia` are in the link frame {i}; the inertia is about the centre of mass.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace symdyn {

struct SourceLoc {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
  int col = 0;   // 1-based; 0 when unknown
};

struct Expr {
  std::string text = "0";
  SourceLoc loc;

  Expr() = default;
  Expr(std::string t, SourceLoc l = {}) : text(std::move(t)), loc(std::move(l)) {}
};

using Vec3Expr = std::array<Expr, 3>;
using Mat3Expr = std::array<Expr, 9>;  // row-major

enum class Convention { Modified, Standard };
enum class JointType { Revolute, Prismatic, Fixed };

struct Inertia {  // about the COM, axes of the link frame
  Expr ixx, iyy, izz, ixy, ixz, iyz;
};

// Link-side joint terms, already converted from a `motor:` block when one was given:
// armature G^2 Jm, viscous G^2 B, Coulomb |G| Tc (the Robotics Toolbox's convention).
struct JointTerms {
  std::optional<Expr> armature;
  std::optional<Expr> viscous;
  std::optional<std::array<Expr, 2>> coulomb;  // [for qd > 0, for qd < 0]; RTB: Tc- is negative
  bool has_friction() const { return viscous.has_value() || coulomb.has_value(); }
  bool empty() const { return !armature && !has_friction(); }
};

struct DhParams {  // modified: alpha_{i-1}, a_{i-1}, d_i, theta_i; standard: alpha_i, a_i, d_i, theta_i
  Expr alpha, a, d, theta;
};

// A general placement, for URDF joints: the joint frame in the parent link's frame before the
// joint moves, and the joint axis (a unit vector) in the joint frame.
struct Placement {
  Mat3Expr R;
  Vec3Expr p;
  Vec3Expr axis;
};

struct Link {
  std::string name;
  std::string joint_name;  // URDF joint name; empty for DH rows
  JointType joint = JointType::Revolute;
  int parent = -1;  // index into Model::links; -1 is the base. DH tables are chains (parent = i-1).
  std::optional<DhParams> dh;        // DH models
  std::optional<Placement> placement;  // URDF models
  Expr mass;
  Vec3Expr com;
  Inertia inertia;
  JointTerms terms;
  SourceLoc loc;  // where the link is declared
};

struct Parameter {
  std::string name;
  std::optional<Expr> value;  // nullopt: stays a symbol
  SourceLoc loc;
  bool symbolic() const { return !value.has_value(); }
};

struct Model {
  std::string name;
  Convention convention = Convention::Modified;
  Vec3Expr gravity;
  std::vector<Parameter> parameters;  // in declaration order
  std::vector<Link> links;            // parents come before children
  std::string source_file;            // as given by the user
  std::string source_sha256;          // of the file's bytes
  std::vector<std::string> notes;     // loader remarks (e.g. snapped rotation entries)

  int dof() const {
    int n = 0;
    for (const auto& l : links) n += l.joint != JointType::Fixed;
    return n;
  }
  bool has_symbolic_parameters() const {
    for (const auto& p : parameters)
      if (p.symbolic()) return true;
    return false;
  }
};

}  // namespace symdyn
