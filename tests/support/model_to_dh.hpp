// Header-only: a loaded DH `symdyn::Model` -> the DH table of the KDL oracle (tests/support/kdl_oracle.hpp).
//
// The conversion reads the model's DH rows, masses, COMs, inertias and joint terms DIRECTLY: every
// field (an `Expr`, the source text from the YAML file) is parsed with `SymbolTable::parse`, the
// symbolic parameters are replaced by the numbers given in `values`, and the result is evaluated
// with GiNaC's evalf. Nothing here uses symdyn's kinematics (`build_tree`, `numeric_tree`), so the
// KDL chain built from the result stays an independent oracle: the DH -> frame conversion, the
// placement of the COM and inertia, and the Newton-Euler recursion are all KDL's.
//
// DhRow has exactly the model format's layout (modified rows: alpha_{i-1}, a_{i-1}, d_i, theta_i;
// standard rows: alpha_i, a_i, d_i, theta_i; revolute theta_i = theta + q_i, prismatic
// d_i = d + q_i; COM and inertia about the COM in link frame {i}), so the copy is field by field.
//
// Limitations (checked, std::runtime_error otherwise):
//   * DH models only (no URDF placements), serial chains (parent of link i is link i-1).
//   * Fixed rows are accepted only at the END of the table and only if they carry no mass and no
//     inertia (a tool frame, like the third row of robots/lecture_2link.yaml). Such rows cannot
//     change any joint torque and are skipped. Fixed rows in the middle of the chain, or fixed rows
//     with mass, would have to be lumped into a KDL segment, which would duplicate the kinematics
//     under test, so they are rejected.
//   * Every symbolic parameter of the model needs a value in `values`; names in `values` that the
//     model does not declare are ignored (so one map can serve several robots).
//
// Also here, because every test that compares with KDL needs them: `state_substitution` and
// `evaluate`, which evaluate symdyn's symbolic expressions (Terms) numerically at a joint state.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/kdl_oracle.hpp"
#include "symdyn/model.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn::test {

using ParameterValues = std::map<std::string, double>;

// Substitution map: each symbolic parameter of `sym` -> its number from `values`.
inline GiNaC::exmap parameter_substitution(const SymbolTable& sym, const ParameterValues& values) {
  GiNaC::exmap out;
  for (std::size_t i = 0; i < sym.parameters().size(); ++i) {
    const std::string& name = sym.parameter_names()[i];
    const auto it = values.find(name);
    if (it == values.end())
      throw std::runtime_error("model_to_dh: symbolic parameter '" + name + "' has no numeric value");
    out[sym.parameters()[i]] = it->second;
  }
  return out;
}

// The number an expression of the model evaluates to, with the parameters substituted.
inline double evaluate_field(const SymbolTable& sym, const Expr& e, const GiNaC::exmap& subs,
                             const std::string& field) {
  const GiNaC::ex v = GiNaC::evalf(sym.parse(e, field).subs(subs));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    std::ostringstream os;
    os << "model_to_dh: field '" << field << "' = '" << e.text << "' does not evaluate to a real number (" << v
       << ")";
    throw std::runtime_error(os.str());
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

inline Dh dh_convention(const Model& model) {
  return model.convention == Convention::Standard ? Dh::Standard : Dh::Modified;
}

// The physical gravity vector of the model, evaluated.
inline std::array<double, 3> model_gravity(const Model& model, const ParameterValues& values = {}) {
  const SymbolTable sym(model);
  const GiNaC::exmap subs = parameter_substitution(sym, values);
  return {evaluate_field(sym, model.gravity[0], subs, "gravity[0]"),
          evaluate_field(sym, model.gravity[1], subs, "gravity[1]"),
          evaluate_field(sym, model.gravity[2], subs, "gravity[2]")};
}

// Link-side friction parameters per moving joint, read from the model's joint terms (a `motor:`
// block has already been referred to the link side by the loader: viscous G^2 B, Coulomb |G| Tc).
struct JointFrictionValues {
  double viscous = 0, coulomb_pos = 0, coulomb_neg = 0;
};

namespace detail {

inline bool is_zero_field(const SymbolTable& sym, const Expr& e, const GiNaC::exmap& subs, const std::string& f) {
  return evaluate_field(sym, e, subs, f) == 0.0;
}

// Index of the first trailing fixed row (== links.size() when there is none); throws on fixed rows
// that cannot be skipped (see the header comment).
inline std::size_t moving_rows(const Model& model, const SymbolTable& sym, const GiNaC::exmap& subs) {
  std::size_t end = model.links.size();
  while (end > 0 && model.links[end - 1].joint == JointType::Fixed) --end;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (!l.dh) throw std::runtime_error("model_to_dh: link '" + l.name + "' has no DH row (URDF models are not supported)");
    if (l.parent != static_cast<int>(i) - 1)
      throw std::runtime_error("model_to_dh: link '" + l.name + "' does not hang from the previous row");
    if (l.joint == JointType::Fixed && i < end)
      throw std::runtime_error("model_to_dh: fixed row '" + l.name + "' in the middle of the chain is not supported");
    if (i >= end) {
      const std::string p = "link '" + l.name + "' ";
      const Inertia& I = l.inertia;
      const bool massless = is_zero_field(sym, l.mass, subs, p + "mass") &&
                            is_zero_field(sym, I.ixx, subs, p + "ixx") && is_zero_field(sym, I.iyy, subs, p + "iyy") &&
                            is_zero_field(sym, I.izz, subs, p + "izz") && is_zero_field(sym, I.ixy, subs, p + "ixy") &&
                            is_zero_field(sym, I.ixz, subs, p + "ixz") && is_zero_field(sym, I.iyz, subs, p + "iyz");
      if (!massless)
        throw std::runtime_error("model_to_dh: trailing fixed row '" + l.name + "' has mass or inertia (not supported)");
      if (!l.terms.empty())
        throw std::runtime_error("model_to_dh: fixed row '" + l.name + "' has joint terms");
    }
  }
  return end;
}

}  // namespace detail

// The DH table of `model` for KdlOracle::from_dh(dh_convention(model), ...). Armature (link side,
// G^2 Jm for a motor block) goes into DhRow::armature, which the oracle passes to KDL Joint::inertia.
inline std::vector<DhRow> model_to_dh(const Model& model, const ParameterValues& values = {}) {
  const SymbolTable sym(model);
  const GiNaC::exmap subs = parameter_substitution(sym, values);
  const std::size_t end = detail::moving_rows(model, sym, subs);
  std::vector<DhRow> rows;
  for (std::size_t i = 0; i < end; ++i) {
    const Link& l = model.links[i];
    const std::string p = "link '" + l.name + "' ";
    auto num = [&](const Expr& e, const std::string& f) { return evaluate_field(sym, e, subs, p + f); };
    DhRow r;
    r.revolute = l.joint == JointType::Revolute;
    r.alpha = num(l.dh->alpha, "alpha");
    r.a = num(l.dh->a, "a");
    r.d = num(l.dh->d, "d");
    r.theta = num(l.dh->theta, "theta");
    r.mass = num(l.mass, "mass");
    for (int k = 0; k < 3; ++k) r.com[k] = num(l.com[k], "com");
    // KDL order: Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
    r.I = {num(l.inertia.ixx, "ixx"), num(l.inertia.iyy, "iyy"), num(l.inertia.izz, "izz"),
           num(l.inertia.ixy, "ixy"), num(l.inertia.ixz, "ixz"), num(l.inertia.iyz, "iyz")};
    r.armature = l.terms.armature ? num(*l.terms.armature, "armature") : 0.0;
    rows.push_back(r);
  }
  return rows;
}

// Friction per moving joint (0 where the model declares none), in the order of model_to_dh's rows.
inline std::vector<JointFrictionValues> model_friction(const Model& model, const ParameterValues& values = {}) {
  const SymbolTable sym(model);
  const GiNaC::exmap subs = parameter_substitution(sym, values);
  const std::size_t end = detail::moving_rows(model, sym, subs);
  std::vector<JointFrictionValues> out;
  for (std::size_t i = 0; i < end; ++i) {
    const Link& l = model.links[i];
    const std::string p = "link '" + l.name + "' ";
    JointFrictionValues f;
    if (l.terms.viscous) f.viscous = evaluate_field(sym, *l.terms.viscous, subs, p + "viscous");
    if (l.terms.coulomb) {
      f.coulomb_pos = evaluate_field(sym, (*l.terms.coulomb)[0], subs, p + "coulomb[0]");
      f.coulomb_neg = evaluate_field(sym, (*l.terms.coulomb)[1], subs, p + "coulomb[1]");
    }
    out.push_back(f);
  }
  return out;
}

// KDL oracle of `model` with the model's own gravity.
inline KdlOracle oracle_from_model(const Model& model, const ParameterValues& values = {}) {
  return KdlOracle::from_dh(dh_convention(model), model_to_dh(model, values), model_gravity(model, values));
}

// Same, with a different physical gravity vector (e.g. {0, 0, 0} for gravity-free reference cases).
inline KdlOracle oracle_from_model(const Model& model, const ParameterValues& values,
                                   const std::array<double, 3>& gravity) {
  return KdlOracle::from_dh(dh_convention(model), model_to_dh(model, values), gravity);
}

// ---------------------------------------------------------------------------------------------
// Numeric evaluation of symdyn's symbolic expressions (Terms::tau, M, G, V ...) at a state, for
// comparison with KDL. The expressions are polynomials in c_i = cos(theta_i), s_i = sin(theta_i)
// (revolute: theta_i = theta offset of row i + q_i, the offset read from the model's DH row),
// q_i (prismatic joints: d_i = d + q_i already inside the expressions), qd_i, qdd_i and the
// symbolic parameters.
inline GiNaC::exmap state_substitution(const Model& model, const SymbolTable& sym, const std::vector<double>& q,
                                       const std::vector<double>& qd, const std::vector<double>& qdd,
                                       const ParameterValues& values = {}) {
  GiNaC::exmap subs = parameter_substitution(sym, values);
  const int n = sym.dof();
  if (static_cast<int>(q.size()) != n || static_cast<int>(qd.size()) != n || static_cast<int>(qdd.size()) != n)
    throw std::runtime_error("state_substitution: state size does not match the model's dof");
  int j = 0;
  for (const Link& l : model.links) {
    if (l.joint == JointType::Fixed) continue;
    if (!l.dh) throw std::runtime_error("state_substitution: DH models only");
    if (l.joint == JointType::Revolute) {
      const double theta = evaluate_field(sym, l.dh->theta, subs, "link '" + l.name + "' theta") + q[j];
      subs[sym.c(j)] = std::cos(theta);
      subs[sym.s(j)] = std::sin(theta);
    }
    subs[sym.q(j)] = q[j];
    subs[sym.qd(j)] = qd[j];
    subs[sym.qdd(j)] = qdd[j];
    ++j;
  }
  return subs;
}

// evalf(e.subs(subs)) as a double; throws if a symbol is left over.
inline double evaluate(const GiNaC::ex& e, const GiNaC::exmap& subs) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(subs));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    std::ostringstream os;
    os << "evaluate: expression does not evaluate to a real number: " << v;
    throw std::runtime_error(os.str());
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

inline std::vector<double> evaluate(const std::vector<GiNaC::ex>& v, const GiNaC::exmap& subs) {
  std::vector<double> out;
  for (const auto& e : v) out.push_back(evaluate(e, subs));
  return out;
}

// A GiNaC matrix, evaluated, row-major.
inline std::vector<double> evaluate(const GiNaC::matrix& m, const GiNaC::exmap& subs) {
  std::vector<double> out;
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned k = 0; k < m.cols(); ++k) out.push_back(evaluate(m(i, k), subs));
  return out;
}

}  // namespace symdyn::test
