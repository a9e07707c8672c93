#include "symdyn/inspect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "symdyn/kinematics.hpp"
#include "symdyn/printer.hpp"
#include "symdyn/program.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/trig.hpp"

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

std::string json_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string idx(int i) { return std::to_string(i + 1); }

// A joint's offset as a sign and a magnitude: a rational multiple of π as a fraction of π (π/6,
// 2π/3; LaTeX \frac{2\pi}{3}), anything else by `print`.
std::pair<bool, std::string> signed_offset(const ex& offset, const std::function<std::string(const ex&)>& print,
                                           bool latex) {
  const ex ratio = GiNaC::normal(offset / GiNaC::Pi);
  if (is_a<GiNaC::numeric>(ratio) && ex_to<GiNaC::numeric>(ratio).is_rational()) {
    GiNaC::numeric r = ex_to<GiNaC::numeric>(ratio);
    const bool negative = r.is_negative();
    if (negative) r = -r;
    const GiNaC::numeric num = r.numer(), den = r.denom(), big(1000000);
    if (num >= big || den >= big) return {negative, print(r * GiNaC::Pi)};
    const std::string pi = latex ? "\\pi" : "π";
    const std::string top = (num == 1 ? "" : fmt::format("{}", num.to_long())) + pi;
    if (den == 1) return {negative, top};
    return {negative, latex ? fmt::format("\\frac{{{}}}{{{}}}", top, den.to_long())
                            : fmt::format("{}/{}", top, den.to_long())};
  }
  const bool negative = is_a<GiNaC::numeric>(offset) && ex_to<GiNaC::numeric>(offset).is_negative();
  return {negative, print(negative ? -offset : offset)};
}

// The line "θ₂ = θ₂ − π/2" of a joint with an offset (the DH angle, or d, in terms of the joint
// variable), with a minus sign for a negative offset.
std::string offset_line(const std::string& name, const std::string& var, const ex& offset,
                        const std::function<std::string(const ex&)>& print) {
  const auto [negative, magnitude] = signed_offset(offset, print, false);
  return name + " = " + var + (negative ? " − " : " + ") + magnitude + "\n";
}

// The LaTeX line "Joint offsets: $\theta_{2} = \theta_{2} - \frac{\pi}{2},\; d_{4} = q_{4} - 0.1$."
// for the joints that have one (empty if none): what c_i and s_i abbreviate.
std::string offsets_latex(const SymTree& tree, const SymbolTable& sym,
                          const std::function<std::string(const ex&)>& print) {
  std::string items;
  for (int i = 0; i < sym.dof(); ++i) {
    const ex& offset = tree.bodies[i].offset;
    if (offset.is_zero()) continue;
    const auto [negative, magnitude] = signed_offset(offset, print, true);
    const std::string name = (tree.bodies[i].kind == rt::JointKind::Revolute ? "\\theta_{" : "d_{") +
                             idx(i) + "}";
    items += (items.empty() ? "" : ",\\; ") + name + " = " + print(sym.q(i)) +
             (negative ? " - " : " + ") + magnitude;
  }
  return items.empty() ? "" : "\\noindent Joint offsets: $" + items + "$.\n";
}

// The JSON fields both forms begin with: name, dof, q, qd, qdd, parameters, joint_types.
std::string json_model_fields(const Model& model, const SymTree& tree, const SymbolTable& sym,
                              int n) {
  auto str = [](const std::string& s) { return "\"" + json_escape(s) + "\""; };
  auto list = [&](int count, auto&& item) {
    std::string out = "[";
    for (int k = 0; k < count; ++k) out += (k ? ", " : "") + item(k);
    return out + "]";
  };
  std::string out;
  out += "  \"name\": " + str(model.name) + ",\n";
  out += "  \"dof\": " + std::to_string(n) + ",\n";
  out += "  \"q\": " + list(n, [&](int i) { return str("q" + idx(i)); }) + ",\n";
  out += "  \"qd\": " + list(n, [&](int i) { return str("qd" + idx(i)); }) + ",\n";
  out += "  \"qdd\": " + list(n, [&](int i) { return str("qdd" + idx(i)); }) + ",\n";
  out += "  \"parameters\": " +
         list(static_cast<int>(sym.parameter_names().size()),
              [&](int i) { return str(sym.parameter_names()[i]); }) +
         ",\n";
  out += "  \"joint_types\": " + list(n, [&](int i) {
           return str(tree.bodies[i].kind == rt::JointKind::Revolute ? "revolute" : "prismatic");
         }) + ",\n";
  return out;
}

// Shared state of one inspect run: how to present and print an expression.
class Writer {
 public:
  Writer(const Model& model, const SymTree& tree, const SymbolTable& sym, const Terms& terms,
         Style style)
      : sym_(sym), terms_(terms), pres_(tree, sym, inertial_parameters(model, sym)),
        pr_(style, pres_.names()), style_(style) {}

  Style style() const { return style_; }
  const Printer& printer() const { return pr_; }
  const Presentation& presentation() const { return pres_; }

  // A presented expression, "0" if zero.
  std::string expr(const ex& e) const { return pr_.print_sum(pres_.present(e)); }

  // Name of a rate symbol (qd_i, qdd_i) in this style.
  std::string sym(const GiNaC::symbol& s) const { return pr_.print(s); }

  // tau_i = sum_j M_ij qdd_j + sum B qd_j qd_k + sum C qd_j^2 + G_i (+ friction), in Craig's
  // grouping: each coefficient is presented and multiplies its rate monomial.
  std::string tau_row(int i) const {
    const int n = terms_.n;
    std::vector<std::pair<bool, std::string>> parts;  // (negative, text)
    auto push = [&](const ex& coeff, const ex& rate) {
      if (coeff.is_zero()) return;
      const std::vector<ex> p = pres_.present(coeff);
      if (p.empty()) return;
      if (p.size() == 1) {
        const std::string t = pr_.print_sum({p[0] * rate});
        const bool neg = !t.empty() && t[0] == '-';
        parts.emplace_back(neg, neg ? t.substr(1) : t);
      } else {
        const std::string l = style_ == Style::Latex ? "\\left(" : "(";
        const std::string r = style_ == Style::Latex ? "\\right)" : ")";
        const std::string sep = style_ == Style::Latex ? "\\," : (style_ == Style::Json ? "*" : " ");
        parts.emplace_back(false, l + pr_.print_sum(p) + r + sep + pr_.print(rate));
      }
    };
    for (int j = 0; j < n; ++j) push(terms_.M(i, j), sym_.qdd(j));
    for (int j = 0; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        push(terms_.B(i, coriolis_column(n, j, k)), sym_.qd(j) * sym_.qd(k));
    for (int j = 0; j < n; ++j) push(terms_.C(i, j), GiNaC::pow(sym_.qd(j), 2));
    for (const ex& g : pres_.present(terms_.G[i])) {
      const std::string t = pr_.print_sum({g});
      const bool neg = !t.empty() && t[0] == '-';
      parts.emplace_back(neg, neg ? t.substr(1) : t);
    }
    if (terms_.has_friction) {
      const std::string f = friction(i);
      if (!f.empty()) parts.emplace_back(false, f);
    }
    std::string out;
    for (size_t k = 0; k < parts.size(); ++k) {
      const auto& [neg, t] = parts[k];
      const std::string sign = out.empty() ? (neg ? "-" : "") : (neg ? " - " : " + ");
      if (style_ == Style::Latex && k > 0 && k % 3 == 0) out += " \\\\\n  &\\quad";
      out += sign + t;
    }
    return out.empty() ? "0" : out;
  }

  // F_i(qd_i) as text; empty when joint i has no friction.
  std::string friction(int i) const {
    const Friction& f = terms_.F[i];
    std::vector<std::string> parts;
    if (!f.viscous.is_zero()) parts.push_back(pr_.print_sum({f.viscous * sym_.qd(i)}));
    if (!f.coulomb_pos.is_zero() || !f.coulomb_neg.is_zero()) {
      const std::string v = sym(sym_.qd(i));
      if (style_ == Style::Latex)
        parts.push_back("F_{c," + idx(i) + "}(" + v + ")");
      else
        parts.push_back(fmt::format("[{} if {} > 0; {} if {} < 0]", expr(f.coulomb_pos), v,
                                    expr(f.coulomb_neg), v));
    }
    std::string out;
    for (const auto& p : parts) out += (out.empty() ? "" : " + ") + p;
    return out;
  }

  std::string vec(const rt::Vec3<ex>& v) const {
    const std::string l = style_ == Style::Latex ? "\\begin{bmatrix} " : "[";
    const std::string r = style_ == Style::Latex ? " \\end{bmatrix}" : "]";
    const std::string sep = style_ == Style::Latex ? " \\\\ " : ", ";
    return l + expr(v[0]) + sep + expr(v[1]) + sep + expr(v[2]) + r;
  }

 private:
  const SymbolTable& sym_;
  const Terms& terms_;
  Presentation pres_;
  Printer pr_;
  Style style_;
};

std::vector<ex> all_expressions(const Terms& t) {
  std::vector<ex> all(t.tau.begin(), t.tau.end());
  return all;
}

std::string convention_name(const Model& m) {
  if (m.links.empty() || !m.links[0].dh) return "URDF";
  return m.convention == Convention::Modified ? "modified DH (Craig)" : "standard DH";
}


// The text form's friction block (both the expanded and the named form end with it).
std::string friction_text(const Writer& w, int n) {
  std::string out = "\nF(q̇), joint friction:\n";
  for (int i = 0; i < n; ++i) {
    const std::string f = w.friction(i);
    out += fmt::format("F{} = {}\n", subscript(idx(i)), f.empty() ? "0" : f);
  }
  return out;
}

std::string text_output(const Model& model, const SymTree& tree, const SymbolTable& sym,
                        const Terms& t, bool steps) {
  Writer w(model, tree, sym, t, Style::Text);
  const int n = t.n;
  std::string out;
  out += fmt::format("{}: {} DOF, {}, from {}\n", model.name, n, convention_name(model),
                     model.source_file);
  std::string joints;
  for (int i = 0; i < n; ++i)
    joints += fmt::format("{}{} ({})", i ? ", " : "", w.sym(sym.q(i)),
                          tree.bodies[i].kind == rt::JointKind::Revolute ? "revolute"
                                                                          : "prismatic");
  out += "joints: " + joints + "\n";
  out += fmt::format("gravity: [{}, {}, {}] in frame {{0}}\n", w.expr(tree.gravity[0]),
                     w.expr(tree.gravity[1]), w.expr(tree.gravity[2]));
  if (!sym.parameter_names().empty()) {
    std::string ps;
    for (const auto& p : sym.parameter_names()) ps += " " + w.sym(GiNaC::ex_to<GiNaC::symbol>(sym.table().at(p)));
    out += "symbolic parameters:" + ps + "\n";
  }
  for (int i = 0; i < n; ++i)
    if (!tree.bodies[i].offset.is_zero())
      out += offset_line(tree.bodies[i].kind == rt::JointKind::Revolute ? "θ" + subscript(idx(i))
                                                                         : "d" + subscript(idx(i)),
                         w.sym(sym.q(i)), tree.bodies[i].offset, [&](const ex& e) { return w.expr(e); });
  std::vector<ex> used = all_expressions(t);
  for (const auto& g : t.G) used.push_back(g);
  // Abbreviations as they occur after angle-sum presentation.
  std::vector<ex> shown;
  for (const ex& e : used)
    for (const ex& p : w.presentation().present(e)) shown.push_back(p);
  if (steps)
    for (const auto& l : t.steps)
      for (const auto* v : {&l.omega, &l.omega_dot, &l.v_dot, &l.v_dot_c, &l.F, &l.N, &l.f, &l.n})
        for (const ex& c : *v)
          for (const ex& p : w.presentation().present(c)) shown.push_back(p);
  const auto abbr = w.presentation().abbreviations(shown, Style::Text);
  if (!abbr.empty()) {
    out += "abbreviations:";
    for (const auto& a : abbr) out += " " + a + ";";
    out.pop_back();
    out += "\n";
  }

  if (steps) {
    out += "\nOutward iteration (Craig 6.45-6.50); each vector is in its own link frame {i},\n";
    out += "with the base acceleration v̇₀ = -g:\n";
    for (int i = 0; i < n; ++i) {
      const auto& L = t.steps[i];
      const std::string s = subscript(idx(i));
      out += fmt::format("link {} ({}):\n", i + 1, tree.bodies[i].name);
      out += fmt::format("  ω{}   = {}\n", s, w.vec(L.omega));
      out += fmt::format("  ω̇{}   = {}\n", s, w.vec(L.omega_dot));
      out += fmt::format("  v̇{}   = {}\n", s, w.vec(L.v_dot));
      out += fmt::format("  v̇c{}  = {}\n", s, w.vec(L.v_dot_c));
      out += fmt::format("  F{}   = {}\n", s, w.vec(L.F));
      out += fmt::format("  N{}   = {}\n", s, w.vec(L.N));
    }
    out += fmt::format("\nInward iteration (Craig 6.51-6.53), from f{0} = n{0} = 0:\n",
                       subscript(std::to_string(n + 1)));
    for (int i = n - 1; i >= 0; --i) {
      const auto& L = t.steps[i];
      const std::string s = subscript(idx(i));
      out += fmt::format("link {} ({}):\n", i + 1, tree.bodies[i].name);
      out += fmt::format("  f{}   = {}\n", s, w.vec(L.f));
      out += fmt::format("  n{}   = {}\n", s, w.vec(L.n));
      out += fmt::format("  τ{}   = {}\n", s, w.expr(L.tau));
    }
  }

  out += "\nEquations of motion:\n";
  for (int i = 0; i < n; ++i) out += fmt::format("τ{} = {}\n", subscript(idx(i)), w.tau_row(i));

  out += "\nτ = M(q) q̈ + B(q)[q̇q̇] + C(q)[q̇²] + G(q)";
  out += t.has_friction ? " + F(q̇)\n" : "\n";
  out += "\nM(q), mass matrix (symmetric, upper triangle):\n";
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j)
      out += fmt::format("M{} = {}\n", subscript(idx(i) + idx(j)), w.expr(t.M(i, j)));

  if (n > 1) {
    std::string cols;
    for (int j = 0; j < n; ++j)
      for (int k = j + 1; k < n; ++k) cols += (cols.empty() ? "" : " ") + w.sym(sym.qd(j)) + w.sym(sym.qd(k));
    out += fmt::format("\nB(q), Coriolis matrix ({}x{}), columns [{}]:\n", n, n * (n - 1) / 2, cols);
    int nonzero = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          const ex& b = t.B(i, coriolis_column(n, j, k));
          if (b.is_zero()) continue;
          ++nonzero;
          out += fmt::format("B{},{} = {}\n", subscript(idx(i)), subscript(idx(j) + idx(k)),
                             w.expr(b));
        }
    out += nonzero ? "all other entries are 0\n" : "all entries are 0\n";
  }
  out += fmt::format("\nC(q), centrifugal matrix ({0}x{0}), column j multiplies q̇ⱼ²:\n", n);
  {
    int nonzero = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (t.C(i, j).is_zero()) continue;
        ++nonzero;
        out += fmt::format("C{} = {}\n", subscript(idx(i) + idx(j)), w.expr(t.C(i, j)));
      }
    out += nonzero ? "all other entries are 0\n" : "all entries are 0\n";
  }
  out += "\nG(q), gravity:\n";
  for (int i = 0; i < n; ++i) out += fmt::format("G{} = {}\n", subscript(idx(i)), w.expr(t.G[i]));
  if (t.has_friction) out += friction_text(w, n);
  return out;
}

std::string latex_output(const Model& model, const SymTree& tree, const SymbolTable& sym,
                         const Terms& t, bool steps) {
  Writer w(model, tree, sym, t, Style::Latex);
  const int n = t.n;
  std::string out;
  out += fmt::format("% symdyn inspect: {} ({} DOF, {}), from {}\n", model.name, n,
                     convention_name(model), model.source_file);
  out += "% Needs \\usepackage{amsmath}. Abbreviations: c_{i} = \\cos\\theta_i, s_{ij} = "
         "\\sin(\\theta_i + \\theta_j).\n";
  std::vector<ex> shown;
  for (const ex& e : t.tau)
    for (const ex& p : w.presentation().present(e)) shown.push_back(p);
  const auto abbr = w.presentation().abbreviations(shown, Style::Latex);
  if (!abbr.empty()) {
    out += "\\noindent Abbreviations: $";
    for (size_t k = 0; k < abbr.size(); ++k) out += (k ? ",\\; " : "") + abbr[k];
    out += "$.\n";
  }
  out += offsets_latex(tree, sym, [&](const ex& e) { return w.expr(e); });
  if (steps) {
    out += "\\paragraph{Outward iteration} (Craig 6.45--6.50), in link frames.\n\\begin{align*}\n";
    for (int i = 0; i < n; ++i) {
      const auto& L = t.steps[i];
      const std::string s = "{" + idx(i) + "}";
      out += fmt::format("{{}}^{0}\\omega_{0} &= {1} &\n{{}}^{0}\\dot\\omega_{0} &= {2} \\\\\n", s,
                         w.vec(L.omega), w.vec(L.omega_dot));
      out += fmt::format("{{}}^{0}\\dot v_{0} &= {1} &\n{{}}^{0}\\dot v_{{C_{0}}} &= {2} \\\\\n", s,
                         w.vec(L.v_dot), w.vec(L.v_dot_c));
      out += fmt::format("{{}}^{0}F_{0} &= {1} &\n{{}}^{0}N_{0} &= {2} \\\\\n", s, w.vec(L.F),
                         w.vec(L.N));
    }
    out += "\\end{align*}\n\\paragraph{Inward iteration} (Craig 6.51--6.53).\n\\begin{align*}\n";
    for (int i = n - 1; i >= 0; --i) {
      const auto& L = t.steps[i];
      const std::string s = "{" + idx(i) + "}";
      out += fmt::format("{{}}^{0}f_{0} &= {1} &\n{{}}^{0}n_{0} &= {2} \\\\\n", s, w.vec(L.f),
                         w.vec(L.n));
    }
    out += "\\end{align*}\n";
  }
  out += "\\paragraph{Equations of motion}\n\\begin{align*}\n";
  for (int i = 0; i < n; ++i)
    out += fmt::format("\\tau_{{{}}} &= {}{}\n", idx(i), w.tau_row(i), i + 1 < n ? " \\\\" : "");
  out += "\\end{align*}\n";
  out += "\\paragraph{Mass matrix} $M(q)$, symmetric.\n\\begin{align*}\n";
  std::vector<std::string> rows;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) rows.push_back(fmt::format("M_{{{}{}}} &= {}", idx(i), idx(j), w.expr(t.M(i, j))));
  for (size_t k = 0; k < rows.size(); ++k) out += rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
  out += "\\end{align*}\n";
  rows.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const ex& b = t.B(i, coriolis_column(n, j, k));
        if (!b.is_zero()) rows.push_back(fmt::format("B_{{{},{}{}}} &= {}", idx(i), idx(j), idx(k), w.expr(b)));
      }
  out += "\\paragraph{Coriolis matrix} $B(q)$, nonzero entries (column $jk$ multiplies "
         "$\\dot\\theta_j\\dot\\theta_k$).\n";
  if (!rows.empty()) {
    out += "\\begin{align*}\n";
    for (size_t k = 0; k < rows.size(); ++k) out += rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
    out += "\\end{align*}\n";
  }
  rows.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!t.C(i, j).is_zero()) rows.push_back(fmt::format("C_{{{}{}}} &= {}", idx(i), idx(j), w.expr(t.C(i, j))));
  out += "\\paragraph{Centrifugal matrix} $C(q)$, nonzero entries (column $j$ multiplies "
         "$\\dot\\theta_j^2$).\n";
  if (!rows.empty()) {
    out += "\\begin{align*}\n";
    for (size_t k = 0; k < rows.size(); ++k) out += rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
    out += "\\end{align*}\n";
  }
  out += "\\paragraph{Gravity} $G(q)$.\n\\begin{align*}\n";
  for (int i = 0; i < n; ++i)
    out += fmt::format("G_{{{}}} &= {}{}\n", idx(i), w.expr(t.G[i]), i + 1 < n ? " \\\\" : "");
  out += "\\end{align*}\n";
  return out;
}

std::string json_output(const Model& model, const SymTree& tree, const SymbolTable& sym,
                        const Terms& t, bool steps) {
  Writer w(model, tree, sym, t, Style::Json);
  const int n = t.n;
  auto str = [](const std::string& s) { return "\"" + json_escape(s) + "\""; };
  auto list = [&](int count, auto&& item) {
    std::string out = "[";
    for (int k = 0; k < count; ++k) out += (k ? ", " : "") + item(k);
    return out + "]";
  };
  auto matrix = [&](const GiNaC::matrix& m) {
    return list(static_cast<int>(m.rows()), [&](int i) {
      return list(static_cast<int>(m.cols()), [&](int j) { return str(w.expr(m(i, j))); });
    });
  };
  std::string out = "{\n";
  out += json_model_fields(model, tree, sym, n);
  out += "  \"tau\": " + list(n, [&](int i) { return str(w.expr(t.tau[i])); }) + ",\n";
  out += "  \"M\": " + matrix(t.M) + ",\n";
  out += "  \"B\": " + matrix(t.B) + ",\n";
  out += "  \"C\": " + matrix(t.C) + ",\n";
  out += "  \"G\": " + list(n, [&](int i) { return str(w.expr(t.G[i])); });
  if (t.has_friction) {
    out += ",\n  \"F\": {\"viscous\": " + list(n, [&](int i) { return str(w.expr(t.F[i].viscous)); }) +
           ", \"coulomb_pos\": " + list(n, [&](int i) { return str(w.expr(t.F[i].coulomb_pos)); }) +
           ", \"coulomb_neg\": " + list(n, [&](int i) { return str(w.expr(t.F[i].coulomb_neg)); }) + "}";
  }
  if (steps) {
    auto v = [&](const rt::Vec3<ex>& x) {
      return list(3, [&](int k) { return str(w.expr(x[k])); });
    };
    out += ",\n  \"steps\": " + list(n, [&](int i) {
             const auto& L = t.steps[i];
             return "{\"link\": " + std::to_string(i + 1) + ", \"omega\": " + v(L.omega) +
                    ", \"omega_dot\": " + v(L.omega_dot) + ", \"v_dot\": " + v(L.v_dot) +
                    ", \"v_dot_c\": " + v(L.v_dot_c) + ", \"F\": " + v(L.F) + ", \"N\": " + v(L.N) +
                    ", \"f\": " + v(L.f) + ", \"n\": " + v(L.n) + ", \"tau\": " + str(w.expr(L.tau)) + "}";
           });
  }
  out += "\n}\n";
  return out;
}

// ---------------------------------------------------------------------------------------------
// The named form: the customized Newton-Euler with every non-trivial intermediate named once.

// A statement of the symbolic run: temp = rhs, over earlier temps, trig atoms, rates, parameters.
struct Temp {
  GiNaC::symbol sym;
  ex rhs;
  int run = 0, link = 0;
  bool outward = true;
};

// The `bind` hook: each non-trivial intermediate, in canonical form, becomes a temporary; an
// expression (or its negative) bound before gets the same temporary back. The temporaries are
// named afterwards from the quantities they hold (or inlined into their users).
class NamingBind {
 public:
  NamingBind(const SymbolTable& sym, std::vector<Temp>& temps,
             std::map<ex, ex, GiNaC::ex_is_less>& seen, int run)
      : sym_(sym), temps_(temps), seen_(seen), run_(run) {}
  ex operator()(const ex& e) {
    if (is_trivial(e)) return e;
    const ex x = canonical(e, sym_);
    if (is_trivial(x)) return x;
    auto it = seen_.find(x);
    if (it != seen_.end()) return it->second;
    auto neg = seen_.find((-x).expand());
    if (neg != seen_.end()) return -neg->second;
    GiNaC::symbol t("__t" + std::to_string(temps_.size()));
    temps_.push_back({t, x, run_, link_, outward_});
    seen_.emplace(x, t);
    return t;
  }
  void section(int link, bool outward) { link_ = link, outward_ = outward; }

 private:
  const SymbolTable& sym_;
  std::vector<Temp>& temps_;
  std::map<ex, ex, GiNaC::ex_is_less>& seen_;
  int run_;
  int link_ = 0;
  bool outward_ = true;
};

// A printed name in the three styles.
struct Name {
  std::string text, latex, json;
};

// One Newton-Euler run: 0 for tau, 1 for G (qd = qdd = 0), 2 + j for column j of M (qd = 0,
// qdd = e_j, no gravity).
struct Run {
  std::vector<rt::LinkQuantities<ex>> L;
  std::vector<ex> tau;
};

// One component of a link quantity (omega_3x), with the name it prints as.
struct Component {
  int run = 0, link = 0;
  bool outward = true;
  Name name;
  ex value;        // as the run left it: a temporary, +-a temporary, or a trivial expression
  int temp = -1;   // the temporary this component names (it is the first to hold it), or -1
  int sign = 1;    // value = sign * temp
};

// A named statement as printed: name = rhs over earlier names.
struct Definition {
  int component = -1;  // index into the components
  GiNaC::symbol sym;   // the name's symbol
  ex rhs;
  bool live = false;
};

std::string latex_text(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (std::string("_#$%&{}").find(ch) != std::string::npos) out += std::string("\\") + ch;
    else if (ch == '~' || ch == '^' || ch == '\\') out += "{?}";
    else out += ch;
  }
  return out;
}

class NamedForm {
 public:
  NamedForm(const Model& model, const SymTree& tree, const SymbolTable& sym)
      : tree_(tree), sym_(sym), n_(tree.dof()),
        pres_(tree, sym, inertial_parameters(model, sym)) {
    for (const std::string& p : sym.parameter_names()) taken_.insert(p);
    run_all();
    name_components();
    define();
  }

  int n() const { return n_; }
  int runs() const { return static_cast<int>(runs_.size()); }
  const std::vector<Definition>& definitions() const { return defs_; }
  const std::vector<Component>& components() const { return comps_; }
  // The output of run r for joint i, over the names.
  const ex& output(int r, int i) const { return outputs_[r][i]; }
  const Presentation& presentation() const { return pres_; }

  // Names for the printer: the model's symbols and every intermediate.
  std::map<std::string, SymbolNames> names() const {
    std::map<std::string, SymbolNames> out = pres_.names();
    for (const Component& c : comps_)
      out[c.name.json] = {c.name.text, c.name.latex, c.name.json, 7000};
    return out;
  }

  // The statements of run r, section by section (outward links in order, then inward from the
  // tip): definitions and, when `all`, the components that need no statement of their own.
  struct Line {
    int component;
    bool definition;  // name = rhs; else name = value (a trivial expression)
    int def = -1;
  };
  struct Section {
    int link;
    bool outward;
    std::vector<Line> lines;
  };
  std::vector<Section> sections(int r, bool all) const {
    std::vector<Section> out;
    auto add = [&](int link, bool outward) {
      Section s{link, outward, {}};
      for (size_t d = 0; d < defs_.size(); ++d) {
        const Component& c = comps_[defs_[d].component];
        const Temp& t = temps_[c.temp];
        if (t.run == r && t.link == link && t.outward == outward && (all || defs_[d].live))
          s.lines.push_back({defs_[d].component, true, static_cast<int>(d)});
      }
      if (all)
        for (size_t k = 0; k < comps_.size(); ++k) {
          const Component& c = comps_[k];
          if (c.run == r && c.link == link && c.outward == outward && c.temp < 0 &&
              !c.value.is_zero())
            s.lines.push_back({static_cast<int>(k), false});
        }
      // In the order of the derivation (R, P, omega, omega_dot, v_dot, v_dot_c, F, N; f, n),
      // which is also the order the statements were made in.
      std::stable_sort(s.lines.begin(), s.lines.end(),
                       [](const Line& a, const Line& b) { return a.component < b.component; });
      if (!s.lines.empty()) out.push_back(std::move(s));
    };
    for (int i = 0; i < n_; ++i) add(i, true);
    for (int i = n_ - 1; i >= 0; --i) add(i, false);
    return out;
  }

  // A trivial component's value over the names.
  ex value(const Component& c) const { return c.value.subs(sub_); }

 private:
  void run_all() {
    std::vector<rt::JointPosition<ex>> pos(n_);
    for (int i = 0; i < n_; ++i) {
      const auto& b = tree_.bodies[i];
      if (b.kind == rt::JointKind::Revolute) {
        pos[i].c = sym_.c(i);
        pos[i].s = sym_.s(i);
      } else {
        pos[i].d = b.offset + sym_.q(i);
      }
    }
    auto run = [&](const std::vector<ex>& qd, const std::vector<ex>& qdd, bool gravity) {
      Run r;
      r.tau.assign(n_, 0);
      rt::NewtonEulerOptions opt;
      opt.gravity = gravity;
      NamingBind bind(sym_, temps_, seen_, static_cast<int>(runs_.size()));
      rt::newton_euler(tree_, pos.data(), qd.data(), qdd.data(), r.tau.data(), bind, opt, &r.L);
      runs_.push_back(std::move(r));
    };
    std::vector<ex> qd(n_), qdd(n_), zero(n_, ex(0));
    for (int i = 0; i < n_; ++i) qd[i] = sym_.qd(i), qdd[i] = sym_.qdd(i);
    run(qd, qdd, true);
    run(zero, zero, true);
    for (int j = 0; j < n_; ++j) {
      std::vector<ex> e(n_, ex(0));
      e[j] = 1;
      run(zero, e, false);
    }
  }

  Name make_name(const std::string& kind, int link, const std::string& comp, int run) {
    static const std::map<std::string, std::pair<std::string, std::string>> bases = {
        {"R", {"R", "R"}},     {"P", {"P", "P"}},
        {"w", {"ω", "\\omega"}}, {"wd", {"ω\u0307", "\\dot{\\omega}"}},
        {"vd", {"v\u0307", "\\dot{v}"}}, {"vcd", {"v\u0307c", "\\dot{v}"}},
        {"F", {"F", "F"}},     {"N", {"N", "N"}},
        {"f", {"f", "f"}},     {"n", {"n", "n"}}};
    const auto& [tb, lb] = bases.at(kind);
    const std::string i = std::to_string(link + 1);
    Name nm;
    std::string tsuf, lsuf, jsuf;
    if (run == 1) {
      tsuf = "ᴳ", lsuf = "^{G}", jsuf = "_G";
    } else if (run >= 2) {
      const std::string j = std::to_string(run - 1);
      static const char* const sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
      tsuf = "⁽";
      for (char ch : j) tsuf += sup[ch - '0'];
      tsuf += "⁾";
      lsuf = "^{(" + j + ")}";
      jsuf = "_M" + j;
    }
    nm.text = tb + subscript(i) + comp + tsuf;
    const std::string ls = lb + "_{" + (kind == "vcd" ? "C" : "") + i + comp + "}" + lsuf;
    nm.latex = lsuf.empty() ? ls : "{" + ls + "}";
    std::string j = kind + i + comp + jsuf;
    while (taken_.count(j) || is_reserved_name(j)) j += "_";
    taken_.insert(j);
    nm.json = j;
    return nm;
  }

  void name_components() {
    std::map<std::string, int> temp_index;
    for (size_t k = 0; k < temps_.size(); ++k) temp_index[temps_[k].sym.get_name()] = static_cast<int>(k);
    std::vector<bool> claimed(temps_.size(), false);
    auto add = [&](int r, int link, bool outward, const std::string& kind, const std::string& comp,
                   const ex& v) {
      Component c;
      c.run = r, c.link = link, c.outward = outward;
      c.name = make_name(kind, link, comp, r);
      c.value = v;
      ex t = v;
      int sign = 1;
      if (is_a<GiNaC::mul>(v) && v.nops() == 2) {
        for (int k = 0; k < 2; ++k)
          if (v.op(k) == -1) t = v.op(1 - k), sign = -1;
      }
      if (is_a<GiNaC::symbol>(t)) {
        auto it = temp_index.find(ex_to<GiNaC::symbol>(t).get_name());
        if (it != temp_index.end() && !claimed[it->second]) {
          claimed[it->second] = true;
          c.temp = it->second;
          c.sign = sign;
        }
      }
      comps_.push_back(c);
    };
    static const char* const xyz[] = {"x", "y", "z"};
    for (int r = 0; r < runs(); ++r) {
      const auto& L = runs_[r].L;
      for (int i = 0; i < n_; ++i) {
        // R and P depend on q only: the later runs share the first run's names.
        for (int a = 0; a < 3 && r == 0; ++a)
          for (int b = 0; b < 3; ++b)
            add(r, i, true, "R", std::string(xyz[a]) + xyz[b], L[i].R[3 * a + b]);
        for (int a = 0; a < 3 && r == 0; ++a) add(r, i, true, "P", xyz[a], L[i].P[a]);
        const std::pair<const char*, const rt::Vec3<ex>*> out[] = {
            {"w", &L[i].omega}, {"wd", &L[i].omega_dot}, {"vd", &L[i].v_dot},
            {"vcd", &L[i].v_dot_c}, {"F", &L[i].F},       {"N", &L[i].N}};
        for (const auto& [kind, v] : out)
          for (int a = 0; a < 3; ++a) add(r, i, true, kind, xyz[a], (*v)[a]);
      }
      for (int i = n_ - 1; i >= 0; --i) {
        for (int a = 0; a < 3; ++a) add(r, i, false, "f", xyz[a], L[i].f[a]);
        for (int a = 0; a < 3; ++a) add(r, i, false, "n", xyz[a], L[i].n[a]);
      }
    }
  }

  // Inlines the unnamed temporaries, writes the named ones over the names, and marks what the
  // outputs need.
  void define() {
    std::vector<int> by_temp(temps_.size(), -1);
    for (size_t k = 0; k < comps_.size(); ++k)
      if (comps_[k].temp >= 0) by_temp[comps_[k].temp] = static_cast<int>(k);
    for (size_t k = 0; k < temps_.size(); ++k) {
      const ex rhs = canonical(temps_[k].rhs.subs(sub_), sym_);
      const int c = by_temp[k];
      if (c < 0) {
        sub_[temps_[k].sym] = rhs;
        continue;
      }
      const Component& comp = comps_[c];
      GiNaC::symbol s(comp.name.json);
      defs_.push_back({c, s, (comp.sign * rhs).expand(), false});
      sub_[temps_[k].sym] = comp.sign * s;
    }
    outputs_.resize(runs_.size());
    for (int r = 0; r < runs(); ++r)
      for (int i = 0; i < n_; ++i) outputs_[r].push_back(canonical(runs_[r].tau[i].subs(sub_), sym_));
    // Liveness: tau, G and the upper triangle of M (column j: tau_i for i <= j).
    std::set<std::string> live;
    auto collect = [&](const ex& e) {
      for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (is_a<GiNaC::symbol>(*it)) live.insert(ex_to<GiNaC::symbol>(*it).get_name());
    };
    for (int r = 0; r < runs(); ++r)
      for (int i = 0; i < n_; ++i)
        if (r < 2 || i <= r - 2) collect(outputs_[r][i]);
    for (size_t d = defs_.size(); d-- > 0;) {
      if (!live.count(defs_[d].sym.get_name())) continue;
      defs_[d].live = true;
      collect(defs_[d].rhs);
    }
  }

  const SymTree& tree_;
  const SymbolTable& sym_;
  int n_;
  Presentation pres_;
  std::set<std::string> taken_;
  std::vector<Temp> temps_;
  std::map<ex, ex, GiNaC::ex_is_less> seen_;
  std::vector<Run> runs_;
  std::vector<Component> comps_;
  std::vector<Definition> defs_;
  GiNaC::exmap sub_;
  std::vector<std::vector<ex>> outputs_;
};

// The terms of a canonical sum in the printer's order, each printed with its sign: for line
// breaks in LaTeX.
std::vector<std::string> printed_terms(const Printer& pr, const ex& e) {
  std::vector<std::string> out;
  if (!is_a<GiNaC::add>(e)) {
    out.push_back(pr.print(e));
    return out;
  }
  std::vector<std::pair<std::string, std::string>> keyed;  // (text without sign, with sign)
  for (size_t i = 0; i < e.nops(); ++i) {
    const std::string t = pr.print_sum({e.op(i)});
    const bool neg = !t.empty() && t[0] == '-';
    keyed.emplace_back(neg ? t.substr(1) : t, t);
  }
  std::sort(keyed.begin(), keyed.end());
  std::stable_partition(keyed.begin(), keyed.end(), [](const auto& a) {
    return a.first.find_first_not_of("0123456789./") != std::string::npos;
  });
  for (const auto& k : keyed) out.push_back(k.second);
  return out;
}

std::string named_text(const Model& model, const SymTree& tree, const SymbolTable& sym,
                       const NamedForm& nf, bool steps, const std::string& reason) {
  const Printer pr(Style::Text, nf.names());
  const int n = nf.n();
  auto expr = [&](const ex& e) { return pr.print(e); };
  std::string out;
  out += fmt::format("{}: {} DOF, {}, from {}\n", model.name, n, convention_name(model),
                     model.source_file);
  out += "equations through named intermediates: " + reason + "\n";
  std::string joints;
  for (int i = 0; i < n; ++i)
    joints += fmt::format("{}{} ({})", i ? ", " : "", pr.print(sym.q(i)),
                          tree.bodies[i].kind == rt::JointKind::Revolute ? "revolute" : "prismatic");
  out += "joints: " + joints + "\n";
  out += fmt::format("gravity: [{}, {}, {}] in frame {{0}}\n", expr(tree.gravity[0]),
                     expr(tree.gravity[1]), expr(tree.gravity[2]));
  if (!sym.parameter_names().empty()) {
    std::string ps;
    for (const auto& p : sym.parameter_names())
      ps += " " + pr.print(GiNaC::ex_to<GiNaC::symbol>(sym.table().at(p)));
    out += "symbolic parameters:" + ps + "\n";
  }
  for (int i = 0; i < n; ++i)
    if (!tree.bodies[i].offset.is_zero())
      out += offset_line(tree.bodies[i].kind == rt::JointKind::Revolute ? "θ" + subscript(idx(i))
                                                                         : "d" + subscript(idx(i)),
                         pr.print(sym.q(i)), tree.bodies[i].offset, [&](const ex& e) { return expr(e); });
  std::vector<ex> used;
  for (const Definition& d : nf.definitions())
    if (steps || d.live) used.push_back(d.rhs);
  for (int r = 0; r < nf.runs(); ++r)
    for (int i = 0; i < n; ++i) used.push_back(nf.output(r, i));
  const auto abbr = nf.presentation().abbreviations(used, Style::Text);
  if (!abbr.empty()) {
    out += "abbreviations:";
    for (const auto& a : abbr) out += " " + a + ";";
    out.pop_back();
    out += "\n";
  }

  auto block = [&](int r) {
    for (const auto& s : nf.sections(r, steps)) {
      if (steps)
        out += fmt::format("link {} ({}), {}:\n", s.link + 1, tree.bodies[s.link].name,
                           s.outward ? "outward" : "inward");
      for (const auto& line : s.lines) {
        const Component& c = nf.components()[line.component];
        const ex rhs = line.definition ? nf.definitions()[line.def].rhs : nf.value(c);
        out += fmt::format("{}{} = {}\n", steps ? "  " : "", c.name.text, expr(rhs));
      }
    }
  };
  out += "\nNewton–Euler for τ(q, q̇, q̈), Craig 6.45-6.53 with v̇₀ = -g; each vector in its own\n";
  out += "link frame {i}, each name defined once, before it is used:\n";
  block(0);
  Terms friction;  // for the friction terms only
  friction.n = n;
  friction.has_friction = tree.has_friction;
  for (const auto& b : tree.bodies) friction.F.push_back({b.viscous, b.coulomb_pos, b.coulomb_neg});
  const Writer fw(model, tree, sym, friction, Style::Text);
  out += "\nEquations of motion:\n";
  for (int i = 0; i < n; ++i) {
    const std::string f = tree.has_friction ? fw.friction(i) : "";
    out += fmt::format("τ{} = {}{}\n", subscript(idx(i)), expr(nf.output(0, i)), f.empty() ? "" : " + " + f);
  }
  out += "\nτ = M(q) q̈ + V(q, q̇) + G(q)";
  out += tree.has_friction ? " + F(q̇)\n" : "\n";
  out += "\nG(q), gravity: Newton–Euler with q̇ = q̈ = 0 (names marked ᴳ):\n";
  block(1);
  for (int i = 0; i < n; ++i) out += fmt::format("G{} = {}\n", subscript(idx(i)), expr(nf.output(1, i)));
  out += "\nM(q), mass matrix (symmetric, upper triangle): column j is Newton–Euler with q̇ = 0,\n";
  out += "q̈ = eⱼ and no gravity (names marked ⁽ʲ⁾):\n";
  for (int j = 0; j < n; ++j) {
    out += fmt::format("column {}:\n", j + 1);
    block(2 + j);
    for (int i = 0; i <= j; ++i)
      out += fmt::format("M{} = {}\n", subscript(idx(i) + idx(j)), expr(nf.output(2 + j, i)));
  }
  out += "\nB(q) and C(q) are not printed in the named form: V(q, q̇) = τ(q, q̇, 0) - G(q).\n";
  if (tree.has_friction) out += friction_text(fw, n);
  return out;
}

std::string named_latex(const Model& model, const SymTree& tree, const SymbolTable& sym,
                        const NamedForm& nf, bool steps, const std::string& reason) {
  const Printer pr(Style::Latex, nf.names());
  const int n = nf.n();
  // name &= rhs, with a line break every 6 terms.
  auto row = [&](const std::string& lhs, const ex& rhs) {
    const std::vector<std::string> t = printed_terms(pr, rhs);
    std::string out = lhs + " &= ";
    for (size_t k = 0; k < t.size(); ++k) {
      const bool neg = !t[k].empty() && t[k][0] == '-';
      if (k == 0) {
        out += t[k];
        continue;
      }
      if (k % 6 == 0) out += " \\\\\n  &\\quad";
      out += (neg ? " - " : " + ") + (neg ? t[k].substr(1) : t[k]);
    }
    return out;
  };
  // align* blocks of at most 12 rows: KaTeX stops at 1000 macro expansions per formula
  // (its maxExpand), which a long block passes.
  auto align = [&](const std::vector<std::string>& rows) {
    std::string out;
    for (size_t start = 0; start < rows.size(); start += 12) {
      const size_t end = std::min(rows.size(), start + 12);
      out += "\\begin{align*}\n";
      for (size_t k = start; k < end; ++k) out += rows[k] + (k + 1 < end ? " \\\\\n" : "\n");
      out += "\\end{align*}\n";
    }
    return out;
  };
  std::string out;
  out += fmt::format("% symdyn inspect: {} ({} DOF, {}), from {}\n", model.name, n,
                     convention_name(model), model.source_file);
  out += "% Equations through named intermediates: " + reason + "\n";
  out += "% Needs \\usepackage{amsmath}. Abbreviations: c_{i} = \\cos\\theta_i, s_{i} = "
         "\\sin\\theta_i.\n";
  std::vector<ex> used;
  for (const Definition& d : nf.definitions())
    if (steps || d.live) used.push_back(d.rhs);
  for (int r = 0; r < nf.runs(); ++r)
    for (int i = 0; i < n; ++i) used.push_back(nf.output(r, i));
  const auto abbr = nf.presentation().abbreviations(used, Style::Latex);
  if (!abbr.empty()) {
    out += "\\noindent Abbreviations: $";
    for (size_t k = 0; k < abbr.size(); ++k) out += (k ? ",\\; " : "") + abbr[k];
    out += "$.\n";
  }
  out += offsets_latex(tree, sym, [&](const ex& e) { return pr.print(e); });
  auto block = [&](int r) {
    std::string b;
    std::vector<std::string> rows;
    for (const auto& s : nf.sections(r, steps)) {
      if (steps) {
        b += align(rows);
        rows.clear();
        b += fmt::format("\\subparagraph{{Link {} ({}), {}}}\n", s.link + 1,
                         latex_text(tree.bodies[s.link].name), s.outward ? "outward" : "inward");
      }
      for (const auto& line : s.lines) {
        const Component& c = nf.components()[line.component];
        rows.push_back(row(c.name.latex, line.definition ? nf.definitions()[line.def].rhs : nf.value(c)));
      }
    }
    return b + align(rows);
  };
  out += "\\paragraph{Newton--Euler for $\\tau$} (Craig 6.45--6.53, $\\dot v_0 = -g$), each vector "
         "in its own link frame, each name defined once, before it is used.\n";
  out += block(0);
  out += "\\paragraph{Equations of motion}\n";
  std::vector<std::string> rows;
  Terms friction;  // for the friction terms only
  friction.n = n;
  friction.has_friction = tree.has_friction;
  for (const auto& b : tree.bodies) friction.F.push_back({b.viscous, b.coulomb_pos, b.coulomb_neg});
  const Writer fw(model, tree, sym, friction, Style::Latex);
  for (int i = 0; i < n; ++i) {
    const std::string f = tree.has_friction ? fw.friction(i) : "";
    rows.push_back(row("\\tau_{" + idx(i) + "}", nf.output(0, i)) + (f.empty() ? "" : " + " + f));
  }
  out += align(rows);
  out += "\\paragraph{Gravity} $G(q)$: Newton--Euler with $\\dot q = \\ddot q = 0$ (names marked "
         "$^{G}$).\n";
  out += block(1);
  rows.clear();
  for (int i = 0; i < n; ++i) rows.push_back(row("G_{" + idx(i) + "}", nf.output(1, i)));
  out += align(rows);
  out += "\\paragraph{Mass matrix} $M(q)$, symmetric: column $j$ is Newton--Euler with "
         "$\\dot q = 0$, $\\ddot q = e_j$ and no gravity (names marked $^{(j)}$).\n";
  for (int j = 0; j < n; ++j) {
    out += fmt::format("\\subparagraph{{Column {}}}\n", j + 1);
    out += block(2 + j);
    rows.clear();
    for (int i = 0; i <= j; ++i)
      rows.push_back(row("M_{" + idx(i) + idx(j) + "}", nf.output(2 + j, i)));
    out += align(rows);
  }
  out += "\\paragraph{} $B(q)$ and $C(q)$ are not printed in the named form: "
         "$V(q, \\dot q) = \\tau(q, \\dot q, 0) - G(q)$.\n";
  return out;
}

std::string named_json(const Model& model, const SymTree& tree, const SymbolTable& sym,
                       const NamedForm& nf, bool steps, const std::string& reason) {
  const Printer pr(Style::Json, nf.names());
  const int n = nf.n();
  auto str = [](const std::string& s) { return "\"" + json_escape(s) + "\""; };
  auto list = [&](int count, auto&& item) {
    std::string out = "[";
    for (int k = 0; k < count; ++k) out += (k ? ", " : "") + item(k);
    return out + "]";
  };
  std::string out = "{\n";
  out += json_model_fields(model, tree, sym, n);
  out += "  \"form\": \"named\",\n";
  out += "  \"form_reason\": " + str(reason) + ",\n";
  out += "  \"intermediates\": [";
  bool first = true;
  static const char* const run_names[] = {"tau", "G"};
  for (int r = 0; r < nf.runs(); ++r)
    for (const auto& s : nf.sections(r, steps))
      for (const auto& line : s.lines) {
        const Component& c = nf.components()[line.component];
        const ex rhs = line.definition ? nf.definitions()[line.def].rhs : nf.value(c);
        out += first ? "\n" : ",\n";
        first = false;
        out += "    {\"name\": " + str(c.name.json) + ", \"expr\": " + str(pr.print(rhs)) +
               ", \"run\": " + str(r < 2 ? run_names[r] : "M" + std::to_string(r - 1)) +
               ", \"link\": " + std::to_string(s.link + 1) + ", \"pass\": " +
               str(s.outward ? "outward" : "inward") + "}";
      }
  out += "\n  ],\n";
  out += "  \"tau\": " + list(n, [&](int i) { return str(pr.print(nf.output(0, i))); }) + ",\n";
  out += "  \"M\": " + list(n, [&](int i) {
           return list(n, [&](int j) {
             return str(pr.print(i <= j ? nf.output(2 + j, i) : nf.output(2 + i, j)));
           });
         }) + ",\n";
  out += "  \"G\": " + list(n, [&](int i) { return str(pr.print(nf.output(1, i))); });
  if (tree.has_friction) {
    auto e = [&](const ex& x) { return str(pr.print(x)); };
    out += ",\n  \"F\": {\"viscous\": " + list(n, [&](int i) { return e(tree.bodies[i].viscous); }) +
           ", \"coulomb_pos\": " + list(n, [&](int i) { return e(tree.bodies[i].coulomb_pos); }) +
           ", \"coulomb_neg\": " + list(n, [&](int i) { return e(tree.bodies[i].coulomb_neg); }) + "}";
  }
  out += "\n}\n";
  return out;
}

}  // namespace

std::string inspect(const Model& model, const SymTree& tree, const SymbolTable& symbols,
                    const Terms& terms, const InspectOptions& options) {
  switch (options.format) {
    case InspectFormat::Text: return text_output(model, tree, symbols, terms, options.steps);
    case InspectFormat::Latex: return latex_output(model, tree, symbols, terms, options.steps);
    case InspectFormat::Json: return json_output(model, tree, symbols, terms, options.steps);
  }
  return {};
}

std::string inspect_named(const Model& model, const SymTree& tree, const SymbolTable& symbols,
                          const InspectOptions& options, const std::string& reason) {
  const NamedForm nf(model, tree, symbols);
  switch (options.format) {
    case InspectFormat::Text: return named_text(model, tree, symbols, nf, options.steps, reason);
    case InspectFormat::Latex: return named_latex(model, tree, symbols, nf, options.steps, reason);
    case InspectFormat::Json: return named_json(model, tree, symbols, nf, options.steps, reason);
  }
  return {};
}

std::string inspect(const Model& model, const InspectOptions& options) {
  const SymbolTable symbols(model);
  // JSON's expressions are exact: cos(3/10) stays as it is there; text and LaTeX print numbers.
  TreeOptions tree_options;
  tree_options.unit_circle = options.format != InspectFormat::Json;
  const SymTree tree = build_tree(model, symbols, tree_options);
  if (options.named_above == 0)
    return inspect_named(model, tree, symbols, options, "requested");
  try {
    const Terms terms = compute_terms(tree, symbols, model.source_file, options.named_above);
    return inspect(model, tree, symbols, terms, options);
  } catch (const ExpansionTooLarge& e) {
    return inspect_named(model, tree, symbols, options,
                         "the expanded form has more than " + std::to_string(e.limit) +
                             " terms in one quantity (link " + std::to_string(e.link + 1) +
                             (e.outward ? ", outward)" : ", inward)"));
  }
}

}  // namespace symdyn
