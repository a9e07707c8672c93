#pragma once
// A KDL chain of a symdyn model, for the benchmark.

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "symdyn/runtime/tree.hpp"

namespace symdyn::bench {

// One KDL segment per moving body, the chain KDL users get from kdl_parser for a URDF: each joint
// has its origin and axis in the parent's frame. Body i moves (R0, p0) Rot(axis, offset + q)
// (revolute) or (R0, p0 + R0 axis (offset + q)) (prismatic) relative to its parent, so the segment
// is Joint(origin p0, axis R0 axis) with tip frame (R0 Rot(axis, offset), p0) or
// (R0, p0 + R0 axis offset): KDL's pose(q) * f_tip is then exactly the body's frame {i}.
// The inertia (about the COM, axes of {i}) is in the tip frame {i}; the armature becomes the
// KDL joint inertia. Throws std::invalid_argument if the tree is not a serial chain.
KDL::Chain kdl_chain(const rt::Tree<double>& tree);

inline KDL::Vector kdl_gravity(const rt::Tree<double>& tree) {
  return KDL::Vector(tree.gravity[0], tree.gravity[1], tree.gravity[2]);
}

}  // namespace symdyn::bench
