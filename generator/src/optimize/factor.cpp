// Pass "factor": a x + a y -> a (x + y) where that saves multiplications.

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4. factoring: a x + a y -> a (x + y) ----
void Optimizer::factor_all() {
  for (size_t a = 0; a < atoms_.size(); ++a)
    if (atoms_[a].kind == Atom::Kind::Sum) factor(static_cast<int>(a));
  for (auto& out : outputs_) factor_poly(out, "");
}

void Optimizer::factor(int atom) {
  Poly p = atoms_[atom].poly;
  section_ = atoms_[atom].section;
  factor_poly(p, section_);
  atoms_[atom].poly = std::move(p);
}

void Optimizer::factor_poly(Poly& p, const std::string& section) {
  section_ = section;
  for (int guard = 0; guard < 64; ++guard) {
    std::map<int, int> count;
    for (const auto& [m, k] : p) {
      if (m.size() < 2) continue;
      std::set<int> distinct(m.begin(), m.end());
      for (int a : distinct) ++count[a];
    }
    int best = -1, best_n = 1;
    for (const auto& [a, n] : count)
      if (n > best_n) best_n = n, best = a;
    if (best < 0) return;
    Poly q, rest;
    for (const auto& [m, k] : p) {
      auto it = std::find(m.begin(), m.end(), best);
      if (m.size() >= 2 && it != m.end()) {
        Mono mm = m;
        mm.erase(mm.begin() + (it - m.begin()));
        add_into(q, mm, k);
      } else {
        add_into(rest, m, k);
      }
    }
    const numeric lead = q.begin()->second;
    const Poly qn = normalized(q);
    const bool exists = sums_.count(qn) > 0;
    Poly candidate = rest;
    add_into(candidate, Mono{best, -2}, lead);  // placeholder atom id -2 for the cost
    const int new_cost = cost(candidate) + (exists ? 0 : cost(qn));
    if (new_cost >= cost(p)) return;
    auto [k, id] = atomize(q);
    factor(id);  // the factor itself may factor further
    section_ = section;
    add_into(rest, mono_mul(Mono{best}, Mono{id}), k);
    p = std::move(rest);
  }
}

}  // namespace symdyn::opt
