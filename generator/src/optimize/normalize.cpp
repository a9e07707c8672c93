// Pass "normalize": the program in normal form, every statement a sum of products of atoms.

#include <stdexcept>
#include <unordered_set>

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 1. normal form of the original program ----
// Every symbol occurrence of e: counted in uses_, and its first expression kept by name.
void Optimizer::count_uses(const ex& e, std::map<std::string, ex>& by_name) {
  if (isa<GiNaC::symbol>(e)) {
    auto [it, first] = uses_.try_emplace(ex_to<GiNaC::symbol>(e).get_name(), 0);
    ++it->second;
    if (first) by_name.emplace(it->first, e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) count_uses(e.op(i), by_name);
}

void Optimizer::index_inputs() {
  std::unordered_set<std::string> defined;
  std::map<std::string, ex> by_name;  // every symbol used, sorted by name: deterministic
  for (const auto& a : p_.body) defined.insert(a.lhs.get_name());
  for (const auto& a : p_.body) count_uses(a.rhs, by_name);
  for (const auto& o : p_.outputs) count_uses(o, by_name);
  for (const auto& [name, symbol] : by_name) {
    if (defined.count(name)) continue;
    Atom a;
    a.kind = Atom::Kind::Input;
    a.symbol = symbol;
    input_of_[name] = new_atom(std::move(a));
  }
}

Poly Optimizer::multiply(std::vector<Poly> factors) {
  // Deterministic order: smaller factors first.
  std::sort(factors.begin(), factors.end(), [](const Poly& a, const Poly& b) {
    if (a.size() != b.size()) return a.size() < b.size();
    return PolyLess()(a, b);
  });
  Poly acc = constant(1);
  for (Poly& f : factors) {
    if (f.empty() || acc.empty()) return {};
    Poly g = std::move(f);
    // A sum multiplying something else is named unless both sides are single terms or it
    // is a short linear combination (then it distributes, which can expose shared products).
    const bool acc_single = acc.size() == 1;
    const bool f_single = g.size() == 1;
    if (!acc_single && !f_single) {
      auto [k, id] = atomize(degree(g) <= degree(acc) ? g : acc);
      if (degree(g) <= degree(acc)) g = Poly{{Mono{id}, k}};
      else acc = Poly{{Mono{id}, k}};
    } else if (!f_single && !(degree(g) <= 1 && g.size() <= distribute_)) {
      auto [k, id] = atomize(g);
      g = Poly{{Mono{id}, k}};
    } else if (!acc_single && !(degree(acc) <= 1 && acc.size() <= distribute_)) {
      auto [k, id] = atomize(acc);
      acc = Poly{{Mono{id}, k}};
    }
    Poly r;
    for (const auto& [ma, ka] : acc)
      for (const auto& [mb, kb] : g) add_into(r, mono_mul(ma, mb), ka * kb);
    acc = std::move(r);
  }
  return acc;
}

// The operands of a sum or product in an order that does not depend on GiNaC's hash values
// (which change from run to run): by their printed, expanded text. Naming happens in this
// order.
std::vector<ex> Optimizer::ordered_operands(const ex& e) const {
  // (the key, stable in order_keys_: its elements never move)
  std::vector<std::pair<const std::string*, ex>> keyed;
  keyed.reserve(e.nops());
  // Printed in expanded form: GiNaC may store the same operand as (a - b) c or -(b - a) c.
  // Operands recur (the same symbols and products in many statements): each is printed once.
  for (size_t i = 0; i < e.nops(); ++i) {
    ex op = e.op(i);
    auto it = order_keys_.find(op);
    if (it == order_keys_.end()) it = order_keys_.emplace(op, printer_.print(op.expand())).first;
    keyed.emplace_back(&it->second, std::move(op));
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return *a.first < *b.first; });
  std::vector<ex> out;
  out.reserve(keyed.size());
  for (auto& [k, x] : keyed) out.push_back(std::move(x));
  return out;
}

// ---- 2. cos^2 + sin^2 = 1: with x = m c^2, y = m s^2 (c, s a pair of trig_) ----
//   k x + k y -> k m;   k x - k m -> -k y;   k1 x + k2 y + k3 m -> (k1 + k3) m + (k2 - k1) y.
// A monomial with its single-term atoms (t0 = s2 qd0, named because it is used twice)
// replaced by their terms.
Mono Optimizer::expand_monomials(const Mono& m, numeric& k) const {
  Mono r;
  for (int id : m) {
    const Atom& at = atoms_[id];
    if (at.kind == Atom::Kind::Sum && at.poly.size() == 1 && !at.poly.begin()->first.empty()) {
      k *= at.poly.begin()->second;
      r = mono_mul(r, expand_monomials(at.poly.begin()->first, k));
    } else {
      r = mono_mul(r, Mono{id});
    }
  }
  return r;
}

void Optimizer::reduce_trig(Poly& p) const {
  Poly q;
  bool squares = false;
  for (const auto& [m, k] : p) {
    numeric kk = k;
    const Mono e = expand_monomials(m, kk);
    bool sq = false;
    for (const auto& [c, s] : trig_)
      sq = sq || std::count(e.begin(), e.end(), c) >= 2 || std::count(e.begin(), e.end(), s) >= 2;
    if (sq) add_into(q, e, kk), squares = true;
    else add_into(q, m, k);
  }
  if (!squares) return;
  reduce_trig_terms(q);
  if (q.size() < p.size()) p = std::move(q);
}

void Optimizer::reduce_trig_terms(Poly& p) const {
  for (const auto& [c, s] : trig_)
    for (bool changed = true; changed;) {  // every rewrite removes a term
      changed = false;
      for (const auto& [m, k] : p) {
        // m = base c^2 (or base s^2); other = base s^2 (c^2)
        int first = -1;
        for (int id : {c, s})
          if (std::count(m.begin(), m.end(), id) >= 2) first = id;
        if (first < 0) continue;
        const int second = first == c ? s : c;
        Mono base = m;
        base.erase(std::find(base.begin(), base.end(), first));
        base.erase(std::find(base.begin(), base.end(), first));
        const Mono other = mono_mul(base, Mono{second, second});
        auto io = p.find(other), ib = p.find(base);
        const numeric k1 = k;
        if (io != p.end() && io->second == k1) {
          p.erase(m);
          p.erase(other);
          add_into(p, base, k1);
        } else if (io == p.end() && ib != p.end() && ib->second == -k1) {
          p.erase(m);
          p.erase(base);
          add_into(p, other, -k1);
        } else if (io != p.end() && ib != p.end()) {  // k1 x = k1 m - k1 y
          p.erase(m);
          add_into(p, base, k1);
          add_into(p, other, -k1);
        } else {
          continue;
        }
        changed = true;
        break;
      }
    }
}

Poly Optimizer::norm(const ex& e) {
  Poly r = norm_terms(e);
  if (!trig_.empty() && !isa<GiNaC::symbol>(e)) reduce_trig(r);
  return r;
}

Poly Optimizer::norm_terms(const ex& e) {
  if (isa<GiNaC::numeric>(e)) return constant(ex_to<numeric>(e));
  if (isa<GiNaC::symbol>(e)) {
    const std::string name = ex_to<GiNaC::symbol>(e).get_name();
    auto in = input_of_.find(name);
    if (in != input_of_.end()) return Poly{{Mono{in->second}, numeric(1)}};
    auto v = value_.find(name);
    if (v == value_.end()) throw std::logic_error("optimize: '" + name + "' used before it is set");
    // A temporary used once is read once: its value moves into the user.
    if (uses_[name] == 1) return std::move(v->second);
    return v->second;
  }
  if (isa<GiNaC::add>(e)) {
    Poly r;
    for (const ex& op : ordered_operands(e))
      for (const auto& [m, k] : norm(op)) add_into(r, m, k);
    return r;
  }
  if (isa<GiNaC::mul>(e)) {
    std::vector<Poly> f;
    for (const ex& op : ordered_operands(e)) f.push_back(norm(op));
    return multiply(std::move(f));
  }
  if (isa<GiNaC::power>(e) && isa<GiNaC::numeric>(e.op(1)) &&
      ex_to<numeric>(e.op(1)).is_integer()) {
    const int n = ex_to<numeric>(e.op(1)).to_int();
    Poly b = norm(e.op(0));
    if (n >= 1) return multiply(std::vector<Poly>(static_cast<size_t>(n), b));
    if (b.size() == 1 && b.begin()->first.empty())
      return constant(ex_to<numeric>(GiNaC::pow(b.begin()->second, n)));
    auto [k, id] = atomize(b);
    auto it = recips_.find(id);
    int r;
    if (it != recips_.end()) {
      r = it->second;
    } else {
      Atom a;
      a.kind = Atom::Kind::Recip;
      a.base = id;
      a.section = section_;
      r = new_atom(std::move(a));
      recips_.emplace(id, r);
    }
    const numeric inv = ex_to<numeric>(GiNaC::pow(k, -1));
    return multiply(std::vector<Poly>(static_cast<size_t>(-n), Poly{{Mono{r}, inv}}));
  }
  // Anything else must be a number in disguise (sqrt(2), cos(pi/5)).
  const ex v = GiNaC::evalf(e);
  if (isa<GiNaC::numeric>(v)) return constant(ex_to<numeric>(v));
  throw std::logic_error("optimize: cannot handle a non-polynomial expression");
}

// The program in normal form: inputs indexed, every statement a sum of products of atoms.
void Optimizer::normalize() {
  index_inputs();
  for (const auto& [c, s] : unit_pairs_) {
    auto ic = input_of_.find(ex_to<GiNaC::symbol>(c).get_name());
    auto is = input_of_.find(ex_to<GiNaC::symbol>(s).get_name());
    if (ic != input_of_.end() && is != input_of_.end()) trig_.emplace_back(ic->second, is->second);
  }
  normalize_all();
  normalized_atoms_ = atoms_.size();
}

void Optimizer::normalize_all() {
  for (const auto& a : p_.body) {
    if (!a.comment.empty()) section_ = a.comment;
    Poly v = norm(a.rhs);
    const std::string name = a.lhs.get_name();
    // Used more than once: name it (unless it is a number or k * atom already).
    if (uses_[name] > 1 && !v.empty() && !(v.size() == 1 && v.begin()->first.size() <= 1)) {
      auto [k, id] = atomize(v);
      v = Poly{{Mono{id}, k}};
    }
    value_[name] = std::move(v);
  }
  section_.clear();
  for (const auto& o : p_.outputs) outputs_.push_back(norm(o));
}

}  // namespace symdyn::opt
