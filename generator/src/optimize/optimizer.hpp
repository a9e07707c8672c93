#pragma once
// The optimizer's working state, shared by its passes (symdyn/optimize.hpp says what they do).
// Internal to the generator library. Each pass is one file in this folder, a member function of
// Optimizer; pipeline.cpp lists them in the order they run and times them.

#include <ginac/ginac.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "symdyn/cpp_printer.hpp"
#include "symdyn/optimize.hpp"
#include "mono.hpp"
#include "node_pool.hpp"

namespace symdyn::opt {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

// monomial -> coefficient; {} is the constant term
using Poly = std::map<Mono, numeric, std::less<Mono>, PoolAllocator<std::pair<const Mono, numeric>>>;

// A hash of a sum, for the table of named sums (looked up, never iterated in an order that
// matters).
struct PolyHash {
  size_t operator()(const Poly& p) const {
    size_t h = p.size();
    for (const auto& [m, k] : p) {
      for (int id : m) h = h * 1000003u + static_cast<size_t>(id);
      h = (h ^ k.gethash()) * 0x9E3779B97F4A7C15ull;
    }
    return h;
  }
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

inline void add_into(Poly& p, const Mono& m, const numeric& k) {
  if (k.is_zero()) return;
  auto it = p.find(m);
  if (it == p.end()) {
    p.emplace(m, k);
  } else {
    it->second += k;
    if (it->second.is_zero()) p.erase(it);
  }
}

inline Poly constant(const numeric& k) {
  Poly p;
  add_into(p, {}, k);
  return p;
}

inline Mono mono_mul(const Mono& a, const Mono& b) {
  Mono m;
  m.reserve(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(m));
  return m;
}

inline int degree(const Poly& p) {
  int d = 0;
  for (const auto& [m, k] : p) d = std::max(d, static_cast<int>(m.size()));
  return d;
}

// Cost of evaluating p as written: additions between terms, multiplications inside monomials
// and by non-unit coefficients.
// What one term costs besides the addition that joins it to the others.
inline int term_cost(const Mono& m, const numeric& k) {
  if (m.empty()) return 0;
  return static_cast<int>(m.size()) - 1 + (k != 1 && k != -1 ? 1 : 0);
}

inline int cost(const Poly& p) {
  if (p.empty()) return 0;
  int c = static_cast<int>(p.size()) - 1;
  for (const auto& [m, k] : p) c += term_cost(m, k);
  return c;
}

// p / its leading coefficient (the key of a named sum). Exact; the common cases (a lead of +-1,
// a term equal to +-the lead) need no division.
inline Poly normalized(const Poly& p) {
  Poly q;
  if (p.empty()) return q;
  const numeric lead = p.begin()->second;
  const bool one = lead == 1, minus_one = lead == -1;
  for (const auto& [m, k] : p) {
    numeric v = one ? k : minus_one ? -k : k == lead ? numeric(1) : k == -lead ? numeric(-1) : k / lead;
    q.emplace_hint(q.end(), m, std::move(v));
  }
  return q;
}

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
  // The printed operands normalize() orders by (see ordered_operands): the same for every way
  // a program is optimized, so optimize() shares one table between them.
  using OrderKeys = std::unordered_map<ex, std::string, std::hash<ex>, GiNaC::ex_is_equal>;

  Optimizer(const Program& p, size_t distribute, bool grouped_score,
            const std::vector<std::pair<ex, ex>>& unit_pairs, OrderKeys& order_keys)
      : p_(p), distribute_(distribute), grouped_score_(grouped_score), unit_pairs_(unit_pairs),
        order_keys_(order_keys) {}

  // The passes, in the order they run. A pass may run several times: what one exposes the next
  // takes (scales make coefficients equal, grouping them changes the best scales).
  using PassFn = void (Optimizer::*)();
  struct Pass {
    const char* name;
    PassFn run;
  };
  static const std::vector<Pass>& pipeline();

  // The passes from..to (indices into pipeline()), then the final program.
  void run_passes(size_t from, size_t to, const std::set<std::string>& skip, OptimizeStats* stats);
  Program finish(const std::string& prefix, OptimizeStats* stats);
  Program run(const std::string& prefix, const std::set<std::string>& skip, OptimizeStats* stats) {
    run_passes(0, pipeline().size(), skip, stats);
    return finish(prefix, stats);
  }
  // The passes before this index do not read the scale score: ways that differ only in it can
  // share them (an Optimizer copied after them, then set_grouped_score()).
  static size_t score_free_passes();
  void set_grouped_score(bool grouped) { grouped_score_ = grouped; }
  // rescale_pairs: star moves of at most this many atoms (0: any).
  void set_star_atoms(size_t limit) { star_atoms_ = limit; }
  // run_passes leaves out the first run of rescale_pairs.
  void skip_first_rescale_pairs() { pairs_to_skip_ = 1; }

  static std::vector<std::string> pass_names();

 private:
  // ---- atoms and walks over the sums (optimizer.cpp) ----
  int new_atom(Atom a);
  // Names the sum p (its leading coefficient pulled out): (k, atom) with p = k * atom.
  std::pair<numeric, int> atomize(const Poly& p);
  std::vector<Poly*> all_polys();  // every named sum, then every output
  // Polys by index, stable while new atoms are named: an atom's index, or -1 - the output's.
  Poly& poly_at(int index) { return index >= 0 ? atoms_[index].poly : outputs_[-1 - index]; }
  // f(poly, section, self) on every named sum (taken out of atoms_ meanwhile) and output (self -1).
  void for_each_sum(const std::function<void(Poly&, const std::string&, int)>& f);
  Poly inlined(const Poly& p, int id) const;  // p with its term k * id replaced by id's terms
  int inline_delta(const Poly& p, int id) const;  // cost(inlined(p, id)) - cost(p)
  static void tally(const Poly& p, std::vector<int>& uses, int delta);
  std::vector<char> live_atoms() const;       // what the outputs reach
  long live_cost() const;                     // operations if emitted now
  int new_atoms_cost(size_t before) const;    // of the sums named since atom `before`

  // ---- the passes, one file each (pipeline() lists their order) ----
  void normalize();           // normalize.cpp
  void common_pairs();        // common_products.cpp
  void factor_all();          // factor.cpp
  void rescale();             // rescale.cpp
  void rescale_pairs();       // rescale.cpp
  void group_coefficients();  // group_coefficients.cpp
  void inline_cancelling();   // inline_cancelling.cpp
  void common_sums();         // common_sums.cpp
  void fold_single_use();     // fold_single_use.cpp
  void eliminate_aliases();   // eliminate_aliases.cpp
  void inline_absorbed();     // inline_absorbed.cpp
  void trig_relations();      // trig_relations.cpp
  Program emit(const std::string& prefix);  // emit.cpp: the final straight-line program

  // ---- parts of the passes ----
  // normalize.cpp
  void count_uses(const ex& e, std::map<std::string, ex>& by_name);
  void index_inputs();
  void normalize_all();
  Poly norm(const ex& e);
  Poly norm_terms(const ex& e);
  Poly multiply(std::vector<Poly> factors);
  std::vector<ex> ordered_operands(const ex& e) const;
  Mono expand_monomials(const Mono& m, numeric& k) const;  // also trig_relations
  void reduce_trig(Poly& p) const;
  void reduce_trig_terms(Poly& p) const;
  // common_products.cpp
  static void replace_pairs(Poly& p, const std::map<int, std::pair<int, int>>& by_first);
  // factor.cpp (factor_poly also serves fold_single_use)
  void factor(int atom);
  void factor_poly(Poly& p, const std::string& section);
  // rescale.cpp: rescaling changes what the keys of sums_ mean; rebuild_keys() makes them anew.
  // The rescale passes neither look sums up nor name any, so a run of them rebuilds only once,
  // before the next other pass (keys_stale_).
  void rebuild_keys();
  // eliminate_aliases.cpp
  bool kept_alias(int a, const numeric& k, const std::vector<Poly*>& users);

  const Program& p_;
  // A product with a sum of at most this many terms (all of degree 1) is distributed instead
  // of naming the sum: that can expose shared products, or only multiply the work.
  size_t distribute_;
  bool grouped_score_;  // see rescale()
  size_t star_atoms_ = 0;  // see set_star_atoms()
  int pairs_to_skip_ = 0;  // see skip_first_rescale_pairs()
  const std::vector<std::pair<ex, ex>>& unit_pairs_;
  std::vector<std::pair<int, int>> trig_;  // atom ids of unit_pairs_ (cos, sin)
  const CppPrinter printer_{{}};
  // Lookups only (never iterated): its hash order cannot reach the output.
  OrderKeys& order_keys_;
  std::vector<Atom> atoms_;
  size_t normalized_atoms_ = 0;
  // By name; lookups only (never iterated).
  std::unordered_map<std::string, int> input_of_;
  std::unordered_map<std::string, int> uses_;
  std::unordered_map<std::string, Poly> value_;
  std::unordered_map<Poly, int, PolyHash> sums_;
  bool keys_stale_ = false;
  // rescale(): when each atom was last tried and each poly last changed, kept between runs of
  // the pass in a row (run_passes() drops it when another pass runs).
  struct RescaleMemo {
    bool valid = false;
    long clock = 0;
    std::vector<long> tried;
    std::unordered_map<const Poly*, long> changed_at;
  };
  RescaleMemo rescale_memo_;
  std::map<int, int> recips_;
  std::vector<Poly> outputs_;
  std::string section_;
};

}  // namespace symdyn::opt
