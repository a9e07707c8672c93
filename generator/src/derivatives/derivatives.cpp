#include "derivatives.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace symdyn::derivatives {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

using Sparse = std::map<int, ex>;  // variable index -> derivative (nonzero)
using ExLess = GiNaC::ex_is_less;

// By name, not by GiNaC's order: ex_is_less compares hashes made from type-info addresses,
// which differ from run to run, and the order here is the order of the statements bound.
void symbols_of(const ex& e, std::map<std::string, ex>& out) {
  if (isa<GiNaC::symbol>(e)) {
    out.emplace(ex_to<GiNaC::symbol>(e).get_name(), e);
    return;
  }
  for (size_t k = 0; k < e.nops(); ++k) symbols_of(e.op(k), out);
}

// d e / d x_j for every j, given the derivatives of e's symbols; partial derivatives of e and the
// results are bound in `b` (after renaming e's statement symbols by `rename`).
Sparse differentiate(ProgramBuilder& b, const ex& e, const std::map<ex, Sparse, ExLess>& known,
                     const GiNaC::exmap& rename) {
  std::map<std::string, ex> atoms;
  symbols_of(e, atoms);
  std::map<int, ex> sums;
  for (const auto& [name, u] : atoms) {
    const auto it = known.find(u);
    if (it == known.end() || it->second.empty()) continue;
    ex partial = e.diff(ex_to<GiNaC::symbol>(u));
    if (partial.is_zero()) continue;
    partial = partial.subs(rename, GiNaC::subs_options::no_pattern);
    // Shared by every variable u depends on: named once.
    if (it->second.size() > 1) partial = b(partial);
    for (const auto& [j, du] : it->second) {
      auto s = sums.find(j);
      if (s == sums.end()) sums.emplace(j, partial * du);
      else s->second += partial * du;
    }
  }
  Sparse out;
  for (auto& [j, s] : sums) {
    const ex d = b(s);
    if (!d.is_zero()) out.emplace(j, d);
  }
  return out;
}

}  // namespace

Rules joint_rules(const SymbolTable& sym, const AngleSumSymbols& sums,
                  const std::vector<bool>& revolute, bool velocities) {
  const int n = sym.dof();
  Rules r;
  r.variables = velocities ? 2 * n : n;
  for (int i = 0; i < n; ++i) {
    if (revolute[i]) {
      r.atoms[sym.c(i)].push_back({i, -sym.s(i)});
      r.atoms[sym.s(i)].push_back({i, sym.c(i)});
    } else {
      r.atoms[sym.q(i)].push_back({i, 1});
    }
    if (velocities) r.atoms[sym.qd(i)].push_back({n + i, 1});
  }
  // cos and sin of q_top + ... + q_i: the same rule for every joint of the run.
  for (const auto& run : sums.joints) {
    const int i = run.back();
    for (int k : run) {
      r.atoms[sums.c[i]].push_back({k, -sums.s[i]});
      r.atoms[sums.s[i]].push_back({k, sums.c[i]});
    }
  }
  return r;
}

std::vector<std::vector<ex>> jacobian(ProgramBuilder& b, const Program& p, const Rules& rules) {
  std::map<ex, Sparse, ExLess> known;
  for (const auto& [atom, list] : rules.atoms) {
    Sparse s;
    for (const auto& [j, d] : list) s[j] += d;
    known.emplace(atom, s);
  }
  GiNaC::exmap rename;
  for (const auto& a : p.body) {
    if (!a.comment.empty()) b.section(a.comment);
    Sparse d = differentiate(b, a.rhs, known, rename);
    if (!a.comment.empty()) b.section(a.comment);
    const ex value = b(a.rhs.subs(rename, GiNaC::subs_options::no_pattern));
    rename[a.lhs] = value;
    known[a.lhs] = std::move(d);
  }
  std::vector<std::vector<ex>> J;
  for (const ex& o : p.outputs) {
    std::vector<ex> row(rules.variables, ex(0));
    for (const auto& [j, d] : differentiate(b, o, known, rename)) row[j] = d;
    J.push_back(std::move(row));
  }
  return J;
}

LaneVariant lane_jacobian(const Program& p, const Rules& rules, int n, int width,
                          const std::vector<ex>& viscous) {
  LaneVariant v;
  v.width = width;
  // Fresh names: scalar temporaries continue tau's t numbering; vectors are r0, r1, ..., of
  // which r0 .. r{width-1} are the unit vectors (a constant of several lanes is numbered as the
  // other vectors).
  int next_t = 0;
  for (const auto& a : p.body) {
    const std::string& name = a.lhs.get_name();
    if (name.size() > 1 && name[0] == 't' &&
        name.find_first_not_of("0123456789", 1) == std::string::npos)
      next_t = std::max(next_t, std::stoi(name.substr(1)) + 1);
  }
  int next_r = width;
  // Each vector's lanes as scalars (symbols, or the 0 and 1 of a constant vector): `lanes`.
  std::map<std::string, std::vector<ex>> lane_of;
  // The constant vectors: 1 in the given lanes, 0 in the others (r<k> for lane k alone).
  std::map<std::vector<int>, GiNaC::symbol> masks;
  auto mask = [&](const std::vector<int>& lanes) {
    auto it = masks.find(lanes);
    if (it == masks.end()) {
      it =
          masks
              .emplace(lanes,
                       GiNaC::symbol("r" + std::to_string(lanes.size() == 1 ? lanes[0] : next_r++)))
              .first;
      std::vector<ex> flat(static_cast<size_t>(width), ex(0));
      for (int k : lanes) flat[static_cast<size_t>(k)] = 1;
      lane_of.emplace(it->second.get_name(), flat);
    }
    return it->second;
  };
  auto assign = [&](const GiNaC::symbol& lhs, const ex& rhs, const std::string& comment) {
    v.program.body.push_back({lhs, rhs, comment});
    v.lanes.body.push_back({lhs, rhs, comment});
  };
  // A value named before (a statement of tau or a coefficient) is not named again.
  std::map<ex, ex, ExLess> named;
  auto scalar_temp = [&](const ex& e) -> ex {
    if (is_trivial(e)) return e;
    const auto it = named.find(e);
    if (it != named.end()) return it->second;
    const GiNaC::symbol t("t" + std::to_string(next_t++));
    assign(t, e, "");
    named.emplace(e, t);
    return t;
  };
  // A sum of scalar * vector terms as one vector statement; a sum of a single vector is that
  // vector, and an empty or zero sum is no vector at all.
  struct Term {
    ex c;
    GiNaC::symbol r;
  };
  auto vector_of = [&](const std::vector<Term>& terms) -> std::optional<GiNaC::symbol> {
    ex vec = 0;
    std::vector<ex> lane(static_cast<size_t>(width), ex(0));
    for (const auto& [c, r] : terms) {
      vec += c * r;
      const auto& l = lane_of.at(r.get_name());
      for (int k = 0; k < width; ++k) lane[static_cast<size_t>(k)] += c * l[static_cast<size_t>(k)];
    }
    if (vec.is_zero()) return std::nullopt;
    if (isa<GiNaC::symbol>(vec) && lane_of.count(ex_to<GiNaC::symbol>(vec).get_name()))
      return ex_to<GiNaC::symbol>(vec);  // the same vector: no copy
    const GiNaC::symbol r("r" + std::to_string(next_r++));
    v.program.body.push_back({r, vec, ""});
    v.vectors.insert(r.get_name());
    std::vector<ex>& names = lane_of[r.get_name()];
    for (int k = 0; k < width; ++k) {
      const GiNaC::symbol s(r.get_name() + "_lane" + std::to_string(k));
      names.push_back(s);
      v.lanes.body.push_back({s, lane[static_cast<size_t>(k)], ""});
    }
    return r;
  };
  // The atoms and the statements that depend on q or qd.
  std::set<std::string> active;
  for (const auto& [atom, list] : rules.atoms) active.insert(ex_to<GiNaC::symbol>(atom).get_name());
  auto active_symbols = [&](const ex& e) {
    std::map<std::string, ex> syms;
    symbols_of(e, syms);
    std::vector<std::pair<std::string, GiNaC::symbol>> out;
    for (const auto& [name, u] : syms)
      if (active.count(name)) out.push_back({name, ex_to<GiNaC::symbol>(u)});
    return out;
  };
  // The forward sweep: tau's statements.
  for (const auto& a : p.body) {
    assign(a.lhs, a.rhs, a.comment);
    named.emplace(a.rhs, a.lhs);
    if (!active_symbols(a.rhs).empty()) active.insert(a.lhs.get_name());
  }
  // The adjoint contributions not yet summed, by symbol and chunk (lanes c*width ..
  // c*width + width - 1 are the outputs tau_{c*width} ...).
  using Chunks = std::map<int, std::vector<Term>>;
  std::map<std::string, Chunks> pending;
  // The seeds: d tau_i / d u for the symbols u of output i, in lane i. Lanes of a chunk whose
  // coefficient is the same share one constant vector.
  {
    std::map<std::string, std::map<int, std::vector<std::pair<ex, int>>>> seeds;
    for (int i = 0; i < n; ++i) {
      const ex& o = p.outputs[static_cast<size_t>(i)];
      for (const auto& [name, u] : active_symbols(o)) {
        const ex partial = o.diff(u);
        if (partial.is_zero()) continue;
        seeds[name][i / width].push_back({scalar_temp(partial), i % width});
      }
    }
    for (const auto& [name, chunks] : seeds)
      for (const auto& [chunk, list] : chunks) {
        std::vector<std::pair<ex, std::vector<int>>> groups;
        for (const auto& seed : list) {
          // Not a structured binding: C++17 does not let a lambda capture one (Clang refuses).
          const ex& c = seed.first;
          const int k = seed.second;
          auto g = std::find_if(groups.begin(), groups.end(),
                                [&](const auto& x) { return x.first.is_equal(c); });
          if (g == groups.end())
            groups.push_back({c, {k}});
          else
            g->second.push_back(k);
        }
        for (const auto& [c, lanes] : groups) pending[name][chunk].push_back({c, mask(lanes)});
      }
  }
  // The reverse sweep: each active statement's adjoint is complete once every later statement
  // has been visited; it then adds (df/du) * adjoint to each active operand u.
  auto complete = [&](const std::string& name) {
    std::map<int, GiNaC::symbol> out;
    const auto it = pending.find(name);
    if (it == pending.end()) return out;
    for (const auto& [chunk, terms] : it->second)
      if (const auto r = vector_of(terms)) out.emplace(chunk, *r);
    pending.erase(it);
    return out;
  };
  for (auto a = p.body.rbegin(); a != p.body.rend(); ++a) {
    const std::string& name = a->lhs.get_name();
    if (!active.count(name)) continue;
    const auto adj = complete(name);
    if (adj.empty()) continue;
    for (const auto& [uname, u] : active_symbols(a->rhs)) {
      ex partial = a->rhs.diff(u);
      if (partial.is_zero()) continue;
      partial = scalar_temp(partial);
      for (const auto& [chunk, r] : adj) pending[uname][chunk].push_back({partial, r});
    }
  }
  // The input atoms: d atom / d x_j. An atom with the same derivative for each of its variables
  // (an angle sum's cos or sin, for every joint of its run) adds to one vector per set of
  // variables, which each of them then reads.
  std::map<std::vector<int>, Chunks> groups;
  // By name (rules.atoms is in GiNaC's order, which differs from run to run).
  std::map<std::string, const std::vector<std::pair<int, ex>>*> by_name;
  for (const auto& [atom, list] : rules.atoms)
    by_name.emplace(ex_to<GiNaC::symbol>(atom).get_name(), &list);
  for (const auto& [name, rule] : by_name) {
    const auto& list = *rule;
    const auto adj = complete(name);
    if (adj.empty()) continue;
    bool same = true;
    for (const auto& [j, d] : list) same = same && d.is_equal(list.front().second);
    std::vector<int> vars;
    for (const auto& [j, d] : list) vars.push_back(j);
    std::sort(vars.begin(), vars.end());
    for (size_t k = 0; k < list.size(); ++k) {
      if (same && k > 0) break;
      const ex c = scalar_temp(list[k].second);
      const std::vector<int> key = same ? vars : std::vector<int>{list[k].first};
      for (const auto& [chunk, r] : adj) groups[key][chunk].push_back({c, r});
    }
  }
  std::vector<Chunks> by_var(static_cast<size_t>(2 * n));
  for (const auto& [vars, chunks] : groups)
    for (const auto& [chunk, terms] : chunks) {
      std::optional<GiNaC::symbol> shared;
      if (vars.size() > 1) {
        shared = vector_of(terms);
        if (!shared) continue;
      }
      for (int j : vars) {
        auto& list = by_var[static_cast<size_t>(j)][chunk];
        if (shared)
          list.push_back({1, *shared});
        else
          list.insert(list.end(), terms.begin(), terms.end());
      }
    }
  std::vector<std::map<int, GiNaC::symbol>> columns;
  for (const Chunks& chunks : by_var) {
    std::map<int, GiNaC::symbol> col;
    for (const auto& [chunk, terms] : chunks)
      if (const auto r = vector_of(terms)) col.emplace(chunk, *r);
    columns.push_back(std::move(col));
  }
  // dtau_dq[i*n + j] (block 0) and dtau_dqd[i*n + j] (block 1): lane i of column j.
  for (int block = 0; block < 2; ++block)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const auto& col = columns[static_cast<size_t>(block * n + j)];
        const auto it = col.find(i / width);
        const int k = i % width;
        ex entry = 0, flat = 0;
        if (it != col.end()) {
          entry = GiNaC::symbol(fmt::format("{}[{}]", it->second.get_name(), k));
          flat = lane_of.at(it->second.get_name())[static_cast<size_t>(k)];
        }
        if (block == 1 && i == j) {
          entry += viscous[static_cast<size_t>(i)];
          flat += viscous[static_cast<size_t>(i)];
        }
        v.program.outputs.push_back(entry);
        v.lanes.outputs.push_back(flat);
      }
  // tau's own values that only its outputs read are dead here (the outputs are derivatives):
  // the statements nothing reads are dropped, in both forms. An output "r12[3]" reads r12.
  auto prune = [](Program& prog) {
    std::set<std::string> live;
    auto read = [&](const ex& e) {
      std::map<std::string, ex> syms;
      symbols_of(e, syms);
      for (const auto& [name, u] : syms) live.insert(name.substr(0, name.find('[')));
    };
    for (const ex& o : prog.outputs) read(o);
    for (auto it = prog.body.rbegin(); it != prog.body.rend(); ++it)
      if (live.count(it->lhs.get_name())) read(it->rhs);
    // A section's comment moves to its first statement that is kept.
    std::vector<Assignment> kept;
    std::string comment;
    for (const Assignment& a : prog.body) {
      if (!a.comment.empty()) comment = a.comment;
      if (!live.count(a.lhs.get_name())) continue;
      kept.push_back(a);
      kept.back().comment = comment;
      comment.clear();
    }
    prog.body = std::move(kept);
  };
  prune(v.program);
  prune(v.lanes);
  for (const auto& [lanes, r] : masks) {
    bool read = false;
    for (size_t k = 0; k < v.program.body.size() && !read; ++k) read = v.program.body[k].rhs.has(r);
    const std::string lane = r.get_name() + "[";
    for (size_t k = 0; k < v.program.outputs.size() && !read; ++k) {
      std::map<std::string, ex> syms;
      symbols_of(v.program.outputs[k], syms);
      for (const auto& [name, u] : syms) read = read || name.rfind(lane, 0) == 0;
    }
    if (read) v.masks.push_back({r.get_name(), lanes});
  }
  // Operations: the scalar statements, and the vector ones (a product of a scalar and a vector,
  // a sum of two vectors: one each).
  Program scalars, vectors;
  for (const auto& a : v.program.body)
    (v.vectors.count(a.lhs.get_name()) ? vectors : scalars).body.push_back(a);
  scalars.outputs = v.program.outputs;
  v.scalar_ops = count_ops(scalars);
  v.vector_ops = count_ops(vectors);
  return v;
}

namespace {

std::vector<std::string> entries(const std::string& array, int count) {
  std::vector<std::string> v;
  for (int k = 0; k < count; ++k) v.push_back(fmt::format("{}[{}]", array, k));
  return v;
}

}  // namespace

void add_functions(GeneratedModel& g, const SymTree& tree, const SymbolTable& sym,
                   const std::function<bool(const std::string&)>& want,
                   const std::function<void(const std::string&)>& starting,
                   const std::function<GeneratedFunction(const std::string&)>& base,
                   const std::function<Program(const std::string&, bool sums)>& raw,
                   const Finish& finish, const std::function<void(GeneratedFunction&)>& trig_use,
                   bool every_program) {
  const int n = g.dof;
  const std::string p = g.parameters.empty() ? "" : "p, ";
  auto timed = [&](const std::string& name, const std::function<GeneratedFunction()>& build) {
    if (!want(name)) return;
    starting(name);
    const auto t0 = std::chrono::steady_clock::now();
    g.functions.push_back(build());
    g.functions.back().seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto find = [&](const std::string& name) -> const GeneratedFunction& {
    for (const auto& f : g.functions)
      if (f.name == name) return f;
    throw std::logic_error("derivatives: " + name + " was not generated");
  };

  // The cheapest of the derivative functions made from each program of `name` (the optimized
  // one, and for a small one or with every_program the unoptimized ones, kRawProgramsBelow).
  auto cheapest = [&](const std::string& name, const std::function<GeneratedFunction(const Program&)>& make) {
    const GeneratedFunction optimized = base(name);
    std::vector<Program> programs = {optimized.program};
    if (every_program || optimized.ops.total_arith() < kRawProgramsBelow) {
      programs.push_back(raw(name, false));
      if (!g.sums.joints.empty()) programs.push_back(raw(name, true));
    }
    GeneratedFunction best;
    int best_cost = -1;
    for (const auto& p : programs) {
      GeneratedFunction f = make(p);
      const int cost = f.ops.total_arith() + f.sum_ops.mul + f.sum_ops.add;
      if (best_cost < 0 || cost < best_cost) {
        best = std::move(f);
        best_cost = cost;
      }
    }
    return best;
  };

  timed("inverse_dynamics_derivatives", [&] {
    // Reverse mode on vectors of outputs (lane_jacobian): 8 lanes with AVX-512, 4 with AVX, 2
    // otherwise (SSE2, or any other target); a width is left out where the next smaller one
    // already holds all n outputs in one vector.
    const GeneratedFunction tau = base("inverse_dynamics");
    const Rules rules = joint_rules(sym, g.sums, g.revolute, true);
    std::vector<GiNaC::ex> viscous;
    for (int i = 0; i < n; ++i) viscous.push_back(tree.bodies[i].viscous);
    GeneratedFunction f;
    f.name = "inverse_dynamics_derivatives";
    f.arguments =
        "const Scalar* q, const Scalar* qd, const Scalar* qdd, Scalar* dtau_dq, "
        "Scalar* dtau_dqd";
    const std::pair<int, const char*> widths[] = {
        {8, "defined(__AVX512F__)"}, {4, "defined(__AVX__)"}, {2, ""}};
    for (const auto& [w, condition] : widths) {
      if (w > 2 && w / 2 >= n) continue;
      f.lanes.push_back(lane_jacobian(tau.program, rules, n, w, viscous));
      f.lanes.back().condition = condition;
    }
    f.program = f.lanes.front().lanes;
    f.outputs = entries("dtau_dq", n * n);
    const auto by_qd = entries("dtau_dqd", n * n);
    f.outputs.insert(f.outputs.end(), by_qd.begin(), by_qd.end());
    trig_use(f);
    const int trig = f.ops.trig;
    std::string counts;
    for (const LaneVariant& l : f.lanes)
      counts += fmt::format(
          "{}{} lanes{}: {} mul, {} add, {} div on scalars and {} mul, {} add on "
          "vectors",
          counts.empty() ? "" : "; ", l.width,
          l.condition[0] ? std::string(" (") + l.condition + ")" : std::string(" (otherwise)"),
          l.scalar_ops.mul, l.scalar_ops.add, l.scalar_ops.div, l.vector_ops.mul, l.vector_ops.add);
    f.ops = f.lanes.front().scalar_ops;
    f.ops += f.lanes.front().vector_ops;
    f.ops.trig = trig;
    f.doc =
        "d tau/dq and d tau/dqd of inverse_dynamics, row-major: dtau_dq[i*dof + j] = d "
        "tau_i / d q_j (d tau/d qdd is M(q)), by reverse-mode differentiation of its program "
        "on vectors of outputs (detail::Lanes): tau's statements, then their adjoints in "
        "reverse order, lane i of a statement's adjoint being d tau_i / d (the statement), a "
        "few vector operations for all the joints at once; column j of each Jacobian is then "
        "the adjoint of q_j (through cos q_j and sin q_j) and of qd_j. " +
        counts + "; the counts below are those of the first." +
        std::string(g.has_friction ? " Friction: the viscous coefficients are on the diagonal "
                                     "of dtau_dqd; Coulomb friction is constant away from "
                                     "qd_i = 0 and contributes 0."
                                   : "");
    return f;
  });

  timed("forward_dynamics_derivatives", [&] {
    // The program: Minv from the entries of M (inputs) by LDL^T, L^-1 and L^-T D^-1 L^-1.
    ProgramBuilder b("m");
    std::vector<std::vector<GiNaC::ex>> M(n, std::vector<GiNaC::ex>(n));
    std::map<std::string, std::string> input_names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) {
        const std::string name = fmt::format("M__{}_{}", i, j);
        M[i][j] = M[j][i] = GiNaC::symbol(name);
        input_names[name] = fmt::format("M[{}]", i * n + j);
      }
    b.section("LDL^T factorisation of M");
    std::vector<std::vector<GiNaC::ex>> L(n, std::vector<GiNaC::ex>(n, GiNaC::ex(0)));
    std::vector<GiNaC::ex> D(n), invD(n);
    for (int j = 0; j < n; ++j) {
      std::vector<GiNaC::ex> W(j);
      for (int k = 0; k < j; ++k) W[k] = b(L[j][k] * D[k]);
      GiNaC::ex d = M[j][j];
      for (int k = 0; k < j; ++k) d -= L[j][k] * W[k];
      D[j] = b(d);
      invD[j] = b(1 / D[j]);
      for (int i = j + 1; i < n; ++i) {
        GiNaC::ex l = M[i][j];
        for (int k = 0; k < j; ++k) l -= L[i][k] * W[k];
        L[i][j] = b(b(l) * invD[j]);
      }
    }
    b.section("X = L^-1 (unit lower triangular)");
    std::vector<std::vector<GiNaC::ex>> X(n, std::vector<GiNaC::ex>(n, GiNaC::ex(0)));
    for (int j = 0; j < n; ++j) {
      X[j][j] = 1;
      for (int i = j + 1; i < n; ++i) {
        GiNaC::ex x = 0;
        for (int k = j; k < i; ++k) x -= L[i][k] * X[k][j];
        X[i][j] = b(x);
      }
    }
    b.section("Minv = X^T D^-1 X");
    std::vector<GiNaC::ex> out;
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) {
        GiNaC::ex m = 0;
        for (int k = i; k < n; ++k) m += X[k][i] * invD[k] * X[k][j];
        out.push_back(b(m));
        names.push_back(fmt::format("Minv[{}]", i * n + j));
      }
    GeneratedFunction f = finish(
        "forward_dynamics_derivatives",
        "d qdd/dq, d qdd/dqd and d qdd/d tau = Minv of forward_dynamics, row-major "
        "(dqdd_dq[i*dof + j] = d qdd_i / d q_j): qdd = forward_dynamics(q, qd, tau), then "
        "d qdd/dx = -Minv d tau/dx (inverse_dynamics_derivatives at that qdd), Minv = M(q)^-1 by "
        "an unrolled LDL^T.",
        "const Scalar* q, const Scalar* qd, const Scalar* tau, Scalar* dqdd_dq, "
        "Scalar* dqdd_dqd, Scalar* Minv",
        b, out, names);
    f.names = input_names;
    f.full_state = true;
    f.prologue = {"Scalar qdd[dof];",
                  "forward_dynamics(" + p + "x, qd, tau, qdd);",
                  "Scalar dtau_dq[dof * dof], dtau_dqd[dof * dof];",
                  "inverse_dynamics_derivatives(" + p + "x, qd, qdd, dtau_dq, dtau_dqd);",
                  "Scalar M[dof * dof];",
                  "mass_matrix(" + p + "x, M);"};
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        f.epilogue.push_back(fmt::format("Minv[{}] = Minv[{}];", i * n + j, j * n + i));
    f.epilogue.insert(f.epilogue.end(),
                      {"for (int i = 0; i < dof; ++i) {",
                       "  for (int j = 0; j < dof; ++j) {",
                       "    Scalar a = Scalar(0), b = Scalar(0);",
                       "    for (int k = 0; k < dof; ++k) {",
                       "      a += Minv[i * dof + k] * dtau_dq[k * dof + j];",
                       "      b += Minv[i * dof + k] * dtau_dqd[k * dof + j];",
                       "    }",
                       "    dqdd_dq[i * dof + j] = -a;",
                       "    dqdd_dqd[i * dof + j] = -b;",
                       "  }",
                       "}"});
    // What the whole call costs: the three functions it calls, the loops and make_state's trig.
    for (const char* callee : {"forward_dynamics", "inverse_dynamics_derivatives", "mass_matrix"}) {
      const auto& c = find(callee);
      f.ops.mul += c.ops.mul;
      f.ops.add += c.ops.add;
      f.ops.div += c.ops.div;
      f.ops.sqrt += c.ops.sqrt;
    }
    f.ops.mul += 2 * n * n * n;
    f.ops.add += 2 * n * n * n;
    f.ops.trig = 0;
    for (int j = 0; j < n; ++j) f.ops.trig += g.revolute[j] ? 2 : 0;
    return f;
  });

  timed("gravity_derivatives", [&] { return cheapest("gravity", [&](const Program& program) {
    ProgramBuilder b("u");
    const auto J = jacobian(b, program, joint_rules(sym, g.sums, g.revolute, false));
    std::vector<GiNaC::ex> out;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) out.push_back(J[i][j]);
    return finish("gravity_derivatives",
                  "dG/dq of gravity, row-major: dG_dq[i*dof + j] = d G_i / d q_j (symmetric: G "
                  "is the gradient of the potential energy), by forward-mode differentiation of "
                  "its program.",
                  "const Scalar* q, Scalar* dG_dq", b, out, entries("dG_dq", n * n));
  }); });
}

}  // namespace symdyn::derivatives
