// The standard parameters and the base parameters (identify.hpp).

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "symdyn/error.hpp"
#include "symdyn/identify.hpp"
#include "symdyn/regroup.hpp"
#include "symdyn/runtime/newton_euler.hpp"

namespace symdyn::identify {

using GiNaC::ex;

const char* kind_name(Kind k) {
  static const char* const names[] = {"XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX",
                                      "MY", "MZ", "M",  "Ia", "Fv", "Fcp", "Fcn"};
  return names[static_cast<int>(k)];
}

namespace {

// Kind XX..ZZ -> index into a row-major 3x3 matrix (the upper triangle).
constexpr int kJ[6] = {0, 1, 2, 4, 5, 8};

// The 10 inertial entries of a body in Kind order, from its moments about the origin.
std::array<ex, kInertialKinds> entries(const ex& m, const rt::Vec3<ex>& h, const rt::Mat3<ex>& J) {
  std::array<ex, kInertialKinds> e;
  for (int k = 0; k < 6; ++k) e[k] = J[kJ[k]].expand();
  for (int k = 0; k < 3; ++k) e[6 + k] = h[k].expand();
  e[9] = m.expand();
  return e;
}

// Sets a body's moments (has_moments) from 10 entries in Kind order.
template <class S>
void set_entries(rt::Body<S>& b, const std::array<S, kInertialKinds>& e) {
  b.has_moments = true;
  for (int k = 0; k < 6; ++k) {
    const int r = kJ[k] / 3, c = kJ[k] % 3;
    b.J[3 * r + c] = e[k];
    b.J[3 * c + r] = e[k];
  }
  for (int k = 0; k < 3; ++k) b.h[k] = e[6 + k];
  b.mass = e[9];
}

bool nonzero(const ex& e) { return !e.expand().is_zero(); }

// The closest fraction with a denominator up to 10^7 when it is within 1e-11 (relative) of x,
// otherwise x as a floating-point number: coefficients of numerically found dependencies are
// products of the geometry's (exact, decimal) numbers.
ex rationalize(double x) {
  if (std::fabs(x) < 1e-13) return 0;
  const double ax = std::fabs(x);
  long long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  double r = ax;
  for (int it = 0; it < 40; ++it) {
    const double a = std::floor(r);
    const long long ai = static_cast<long long>(a);
    const long long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    if (q2 > 10000000) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::fabs(static_cast<double>(p1) / static_cast<double>(q1) - ax) <= 1e-11 * ax) {
      const GiNaC::numeric v = GiNaC::numeric(p1) / GiNaC::numeric(q1);
      return x < 0 ? ex(-v) : ex(v);
    }
    if (r - a < 1e-300) break;
    r = 1 / (r - a);
  }
  return GiNaC::numeric(x);
}

}  // namespace

std::vector<StandardParameter> standard_parameters(const SymTree& tree) {
  std::vector<StandardParameter> out;
  for (int i = 0; i < tree.dof(); ++i) {
    const auto& b = tree.bodies[i];
    ex m;
    rt::Vec3<ex> h;
    rt::Mat3<ex> J;
    rt::origin_moments(b, m, h, J);
    const auto e = entries(m, h, J);
    auto add = [&](Kind k, const ex& value) {
      StandardParameter p;
      p.name = kind_name(k) + std::to_string(i + 1);
      p.link = i;
      p.kind = k;
      p.symbol = GiNaC::symbol(p.name);
      p.value = value.expand();
      out.push_back(p);
    };
    for (int k = 0; k < kInertialKinds; ++k) add(static_cast<Kind>(k), e[k]);
    if (nonzero(b.armature)) add(Kind::Ia, b.armature);
    if (nonzero(b.viscous)) add(Kind::Fv, b.viscous);
    if (nonzero(b.coulomb_pos) || nonzero(b.coulomb_neg)) {
      add(Kind::Fcp, b.coulomb_pos);
      add(Kind::Fcn, b.coulomb_neg);
    }
  }
  return out;
}

namespace {
bool chosen(const std::vector<int>& links, int body) {  // body: 0-based; links: 1-based
  return links.empty() || std::find(links.begin(), links.end(), body + 1) != links.end();
}
}  // namespace

void declare_unknowns(Model& model, const std::vector<int>& links) {
  const SymbolTable plain(model);
  const int dof = model.dof();
  for (int l : links)
    if (l < 1 || l > dof)
      throw InputError({}, "--identify-links " + std::to_string(l) +
                               ": the model's links are numbered 1.." + std::to_string(dof));
  for (const auto& s : standard_parameters(build_tree(model, plain))) {
    if (!chosen(links, s.link)) continue;
    if (plain.table().count(s.name) || is_reserved_name(s.name))
      throw InputError({model.source_file, 0, 0},
                       "--identify names the standard parameter " + s.name +
                           ", but the model already has a parameter of that name; rename it");
    model.parameters.push_back({s.name, std::nullopt, {model.source_file, 0, 0}});
  }
}

SymTree unknown_tree(const SymTree& tree, const SymbolTable& symbols, const std::vector<int>& links) {
  std::vector<StandardParameter> standard;
  for (auto s : standard_parameters(tree))
    if (chosen(links, s.link)) {
      s.symbol = symbols.table().at(s.name);
      standard.push_back(s);
    }
  return standard_tree(tree, standard);
}

SymTree standard_tree(const SymTree& tree, const std::vector<StandardParameter>& standard) {
  SymTree t = tree;
  std::vector<bool> listed(t.dof(), false);
  for (const auto& p : standard) listed[p.link] = true;
  std::vector<std::array<ex, kInertialKinds>> e(t.dof(), std::array<ex, kInertialKinds>{
                                                             0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  for (int i = 0; i < t.dof(); ++i) {
    auto& b = t.bodies[i];
    if (!listed[i]) continue;  // keeps the model's values
    b.mass = 0;
    b.com = {0, 0, 0};
    b.inertia = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    b.armature = 0;
    b.viscous = 0;
    b.coulomb_pos = 0;
    b.coulomb_neg = 0;
  }
  for (const auto& p : standard) {
    auto& b = t.bodies[p.link];
    const int k = static_cast<int>(p.kind);
    if (k < kInertialKinds) e[p.link][k] = p.symbol;
    else if (p.kind == Kind::Ia) b.armature = p.symbol;
    else if (p.kind == Kind::Fv) b.viscous = p.symbol;
    else if (p.kind == Kind::Fcp) b.coulomb_pos = p.symbol;
    else if (p.kind == Kind::Fcn) b.coulomb_neg = p.symbol;
  }
  for (int i = 0; i < t.dof(); ++i)
    if (listed[i]) set_entries(t.bodies[i], e[i]);
  return t;
}

BaseParameters base_parameters(const Model& model, const SymbolTable& sym, const SymTree& tree) {
  BaseParameters out;
  out.standard = standard_parameters(tree);
  const int n = tree.dof();
  const SymTree S = standard_tree(tree, out.standard);
  const SymTree R = regroup(S);
  auto symbol_of = [&](int link, Kind k) -> ex {
    for (const auto& p : out.standard)
      if (p.link == link && p.kind == k) return p.symbol;
    return 0;
  };
  auto name = [&](int link, Kind k, const ex& formula) {
    const ex own = symbol_of(link, k);
    const bool same = !own.is_zero() && (formula - own).expand().is_zero();
    return std::string(kind_name(k)) + (same ? "" : "R") + std::to_string(link + 1);
  };
  auto unit = [](int k) {
    std::array<ex, kInertialKinds> d{0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    d[k] = 1;
    return d;
  };

  // Candidates, from the regrouped tree, link by link.
  std::vector<BaseParameter> cand;
  std::vector<BaseParameter> extras;  // armature and friction: columns e_j qdd_j, qd_j, sign
  std::vector<std::vector<BaseParameter>> per_link(n);
  for (int j = 0; j < n; ++j) {
    const auto& b = R.bodies[j];
    const auto e = entries(b.mass, b.h, b.J);
    const ex Ia = symbol_of(j, Kind::Ia);
    bool ia_grouped = false;
    if (b.parent < 0 && b.kind == rt::JointKind::Revolute) {
      // A root turning about a fixed axis a: only a^T J a (the armature multiplies the same
      // qdd_1) and the first moment across the gravity reach a torque.
      const auto& a = b.axis;
      const ex Jaa = rt::dot(a, rt::mul(b.J, a)).expand();
      const ex formula = (Jaa + Ia).expand();
      ia_grouped = true;
      if (nonzero(formula)) {
        BaseParameter p;
        p.link = j;
        p.kind = Kind::ZZ;
        if (a[1].is_zero() && a[2].is_zero()) p.kind = Kind::XX;
        if (a[0].is_zero() && a[2].is_zero()) p.kind = Kind::YY;
        p.formula = formula;
        p.name = name(j, p.kind, formula);
        if (!(a[0].is_zero() && a[1].is_zero()) && p.kind == Kind::ZZ)
          p.name = "JaR" + std::to_string(j + 1);  // an axis off x, y and z: J about it
        p.direction = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        for (int k = 0; k < 6; ++k) {
          const int r = kJ[k] / 3, c = kJ[k] % 3;
          p.direction[k] = (a[r] * a[c]).expand();
        }
        per_link[j].push_back(p);
      }
      for (int k = 6; k < 9; ++k)
        if (nonzero(e[k])) {
          BaseParameter p;
          p.link = j;
          p.kind = static_cast<Kind>(k);
          p.formula = e[k];
          p.name = name(j, p.kind, e[k]);
          p.direction = unit(k);
          per_link[j].push_back(p);
        }
    } else {
      // A prismatic root does not turn: only its mass reaches a torque.
      const int first = b.parent < 0 ? 9 : 0;
      for (int k = first; k < kInertialKinds; ++k)
        if (nonzero(e[k])) {
          BaseParameter p;
          p.link = j;
          p.kind = static_cast<Kind>(k);
          p.formula = e[k];
          p.name = name(j, p.kind, e[k]);
          p.direction = unit(k);
          per_link[j].push_back(p);
        }
    }
    for (Kind k : {Kind::Ia, Kind::Fv, Kind::Fcp, Kind::Fcn}) {
      const ex s = symbol_of(j, k);
      if (s.is_zero() || (k == Kind::Ia && ia_grouped)) continue;
      BaseParameter p;
      p.link = j;
      p.kind = k;
      p.formula = s;
      p.name = kind_name(k) + std::to_string(j + 1);
      per_link[j].push_back(p);
    }
  }

  // Numerical check of the inertial candidates (and armature) at random states: exact zero
  // columns have no effect; a column in the span of the earlier ones is folded into them.
  std::vector<BaseParameter> all;
  for (const auto& v : per_link) all.insert(all.end(), v.begin(), v.end());
  auto is_friction = [](Kind k) { return k == Kind::Fv || k == Kind::Fcp || k == Kind::Fcn; };
  SymTree bare = tree;  // the geometry alone (the inertial values may be unknowns)
  for (auto& b : bare.bodies) {
    b.mass = b.armature = b.viscous = b.coulomb_pos = b.coulomb_neg = 0;
    b.com = b.h = {0, 0, 0};
    b.inertia = b.J = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  }
  bool symbolic_geometry = false;  // does a symbolic parameter enter the kinematics or gravity?
  auto symbolic = [&](const ex& e) {
    for (const auto& s : sym.parameters()) symbolic_geometry = symbolic_geometry || e.has(s);
  };
  for (const auto& g : bare.gravity) symbolic(g);
  for (const auto& b : bare.bodies) {
    for (const auto& e : b.R0) symbolic(e);
    for (const auto& e : b.p0) symbolic(e);
    for (const auto& e : b.axis) symbolic(e);
    symbolic(b.offset);
  }
  // What becomes of each candidate of `all`: kept, no effect, or folded into the kept inertial
  // columns before it with these coefficients.
  struct Decision {
    int what = 0;  // 0 kept, 1 no effect, 2 folded
    std::vector<ex> coeff;
  };
  auto decide = [&](unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-2.0, 2.0), pos(0.5, 1.5);
    GiNaC::exmap values;
    for (const auto& s : sym.parameters()) values[s] = pos(gen);
    const rt::Tree<double> geometry = to_double(bare, values);
    const int states = std::max(12, 3 * static_cast<int>(all.size()) / std::max(n, 1) + 6);
    std::vector<std::vector<double>> q(states), qd(states), qdd(states);
    for (int s = 0; s < states; ++s)
      for (int i = 0; i < n; ++i) {
        q[s].push_back(1.6 * u(gen));
        qd[s].push_back(u(gen));
        qdd[s].push_back(u(gen));
      }
    auto evalf = [&](const ex& e) {
      const ex v = GiNaC::evalf(e.subs(values));
      if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw std::logic_error("identify: a regressor direction is not a number");
      return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    };
    auto column = [&](const BaseParameter& p) {
      Eigen::VectorXd w(states * n);
      rt::Tree<double> t = geometry;
      for (auto& b : t.bodies) {
        b.has_moments = true;
        b.mass = 0;
        b.h = {0, 0, 0};
        b.J = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        b.armature = 0;
      }
      if (p.kind == Kind::Ia) {
        t.bodies[p.link].armature = 1;
      } else {
        std::array<double, kInertialKinds> d;
        for (int k = 0; k < kInertialKinds; ++k) d[k] = evalf(p.direction[k]);
        set_entries(t.bodies[p.link], d);
      }
      rt::NewtonEulerOptions opt;
      opt.first_moments = true;
      for (int s = 0; s < states; ++s) {
        std::vector<double> tau(n);
        rt::rnea(t, q[s].data(), qd[s].data(), qdd[s].data(), tau.data(), opt);
        for (int i = 0; i < n; ++i) w(s * n + i) = tau[i];
      }
      return w;
    };
    std::vector<Eigen::VectorXd> cols(all.size());
    double scale = 0;
    for (size_t c = 0; c < all.size(); ++c)
      if (!is_friction(all[c].kind)) {
        cols[c] = column(all[c]);
        scale = std::max(scale, cols[c].norm());
      }
    std::vector<Decision> out(all.size());
    std::vector<Eigen::VectorXd> kept_cols;
    for (size_t c = 0; c < all.size(); ++c) {
      if (is_friction(all[c].kind)) continue;
      const Eigen::VectorXd& w = cols[c];
      if (w.norm() <= 1e-11 * scale) {
        out[c].what = 1;
        continue;
      }
      if (!kept_cols.empty()) {
        Eigen::MatrixXd K(w.size(), static_cast<Eigen::Index>(kept_cols.size()));
        for (size_t k = 0; k < kept_cols.size(); ++k) K.col(static_cast<Eigen::Index>(k)) = kept_cols[k];
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(K);
        const Eigen::VectorXd x = qr.solve(w);
        if ((K * x - w).norm() <= 1e-9 * w.norm()) {
          out[c].what = 2;
          for (Eigen::Index k = 0; k < x.size(); ++k) out[c].coeff.push_back(rationalize(x(k)));
          continue;
        }
      }
      kept_cols.push_back(w);
    }
    return out;
  };
  const std::vector<Decision> decision = decide(20240612);
  if (symbolic_geometry) {
    // A dependency found at one draw of the symbolic parameters must be the same at another
    // (exact coefficients), else it depends on them and cannot be folded numerically.
    const std::vector<Decision> again = decide(977);
    for (size_t c = 0; c < all.size(); ++c) {
      bool same = decision[c].what == again[c].what &&
                  decision[c].coeff.size() == again[c].coeff.size();
      for (size_t k = 0; same && k < decision[c].coeff.size(); ++k)
        same = decision[c].coeff[k].is_equal(again[c].coeff[k]) &&
               GiNaC::is_a<GiNaC::numeric>(decision[c].coeff[k]) &&
               GiNaC::ex_to<GiNaC::numeric>(decision[c].coeff[k]).is_rational();
      if (!same)
        throw InputError({model.source_file, 0, 0},
                         "the base parameter " + all[c].name +
                             " depends on others through the symbolic geometry parameters; "
                             "give the geometry numbers to generate the regressor");
    }
  }
  std::vector<BaseParameter> kept;
  for (size_t c = 0; c < all.size(); ++c) {
    const auto& p = all[c];
    if (decision[c].what == 0) {
      kept.push_back(p);
      continue;
    }
    if (decision[c].what == 1) continue;
    // tau = ... + w beta_p = sum_k K_k (beta_k + x_k beta_p): fold p into the others.
    size_t col = 0;
    for (auto& k : kept) {
      if (is_friction(k.kind)) continue;
      const ex x = decision[c].coeff.at(col++);
      if (x.is_zero()) continue;
      k.formula = (k.formula + x * p.formula).expand();
      if (k.name.find('R') == std::string::npos) {
        const auto digits = k.name.find_first_of("0123456789");
        k.name = k.name.substr(0, digits) + "R" + k.name.substr(digits);
      }
    }
    ++out.numerically_grouped;
  }
  out.base = kept;

  // Eliminated and grouped standard parameters.
  for (size_t i = 0; i < out.standard.size(); ++i) {
    const auto& s = out.standard[i];
    bool anywhere = false, own = false;
    for (const auto& p : out.base) {
      if (!p.formula.coeff(s.symbol, 1).expand().is_zero() || p.formula.has(s.symbol)) {
        anywhere = true;
        if (p.link == s.link && (p.kind == s.kind || p.name.rfind("JaR", 0) == 0)) own = true;
      }
    }
    if (!anywhere) out.eliminated.push_back(static_cast<int>(i));
    else if (!own) out.grouped.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace symdyn::identify
