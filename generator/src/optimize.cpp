#include "symdyn/optimize.hpp"

#include "symdyn/cpp_printer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <chrono>
#include <stdexcept>
#include <unordered_map>

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

using Mono = std::vector<int>;          // sorted atom ids, repeated for powers
using Poly = std::map<Mono, numeric>;   // monomial -> coefficient; {} is the constant term

struct NumericLess {
  bool operator()(const numeric& a, const numeric& b) const { return a < b; }
};
struct PolyLess {
  bool operator()(const Poly& a, const Poly& b) const {
    auto ia = a.begin(), ib = b.begin();
    for (; ia != a.end() && ib != b.end(); ++ia, ++ib) {
      if (ia->first != ib->first) return ia->first < ib->first;
      if (ia->second != ib->second) return ia->second < ib->second;
    }
    return ia == a.end() && ib != b.end();
  }
};

void add_into(Poly& p, const Mono& m, const numeric& k) {
  if (k.is_zero()) return;
  auto it = p.find(m);
  if (it == p.end()) {
    p.emplace(m, k);
  } else {
    it->second += k;
    if (it->second.is_zero()) p.erase(it);
  }
}

Poly constant(const numeric& k) {
  Poly p;
  add_into(p, {}, k);
  return p;
}

Mono mono_mul(const Mono& a, const Mono& b) {
  Mono m;
  m.reserve(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(m));
  return m;
}

int degree(const Poly& p) {
  int d = 0;
  for (const auto& [m, k] : p) d = std::max(d, static_cast<int>(m.size()));
  return d;
}

// Cost of evaluating p as written: additions between terms, multiplications inside monomials
// and by non-unit coefficients.
int cost(const Poly& p) {
  if (p.empty()) return 0;
  int c = static_cast<int>(p.size()) - 1;
  for (const auto& [m, k] : p) {
    if (m.empty()) continue;
    c += static_cast<int>(m.size()) - 1;
    if (k != 1 && k != -1) ++c;
  }
  return c;
}

// The terms of one sum under a scaling by lambda, for the scores of rescale() and
// rescale_pairs(): the magnitudes of the terms that do not move (power 0 of lambda) once, sorted,
// with values within 1e-12 (relative) of each other merged and those within 1e-12 of 1 left
// out; and the terms that move, as (|coefficient|, power of lambda). In doubles: only the choice
// of lambda depends on it, the rescaling itself stays exact.
struct ScaledSum {
  std::vector<double> fixed;
  std::vector<std::pair<double, int>> moving;
  // Terms that all move with power -1 (a rescaled sum's own terms): sorted, and how many
  // distinct values they have.
  std::vector<double> divided;
  int divided_distinct = 0;
};

double scaled(double k, int power, double lambda) {
  for (int r = 0; r < power; ++r) k *= lambda;
  for (int r = 0; r > power; --r) k /= lambda;
  return k;
}

bool is_unit(double x) { return std::fabs(x - 1) <= 1e-12; }
bool near(double x, double y) { return std::fabs(x - y) <= 1e-12 * std::max(x, y); }

// Sorted values, near-equal ones merged (a run of values each within 1e-12 of the previous
// counts once).
void merge_sorted(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  size_t out = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (i == 0 || v[i] - v[i - 1] > 1e-12 * v[i]) v[out++] = v[i];
  v.resize(out);
}

// ScaledSum::fixed from the magnitudes of the terms that do not move.
void merge_fixed(std::vector<double>& v) {
  v.erase(std::remove_if(v.begin(), v.end(), is_unit), v.end());
  merge_sorted(v);
}

// ScaledSum::divided from the magnitudes of a rescaled sum's own terms.
void set_divided(ScaledSum& sum, std::vector<double> v) {
  std::sort(v.begin(), v.end());
  sum.divided = v;
  merge_sorted(v);
  sum.divided_distinct = static_cast<int>(v.size());
}

// How many values of a sorted vector are within 1e-12 of x.
int count_near(const std::vector<double>& sorted, double x) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), x * (1 - 1e-12));
  int c = 0;
  for (; it != sorted.end() && near(*it, x); ++it) ++c;
  return c;
}

// How many distinct magnitudes other than 1 the sum has once scaled by lambda. Equal magnitudes
// count once, since group_coefficients() makes them share one multiplication.
int distinct_magnitudes(const ScaledSum& sum, double lambda, std::vector<double>& seen) {
  int count = static_cast<int>(sum.fixed.size());
  if (!sum.divided.empty())  // k / lambda is 1 for the k near lambda
    count += sum.divided_distinct - (count_near(sum.divided, lambda) > 0 ? 1 : 0);
  seen.clear();
  for (const auto& [k, power] : sum.moving) {
    const double x = scaled(k, power, lambda);
    if (is_unit(x) || count_near(sum.fixed, x) > 0) continue;
    if (std::any_of(seen.begin(), seen.end(), [&](double y) { return near(x, y); })) continue;
    seen.push_back(x);
    ++count;
  }
  return count;
}

// How many of the moving terms have a coefficient other than +-1 once scaled by lambda.
int non_unit_terms(const ScaledSum& sum, double lambda) {
  int count = static_cast<int>(sum.divided.size()) - count_near(sum.divided, lambda);
  for (const auto& [k, power] : sum.moving) count += is_unit(scaled(k, power, lambda)) ? 0 : 1;
  return count;
}

// A candidate scale: its value in doubles, and how to make it exactly from the coefficients
// it came from (|a|, 1/|a| or |a/b|), which stay in place until one is chosen.
struct Candidate {
  double value;
  const numeric* a;
  const numeric* b;  // |a/b|; nullptr: |a|, or 1/|a| when `inverse`
  bool inverse;
  numeric exact() const {
    const numeric x = b ? *a / *b : (inverse ? 1 / *a : *a);
    return x.is_negative() ? -x : x;
  }
};

void sort_candidates(std::vector<Candidate>& c) {
  std::stable_sort(c.begin(), c.end(),
                   [](const Candidate& x, const Candidate& y) { return x.value < y.value; });
  c.erase(std::unique(c.begin(), c.end(),
                      [](const Candidate& x, const Candidate& y) { return x.value == y.value; }),
          c.end());
}

// |coefficient| of every term of a sum, in doubles and in the sum's order, made once per sum
// and dropped when a rescaling changes the sum.
class Magnitudes {
 public:
  template <class PolyT>
  const std::vector<double>& of(const PolyT& p) {
    auto it = cache_.find(&p);
    if (it == cache_.end()) {
      std::vector<double> v;
      v.reserve(p.size());
      for (const auto& [m, k] : p) v.push_back(std::fabs(k.to_double()));
      it = cache_.emplace(&p, std::move(v)).first;
    }
    return it->second;
  }
  void drop(const void* p) { cache_.erase(p); }

 private:
  std::unordered_map<const void*, std::vector<double>> cache_;
};

struct Atom {
  enum class Kind { Input, Sum, Recip };
  Kind kind = Kind::Input;
  ex symbol;          // inputs: the original symbol
  Poly poly;          // Sum
  // Sum: the value is scale * (its key in sums_, a normalized sum).
  numeric scale = 1;
  int base = -1;      // Recip: 1 / atom base
  std::string section;
};

class Optimizer {
 public:
  Optimizer(const Program& p, size_t distribute, bool grouped_score,
            const std::vector<std::pair<ex, ex>>& unit_pairs)
      : p_(p), distribute_(distribute), grouped_score_(grouped_score), unit_pairs_(unit_pairs) {}

  // The passes, in the order they run. A pass may run several times: what one exposes the next
  // takes (scales make coefficients equal, grouping them changes the best scales).
  using PassFn = void (Optimizer::*)();
  struct Pass {
    const char* name;
    PassFn run;
  };
  static const std::vector<Pass>& pipeline() {
    static const std::vector<Pass> passes = {
        {"normalize", &Optimizer::normalize},
        {"common_products", &Optimizer::common_pairs},
        {"factor", &Optimizer::factor_all},
        {"rescale", &Optimizer::rescale},
        {"rescale", &Optimizer::rescale},
        {"rescale", &Optimizer::rescale},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"rescale", &Optimizer::rescale},
        {"rescale", &Optimizer::rescale},
        {"rescale_pairs", &Optimizer::rescale_pairs},
        {"inline_cancelling", &Optimizer::inline_cancelling},
        {"common_sums", &Optimizer::common_sums},
        {"fold_single_use", &Optimizer::fold_single_use},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"rescale", &Optimizer::rescale},
        {"rescale", &Optimizer::rescale},
        {"rescale_pairs", &Optimizer::rescale_pairs},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"rescale", &Optimizer::rescale},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"eliminate_aliases", &Optimizer::eliminate_aliases},
        // Twice: what the second round inlines was only exposed by the first's rewrites.
        {"inline_absorbed", &Optimizer::inline_absorbed},
        {"common_products", &Optimizer::common_pairs},
        {"trig_relations", &Optimizer::trig_relations},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"rescale", &Optimizer::rescale},
        {"group_coefficients", &Optimizer::group_coefficients},
        {"eliminate_aliases", &Optimizer::eliminate_aliases},
        {"inline_absorbed", &Optimizer::inline_absorbed},
        {"common_products", &Optimizer::common_pairs},
        {"trig_relations", &Optimizer::trig_relations},
    };
    return passes;
  }

  Program run(const std::string& prefix, const std::set<std::string>& skip, OptimizeStats* stats) {
    for (const Pass& pass : pipeline()) {
      if (skip.count(pass.name) && std::string(pass.name) != "normalize") continue;
      if (!stats) {
        (this->*pass.run)();
        continue;
      }
      const long before = live_cost();
      const auto t0 = std::chrono::steady_clock::now();
      (this->*pass.run)();
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      stats->record(pass.name, dt, before - live_cost());
    }
    const auto t0 = std::chrono::steady_clock::now();
    Program out = emit(prefix);
    if (stats)
      stats->record("emit", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0);
    return out;
  }

  static std::vector<std::string> pass_names() {
    std::vector<std::string> names;
    for (const Pass& p : pipeline()) names.push_back(p.name);
    return names;
  }

 private:
  // ---- atoms ----
  int new_atom(Atom a) {
    atoms_.push_back(std::move(a));
    return static_cast<int>(atoms_.size() - 1);
  }

  // Names the sum `p` (coefficient pulled out): returns (k, atom) with p = k * atom.
  std::pair<numeric, int> atomize(const Poly& p) {
    if (p.empty()) throw std::logic_error("optimize: naming an empty sum");
    if (p.size() == 1 && p.begin()->first.size() == 1)
      return {p.begin()->second, p.begin()->first[0]};
    const numeric lead = p.begin()->second;
    Poly q;
    for (const auto& [m, k] : p) q.emplace(m, k / lead);
    auto it = sums_.find(q);
    if (it != sums_.end()) return {lead / atoms_[it->second].scale, it->second};
    Atom a;
    a.kind = Atom::Kind::Sum;
    a.poly = q;
    a.section = section_;
    const int id = new_atom(std::move(a));
    sums_.emplace(q, id);
    return {lead, id};
  }

  // ---- 1. normal form of the original program ----
  void collect_symbols(const ex& e, std::set<std::string>& out) {
    if (is_a<GiNaC::symbol>(e)) {
      out.insert(ex_to<GiNaC::symbol>(e).get_name());
      return;
    }
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
  }
  void count_uses(const ex& e) {
    if (is_a<GiNaC::symbol>(e)) {
      ++uses_[ex_to<GiNaC::symbol>(e).get_name()];
      return;
    }
    for (size_t i = 0; i < e.nops(); ++i) count_uses(e.op(i));
  }

  void index_inputs() {
    std::set<std::string> defined, used;
    std::map<std::string, ex> by_name;
    for (const auto& a : p_.body) defined.insert(a.lhs.get_name());
    auto note = [&](const ex& e) {
      std::set<std::string> s;
      collect_symbols(e, s);
      used.insert(s.begin(), s.end());
      std::function<void(const ex&)> rec = [&](const ex& x) {
        if (is_a<GiNaC::symbol>(x)) by_name.emplace(ex_to<GiNaC::symbol>(x).get_name(), x);
        for (size_t i = 0; i < x.nops(); ++i) rec(x.op(i));
      };
      rec(e);
      count_uses(e);
    };
    for (const auto& a : p_.body) note(a.rhs);
    for (const auto& o : p_.outputs) note(o);
    for (const std::string& name : used) {  // std::set: sorted by name, deterministic
      if (defined.count(name)) continue;
      Atom a;
      a.kind = Atom::Kind::Input;
      a.symbol = by_name.at(name);
      input_of_[name] = new_atom(std::move(a));
    }
  }

  Poly multiply(std::vector<Poly> factors) {
    // Deterministic order: smaller factors first.
    std::sort(factors.begin(), factors.end(), [](const Poly& a, const Poly& b) {
      if (a.size() != b.size()) return a.size() < b.size();
      return PolyLess()(a, b);
    });
    Poly acc = constant(1);
    for (const Poly& f : factors) {
      if (f.empty() || acc.empty()) return {};
      Poly g = f;
      // A sum multiplying something else is named unless both sides are single terms or it
      // is a short linear combination (then it distributes, which can expose shared products).
      const bool acc_single = acc.size() == 1;
      const bool f_single = g.size() == 1;
      if (!acc_single && !f_single) {
        auto [k, id] = atomize(degree(g) <= degree(acc) ? g : acc);
        if (degree(g) <= degree(acc)) g = Poly{{Mono{id}, k}};
        else acc = Poly{{Mono{id}, k}};
      } else if (!f_single && !(degree(g) <= 1 && g.size() <= distribute_)) {
        auto [k, id] = atomize(g);
        g = Poly{{Mono{id}, k}};
      } else if (!acc_single && !(degree(acc) <= 1 && acc.size() <= distribute_)) {
        auto [k, id] = atomize(acc);
        acc = Poly{{Mono{id}, k}};
      }
      Poly r;
      for (const auto& [ma, ka] : acc)
        for (const auto& [mb, kb] : g) add_into(r, mono_mul(ma, mb), ka * kb);
      acc = std::move(r);
    }
    return acc;
  }

  // The operands of a sum or product in an order that does not depend on GiNaC's hash values
  // (which change from run to run): by their printed, expanded text. Naming happens in this
  // order.
  std::vector<ex> ordered_operands(const ex& e) const {
    std::vector<std::pair<std::string, ex>> keyed;
    // Printed in expanded form: GiNaC may store the same operand as (a - b) c or -(b - a) c.
    // Operands recur (the same symbols and products in many statements): each is printed once.
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex& op = e.op(i);
      auto it = order_keys_.find(op);
      if (it == order_keys_.end()) it = order_keys_.emplace(op, printer_.print(op.expand())).first;
      keyed.emplace_back(it->second, op);
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<ex> out;
    for (auto& [k, x] : keyed) out.push_back(x);
    return out;
  }

  // ---- 2. cos^2 + sin^2 = 1: with x = m c^2, y = m s^2 (c, s a pair of trig_) ----
  //   k x + k y -> k m;   k x - k m -> -k y;   k1 x + k2 y + k3 m -> (k1 + k3) m + (k2 - k1) y.
  // A monomial with its single-term atoms (t0 = s2 qd0, named because it is used twice)
  // replaced by their terms.
  Mono expand_monomials(const Mono& m, numeric& k) const {
    Mono r;
    for (int id : m) {
      const Atom& at = atoms_[id];
      if (at.kind == Atom::Kind::Sum && at.poly.size() == 1 && !at.poly.begin()->first.empty()) {
        k *= at.poly.begin()->second;
        r = mono_mul(r, expand_monomials(at.poly.begin()->first, k));
      } else {
        r = mono_mul(r, Mono{id});
      }
    }
    return r;
  }

  void reduce_trig(Poly& p) const {
    Poly q;
    bool squares = false;
    for (const auto& [m, k] : p) {
      numeric kk = k;
      const Mono e = expand_monomials(m, kk);
      bool sq = false;
      for (const auto& [c, s] : trig_)
        sq = sq || std::count(e.begin(), e.end(), c) >= 2 || std::count(e.begin(), e.end(), s) >= 2;
      if (sq) add_into(q, e, kk), squares = true;
      else add_into(q, m, k);
    }
    if (!squares) return;
    reduce_trig_terms(q);
    if (q.size() < p.size()) p = std::move(q);
  }

  void reduce_trig_terms(Poly& p) const {
    for (const auto& [c, s] : trig_)
      for (bool changed = true; changed;) {  // every rewrite removes a term
        changed = false;
        for (const auto& [m, k] : p) {
          // m = base c^2 (or base s^2); other = base s^2 (c^2)
          int first = -1;
          for (int id : {c, s})
            if (std::count(m.begin(), m.end(), id) >= 2) first = id;
          if (first < 0) continue;
          const int second = first == c ? s : c;
          Mono base = m;
          base.erase(std::find(base.begin(), base.end(), first));
          base.erase(std::find(base.begin(), base.end(), first));
          const Mono other = mono_mul(base, Mono{second, second});
          auto io = p.find(other), ib = p.find(base);
          const numeric k1 = k;
          if (io != p.end() && io->second == k1) {
            p.erase(m);
            p.erase(other);
            add_into(p, base, k1);
          } else if (io == p.end() && ib != p.end() && ib->second == -k1) {
            p.erase(m);
            p.erase(base);
            add_into(p, other, -k1);
          } else if (io != p.end() && ib != p.end()) {  // k1 x = k1 m - k1 y
            p.erase(m);
            add_into(p, base, k1);
            add_into(p, other, -k1);
          } else {
            continue;
          }
          changed = true;
          break;
        }
      }
  }

  Poly norm(const ex& e) {
    Poly r = norm_terms(e);
    if (!trig_.empty() && !is_a<GiNaC::symbol>(e)) reduce_trig(r);
    return r;
  }

  Poly norm_terms(const ex& e) {
    if (is_a<GiNaC::numeric>(e)) return constant(ex_to<numeric>(e));
    if (is_a<GiNaC::symbol>(e)) {
      const std::string name = ex_to<GiNaC::symbol>(e).get_name();
      auto in = input_of_.find(name);
      if (in != input_of_.end()) return Poly{{Mono{in->second}, numeric(1)}};
      auto v = value_.find(name);
      if (v == value_.end()) throw std::logic_error("optimize: '" + name + "' used before it is set");
      return v->second;
    }
    if (is_a<GiNaC::add>(e)) {
      Poly r;
      for (const ex& op : ordered_operands(e))
        for (const auto& [m, k] : norm(op)) add_into(r, m, k);
      return r;
    }
    if (is_a<GiNaC::mul>(e)) {
      std::vector<Poly> f;
      for (const ex& op : ordered_operands(e)) f.push_back(norm(op));
      return multiply(std::move(f));
    }
    if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1)) &&
        ex_to<numeric>(e.op(1)).is_integer()) {
      const int n = ex_to<numeric>(e.op(1)).to_int();
      Poly b = norm(e.op(0));
      if (n >= 1) return multiply(std::vector<Poly>(static_cast<size_t>(n), b));
      if (b.size() == 1 && b.begin()->first.empty())
        return constant(ex_to<numeric>(GiNaC::pow(b.begin()->second, n)));
      auto [k, id] = atomize(b);
      auto it = recips_.find(id);
      int r;
      if (it != recips_.end()) {
        r = it->second;
      } else {
        Atom a;
        a.kind = Atom::Kind::Recip;
        a.base = id;
        a.section = section_;
        r = new_atom(std::move(a));
        recips_.emplace(id, r);
      }
      const numeric inv = ex_to<numeric>(GiNaC::pow(k, -1));
      return multiply(std::vector<Poly>(static_cast<size_t>(-n), Poly{{Mono{r}, inv}}));
    }
    // Anything else must be a number in disguise (sqrt(2), cos(pi/5)).
    const ex v = GiNaC::evalf(e);
    if (is_a<GiNaC::numeric>(v)) return constant(ex_to<numeric>(v));
    throw std::logic_error("optimize: cannot handle a non-polynomial expression");
  }

  // The program in normal form: inputs indexed, every statement a sum of products of atoms.
  void normalize() {
    index_inputs();
    for (const auto& [c, s] : unit_pairs_) {
      auto ic = input_of_.find(ex_to<GiNaC::symbol>(c).get_name());
      auto is = input_of_.find(ex_to<GiNaC::symbol>(s).get_name());
      if (ic != input_of_.end() && is != input_of_.end()) trig_.emplace_back(ic->second, is->second);
    }
    normalize_all();
    normalized_atoms_ = atoms_.size();
  }

  // What the program would cost if emitted now: the live sums, the reciprocals and the outputs.
  long live_cost() const {
    const std::vector<char> live = live_atoms();
    long c = 0;
    for (size_t a = 0; a < atoms_.size(); ++a) {
      if (!live[a]) continue;
      if (atoms_[a].kind == Atom::Kind::Sum) c += cost(atoms_[a].poly);
      if (atoms_[a].kind == Atom::Kind::Recip) c += 1;
    }
    for (const Poly& o : outputs_) c += cost(o);
    return c;
  }

  void normalize_all() {
    for (const auto& a : p_.body) {
      if (!a.comment.empty()) section_ = a.comment;
      Poly v = norm(a.rhs);
      const std::string name = a.lhs.get_name();
      // Used more than once: name it (unless it is a number or k * atom already).
      if (uses_[name] > 1 && !v.empty() && !(v.size() == 1 && v.begin()->first.size() <= 1)) {
        auto [k, id] = atomize(v);
        v = Poly{{Mono{id}, k}};
      }
      value_[name] = std::move(v);
    }
    section_.clear();
    for (const auto& o : p_.outputs) outputs_.push_back(norm(o));
  }

  // ---- 3. common products ----
  std::vector<Poly*> all_polys() {
    std::vector<Poly*> v;
    for (auto& a : atoms_)
      if (a.kind == Atom::Kind::Sum) v.push_back(&a.poly);
    for (auto& o : outputs_) v.push_back(&o);
    return v;
  }

  void common_pairs() {
    for (;;) {
      std::map<std::pair<int, int>, int> count;
      for (Poly* p : all_polys())
        for (const auto& [m, k] : *p) {
          if (m.size() < 2) continue;
          std::set<std::pair<int, int>> pairs;
          for (size_t i = 0; i < m.size(); ++i)
            for (size_t j = i + 1; j < m.size(); ++j) pairs.emplace(m[i], m[j]);
          for (const auto& pr : pairs) ++count[pr];
        }
      // The most frequent pairs first; in one round only pairs with no atom in common, so
      // that replacing one does not change the count of another.
      std::vector<std::pair<int, std::pair<int, int>>> ranked;
      for (const auto& [pr, n] : count)
        if (n >= 2) ranked.emplace_back(-n, pr);
      if (ranked.empty()) return;
      std::sort(ranked.begin(), ranked.end());
      std::set<int> taken;
      std::map<int, std::pair<int, int>> by_first;  // first atom -> (second atom, new atom)
      for (const auto& [neg, pr] : ranked) {
        if (taken.count(pr.first) || taken.count(pr.second)) continue;
        taken.insert(pr.first);
        taken.insert(pr.second);
        Atom a;
        a.kind = Atom::Kind::Sum;
        a.poly = Poly{{Mono{pr.first, pr.second}, numeric(1)}};
        by_first[pr.first] = {pr.second, new_atom(std::move(a))};
      }
      std::set<int> fresh;
      for (const auto& [first, v] : by_first) fresh.insert(v.second);
      for (size_t id = 0; id < atoms_.size(); ++id) {
        if (atoms_[id].kind != Atom::Kind::Sum || fresh.count(static_cast<int>(id))) continue;
        replace_pairs(atoms_[id].poly, by_first);
      }
      for (auto& o : outputs_) replace_pairs(o, by_first);
    }
  }

  static void replace_pairs(Poly& p, const std::map<int, std::pair<int, int>>& by_first) {
    Poly r;
    bool changed = false;
    for (const auto& [m, k] : p) {
      if (m.size() < 2) {
        add_into(r, m, k);
        continue;
      }
      Mono mm = m;
      for (const auto& [first, v] : by_first) {
        auto ia = std::find(mm.begin(), mm.end(), first);
        if (ia == mm.end()) continue;
        mm.erase(ia);
        auto ib = std::find(mm.begin(), mm.end(), v.first);
        if (ib == mm.end()) {
          mm.insert(std::upper_bound(mm.begin(), mm.end(), first), first);
          continue;
        }
        mm.erase(ib);
        mm.insert(std::upper_bound(mm.begin(), mm.end(), v.second), v.second);
        changed = true;
      }
      add_into(r, mm, k);
    }
    if (changed) p = std::move(r);
  }

  // ---- 4. factoring: a x + a y -> a (x + y) ----
  void factor_all() {
    for (size_t a = 0; a < atoms_.size(); ++a)
      if (atoms_[a].kind == Atom::Kind::Sum) factor(static_cast<int>(a));
    for (auto& out : outputs_) factor_poly(out, "");
  }

  void factor(int atom) {
    Poly p = atoms_[atom].poly;
    section_ = atoms_[atom].section;
    factor_poly(p, section_);
    atoms_[atom].poly = std::move(p);
  }

  void factor_poly(Poly& p, const std::string& section) {
    section_ = section;
    for (int guard = 0; guard < 64; ++guard) {
      std::map<int, int> count;
      for (const auto& [m, k] : p) {
        if (m.size() < 2) continue;
        std::set<int> distinct(m.begin(), m.end());
        for (int a : distinct) ++count[a];
      }
      int best = -1, best_n = 1;
      for (const auto& [a, n] : count)
        if (n > best_n) best_n = n, best = a;
      if (best < 0) return;
      Poly q, rest;
      for (const auto& [m, k] : p) {
        auto it = std::find(m.begin(), m.end(), best);
        if (m.size() >= 2 && it != m.end()) {
          Mono mm = m;
          mm.erase(mm.begin() + (it - m.begin()));
          add_into(q, mm, k);
        } else {
          add_into(rest, m, k);
        }
      }
      const numeric lead = q.begin()->second;
      Poly qn;
      for (const auto& [m, k] : q) qn.emplace(m, k / lead);
      const bool exists = sums_.count(qn) > 0;
      Poly candidate = rest;
      add_into(candidate, Mono{best, -2}, lead);  // placeholder atom id -2 for the cost
      const int new_cost = cost(candidate) + (exists ? 0 : cost(qn));
      if (new_cost >= cost(p)) return;
      auto [k, id] = atomize(q);
      factor(id);  // the factor itself may factor further
      section_ = section;
      add_into(rest, mono_mul(Mono{best}, Mono{id}), k);
      p = std::move(rest);
    }
  }

  // ---- 4b. scaling: a named sum is stored as lambda * sum so that most coefficients, in it and
  // where it is used, are +-1 (each other coefficient costs a multiplication) ----
  void rescale() {
    const size_t n = atoms_.size();
    // Occurrences of each atom: (poly, term) pairs, once per term.
    std::vector<std::vector<std::pair<Poly*, Poly::iterator>>> occ(n);
    for (Poly* p : all_polys())
      for (auto it = p->begin(); it != p->end(); ++it) {
        int prev = -1;
        for (int id : it->first)
          if (id != prev) occ[id].emplace_back(p, it), prev = id;
      }
    std::vector<char> reciprocated(n, 0);  // 1/a is in use: a keeps its scale
    for (const auto& at : atoms_)
      if (at.kind == Atom::Kind::Recip) reciprocated[at.base] = 1;
    Magnitudes mags;
    const numeric one(1);
    std::vector<Candidate> candidates;
    std::vector<ScaledSum> sums;
    std::vector<double> seen;
    std::vector<Poly*> users;
    for (size_t a = 0; a < n; ++a) {
      if (atoms_[a].kind != Atom::Kind::Sum || occ[a].empty() || reciprocated[a]) continue;
      const int id = static_cast<int>(a);
      Poly& own = atoms_[a].poly;
      users.clear();
      for (const auto& [p, it] : occ[a])
        if (std::find(users.begin(), users.end(), p) == users.end()) users.push_back(p);
      // Candidates: lambda = |k| of an own term makes it a unit; a use k a becomes (k lambda) a',
      // so lambda = 1/|k| makes it one; with grouped_score_, lambda = |k2/k| makes the use's
      // coefficient equal to another of its sum (terms for group_coefficients).
      candidates.clear();
      candidates.push_back({1.0, &one, nullptr, false});
      {
        const auto& m_own = mags.of(own);
        size_t i = 0;
        for (const auto& [m, k] : own) candidates.push_back({m_own[i++], &k, nullptr, false});
      }
      for (const auto& [p, it] : occ[a]) {
        const double k = std::fabs(it->second.to_double());
        candidates.push_back({k, &it->second, nullptr, false});
        candidates.push_back({1 / k, &it->second, nullptr, true});
        if (!grouped_score_) continue;
        const auto& m_p = mags.of(*p);
        size_t i = 0;
        for (auto it2 = p->begin(); it2 != p->end(); ++it2, ++i)
          if (!it2->first.empty() &&
              std::find(it2->first.begin(), it2->first.end(), id) == it2->first.end())
            candidates.push_back({m_p[i] / k, &it2->second, &it->second, false});
      }
      sort_candidates(candidates);
      // The cost: the multiplications by coefficients in the atom's own sum and the sums that
      // use it (own terms become k / lambda, uses k lambda^mult); with grouped_score_, equal
      // magnitudes in one sum count once, as group_coefficients() will make them.
      sums.clear();
      sums.emplace_back();
      {
        const auto& m_own = mags.of(own);
        std::vector<double> divided;
        size_t i = 0;
        for (const auto& [m, k] : own) {
          if (!m.empty()) divided.push_back(m_own[i]);
          ++i;
        }
        set_divided(sums.back(), std::move(divided));
      }
      for (const Poly* p : users) {
        sums.emplace_back();
        const auto& m_p = mags.of(*p);
        size_t i = 0;
        for (const auto& [m, k] : *p) {
          const int mult = static_cast<int>(std::count(m.begin(), m.end(), id));
          if (mult > 0) sums.back().moving.emplace_back(m_p[i], mult);
          else if (!m.empty() && grouped_score_) sums.back().fixed.push_back(m_p[i]);
          ++i;
        }
        merge_fixed(sums.back().fixed);
      }
      auto score = [&](double lambda) {
        int c = 0;
        for (const ScaledSum& t : sums)
          c += grouped_score_ ? distinct_magnitudes(t, lambda, seen) : non_unit_terms(t, lambda);
        return c;
      };
      const Candidate* best = nullptr;
      int best_score = score(1.0);
      if (best_score == 0) continue;
      for (const Candidate& l : candidates) {
        if (l.value == 0) continue;
        const int sc = score(l.value);
        if (sc < best_score) best_score = sc, best = &l;
      }
      if (!best) continue;
      const numeric lambda = best->exact();
      if (lambda == 1) continue;
      // own = lambda * own', uses: k a -> (k lambda^mult) a'
      for (auto& [m, k] : own) k = k / lambda;
      for (const auto& [p, it] : occ[a]) {
        const int mult = static_cast<int>(std::count(it->first.begin(), it->first.end(), id));
        it->second = it->second * ex_to<numeric>(GiNaC::pow(lambda, mult));
      }
      mags.drop(&own);
      for (const Poly* p : users) mags.drop(p);
    }
    rebuild_keys();
  }

  // Rescaling an atom changes what every key that mentions it means: the keys are rebuilt
  // from the sums as they now are.
  void rebuild_keys() {
    const size_t n = atoms_.size();
    sums_.clear();
    for (size_t a = 0; a < n; ++a) {
      if (atoms_[a].kind != Atom::Kind::Sum || atoms_[a].poly.empty()) continue;
      const numeric lead = atoms_[a].poly.begin()->second;
      Poly q;
      for (const auto& [m, k] : atoms_[a].poly) q.emplace(m, k / lead);
      if (sums_.emplace(q, static_cast<int>(a)).second) atoms_[a].scale = lead;
    }
  }

  // ---- 4b'. scaling two atoms together: a sum and one of its users (or of the atoms it uses) get
  // the same lambda, so the coefficient between them stays and those around both change. This
  // finds what one atom at a time cannot: a unit coefficient that only pays off when its
  // neighbour moves too. Scored like rescale() with grouped_score_ (equal magnitudes in a sum
  // count once). ----
  void rescale_pairs() {
    const size_t n = atoms_.size();
    std::vector<std::vector<Poly*>> users(n);  // the polys whose monomials mention the atom
    std::unordered_map<const Poly*, int> owner;
    for (size_t a = 0; a < n; ++a)
      if (atoms_[a].kind == Atom::Kind::Sum) owner[&atoms_[a].poly] = static_cast<int>(a);
    for (Poly* p : all_polys())
      for (const auto& [m, k] : *p) {
        int prev = -1;
        for (int id : m) {
          if (id != prev && (users[id].empty() || users[id].back() != p)) users[id].push_back(p);
          prev = id;
        }
      }
    std::vector<bool> fixed(n, true);
    for (size_t a = 0; a < n; ++a)
      fixed[a] = atoms_[a].kind != Atom::Kind::Sum || users[a].empty();
    for (const auto& at : atoms_)
      if (at.kind == Atom::Kind::Recip) fixed[at.base] = true;
    auto owner_of = [&](const Poly* p) {
      auto it = owner.find(p);
      return it == owner.end() ? -1 : it->second;
    };
    // The power of lambda that scaling the set S (in_set) brings to a term m of a poly that S
    // owns (owned) or not.
    std::vector<char> in_set(n, 0);
    auto power = [&](bool owned, const Mono& m) {
      int t = 0;
      for (int id : m) t += in_set[id];
      return t - (owned ? 1 : 0);
    };
    Magnitudes mags;
    std::vector<double> seen;
    std::vector<Poly*> polys;
    std::vector<char> owned;
    std::vector<ScaledSum> sums;
    std::vector<Candidate> candidates;
    for (size_t a = 0; a < n; ++a) {
      if (fixed[a]) continue;
      std::set<int> partners;
      for (const auto& [m, k] : atoms_[a].poly)
        for (int id : m) partners.insert(id);
      for (const Poly* p : users[a]) partners.insert(owner_of(p));
      std::vector<std::vector<int>> moves;
      std::vector<int> star{static_cast<int>(a)};
      for (int b : partners) {
        if (b < 0 || fixed[b] || b == static_cast<int>(a)) continue;
        moves.push_back({std::min(static_cast<int>(a), b), std::max(static_cast<int>(a), b)});
        star.push_back(b);
      }
      std::sort(star.begin(), star.end());
      if (star.size() > 2) moves.push_back(star);
      for (const auto& S : moves) {
        for (int id : S) in_set[id] = 1;
        polys.clear();
        for (int s : S) polys.push_back(&atoms_[s].poly);
        for (int s : S)
          for (Poly* p : users[s])
            if (std::find(polys.begin(), polys.end(), p) == polys.end()) polys.push_back(p);
        owned.clear();
        for (const Poly* p : polys) {
          const int o = owner_of(p);
          owned.push_back(o >= 0 && in_set[o]);
        }
        // Candidates: the scales that make a term moving with lambda^(+-1) a unit.
        candidates.clear();
        sums.assign(polys.size(), ScaledSum{});
        for (size_t i = 0; i < polys.size(); ++i) {
          const auto& m_p = mags.of(*polys[i]);
          size_t j = 0;
          for (const auto& [m, k] : *polys[i]) {
            const double mag = m_p[j++];
            if (m.empty() || mag == 0) continue;
            const int t = power(owned[i], m);
            if (t == 0) {
              sums[i].fixed.push_back(mag);
              continue;
            }
            sums[i].moving.emplace_back(mag, t);
            if (t == 1) candidates.push_back({1 / mag, &k, nullptr, true});
            if (t == -1) candidates.push_back({mag, &k, nullptr, false});
          }
          merge_fixed(sums[i].fixed);
        }
        sort_candidates(candidates);
        auto score = [&](double l) {
          int c = 0;
          for (const ScaledSum& t : sums) c += distinct_magnitudes(t, l, seen);
          return c;
        };
        int best_score = score(1.0);
        const Candidate* best = nullptr;
        for (const Candidate& l : candidates) {
          const int sc = score(l.value);
          if (sc < best_score) best_score = sc, best = &l;
        }
        const numeric lambda = best ? best->exact() : numeric(1);
        if (lambda != 1) {
          for (size_t i = 0; i < polys.size(); ++i) {
            for (auto& [m, k] : *polys[i])
              k = k * ex_to<numeric>(GiNaC::pow(lambda, power(owned[i], m)));
            mags.drop(polys[i]);
          }
        }
        for (int id : S) in_set[id] = 0;
      }
    }
    rebuild_keys();
  }

  // Applies f(poly, section, self) to every named sum (on a copy: f may name new atoms) and to
  // every output (self -1).
  void for_each_sum(const std::function<void(Poly&, const std::string&, int)>& f) {
    for (size_t a = 0; a < atoms_.size(); ++a)
      if (atoms_[a].kind == Atom::Kind::Sum) {
        Poly poly = atoms_[a].poly;
        // A copy: f may name new atoms, and atoms_ may then move.
        const std::string section = atoms_[a].section;
        f(poly, section, static_cast<int>(a));
        atoms_[a].poly = std::move(poly);
      }
    for (auto& out : outputs_) f(out, "", -1);
  }

  // p with its term k * atom `id` replaced by k times the atom's terms.
  Poly inlined(const Poly& p, int id) const {
    Poly r = p;
    const numeric k = p.at(Mono{id});
    r.erase(Mono{id});
    for (const auto& [m, k2] : atoms_[id].poly) add_into(r, m, k * k2);
    return r;
  }

  // uses[x] += delta for every atom x in p's monomials.
  static void tally(const Poly& p, std::vector<int>& uses, int delta) {
    for (const auto& [m, k] : p)
      for (int x : m) uses[x] += delta;
  }

  // ---- 4c. equal coefficients: k a + k b - k c -> k (a + b - c), one multiplication for the
  // group instead of one per term (the group is a named sum, shared where it recurs) ----
  void group_coefficients() {
    auto group = [&](Poly& p, const std::string& section, int self) {
      for (int guard = 0; guard < 16; ++guard) {
        std::map<numeric, std::vector<Mono>, NumericLess> by_coef;
        for (const auto& [m, k] : p)
          if (!m.empty() && k != 1 && k != -1) by_coef[k.is_negative() ? -k : k].push_back(m);
        const std::vector<Mono>* best = nullptr;
        numeric best_k;
        for (const auto& [k, ms] : by_coef)
          if (ms.size() >= 2 && (!best || ms.size() > best->size())) best = &ms, best_k = k;
        if (!best) return;
        Poly q;
        for (const Mono& m : *best) q.emplace(m, p.at(m) / best_k);
        section_ = section;
        auto [k, id] = atomize(q);
        if (id == self) {
          // All of the sum: self = k (a + b - c). The unit sum gets a name of its own (and the
          // key), so that the coefficient costs one multiplication instead of one per term.
          const numeric lead = q.begin()->second;
          Atom unit;
          unit.kind = Atom::Kind::Sum;
          for (const auto& [m, c] : q) unit.poly.emplace(m, c / lead);
          unit.section = section;
          Poly key = unit.poly;
          const int id2 = new_atom(std::move(unit));
          sums_[key] = id2;
          p = Poly{{Mono{id2}, best_k * lead}};
          return;
        }
        for (const Mono& m : *best) p.erase(m);
        add_into(p, Mono{id}, k * best_k);
      }
    };
    for_each_sum(group);
  }

  // ---- 4d. cancellation hidden by a name: with t7 = t6 - t5, t5 + t7 is t6. A term k * atom of
  // a sum is replaced by the atom's terms where that makes the sum cheaper. ----
  void inline_cancelling() {
    for_each_sum([&](Poly& p, const std::string&, int self) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [m, k] : p) {
          if (m.size() != 1 || m[0] == self || atoms_[m[0]].kind != Atom::Kind::Sum) continue;
          Poly candidate = inlined(p, m[0]);
          if (cost(candidate) < cost(p)) {
            p = std::move(candidate);
            changed = true;
            break;
          }
        }
      }
    });
  }

  // The atoms the outputs reach (what emit() keeps).
  std::vector<char> live_atoms() const {
    std::vector<char> live(atoms_.size(), 0);
    std::function<void(int)> mark = [&](int a) {
      if (live[a]) return;
      live[a] = 1;
      if (atoms_[a].kind == Atom::Kind::Recip) mark(atoms_[a].base);
      else if (atoms_[a].kind == Atom::Kind::Sum)
        for (const auto& [m, k] : atoms_[a].poly)
          for (int id : m) mark(id);
    };
    for (const Poly& o : outputs_)
      for (const auto& [m, k] : o)
        for (int id : m) mark(id);
    return live;
  }

  // ---- 4d'. a named sum used only as a term k * atom of other sums goes back into all of them
  // where the users together grow by no more than its own cost: with t8 = 40.3 s2 + t6 used in
  // t19 = t18 - 0.22 t6 + 0.56 t8 and in an output that also has t6, both users keep their
  // length once t8's terms merge with theirs, and t8's own two operations go. ----
  void inline_absorbed() {
    for (bool changed = true; changed;) {
      changed = false;
      const std::vector<char> live = live_atoms();
      const size_t n = atoms_.size();
      std::vector<std::vector<Poly*>> users(n);
      std::vector<char> eligible(n, 1);
      for (const auto& at : atoms_)
        if (at.kind == Atom::Kind::Recip) eligible[at.base] = 0;  // 1/a needs a
      std::vector<Poly*> polys;
      for (size_t a = 0; a < n; ++a)
        if (live[a] && atoms_[a].kind == Atom::Kind::Sum) polys.push_back(&atoms_[a].poly);
      for (auto& o : outputs_) polys.push_back(&o);
      for (Poly* p : polys)
        for (const auto& [m, k] : *p) {
          if (m.size() != 1) {
            for (int id : m) eligible[id] = 0;  // inside a product: it would distribute
            continue;
          }
          users[m[0]].push_back(p);
        }
      auto drop = [](std::vector<Poly*>& v, const Poly* p) {
        v.erase(std::remove(v.begin(), v.end(), p), v.end());
      };
      // One sweep; the user lists follow each inlining, so later atoms see the sums as they are.
      for (size_t a = 0; a < n; ++a) {
        if (!live[a] || !eligible[a] || atoms_[a].kind != Atom::Kind::Sum || users[a].empty())
          continue;
        const int id = static_cast<int>(a);
        // An earlier inlining may have cancelled the term in a user.
        users[a].erase(std::remove_if(users[a].begin(), users[a].end(),
                                      [&](const Poly* p) { return !p->count(Mono{id}); }),
                       users[a].end());
        if (users[a].empty()) continue;
        int delta = -cost(atoms_[a].poly);
        for (const Poly* p : users[a]) delta += cost(inlined(*p, id)) - cost(*p);
        // Equal cost is taken too: the user is then one sum, where a later atom's terms may
        // merge (t95 = t89 - k t91 with t89 and t91 sharing three terms).
        if (delta > 0) continue;
        const Poly own = atoms_[a].poly;
        for (const auto& [m, k] : own)
          if (m.size() == 1) drop(users[m[0]], &atoms_[a].poly);
        for (Poly* p : users[a]) {
          *p = inlined(*p, id);
          for (const auto& [m, k] : own)
            if (m.size() == 1 && std::find(users[m[0]].begin(), users[m[0]].end(), p) ==
                                     users[m[0]].end())
              users[m[0]].push_back(p);
        }
        // Dead now: its poly goes, and so does its key, so that a later atomize() of an equal sum
        // cannot hand back an empty atom.
        users[a].clear();
        atoms_[a].poly.clear();
        for (auto it = sums_.begin(); it != sums_.end();)
          it = it->second == id ? sums_.erase(it) : std::next(it);
        changed = true;
      }
    }
  }

  // ---- 4d''. cos^2 + sin^2 = 1 between named squares: with t14 = (c2 qd0)^2, t84 = (s2 qd0)^2
  // and t8 = qd0^2, a t84 + b t8 + ... is also (a + b) t8 - a t14 + ...; either form may let a
  // named two-term sum take two of its terms (t14 + t15 is t16). Each sum takes the form, among
  // those with one of the three coefficients zero, that is cheapest after that. ----
  void trig_relations() {
    if (trig_.empty()) return;
    const std::vector<char> live = live_atoms();
    const size_t n = atoms_.size();
    // Every value a monomial of p can take without new multiplications, by its expansion over
    // the inputs: a named single-term sum, else a monomial already written somewhere. Also the
    // named two-term sums, for absorb().
    std::map<Mono, std::pair<Mono, numeric>> reps;
    std::vector<int> pairs;
    for (size_t a = 0; a < n; ++a) {
      if (!live[a] || atoms_[a].kind != Atom::Kind::Sum) continue;
      const Poly& q = atoms_[a].poly;
      if (q.size() == 2 && !q.begin()->first.empty() && !std::next(q.begin())->first.empty())
        pairs.push_back(static_cast<int>(a));
      if (q.size() != 1 || q.begin()->first.empty()) continue;
      numeric k = 1;
      const Mono e = expand_monomials(Mono{static_cast<int>(a)}, k);
      reps.emplace(e, std::make_pair(Mono{static_cast<int>(a)}, k));
    }
    for (size_t a = 0; a < n; ++a)
      if (live[a] && atoms_[a].kind == Atom::Kind::Sum)
        for (const auto& [m, k0] : atoms_[a].poly) {
          if (m.empty()) continue;
          numeric k = 1;
          reps.emplace(expand_monomials(m, k), std::make_pair(m, k));
        }
    for (const Poly& o : outputs_)
      for (const auto& [m, k0] : o) {
        if (m.empty()) continue;
        numeric k = 1;
        reps.emplace(expand_monomials(m, k), std::make_pair(m, k));
      }
    auto absorb = [&](Poly p, int self) {
      for (bool changed = true; changed;) {
        changed = false;
        for (int q : pairs) {
          const Poly& qp = atoms_[q].poly;
          if (q == self || qp.size() != 2) continue;  // (it may have changed in this sweep)
          const auto& [x, ax] = *qp.begin();
          const auto& [y, ay] = *std::next(qp.begin());
          auto ix = p.find(x), iy = p.find(y);
          if (ix == p.end() || iy == p.end() || ix->second * ay != iy->second * ax) continue;
          const numeric k = ix->second / ax;
          p.erase(x);
          p.erase(y);
          add_into(p, Mono{q}, k);
          changed = true;
          break;
        }
      }
      return p;
    };
    // Values are what stay fixed here (every rewrite keeps each sum's value), so a
    // representation found above stays valid while the sums change.
    auto rewrite = [&](Poly& p, const std::string&, int self) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [m, k] : p) {
          if (m.empty()) continue;
          numeric unused = 1;
          const Mono e = expand_monomials(m, unused);
          for (const auto& [c, s] : trig_) {
            int first = -1;
            for (int id : {c, s})
              if (std::count(e.begin(), e.end(), id) >= 2) first = id;
            if (first < 0) continue;
            Mono base = e;
            base.erase(std::find(base.begin(), base.end(), first));
            base.erase(std::find(base.begin(), base.end(), first));
            const int second = first == c ? s : c;
            // m c^2, m s^2 and m as written, and their coefficients in p (per expanded unit).
            const Mono forms[3] = {e, mono_mul(base, Mono{second, second}), base};
            Mono rep[3];
            numeric scale[3], coef[3];
            bool all = !base.empty();
            for (int r = 0; r < 3 && all; ++r) {
              auto f = reps.find(forms[r]);
              if (f == reps.end()) {
                all = false;
                break;
              }
              rep[r] = f->second.first;
              scale[r] = f->second.second;
              auto t = p.find(rep[r]);
              coef[r] = t == p.end() ? numeric(0) : t->second * scale[r];
            }
            if (!all) continue;
            // x c^2 + y s^2 + z: (x - l) c^2 + (y - l) s^2 + (z + l) for any l.
            Poly best = absorb(p, self);
            int best_cost = cost(best);
            const numeric ls[3] = {coef[0], coef[1], -coef[2]};
            for (const numeric& l : ls) {
              Poly q = p;
              for (int r = 0; r < 3; ++r) q.erase(rep[r]);
              const numeric nc[3] = {coef[0] - l, coef[1] - l, coef[2] + l};
              for (int r = 0; r < 3; ++r)
                if (!nc[r].is_zero()) add_into(q, rep[r], nc[r] / scale[r]);
              q = absorb(q, self);
              if (cost(q) < best_cost) best_cost = cost(q), best = std::move(q);
            }
            if (best_cost < cost(p)) {
              p = std::move(best);
              changed = true;
            }
            break;
          }
          if (changed) break;
        }
      }
    };
    for_each_sum(rewrite);
  }

  // ---- 4e. common partial sums: k a + k r b in several sums -> one named (a + r b) ----
  // Polys by index, stable while new atoms are named: an atom's index, or -1 - the output's.
  Poly& poly_at(int index) { return index >= 0 ? atoms_[index].poly : outputs_[-1 - index]; }

  void common_sums() {
    // A pair of monomials (by their index in this round) and the ratio of their coefficients,
    // rounded so that equal exact ratios made from different coefficients meet (the match is
    // checked exactly before a pair is replaced).
    struct Key {
      int a, b;
      double ratio;
      bool operator==(const Key& o) const { return a == o.a && b == o.b && ratio == o.ratio; }
    };
    struct KeyHash {
      size_t operator()(const Key& k) const {
        return std::hash<double>()(k.ratio) ^ (static_cast<size_t>(k.a) * 0x9e3779b97f4a7c15ULL) ^
               (static_cast<size_t>(k.b) << 32);
      }
    };
    struct Entry {
      int count = 0;
      const numeric* ka = nullptr;  // the first pair's coefficients: the exact ratio kb / ka
      const numeric* kb = nullptr;
    };
    auto rounded = [](double r) {
      int e;
      const double f = std::frexp(r, &e);
      return std::ldexp(std::round(f * 0x1p40) / 0x1p40, e);
    };
    for (int round = 0; round < 100; ++round) {
      std::map<Mono, int> ids;
      std::vector<const Mono*> mono_of;
      std::vector<std::vector<int>> polys_with;  // monomial -> the polys that have it
      std::unordered_map<Key, Entry, KeyHash> count;
      std::vector<int> indices;
      for (size_t a = 0; a < atoms_.size(); ++a)
        if (atoms_[a].kind == Atom::Kind::Sum) indices.push_back(static_cast<int>(a));
      for (size_t o = 0; o < outputs_.size(); ++o) indices.push_back(-1 - static_cast<int>(o));
      struct Term {
        int mono;
        double k;
        const numeric* exact;
      };
      std::vector<Term> terms;
      for (int index : indices) {
        terms.clear();
        for (const auto& [m, k] : poly_at(index)) {
          if (m.empty()) continue;
          auto [it, fresh] = ids.emplace(m, static_cast<int>(ids.size()));
          if (fresh) {
            mono_of.push_back(&it->first);
            polys_with.emplace_back();
          }
          polys_with[it->second].push_back(index);
          terms.push_back({it->second, k.to_double(), &k});
        }
        for (size_t i = 0; i < terms.size(); ++i)
          for (size_t j = i + 1; j < terms.size(); ++j) {
            Entry& e = count[Key{terms[i].mono, terms[j].mono, rounded(terms[j].k / terms[i].k)}];
            if (e.count++ == 0) e.ka = terms[i].exact, e.kb = terms[j].exact;
          }
      }
      // The most frequent first (ties by monomials, then ratio); in one round only pairs with no
      // monomial in common, so that replacing one does not change the count of another.
      struct Ranked {
        int count, a, b;
        numeric ratio;
      };
      std::vector<Ranked> ranked;
      for (const auto& [key, e] : count)
        if (e.count >= 2) ranked.push_back({e.count, key.a, key.b, *e.kb / *e.ka});
      if (ranked.empty()) return;
      std::sort(ranked.begin(), ranked.end(), [&](const Ranked& x, const Ranked& y) {
        if (x.count != y.count) return x.count > y.count;
        if (x.a != y.a) return *mono_of[x.a] < *mono_of[y.a];
        if (x.b != y.b) return *mono_of[x.b] < *mono_of[y.b];
        return x.ratio < y.ratio;
      });
      std::vector<char> taken(mono_of.size(), 0);
      for (const Ranked& key : ranked) {
        if (taken[key.a] || taken[key.b]) continue;
        taken[key.a] = taken[key.b] = 1;
        const Mono ma = *mono_of[key.a], mb = *mono_of[key.b];
        Poly q;
        add_into(q, ma, 1);
        add_into(q, mb, key.ratio);
        section_.clear();
        const auto [lead, id] = atomize(q);  // lead is 1: ma is q's first monomial
        for (int index : polys_with[key.a]) {
          if (index == id) continue;
          Poly& p = poly_at(index);
          auto ia = p.find(ma), ib = p.find(mb);
          if (ia == p.end() || ib == p.end() || ib->second != ia->second * key.ratio) continue;
          const numeric k = ia->second * lead;
          p.erase(ma);
          p.erase(mb);
          add_into(p, Mono{id}, k);
        }
      }
    }
  }

  // ---- 4f'. a named sum used once, as k * atom, is put back into its user when the user then
  // factors better: k (c2 a - s2 b) + k' c2 d -> c2 (k a + k' d) - k s2 b ----
  // What the sums named since atom `before` cost.
  int new_atoms_cost(size_t before) const {
    int c = 0;
    for (size_t a = before; a < atoms_.size(); ++a)
      if (atoms_[a].kind == Atom::Kind::Sum) c += cost(atoms_[a].poly);
    return c;
  }

  void fold_single_use() {
    std::vector<int> uses(atoms_.size(), 0);
    for (Poly* p : all_polys()) tally(*p, uses, 1);
    for (const auto& at : atoms_)
      if (at.kind == Atom::Kind::Recip) uses[at.base] += 2;  // keeps its name
    // p becomes `candidate`, the atoms `folded` are gone and those named since `before` are new.
    auto accept = [&](Poly& p, Poly& candidate, const std::vector<int>& folded, size_t before) {
      uses.resize(atoms_.size(), 0);
      for (size_t a = before; a < atoms_.size(); ++a) tally(atoms_[a].poly, uses, 1);
      for (int id : folded) tally(atoms_[id].poly, uses, -1);
      tally(candidate, uses, 1);
      tally(p, uses, -1);
      p = std::move(candidate);
    };
    for_each_sum([&](Poly& p, const std::string& section, int self) {
      auto single = [&](const Mono& m) {
        return m.size() == 1 && m[0] != self && atoms_[m[0]].kind == Atom::Kind::Sum &&
               uses[m[0]] == 1;
      };
      // All of them at once first (two rotated sums may only factor together), then one by one.
      {
        Poly candidate;
        int folded_cost = 0;
        std::vector<int> folded;
        for (const auto& [m, k] : p) {
          if (!single(m)) {
            add_into(candidate, m, k);
            continue;
          }
          folded.push_back(m[0]);
          folded_cost += cost(atoms_[m[0]].poly);
          for (const auto& [mm, k2] : atoms_[m[0]].poly) add_into(candidate, mm, k * k2);
        }
        if (folded.size() >= 2) {
          const size_t before = atoms_.size();
          factor_poly(candidate, section);
          if (cost(candidate) + new_atoms_cost(before) < cost(p) + folded_cost)
            accept(p, candidate, folded, before);
        }
      }
      for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [m, k] : p) {
          if (!single(m)) continue;
          const int id = m[0];
          Poly candidate = inlined(p, id);
          const size_t before = atoms_.size();
          factor_poly(candidate, section);
          if (cost(candidate) + new_atoms_cost(before) < cost(p) + cost(atoms_[id].poly)) {
            accept(p, candidate, {id}, before);
            changed = true;
            break;
          }
        }
      }
    });
  }

  // ---- 4f. a named sum that is k * another atom (left by the passes above) is replaced by it,
  // unless that costs more multiplications where it is used than the one it costs itself ----
  // `users`: every poly that has `a` (others are skipped as they contribute nothing).
  bool kept_alias(int a, const numeric& k, const std::vector<Poly*>& users) {
    if (k == 1 || k == -1) return false;
    auto unit = [](const numeric& c) { return c == 1 || c == -1; };
    int delta = 0;
    for (Poly* p : users) {
      if (p == &atoms_[a].poly) continue;
      for (const auto& [m, coef] : *p) {
        const int mult = static_cast<int>(std::count(m.begin(), m.end(), a));
        if (mult == 0) continue;
        numeric c = coef;
        for (int r = 0; r < mult; ++r) c *= k;
        delta += (unit(c) ? 0 : 1) - (unit(coef) ? 0 : 1);
      }
    }
    return delta > 1;
  }

  void eliminate_aliases() {
    for (bool changed = true; changed;) {
      changed = false;
      // The polys each atom occurs in (a poly may be listed twice; contains() decides).
      std::vector<std::vector<Poly*>> occ(atoms_.size());
      for (Poly* p : all_polys())
        for (const auto& [m, k] : *p)
          for (int id : m)
            if (occ[id].empty() || occ[id].back() != p) occ[id].push_back(p);
      auto contains = [](const Poly& p, int a) {
        for (const auto& [m, k] : p)
          if (std::find(m.begin(), m.end(), a) != m.end()) return true;
        return false;
      };
      for (size_t a = 0; a < atoms_.size(); ++a) {
        const Atom& at = atoms_[a];
        if (at.kind != Atom::Kind::Sum || at.poly.size() != 1 || at.poly.begin()->first.size() != 1)
          continue;
        const int target = at.poly.begin()->first[0];
        const numeric k = at.poly.begin()->second;
        if (target == static_cast<int>(a)) continue;
        std::vector<Poly*>& users = occ[a];
        std::sort(users.begin(), users.end());
        users.erase(std::unique(users.begin(), users.end()), users.end());
        if (kept_alias(static_cast<int>(a), k, users)) continue;
        for (Poly* p : users) {
          if (p == &atoms_[a].poly || !contains(*p, static_cast<int>(a))) continue;
          Poly r;
          for (const auto& [m, coef] : *p) {
            if (std::find(m.begin(), m.end(), static_cast<int>(a)) == m.end()) {
              add_into(r, m, coef);
              continue;
            }
            Mono mm;
            numeric c = coef;
            for (int id : m) {
              if (id == static_cast<int>(a)) {
                mm.push_back(target);
                c *= k;
              } else {
                mm.push_back(id);
              }
            }
            std::sort(mm.begin(), mm.end());
            add_into(r, mm, c);
          }
          *p = std::move(r);
          changed = true;
          occ[target].push_back(p);
        }
        users.clear();
      }
    }
  }

  // ---- 5. emission ----
  Program emit(const std::string& prefix) {
    Program out;
    std::vector<ex> sym(atoms_.size());
    std::vector<bool> done(atoms_.size(), false);
    for (size_t a = 0; a < atoms_.size(); ++a)
      if (atoms_[a].kind == Atom::Kind::Input) sym[a] = atoms_[a].symbol, done[a] = true;
    std::string last_section;
    auto to_ex = [&](const Poly& p) {
      ex e = 0;
      for (const auto& [m, k] : p) {
        ex t = k;
        for (int id : m) t *= sym[id];
        e += t;
      }
      return e;
    };
    std::function<void(int, const std::string&)> visit = [&](int a, const std::string& user) {
      if (done[a]) return;
      done[a] = true;
      Atom& at = atoms_[a];
      // A dependency goes right before its user and is listed under the user's section.
      std::string section = user.empty() ? at.section : user;
      if (section.empty()) section = last_section;
      if (at.kind == Atom::Kind::Recip) {
        visit(at.base, section);
      } else {
        for (const auto& [m, k] : at.poly)
          for (int id : m) visit(id, section);
      }
      GiNaC::symbol t(prefix + std::to_string(out.body.size()));
      const ex rhs = at.kind == Atom::Kind::Recip ? GiNaC::pow(sym[at.base], -1) : to_ex(at.poly);
      std::string comment;
      if (section != last_section) comment = last_section = section;
      out.body.push_back({t, rhs, comment});
      sym[a] = t;
    };
    // Emit in the order of the original statements: an atom named later (a common product, a
    // factor) goes where its first user would go.
    const size_t n = atoms_.size();
    std::vector<size_t> rank(n);
    for (size_t a = 0; a < n; ++a) rank[a] = a < normalized_atoms_ ? a : n + n;
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t u = 0; u < n; ++u) {
        if (atoms_[u].kind == Atom::Kind::Input) continue;
        auto lower = [&](int d) {
          if (static_cast<size_t>(d) >= normalized_atoms_ && rank[d] > rank[u]) {
            rank[d] = rank[u];
            changed = true;
          }
        };
        if (atoms_[u].kind == Atom::Kind::Recip) lower(atoms_[u].base);
        else
          for (const auto& [m, k] : atoms_[u].poly)
            for (int id : m) lower(id);
      }
    }
    const std::vector<char> live = live_atoms();
    std::vector<int> order;
    for (size_t a = 0; a < n; ++a)
      if (live[a] && atoms_[a].kind != Atom::Kind::Input) order.push_back(static_cast<int>(a));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank[a] < rank[b]; });
    for (int a : order) visit(a, "");
    for (const Poly& o : outputs_) out.outputs.push_back(to_ex(o));
    return out;
  }

  const Program& p_;
  // A product with a sum of at most this many terms (all of degree 1) is distributed instead
  // of naming the sum: that can expose shared products, or only multiply the work.
  size_t distribute_;
  bool grouped_score_;  // see rescale()
  const std::vector<std::pair<ex, ex>>& unit_pairs_;
  std::vector<std::pair<int, int>> trig_;  // atom ids of unit_pairs_ (cos, sin)
  const CppPrinter printer_{{}};
  // Lookups only (never iterated): its hash order cannot reach the output.
  mutable std::unordered_map<ex, std::string, std::hash<ex>, GiNaC::ex_is_equal> order_keys_;
  std::vector<Atom> atoms_;
  size_t normalized_atoms_ = 0;
  std::map<std::string, int> input_of_;
  std::map<std::string, int> uses_;
  std::map<std::string, Poly> value_;
  std::map<Poly, int, PolyLess> sums_;
  std::map<int, int> recips_;
  std::vector<Poly> outputs_;
  std::string section_;
};

}  // namespace

void OptimizeStats::record(const std::string& pass, double seconds, long saved) {
  auto it = std::find_if(passes.begin(), passes.end(),
                         [&](const PassStats& p) { return p.name == pass; });
  if (it == passes.end()) it = passes.insert(passes.end(), PassStats{pass});
  it->runs += 1;
  it->seconds += seconds;
  it->saved += saved;
}

void OptimizeStats::merge(const OptimizeStats& other) {
  for (const PassStats& p : other.passes) {
    auto it = std::find_if(passes.begin(), passes.end(),
                           [&](const PassStats& q) { return q.name == p.name; });
    if (it == passes.end()) it = passes.insert(passes.end(), PassStats{p.name});
    it->runs += p.runs;
    it->seconds += p.seconds;
    it->saved += p.saved;
  }
  variants += other.variants;
}

std::vector<std::string> optimizer_passes() { return Optimizer::pass_names(); }

Program optimize(const Program& p, const std::string& prefix, const OptimizeOptions& opt) {
  // Which products are better distributed, and which scales are better, depends on the
  // program: every way, the cheapest kept (the first on a tie). At the default level, ways are
  // left out as programs grow (see OptimizeOptions): the grouped scores first (they win by
  // more than 2% only on small programs such as G), then distributing 2-term sums only.
  struct Way {
    bool grouped;
    size_t distribute;
  };
  const Way ways[] = {{false, 2}, {false, 3}, {true, 2}, {true, 3}};
  const size_t size = p.body.size();
  const bool max = opt.level == OptimizeLevel::Max;
  auto tried = [&](const Way& w) {
    if (max || size <= opt.all_ways_up_to) return true;
    if (w.grouped) return false;
    return size <= opt.two_ways_up_to || w.distribute == 3;
  };
  Program best;
  int best_cost = -1;
  for (const Way& w : ways) {
    if (!tried(w)) continue;
    Program candidate = Optimizer(p, w.distribute, w.grouped, opt.unit_pairs).run(prefix, opt.skip, opt.stats);
    if (opt.stats) opt.stats->variants += 1;
    const OpCount ops = count_ops(candidate);
    const int c = ops.mul + ops.add + ops.div;
    if (best_cost < 0 || c < best_cost) best = std::move(candidate), best_cost = c;
  }
  return best;
}

Program optimize(const Program& p, const std::string& prefix,
                 const std::vector<std::pair<ex, ex>>& unit_pairs) {
  OptimizeOptions opt;
  opt.unit_pairs = unit_pairs;
  opt.level = OptimizeLevel::Max;
  return optimize(p, prefix, opt);
}

}  // namespace symdyn
