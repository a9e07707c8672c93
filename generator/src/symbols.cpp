#include "symdyn/symbols.hpp"

#include <cctype>
#include <regex>

#include "symdyn/error.hpp"

namespace symdyn {
namespace {

bool is_ident_char(char ch) {
  return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
}

// Rewrites decimal literals (1.5, .25, 3e-4, 2.5E+3) as exact fractions "(15/10)" so that
// GiNaC's reader produces rationals instead of floats. Digits inside identifiers (l2, qd1) are
// left alone.
std::string exact_literals(const std::string& text) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    const bool starts_number =
        (std::isdigit(static_cast<unsigned char>(ch)) ||
         (ch == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) &&
        (i == 0 || !is_ident_char(text[i - 1]));
    if (!starts_number) {
      out += ch;
      ++i;
      continue;
    }
    std::string mant, frac;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) mant += text[i++];
    if (i < text.size() && text[i] == '.') {
      ++i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) frac += text[i++];
    }
    long exp10 = 0;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
      size_t j = i + 1;
      int sign = 1;
      if (j < text.size() && (text[j] == '+' || text[j] == '-')) sign = text[j++] == '-' ? -1 : 1;
      std::string digits;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) digits += text[j++];
      if (!digits.empty() && digits.size() < 6) {
        exp10 = sign * std::stol(digits);
        i = j;
      }
    }
    std::string num = mant + frac;
    if (num.empty()) num = "0";
    exp10 -= static_cast<long>(frac.size());
    if (exp10 >= 0) {
      out += "(" + num + std::string(static_cast<size_t>(exp10), '0') + ")";
    } else {
      out += "(" + num + "/1" + std::string(static_cast<size_t>(-exp10), '0') + ")";
    }
  }
  return out;
}

const std::regex& reserved_pattern() {
  static const std::regex re("^(q|qd|qdd|c|s|t|x|r)[0-9]+$");
  return re;
}

}  // namespace

bool is_reserved_name(const std::string& name) {
  static const char* const words[] = {"pi",   "Pi",   "I",     "Euler", "Catalan", "sin",
                                      "cos",  "tan",  "sqrt",  "exp",   "log",     "atan2",
                                      "abs",  "asin", "acos",  "atan",  "pow",     "p",
                                      "tau",  "qd",   "qdd",   "q",     "M",       "G",
                                      "Scalar", "dof"};
  for (const char* w : words)
    if (name == w) return true;
  return std::regex_match(name, reserved_pattern());
}

GiNaC::ex parse_expression(const Expr& e, const GiNaC::symtab& table, const std::string& field) {
  GiNaC::symtab syms = table;
  syms["pi"] = GiNaC::Pi;
  GiNaC::parser reader(syms, true);
  std::string text = e.text;
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError(e.loc, "field '" + field + "' is empty; write a number or an expression");
  try {
    GiNaC::ex value = reader(exact_literals(text));
    if (!value.info(GiNaC::info_flags::real) && value.has(GiNaC::I))
      throw InputError(e.loc, "field '" + field + "' = '" + text + "' is not real");
    return value;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& err) {
    // GiNaC 1.8 reports an undeclared name as `find_or_insert_symbol: symbol "m3" not found`.
    const std::string what = err.what();
    std::smatch m;
    static const std::regex unknown("symbol \"([A-Za-z_][A-Za-z0-9_]*)\" not found");
    if (std::regex_search(what, m, unknown)) {
      throw InputError(e.loc, "field '" + field + "': '" + m[1].str() +
                                  "' is not a declared parameter; add it under 'parameters:' "
                                  "(e.g. '" + m[1].str() + ": symbolic') or fix the spelling");
    }
    throw InputError(e.loc, "field '" + field + "': cannot parse expression '" + text +
                                "'; use numbers, declared parameters, + - * / ^ ( ), pi, sin, "
                                "cos, sqrt");
  }
}

SymbolTable::SymbolTable(const Model& model) {
  const int n = model.dof();
  auto make = [&](std::vector<GiNaC::symbol>& v, const char* prefix) {
    for (int i = 0; i < n; ++i) v.emplace_back(prefix + std::to_string(i + 1));
  };
  make(qdd_, "qdd");
  make(qd_, "qd");
  make(q_, "q");
  make(c_, "c");
  make(s_, "s");
  for (const Parameter& p : model.parameters) {
    if (is_reserved_name(p.name))
      throw InputError(p.loc, "parameter name '" + p.name +
                                  "' is reserved (joint variables q1.., qd1.., qdd1.., trig "
                                  "abbreviations c1.., s1.. and function names); rename it");
    if (table_.count(p.name))
      throw InputError(p.loc, "parameter '" + p.name + "' is declared twice; remove one");
    if (p.symbolic()) {
      params_.emplace_back(p.name);
      param_names_.push_back(p.name);
      table_[p.name] = params_.back();
    } else {
      GiNaC::ex v = parse_expression(*p.value, table_, "parameters." + p.name);
      table_[p.name] = v;
    }
  }
}

}  // namespace symdyn
