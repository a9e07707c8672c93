#pragma once
// Recursive Newton-Euler inverse dynamics, Craig "Introduction to Robotics" section 6.5,
// eqs. (6.45)-(6.53), written once for any scalar type.
//
// With `double` it is the numeric reference RNEA. With `GiNaC::ex` the generator runs it
// symbolically; the `bind` hook then names each non-trivial intermediate as a fresh symbol
// (the "customized Newton-Euler"), or expands it into canonical form for `inspect`.
// For plain numbers `bind` is the identity.
//
// Gravity enters as the base acceleration ^0vdot_0 = -g (Craig section 6.5, "inclusion of gravity").

#include <cmath>
#include <vector>

#include "symdyn/runtime/tree.hpp"

namespace symdyn::rt {

// Position of joint i: cosine and sine of theta_i for a revolute joint, the displacement d_i for
// a prismatic one.
template <class S>
struct JointPosition {
  S c{};
  S s{};
  S d{};
};

// The quantities of one link, in its own frame {i}, as the lecture derives them.
template <class S>
struct LinkQuantities {
  Mat3<S> R{};  // ^{parent}R_i
  Vec3<S> P{};  // ^{parent}P_i
  Vec3<S> omega{}, omega_dot{}, v_dot{}, v_dot_c{}, F{}, N{}, f{}, n{};
  S tau{};
};

struct NewtonEulerOptions {
  bool gravity = true;   // include the base acceleration -g
  bool armature = true;  // add the link-side armature term armature_i * qdd_i
  // Take moments about the link frame origin with the first moment h = m c and the inertia
  // J = I_c + m ((c.c) E - c c^T) (Luh, Walker and Paul's form): F = m vdot + omega_dot x h
  // + omega x (omega x h), N = J omega_dot + omega x J omega + h x vdot, and n_i has no
  // Pc x F term. Same torques as Craig's form, fewer operations in generated code; vdot_c is
  // then not computed and F, N are about the link origin.
  bool first_moments = false;
};

// Angle sums for runs of parallel revolute joints (Craig's c23): when body i's joint rotates
// about the same axis as its parent's and nothing else lies between the two frames (R0 = I,
// as for alpha_{i-1} = 0 in a DH table), ^{top-1}R_i = R0_top Rot(axis, theta_top + ... +
// theta_i) for the first joint `top` of the run, so omega_i and omega_dot_i can come straight
// from top's parent with the cosine and sine of the sum:
//   omega_i     = R^T omega_top-1 + (qd_top + ... + qd_i) axis
//   omega_dot_i = R^T omega_dot_top-1 + (R^T omega_top-1) x (qd_top + ... + qd_i) axis
//                 + (qdd_top + ... + qdd_i) axis.
// Inward, the same rotations carry moments: the part of n_i along the common axis is what every
// joint of the run reads (tau_k = n_k . axis) and no rotation about that axis changes it, so only
// that part goes to the parent; the part across the axis goes straight to the frame of the run's
// first joint's parent, rotated by the sum (one rotation instead of one per joint; where that
// frame needs only some components, as at a root whose torque is n . z, the rotations across the
// run are gone). li.n of a body inside a run then leaves out what the run's later links send
// across the axis (it went ahead to that parent); its part along the axis is complete.
// `top[i]` is that first joint (i itself when body i starts no run) and `pos[i]` holds the
// cosine and sine of the sum, for the i with top[i] != i.
template <class S>
struct AngleSums {
  std::vector<int> top;
  std::vector<JointPosition<S>> pos;
};

// Mass m, first moment h = m c and inertia J = I_c + m ((c.c) E - c c^T) about the origin of
// {i}, in {i} (the first_moments form; the regrouped parameters already are).
template <class S>
void origin_moments(const Body<S>& b, S& m, Vec3<S>& h, Mat3<S>& J) {
  m = b.mass;
  if (b.has_moments) {
    h = b.h;
    J = b.J;
    return;
  }
  h = scale(b.mass, b.com);
  const S cc = dot(b.com, b.com);
  J = b.inertia;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      J[3 * r + c] = J[3 * r + c] + b.mass * ((r == c ? cc : S(0)) - b.com[r] * b.com[c]);
}

struct IdentityBind {
  template <class S>
  const S& operator()(const S& x) const {
    return x;
  }
};

namespace detail {
// Calls bind.section(link, outward) when the hook has one (the code generator labels the
// statements of each link with it).
template <class B>
auto section(B& bind, int link, bool outward, int) -> decltype(bind.section(link, outward), void()) {
  bind.section(link, outward);
}
template <class B>
void section(B&, int, bool, long) {}
}  // namespace detail

template <class S>
JointPosition<S> joint_position(const Body<S>& b, const S& q) {
  using std::cos;
  using std::sin;
  JointPosition<S> p;
  if (b.kind == JointKind::Revolute) {
    p.c = cos(b.offset + q);
    p.s = sin(b.offset + q);
  } else {
    p.d = b.offset + q;
  }
  return p;
}

// ^{parent}R_i and ^{parent}P_i of body b at joint position jp.
template <class S>
void joint_transform(const Body<S>& b, const JointPosition<S>& jp, Mat3<S>& R, Vec3<S>& P) {
  if (b.kind == JointKind::Revolute) {
    R = mul(b.R0, axis_rotation(b.axis, jp.c, jp.s));
    P = b.p0;
  } else {
    R = b.R0;
    P = b.p0 + scale(jp.d, mul(b.R0, b.axis));
  }
}

// tau = ID(q, qd, qdd) for the rigid bodies (plus armature if enabled). `steps`, when given,
// receives every intermediate quantity of every link.
template <class S, class Bind>
void newton_euler(const Tree<S>& tree, const JointPosition<S>* pos, const S* qd, const S* qdd,
                  S* tau, Bind&& bind, const NewtonEulerOptions& opt = {},
                  std::vector<LinkQuantities<S>>* steps = nullptr,
                  const AngleSums<S>* sums = nullptr) {
  const int n = tree.dof();
  auto bv = [&](const Vec3<S>& v) { return Vec3<S>{bind(v[0]), bind(v[1]), bind(v[2])}; };
  std::vector<Mat3<S>> R_sum(n);  // ^{parent of top}R_i for a body i inside a run of angle sums
  std::vector<LinkQuantities<S>> local;
  std::vector<LinkQuantities<S>>& L = steps ? *steps : local;
  L.assign(n, LinkQuantities<S>{});

  const Vec3<S> zero{S(0), S(0), S(0)};
  const Vec3<S> base_v_dot = opt.gravity ? Vec3<S>{-tree.gravity[0], -tree.gravity[1],
                                                   -tree.gravity[2]}
                                         : zero;

  // Outward iteration, i = 0 .. n-1 (Craig's i+1 = 1 .. n).
  for (int i = 0; i < n; ++i) {
    const Body<S>& b = tree.bodies[i];
    LinkQuantities<S>& li = L[i];
    detail::section(bind, i, true, 0);
    Mat3<S> R;
    Vec3<S> P;
    joint_transform(b, pos[i], R, P);
    for (auto& r : R) r = bind(r);
    li.R = R;
    li.P = bv(P);

    const Vec3<S>& omega_p = b.parent < 0 ? zero : L[b.parent].omega;
    const Vec3<S>& omega_dot_p = b.parent < 0 ? zero : L[b.parent].omega_dot;
    const Vec3<S>& v_dot_p = b.parent < 0 ? base_v_dot : L[b.parent].v_dot;

    const Vec3<S> v_dot_in = mul_transpose(
        R, cross(omega_dot_p, li.P) + cross(omega_p, cross(omega_p, li.P)) + v_dot_p);
    if (sums && sums->top[i] != i) {
      // The angle-sum form of (6.45) and (6.46), from the parent of the run's first joint.
      const int top = sums->top[i];
      const Body<S>& bt = tree.bodies[top];
      Mat3<S> Rs = mul(bt.R0, axis_rotation(b.axis, sums->pos[i].c, sums->pos[i].s));
      for (auto& r : Rs) r = bind(r);
      R_sum[i] = Rs;
      const Vec3<S>& omega_t = bt.parent < 0 ? zero : L[bt.parent].omega;
      const Vec3<S>& omega_dot_t = bt.parent < 0 ? zero : L[bt.parent].omega_dot;
      S qd_sum = qd[top], qdd_sum = qdd[top];
      for (int k = i; k != top; k = tree.bodies[k].parent) {
        qd_sum = qd_sum + qd[k];
        qdd_sum = qdd_sum + qdd[k];
      }
      const Vec3<S> omega_t_in = bv(mul_transpose(Rs, omega_t));
      li.omega = bv(omega_t_in + scale(bind(qd_sum), b.axis));
      li.omega_dot = bv(mul_transpose(Rs, omega_dot_t) +
                        cross(omega_t_in, scale(bind(qd_sum), b.axis)) +
                        scale(bind(qdd_sum), b.axis));
      li.v_dot = bv(v_dot_in);
    } else if (b.kind == JointKind::Revolute) {
      const Vec3<S> omega_in = bv(mul_transpose(R, omega_p));  // ^{i+1}R_i ^i omega_i
      li.omega = bv(omega_in + scale(qd[i], b.axis));                             // (6.45)
      li.omega_dot = bv(mul_transpose(R, omega_dot_p) + cross(omega_in, scale(qd[i], b.axis)) +
                        scale(qdd[i], b.axis));                                     // (6.46)
      li.v_dot = bv(v_dot_in);                                                      // (6.47)
    } else {
      li.omega = bv(mul_transpose(R, omega_p));                                     // (6.45')
      li.omega_dot = bv(mul_transpose(R, omega_dot_p));                             // (6.46')
      li.v_dot = bv(v_dot_in + cross(scale(S(2), li.omega), scale(qd[i], b.axis)) +
                    scale(qdd[i], b.axis));                                         // (6.47')
    }
    if (opt.first_moments) {
      S m;
      Vec3<S> h;
      Mat3<S> J;
      origin_moments(b, m, h, J);
      li.F = bv(scale(m, li.v_dot) + cross(li.omega_dot, h) +
                cross(li.omega, cross(li.omega, h)));
      li.N = bv(mul(J, li.omega_dot) + cross(li.omega, mul(J, li.omega)) + cross(h, li.v_dot));
      continue;
    }
    li.v_dot_c = bv(cross(li.omega_dot, b.com) + cross(li.omega, cross(li.omega, b.com)) +
                    li.v_dot);                                                      // (6.48)
    li.F = bv(scale(b.mass, li.v_dot_c));                                           // (6.49)
    li.N = bv(mul(b.inertia, li.omega_dot) +
              cross(li.omega, mul(b.inertia, li.omega)));                           // (6.50)
  }

  // Inward iteration: f_i = F_i + sum_children R f_c, n_i = N_i + Pc x F_i + sum_children
  // (R n_c + P_c x R f_c); for a chain these are (6.51) and (6.52).
  std::vector<Vec3<S>> f_acc(n, zero), n_acc(n, zero);
  for (int i = n - 1; i >= 0; --i) {
    const Body<S>& b = tree.bodies[i];
    LinkQuantities<S>& li = L[i];
    detail::section(bind, i, false, 0);
    li.f = bv(li.F + f_acc[i]);
    li.n = bv(opt.first_moments ? li.N + n_acc[i] : li.N + cross(b.com, li.F) + n_acc[i]);
    li.tau = bind(b.kind == JointKind::Revolute ? dot(li.n, b.axis) : dot(li.f, b.axis));  // (6.53)
    if (opt.armature) li.tau = bind(li.tau + b.armature * qdd[i]);
    tau[i] = li.tau;
    if (b.parent >= 0) {
      const Vec3<S> Rf = bv(mul(li.R, li.f));
      f_acc[b.parent] = bv(f_acc[b.parent] + Rf);
      if (sums && sums->top[i] != i) {
        // Inside a run (R0 = I): the axis part of n_i to the parent, unrotated; the rest to the
        // parent of the run's first joint, by the rotation of the angle sum.
        const Vec3<S> along = scale(dot(li.n, b.axis), b.axis);
        n_acc[b.parent] = bv(n_acc[b.parent] + along + cross(li.P, Rf));
        const int before = tree.bodies[sums->top[i]].parent;
        if (before >= 0) n_acc[before] = bv(n_acc[before] + mul(R_sum[i], li.n - along));
      } else {
        n_acc[b.parent] = bv(n_acc[b.parent] + mul(li.R, li.n) + cross(li.P, Rf));
      }
    }
  }
}

// Numeric convenience: tau = RNEA(q, qd, qdd) including armature (friction excluded).
template <class S>
void rnea(const Tree<S>& tree, const S* q, const S* qd, const S* qdd, S* tau,
          const NewtonEulerOptions& opt = {}) {
  std::vector<JointPosition<S>> pos(tree.dof());
  for (int i = 0; i < tree.dof(); ++i) pos[i] = joint_position(tree.bodies[i], q[i]);
  newton_euler(tree, pos.data(), qd, qdd, tau, IdentityBind{}, opt);
}

// Joint friction F(qd): viscous_i qd_i + (coulomb_pos_i if qd_i > 0, coulomb_neg_i if qd_i < 0).
template <class S>
void joint_friction(const Tree<S>& tree, const S* qd, S* f) {
  for (int i = 0; i < tree.dof(); ++i) {
    const Body<S>& b = tree.bodies[i];
    f[i] = b.viscous * qd[i] +
           (qd[i] > S(0) ? b.coulomb_pos : (qd[i] < S(0) ? b.coulomb_neg : S(0)));
  }
}

}  // namespace symdyn::rt
