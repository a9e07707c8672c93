#include "kdl_chain.hpp"

#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <stdexcept>

namespace symdyn::bench {
namespace {

KDL::Vector to_kdl(const rt::Vec3<double>& v) { return KDL::Vector(v[0], v[1], v[2]); }

KDL::Rotation to_kdl(const rt::Mat3<double>& R) {
  return KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
}

}  // namespace

KDL::Chain kdl_chain(const rt::Tree<double>& tree) {
  KDL::Chain chain;
  for (int i = 0; i < tree.dof(); ++i) {
    const rt::Body<double>& b = tree.bodies[i];
    if (b.parent != i - 1) throw std::invalid_argument("kdl_chain: '" + b.name + "' branches");
    const KDL::Rotation R0 = to_kdl(b.R0);
    const KDL::Vector p0 = to_kdl(b.p0), axis = R0 * to_kdl(b.axis);
    const bool revolute = b.kind == rt::JointKind::Revolute;
    const KDL::Joint joint(b.name, p0, axis, revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis,
                           /*scale=*/1.0, /*offset=*/0.0, /*inertia=*/b.armature);
    const KDL::Frame tip = revolute
                               ? KDL::Frame(R0 * KDL::Rotation::Rot2(to_kdl(b.axis), b.offset), p0)
                               : KDL::Frame(R0, p0 + axis * b.offset);
    const rt::Mat3<double>& I = b.inertia;
    const KDL::RotationalInertia I_com(I[0], I[4], I[8], I[1], I[2], I[5]);
    chain.addSegment(
        KDL::Segment(b.name, joint, tip, KDL::RigidBodyInertia(b.mass, to_kdl(b.com), I_com)));
  }
  return chain;
}

}  // namespace symdyn::bench
