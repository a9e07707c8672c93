// The optimized atoms back to a straight-line program, in the original statements' order.

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 5. emission ----
Program Optimizer::emit(const std::string& prefix) {
  Program out;
  std::vector<ex> sym(atoms_.size());
  std::vector<bool> done(atoms_.size(), false);
  for (size_t a = 0; a < atoms_.size(); ++a)
    if (atoms_[a].kind == Atom::Kind::Input) sym[a] = atoms_[a].symbol, done[a] = true;
  std::string last_section;
  auto to_ex = [&](const Poly& p) {
    ex e = 0;
    for (const auto& [m, k] : p) {
      ex t = k;
      for (int id : m) t *= sym[id];
      e += t;
    }
    return e;
  };
  std::function<void(int, const std::string&)> visit = [&](int a, const std::string& user) {
    if (done[a]) return;
    done[a] = true;
    Atom& at = atoms_[a];
    // A dependency goes right before its user and is listed under the user's section.
    std::string section = user.empty() ? at.section : user;
    if (section.empty()) section = last_section;
    if (at.kind == Atom::Kind::Recip) {
      visit(at.base, section);
    } else {
      for (const auto& [m, k] : at.poly)
        for (int id : m) visit(id, section);
    }
    GiNaC::symbol t(prefix + std::to_string(out.body.size()));
    const ex rhs = at.kind == Atom::Kind::Recip ? GiNaC::pow(sym[at.base], -1) : to_ex(at.poly);
    std::string comment;
    if (section != last_section) comment = last_section = section;
    out.body.push_back({t, rhs, comment});
    sym[a] = t;
  };
  // Emit in the order of the original statements: an atom named later (a common product, a
  // factor) goes where its first user would go.
  const size_t n = atoms_.size();
  std::vector<size_t> rank(n);
  for (size_t a = 0; a < n; ++a) rank[a] = a < normalized_atoms_ ? a : n + n;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t u = 0; u < n; ++u) {
      if (atoms_[u].kind == Atom::Kind::Input) continue;
      auto lower = [&](int d) {
        if (static_cast<size_t>(d) >= normalized_atoms_ && rank[d] > rank[u]) {
          rank[d] = rank[u];
          changed = true;
        }
      };
      if (atoms_[u].kind == Atom::Kind::Recip) lower(atoms_[u].base);
      else
        for (const auto& [m, k] : atoms_[u].poly)
          for (int id : m) lower(id);
    }
  }
  const std::vector<char> live = live_atoms();
  std::vector<int> order;
  for (size_t a = 0; a < n; ++a)
    if (live[a] && atoms_[a].kind != Atom::Kind::Input) order.push_back(static_cast<int>(a));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank[a] < rank[b]; });
  for (int a : order) visit(a, "");
  for (const Poly& o : outputs_) out.outputs.push_back(to_ex(o));
  return out;
}

}  // namespace symdyn::opt
