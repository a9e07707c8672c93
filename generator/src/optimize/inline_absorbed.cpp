// Pass "inline_absorbed": a named sum used only as a term of other sums goes back into them.

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4d'. a named sum used only as a term k * atom of other sums goes back into all of them
// where the users together grow by no more than its own cost: with t8 = 40.3 s2 + t6 used in
// t19 = t18 - 0.22 t6 + 0.56 t8 and in an output that also has t6, both users keep their
// length once t8's terms merge with theirs, and t8's own two operations go. ----
void Optimizer::inline_absorbed() {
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
      for (const Poly* p : users[a]) delta += inline_delta(*p, id);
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

}  // namespace symdyn::opt
