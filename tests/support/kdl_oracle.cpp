// Independent KDL oracle: see kdl_oracle.hpp. Deliberately uses nothing from symdyn.
#include "support/kdl_oracle.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <urdf_model/joint.h>
#include <urdf_model/link.h>
#include <urdf_model/model.h>
#include <urdf_model/pose.h>
#include <urdf_parser/urdf_parser.h>

namespace symdyn::test {
namespace {

KDL::Vector to_kdl(const std::array<double, 3>& v) { return KDL::Vector(v[0], v[1], v[2]); }

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("KdlOracle: " + what); }

void check_kdl(int rc, const char* what) {
  if (rc < 0) {
    std::ostringstream os;
    os << what << " failed with KDL error code " << rc;
    fail(os.str());
  }
}

KDL::JntArray to_jnt(const std::vector<double>& v, unsigned n, const char* what) {
  if (v.size() != n) {
    std::ostringstream os;
    os << what << " has " << v.size() << " entries, expected " << n;
    fail(os.str());
  }
  KDL::JntArray a(n);
  for (unsigned i = 0; i < n; ++i) a(i) = v[i];
  return a;
}

std::vector<double> from_jnt(const KDL::JntArray& a) {
  std::vector<double> v(a.rows());
  for (unsigned i = 0; i < a.rows(); ++i) v[i] = a(i);
  return v;
}

// RigidBodyInertia(m, c, Ic): Ic is the rotational inertia ABOUT THE COM (KDL shifts it to the frame
// origin itself), argument order (Ixx, Iyy, Izz, Ixy, Ixz, Iyz); c and the axes are the segment tip frame.
KDL::RigidBodyInertia dh_inertia(const DhRow& r) {
  return KDL::RigidBodyInertia(r.mass, to_kdl(r.com),
                               KDL::RotationalInertia(r.I[0], r.I[1], r.I[2], r.I[3], r.I[4], r.I[5]));
}

// ---------------------------------------------------------------------------------------------
// DH -> KDL.
//
// A KDL Segment(joint, f_tip, I) has pose(q) = joint.pose(q) * f_tip: the joint motion is applied FIRST,
// in the segment's root frame, then the constant tip frame. The inertia I is expressed in the tip frame.
// Joint::RotZ pose(q) = Rz(q), Joint::TransZ pose(q) = Tz(q) (scale 1, offset 0: all constant offsets are
// put into f_tip instead of KDL's joint offset, so there is only one mechanism to get right).
// KDL::Frame(R, p) is the homogeneous transform [R p; 0 1] = Trans(p) * Rot(R).
//
// Standard DH, one segment per link, root = frame {i-1}, tip = frame {i}:
//   wanted  A_i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)                         (revolute)
//               = Rz(q) * [Rz(theta) Tz(d) Tx(a) Rx(alpha)] = RotZ-joint(q) * Frame::DH(a, alpha, d, theta)
//   wanted  A_i = Rz(theta) Tz(d + q) Tx(a) Rx(alpha)                         (prismatic)
//               = Tz(q) * Frame::DH(a, alpha, d, theta)     (Rz(theta) and Tz(q) commute: same axis)
//               = TransZ-joint(q) * Frame::DH(a, alpha, d, theta)
//   Frame::DH(a, alpha, d, theta) = Rz(theta) Tz(d) Tx(a) Rx(alpha) (Denavit-Hartenberg 1955; checked
//   numerically in test_kdl_oracle.cpp). The joint axis is z of the segment root, i.e. z_{i-1}. Correct.
//   Inertia of link i in the tip frame {i}. (Frame::DH_Craig1989 is NOT usable for modified DH because
//   KDL would apply the joint before the Rx/Tx part.)
//
// Modified DH (Craig), two segments per link i:
//   wanted  T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
//   segment 2i   ("link<i>_fixed"): Joint::Fixed, f_tip = Frame(RotX(alpha), Vector(a,0,0))
//                    = [Rx(alpha), (a,0,0)] = Rx(alpha) Tx(a)   (Rx leaves the x-axis fixed), no inertia.
//                    Its tip frame is the intermediate frame {i'} whose z axis IS joint axis z_i.
//   segment 2i+1 ("link<i>"), revolute: Joint::RotZ, f_tip = Frame(RotZ(theta), Vector(0,0,d))
//                    = Tz(d) Rz(theta); pose(q) = Rz(q) Tz(d) Rz(theta) = Rz(theta + q) Tz(d). Correct.
//   segment 2i+1, prismatic: Joint::TransZ, f_tip = Frame(RotZ(theta), Vector(0,0,d)) = Tz(d) Rz(theta);
//                    pose(q) = Tz(q) Tz(d) Rz(theta) = Rz(theta) Tz(d + q). Correct (theta offset and d offset
//                    both honoured; the joint axis z_{i'} = z_i is unaffected by Rz(theta)).
//   Inertia of link i in the tip frame of segment 2i+1 = frame {i}.
// ---------------------------------------------------------------------------------------------
KDL::Chain chain_from_dh(Dh convention, const std::vector<DhRow>& rows) {
  KDL::Chain chain;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const DhRow& r = rows[k];
    const std::string idx = std::to_string(k + 1);
    const KDL::Joint joint("joint" + idx, r.revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ,
                           /*scale=*/1.0, /*offset=*/0.0, /*inertia=*/r.armature);
    if (convention == Dh::Standard) {
      chain.addSegment(KDL::Segment("link" + idx, joint, KDL::Frame::DH(r.a, r.alpha, r.d, r.theta), dh_inertia(r)));
    } else {
      chain.addSegment(KDL::Segment("link" + idx + "_fixed", KDL::Joint("fixed" + idx, KDL::Joint::Fixed),
                                    KDL::Frame(KDL::Rotation::RotX(r.alpha), KDL::Vector(r.a, 0.0, 0.0))));
      chain.addSegment(KDL::Segment("link" + idx, joint,
                                    KDL::Frame(KDL::Rotation::RotZ(r.theta), KDL::Vector(0.0, 0.0, r.d)),
                                    dh_inertia(r)));
    }
  }
  return chain;
}

// ---------------------------------------------------------------------------------------------
// URDF -> KDL, following ROS kdl_parser (treeFromUrdfModel):
//   joint:   Joint(name, F.p, F.M * axis, RotAxis | TransAxis) with F = parent_to_joint_origin_transform,
//            i.e. origin and axis expressed in the PARENT link frame (the segment root); fixed -> Joint::Fixed
//            (a fixed segment: KDL lumps its inertia into the parent), continuous = revolute.
//            Such a joint's pose(q) is the rotation/translation about/along that axis line, so
//            pose(q) * F = F * Rot(axis, q): URDF semantics.
//   segment: Segment(child_link, joint, F, inertia); the tip frame is the child link frame.
//   inertia: URDF gives I about the COM in the frame of <inertial><origin> (xyz, rpy). KDL wants it about
//            the COM with link-frame axes: rotate by the origin's rotation R: I_link = R I R^T (done by
//            KDL's RigidBodyInertia rotation operator on a massless body, as kdl_parser does), and
//            c = origin.xyz.
//   The root link's inertia cannot be represented (KDL's root is fixed), exactly as in kdl_parser.
// ---------------------------------------------------------------------------------------------
KDL::Vector to_kdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }
KDL::Rotation to_kdl(const urdf::Rotation& r) { return KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w); }
KDL::Frame to_kdl(const urdf::Pose& p) { return KDL::Frame(to_kdl(p.rotation), to_kdl(p.position)); }

KDL::Joint to_kdl(const urdf::Joint& j) {
  const KDL::Frame F = to_kdl(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(j.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(j.name, F.p, F.M * to_kdl(j.axis), KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(j.name, F.p, F.M * to_kdl(j.axis), KDL::Joint::TransAxis);
    default:
      // kdl_parser converts unsupported types (floating, planar) to fixed with a warning. An oracle that
      // silently changes the model is worse than none: refuse.
      fail("joint '" + j.name + "' has a type (floating/planar/unknown) the oracle does not support");
  }
}

KDL::RigidBodyInertia to_kdl(const urdf::Inertial& in) {
  const KDL::Frame origin = to_kdl(in.origin);
  const KDL::RotationalInertia I_com_inertial_axes(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  // Rotate to link axes: massless body, so the rotation operator only rotates the rotational inertia.
  const KDL::RigidBodyInertia rotated = origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), I_com_inertial_axes);
  return KDL::RigidBodyInertia(in.mass, origin.p, rotated.getRotationalInertia());
}

void add_children(const urdf::LinkConstSharedPtr& link, KDL::Tree& tree) {
  for (const urdf::LinkSharedPtr& child : link->child_links) {
    const urdf::JointSharedPtr& pj = child->parent_joint;
    if (!pj) fail("link '" + child->name + "' has no parent joint");
    const KDL::RigidBodyInertia I = child->inertial ? to_kdl(*child->inertial) : KDL::RigidBodyInertia::Zero();
    const KDL::Segment seg(child->name, to_kdl(*pj), to_kdl(pj->parent_to_joint_origin_transform), I);
    if (!tree.addSegment(seg, pj->parent_link_name))
      fail("could not add segment '" + child->name + "' to the KDL tree");
    add_children(child, tree);
  }
}

struct ParsedUrdf {
  urdf::ModelInterfaceSharedPtr model;
  KDL::Tree tree;
};

ParsedUrdf tree_from_urdf(const std::string& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) fail("urdfdom could not parse '" + path + "'");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail("URDF '" + path + "' has no root link");
  KDL::Tree tree(root->name);
  add_children(root, tree);
  return {model, tree};
}

}  // namespace

// ============================== KdlOracle ==============================

KdlOracle::KdlOracle(KDL::Chain chain, std::array<double, 3> gravity)
    : chain_(std::move(chain)), gravity_(to_kdl(gravity)) {}

KdlOracle KdlOracle::from_dh(Dh convention, const std::vector<DhRow>& rows, std::array<double, 3> gravity) {
  return KdlOracle(chain_from_dh(convention, rows), gravity);
}

KdlOracle KdlOracle::from_chain(const KDL::Chain& chain, std::array<double, 3> gravity) {
  return KdlOracle(chain, gravity);
}

KdlOracle KdlOracle::from_urdf_chain(const std::string& urdf_path, const std::string& base, const std::string& tip,
                                     std::array<double, 3> gravity) {
  ParsedUrdf p = tree_from_urdf(urdf_path);
  if (!p.model->getLink(base)) fail("URDF has no link '" + base + "'");
  if (!p.model->getLink(tip)) fail("URDF has no link '" + tip + "'");
  // Require base to be an ancestor of tip (KDL's getChain would otherwise build a reversed chain).
  bool found = (base == tip);
  for (urdf::LinkConstSharedPtr l = p.model->getLink(tip); l && !found; l = l->getParent())
    found = (l->name == base);
  if (!found) fail("link '" + base + "' is not an ancestor of '" + tip + "'");
  KDL::Chain chain;
  if (!p.tree.getChain(base, tip, chain)) fail("KDL::Tree::getChain(" + base + ", " + tip + ") failed");
  return KdlOracle(chain, gravity);
}

int KdlOracle::dof() const { return static_cast<int>(chain_.getNrOfJoints()); }

std::vector<std::string> KdlOracle::joint_names() const {
  std::vector<std::string> names;
  for (const KDL::Segment& s : chain_.segments)
    if (s.getJoint().getType() != KDL::Joint::Fixed) names.push_back(s.getJoint().getName());
  return names;
}

std::vector<double> KdlOracle::tau(const std::vector<double>& q, const std::vector<double>& qd,
                                   const std::vector<double>& qdd) const {
  return tau_with_wrenches(q, qd, qdd, {});
}

std::vector<double> KdlOracle::tau_with_wrenches(const std::vector<double>& q, const std::vector<double>& qd,
                                                 const std::vector<double>& qdd,
                                                 const std::vector<std::array<double, 6>>& f_ext) const {
  const unsigned n = chain_.getNrOfJoints();
  const unsigned ns = chain_.getNrOfSegments();
  KDL::Wrenches w(ns, KDL::Wrench::Zero());
  if (!f_ext.empty()) {
    if (f_ext.size() != ns) fail("f_ext must have one wrench per segment (" + std::to_string(ns) + ")");
    for (unsigned i = 0; i < ns; ++i)
      w[i] = KDL::Wrench(KDL::Vector(f_ext[i][0], f_ext[i][1], f_ext[i][2]),
                         KDL::Vector(f_ext[i][3], f_ext[i][4], f_ext[i][5]));
  }
  KDL::JntArray t(n);
  // The solver keeps a reference to chain_; construct it per call so KdlOracle stays copyable/movable.
  KDL::ChainIdSolver_RNE solver(chain_, gravity_);
  check_kdl(solver.CartToJnt(to_jnt(q, n, "q"), to_jnt(qd, n, "qd"), to_jnt(qdd, n, "qdd"), w, t),
            "ChainIdSolver_RNE::CartToJnt");
  return from_jnt(t);
}

std::vector<double> KdlOracle::tau_with_tip_wrench(const std::vector<double>& q, const std::vector<double>& qd,
                                                   const std::vector<double>& qdd,
                                                   const std::array<double, 6>& f_tip) const {
  std::vector<std::array<double, 6>> w(chain_.getNrOfSegments(), std::array<double, 6>{});
  if (w.empty()) fail("empty chain");
  w.back() = f_tip;
  return tau_with_wrenches(q, qd, qdd, w);
}

std::vector<double> KdlOracle::M(const std::vector<double>& q) const {
  const unsigned n = chain_.getNrOfJoints();
  KDL::JntSpaceInertiaMatrix H(n);
  KDL::ChainDynParam dp(chain_, gravity_);
  check_kdl(dp.JntToMass(to_jnt(q, n, "q"), H), "ChainDynParam::JntToMass");
  std::vector<double> out(static_cast<std::size_t>(n) * n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) out[static_cast<std::size_t>(i) * n + j] = H(i, j);
  return out;
}

std::vector<double> KdlOracle::Cqd(const std::vector<double>& q, const std::vector<double>& qd) const {
  const unsigned n = chain_.getNrOfJoints();
  KDL::JntArray c(n);
  KDL::ChainDynParam dp(chain_, gravity_);
  check_kdl(dp.JntToCoriolis(to_jnt(q, n, "q"), to_jnt(qd, n, "qd"), c), "ChainDynParam::JntToCoriolis");
  return from_jnt(c);
}

std::vector<double> KdlOracle::G(const std::vector<double>& q) const {
  const unsigned n = chain_.getNrOfJoints();
  KDL::JntArray g(n);
  KDL::ChainDynParam dp(chain_, gravity_);
  check_kdl(dp.JntToGravity(to_jnt(q, n, "q"), g), "ChainDynParam::JntToGravity");
  return from_jnt(g);
}

// ============================== KdlTreeOracle ==============================

KdlTreeOracle::KdlTreeOracle(KDL::Tree tree, std::array<double, 3> gravity)
    : tree_(std::move(tree)), gravity_(to_kdl(gravity)) {
  std::vector<std::pair<unsigned, std::string>> movable;
  for (const auto& kv : tree_.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(kv.second).getJoint();
    if (j.getType() != KDL::Joint::Fixed) movable.emplace_back(GetTreeElementQNr(kv.second), j.getName());
  }
  std::sort(movable.begin(), movable.end());
  for (std::size_t i = 0; i < movable.size(); ++i) {
    if (movable[i].first != i) fail("unexpected KDL tree joint numbering");
    joint_names_.push_back(movable[i].second);
  }
  if (joint_names_.size() != tree_.getNrOfJoints()) fail("KDL tree joint count mismatch");
}

KdlTreeOracle KdlTreeOracle::from_urdf(const std::string& path, std::array<double, 3> gravity) {
  return KdlTreeOracle(tree_from_urdf(path).tree, gravity);
}

int KdlTreeOracle::dof() const { return static_cast<int>(tree_.getNrOfJoints()); }

std::vector<std::string> KdlTreeOracle::joint_names() const { return joint_names_; }

int KdlTreeOracle::joint_index(const std::string& name) const {
  const auto it = std::find(joint_names_.begin(), joint_names_.end(), name);
  if (it == joint_names_.end()) fail("tree has no movable joint '" + name + "'");
  return static_cast<int>(it - joint_names_.begin());
}

std::vector<double> KdlTreeOracle::tau(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& qdd) const {
  const unsigned n = tree_.getNrOfJoints();
  KDL::JntArray t(n);
  KDL::TreeIdSolver_RNE solver(tree_, gravity_);
  check_kdl(solver.CartToJnt(to_jnt(q, n, "q"), to_jnt(qd, n, "qd"), to_jnt(qdd, n, "qdd"), KDL::WrenchMap(), t),
            "TreeIdSolver_RNE::CartToJnt");
  return from_jnt(t);
}

}  // namespace symdyn::test
