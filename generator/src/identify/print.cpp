// `symdyn inspect MODEL --base-parameters` (identify.hpp): the grouping formulas as Khalil and
// SYMORO print them, in text, LaTeX or JSON.

#include <fmt/format.h>

#include "symdyn/identify.hpp"
#include "symdyn/printer.hpp"
#include "symdyn/trig.hpp"

namespace symdyn::identify {

using GiNaC::ex;

namespace {

std::string json_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

// "ZZR1" -> letters "ZZR", digits "1".
std::pair<std::string, std::string> split(const std::string& name) {
  const auto d = name.find_first_of("0123456789");
  return {name.substr(0, d), d == std::string::npos ? "" : name.substr(d)};
}

std::string latex_name(const std::string& name) {
  const auto [letters, digits] = split(name);
  return "\\mathrm{" + letters + "}_{" + digits + "}";
}

}  // namespace

std::string print_base_parameters(const Model& model, Format format) {
  const SymbolTable sym(model);
  const SymTree tree = build_tree(model, sym);
  const BaseParameters bp = base_parameters(model, sym, tree);
  const Presentation pres(tree, sym);
  std::map<std::string, SymbolNames> names = pres.names();
  for (const auto& s : bp.standard) names[s.name] = {s.name, latex_name(s.name), s.name, 4000};
  const Style style = format == Format::Latex ? Style::Latex
                      : format == Format::Json ? Style::Json
                                               : Style::Text;
  const Printer pr(style, names);
  GiNaC::exmap values;
  for (const auto& s : bp.standard) values[s.symbol] = s.value;
  // A formula as a sum over the standard parameters, in their order.
  auto formula = [&](const ex& f) {
    std::vector<ex> terms;
    for (const auto& s : bp.standard) {
      const ex c = f.coeff(s.symbol, 1).expand();
      if (!c.is_zero()) terms.push_back(c * s.symbol);
    }
    return pr.print_sum(terms);
  };
  auto value = [&](const ex& f) {
    const ex v = f.subs(values).expand();
    if (GiNaC::is_a<GiNaC::numeric>(v))
      return format_double(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(v)).to_double());
    return pr.print(v);
  };
  auto list = [&](const std::vector<int>& idx, const std::string& sep,
                  const std::function<std::string(const std::string&)>& item) {
    std::string out;
    for (size_t k = 0; k < idx.size(); ++k)
      out += (k ? sep : "") + item(bp.standard[idx[k]].name);
    return out;
  };
  const int n = tree.dof();
  const int p = static_cast<int>(bp.base.size());
  const int s = static_cast<int>(bp.standard.size());
  std::string out;
  if (format == Format::Json) {
    auto str = [](const std::string& x) { return "\"" + json_escape(x) + "\""; };
    out += "{\n";
    out += "  \"name\": " + str(model.name) + ",\n";
    out += "  \"dof\": " + std::to_string(n) + ",\n";
    out += "  \"parameters\": [";
    for (size_t k = 0; k < sym.parameter_names().size(); ++k)
      out += (k ? ", " : "") + str(sym.parameter_names()[k]);
    out += "],\n  \"standard\": [";
    for (int k = 0; k < s; ++k) out += (k ? ", " : "") + str(bp.standard[k].name);
    out += "],\n  \"num_base_parameters\": " + std::to_string(p) + ",\n  \"base\": [\n";
    for (int k = 0; k < p; ++k) {
      const auto& b = bp.base[k];
      out += "    {\"name\": " + str(b.name) + ", \"link\": " + std::to_string(b.link + 1) +
             ", \"formula\": " + str(formula(b.formula)) + ", \"value\": " + str(value(b.formula)) +
             "}" + (k + 1 < p ? "," : "") + "\n";
    }
    out += "  ],\n  \"grouped\": [" + list(bp.grouped, ", ", str) + "],\n";
    out += "  \"eliminated\": [" + list(bp.eliminated, ", ", str) + "],\n";
    out += "  \"numerically_grouped\": " + std::to_string(bp.numerically_grouped) + "\n}\n";
    return out;
  }
  const std::string header = fmt::format(
      "{}: {} DOF, {} standard parameters, {} base parameters (Khalil and Bennis' regrouping)",
      model.name, n, s, p);
  const std::string order =
      "standard parameters per link: XX XY XZ YY YZ ZZ (inertia about the link frame origin), "
      "MX MY MZ (first moment), M (mass), then Ia (armature), Fv (viscous), Fcp Fcn (Coulomb, "
      "qd > 0 and qd < 0) where the model has them";
  if (format == Format::Latex) {
    out += "% " + header + "\n% " + order + "\n";
    out += "\\begin{align*}\n";
    for (int k = 0; k < p; ++k)
      out += latex_name(bp.base[k].name) + " &= " + formula(bp.base[k].formula) +
             (k + 1 < p ? " \\\\" : "") + "\n";
    out += "\\end{align*}\n";
    if (!bp.grouped.empty())
      out += "Grouped into others: $" + list(bp.grouped, ",\\ ", latex_name) + "$.\n\n";
    if (!bp.eliminated.empty())
      out += "Eliminated (no effect on any torque): $" + list(bp.eliminated, ",\\ ", latex_name) +
             "$.\n";
    return out;
  }
  out += header + ", from " + model.source_file + "\n" + order + "\n";
  if (bp.numerically_grouped > 0)
    out += fmt::format("{} further dependencies found numerically and folded in\n",
                       bp.numerically_grouped);
  out += "\n";
  size_t width = 0;
  for (const auto& b : bp.base) width = std::max(width, b.name.size());
  for (const auto& b : bp.base)
    out += b.name + std::string(width - b.name.size(), ' ') + " = " + formula(b.formula) + "\n";
  out += "\ngrouped into others (" + std::to_string(bp.grouped.size()) + "): " +
         list(bp.grouped, " ", [](const std::string& x) { return x; }) + "\n";
  out += "eliminated, no effect on any torque (" + std::to_string(bp.eliminated.size()) +
         "): " + list(bp.eliminated, " ", [](const std::string& x) { return x; }) + "\n";
  out += "\nthe model's values:\n";
  for (const auto& b : bp.base)
    out += b.name + std::string(width - b.name.size(), ' ') + " = " + value(b.formula) + "\n";
  return out;
}

}  // namespace symdyn::identify
