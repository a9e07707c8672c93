#include "symdyn/symbols.hpp"

#include <cctype>
#include <cmath>
#include <functional>
#include <regex>
#include <sstream>

#include "symdyn/error.hpp"
#include "symdyn/limits.hpp"

#include "parse/expression.hpp"

namespace symdyn {
namespace {

// A count for messages: 1000, 1.2e+06.
std::string fmt_count(double v) {
  std::ostringstream os;
  if (v < 1e6) os << static_cast<long>(v);
  else os.precision(2), os << v;
  return os.str();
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

namespace {

bool has_symbol(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

// Whether `e` is nested deeper than `limit` (the recursion stops there).
bool deeper_than(const GiNaC::ex& e, int limit) {
  if (limit < 0) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (deeper_than(e.op(i), limit - 1)) return true;
  return false;
}

std::string text_of(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// Nonzero magnitudes a double holds with room to spare: 1e-301 .. 1e301 (2^-1000 .. 2^1000).
bool out_of_range(const GiNaC::numeric& v) {
  if (v.is_zero() || !v.is_real()) return false;
  if (v.is_rational()) {
    const long bits = GiNaC::abs(v.numer()).int_length() - v.denom().int_length();
    return bits > 1000 || bits < -1000;
  }
  const double d = std::fabs(GiNaC::real(v).to_double());
  return !(d <= 1e301 && d >= 1e-301);
}

// Throws (via `fail`) on a part of `e` that is not real or not within the range of double: a
// number, a part without symbols (asin(2), (-8)^(1/3), exp(1000)), or a root or logarithm of a
// decidably negative argument (log(-l1): the parameters are positive).
void check_values(const GiNaC::ex& e, const std::function<void(const std::string&)>& fail) {
  using GiNaC::is_a;
  if (is_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) fail("the number " + text_of(e) + " in it is not real");
    if (out_of_range(n))
      fail("the number " + (text_of(e).size() > 40 ? std::string("in it") : text_of(e)) +
           " is out of the range of double (1e-301 to 1e301 in magnitude, or 0)");
    return;
  }
  if (!has_symbol(e) && !is_a<GiNaC::constant>(e)) {
    const GiNaC::ex v = GiNaC::evalf(e);
    if (is_a<GiNaC::numeric>(v)) {
      const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
      if (!n.is_real()) fail("the value of '" + text_of(e) + "' is " + text_of(v) + ", not real");
      if (out_of_range(n))
        fail("the value of '" + text_of(e) + "' is " + text_of(v) +
             ", out of the range of double (1e-301 to 1e301 in magnitude, or 0)");
      return;
    }
  }
  // l1^4096 from p2: p1^64 with p1: l1^64 (GiNaC merges powers of powers).
  if (is_a<GiNaC::power>(e) && !is_a<GiNaC::numeric>(e.op(0)) && is_a<GiNaC::numeric>(e.op(1))) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    const GiNaC::numeric lim(limits::kExponent);
    if (n.is_rational() && (GiNaC::abs(n.numer()) > lim || n.denom() > lim))
      fail("with the parameters' values it has the power '" +
           (text_of(e).size() > 60 ? "..." : text_of(e)) + "', whose exponent is beyond the limit of " +
           std::to_string(limits::kExponent) + "; use smaller exponents");
  }
  GiNaC::ex arg;
  bool root = false;
  if (is_a<GiNaC::function>(e)) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (f == "log") arg = e.op(0);
  } else if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1)) &&
             !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
    arg = e.op(0);
    root = true;
  }
  if (arg.nops() > 0 || is_a<GiNaC::symbol>(arg))
    if (arg.info(GiNaC::info_flags::negative))
      fail(std::string(root ? "a root" : "a logarithm") + " of '" + text_of(arg) +
           "', which is negative for all values of the parameters (they are positive), is not "
           "real");
  for (size_t i = 0; i < e.nops(); ++i) check_values(e.op(i), fail);
}

}  // namespace

GiNaC::ex parse_expression(const Expr& e, const GiNaC::symtab& table, const std::string& field) {
  const std::string& text = e.text;
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError(e.loc, "field '" + field + "' is empty; write a number or an expression");
  const std::string quoted =
      "field '" + field + "' = '" + (text.size() > 80 ? text.substr(0, 77) + "..." : text) + "': ";
  GiNaC::ex value;
  try {
    value = parse::read_expression(text, table);
  } catch (const parse::ReadError& err) {
    using K = parse::ReadError::Kind;
    switch (err.kind) {
      case K::UnknownName:
        throw InputError(e.loc, "field '" + field + "': '" + err.name +
                                    "' is not a declared parameter; add it under 'parameters:' "
                                    "(e.g. '" + err.name + ": symbolic') or fix the spelling");
      case K::Syntax:
        throw InputError(e.loc, "field '" + field + "': cannot parse expression '" + text +
                                    "' (" + err.what() +
                                    "); use numbers, declared parameters, + - * / ^ ( ), pi, "
                                    "sin, cos, sqrt");
      case K::DivisionByZero:
        throw InputError(e.loc, quoted + err.what() + "; change the divisor");
      case K::Limit:
        throw InputError(e.loc, quoted + err.what());
      case K::Undefined:
        throw InputError(e.loc, quoted + err.what() + "; change the argument");
    }
  }
  if (!value.info(GiNaC::info_flags::real) && value.has(GiNaC::I))
    throw InputError(e.loc, "field '" + field + "' = '" + text + "' is not real");
  // Numeric parameters are substituted: p2: sin(p1), p3: sin(p2), ... nest without a bound.
  if (deeper_than(value, 2 * limits::kExpressionDepth))
    throw InputError(e.loc, quoted + "with the parameters' values it is nested more than " +
                                std::to_string(2 * limits::kExpressionDepth) +
                                " levels deep, the limit; make some of the parameters symbolic");
  check_values(value, [&](const std::string& what) {
    throw InputError(e.loc, quoted + what + "; change the expression");
  });
  const double terms = parse::expanded_terms_bound(value);
  if (terms > limits::kExpandedTerms)
    throw InputError(e.loc, quoted + "multiplied out it has up to " + fmt_count(terms) +
                                " terms, more than the limit of " +
                                fmt_count(limits::kExpandedTerms) +
                                "; write it with fewer or smaller powers of sums");
  return value;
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
