#include "symdyn/regroup.hpp"

namespace symdyn {

using GiNaC::ex;
using V3 = rt::Vec3<ex>;
using M3 = rt::Mat3<ex>;
using rt::operator+;
using rt::operator-;

namespace {

V3 expand(const V3& v) { return {v[0].expand(), v[1].expand(), v[2].expand()}; }
M3 expand(const M3& m) {
  M3 r;
  for (int i = 0; i < 9; ++i) r[i] = m[i].expand();
  return r;
}
M3 add(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 9; ++i) r[i] = (a[i] + b[i]).expand();
  return r;
}
M3 sub(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 9; ++i) r[i] = (a[i] - b[i]).expand();
  return r;
}
bool is_zero(const V3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }

// (r.r) E - r r^T scaled by k, plus the first-moment terms of the parallel-axis theorem:
// moving a body (mass m, first moment h, inertia J about O) to O' with O = O' + p gives
// J' = J + m ((p.p) E - p p^T) + 2 (p.h) E - (p h^T + h p^T).
M3 shift(const M3& J, const ex& m, const V3& h, const V3& p) {
  const ex pp = rt::dot(p, p), ph = rt::dot(p, h);
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const ex e = i == k ? ex(1) : ex(0);
      r[3 * i + k] = (J[3 * i + k] + m * (pp * e - p[i] * p[k]) + 2 * ph * e -
                      (p[i] * h[k] + h[i] * p[k]))
                         .expand();
    }
  return r;
}

}  // namespace

SymTree regroup(const SymTree& in) {
  SymTree t = in;
  const int n = t.dof();
  for (auto& b : t.bodies) {
    if (b.has_moments) continue;  // already about the origin (identify::standard_tree)
    b.has_moments = true;
    b.h = expand(rt::scale(b.mass, b.com));
    b.J = shift(b.inertia, b.mass, V3{0, 0, 0}, b.com);
  }
  for (int j = n - 1; j >= 0; --j) {
    auto& b = t.bodies[j];
    if (b.kind == rt::JointKind::Prismatic) {
      // A sliding link turns with its parent (omega_j = R0^T omega_parent), and its inertia only
      // adds the couple J omega_dot + omega x J omega, the same at every point and no force: that
      // couple belongs to the parent, rotated by the constant R0 (J_parent += R0 J R0^T). At the
      // root it reaches no joint (a prismatic joint's torque is f . axis).
      if (b.parent >= 0) {
        auto& p = t.bodies[b.parent];
        p.J = add(p.J, expand(rt::mul(rt::mul(b.R0, b.J), rt::transpose(b.R0))));
      }
      for (auto& e : b.J) e = 0;
      continue;
    }
    if (b.kind != rt::JointKind::Revolute) continue;
    const V3& a = b.axis;
    // lambda zeroes one diagonal entry perpendicular to an axis-aligned joint axis.
    ex lambda = 0;
    if (a[0].is_zero() && a[1].is_zero()) lambda = b.J[4];        // z: YY
    else if (a[1].is_zero() && a[2].is_zero()) lambda = b.J[8];   // x: ZZ
    else if (a[0].is_zero() && a[2].is_zero()) lambda = b.J[0];   // y: XX
    const ex ha = rt::dot(b.h, a).expand();
    const V3 h_inv = expand(rt::scale(ha, a));
    M3 J_inv;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) J_inv[3 * r + c] = (lambda * ((r == c ? 1 : 0) - a[r] * a[c])).expand();
    const ex m_inv = b.mass;

    b.mass = 0;
    b.h = expand(b.h - h_inv);
    b.J = sub(b.J, J_inv);
    if (b.parent < 0) {
      // Root body about a fixed axis: tau = (a^T J a) qdd + a . (h x -g); nothing else of it
      // reaches any joint.
      const ex Jaa = rt::dot(a, rt::mul(b.J, a)).expand();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) b.J[3 * r + c] = (Jaa * a[r] * a[c]).expand();
      const V3 g_local = expand(rt::mul_transpose(b.R0, t.gravity));
      if (is_zero(expand(rt::cross(g_local, a)))) b.h = {0, 0, 0};
      continue;
    }
    // Move the invariant part into the parent's frame (R0, p0 at zero joint angle: the part is
    // invariant under the joint rotation, so the angle does not matter).
    auto& p = t.bodies[b.parent];
    const V3 h_par = expand(rt::mul(b.R0, h_inv));
    const M3 J_rot = expand(rt::mul(rt::mul(b.R0, J_inv), rt::transpose(b.R0)));
    p.J = add(p.J, shift(J_rot, m_inv, h_par, b.p0));
    p.h = expand(p.h + rt::scale(m_inv, b.p0) + h_par);
    p.mass = (p.mass + m_inv).expand();
  }
  return t;
}

std::vector<bool> angle_free_leaves(const SymTree& t) {
  const int n = t.dof();
  std::vector<bool> leaf(n, true), out(n, false);
  for (const auto& b : t.bodies)
    if (b.parent >= 0) leaf[b.parent] = false;
  for (int i = 0; i < n; ++i) {
    const auto& b = t.bodies[i];
    if (!leaf[i] || b.kind != rt::JointKind::Revolute || !b.has_moments) continue;
    const V3& a = b.axis;
    if (!is_zero(expand(rt::cross(b.h, a)))) continue;
    // J = alpha a a^T + beta (E - a a^T) with alpha = a^T J a and 2 beta = tr J - alpha.
    const ex alpha = rt::dot(a, rt::mul(b.J, a)).expand();
    const ex beta = ((b.J[0] + b.J[4] + b.J[8] - alpha) / 2).expand();
    bool invariant = true;
    for (int r = 0; r < 3 && invariant; ++r)
      for (int c = 0; c < 3 && invariant; ++c) {
        const ex want = alpha * a[r] * a[c] + beta * ((r == c ? 1 : 0) - a[r] * a[c]);
        invariant = (b.J[3 * r + c] - want).expand().is_zero();
      }
    out[i] = invariant;
  }
  return out;
}

}  // namespace symdyn
