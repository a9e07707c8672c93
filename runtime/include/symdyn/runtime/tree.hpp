#pragma once
// A kinematic tree of rigid bodies, templated on the scalar: `double` for the numeric reference
// and `GiNaC::ex` in the generator. One body per moving joint; fixed joints have already been
// merged into their parent by the model builder.
//
// Frames: body i's frame {i} is its joint frame. Before the joint moves, {i} sits at (R0, p0) in
// the parent's frame. A revolute joint then rotates {i} about `axis` (a unit vector in {i}) by
// theta_i = offset + q_i; a prismatic joint translates it along `axis` by d_i = offset + q_i.
// For a DH table the axis is z and (R0, p0) is Rx(alpha_{i-1}) Dx(a_{i-1}), as in Craig.
// `com` and `inertia` (about the COM) are in {i}.

#include <array>
#include <string>
#include <vector>

namespace symdyn::rt {

template <class S>
using Vec3 = std::array<S, 3>;
template <class S>
using Mat3 = std::array<S, 9>;  // row-major

enum class JointKind { Revolute, Prismatic };

template <class S>
struct Body {
  std::string name;
  int parent = -1;  // index of the parent body; -1 is the fixed base {0}
  JointKind kind = JointKind::Revolute;
  Mat3<S> R0{};  // ^{parent}R_{i} at zero joint motion
  Vec3<S> p0{};  // ^{parent}P_{i}
  Vec3<S> axis{};
  S offset{};  // theta offset (revolute) or d offset (prismatic)
  S mass{};
  Vec3<S> com{};
  Mat3<S> inertia{};  // about the COM, in {i}
  // Optional: the inertial parameters as moments about the frame origin (used by Newton-Euler
  // with `first_moments`): mass `mass`, first moment h = m c and inertia J about the origin of
  // {i}. They may be a regrouped (base-parameter) set that is not a physical body.
  bool has_moments = false;
  Vec3<S> h{};
  Mat3<S> J{};
  // Link-side joint terms (armature G^2 Jm, viscous G^2 B, Coulomb |G| Tc).
  S armature{};
  S viscous{};
  S coulomb_pos{};
  S coulomb_neg{};
};

template <class S>
struct Tree {
  std::vector<Body<S>> bodies;  // parents before children
  Vec3<S> gravity{};            // physical gravity acceleration in {0}
  bool has_armature = false;
  bool has_friction = false;
  int dof() const { return static_cast<int>(bodies.size()); }
};

// Small fixed-size linear algebra that works for any scalar with + - * (double, GiNaC::ex,
// autodiff types).
template <class S>
Vec3<S> operator+(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class S>
Vec3<S> operator-(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class S>
Vec3<S> scale(const S& k, const Vec3<S>& a) {
  return {k * a[0], k * a[1], k * a[2]};
}
template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class S>
Vec3<S> mul(const Mat3<S>& R, const Vec3<S>& v) {  // R v
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
template <class S>
Vec3<S> mul_transpose(const Mat3<S>& R, const Vec3<S>& v) {  // R^T v
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}
template <class S>
Mat3<S> mul(const Mat3<S>& A, const Mat3<S>& B) {
  Mat3<S> C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
  return C;
}
template <class S>
Mat3<S> transpose(const Mat3<S>& A) {
  return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]};
}

// Rotation by the angle with cosine c and sine s about the unit axis a (Rodrigues):
// R = c I + s [a]x + (1 - c) a a^T.
template <class S>
Mat3<S> axis_rotation(const Vec3<S>& a, const S& c, const S& s) {
  const S one_c = S(1) - c;
  return {c + one_c * a[0] * a[0],        one_c * a[0] * a[1] - s * a[2], one_c * a[0] * a[2] + s * a[1],
          one_c * a[1] * a[0] + s * a[2], c + one_c * a[1] * a[1],        one_c * a[1] * a[2] - s * a[0],
          one_c * a[2] * a[0] - s * a[1], one_c * a[2] * a[1] + s * a[0], c + one_c * a[2] * a[2]};
}

}  // namespace symdyn::rt
