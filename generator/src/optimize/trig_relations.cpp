// Pass "trig_relations": cos^2 + sin^2 = 1 between named squares.

#include <optional>

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4d''. cos^2 + sin^2 = 1 between named squares: with t14 = (c2 qd0)^2, t84 = (s2 qd0)^2
// and t8 = qd0^2, a t84 + b t8 + ... is also (a + b) t8 - a t14 + ...; either form may let a
// named two-term sum take two of its terms (t14 + t15 is t16). Each sum takes the form, among
// those with one of the three coefficients zero, that is cheapest after that. ----
void Optimizer::trig_relations() {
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
  // The named two-term sums by their first monomial (as they are now: a sum's entry moves when
  // its own rewrite below changes it), each list in the order of `pairs`.
  std::map<Mono, std::vector<size_t>> by_first;
  std::vector<std::optional<Mono>> first_of(pairs.size());
  std::map<int, size_t> pair_index;
  for (size_t i = 0; i < pairs.size(); ++i) {
    first_of[i] = atoms_[pairs[i]].poly.begin()->first;
    by_first[*first_of[i]].push_back(i);
    pair_index.emplace(pairs[i], i);
  }
  // p with every pair x + y of a named two-term sum q = ax x + ay y that p has in proportion
  // replaced by q, the first such q in `pairs` each time.
  auto absorb = [&](Poly p, int self) {
    for (;;) {
      size_t first = pairs.size();
      for (const auto& [m, km] : p) {
        auto it = by_first.find(m);
        if (it == by_first.end()) continue;
        for (size_t i : it->second) {
          if (i >= first) break;
          const int q = pairs[i];
          const Poly& qp = atoms_[q].poly;
          if (q == self || qp.size() != 2) continue;  // (it may have changed in this sweep)
          const numeric& ax = qp.begin()->second;  // at x = m
          const auto& [y, ay] = *std::next(qp.begin());
          auto iy = p.find(y);
          if (iy == p.end() || km * ay != iy->second * ax) continue;
          first = i;
          break;
        }
      }
      if (first == pairs.size()) return p;
      const int q = pairs[first];
      const Poly& qp = atoms_[q].poly;
      const auto& [x, ax] = *qp.begin();
      const Mono y = std::next(qp.begin())->first;
      const numeric k = p.at(x) / ax;
      p.erase(x);
      p.erase(y);
      add_into(p, Mono{q}, k);
    }
  };
  // After the rewrite of sum `self` (now p): its entry in by_first follows.
  auto reindex = [&](int self, const Poly& p) {
    auto at = pair_index.find(self);
    if (at == pair_index.end()) return;
    const size_t i = at->second;
    const bool pair_now = p.size() == 2;
    if (first_of[i] && pair_now && *first_of[i] == p.begin()->first) return;
    if (first_of[i]) {
      auto& v = by_first[*first_of[i]];
      v.erase(std::find(v.begin(), v.end(), i));
      first_of[i].reset();
    }
    if (!pair_now) return;
    first_of[i] = p.begin()->first;
    auto& v = by_first[*first_of[i]];
    v.insert(std::lower_bound(v.begin(), v.end(), i), i);
  };
  // Values are what stay fixed here (every rewrite keeps each sum's value), so a
  // representation found above stays valid while the sums change.
  auto rewrite = [&](Poly& p, const std::string&, int self) {
    for (bool changed = true; changed;) {
      changed = false;
      std::optional<Poly> absorbed;  // absorb(p, self), made when first needed (p is unchanged)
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
          if (!absorbed) absorbed = absorb(p, self);
          Poly best = *absorbed;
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
    reindex(self, p);
  };
  for_each_sum(rewrite);
}

}  // namespace symdyn::opt
