#include "symdyn/program.hpp"

#include <set>

#include <cln/integer.h>
#include <cln/rational.h>
#include <cln/rational_ring.h>

namespace symdyn {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

bool is_trivial(const ex& e) {
  if (isa<GiNaC::numeric>(e) || isa<GiNaC::symbol>(e) || isa<GiNaC::constant>(e)) return true;
  // -t costs nothing: it becomes a subtraction where it is used.
  if (isa<GiNaC::mul>(e) && e.nops() == 2) {
    static const ex minus_one = -1;
    for (int k = 0; k < 2; ++k)
      if (e.op(k).is_equal(minus_one) && isa<GiNaC::symbol>(e.op(1 - k))) return true;
  }
  return false;
}

ex ProgramBuilder::operator()(const ex& e) {
  if (is_trivial(e)) return e;
  // A negated expression that was bound before: reuse it as -t.
  auto it = seen_.find(e);
  if (it != seen_.end()) return it->second;
  auto neg = seen_.find(-e);
  if (neg != seen_.end()) return -neg->second;
  GiNaC::symbol t(prefix_ + std::to_string(body_.size()));
  body_.push_back({t, e, pending_comment_});
  pending_comment_.clear();
  seen_.emplace(e, t);
  return t;
}

Program ProgramBuilder::finish(const std::vector<ex>& outputs) const {
  Program p;
  p.body = body_;
  p.outputs = outputs;
  // No renaming here: the optimizer names the temporaries of the final program.
  return eliminate_dead_code(p, prefix_, false);
}

namespace {
void collect_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
  if (isa<GiNaC::symbol>(e)) {
    out.insert(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}
}  // namespace

Program eliminate_dead_code(const Program& p, const std::string& prefix, bool rename_temps) {
  std::set<ex, GiNaC::ex_is_less> live;
  for (const ex& o : p.outputs) collect_symbols(o, live);
  std::vector<bool> keep(p.body.size(), false);
  for (size_t k = p.body.size(); k-- > 0;) {
    if (!live.count(p.body[k].lhs)) continue;
    keep[k] = true;
    collect_symbols(p.body[k].rhs, live);
  }
  // Rename in order; carry a dropped statement's comment to the next kept one.
  Program out;
  GiNaC::exmap rename;
  std::string comment;
  for (size_t k = 0; k < p.body.size(); ++k) {
    if (!p.body[k].comment.empty()) comment = p.body[k].comment;
    if (!keep[k]) continue;
    if (!rename_temps) {
      out.body.push_back({p.body[k].lhs, p.body[k].rhs, comment});
      comment.clear();
      continue;
    }
    GiNaC::symbol t(prefix + std::to_string(out.body.size()));
    rename[p.body[k].lhs] = t;
    out.body.push_back({t, p.body[k].rhs.subs(rename), comment});
    comment.clear();
  }
  for (const ex& o : p.outputs) out.outputs.push_back(rename_temps ? o.subs(rename) : o);
  return out;
}

namespace {
bool is_minus_one(const ex& e) {
  static const GiNaC::numeric minus_one(-1);
  return isa<GiNaC::numeric>(e) && ex_to<GiNaC::numeric>(e).is_equal(minus_one);
}
}  // namespace

OpCount count_ops(const ex& e) {
  OpCount c;
  if (isa<GiNaC::add>(e)) {
    c.add += static_cast<int>(e.nops()) - 1;
    for (size_t i = 0; i < e.nops(); ++i) c += count_ops(e.op(i));
    return c;
  }
  if (isa<GiNaC::mul>(e)) {
    int factors = 0;
    bool negative = false;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (isa<GiNaC::numeric>(f)) {
        if (is_minus_one(f)) {
          negative = true;
          continue;
        }
        if (ex_to<GiNaC::numeric>(f).is_negative()) negative = true;
      }
      if (isa<GiNaC::power>(f) && is_minus_one(f.op(1))) {
        ++c.div;  // a / b
        c += count_ops(f.op(0));
        continue;
      }
      ++factors;
      c += count_ops(f);
    }
    (void)negative;  // a leading minus folds into the enclosing sum
    c.mul += std::max(0, factors - 1);
    return c;
  }
  if (isa<GiNaC::power>(e)) {
    const ex b = e.op(0), x = e.op(1);
    c += count_ops(b);
    if (x == GiNaC::numeric(1, 2)) {
      ++c.sqrt;
    } else if (x == -1) {
      ++c.div;
    } else if (isa<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_pos_integer()) {
      c.mul += ex_to<GiNaC::numeric>(x).to_int() - 1;  // x*x*x
    } else {
      ++c.mul;  // general pow; not emitted for our expressions
    }
    return c;
  }
  if (isa<GiNaC::symbol>(e) || isa<GiNaC::numeric>(e)) return c;
  if (isa<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") ++c.trig;
    for (size_t i = 0; i < e.nops(); ++i) c += count_ops(e.op(i));
    return c;
  }
  return c;
}

double to_double(const GiNaC::numeric& k) {
  const cln::cl_N& z = k.to_cl_N();
  if (cln::instanceof(z, cln::cl_RA_ring)) {
    const cln::cl_RA& r = cln::the<cln::cl_RA>(z);
    const cln::cl_I p = cln::numerator(r), q = cln::denominator(r);
    if (cln::integer_length(p) <= 53 && cln::integer_length(q) <= 53)
      return static_cast<double>(cln::cl_I_to_long(p)) / static_cast<double>(cln::cl_I_to_long(q));
  }
  return k.to_double();
}

OpCount count_ops(const Program& p) {
  OpCount c;
  for (const auto& a : p.body) c += count_ops(a.rhs);
  for (const auto& o : p.outputs) c += count_ops(o);
  return c;
}

}  // namespace symdyn
