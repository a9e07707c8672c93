// Pass "group_coefficients": k a + k b - k c -> k (a + b - c).

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4c. equal coefficients: k a + k b - k c -> k (a + b - c), one multiplication for the
// group instead of one per term (the group is a named sum, shared where it recurs) ----
void Optimizer::group_coefficients() {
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

}  // namespace symdyn::opt
