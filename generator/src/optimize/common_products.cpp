// Pass "common_products": the pair of atoms in the most monomials is named, repeatedly.

#include <unordered_map>

#include "optimizer.hpp"

namespace symdyn::opt {

void Optimizer::common_pairs() {
  for (;;) {
    // How many monomials have each pair (a, b), a <= b, keyed a * 2^32 + b (the ranking below
    // orders them fully, so the table's order does not matter).
    std::unordered_map<unsigned long long, int> count;
    std::vector<unsigned long long> pairs;
    for (Poly* p : all_polys())
      for (const auto& [m, k] : *p) {
        if (m.size() < 2) continue;
        pairs.clear();
        for (size_t i = 0; i < m.size(); ++i)
          for (size_t j = i + 1; j < m.size(); ++j)
            pairs.push_back(static_cast<unsigned long long>(m[i]) << 32 | static_cast<unsigned>(m[j]));
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        for (unsigned long long pr : pairs) ++count[pr];
      }
    // The most frequent pairs first; in one round only pairs with no atom in common, so
    // that replacing one does not change the count of another.
    std::vector<std::pair<int, std::pair<int, int>>> ranked;
    for (const auto& [pr, n] : count)
      if (n >= 2)
        ranked.emplace_back(-n, std::make_pair(static_cast<int>(pr >> 32),
                                               static_cast<int>(pr & 0xffffffffu)));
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

// The pairs of one round have no atom in common, so each atom of a monomial is in at most one
// of them: a monomial with both atoms of a pair has one of each replaced by the pair's atom.
void Optimizer::replace_pairs(Poly& p, const std::map<int, std::pair<int, int>>& by_first) {
  Poly r;
  bool changed = false;
  std::vector<std::map<int, std::pair<int, int>>::const_iterator> hits;
  for (const auto& [m, k] : p) {
    hits.clear();
    if (m.size() >= 2)
      for (size_t i = 0; i < m.size(); ++i) {
        if (i > 0 && m[i] == m[i - 1]) continue;
        auto it = by_first.find(m[i]);
        if (it == by_first.end()) continue;
        const int second = it->second.first;  // (a, a): a^2 needs two
        const auto need = second == m[i] ? 2 : 1;
        if (std::count(m.begin(), m.end(), second) >= need) hits.push_back(it);
      }
    if (hits.empty()) {
      add_into(r, m, k);
      continue;
    }
    Mono mm = m;
    for (const auto& it : hits) {  // (first, (second, pair atom))
      mm.erase(std::find(mm.begin(), mm.end(), it->first));
      mm.erase(std::find(mm.begin(), mm.end(), it->second.first));
      mm.push_back(it->second.second);
    }
    std::sort(mm.begin(), mm.end());
    add_into(r, mm, k);
    changed = true;
  }
  if (changed) p = std::move(r);
}

}  // namespace symdyn::opt
