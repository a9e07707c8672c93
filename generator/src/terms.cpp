#include "symdyn/terms.hpp"

#include "symdyn/error.hpp"

namespace symdyn {

using GiNaC::ex;

ex canonical(const ex& e, const SymbolTable& symbols) {
  ex out = e.expand();
  for (int i = 0; i < symbols.dof(); ++i) {
    const GiNaC::symbol& s = symbols.s(i);
    if (!out.has(s) || out.degree(s) < 2) continue;
    const GiNaC::symbol& c = symbols.c(i);
    out = out.subs(GiNaC::pow(s, 2) == 1 - GiNaC::pow(c, 2), GiNaC::subs_options::algebraic)
              .expand();
  }
  return out;
}

double expanded_terms_bound(const ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double sum = 0;
    for (size_t i = 0; i < e.nops(); ++i) sum += expanded_terms_bound(e.op(i));
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double product = 1;
    for (size_t i = 0; i < e.nops(); ++i) product *= expanded_terms_bound(e.op(i));
    return product;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer()) {
    const double base = expanded_terms_bound(e.op(0));
    double p = 1;
    for (int k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int(); k > 0 && p < 1e300; --k) p *= base;
    return p;
  }
  return 1;
}

ex CanonicalBind::operator()(const ex& e) const {
  auto too_large = [&] {
    throw ExpansionTooLarge({source, 0, 0},
                            "the expanded equations are too large to print (more than " +
                                std::to_string(max_terms) + " terms in one quantity of link " +
                                std::to_string(link_ + 1) + (outward_ ? ", outward" : ", inward") +
                                "); inspect a shorter chain with --tip, or use 'symdyn "
                                "generate', which does not expand",
                            max_terms, link_, outward_);
  };
  if (expanded_terms_bound(e) > 20.0 * static_cast<double>(max_terms)) too_large();
  ex out = canonical(e, symbols);
  if (GiNaC::is_a<GiNaC::add>(out) && out.nops() > max_terms) too_large();
  return out;
}

int coriolis_column(int n, int j, int k) {
  // Columns (0,1),(0,2)..(0,n-1),(1,2)..: pairs before row j, then the offset within row j.
  return j * n - j * (j + 1) / 2 + (k - j - 1);
}

Terms compute_terms(const SymTree& tree, const SymbolTable& sym, const std::string& source,
                    size_t max_terms) {
  const int n = tree.dof();
  Terms t;
  t.n = n;
  std::vector<rt::JointPosition<ex>> pos(n);
  std::vector<ex> qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    const auto& b = tree.bodies[i];
    if (b.kind == rt::JointKind::Revolute) {
      pos[i].c = sym.c(i);
      pos[i].s = sym.s(i);
    } else {
      pos[i].d = b.offset + sym.q(i);
    }
    qd[i] = sym.qd(i);
    qdd[i] = sym.qdd(i);
  }
  t.tau.assign(n, 0);
  rt::newton_euler(tree, pos.data(), qd.data(), qdd.data(), t.tau.data(), CanonicalBind{sym, source, max_terms},
                   rt::NewtonEulerOptions{}, &t.steps);

  GiNaC::exmap zero_rates;
  for (int i = 0; i < n; ++i) {
    zero_rates[sym.qd(i)] = 0;
    zero_rates[sym.qdd(i)] = 0;
  }
  t.M = GiNaC::matrix(n, n);
  t.C = GiNaC::matrix(n, n);
  t.B = GiNaC::matrix(n, n * (n - 1) / 2);
  t.G.resize(n);
  t.V.resize(n);
  for (int i = 0; i < n; ++i) {
    const ex& tau = t.tau[i];
    ex mq = 0;
    for (int j = 0; j < n; ++j) {
      t.M(i, j) = tau.coeff(sym.qdd(j), 1);
      mq += t.M(i, j) * sym.qdd(j);
    }
    t.G[i] = tau.subs(zero_rates);
    t.V[i] = canonical(tau - mq - t.G[i], sym);
    for (int j = 0; j < n; ++j) {
      const ex linear = t.V[i].coeff(sym.qd(j), 1);
      t.C(i, j) = t.V[i].coeff(sym.qd(j), 2);
      for (int k = j + 1; k < n; ++k)
        t.B(i, coriolis_column(n, j, k)) = linear.coeff(sym.qd(k), 1);
    }
  }
  t.has_friction = tree.has_friction;
  for (const auto& b : tree.bodies) t.F.push_back({b.viscous, b.coulomb_pos, b.coulomb_neg});
  return t;
}

}  // namespace symdyn
