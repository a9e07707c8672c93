// Pass "eliminate_aliases": a sum that is k times another atom is replaced by it.

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4f. a named sum that is k * another atom (left by the passes above) is replaced by it,
// unless that costs more multiplications where it is used than the one it costs itself ----
// `users`: every poly that has `a` (others are skipped as they contribute nothing).
bool Optimizer::kept_alias(int a, const numeric& k, const std::vector<Poly*>& users) {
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

void Optimizer::eliminate_aliases() {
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

}  // namespace symdyn::opt
