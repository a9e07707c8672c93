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

}  // namespace symdyn
