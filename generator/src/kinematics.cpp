#include "symdyn/kinematics.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "symdyn/error.hpp"

namespace symdyn {
namespace {

using GiNaC::ex;
using V3 = rt::Vec3<ex>;
using M3 = rt::Mat3<ex>;
using rt::operator+;
using rt::operator-;

const M3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

// cos(a) and sin(a) of a DH angle. Where GiNaC has no closed form for a constant angle (0.3,
// 1.5708, 45.5 degrees = 91 pi/360; it has one for pi/6 or pi/4), the pair is the exact rational
// point of the unit circle c = (1 - t^2) / (1 + t^2), s = 2t / (1 + t^2) at t = tan(a/2) in long
// double (64 bits; a itself to 30 digits), within about 1e-19 of the true values: c^2 + s^2 = 1
// holds exactly, so the terms it cancels cancel in the equations and the generated code, as they
// do for pi/2, and `inspect` prints numbers instead of cos(1.5708). A symbolic angle stays
// symbolic. Without `unit_circle` (TreeOptions), GiNaC's cos(a) and sin(a) as they are.
std::pair<ex, ex> cos_sin(const ex& a, bool unit_circle) {
  ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  if (!unit_circle || (GiNaC::is_a<GiNaC::numeric>(c) && GiNaC::is_a<GiNaC::numeric>(s))) return {c, s};
  const ex v = [&] {  // 30 digits, GiNaC's global precision restored however evalf ends
    struct Digits30 {
      long saved = GiNaC::Digits;
      Digits30() { GiNaC::Digits = 30; }
      ~Digits30() { GiNaC::Digits = saved; }
    } digits;
    return GiNaC::evalf(a);
  }();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return {c, s};
  const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(v);
  const double hi = x.to_double();
  const long double angle = static_cast<long double>(hi) + (x - hi).to_double();
  const long double t = std::tan(angle / 2);
  if (!std::isfinite(t) || !std::isfinite(hi)) return {c, s};
  if (t == 0) return {GiNaC::numeric(1), GiNaC::numeric(0)};
  int e = 0;
  const long double m = std::frexp(std::fabs(t), &e);  // |t| = m 2^e, m in [1/2, 1)
  const auto k = static_cast<unsigned long>(std::ldexp(m, 64));  // exact: 64 bits
  GiNaC::numeric tr = GiNaC::numeric(k) * GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(2), e - 64));
  if (t < 0) tr = -tr;
  const GiNaC::numeric d = 1 + tr * tr;
  return {(1 - tr * tr) / d, 2 * tr / d};
}

M3 rot_x(const ex& a, bool unit_circle) {
  const auto [c, s] = cos_sin(a, unit_circle);
  return {1, 0, 0, 0, c, -s, 0, s, c};
}
M3 rot_z(const ex& a, bool unit_circle) {
  const auto [c, s] = cos_sin(a, unit_circle);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

V3 expand(const V3& v) { return {v[0].expand(), v[1].expand(), v[2].expand()}; }
M3 expand(const M3& m) {
  M3 r;
  for (int i = 0; i < 9; ++i) r[i] = m[i].expand();
  return r;
}

struct Frame {  // a frame expressed in another: x_parent = R x_child + p
  M3 R = kIdentity;
  V3 p{0, 0, 0};
};
Frame compose(const Frame& a, const Frame& b) {  // a then b
  return {expand(rt::mul(a.R, b.R)), expand(a.p + rt::mul(a.R, b.p))};
}

struct MassProps {
  ex m = 0;
  V3 c{0, 0, 0};
  M3 I{0, 0, 0, 0, 0, 0, 0, 0, 0};
};

// S(r) = (r.r) E - r r^T: the inertia of a unit point mass at r about the origin.
M3 point_inertia(const V3& r) {
  const ex rr = rt::dot(r, r);
  M3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = (i == j ? rr : ex(0)) - r[i] * r[j];
  return out;
}

// Combines two rigid bodies given in the same frame (parallel-axis theorem).
MassProps combine(const MassProps& a, const MassProps& b) {
  MassProps out;
  out.m = (a.m + b.m).expand();
  if (out.m.is_zero()) {
    for (int i = 0; i < 9; ++i) out.I[i] = (a.I[i] + b.I[i]).expand();
    return out;
  }
  for (int k = 0; k < 3; ++k) out.c[k] = GiNaC::normal((a.m * a.c[k] + b.m * b.c[k]) / out.m);
  const M3 Sa = point_inertia(a.c - out.c), Sb = point_inertia(b.c - out.c);
  for (int i = 0; i < 9; ++i)
    out.I[i] = GiNaC::normal(a.I[i] + a.m * Sa[i] + b.I[i] + b.m * Sb[i]);
  return out;
}

// Mass properties of `mp` (given in a frame F) expressed in frame B, where F sits at `f` in B.
MassProps transformed(const MassProps& mp, const Frame& f) {
  MassProps out;
  out.m = mp.m;
  out.c = expand(f.p + rt::mul(f.R, mp.c));
  out.I = expand(rt::mul(rt::mul(f.R, mp.I), rt::transpose(f.R)));
  return out;
}

struct Parsed {
  const SymbolTable& sym;
  const Link& link;
  ex operator()(const Expr& e, const std::string& field) const {
    return sym.parse(e, "link '" + link.name + "' " + field);
  }
};

MassProps link_mass(const Parsed& P) {
  const Link& l = P.link;
  MassProps mp;
  mp.m = P(l.mass, "mass");
  for (int k = 0; k < 3; ++k) mp.c[k] = P(l.com[k], "com");
  const Inertia& in = l.inertia;
  const ex ixx = P(in.ixx, "inertia.ixx"), iyy = P(in.iyy, "inertia.iyy"),
           izz = P(in.izz, "inertia.izz"), ixy = P(in.ixy, "inertia.ixy"),
           ixz = P(in.ixz, "inertia.ixz"), iyz = P(in.iyz, "inertia.iyz");
  mp.I = {ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz};
  return mp;
}

// The placement of one link: frame of the joint in the parent link's frame (before motion), the
// joint axis and offset, and the link's own frame {i} in the joint frame.
struct LinkPlacement {
  Frame joint;  // R0, p0
  V3 axis{0, 0, 1};
  ex offset = 0;
  Frame post;   // link frame {i} in the joint frame (standard DH: Dx(a_i) Rx(alpha_i))
  Frame fixed;  // for fixed joints: the whole constant transform parent -> {i}
};

LinkPlacement placement_of(const Model& model, const Parsed& P, bool unit_circle) {
  const Link& l = P.link;
  LinkPlacement out;
  if (l.dh) {
    const ex alpha = P(l.dh->alpha, "alpha"), a = P(l.dh->a, "a"), d = P(l.dh->d, "d"),
             theta = P(l.dh->theta, "theta");
    if (model.convention == Convention::Modified) {
      // ^{i-1}_iT = Rx(alpha) Dx(a) Rz(theta) Dz(d)
      const Frame pre{rot_x(alpha, unit_circle), V3{a, 0, 0}};
      const Frame fixed = compose(pre, Frame{rot_z(theta, unit_circle), V3{0, 0, d}});
      out.fixed = fixed;
      if (l.joint == JointType::Revolute) {
        out.joint = compose(pre, Frame{kIdentity, V3{0, 0, d}});
        out.offset = theta;
      } else {
        out.joint = compose(pre, Frame{rot_z(theta, unit_circle), V3{0, 0, 0}});
        out.offset = d;
      }
    } else {
      // ^{i-1}_iT = Rz(theta) Dz(d) Dx(a) Rx(alpha); the parent's joint frame J_{i-1} carries
      // the previous row's Dx(a_{i-1}) Rx(alpha_{i-1}) as its `post`, applied by the caller.
      out.post = Frame{rot_x(alpha, unit_circle), V3{a, 0, 0}};
      out.fixed = compose(Frame{rot_z(theta, unit_circle), V3{0, 0, d}}, out.post);
      if (l.joint == JointType::Revolute) {
        out.joint = Frame{kIdentity, V3{0, 0, d}};
        out.offset = theta;
      } else {
        out.joint = Frame{rot_z(theta, unit_circle), V3{0, 0, 0}};
        out.offset = d;
      }
    }
  } else if (l.placement) {
    const Placement& pl = *l.placement;
    for (int k = 0; k < 9; ++k) out.joint.R[k] = P(pl.R[k], "origin rotation");
    for (int k = 0; k < 3; ++k) out.joint.p[k] = P(pl.p[k], "origin xyz");
    for (int k = 0; k < 3; ++k) out.axis[k] = P(pl.axis[k], "axis");
    out.fixed = out.joint;
  } else {
    throw InputError(l.loc, "link '" + l.name + "' has neither DH parameters nor a placement");
  }
  return out;
}

}  // namespace

SymTree build_tree(const Model& model, const SymbolTable& sym, const TreeOptions& options) {
  SymTree tree;
  const ex g0 = sym.parse(model.gravity[0], "gravity[0]");
  const ex g1 = sym.parse(model.gravity[1], "gravity[1]");
  const ex g2 = sym.parse(model.gravity[2], "gravity[2]");
  tree.gravity = {g0, g1, g2};

  // For every model link: the body it belongs to (-1: the base) and its frame {i} in that
  // body's frame.
  std::vector<int> body_of(model.links.size(), -1);
  std::vector<Frame> frame_in_body(model.links.size());
  std::vector<MassProps> body_mass;

  for (size_t li = 0; li < model.links.size(); ++li) {
    const Link& l = model.links[li];
    const Parsed P{sym, l};
    const LinkPlacement pl = placement_of(model, P, options.unit_circle);
    const int parent_body = l.parent < 0 ? -1 : body_of[l.parent];
    const Frame parent_frame = l.parent < 0 ? Frame{} : frame_in_body[l.parent];
    const MassProps own = link_mass(P);

    if (l.joint == JointType::Fixed) {
      body_of[li] = parent_body;
      frame_in_body[li] = compose(parent_frame, pl.fixed);
      if (parent_body >= 0)
        body_mass[parent_body] =
            combine(body_mass[parent_body], transformed(own, frame_in_body[li]));
      continue;
    }

    rt::Body<ex> b;
    b.name = l.name;
    b.parent = parent_body;
    b.kind = l.joint == JointType::Revolute ? rt::JointKind::Revolute : rt::JointKind::Prismatic;
    const Frame joint = compose(parent_frame, pl.joint);
    b.R0 = joint.R;
    b.p0 = joint.p;
    b.axis = expand(pl.axis);
    b.offset = pl.offset;
    const JointTerms& jt = l.terms;
    if (jt.armature) {
      b.armature = P(*jt.armature, "armature");
      tree.has_armature = true;
    }
    if (jt.viscous) b.viscous = P(*jt.viscous, "viscous");
    if (jt.coulomb) {
      b.coulomb_pos = P((*jt.coulomb)[0], "coulomb[0]");
      b.coulomb_neg = P((*jt.coulomb)[1], "coulomb[1]");
    }
    if (jt.has_friction()) tree.has_friction = true;

    body_of[li] = static_cast<int>(tree.bodies.size());
    frame_in_body[li] = pl.post;
    body_mass.push_back(transformed(own, pl.post));
    tree.bodies.push_back(std::move(b));
  }
  for (size_t i = 0; i < tree.bodies.size(); ++i) {
    tree.bodies[i].mass = body_mass[i].m;
    tree.bodies[i].com = expand(body_mass[i].c);
    tree.bodies[i].inertia = expand(body_mass[i].I);
  }
  return tree;
}

namespace {
double to_number(const ex& e, const GiNaC::exmap& values, const std::string& what) {
  const ex v = GiNaC::evalf(e.subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw InputError({}, what + " does not evaluate to a number (" +
                             [&] {
                               std::ostringstream os;
                               os << v;
                               return os.str();
                             }() +
                             "); give values for all symbolic parameters");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}
}  // namespace

rt::Tree<double> to_double(const SymTree& t, const GiNaC::exmap& values) {
  rt::Tree<double> out;
  auto num = [&](const ex& e) { return to_number(e, values, "tree entry"); };
  for (int k = 0; k < 3; ++k) out.gravity[k] = num(t.gravity[k]);
  out.has_armature = t.has_armature;
  out.has_friction = t.has_friction;
  for (const auto& b : t.bodies) {
    rt::Body<double> d;
    d.name = b.name;
    d.parent = b.parent;
    d.kind = b.kind;
    for (int k = 0; k < 9; ++k) d.R0[k] = num(b.R0[k]);
    for (int k = 0; k < 3; ++k) d.p0[k] = num(b.p0[k]);
    for (int k = 0; k < 3; ++k) d.axis[k] = num(b.axis[k]);
    d.offset = num(b.offset);
    d.mass = num(b.mass);
    for (int k = 0; k < 3; ++k) d.com[k] = num(b.com[k]);
    for (int k = 0; k < 9; ++k) d.inertia[k] = num(b.inertia[k]);
    d.armature = num(b.armature);
    d.viscous = num(b.viscous);
    d.coulomb_pos = num(b.coulomb_pos);
    d.coulomb_neg = num(b.coulomb_neg);
    out.bodies.push_back(d);
  }
  return out;
}

rt::Tree<double> numeric_tree(const Model& model, const std::map<std::string, double>& values) {
  const SymbolTable sym(model);
  GiNaC::exmap subs;
  for (size_t i = 0; i < sym.parameters().size(); ++i) {
    const std::string& name = sym.parameter_names()[i];
    auto it = values.find(name);
    if (it == values.end())
      throw InputError({model.source_file, 0, 0},
                       "symbolic parameter '" + name + "' needs a numeric value here");
    subs[sym.parameters()[i]] = it->second;
  }
  return to_double(build_tree(model, sym), subs);
}

}  // namespace symdyn
