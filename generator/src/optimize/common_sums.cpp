// Pass "common_sums": a pair of terms recurring in several sums is named.

#include <cmath>

#include "optimizer.hpp"

namespace symdyn::opt {

void Optimizer::common_sums() {
  // A pair of monomials (by their index in this round) and the ratio of their coefficients,
  // rounded so that equal exact ratios made from different coefficients meet (the match is
  // checked exactly before a pair is replaced). Every occurrence is listed and the list sorted:
  // equal pairs are then neighbours, the first occurrence (seq) first, whose coefficients give the
  // exact ratio kb / ka.
  struct Occurrence {
    int a, b;
    double ratio;
    unsigned seq;
    const numeric* ka;
    const numeric* kb;
  };
  std::vector<Occurrence> occurrences;
  auto rounded = [](double r) {
    int e;
    const double f = std::frexp(r, &e);
    return std::ldexp(std::round(f * 0x1p40) / 0x1p40, e);
  };
  for (int round = 0; round < 100; ++round) {
    std::map<Mono, int> ids;
    std::vector<const Mono*> mono_of;
    std::vector<std::vector<int>> polys_with;  // monomial -> the polys that have it
    occurrences.clear();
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
        for (size_t j = i + 1; j < terms.size(); ++j)
          occurrences.push_back({terms[i].mono, terms[j].mono, rounded(terms[j].k / terms[i].k),
                                 static_cast<unsigned>(occurrences.size()), terms[i].exact,
                                 terms[j].exact});
    }
    std::sort(occurrences.begin(), occurrences.end(), [](const Occurrence& x, const Occurrence& y) {
      if (x.a != y.a) return x.a < y.a;
      if (x.b != y.b) return x.b < y.b;
      if (x.ratio != y.ratio) return x.ratio < y.ratio;
      return x.seq < y.seq;
    });
    // The most frequent first (ties by monomials, then ratio); in one round only pairs with no
    // monomial in common, so that replacing one does not change the count of another.
    struct Ranked {
      int count, a, b;
      numeric ratio;
    };
    std::vector<Ranked> ranked;
    for (size_t i = 0; i < occurrences.size();) {
      const Occurrence& first = occurrences[i];
      size_t j = i + 1;
      while (j < occurrences.size() && occurrences[j].a == first.a && occurrences[j].b == first.b &&
             occurrences[j].ratio == first.ratio)
        ++j;
      if (j - i >= 2) ranked.push_back({static_cast<int>(j - i), first.a, first.b, *first.kb / *first.ka});
      i = j;
    }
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
