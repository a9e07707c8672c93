#include "derivatives.hpp"

#include <fmt/format.h>

#include <chrono>
#include <map>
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
                   const Finish& finish, bool every_program) {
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

  timed("inverse_dynamics_derivatives", [&] { return cheapest("inverse_dynamics", [&](const Program& program) {
    ProgramBuilder b("u");
    const auto J = jacobian(b, program, joint_rules(sym, g.sums, g.revolute, true));
    std::vector<GiNaC::ex> out;
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        out.push_back(J[i][j]);
        names.push_back(fmt::format("dtau_dq[{}]", i * n + j));
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // Viscous friction F_i = Fv_i qd_i; Coulomb friction is constant for qd_i != 0.
        out.push_back(J[i][n + j] + (i == j ? tree.bodies[i].viscous : GiNaC::ex(0)));
        names.push_back(fmt::format("dtau_dqd[{}]", i * n + j));
      }
    GeneratedFunction f = finish("inverse_dynamics_derivatives",
                  "d tau/dq and d tau/dqd of inverse_dynamics, row-major: dtau_dq[i*dof + j] = "
                  "d tau_i / d q_j (d tau/d qdd is M(q)), by forward-mode differentiation of its "
                  "program." +
                      std::string(g.has_friction
                                      ? " Friction: the viscous coefficients are on the diagonal "
                                        "of dtau_dqd; Coulomb friction is constant away from "
                                        "qd_i = 0 and contributes 0."
                                      : ""),
                  "const Scalar* q, const Scalar* qd, const Scalar* qdd, Scalar* dtau_dq, "
                  "Scalar* dtau_dqd",
                  b, out, names);
    f.first_use_order = true;
    return f;
  }); });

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
