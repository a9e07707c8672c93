#include "symdyn/inspect.hpp"

#include <fmt/format.h>

#include "symdyn/kinematics.hpp"
#include "symdyn/printer.hpp"
#include "symdyn/trig.hpp"

namespace symdyn {

using GiNaC::ex;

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

// Shared state of one inspect run: how to present and print an expression.
class Writer {
 public:
  Writer(const Model& model, const SymTree& tree, const SymbolTable& sym, const Terms& terms,
         Style style)
      : model_(model), tree_(tree), sym_(sym), terms_(terms), pres_(tree, sym, inertial_parameters(model, sym)),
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
  const Model& model_;
  const SymTree& tree_;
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
      out += fmt::format("{} = {} + {}\n",
                         tree.bodies[i].kind == rt::JointKind::Revolute ? "θ" + subscript(idx(i))
                                                                         : "d" + subscript(idx(i)),
                         w.sym(sym.q(i)), w.expr(tree.bodies[i].offset));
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
  if (t.has_friction) {
    out += "\nF(q̇), joint friction:\n";
    for (int i = 0; i < n; ++i) {
      const std::string f = w.friction(i);
      out += fmt::format("F{} = {}\n", subscript(idx(i)), f.empty() ? "0" : f);
    }
  }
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

std::string inspect(const Model& model, const InspectOptions& options) {
  const SymbolTable symbols(model);
  const SymTree tree = build_tree(model, symbols);
  const Terms terms = compute_terms(tree, symbols, model.source_file);
  return inspect(model, tree, symbols, terms, options);
}

}  // namespace symdyn
