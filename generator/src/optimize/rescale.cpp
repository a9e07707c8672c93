// Passes "rescale" and "rescale_pairs": a named sum kept as lambda times a sum whose
// coefficients, and those of its uses, are mostly +-1 or equal.

#include <cmath>
#include <limits>
#include <unordered_map>

#include "optimizer.hpp"

namespace symdyn::opt {

namespace {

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
  if (power == 1) return k * lambda;  // the usual powers first; the same roundings as the loops
  if (power == -1) return k / lambda;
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

// Whether a sorted vector has a value within 1e-12 of x (count_near(sorted, x) > 0); short
// vectors, the usual, by a scan.
bool has_near(const std::vector<double>& sorted, double x) {
  if (sorted.size() > 8) return count_near(sorted, x) > 0;
  const double from = x * (1 - 1e-12);
  for (double v : sorted)
    if (v >= from) return near(v, x);
  return false;
}

// How many distinct magnitudes other than 1 the sum has once scaled by lambda. Equal magnitudes
// count once, since group_coefficients() makes them share one multiplication.
int distinct_magnitudes(const ScaledSum& sum, double lambda, std::vector<double>& seen) {
  int count = static_cast<int>(sum.fixed.size());
  if (!sum.divided.empty())  // k / lambda is 1 for the k near lambda
    count += sum.divided_distinct - (count_near(sum.divided, lambda) > 0 ? 1 : 0);
  if (sum.moving.size() <= 12) {  // most sums: a few moving terms, compared pairwise
    double few[12];
    int kept = 0, distinct = 0;
    for (const auto& [k, power] : sum.moving) {
      const double x = scaled(k, power, lambda);
      if (is_unit(x) || has_near(sum.fixed, x)) continue;
      bool repeated = false;
      for (int j = 0; j < kept && !repeated; ++j) repeated = near(x, few[j]);
      distinct += !repeated;
      few[kept++] = x;
    }
    return count + distinct;
  }
  seen.clear();
  for (const auto& [k, power] : sum.moving) {
    const double x = scaled(k, power, lambda);
    if (!is_unit(x) && !has_near(sum.fixed, x)) seen.push_back(x);
  }
  if (seen.size() <= 12) {  // as above
    int distinct = 0;
    for (size_t i = 0; i < seen.size(); ++i)
      distinct += std::none_of(seen.begin(), seen.begin() + static_cast<long>(i),
                               [&](double y) { return near(seen[i], y); });
    return count + distinct;
  }
  merge_sorted(seen);
  return count + static_cast<int>(seen.size());
}

// What distinct_magnitudes() is at least, for any lambda: the terms that do not move, and the
// sum's own terms but one.
int least_score(const ScaledSum& sum) {
  return static_cast<int>(sum.fixed.size()) + std::max(sum.divided_distinct - 1, 0);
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
  auto less = [](const Candidate& x, const Candidate& y) { return x.value < y.value; };
  if (c.size() <= 32) {  // insertion sort, stable as stable_sort, without its buffer
    for (size_t i = 1; i < c.size(); ++i)
      for (size_t j = i; j > 0 && less(c[j], c[j - 1]); --j) std::swap(c[j], c[j - 1]);
  } else {
    std::stable_sort(c.begin(), c.end(), less);
  }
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
      for (const auto& [m, k] : p) v.push_back(std::fabs(symdyn::to_double(k)));
      it = cache_.emplace(&p, std::move(v)).first;
    }
    return it->second;
  }
  void drop(const void* p) { cache_.erase(p); }

 private:
  std::unordered_map<const void*, std::vector<double>> cache_;
};

}  // namespace

// ---- 4b. scaling: a named sum is stored as lambda * sum so that most coefficients, in it and
// where it is used, are +-1 (each other coefficient costs a multiplication) ----
void Optimizer::rescale() {
  const size_t n = atoms_.size();
  // Occurrences of each atom: (poly, term) pairs, once per term.
  std::vector<std::vector<std::pair<Poly*, Poly::iterator>>> occ(n);
  const std::vector<Poly*> every = all_polys();
  {
    std::vector<int> count(n, 0);  // counted first: each list allocated once
    for (const Poly* p : every)
      for (const auto& [m, k] : *p) {
        int prev = -1;
        for (int id : m)
          if (id != prev) ++count[id], prev = id;
      }
    for (size_t a = 0; a < n; ++a) occ[a].reserve(count[a]);
  }
  for (Poly* p : every)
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
  // Runs of this pass in a row (pipeline.cpp): an atom whose sum and users are as they were
  // when the last run tried it gets the same answer, no change, and is not tried again.
  RescaleMemo& memo = rescale_memo_;
  if (!memo.valid || memo.tried.size() != n) {  // (rescale names no atoms; kept safe anyway)
    memo.tried.assign(n, -1);
    memo.changed_at.clear();
  }
  auto changed_since = [&](const Poly* p, long t) {
    auto it = memo.changed_at.find(p);
    return it != memo.changed_at.end() && it->second >= t;
  };
  for (size_t a = 0; a < n; ++a) {
    if (atoms_[a].kind != Atom::Kind::Sum || occ[a].empty() || reciprocated[a]) continue;
    const int id = static_cast<int>(a);
    Poly& own = atoms_[a].poly;
    users.clear();
    for (const auto& [p, it] : occ[a])
      if (std::find(users.begin(), users.end(), p) == users.end()) users.push_back(p);
    const long now = ++memo.clock;
    const long before = memo.tried[a];
    memo.tried[a] = now;
    if (before >= 0 && !changed_since(&own, before) &&
        std::none_of(users.begin(), users.end(), [&](const Poly* p) { return changed_since(p, before); }))
      continue;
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
      const double k = std::fabs(symdyn::to_double(it->second));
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
    // The sums are reused from atom to atom (their vectors keep their storage).
    size_t used = 0;
    auto next_sum = [&]() -> ScaledSum& {
      if (used == sums.size()) sums.emplace_back();
      ScaledSum& t = sums[used++];
      t.fixed.clear();
      t.moving.clear();
      t.divided.clear();
      t.divided_distinct = 0;
      return t;
    };
    ScaledSum& own_sum = next_sum();
    {
      const auto& m_own = mags.of(own);
      std::vector<double> divided;
      size_t i = 0;
      for (const auto& [m, k] : own) {
        if (!m.empty()) divided.push_back(m_own[i]);
        ++i;
      }
      set_divided(own_sum, std::move(divided));
    }
    for (const Poly* p : users) {
      ScaledSum& t = next_sum();
      const auto& m_p = mags.of(*p);
      size_t i = 0;
      for (const auto& [m, k] : *p) {
        const int mult = static_cast<int>(std::count(m.begin(), m.end(), id));
        if (mult > 0) t.moving.emplace_back(m_p[i], mult);
        else if (!m.empty() && grouped_score_) t.fixed.push_back(m_p[i]);
        ++i;
      }
      merge_fixed(t.fixed);
    }
    const auto scored_end = sums.begin() + static_cast<long>(used);
    // The score at lambda, or `bound` as soon as it cannot be below it (each sum adds at least
    // its least_score).
    int least = 0;
    if (grouped_score_)
      for (auto t = sums.begin(); t != scored_end; ++t) least += least_score(*t);
    auto score = [&](double lambda, int bound) {
      int c = 0, rest = least;
      for (auto it = sums.begin(); it != scored_end; ++it) {
        const ScaledSum& t = *it;
        if (grouped_score_) {
          rest -= least_score(t);
          c += distinct_magnitudes(t, lambda, seen);
        } else {
          c += non_unit_terms(t, lambda);
        }
        if (c + rest >= bound) return bound;
      }
      return c;
    };
    const Candidate* best = nullptr;
    int best_score = score(1.0, std::numeric_limits<int>::max());
    if (best_score == 0) continue;
    for (const Candidate& l : candidates) {
      if (l.value == 0) continue;
      const int sc = score(l.value, best_score);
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
    memo.changed_at[&own] = now;
    for (const Poly* p : users) {
      mags.drop(p);
      memo.changed_at[p] = now;
    }
  }
  memo.valid = true;  // until another pass runs
  keys_stale_ = true;  // rebuilt before the next pass that looks sums up (pipeline.cpp)
}

// Rescaling an atom changes what every key that mentions it means: the keys are rebuilt
// from the sums as they now are.
void Optimizer::rebuild_keys() {
  const size_t n = atoms_.size();
  sums_.clear();
  for (size_t a = 0; a < n; ++a) {
    if (atoms_[a].kind != Atom::Kind::Sum || atoms_[a].poly.empty()) continue;
    if (sums_.emplace(normalized(atoms_[a].poly), static_cast<int>(a)).second)
      atoms_[a].scale = atoms_[a].poly.begin()->second;
  }
}

// ---- 4b'. scaling two atoms together: a sum and one of its users (or of the atoms it uses) get
// the same lambda, so the coefficient between them stays and those around both change. This
// finds what one atom at a time cannot: a unit coefficient that only pays off when its
// neighbour moves too. Scored like rescale() with grouped_score_ (equal magnitudes in a sum
// count once). The moves: a with each neighbour, then a with all of them (the star; skipped when
// it has more than star_atoms_ atoms, if that is set). ----
void Optimizer::rescale_pairs() {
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
  // A pair move is met twice, from each of its atoms. The second time it is skipped unless a
  // poly it reads has changed since the first (moves are a function of those polys alone, and
  // few change anything): the time of each move, when each poly last changed, and when each pair
  // was last tried.
  long clock = 0;
  std::unordered_map<const Poly*, long> changed_at;
  std::unordered_map<long, long> pair_tried;
  auto unchanged_since = [&](const std::vector<int>& S, long t) {
    for (int s : S) {
      auto it = changed_at.find(&atoms_[s].poly);
      if (it != changed_at.end() && it->second >= t) return false;
      for (const Poly* p : users[s]) {
        auto jt = changed_at.find(p);
        if (jt != changed_at.end() && jt->second >= t) return false;
      }
    }
    return true;
  };
  Magnitudes mags;
  std::vector<double> seen;
  std::vector<Poly*> polys;
  std::vector<char> owned;
  std::vector<ScaledSum> sums;
  std::vector<const ScaledSum*> scored;
  std::vector<Candidate> candidates;
  // Per atom: its partners, and its moves (each pair, then the star), reused from atom to atom.
  std::vector<int> partners, star;
  std::vector<std::vector<int>> moves;
  size_t move_count = 0;
  auto add_move = [&](auto first, auto last) {
    if (move_count == moves.size()) moves.emplace_back();
    moves[move_count++].assign(first, last);
  };
  for (size_t a = 0; a < n; ++a) {
    if (fixed[a]) continue;
    partners.clear();
    for (const auto& [m, k] : atoms_[a].poly)
      for (int id : m) partners.push_back(id);
    for (const Poly* p : users[a]) partners.push_back(owner_of(p));
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    move_count = 0;
    star.assign(1, static_cast<int>(a));
    for (int b : partners) {
      if (b < 0 || fixed[b] || b == static_cast<int>(a)) continue;
      const int pair[2] = {std::min(static_cast<int>(a), b), std::max(static_cast<int>(a), b)};
      add_move(pair, pair + 2);
      star.push_back(b);
    }
    std::sort(star.begin(), star.end());
    if (star.size() > 2 && (star_atoms_ == 0 || star.size() <= star_atoms_))
      add_move(star.begin(), star.end());
    for (size_t mi = 0; mi < move_count; ++mi) {
      const std::vector<int>& S = moves[mi];
      const long now = ++clock;
      if (S.size() == 2) {
        const long key = static_cast<long>(S[0]) * static_cast<long>(n) + S[1];
        auto [it, first] = pair_tried.emplace(key, now);
        if (!first) {
          const long before = it->second;
          it->second = now;
          if (unchanged_since(S, before)) continue;
        }
      }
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
      if (sums.size() < polys.size()) sums.resize(polys.size());
      for (size_t i = 0; i < polys.size(); ++i) {
        sums[i].fixed.clear();
        sums[i].moving.clear();
      }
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
      // A sum with no moving term adds the same to every score: left out.
      scored.clear();
      for (size_t i = 0; i < polys.size(); ++i)
        if (!sums[i].moving.empty()) scored.push_back(&sums[i]);
      int least = 0;
      for (const ScaledSum* t : scored) least += least_score(*t);
      auto score = [&](double l, int bound) {  // as in rescale()
        int c = 0, rest = least;
        for (const ScaledSum* t : scored) {
          rest -= least_score(*t);
          c += distinct_magnitudes(*t, l, seen);
          if (c + rest >= bound) return bound;
        }
        return c;
      };
      int best_score = score(1.0, std::numeric_limits<int>::max());
      const Candidate* best = nullptr;
      for (const Candidate& l : candidates) {
        const int sc = score(l.value, best_score);
        if (sc < best_score) best_score = sc, best = &l;
      }
      const numeric lambda = best ? best->exact() : numeric(1);
      if (lambda != 1) {
        for (size_t i = 0; i < polys.size(); ++i) {
          for (auto& [m, k] : *polys[i])
            k = k * ex_to<numeric>(GiNaC::pow(lambda, power(owned[i], m)));
          mags.drop(polys[i]);
          changed_at[polys[i]] = now;
        }
      }
      for (int id : S) in_set[id] = 0;
    }
  }
  keys_stale_ = true;  // rebuilt before the next pass that looks sums up (pipeline.cpp)
}

}  // namespace symdyn::opt
