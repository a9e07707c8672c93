// Pass "fold_single_use": a sum used once goes back into its user when the user then factors.

#include "optimizer.hpp"

namespace symdyn::opt {

void Optimizer::fold_single_use() {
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

}  // namespace symdyn::opt
