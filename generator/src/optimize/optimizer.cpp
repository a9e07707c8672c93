// Atoms and the helpers every pass uses: naming a sum, walking the sums, liveness.

#include <stdexcept>

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- atoms ----
int Optimizer::new_atom(Atom a) {
  atoms_.push_back(std::move(a));
  return static_cast<int>(atoms_.size() - 1);
}

// Names the sum `p` (coefficient pulled out): returns (k, atom) with p = k * atom.
std::pair<numeric, int> Optimizer::atomize(const Poly& p) {
  if (p.empty()) throw std::logic_error("optimize: naming an empty sum");
  if (p.size() == 1 && p.begin()->first.size() == 1)
    return {p.begin()->second, p.begin()->first[0]};
  const numeric lead = p.begin()->second;
  const Poly q = normalized(p);
  auto it = sums_.find(q);
  if (it != sums_.end()) return {lead / atoms_[it->second].scale, it->second};
  Atom a;
  a.kind = Atom::Kind::Sum;
  a.poly = q;
  a.section = section_;
  const int id = new_atom(std::move(a));
  sums_.emplace(q, id);
  return {lead, id};
}

// ---- 3. common products ----
std::vector<Poly*> Optimizer::all_polys() {
  std::vector<Poly*> v;
  for (auto& a : atoms_)
    if (a.kind == Atom::Kind::Sum) v.push_back(&a.poly);
  for (auto& o : outputs_) v.push_back(&o);
  return v;
}

// Applies f(poly, section, self) to every named sum (moved out of atoms_ meanwhile: f may name
// new atoms) and to every output (self -1).
void Optimizer::for_each_sum(const std::function<void(Poly&, const std::string&, int)>& f) {
  for (size_t a = 0; a < atoms_.size(); ++a)
    if (atoms_[a].kind == Atom::Kind::Sum) {
      // Moved out while f works on it: f may name new atoms, and atoms_ may then move. No pass
      // reads the sum's own entry (or its section) meanwhile (a sum never uses itself).
      Poly poly = std::move(atoms_[a].poly);
      std::string section = std::move(atoms_[a].section);
      f(poly, section, static_cast<int>(a));
      atoms_[a].poly = std::move(poly);
      atoms_[a].section = std::move(section);
    }
  for (auto& out : outputs_) f(out, "", -1);
}

// p with its term k * atom `id` replaced by k times the atom's terms.
Poly Optimizer::inlined(const Poly& p, int id) const {
  Poly r = p;
  const numeric k = p.at(Mono{id});
  r.erase(Mono{id});
  for (const auto& [m, k2] : atoms_[id].poly) add_into(r, m, k * k2);
  return r;
}

// cost(inlined(p, id)) - cost(p), without making it, and without a walk over p: only the
// terms that the inlining touches (p's term in id and those of id's sum) are looked at.
int Optimizer::inline_delta(const Poly& p, int id) const {
  const Mono self{id};
  const numeric k = p.at(self);
  const long size = static_cast<long>(p.size());
  long terms = size - 1;
  int delta = -term_cost(self, k);
  for (const auto& [m, k2] : atoms_[id].poly) {
    const numeric add = k * k2;
    auto it = m == self ? p.end() : p.find(m);
    if (it == p.end()) {
      delta += term_cost(m, add);
      ++terms;
      continue;
    }
    const numeric merged = it->second + add;
    delta -= term_cost(m, it->second);
    if (merged.is_zero()) --terms;
    else delta += term_cost(m, merged);
  }
  // The additions: terms - 1 instead of size - 1 (nothing at all when every term cancels).
  return terms > 0 ? delta + static_cast<int>(terms - size) : -cost(p);
}

// uses[x] += delta for every atom x in p's monomials.
void Optimizer::tally(const Poly& p, std::vector<int>& uses, int delta) {
  for (const auto& [m, k] : p)
    for (int x : m) uses[x] += delta;
}

// The atoms the outputs reach (what emit() keeps).
std::vector<char> Optimizer::live_atoms() const {
  std::vector<char> live(atoms_.size(), 0);
  std::function<void(int)> mark = [&](int a) {
    if (live[a]) return;
    live[a] = 1;
    if (atoms_[a].kind == Atom::Kind::Recip) mark(atoms_[a].base);
    else if (atoms_[a].kind == Atom::Kind::Sum)
      for (const auto& [m, k] : atoms_[a].poly)
        for (int id : m) mark(id);
  };
  for (const Poly& o : outputs_)
    for (const auto& [m, k] : o)
      for (int id : m) mark(id);
  return live;
}

// What the program would cost if emitted now: the live sums, the reciprocals and the outputs.
long Optimizer::live_cost() const {
  const std::vector<char> live = live_atoms();
  long c = 0;
  for (size_t a = 0; a < atoms_.size(); ++a) {
    if (!live[a]) continue;
    if (atoms_[a].kind == Atom::Kind::Sum) c += cost(atoms_[a].poly);
    if (atoms_[a].kind == Atom::Kind::Recip) c += 1;
  }
  for (const Poly& o : outputs_) c += cost(o);
  return c;
}

// ---- 4f'. a named sum used once, as k * atom, is put back into its user when the user then
// factors better: k (c2 a - s2 b) + k' c2 d -> c2 (k a + k' d) - k s2 b ----
// What the sums named since atom `before` cost.
int Optimizer::new_atoms_cost(size_t before) const {
  int c = 0;
  for (size_t a = before; a < atoms_.size(); ++a)
    if (atoms_[a].kind == Atom::Kind::Sum) c += cost(atoms_[a].poly);
  return c;
}

}  // namespace symdyn::opt
