// Self-verification of the generated programs (see verify.hpp): a register machine for the
// programs' GiNaC statements, run in long double (and in dual numbers for dM/dt), against the
// runtime reference Newton-Euler on the model's tree.

#include "symdyn/verify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <map>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "symdyn/runtime/newton_euler.hpp"

namespace symdyn {

using GiNaC::ex;

namespace {

using LD = long double;

constexpr LD kPiL = 3.141592653589793238462643383279502884L;
// A direct comparison fails above this relative error. Long double carries 64 bits (5e-20 per
// operation), so this leaves room for cancellation by a factor of 10^9 while a wrong term, even
// one small against the others, is far above it.
constexpr LD kTolerance = 1e-10L;
// forward_dynamics solves with M: its error may grow with the condition number of M.
constexpr LD kSolveTolerancePerCondition = 1e-16L;
// M counts as singular (a massless chain) when an LDL^T pivot is below this fraction of the
// largest diagonal entry.
constexpr LD kSingularPivot = 1e-12L;

// ---------------------------------------------------------------------------------------------
// Dual numbers: a value and its derivative along one direction (here d/dt along qd).

struct Dual {
  LD v = 0, d = 0;
  Dual() = default;
  Dual(LD x) : v(x) {}  // NOLINT: constants of the iteration (S(0), S(2))
  Dual(LD x, LD y) : v(x), d(y) {}
};
Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Dual operator/(const Dual& a, const Dual& b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
Dual cos(const Dual& a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
Dual sin(const Dual& a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
Dual tan(const Dual& a) {
  const LD t = std::tan(a.v);
  return {t, (1 + t * t) * a.d};
}
Dual exp(const Dual& a) {
  const LD e = std::exp(a.v);
  return {e, e * a.d};
}
Dual log(const Dual& a) { return {std::log(a.v), a.d / a.v}; }
Dual sqrt(const Dual& a) {
  const LD r = std::sqrt(a.v);
  return {r, a.d / (2 * r)};
}
Dual abs(const Dual& a) { return a.v < 0 ? -a : a; }
Dual pow(const Dual& a, const Dual& b) {  // a > 0
  const LD p = std::pow(a.v, b.v);
  return {p, p * (b.d * std::log(a.v) + b.v * a.d / a.v)};
}
Dual atan2(const Dual& y, const Dual& x) {
  const LD r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2};
}

// ---------------------------------------------------------------------------------------------
// The register machine.

enum class In { Q, Qd, Qdd, C, S, SumC, SumS, Tau, MEntry, Param };
using Catalog = std::map<std::string, std::pair<In, int>>;

enum class Op { Add, Mul, PowInt, Pow, Sqrt, InvSqrt, Sin, Cos, Tan, Exp, Log, Abs, Atan2 };

struct Instr {
  Op op;
  int dst;
  int first;   // into Code::operands
  int count;
  long n = 0;  // PowInt's exponent
};

struct Code {
  int registers = 0;
  std::vector<std::pair<int, LD>> constants;
  std::vector<std::pair<int, std::pair<In, int>>> inputs;
  std::vector<Instr> instrs;
  std::vector<int> operands;
  std::vector<int> outputs;
};

class CannotEvaluate : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

uint64_t mix(uint64_t h) {  // splitmix64's finalizer
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}
uint64_t hash_string(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ULL;
  return mix(h);
}
uint64_t hash_value(LD x) {
  if (x == 0) return mix(1);
  if (!std::isfinite(x)) return mix(std::isnan(x) ? 2 : x > 0 ? 3 : 4);
  int e = 0;
  const LD m = std::frexp(std::fabs(x), &e);  // [0.5, 1)
  const auto bits = static_cast<uint64_t>(std::ldexp(m, 64));
  return mix(bits ^ mix(static_cast<uint64_t>(e) * 2 + (x < 0 ? 1 : 0)));
}

// A GiNaC number in long double: rationals exactly rounded when numerator and denominator fit in
// 63 bits, otherwise to 62 significant bits; floats through double (the loaders make them at
// double precision).
LD to_ld(const GiNaC::numeric& x) {
  if (!x.is_real()) throw CannotEvaluate("a complex number");
  if (!x.is_rational()) return static_cast<LD>(x.to_double());
  const GiNaC::numeric p = x.numer(), q = x.denom();
  if (p.int_length() <= 63 && q.int_length() <= 63)
    return static_cast<LD>(p.to_long()) / static_cast<LD>(q.to_long());
  const GiNaC::numeric a = GiNaC::abs(p);
  const int k = 62 - (a.int_length() - q.int_length());  // a 2^k / q has 61..63 bits
  const GiNaC::numeric scaled = k >= 0 ? GiNaC::iquo(a * GiNaC::numeric(2).power(k), q)
                                       : GiNaC::iquo(a, q * GiNaC::numeric(2).power(-k));
  if (scaled.int_length() > 63) throw CannotEvaluate("a number out of range");
  const LD v = std::ldexp(static_cast<LD>(scaled.to_long()), -k);
  return p.is_negative() ? -v : v;
}

class Compiler {
 public:
  explicit Compiler(const Catalog& catalog) : catalog_(catalog) {}

  void assign(const std::string& name, const ex& rhs) { env_[name] = compile(rhs); }
  void output(const ex& e) { code_.outputs.push_back(compile(e).reg); }
  Code take() { return std::move(code_); }

 private:
  struct Node {
    int reg;
    uint64_t hash;
  };

  int fresh() { return code_.registers++; }
  Node constant(LD v) {
    const int r = fresh();
    code_.constants.emplace_back(r, v);
    return {r, hash_value(v)};
  }
  Node emit(Op op, const std::vector<int>& args, uint64_t hash, long n = 0) {
    Instr ins{op, fresh(), static_cast<int>(code_.operands.size()), static_cast<int>(args.size()), n};
    code_.operands.insert(code_.operands.end(), args.begin(), args.end());
    code_.instrs.push_back(ins);
    return {ins.dst, hash};
  }
  // Sums and products in the order of their operands' structural hashes (names and values, not
  // addresses), so that the rounding is the same on every run.
  Node nary(Op op, const ex& e) {
    std::vector<Node> kids;
    kids.reserve(e.nops());
    for (size_t i = 0; i < e.nops(); ++i) kids.push_back(compile(e.op(i)));
    std::stable_sort(kids.begin(), kids.end(),
                     [](const Node& a, const Node& b) { return a.hash < b.hash; });
    uint64_t h = mix(op == Op::Add ? 11 : 13);
    std::vector<int> args;
    for (const Node& k : kids) {
      h = mix(h * 31 + k.hash);
      args.push_back(k.reg);
    }
    return emit(op, args, h);
  }

  Node compile(const ex& e) {
    using GiNaC::is_a;
    if (isa<GiNaC::numeric>(e)) return constant(to_ld(GiNaC::ex_to<GiNaC::numeric>(e)));
    if (isa<GiNaC::symbol>(e)) {
      const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
      if (auto it = env_.find(name); it != env_.end()) return it->second;
      const auto in = catalog_.find(name);
      if (in == catalog_.end()) throw CannotEvaluate("the symbol '" + name + "'");
      const Node node{fresh(), hash_string(name)};
      code_.inputs.emplace_back(node.reg, in->second);
      env_[name] = node;
      return node;
    }
    if (isa<GiNaC::add>(e)) return nary(Op::Add, e);
    if (isa<GiNaC::mul>(e)) return nary(Op::Mul, e);
    if (isa<GiNaC::power>(e)) {
      const Node base = compile(e.op(0));
      const ex x = e.op(1);
      if (isa<GiNaC::numeric>(x)) {
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(x);
        if (n.is_integer() && n.int_length() < 31)
          return emit(Op::PowInt, {base.reg}, mix(base.hash * 37 + static_cast<uint64_t>(n.to_long())),
                      n.to_long());
        if (n == GiNaC::numeric(1, 2)) return emit(Op::Sqrt, {base.reg}, mix(base.hash * 41 + 1));
        if (n == GiNaC::numeric(-1, 2)) return emit(Op::InvSqrt, {base.reg}, mix(base.hash * 41 + 2));
      }
      const Node exponent = compile(x);
      return emit(Op::Pow, {base.reg, exponent.reg}, mix(mix(base.hash * 43) + exponent.hash));
    }
    if (isa<GiNaC::constant>(e)) {
      if (e.is_equal(GiNaC::Pi)) return constant(kPiL);
      const ex v = GiNaC::evalf(e);
      if (!isa<GiNaC::numeric>(v)) throw CannotEvaluate("a constant without a value");
      return constant(to_ld(GiNaC::ex_to<GiNaC::numeric>(v)));
    }
    if (isa<GiNaC::function>(e)) {
      static const std::map<std::string, Op> functions = {
          {"sin", Op::Sin}, {"cos", Op::Cos}, {"tan", Op::Tan},  {"exp", Op::Exp},
          {"log", Op::Log}, {"abs", Op::Abs}, {"atan2", Op::Atan2}};
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      const auto it = functions.find(name);
      if (it == functions.end() || e.nops() != (it->second == Op::Atan2 ? 2u : 1u))
        throw CannotEvaluate("the function '" + name + "'");
      std::vector<int> args;
      uint64_t h = hash_string(name);
      for (size_t i = 0; i < e.nops(); ++i) {
        const Node k = compile(e.op(i));
        args.push_back(k.reg);
        h = mix(h * 47 + k.hash);
      }
      return emit(it->second, args, h);
    }
    throw CannotEvaluate("an expression of type " + std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()));
  }

  const Catalog& catalog_;
  std::map<std::string, Node> env_;
  Code code_;
};

template <class T>
struct InputValues {
  std::vector<T> q, qd, qdd, c, s, csum, ssum, tau, m, params;
  const T& get(In kind, int i) const {
    switch (kind) {
      case In::Q: return q[i];
      case In::Qd: return qd[i];
      case In::Qdd: return qdd[i];
      case In::C: return c[i];
      case In::S: return s[i];
      case In::SumC: return csum[i];
      case In::SumS: return ssum[i];
      case In::Tau: return tau[i];
      case In::MEntry: return m[i];
      case In::Param: break;
    }
    return params[i];
  }
};

template <class T>
T power_int(T x, long n) {
  const bool invert = n < 0;
  unsigned long k = invert ? static_cast<unsigned long>(-n) : static_cast<unsigned long>(n);
  T result(1);
  while (k) {
    if (k & 1u) result = result * x;
    k >>= 1;
    if (k) x = x * x;
  }
  return invert ? T(1) / result : result;
}

template <class T>
std::vector<T> run(const Code& code, const InputValues<T>& in) {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::log;
  using std::pow;
  using std::sin;
  using std::sqrt;
  using std::tan;
  std::vector<T> r(static_cast<size_t>(code.registers));
  for (const auto& [reg, v] : code.constants) r[reg] = T(v);
  for (const auto& [reg, what] : code.inputs) r[reg] = in.get(what.first, what.second);
  for (const Instr& ins : code.instrs) {
    const int* a = code.operands.data() + ins.first;
    T& out = r[ins.dst];
    switch (ins.op) {
      case Op::Add: {
        T acc = r[a[0]];
        for (int k = 1; k < ins.count; ++k) acc = acc + r[a[k]];
        out = acc;
        break;
      }
      case Op::Mul: {
        T acc = r[a[0]];
        for (int k = 1; k < ins.count; ++k) acc = acc * r[a[k]];
        out = acc;
        break;
      }
      case Op::PowInt: out = power_int(r[a[0]], ins.n); break;
      case Op::Pow: out = pow(r[a[0]], r[a[1]]); break;
      case Op::Sqrt: out = sqrt(r[a[0]]); break;
      case Op::InvSqrt: out = T(1) / sqrt(r[a[0]]); break;
      case Op::Sin: out = sin(r[a[0]]); break;
      case Op::Cos: out = cos(r[a[0]]); break;
      case Op::Tan: out = tan(r[a[0]]); break;
      case Op::Exp: out = exp(r[a[0]]); break;
      case Op::Log: out = log(r[a[0]]); break;
      case Op::Abs: out = abs(r[a[0]]); break;
      case Op::Atan2: out = atan2(r[a[0]], r[a[1]]); break;
    }
  }
  std::vector<T> out;
  out.reserve(code.outputs.size());
  for (int reg : code.outputs) out.push_back(r[reg]);
  return out;
}

// ---------------------------------------------------------------------------------------------
// The reference: the tree in long double (and in dual numbers).

template <class To, class From, class F>
rt::Tree<To> convert_tree(const rt::Tree<From>& t, F&& f) {
  rt::Tree<To> out;
  out.has_armature = t.has_armature;
  out.has_friction = t.has_friction;
  for (int k = 0; k < 3; ++k) out.gravity[k] = f(t.gravity[k]);
  for (const auto& b : t.bodies) {
    rt::Body<To> c;
    c.name = b.name;
    c.parent = b.parent;
    c.kind = b.kind;
    for (int k = 0; k < 9; ++k) {
      c.R0[k] = f(b.R0[k]);
      c.inertia[k] = f(b.inertia[k]);
      c.J[k] = f(b.J[k]);
    }
    for (int k = 0; k < 3; ++k) {
      c.p0[k] = f(b.p0[k]);
      c.axis[k] = f(b.axis[k]);
      c.com[k] = f(b.com[k]);
      c.h[k] = f(b.h[k]);
    }
    c.offset = f(b.offset);
    c.mass = f(b.mass);
    c.has_moments = b.has_moments;
    c.armature = f(b.armature);
    c.viscous = f(b.viscous);
    c.coulomb_pos = f(b.coulomb_pos);
    c.coulomb_neg = f(b.coulomb_neg);
    out.bodies.push_back(std::move(c));
  }
  return out;
}

struct State {
  std::vector<LD> q, qd, qdd;
};

// splitmix64: the same numbers on every machine (std::uniform_real_distribution is not).
class Random {
 public:
  explicit Random(uint64_t seed) : x_(seed) {}
  LD uniform(LD lo, LD hi) {
    x_ += 0x9e3779b97f4a7c15ULL;
    const uint64_t bits = mix(x_) >> 11;
    return lo + (hi - lo) * std::ldexp(static_cast<LD>(bits), -53);
  }

 private:
  uint64_t x_;
};

LD max_abs(const std::vector<LD>& v) {
  LD m = 0;
  for (LD x : v) m = std::max(m, std::fabs(x));
  return m;
}

// LDL^T of the n x n row-major `M`; the pivots, or an empty vector when one is not finite.
std::vector<LD> ldlt(std::vector<LD> M, int n, std::vector<LD>* inverse = nullptr) {
  std::vector<LD> D(n), L(static_cast<size_t>(n) * n, 0);
  for (int j = 0; j < n; ++j) {
    LD d = M[j * n + j];
    for (int k = 0; k < j; ++k) d -= L[j * n + k] * L[j * n + k] * D[k];
    D[j] = d;
    if (!std::isfinite(d) || d == 0) return {};
    L[j * n + j] = 1;
    for (int i = j + 1; i < n; ++i) {
      LD l = M[i * n + j];
      for (int k = 0; k < j; ++k) l -= L[i * n + k] * L[j * n + k] * D[k];
      L[i * n + j] = l / d;
    }
  }
  if (inverse) {
    inverse->assign(static_cast<size_t>(n) * n, 0);
    for (int c = 0; c < n; ++c) {
      std::vector<LD> y(n);
      for (int i = 0; i < n; ++i) {
        LD v = i == c ? 1 : 0;
        for (int k = 0; k < i; ++k) v -= L[i * n + k] * y[k];
        y[i] = v;
      }
      for (int i = n - 1; i >= 0; --i) {
        LD v = y[i] / D[i];
        for (int k = i + 1; k < n; ++k) v -= L[k * n + i] * (*inverse)[k * n + c];
        (*inverse)[i * n + c] = v;
      }
    }
  }
  return D;
}

LD inf_norm(const std::vector<LD>& M, int n) {
  LD best = 0;
  for (int i = 0; i < n; ++i) {
    LD row = 0;
    for (int j = 0; j < n; ++j) row += std::fabs(M[i * n + j]);
    best = std::max(best, row);
  }
  return best;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

class Verifier {
 public:
  Verifier(const GeneratedModel& g, const SymbolTable& sym, const SymTree& tree,
           const VerifyOptions& options)
      : g_(g), n_(g.dof), options_(options) {
    // The values of the symbolic parameters: fixed dyadic numbers in [0.5, 1.5). A model may be
    // real only for some values (a: sqrt(l1 - l2) needs l1 >= l2): up to four fixed sets are
    // tried, scattered, decreasing and increasing in declaration order, until every value of
    // the tree is finite.
    Catalog params;
    const auto& names = g.parameters;  // the model's, and generate --identify's
    const size_t K = names.size();
    for (size_t k = 0; k < K; ++k) params[names[k]] = {In::Param, static_cast<int>(k)};
    bool finite = false;
    for (int attempt = 0; attempt < (K == 0 ? 1 : 4) && !finite; ++attempt) {
      params_.clear();
      for (size_t k = 0; k < K; ++k) {
        const size_t j = attempt == 3 ? K - 1 - k : k;
        params_.push_back(attempt == 1   ? 1.5L - static_cast<LD>(k) / static_cast<LD>(K)
                          : attempt == 2 ? 0.5L + static_cast<LD>(k + 1) / static_cast<LD>(K)
                                         : 0.5L + static_cast<LD>((j * 37 + 11) % 64) / 64);
      }
      InputValues<LD> only_params;
      only_params.params = params_;
      finite = true;
      auto value_of = [&](const ex& e) -> LD {
        if (isa<GiNaC::numeric>(e)) return to_ld(GiNaC::ex_to<GiNaC::numeric>(e));
        Compiler c(params);
        c.output(e);
        const LD v = run(c.take(), only_params)[0];
        finite = finite && std::isfinite(v);
        return v;
      };
      tree_ = convert_tree<LD>(tree, value_of);
    }
    if (!finite)
      throw CannotEvaluate(
          "a value that is not a real number at each set of parameter values tried (for "
          "example sqrt(l1 - l2) with l1 < l2)");
    dual_tree_ = convert_tree<Dual>(tree_, [](LD x) { return Dual(x); });
    // The symbols a program may read.
    for (int i = 0; i < n_; ++i) {
      catalog_[sym.q(i).get_name()] = {In::Q, i};
      catalog_[sym.qd(i).get_name()] = {In::Qd, i};
      catalog_[sym.qdd(i).get_name()] = {In::Qdd, i};
      catalog_[sym.c(i).get_name()] = {In::C, i};
      catalog_[sym.s(i).get_name()] = {In::S, i};
      catalog_["tau" + std::to_string(i + 1)] = {In::Tau, i};
      for (int j = 0; j <= i; ++j)  // forward_dynamics_derivatives reads M's lower triangle
        catalog_[fmt::format("M__{}_{}", i, j)] = {In::MEntry, i * n_ + j};
      if (g.sums.top[i] != i) {
        catalog_[GiNaC::ex_to<GiNaC::symbol>(g.sums.c[i]).get_name()] = {In::SumC, i};
        catalog_[GiNaC::ex_to<GiNaC::symbol>(g.sums.s[i]).get_name()] = {In::SumS, i};
      }
    }
    for (const auto& [name, what] : params) catalog_[name] = what;
    // The joints of each angle sum.
    sum_joints_.resize(n_);
    for (const auto& run : g.sums.joints) sum_joints_[run.back()] = run;
  }

  VerifyResult check() {
    VerifyResult& res = result_;
    static const std::set<std::string> checked = {
        "inverse_dynamics", "mass_matrix",    "gravity",           "coriolis_centrifugal",
        "coriolis_matrix",  "craig_coriolis", "craig_centrifugal", "forward_dynamics",
        "inverse_dynamics_derivatives", "gravity_derivatives", "forward_dynamics_derivatives"};
    std::vector<std::string> others;
    for (const auto& f : g_.functions) {
      if (f.program.outputs.empty()) continue;  // friction, or craig_coriolis of one joint
      if (!checked.count(f.name)) {
        others.push_back(f.name);
        continue;
      }
      try {
        Compiler c(catalog_);
        for (const auto& a : f.program.body) c.assign(a.lhs.get_name(), a.rhs);
        for (const auto& o : f.program.outputs) c.output(o);
        codes_[f.name] = c.take();
        // Each form on vectors (f.program is the first's), lane by lane.
        for (size_t v = 1; v < f.lanes.size(); ++v) {
          Compiler lc(catalog_);
          for (const auto& a : f.lanes[v].lanes.body) lc.assign(a.lhs.get_name(), a.rhs);
          for (const auto& o : f.lanes[v].lanes.outputs) lc.output(o);
          variants_[f.name].push_back(lc.take());
        }
      } catch (const CannotEvaluate& e) {
        res.skipped.push_back(f.name + " is not checked: its program has " + e.what() +
                              ", which the verifier cannot evaluate");
      }
    }
    if (!others.empty()) res.skipped.push_back("not checked here: " + join(others, ", "));
    const auto states = make_states();
    // Is M safely positive definite at every state? (Not for a massless chain.)
    bool pd = true;
    for (const auto& s : states) {
      const auto M = reference_mass(s.q);
      const auto D = ldlt(M, n_);
      LD diag = 0;
      for (int i = 0; i < n_; ++i) diag = std::max(diag, std::fabs(M[i * n_ + i]));
      bool ok = !D.empty();
      for (LD d : D) ok = ok && d > kSingularPivot * diag;
      pd = pd && ok && n_ > 0;
    }
    pd_ = pd;
    for (size_t k = 0; k < states.size() && res.ok; ++k) check_state(states[k], static_cast<int>(k));
    describe();
    return res;
  }

 private:
  bool has(const std::string& f) const { return codes_.count(f) != 0; }

  std::vector<State> make_states() const {
    Random rng(0x73796d64796eULL);  // "symdyn"
    std::vector<State> out(static_cast<size_t>(options_.states));
    for (State& s : out) {
      for (int i = 0; i < n_; ++i) {
        const bool prismatic = tree_.bodies[i].kind == rt::JointKind::Prismatic;
        s.q.push_back(prismatic ? rng.uniform(0.1L, 1.0L) : rng.uniform(-kPiL, kPiL));
        s.qd.push_back(rng.uniform(-2, 2));
        s.qdd.push_back(rng.uniform(-3, 3));
      }
    }
    return out;
  }

  // The reference's form: Craig's, about the centres of mass, or the first-moments form when
  // a body's inertial parameters are only moments about its origin (has_moments, as
  // identify::standard_tree makes them for generate --identify).
  rt::NewtonEulerOptions options() const {
    rt::NewtonEulerOptions opt;
    for (const auto& b : tree_.bodies) opt.first_moments = opt.first_moments || b.has_moments;
    return opt;
  }
  // The reference Newton-Euler in long double (armature included, friction not).
  std::vector<LD> rnea(const std::vector<LD>& q, const std::vector<LD>& qd,
                       const std::vector<LD>& qdd, bool gravity) const {
    std::vector<LD> tau(n_);
    rt::NewtonEulerOptions opt = options();
    opt.gravity = gravity;
    rt::rnea(tree_, q.data(), qd.data(), qdd.data(), tau.data(), opt);
    return tau;
  }
  std::vector<LD> unit(int j) const {
    std::vector<LD> v(n_, 0);
    v[j] = 1;
    return v;
  }
  std::vector<LD> reference_mass(const std::vector<LD>& q) const {  // row-major, by columns
    std::vector<LD> M(static_cast<size_t>(n_) * n_);
    const std::vector<LD> zero(n_, 0);
    for (int j = 0; j < n_; ++j) {
      const auto col = rnea(q, zero, unit(j), false);
      for (int i = 0; i < n_; ++i) M[i * n_ + j] = col[i];
    }
    return M;
  }
  // dM/dt along qd, exactly, by dual numbers through the reference.
  std::vector<LD> reference_mass_dot(const State& s) const {
    std::vector<Dual> q(n_), zero(n_, Dual(0)), tau(n_);
    for (int i = 0; i < n_; ++i) q[i] = Dual(s.q[i], s.qd[i]);
    std::vector<LD> Mdot(static_cast<size_t>(n_) * n_);
    rt::NewtonEulerOptions opt = options();
    opt.gravity = false;
    for (int j = 0; j < n_; ++j) {
      std::vector<Dual> e(n_, Dual(0));
      e[j] = Dual(1);
      rt::rnea(dual_tree_, q.data(), zero.data(), e.data(), tau.data(), opt);
      for (int i = 0; i < n_; ++i) Mdot[i * n_ + j] = tau[i].d;
    }
    return Mdot;
  }
  std::vector<LD> friction(const std::vector<LD>& qd) const {
    std::vector<LD> f(n_);
    rt::joint_friction(tree_, qd.data(), f.data());
    return f;
  }

  // The joint angles theta_i = offset_i + q_i and their rates.
  LD angle(const State& s, int i) const { return tree_.bodies[i].offset + s.q[i]; }

  template <class T>
  InputValues<T> inputs(const State& s, const std::vector<LD>& tau, bool derivative) const {
    InputValues<T> in;
    auto make = [&](LD v, LD d) {
      if constexpr (std::is_same_v<T, Dual>) return Dual(v, derivative ? d : 0);
      else return v;
    };
    in.q.resize(n_);
    in.qd.resize(n_);
    in.qdd.resize(n_);
    in.c.resize(n_);
    in.s.resize(n_);
    in.csum.resize(n_);
    in.ssum.resize(n_);
    in.tau.resize(n_);
    for (int i = 0; i < n_; ++i) {
      in.q[i] = make(s.q[i], s.qd[i]);
      in.qd[i] = make(s.qd[i], 0);   // qd and qdd are held fixed along the derivative
      in.qdd[i] = make(s.qdd[i], 0);
      in.tau[i] = make(tau.empty() ? 0 : tau[i], 0);
      if (tree_.bodies[i].kind == rt::JointKind::Revolute) {
        const LD th = angle(s, i);
        in.c[i] = make(std::cos(th), -std::sin(th) * s.qd[i]);
        in.s[i] = make(std::sin(th), std::cos(th) * s.qd[i]);
      } else {  // the generated code's State has c = 1, s = 0 for a prismatic joint
        in.c[i] = make(1, 0);
        in.s[i] = make(0, 0);
      }
      if (!sum_joints_[i].empty()) {
        LD th = 0, rate = 0;
        for (int k : sum_joints_[i]) {
          th += angle(s, k);
          rate += s.qd[k];
        }
        in.csum[i] = make(std::cos(th), -std::sin(th) * rate);
        in.ssum[i] = make(std::sin(th), std::cos(th) * rate);
      }
    }
    for (LD p : params_) in.params.push_back(make(p, 0));
    return in;
  }
  std::vector<LD> eval(const std::string& f, const State& s, const std::vector<LD>& tau = {},
                       const std::vector<LD>& M = {}) const {
    auto in = inputs<LD>(s, tau, false);
    in.m = M;
    return run(codes_.at(f), in);
  }
  // d tau_i / d x_j of the reference Newton-Euler by dual numbers, row-major, x = q (`rates`
  // false) or qd (true, with the viscous friction coefficients on the diagonal), at (q, qd, qdd)
  // (`moving`) or at (q, 0, 0).
  std::vector<LD> reference_jacobian(const State& s, bool rates, bool gravity, bool moving) const {
    std::vector<LD> J(static_cast<size_t>(n_) * n_);
    rt::NewtonEulerOptions opt = options();
    opt.gravity = gravity;
    std::vector<Dual> tau(n_);
    for (int j = 0; j < n_; ++j) {
      std::vector<Dual> q(n_), qd(n_), qdd(n_);
      for (int i = 0; i < n_; ++i) {
        q[i] = Dual(s.q[i], !rates && i == j ? 1 : 0);
        qd[i] = Dual(moving ? s.qd[i] : 0, rates && i == j ? 1 : 0);
        qdd[i] = Dual(moving ? s.qdd[i] : 0);
      }
      rt::rnea(dual_tree_, q.data(), qd.data(), qdd.data(), tau.data(), opt);
      for (int i = 0; i < n_; ++i) J[i * n_ + j] = tau[i].d;
    }
    if (rates)
      for (int i = 0; i < n_; ++i) J[i * n_ + i] += tree_.bodies[i].viscous;
    return J;
  }
  // The full M from the mass_matrix program's lower triangle.
  template <class T>
  std::vector<T> full_mass(const std::vector<T>& lower) const {
    std::vector<T> M(static_cast<size_t>(n_) * n_);
    size_t k = 0;
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j <= i; ++j) M[i * n_ + j] = M[j * n_ + i] = lower[k++];
    return M;
  }

  // Records the relative error of `got` against `want` (relative to the larger of |want| and
  // `scale`); false, with the failure recorded, above `tolerance`.
  bool compare(const std::string& what, const std::vector<LD>& got, const std::vector<LD>& want,
               LD scale, int state, LD tolerance = kTolerance) {
    if (got.size() != want.size()) {
      result_.ok = false;
      result_.failure = fmt::format("{}: {} values instead of {}", what, got.size(), want.size());
      return false;
    }
    LD diff = 0;
    bool finite = true;
    for (size_t i = 0; finite && i < got.size(); ++i) {
      finite = std::isfinite(got[i]);
      diff = std::max(diff, std::fabs(got[i] - want[i]));
    }
    const LD denom = std::max(max_abs(want), scale);
    const LD err = denom > 0 ? diff / denom : diff;
    if (finite && err <= tolerance) {
      result_.worst = std::max(result_.worst, static_cast<double>(err));
      return true;
    }
    result_.ok = false;
    result_.failure =
        finite ? fmt::format("{}: relative error {:.1e} (tolerance {:.0e})", what,
                             static_cast<double>(err), static_cast<double>(tolerance))
               : what + ": not a finite number";
    result_.failure += fmt::format(" at verification state {} of {}", state + 1, options_.states);
    return false;
  }

  void check_state(const State& s, int k) {
    const int n = n_;
    const std::vector<LD> zero(n, 0);
    const auto F = friction(s.qd);
    auto tau_ref = rnea(s.q, s.qd, s.qdd, true);
    for (int i = 0; i < n; ++i) tau_ref[i] += F[i];
    const auto M_ref = reference_mass(s.q);
    const auto G_ref = rnea(s.q, zero, zero, true);
    const auto V_ref = rnea(s.q, s.qd, zero, false);
    const LD Ms = max_abs(M_ref);
    const LD Ts = std::max({max_abs(tau_ref), max_abs(G_ref), max_abs(V_ref)});
    const LD qd_max = max_abs(s.qd);
    auto plus = [](std::vector<LD> a, const std::vector<LD>& b) {
      for (size_t i = 0; i < a.size(); ++i) a[i] += b[i];
      return a;
    };

    std::vector<LD> tau_p, M_p, G_p, V_p;
    if (has("inverse_dynamics")) {
      tau_p = plus(eval("inverse_dynamics", s), F);  // the epilogue adds F(qd)
      if (!compare("inverse_dynamics differs from the reference Newton-Euler", tau_p, tau_ref, Ts, k))
        return;
    }
    if (has("mass_matrix")) {
      M_p = full_mass(eval("mass_matrix", s));  // the epilogue mirrors the lower triangle
      if (!compare("mass_matrix differs from the reference Newton-Euler (or is not symmetric)",
                   M_p, M_ref, Ms, k))
        return;
      if (pd_) {
        const auto D = ldlt(M_p, n);
        bool ok = !D.empty();
        for (LD d : D) ok = ok && d > 0;
        if (!ok) {
          result_.ok = false;
          result_.failure = fmt::format(
              "mass_matrix is not positive definite at verification state {} of {}", k + 1,
              options_.states);
          return;
        }
      }
    }
    if (has("gravity")) {
      G_p = eval("gravity", s);
      if (!compare("gravity differs from the reference Newton-Euler", G_p, G_ref, Ts, k)) return;
    }
    if (has("coriolis_centrifugal")) {
      V_p = eval("coriolis_centrifugal", s);
      if (!compare("coriolis_centrifugal differs from the reference Newton-Euler", V_p, V_ref, Ts, k))
        return;
    }
    std::vector<std::vector<LD>> single;  // tau(q, e_j, 0) without gravity
    if (has("craig_centrifugal") || has("craig_coriolis"))
      for (int j = 0; j < n; ++j) single.push_back(rnea(s.q, unit(j), zero, false));
    if (has("craig_centrifugal")) {
      std::vector<LD> want(static_cast<size_t>(n) * n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) want[i * n + j] = single[j][i];
      if (!compare("craig_centrifugal differs from the reference Newton-Euler",
                   eval("craig_centrifugal", s), want, Ms, k))
        return;
    }
    if (has("craig_coriolis")) {
      const int cols = n * (n - 1) / 2;
      std::vector<LD> want(static_cast<size_t>(n) * cols);
      int c = 0;
      for (int j = 0; j < n; ++j)
        for (int l = j + 1; l < n; ++l, ++c) {
          auto both = unit(j);
          both[l] = 1;
          const auto t = rnea(s.q, both, zero, false);
          for (int i = 0; i < n; ++i) want[i * cols + c] = t[i] - single[j][i] - single[l][i];
        }
      if (!compare("craig_coriolis differs from the reference Newton-Euler",
                   eval("craig_coriolis", s), want, Ms, k))
        return;
    }
    if (has("coriolis_matrix")) {
      const auto C = eval("coriolis_matrix", s);
      std::vector<LD> Cqd(n, 0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Cqd[i] += C[i * n + j] * s.qd[j];
      if (!compare("coriolis_matrix: C(q, qd) qd differs from the reference V(q, qd)", Cqd, V_ref,
                   Ts, k))
        return;
      std::vector<LD> Mdot;
      if (has("mass_matrix")) {
        const auto lower = run(codes_.at("mass_matrix"), inputs<Dual>(s, {}, true));
        for (const Dual& d : full_mass(lower)) Mdot.push_back(d.d);
      } else {
        Mdot = reference_mass_dot(s);
      }
      // (Mdot - 2C) + (Mdot - 2C)^T = 0
      std::vector<LD> sym(static_cast<size_t>(n) * n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          sym[i * n + j] = (Mdot[i * n + j] - 2 * C[i * n + j]) + (Mdot[j * n + i] - 2 * C[j * n + i]);
      if (!compare("coriolis_matrix: dM/dt - 2 C is not skew-symmetric", sym, zero_matrix(),
                   std::max({Ms * qd_max, max_abs(Mdot), max_abs(C)}), k))
        return;
    }
    if (has("inverse_dynamics") && has("mass_matrix") && has("coriolis_centrifugal") &&
        has("gravity")) {
      std::vector<LD> sum(n);
      for (int i = 0; i < n; ++i) {
        LD v = V_p[i] + G_p[i] + F[i];
        for (int j = 0; j < n; ++j) v += M_p[i * n + j] * s.qdd[j];
        sum[i] = v;
      }
      if (!compare("inverse_dynamics differs from mass_matrix qdd + coriolis_centrifugal + gravity "
                   "+ friction",
                   sum, tau_p, Ts, k))
        return;
    }
    condition_ = 1;
    if (pd_) {
      std::vector<LD> inverse;
      ldlt(M_ref, n, &inverse);
      condition_ = inf_norm(M_ref, n) * inf_norm(inverse, n);
    }
    if (has("forward_dynamics") && pd_) {
      const LD cond = condition_;
      const LD tol = std::max(kTolerance, cond * kSolveTolerancePerCondition);
      auto minus_friction = [&](std::vector<LD> t) {
        for (int i = 0; i < n; ++i) t[i] -= F[i];  // the prologue's tau - F(qd)
        return t;
      };
      const LD scale = max_abs(s.qdd);
      if (!compare("forward_dynamics(tau) differs from qdd, tau from the reference Newton-Euler",
                   eval("forward_dynamics", s, minus_friction(tau_ref)), s.qdd, scale, k, tol))
        return;
      if (has("inverse_dynamics") &&
          !compare("forward_dynamics(inverse_dynamics(qdd)) differs from qdd",
                   eval("forward_dynamics", s, minus_friction(tau_p)), s.qdd, scale, k, tol))
        return;
    }
    check_derivatives(s, k, M_ref, Ts);
  }
  void check_derivatives(const State& s, int k, const std::vector<LD>& M_ref, LD Ts) {
    const int n = n_;
    if (has("inverse_dynamics_derivatives")) {
      auto want = reference_jacobian(s, false, true, true);
      const auto by_qd = reference_jacobian(s, true, true, true);
      want.insert(want.end(), by_qd.begin(), by_qd.end());
      if (!compare("inverse_dynamics_derivatives differs from the reference Newton-Euler "
                   "differentiated by dual numbers",
                   eval("inverse_dynamics_derivatives", s), want, std::max(Ts, max_abs(want)), k))
        return;
      if (variants_.count("inverse_dynamics_derivatives"))
        for (const Code& code : variants_.at("inverse_dynamics_derivatives"))
          if (!compare("inverse_dynamics_derivatives (a narrower vector form) differs from the "
                       "reference Newton-Euler differentiated by dual numbers",
                       run(code, inputs<LD>(s, {}, false)), want, std::max(Ts, max_abs(want)), k))
            return;
    }
    if (has("gravity_derivatives") &&
        !compare("gravity_derivatives differs from the reference Newton-Euler differentiated by "
                 "dual numbers",
                 eval("gravity_derivatives", s), reference_jacobian(s, false, true, false), Ts, k))
      return;
    if (has("forward_dynamics_derivatives") && pd_) {
      // Its program is Minv from M's lower triangle (the rest is a fixed epilogue): Minv M = I.
      const auto Minv = full_mass(eval("forward_dynamics_derivatives", s, {}, M_ref));
      std::vector<LD> product(static_cast<size_t>(n) * n, 0), identity(product.size(), 0);
      for (int i = 0; i < n; ++i) {
        identity[i * n + i] = 1;
        for (int j = 0; j < n; ++j)
          for (int l = 0; l < n; ++l) product[i * n + j] += Minv[i * n + l] * M_ref[l * n + j];
      }
      compare("forward_dynamics_derivatives: Minv M differs from the identity", product, identity,
              1, k, std::max(kTolerance, condition_ * kSolveTolerancePerCondition));
    }
  }

  std::vector<LD> zero_matrix() const { return std::vector<LD>(static_cast<size_t>(n_) * n_, 0); }

  void describe() {
    auto& v = result_.verified;
    std::vector<std::string> funcs;
    for (const auto& f : g_.functions)  // those whose values were compared
      if (has(f.name) && f.name != "forward_dynamics_derivatives" &&
          (f.name != "forward_dynamics" || pd_))
        funcs.push_back(f.name);
    if (!funcs.empty()) v.push_back("the values of " + join(funcs, ", "));
    if (has("mass_matrix")) v.push_back(pd_ ? "M symmetric and positive definite" : "M symmetric");
    if (has("inverse_dynamics") && has("mass_matrix") && has("coriolis_centrifugal") &&
        has("gravity"))
      v.push_back(g_.has_friction ? "tau = M qdd + V + G + F" : "tau = M qdd + V + G");
    if (has("forward_dynamics") && pd_)
      v.push_back(has("inverse_dynamics") ? "forward_dynamics(inverse_dynamics(qdd)) = qdd"
                                          : "forward_dynamics(tau(qdd)) = qdd");
    if (has("coriolis_matrix")) v.push_back("C qd = V and dM/dt - 2 C skew-symmetric");
    if (has("inverse_dynamics_derivatives") || has("gravity_derivatives"))
      v.push_back("the derivatives against the reference differentiated by dual numbers");
    if (has("forward_dynamics_derivatives") && pd_)
      v.push_back("Minv M = I for forward_dynamics_derivatives");
    auto& sk = result_.skipped;
    if (g_.has_friction)
      sk.push_back("friction is printed from the model's viscous and Coulomb terms, not a "
                   "program, and is not evaluated; F(qd) was taken from the model");
    if (!pd_) {
      std::vector<std::string> unchecked;
      if (has("mass_matrix")) unchecked.push_back("positive definiteness");
      for (const char* f : {"forward_dynamics", "forward_dynamics_derivatives"})
        if (has(f)) unchecked.push_back(f);
      if (!unchecked.empty())
        sk.push_back("M is not safely positive definite at the verification states (a massless "
                     "chain, or parameter values that are not physical), so " +
                     (unchecked.size() > 1
                          ? join({unchecked.begin(), unchecked.end() - 1}, ", ") + " and " +
                                unchecked.back() + " are"
                          : unchecked[0] + " is") +
                     " not checked");
    }
    if (!params_.empty())
      sk.push_back("the symbolic parameters were set to fixed values in [0.5, 1.5]");
  }

  const GeneratedModel& g_;
  int n_;
  VerifyOptions options_;
  std::vector<LD> params_;
  rt::Tree<LD> tree_;
  rt::Tree<Dual> dual_tree_;
  Catalog catalog_;
  std::vector<std::vector<int>> sum_joints_;
  std::map<std::string, Code> codes_;
  std::map<std::string, std::vector<Code>> variants_;  // the other LaneVariants' lanes
  bool pd_ = true;
  LD condition_ = 1;  // of the reference M at the current state
  VerifyResult result_;
};

}  // namespace

std::string error_bound(double e) {
  if (e == 0) return "0";
  if (!std::isfinite(e)) return "not finite";
  const int k = static_cast<int>(std::ceil(std::log10(e)));
  return fmt::format("<= 1e{}", k);
}

std::string VerifyResult::banner(const VerifyOptions& options) const {
  std::string text =
      verified.empty()
          ? std::string("Not verified when generated: no generated function has a program to "
                        "evaluate.")
          : fmt::format("Verified when generated, in long double at {} fixed pseudo-random states "
                        "against symdyn's reference Newton-Euler: {}. Largest relative error {}.",
                        options.states, join(verified, "; "), error_bound(worst));
  for (const auto& s : skipped) text += " Note: " + s + ".";
  return text;
}

VerifyResult verify_generated(const GeneratedModel& g, const SymbolTable& symbols,
                              const SymTree& tree, const VerifyOptions& options) {
  const std::clock_t t0 = std::clock();
  VerifyResult r;
  try {
    Verifier v(g, symbols, tree, options);
    r = v.check();
  } catch (const CannotEvaluate& e) {  // from the tree, before any check
    r = VerifyResult{};
    r.skipped.push_back(std::string("the model's tree has ") + e.what() +
                        ", which the verifier cannot evaluate");
  }
  r.seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  return r;
}

bool inject_fault_for_testing(GeneratedModel& g, const std::string& function) {
  for (auto& f : g.functions) {
    if (f.name != function || f.program.outputs.empty()) continue;
    auto spoil = [](ex& o) { o = o * (1 + GiNaC::numeric(1, 1024)) + GiNaC::numeric(1, 1024); };
    spoil(f.program.outputs.back());
    // A function on vectors prints its variants' programs and is verified on their lanes.
    for (auto& l : f.lanes) {
      spoil(l.program.outputs.back());
      spoil(l.lanes.outputs.back());
    }
    return true;
  }
  return false;
}

}  // namespace symdyn
