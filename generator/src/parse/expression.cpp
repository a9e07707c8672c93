// The expression reader of model fields (parse/expression.hpp): a recursive-descent parser that
// builds GiNaC expressions and checks the limits of symdyn/limits.hpp as it goes, so that no input
// can make it (or a later stage) recurse without bound, build a huge number or expand forever.

#include "expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <vector>

#include "symdyn/limits.hpp"

namespace symdyn::parse {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

using Kind = ReadError::Kind;

// Bits of a number's numerator and denominator, the larger of the two (0 for zero).
long number_bits(const numeric& n) {
  if (!n.is_rational()) return 0;  // a float: never made by the reader
  const numeric a = GiNaC::abs(n.numer()), b = n.denom();
  const long na = a.is_zero() ? 0 : a.int_length(), nb = b.int_length();
  return std::max(na, nb);
}

// Every number in `e` is within kNumberBits.
void check_numbers(const ex& e, const std::string& where) {
  if (is_a<numeric>(e)) {
    if (number_bits(ex_to<numeric>(e)) > limits::kNumberBits)
      throw ReadError(Kind::Limit, "the number in '" + where + "' has more than " +
                                       std::to_string(limits::kNumberBits) +
                                       " bits (about 1e1233), the limit; use smaller numbers");
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) check_numbers(e.op(i), where);
}

class Reader {
 public:
  Reader(const std::string& text, const GiNaC::symtab& table) : s_(text), table_(table) {}

  ex read() {
    if (s_.size() > limits::kExpressionLength)
      throw ReadError(Kind::Limit, "the expression has " + std::to_string(s_.size()) +
                                       " characters, more than the limit of " +
                                       std::to_string(limits::kExpressionLength) +
                                       "; use named parameters for repeated parts");
    ex e = sum();
    skip_space();
    if (i_ != s_.size()) syntax("unexpected '" + std::string(1, s_[i_]) + "'");
    return e;
  }

 private:
  const std::string& s_;
  const GiNaC::symtab& table_;
  size_t i_ = 0;
  int depth_ = 0;

  struct Deeper {
    explicit Deeper(Reader& r) : r_(r) {
      if (++r_.depth_ > limits::kExpressionDepth)
        throw ReadError(Kind::Limit, "the expression is nested more than " +
                                         std::to_string(limits::kExpressionDepth) +
                                         " levels deep (parentheses, function calls, signs and "
                                         "powers), the limit; simplify it or split it into "
                                         "parameters");
    }
    ~Deeper() { --r_.depth_; }
    Reader& r_;
  };

  [[noreturn]] void syntax(const std::string& what) const {
    throw ReadError(Kind::Syntax, what + " at character " + std::to_string(i_ + 1));
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool accept(char ch) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == ch) {
      ++i_;
      return true;
    }
    return false;
  }
  std::string text_from(size_t start) const { return s_.substr(start, i_ - start); }

  // GiNaC evaluates as it builds: a pole (tan(pi/2)), log(0) or 0^-1 throws.
  template <class F>
  ex evaluate(size_t start, F&& f) {
    ex r;
    try {
      r = f();
    } catch (const ReadError&) {
      throw;
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const std::string part = text_from(start);
      if (what.find("division by zero") != std::string::npos)
        throw ReadError(Kind::DivisionByZero, "division by zero in '" + part + "'");
      throw ReadError(Kind::Undefined, "'" + part + "' is undefined (" + what + ")");
    }
    check_numbers(r, text_from(start));
    return r;
  }

  ex sum() {
    const size_t start = i_;
    ex acc = product();
    for (;;) {
      if (accept('+')) {
        const ex rhs = product();
        acc = evaluate(start, [&] { return acc + rhs; });
      } else if (accept('-')) {
        const ex rhs = product();
        acc = evaluate(start, [&] { return acc - rhs; });
      } else {
        return acc;
      }
    }
  }

  ex product() {
    const size_t start = i_;
    ex acc = unary();
    for (;;) {
      if (accept('*')) {
        const ex rhs = unary();
        acc = evaluate(start, [&] { return acc * rhs; });
      } else if (accept('/')) {
        skip_space();
        const size_t at = i_;
        const ex rhs = unary();
        if (is_zero(rhs)) {
          const std::string divisor = text_from(at);
          throw ReadError(Kind::DivisionByZero,
                          "division by zero in '" + text_from(start) + "'" +
                              (divisor == "0" ? "" : " ('" + divisor + "' is 0)"));
        }
        acc = evaluate(start, [&] { return acc / rhs; });
      } else {
        return acc;
      }
    }
  }

  // Exactly zero, also when it takes expanding to see it ((l1 + 1)^2 - l1^2 - 2 l1 - 1).
  bool is_zero(const ex& e) const {
    if (e.is_zero()) return true;
    if (is_a<numeric>(e) || expanded_terms_bound(e) > limits::kExpandedTerms) return false;
    return e.expand().is_zero();
  }

  ex unary() {
    const size_t start = (skip_space(), i_);
    if (accept('-')) {
      const Deeper d(*this);
      const ex v = unary();
      return evaluate(start, [&] { return -v; });
    }
    if (accept('+')) {
      const Deeper d(*this);
      return unary();
    }
    return power();
  }

  ex power() {
    skip_space();
    const size_t start = i_;
    const ex base = primary();
    if (!accept('^')) return base;
    const Deeper d(*this);
    const ex exponent = unary();  // right-associative: a^b^c = a^(b^c); 2^-3
    check_exponent(base, exponent, start);
    // 0^-1 and 0^0 are caught here, not by power::eval: GiNaC leaks the power object it has
    // just allocated when its eval throws (LeakSanitizer, issue 14).
    if (base.is_zero() && is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_real() &&
        !ex_to<numeric>(exponent).is_positive()) {
      if (exponent.is_zero())
        throw ReadError(Kind::Undefined, "'" + text_from(start) + "' is undefined (0^0)");
      throw ReadError(Kind::DivisionByZero, "division by zero in '" + text_from(start) + "'");
    }
    return evaluate(start, [&] { return GiNaC::pow(base, exponent); });
  }

  void check_exponent(const ex& base, const ex& exponent, size_t start) const {
    if (!is_a<numeric>(exponent)) return;  // x^l1: a function of the parameters
    const numeric& n = ex_to<numeric>(exponent);
    if (!n.is_rational()) return;
    const std::string part = text_from(start);
    if (is_a<numeric>(base) && n.is_integer()) {
      const long bits = number_bits(ex_to<numeric>(base));
      if (bits > 1 && GiNaC::abs(n) > numeric(limits::kNumberBits) / numeric(bits - 1))
        throw ReadError(Kind::Limit, "'" + part + "' is a number of more than " +
                                         std::to_string(limits::kNumberBits) +
                                         " bits (about 1e1233), the limit; use a smaller "
                                         "exponent");
      return;
    }
    const numeric lim(limits::kExponent);
    if (GiNaC::abs(n.numer()) > lim || n.denom() > lim)
      throw ReadError(Kind::Limit, "the exponent in '" + part + "' is " +
                                       (n.is_integer() ? "larger" : "a fraction with terms larger") +
                                       " than " + std::to_string(limits::kExponent) +
                                       ", the limit; use an exponent of at most " +
                                       std::to_string(limits::kExponent) +
                                       " (or a parameter for the power)");
  }

  ex primary() {
    skip_space();
    if (i_ >= s_.size()) syntax("expected a number, a name or '(' but the expression ends");
    const char ch = s_[i_];
    if (ch == '(') {
      const Deeper d(*this);
      ++i_;
      const ex e = sum();
      if (!accept(')')) syntax("expected ')'");
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(ch)) ||
        (ch == '.' && i_ + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_ + 1]))))
      return number();
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') return name();
    syntax("expected a number, a name or '(' but found '" + std::string(1, ch) + "'");
  }

  // 12, 1.5, .25, 3e-4, 2.5E+3: exact.
  ex number() {
    const size_t start = i_;
    std::string digits;
    long exp10 = 0;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) digits += s_[i_++];
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
        digits += s_[i_++];
        --exp10;
      }
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      size_t j = i_ + 1;
      int sign = 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) sign = s_[j++] == '-' ? -1 : 1;
      std::string e;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) e += s_[j++];
      if (!e.empty()) {
        if (e.size() > 4 || std::stol(e) > 400)
          throw ReadError(Kind::Limit, "the number '" + s_.substr(start, j - start) +
                                           "' is out of the range of double (1e-301 to 1e301 "
                                           "in magnitude, or 0); write a number in that range");
        exp10 += sign * std::stol(e);
        i_ = j;
      }
    }
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    if (digits.size() > 1300)
      throw ReadError(Kind::Limit, "the number at character " + std::to_string(start + 1) +
                                       " has more than 1300 digits; use fewer");
    if (digits.empty()) return 0;
    const numeric mant(digits.c_str());
    const numeric scale = GiNaC::pow(numeric(10), numeric(std::labs(exp10)));
    const ex value = exp10 >= 0 ? mant * scale : mant / scale;
    check_numbers(value, s_.substr(start, i_ - start));
    return value;
  }

  ex name() {
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
    const std::string id = s_.substr(start, i_ - start);
    skip_space();
    if (i_ < s_.size() && s_[i_] == '(') return call(id, start);
    if (id == "pi") return GiNaC::Pi;
    auto it = table_.find(id);
    if (it == table_.end())
      throw ReadError(Kind::UnknownName, "'" + id + "' is not a declared parameter", id);
    return it->second;
  }

  ex call(const std::string& f, size_t start) {
    static const char* const one[] = {"sin",  "cos", "tan", "asin", "acos",
                                      "atan", "sqrt", "exp", "log",  "abs"};
    const bool unary_fn = std::find_if(std::begin(one), std::end(one), [&](const char* n) {
                            return f == n;
                          }) != std::end(one);
    if (!unary_fn && f != "atan2")
      throw ReadError(Kind::Syntax, "'" + f + "' is not a function; the functions are sin, cos, "
                                    "tan, asin, acos, atan, atan2, sqrt, exp, log and abs");
    const Deeper d(*this);
    ++i_;  // '('
    std::vector<ex> args{sum()};
    while (accept(',')) args.push_back(sum());
    if (!accept(')')) syntax("expected ')' or ','");
    const size_t want = unary_fn ? 1 : 2;
    if (args.size() != want)
      throw ReadError(Kind::Syntax, "'" + f + "' takes " + std::to_string(want) + " argument" +
                                        (want == 1 ? "" : "s") + ", not " +
                                        std::to_string(args.size()));
    return evaluate(start, [&]() -> ex {
      const ex& x = args[0];
      if (f == "sin") return GiNaC::sin(x);
      if (f == "cos") return GiNaC::cos(x);
      if (f == "tan") return GiNaC::tan(x);
      if (f == "asin") return GiNaC::asin(x);
      if (f == "acos") return GiNaC::acos(x);
      if (f == "atan") return GiNaC::atan(x);
      if (f == "sqrt") return GiNaC::sqrt(x);
      if (f == "exp") return GiNaC::exp(x);
      if (f == "log") return GiNaC::log(x);
      if (f == "abs") return GiNaC::abs(x);
      return GiNaC::atan2(x, args[1]);
    });
  }
};

// Terms of e.expand() (an upper bound), and the largest such count over the subexpressions.
double bound(const ex& e, double& worst) {
  double t = 1;
  if (is_a<GiNaC::add>(e)) {
    t = 0;
    for (size_t i = 0; i < e.nops(); ++i) t += bound(e.op(i), worst);
  } else if (is_a<GiNaC::mul>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) t *= bound(e.op(i), worst);
  } else if (is_a<GiNaC::power>(e)) {
    const double b = bound(e.op(0), worst);
    bound(e.op(1), worst);
    const ex x = e.op(1);
    if (b > 1 && is_a<numeric>(x) && ex_to<numeric>(x).is_pos_integer()) {
      // monomials of degree n in b terms: C(b + n - 1, n)
      const double n = ex_to<numeric>(x).to_double();
      t = std::exp(std::lgamma(b + n) - std::lgamma(n + 1) - std::lgamma(b));
    }
  } else {
    for (size_t i = 0; i < e.nops(); ++i) bound(e.op(i), worst);
  }
  if (!(t < 1e300)) t = 1e300;
  worst = std::max(worst, t);
  return t;
}

}  // namespace

ex read_expression(const std::string& text, const GiNaC::symtab& table) {
  return Reader(text, table).read();
}

double expanded_terms_bound(const ex& e) {
  double worst = 0;
  bound(e, worst);
  return worst;
}

}  // namespace symdyn::parse
