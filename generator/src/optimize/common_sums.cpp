// Pass "common_sums": a pair of terms recurring in several sums is named.

#include <cmath>
#include <unordered_map>

#include "optimizer.hpp"

namespace symdyn::opt {

void Optimizer::common_sums() {
  // A pair of monomials (by their index in this round) and the ratio of their coefficients,
  // rounded so that equal exact ratios made from different coefficients meet (the match is
  // checked exactly before a pair is replaced).
  struct Key {
    int a, b;
    double ratio;
    bool operator==(const Key& o) const { return a == o.a && b == o.b && ratio == o.ratio; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<double>()(k.ratio) ^ (static_cast<size_t>(k.a) * 0x9e3779b97f4a7c15ULL) ^
             (static_cast<size_t>(k.b) << 32);
    }
  };
  struct Entry {
    int count = 0;
    const numeric* ka = nullptr;  // the first pair's coefficients: the exact ratio kb / ka
    const numeric* kb = nullptr;
  };
  auto rounded = [](double r) {
    int e;
    const double f = std::frexp(r, &e);
    return std::ldexp(std::round(f * 0x1p40) / 0x1p40, e);
  };
  for (int round = 0; round < 100; ++round) {
    std::map<Mono, int> ids;
    std::vector<const Mono*> mono_of;
    std::vector<std::vector<int>> polys_with;  // monomial -> the polys that have it
    std::unordered_map<Key, Entry, KeyHash> count;
    std::vector<int> indices;
    for (size_t a = 0; a < atoms_.size(); ++a)
      if (atoms_[a].kind == Atom::Kind::Sum) indices.push_back(static_cast<int>(a));
    for (size_t o = 0; o < outputs_.size(); ++o) indices.push_back(-1 - static_cast<int>(o));
    struct Term {
      int mono;
      double k;
      const numeric* exact;
    };
    std::vector<Term> terms;
    for (int index : indices) {
      terms.clear();
      for (const auto& [m, k] : poly_at(index)) {
        if (m.empty()) continue;
        auto [it, fresh] = ids.emplace(m, static_cast<int>(ids.size()));
        if (fresh) {
          mono_of.push_back(&it->first);
          polys_with.emplace_back();
        }
        polys_with[it->second].push_back(index);
        terms.push_back({it->second, symdyn::to_double(k), &k});
      }
      for (size_t i = 0; i < terms.size(); ++i)
        for (size_t j = i + 1; j < terms.size(); ++j) {
          Entry& e = count[Key{terms[i].mono, terms[j].mono, rounded(terms[j].k / terms[i].k)}];
          if (e.count++ == 0) e.ka = terms[i].exact, e.kb = terms[j].exact;
        }
    }
    // The most frequent first (ties by monomials, then ratio); in one round only pairs with no
    // monomial in common, so that replacing one does not change the count of another.
    struct Ranked {
      int count, a, b;
      numeric ratio;
    };
    std::vector<Ranked> ranked;
    for (const auto& [key, e] : count)
      if (e.count >= 2) ranked.push_back({e.count, key.a, key.b, *e.kb / *e.ka});
    if (ranked.empty()) return;
    std::sort(ranked.begin(), ranked.end(), [&](const Ranked& x, const Ranked& y) {
      if (x.count != y.count) return x.count > y.count;
      if (x.a != y.a) return *mono_of[x.a] < *mono_of[y.a];
      if (x.b != y.b) return *mono_of[x.b] < *mono_of[y.b];
      return x.ratio < y.ratio;
    });
    std::vector<char> taken(mono_of.size(), 0);
    for (const Ranked& key : ranked) {
      if (taken[key.a] || taken[key.b]) continue;
      taken[key.a] = taken[key.b] = 1;
      const Mono ma = *mono_of[key.a], mb = *mono_of[key.b];
      Poly q;
      add_into(q, ma, 1);
      add_into(q, mb, key.ratio);
      section_.clear();
      const auto [lead, id] = atomize(q);  // lead is 1: ma is q's first monomial
      for (int index : polys_with[key.a]) {
        if (index == id) continue;
        Poly& p = poly_at(index);
        auto ia = p.find(ma), ib = p.find(mb);
        if (ia == p.end() || ib == p.end() || ib->second != ia->second * key.ratio) continue;
        const numeric k = ia->second * lead;
        p.erase(ma);
        p.erase(mb);
        add_into(p, Mono{id}, k);
      }
    }
  }
}

}  // namespace symdyn::opt
