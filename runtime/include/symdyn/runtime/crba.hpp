#pragma once
// Joint-space mass matrix by the composite-rigid-body algorithm (Walker and Orin, 1982, method 3;
// Featherstone, "Rigid Body Dynamics Algorithms", 2008, section 6.2 and Table 6.2), written once
// for any scalar type, in the frames of rt::Tree and with the joint positions of newton_euler.
//
// Body i's inertial parameters are taken as moments about the origin of its frame {i}: mass m,
// first moment h = m c and inertia J about the origin (Body::h, Body::J when has_moments, else
// made from com and inertia as newton_euler's `first_moments` does). From the tips inward, the
// composite inertia (m_c, h_c, J_c) of the subtree of body i, in {i}, is its own plus each
// child k's moved into {i} by ^{i}R_k = R and ^{i}P_k = P:
//   m' = m,  h' = R h + m P,
//   J' = R J R^T + 2 (P . u) E - u P^T - P u^T + m ((P . P) E - P P^T),   u = R h
// (the parallel-axis shift of every mass point r -> R r + P, summed). Column j: the spatial
// momentum of the composite body j moving with the unit motion of joint j, in {j}, about the
// origin,
//   revolute, axis a:   f = a x h_c,  n = J_c a       prismatic:  f = m_c a,  n = h_c x a,
// gives M_jj = a . n (revolute) or a . f (prismatic), plus the armature; it is then carried to
// each ancestor as a force, f' = R f, n' = R n + P x f', and M_ij = S_i . (f, n) in {i} there.
// M_ij = 0 when neither of i, j is an ancestor of the other.
//
// The `bind` hook is the one of newton_euler: with GiNaC::ex and a ProgramBuilder it names each
// intermediate (every composite-inertia entry, every force entry), with double it is the
// identity. A hook with section(std::string) gets a label before each block.

#include <string>
#include <vector>

#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/runtime/tree.hpp"

namespace symdyn::rt {

struct CrbaOptions {
  bool armature = true;  // add the link-side armature armature_i to M_ii
};

namespace crba_detail {
template <class B>
auto label(B& bind, const std::string& text, int) -> decltype(bind.section(text), void()) {
  bind.section(text);
}
template <class B>
void label(B&, const std::string&, long) {}
}  // namespace crba_detail

// M(q), n x n row-major: the lower triangle is computed and mirrored into the upper one.
template <class S, class Bind>
void crba(const Tree<S>& tree, const JointPosition<S>* pos, S* M, Bind&& bind,
          const CrbaOptions& opt = {}) {
  const int n = tree.dof();
  auto bv = [&](const Vec3<S>& v) { return Vec3<S>{bind(v[0]), bind(v[1]), bind(v[2])}; };
  std::vector<Mat3<S>> R(n);
  std::vector<Vec3<S>> P(n);
  std::vector<S> mc(n);
  std::vector<Vec3<S>> hc(n);
  std::vector<Mat3<S>> Jc(n);
  for (int i = 0; i < n * n; ++i) M[i] = S(0);

  for (int i = 0; i < n; ++i) {
    joint_transform(tree.bodies[i], pos[i], R[i], P[i]);
    for (auto& r : R[i]) r = bind(r);
    P[i] = bv(P[i]);
    origin_moments(tree.bodies[i], mc[i], hc[i], Jc[i]);
  }

  // Composite inertias, from the tips (children have larger indices than their parents).
  for (int i = n - 1; i >= 0; --i) {
    const int p = tree.bodies[i].parent;
    if (p < 0) continue;
    crba_detail::label(bind, "Composite inertia of link " + std::to_string(i + 1) + " in frame {" +
                                 std::to_string(p + 1) + "}", 0);
    const Mat3<S>& Ri = R[i];
    const Vec3<S>& Pi = P[i];
    const S& m = mc[i];
    const Vec3<S> u = bv(mul(Ri, hc[i]));
    const Mat3<S> RJ = mul(Ri, Jc[i]);
    const S pu = dot(Pi, u);
    const S pp = dot(Pi, Pi);
    mc[p] = bind(mc[p] + m);
    hc[p] = bv(hc[p] + u + scale(m, Pi));
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) {
        S rjr = RJ[3 * r] * Ri[3 * c] + RJ[3 * r + 1] * Ri[3 * c + 1] + RJ[3 * r + 2] * Ri[3 * c + 2];
        S shift = -(u[r] * Pi[c] + Pi[r] * u[c]) - m * Pi[r] * Pi[c];
        if (r == c) shift = shift + S(2) * pu + m * pp;
        Jc[p][3 * r + c] = bind(Jc[p][3 * r + c] + bind(rjr) + shift);
        if (c != r) Jc[p][3 * c + r] = Jc[p][3 * r + c];
      }
  }

  // Columns: the momentum of composite body j under joint j's unit motion, carried inward.
  for (int j = 0; j < n; ++j) {
    const Body<S>& bj = tree.bodies[j];
    crba_detail::label(bind, "Column " + std::to_string(j + 1) + " of M (composite rigid body)", 0);
    Vec3<S> f, nm;
    if (bj.kind == JointKind::Revolute) {
      f = bv(cross(bj.axis, hc[j]));
      nm = bv(mul(Jc[j], bj.axis));
    } else {
      f = bv(scale(mc[j], bj.axis));
      nm = bv(cross(hc[j], bj.axis));
    }
    S d = bj.kind == JointKind::Revolute ? dot(nm, bj.axis) : dot(f, bj.axis);
    if (opt.armature) d = d + bj.armature;
    M[j * n + j] = bind(d);
    for (int k = j; tree.bodies[k].parent >= 0;) {
      const int i = tree.bodies[k].parent;
      const Vec3<S> Rf = bv(mul(R[k], f));
      nm = bv(mul(R[k], nm) + cross(P[k], Rf));
      f = Rf;
      const Body<S>& bi = tree.bodies[i];
      M[j * n + i] = M[i * n + j] =
          bind(bi.kind == JointKind::Revolute ? dot(nm, bi.axis) : dot(f, bi.axis));
      k = i;
    }
  }
}

// Numeric convenience: M(q), n x n row-major, armature included.
template <class S>
std::vector<S> mass_matrix_crba(const Tree<S>& tree, const S* q, const CrbaOptions& opt = {}) {
  std::vector<JointPosition<S>> pos(tree.dof());
  for (int i = 0; i < tree.dof(); ++i) pos[i] = joint_position(tree.bodies[i], q[i]);
  std::vector<S> M(static_cast<size_t>(tree.dof()) * tree.dof());
  crba(tree, pos.data(), M.data(), IdentityBind{}, opt);
  return M;
}

}  // namespace symdyn::rt
