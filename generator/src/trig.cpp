#include "symdyn/trig.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <tuple>

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

using Poly = std::map<ex, GiNaC::numeric, GiNaC::ex_is_less>;

// An expanded sum as monomial -> rational coefficient.
Poly decompose(const ex& e) {
  Poly p;
  auto add_term = [&](const ex& t) {
    if (is_a<GiNaC::numeric>(t)) {
      p[ex(1)] += ex_to<GiNaC::numeric>(t);
      return;
    }
    GiNaC::numeric k = 1;
    ex mono = 1;
    if (is_a<GiNaC::mul>(t)) {
      for (size_t i = 0; i < t.nops(); ++i) {
        if (is_a<GiNaC::numeric>(t.op(i)))
          k *= ex_to<GiNaC::numeric>(t.op(i));
        else
          mono *= t.op(i);
      }
    } else {
      mono = t;
    }
    p[mono] += k;
  };
  if (is_a<GiNaC::add>(e))
    for (size_t i = 0; i < e.nops(); ++i) add_term(e.op(i));
  else if (!e.is_zero())
    add_term(e);
  for (auto it = p.begin(); it != p.end();) it = it->second.is_zero() ? p.erase(it) : std::next(it);
  return p;
}

ex recompose(const Poly& p) {
  ex out = 0;
  for (const auto& [mono, k] : p) out += k * mono;
  return out;
}

// Text name with a subscript index: ("c", "12") -> c₁₂, c_{12}.
std::string index_label(const std::vector<int>& joints) {
  std::string s;
  const bool wide = std::any_of(joints.begin(), joints.end(), [](int j) { return j + 1 >= 10; });
  for (size_t k = 0; k < joints.size(); ++k)
    s += (k && wide ? "," : "") + std::to_string(joints[k] + 1);
  return s;
}

// "l2" -> ("l", "2"); "m_link3" -> ("m_link", "3").
std::pair<std::string, std::string> split_index(const std::string& name) {
  size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k == 0) return {name, ""};
  return {name.substr(0, k), name.substr(k)};
}

std::string latex_name(const std::string& name) {
  auto [base, idx] = split_index(name);
  std::string b;
  for (char ch : base) b += ch == '_' ? std::string("\\_") : std::string(1, ch);
  if (b.size() > 1) b = "\\mathrm{" + b + "}";
  return idx.empty() ? b : b + "_{" + idx + "}";
}

std::string text_name(const std::string& name) {
  auto [base, idx] = split_index(name);
  return base + subscript(idx);
}

}  // namespace

Presentation::Presentation(const SymTree& tree, const SymbolTable& sym,
                           const std::vector<std::string>& inertial)
    : symbols_(sym) {
  for (const std::string& name : inertial) {
    auto it = sym.table().find(name);
    if (it != sym.table().end() && is_a<GiNaC::symbol>(it->second)) inertial_.insert(it->second);
  }
  const int n = tree.dof();
  // Parameters first (declaration order), then trig atoms, then joint variables.
  int rank = 0;
  for (const std::string& p : sym.parameter_names())
    names_[p] = {text_name(p), latex_name(p), p, rank++};

  std::map<std::string, SymbolNames> json_only;
  for (const std::string& p : sym.parameter_names()) json_only[p] = names_[p];
  const Printer json_params(Style::Json, json_only);

  std::vector<ex> angle(n);
  for (int i = 0; i < n; ++i) {
    const auto& b = tree.bodies[i];
    const std::string idx = std::to_string(i + 1);
    const bool rev = b.kind == rt::JointKind::Revolute;
    const std::string v = rev ? "θ" : (b.offset.is_zero() ? "d" : "q");
    const std::string lv = rev ? "\\theta" : (b.offset.is_zero() ? "d" : "q");
    const std::string dot = v == "d" ? "ḋ" : v + "\u0307";
    names_["q" + idx] = {v + subscript(idx), lv + "_{" + idx + "}", "q" + idx, kJointRank + i};
    names_["qd" + idx] = {dot + subscript(idx), "\\dot{" + lv + "}_{" + idx + "}", "qd" + idx,
                          10000 + i};
    names_["qdd" + idx] = {v + "\u0308" + subscript(idx), "\\ddot{" + lv + "}_{" + idx + "}",
                           "qdd" + idx, 11000 + i};
    angle[i] = b.offset + sym.q(i);
    if (rev) {
      Atom a{sym.c(i), sym.s(i), i, i, idx};
      atoms_.push_back(a);
    }
  }

  // Parallel consecutive revolute axes: body i hangs from i-1 and ^{i-1}R0_i axis_i = axis_{i-1}.
  auto parallel = [&](int i) {
    const auto& b = tree.bodies[i];
    if (i == 0 || b.parent != i - 1 || b.kind != rt::JointKind::Revolute ||
        tree.bodies[i - 1].kind != rt::JointKind::Revolute)
      return false;
    const auto a = rt::mul(b.R0, b.axis);
    const auto& ap = tree.bodies[i - 1].axis;
    for (int k = 0; k < 3; ++k)
      if (!(a[k] - ap[k]).expand().is_zero()) return false;
    return true;
  };
  for (int i = 0; i < n;) {
    int j = i;
    while (j + 1 < n && parallel(j + 1)) ++j;
    if (j > i) groups_.emplace_back(i, j);
    i = j + 1;
  }
  auto atom_of = [&](int first, int last) {
    for (size_t k = 0; k < atoms_.size(); ++k)
      if (atoms_[k].first == first && atoms_[k].last == last) return static_cast<int>(k);
    std::vector<int> joints;
    for (int j = first; j <= last; ++j) joints.push_back(j);
    const std::string label = index_label(joints);
    owned_.emplace_back("c" + label);
    const ex c = owned_.back();
    owned_.emplace_back("s" + label);
    const ex s = owned_.back();
    atoms_.push_back({c, s, first, last, label});
    return static_cast<int>(atoms_.size() - 1);
  };
  for (const auto& [g0, g1] : groups_)
    for (int len = 2; len <= g1 - g0 + 1; ++len)
      for (int a = g0; a + len - 1 <= g1; ++a) {
        const int b = a + len - 1;
        const int ab = atom_of(a, b);
        combos_.push_back({atom_of(a, b - 1), atom_of(b, b), ab});
        if (len > 2) combos_.push_back({atom_of(a, a), atom_of(a + 1, b), ab});
      }

  for (size_t k = 0; k < atoms_.size(); ++k) {
    const Atom& a = atoms_[k];
    ex sum = 0;
    for (int j = a.first; j <= a.last; ++j) sum += angle[j];
    const std::string arg = json_params.print(sum);
    const std::string sub = subscript(a.label), lsub = "_{" + a.label + "}";
    names_[ex_to<GiNaC::symbol>(a.c).get_name()] = {"c" + sub, "c" + lsub, "cos(" + arg + ")",
                                                    kTrigRank + static_cast<int>(2 * k)};
    names_[ex_to<GiNaC::symbol>(a.s).get_name()] = {"s" + sub, "s" + lsub, "sin(" + arg + ")",
                                                    kTrigRank + 1 + static_cast<int>(2 * k)};
  }
}

ex Presentation::combine_sums(const ex& e) const {
  if (combos_.empty()) return e;
  Poly p = decompose(e.expand());
  bool changed = true;
  while (changed) {
    changed = false;
    for (const Combination& cb : combos_) {
      const ex &cA = atoms_[cb.a].c, &sA = atoms_[cb.a].s, &cB = atoms_[cb.b].c,
               &sB = atoms_[cb.b].s, &cAB = atoms_[cb.ab].c, &sAB = atoms_[cb.ab].s;
      std::vector<std::tuple<ex, ex, ex, GiNaC::numeric>> moves;  // remove, remove, add, k
      std::set<ex, GiNaC::ex_is_less> used;
      auto try_pair = [&](const ex& mono, const GiNaC::numeric& k, const ex& rest,
                          const ex& partner, const GiNaC::numeric& partner_k, const ex& sum) {
        if (used.count(mono) || used.count(partner)) return false;
        auto it = p.find(partner);
        if (it == p.end() || it->second != partner_k) return false;
        used.insert(mono);
        used.insert(partner);
        moves.emplace_back(mono, partner, rest * sum, k);
        return true;
      };
      // In a fixed order (printed text), not GiNaC's hash order, so that the same pairs are
      // chosen on every run.
      std::vector<std::pair<std::string, ex>> ordered;
      for (const auto& [mono, k] : p) {
        ordered.emplace_back(json_.print(mono), mono);
      }
      std::sort(ordered.begin(), ordered.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [key, mono] : ordered) {
        const GiNaC::numeric k = p.at(mono);
        // c_A c_B - s_A s_B = c_AB
        if (mono.degree(cA) >= 1 && mono.degree(cB) >= 1) {
          const ex rest = mono / (cA * cB);
          if (try_pair(mono, k, rest, rest * sA * sB, -k, cAB)) continue;
        }
        // s_A c_B + c_A s_B = s_AB
        if (mono.degree(sA) >= 1 && mono.degree(cB) >= 1) {
          const ex rest = mono / (sA * cB);
          try_pair(mono, k, rest, rest * cA * sB, k, sAB);
        }
      }
      for (const auto& [m1, m2, added, k] : moves) {
        p.erase(m1);
        p.erase(m2);
        p[added] += k;
        if (p[added].is_zero()) p.erase(added);
        changed = true;
      }
    }
  }
  return recompose(p);
}

bool Presentation::is_trig_factor(const ex& f) const {
  const ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
  for (const Atom& a : atoms_)
    if (base.is_equal(a.c) || base.is_equal(a.s)) return true;
  return false;
}

std::vector<ex> Presentation::present(const ex& canonical) const {
  const ex combined = combine_sums(canonical);
  // A common factor with a trigonometric part comes out in front, as the lecture writes
  // -2 m2 l2 s2 (l1 + l2 c2): only then, and only for short expressions.
  // Symbolic models only: with numeric parameters the common factor is a number and helps no
  // one. Each factor is expanded again, so that the printed form does not depend on how
  // GiNaC's factorisation happened to nest it.
  bool symbolic = false;
  for (const auto& p : symbols_.parameters()) symbolic = symbolic || combined.has(p);
  if (symbolic && is_a<GiNaC::add>(combined) && combined.nops() <= 12) {
    ex whole = combined;
    try {
      whole = GiNaC::factor(combined);
    } catch (const std::exception&) {
    }
    if (is_a<GiNaC::mul>(whole)) {
      bool trig_outside = false, sum_inside = false;
      ex rebuilt = 1;
      for (size_t i = 0; i < whole.nops(); ++i) {
        const ex f = whole.op(i).expand();
        if (is_a<GiNaC::add>(f)) sum_inside = true;
        else if (is_trig_factor(f)) trig_outside = true;
        rebuilt *= f;
      }
      if (trig_outside && sum_inside) return {rebuilt};
    }
  }
  const Poly p = decompose(combined);
  // Group by the trigonometric and geometric part of each monomial; the inertial parameters
  // (which tau is linear in) are summed per group: (m1 + m2) l1^2 + m2 l2^2 + 2 m2 l1 l2 c2.
  std::map<ex, ex, GiNaC::ex_is_less> groups;
  std::map<ex, ex, GiNaC::ex_is_less> trig_of;
  for (const auto& [mono, k] : p) {
    ex trig = 1, geometric = 1, inertial = k;
    std::vector<ex> factors;
    if (is_a<GiNaC::mul>(mono))
      for (size_t i = 0; i < mono.nops(); ++i) factors.push_back(mono.op(i));
    else
      factors.push_back(mono);
    for (const ex& f : factors) {
      const ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
      if (is_trig_factor(f))
        trig *= f;
      else if (inertial_.count(base))
        inertial *= f;
      else
        geometric *= f;
    }
    const ex key = trig * geometric;
    groups[key] += inertial;
    trig_of[key] = trig;
  }
  // Order: by degree of the trig monomial, then by its JSON text (stable across runs).
  const Printer json(Style::Json, names_);
  std::vector<std::tuple<int, std::string, ex>> ordered;
  for (const auto& [key, coeff] : groups) {
    const ex trig = trig_of.at(key);
    const ex geometric = key / trig;
    ex c = coeff;
    if (is_a<GiNaC::add>(c) && c.nops() <= 40) {
      try {
        c = GiNaC::factor(c);
      } catch (const std::exception&) {
      }
    }
    int degree = 0;
    if (is_a<GiNaC::mul>(trig))
      for (size_t i = 0; i < trig.nops(); ++i)
        degree += is_a<GiNaC::power>(trig.op(i)) ? ex_to<GiNaC::numeric>(trig.op(i).op(1)).to_int() : 1;
    else if (is_a<GiNaC::power>(trig))
      degree = ex_to<GiNaC::numeric>(trig.op(1)).to_int();
    else if (!trig.is_equal(1))
      degree = 1;
    ordered.emplace_back(degree, json.print(trig) + " " + json.print(geometric), c * key);
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  std::vector<ex> out;
  for (auto& t : ordered) out.push_back(std::get<2>(t));
  return out;
}

std::vector<std::string> inertial_parameters(const Model& model, const SymbolTable& symbols) {
  std::vector<std::string> out;
  auto note = [&](const Expr& e, const std::string& field) {
    const ex v = symbols.parse(e, field);
    for (size_t i = 0; i < symbols.parameters().size(); ++i)
      if (v.has(symbols.parameters()[i])) {
        const std::string& name = symbols.parameter_names()[i];
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
      }
  };
  for (const Link& l : model.links) {
    note(l.mass, "mass");
    for (const Expr* e : {&l.inertia.ixx, &l.inertia.iyy, &l.inertia.izz, &l.inertia.ixy,
                          &l.inertia.ixz, &l.inertia.iyz})
      note(*e, "inertia");
  }
  return out;
}

std::vector<std::string> Presentation::abbreviations(const std::vector<ex>& used,
                                                     Style style) const {
  std::vector<std::string> out;
  const Printer pr(style, names_);
  for (const Atom& a : atoms_) {
    bool c_used = false, s_used = false;
    for (const ex& e : used) {
      c_used = c_used || e.has(a.c);
      s_used = s_used || e.has(a.s);
    }
    std::string arg;
    for (int j = a.first; j <= a.last; ++j) {
      const std::string q = "q" + std::to_string(j + 1);
      auto it = names_.find(q);
      const std::string name =
          style == Style::Text ? it->second.text : (style == Style::Latex ? it->second.latex : q);
      arg += (arg.empty() ? "" : " + ") + name;
    }
    const bool paren = a.first != a.last || style == Style::Latex;
    const std::string lp = style == Style::Latex ? "\\left(" : "(";
    const std::string rp = style == Style::Latex ? "\\right)" : ")";
    const std::string cos = style == Style::Latex ? "\\cos" : "cos";
    const std::string sin = style == Style::Latex ? "\\sin" : "sin";
    auto fmt = [&](const ex& sym, const std::string& fn) {
      return pr.print(sym) + " = " + fn + (paren ? lp + arg + rp : " " + arg);
    };
    if (c_used) out.push_back(fmt(a.c, cos));
    if (s_used) out.push_back(fmt(a.s, sin));
  }
  return out;
}

}  // namespace symdyn
