// Pass "common_products": the pair of atoms in the most monomials is named, repeatedly.

#include "optimizer.hpp"

namespace symdyn::opt {

void Optimizer::common_pairs() {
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

void Optimizer::replace_pairs(Poly& p, const std::map<int, std::pair<int, int>>& by_first) {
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

}  // namespace symdyn::opt
