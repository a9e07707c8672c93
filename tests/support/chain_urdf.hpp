#pragma once
// A "general" n-joint arm as URDF text, for the scale measurements (scripts/scale_chains.sh) and
// the large-chain codegen test (tests/codegen/chain.cpp).
//
// chain_urdf(n) is the robot "chain<n>": links base, l1..ln and revolute joints j1..jn (axis z of
// the joint frame), joint i from l(i-1) (base for i = 1) to l(i), with
//   * origin rpy = (+pi/2, 0, 0) for odd i and (-pi/2, 0, 0) for even i (alternating +-90 degree
//     twists, so no two consecutive axes are parallel),
//   * origin xyz = (x, 0, z) with x and z between 0.05 and 0.3 m;
// and every link l(i) with a mass between 0.5 and 3 kg, a centre of mass offset in all three
// coordinates (0.01..0.1 m, signs varying) and a full inertia tensor: that of a solid box
// (edges 0.04..0.3 m) turned by three angles, so every product of inertia is nonzero and the
// tensor is positive definite and satisfies the triangle inequality with a margin.
// All values are deterministic functions of the link index (no randomness): the same n always
// gives the same bytes, and chain_urdf(m) is a prefix of chain_urdf(n) link by link for m < n.

#include <string>

namespace symdyn::test {

std::string chain_urdf(int n);

}  // namespace symdyn::test
