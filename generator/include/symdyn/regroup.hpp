#pragma once
// Regrouping of inertial parameters (the base parameters of Khalil and Bennis, 1990), for
// code generation only.
//
// For a revolute joint j with axis a, the part of link j's mass distribution that is invariant
// under rotation about a (its mass at the origin, the first moment along a, and the inertia
// lambda (E - a a^T)) moves with link j's parent whatever the joint angle, and spinning it
// about a costs no torque. It is therefore moved into the parent (or dropped when the parent is
// the fixed base). For a root body only the inertia about its fixed axis and the first moment
// that gravity acts on matter. The torques are exactly the same; the generated code is smaller
// because many parameters become zero.

#include "symdyn/kinematics.hpp"

namespace symdyn {

// The same tree with `has_moments` set on every body (h, J about the frame origin), regrouped.
SymTree regroup(const SymTree& tree);

// For each body of a regrouped tree: true when no torque depends on its joint angle. That is a
// revolute leaf (no child bodies) whose parameters are invariant under rotation about its axis a:
// first moment h parallel to a and J = alpha a a^T + beta (E - a a^T), e.g. a wrist flange with
// its centre of mass on the axis and equal inertias across it. Every quantity of the leaf is
// then the same vector turned by Rot(a, theta), and so are the force and moment it exerts on its
// parent, expressed in the parent's frame, and n . a. Computing the leaf at theta = 0 gives the
// same torques without cos(theta) and sin(theta).
std::vector<bool> angle_free_leaves(const SymTree& regrouped);

}  // namespace symdyn
