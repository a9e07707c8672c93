// Pass "group_coefficients": k a + k b - k c -> k (a + b - c).

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4c. equal coefficients: k a + k b - k c -> k (a + b - c), one multiplication for the
// group instead of one per term (the group is a named sum, shared where it recurs) ----
void Optimizer::group_coefficients() {
  // The terms with a coefficient other than +-1, by magnitude (stable: in the sum's order within
  // one magnitude); the largest group of equal magnitudes is taken, the smallest magnitude on a
  // tie.
  std::vector<std::pair<numeric, const Mono*>> terms;
  std::vector<Mono> best;
  auto group = [&](Poly& p, const std::string& section, int self) {
    for (int guard = 0; guard < 16; ++guard) {
      terms.clear();
      for (const auto& [m, k] : p)
        if (!m.empty() && k != 1 && k != -1) terms.emplace_back(k.is_negative() ? -k : k, &m);
      if (terms.size() < 2) return;
      std::stable_sort(terms.begin(), terms.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      size_t best_from = 0, best_size = 0;
      for (size_t i = 0; i < terms.size();) {
        size_t j = i + 1;
        while (j < terms.size() && terms[j].first == terms[i].first) ++j;
        if (j - i >= 2 && j - i > best_size) best_from = i, best_size = j - i;
        i = j;
      }
      if (best_size == 0) return;
      const numeric best_k = terms[best_from].first;
      best.clear();
      for (size_t i = best_from; i < best_from + best_size; ++i) best.push_back(*terms[i].second);
      Poly q;
      for (const Mono& m : best) q.emplace(m, p.at(m) / best_k);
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
      for (const Mono& m : best) p.erase(m);
      add_into(p, Mono{id}, k * best_k);
    }
  };
  for_each_sum(group);
}

}  // namespace symdyn::opt
