// generate --regressor: regressor, base_parameters, base_parameters_from_standard (regressor.hpp).

#include "regressor.hpp"

#include <fmt/format.h>

#include <chrono>

#include "symdyn/runtime/newton_euler.hpp"

namespace symdyn::identify {

using GiNaC::ex;

namespace {

// Y, row-major dof x p, with or without the angle sums of parallel joints.
GeneratedFunction regressor(const GeneratedModel& g, const SymbolTable& sym, const SymTree& tree,
                            const BaseParameters& bp, bool with_sums, const FinishFn& finish) {
  const int n = tree.dof();
  const int p = static_cast<int>(bp.base.size());
  std::vector<rt::JointPosition<ex>> pos(n);
  for (int i = 0; i < n; ++i) {
    if (tree.bodies[i].kind == rt::JointKind::Revolute) {
      pos[i].c = sym.c(i);
      pos[i].s = sym.s(i);
    } else {
      pos[i].d = tree.bodies[i].offset + sym.q(i);
    }
  }
  rt::AngleSums<ex> sums;
  sums.top = g.sums.top;
  sums.pos.resize(n);
  for (int i = 0; i < n; ++i)
    if (sums.top[i] != i) {
      sums.pos[i].c = g.sums.c[i];
      sums.pos[i].s = g.sums.s[i];
    }
  std::vector<ex> qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    qd[i] = sym.qd(i);
    qdd[i] = sym.qdd(i);
  }
  SymTree bare = tree;
  for (auto& b : bare.bodies) {
    b.has_moments = true;
    b.mass = b.armature = 0;
    b.h = {0, 0, 0};
    b.J = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  }
  rt::NewtonEulerOptions opt;
  opt.first_moments = true;
  opt.armature = false;
  ProgramBuilder b;
  std::vector<std::vector<ex>> Y(n, std::vector<ex>(p, ex(0)));
  std::vector<std::string> epilogue;
  for (int k = 0; k < p; ++k) {
    const auto& bk = bp.base[k];
    const int j = bk.link;
    if (bk.kind == Kind::Ia) {
      Y[j][k] = qdd[j];
      continue;
    }
    if (bk.kind == Kind::Fv) {
      Y[j][k] = qd[j];
      continue;
    }
    if (bk.kind == Kind::Fcp || bk.kind == Kind::Fcn) {
      // 1 for qd_j > 0 (Fcp) or qd_j < 0 (Fcn), else 0, through the header's
      // detail::coulomb_friction (a SIMD scalar's own is found by argument-dependent lookup).
      if (epilogue.empty()) epilogue.push_back("using detail::coulomb_friction;");
      epilogue.push_back(fmt::format("Y[{}] = coulomb_friction(qd[{}], Scalar({}), Scalar({}));",
                                     j * p + k, j, bk.kind == Kind::Fcp ? 1 : 0,
                                     bk.kind == Kind::Fcp ? 0 : 1));
      continue;
    }
    SymTree t = bare;
    auto& body = t.bodies[j];
    constexpr int kJ[6] = {0, 1, 2, 4, 5, 8};
    for (int e = 0; e < 6; ++e) {
      const int r = kJ[e] / 3, c = kJ[e] % 3;
      body.J[3 * r + c] = body.J[3 * c + r] = bk.direction[e];
    }
    for (int e = 0; e < 3; ++e) body.h[e] = bk.direction[6 + e];
    body.mass = bk.direction[9];
    b.section(fmt::format("Column {} of Y: {}", k + 1, bk.name));
    std::vector<ex> tau(n);
    rt::newton_euler(t, pos.data(), qd.data(), qdd.data(), tau.data(), b, opt,
                     static_cast<std::vector<rt::LinkQuantities<ex>>*>(nullptr),
                     with_sums ? &sums : nullptr);
    for (int i = 0; i < n; ++i) Y[i][k] = tau[i];
  }
  std::vector<ex> outputs;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < p; ++k) {
      if ((bp.base[k].kind == Kind::Fcp || bp.base[k].kind == Kind::Fcn) && bp.base[k].link == i)
        continue;
      outputs.push_back(Y[i][k]);
      names.push_back(fmt::format("Y[{}]", i * p + k));
    }
  auto f = finish("regressor",
                  "Y(q, qd, qdd), the regressor of the base parameters: tau = Y beta (row-major, "
                  "dof x num_base_parameters; columns in the order of base_parameter_names).",
                  "const Scalar* q, const Scalar* qd, const Scalar* qdd, Scalar* Y", b, outputs,
                  names);
  f.epilogue = epilogue;
  return f;
}

}  // namespace

void add_functions(GeneratedModel& g, const Model& model, const SymbolTable& sym,
                   const SymTree& tree, const std::function<void(const std::string&)>& starting,
                   const FinishFn& finish) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const BaseParameters bp = base_parameters(model, sym, tree);
  g.base_parameter_names.clear();
  g.standard_parameter_names.clear();
  for (const auto& b : bp.base) g.base_parameter_names.push_back(b.name);
  for (const auto& s : bp.standard) g.standard_parameter_names.push_back(s.name);

  if (starting) starting("regressor");
  // A sine or cosine costs about 12 operations (see codegen.cpp).
  auto cost = [](const GeneratedFunction& f) {
    return f.ops.mul + f.ops.add + f.ops.div + f.sum_ops.mul + f.sum_ops.add + 12 * f.ops.trig;
  };
  GeneratedFunction Y = regressor(g, sym, tree, bp, false, finish);
  if (!g.sums.joints.empty()) {
    GeneratedFunction summed = regressor(g, sym, tree, bp, true, finish);
    if (cost(summed) < cost(Y)) Y = std::move(summed);
  }
  Y.seconds = seconds();
  g.functions.push_back(std::move(Y));

  const int p = static_cast<int>(bp.base.size());
  std::vector<std::string> beta_names;
  for (int k = 0; k < p; ++k) beta_names.push_back(fmt::format("beta[{}]", k));

  if (starting) starting("base_parameters");
  const auto t1 = std::chrono::steady_clock::now();
  GiNaC::exmap values;
  for (const auto& s : bp.standard) values[s.symbol] = s.value;
  std::vector<ex> beta;
  for (const auto& b : bp.base) beta.push_back(b.formula.subs(values).expand());
  const ProgramBuilder none;
  auto f = finish("base_parameters",
                  "beta, the model's own base parameters (in the order of base_parameter_names): "
                  "base_parameters_from_standard of its standard parameters.",
                  "Scalar* beta", none, beta, beta_names);
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  g.functions.push_back(std::move(f));

  if (starting) starting("base_parameters_from_standard");
  const auto t2 = std::chrono::steady_clock::now();
  std::vector<ex> formulas;
  for (const auto& b : bp.base) formulas.push_back(b.formula);
  auto fs = finish("base_parameters_from_standard",
                   "beta from the standard parameters, the grouping formulas: `standard` holds "
                   "num_standard_parameters values, link by link in Khalil's order (XX XY XZ YY "
                   "YZ ZZ about the link frame origin, MX MY MZ, M, then Ia, Fv, Fcp, Fcn where "
                   "the model has them), as standard_parameter_names lists them.",
                   "const Scalar* standard, Scalar* beta", none, formulas, beta_names);
  for (size_t i = 0; i < bp.standard.size(); ++i)
    fs.names[bp.standard[i].name] = fmt::format("standard[{}]", i);
  fs.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  g.functions.push_back(std::move(fs));
}

}  // namespace symdyn::identify
