// Independent numeric oracle for the symdyn tests, built on Orocos KDL 1.5.1.
//
// Tests compare symdyn's (generated or runtime) dynamics against these values. To keep the oracle
// INDEPENDENT, nothing here uses symdyn's own model, loaders or kinematics: the KDL chains are built
// directly from DH numbers typed into the test, or from a URDF parsed with urdfdom (the same way ROS
// kdl_parser converts URDF to KDL). See tests/data/reference/README.md.
//
// Conventions
//   * gravity is the PHYSICAL gravity acceleration expressed in the base frame, e.g. (0, 0, -9.81).
//     (KDL's solvers take exactly that.)
//   * Vectors are indexed by joint, 0-based, in chain order (root -> tip).
//   * Matrices are returned row-major, n*n.
//   * Joint "armature" (DhRow::armature, KDL Joint::inertia) is included in tau() and on the diagonal
//     of M(); it drops out of Cqd() and G(). KDL ignores joint damping/friction entirely.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>

namespace symdyn::test {

// One link of a DH table.
//   Standard DH (distal):  A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i moves along/about z_{i-1}.
//   Modified DH (Craig):   T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); joint i moves along/about z_i.
//                          In a Modified row, `alpha` and `a` are alpha_{i-1}, a_{i-1} (the Craig / RTB 'modified' layout).
// Joint variable: revolute  -> theta_i = theta + q_i   (theta is a constant offset)
//                 prismatic -> d_i     = d + q_i       (d is a constant offset; theta is a fixed rotation)
// Inertial data is expressed in link frame {i} (the frame at the distal end of the DH transform):
//   com = COM position in {i};  I = {Ixx, Iyy, Izz, Ixy, Ixz, Iyz} about the COM, axes parallel to {i}
//   (NOTE: KDL order; Corke's toolboxes use [Ixx Iyy Izz Ixy Iyz Ixz]).
// armature = reflected motor inertia on the joint axis (e.g. G^2 Jm), KDL Joint::inertia.
struct DhRow {
  bool revolute = true;
  double alpha = 0, a = 0, d = 0, theta = 0;
  double mass = 0;
  std::array<double, 3> com{};  // in link frame {i}
  std::array<double, 6> I{};    // Ixx, Iyy, Izz, Ixy, Ixz, Iyz about COM, link-frame axes
  double armature = 0;
};

enum class Dh { Modified, Standard };

// Serial chain oracle (KDL::Chain + ChainIdSolver_RNE / ChainDynParam).
class KdlOracle {
 public:
  static KdlOracle from_dh(Dh convention, const std::vector<DhRow>& rows, std::array<double, 3> gravity);
  // Chain base -> tip (link names) of a URDF parsed with urdfdom, converted like ROS kdl_parser.
  // Fixed joints become KDL Joint::Fixed segments (KDL lumps them). Continuous joints are revolute.
  // Throws std::runtime_error if the file does not parse or base/tip is not a chain.
  static KdlOracle from_urdf_chain(const std::string& urdf_path, const std::string& base, const std::string& tip,
                                   std::array<double, 3> gravity);
  // Escape hatch: wrap a hand-built chain.
  static KdlOracle from_chain(const KDL::Chain& chain, std::array<double, 3> gravity);

  int dof() const;
  // Names of the movable joints in chain order (from_dh: "joint1".."jointN").
  std::vector<std::string> joint_names() const;

  // Inverse dynamics, ChainIdSolver_RNE (no external wrenches); includes armature * qdd.
  std::vector<double> tau(const std::vector<double>& q, const std::vector<double>& qd,
                          const std::vector<double>& qdd) const;
  // Same, with one external wrench per SEGMENT (KDL convention: wrench exerted BY THE ENVIRONMENT ON the
  // segment, expressed in the segment's tip frame, reference point = tip-frame origin, [f; m]).
  // Note: from_dh(Modified) creates two segments per link, so the index is 2*i+1 for link i.
  std::vector<double> tau_with_wrenches(const std::vector<double>& q, const std::vector<double>& qd,
                                        const std::vector<double>& qdd,
                                        const std::vector<std::array<double, 6>>& f_ext) const;
  // Convenience: a wrench exerted by the environment ON the last segment (tip frame), [f; m].
  std::vector<double> tau_with_tip_wrench(const std::vector<double>& q, const std::vector<double>& qd,
                                          const std::vector<double>& qdd, const std::array<double, 6>& f_tip) const;

  std::vector<double> M(const std::vector<double>& q) const;  // row-major n*n, ChainDynParam::JntToMass
  std::vector<double> Cqd(const std::vector<double>& q,
                          const std::vector<double>& qd) const;  // ChainDynParam::JntToCoriolis
  std::vector<double> G(const std::vector<double>& q) const;     // ChainDynParam::JntToGravity

  const KDL::Chain& chain() const { return chain_; }
  std::array<double, 3> gravity() const { return {gravity_.x(), gravity_.y(), gravity_.z()}; }

 private:
  KdlOracle(KDL::Chain chain, std::array<double, 3> gravity);
  KDL::Chain chain_;
  KDL::Vector gravity_;
};

// Tree oracle for branched URDFs (KDL::Tree + TreeIdSolver_RNE). The whole URDF is converted, rooted at
// the URDF root link (whose own inertia KDL cannot represent and which is fixed anyway).
// q, qd, qdd and the result are indexed like joint_names() (KDL's internal q_nr order).
class KdlTreeOracle {
 public:
  static KdlTreeOracle from_urdf(const std::string& path, std::array<double, 3> gravity);

  int dof() const;
  std::vector<std::string> joint_names() const;
  // Index of a joint in joint_names(); throws if unknown or not movable.
  int joint_index(const std::string& name) const;

  std::vector<double> tau(const std::vector<double>& q, const std::vector<double>& qd,
                          const std::vector<double>& qdd) const;

  const KDL::Tree& tree() const { return tree_; }

 private:
  KdlTreeOracle(KDL::Tree tree, std::array<double, 3> gravity);
  KDL::Tree tree_;
  KDL::Vector gravity_;
  std::vector<std::string> joint_names_;
};

}  // namespace symdyn::test
