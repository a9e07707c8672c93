#include "symdyn/codegen.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <set>

#include "symdyn/error.hpp"

#include "derivatives/derivatives.hpp"
#include "identify/regressor.hpp"
#include "symdyn/cpp_printer.hpp"
#include "symdyn/optimize.hpp"
#include "symdyn/regroup.hpp"
#include "symdyn/runtime/crba.hpp"
#include "symdyn/runtime/newton_euler.hpp"

namespace symdyn {

using GiNaC::ex;

namespace {

struct Inputs {
  std::vector<ex> qd, qdd;
  bool gravity = true;
  bool armature = true;
  bool sums = false;  // angle sums for runs of parallel joints (rt::AngleSums)
};

class Generator {
 public:
  Generator(const SymbolTable& sym, const SymTree& tree, const AngleSumSymbols& sums)
      : sym_(sym), tree_(regroup(tree)), n_(tree.dof()) {
    pos_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      if (tree.bodies[i].kind == rt::JointKind::Revolute) {
        pos_[i].c = sym.c(i);
        pos_[i].s = sym.s(i);
      } else {
        pos_[i].d = tree.bodies[i].offset + sym.q(i);
      }
    }
    sums_.top = sums.top;
    sums_.pos.resize(n_);
    // A leaf whose angle no torque depends on is computed at theta = 0 (see angle_free_leaves);
    // it then needs no angle sum either.
    const auto free = angle_free_leaves(tree_);
    for (int i = 0; i < n_; ++i)
      if (free[i]) {
        pos_[i].c = 1;
        pos_[i].s = 0;
        sums_.top[i] = i;
      }
    for (int i = 0; i < n_; ++i)
      if (sums_.top[i] != i) {
        sums_.pos[i].c = sums.c[i];
        sums_.pos[i].s = sums.s[i];
      }
  }

  int n() const { return n_; }
  std::vector<ex> zeros() const { return std::vector<ex>(n_, ex(0)); }
  std::vector<ex> unit(int j) const {
    auto v = zeros();
    v[j] = 1;
    return v;
  }
  std::vector<ex> qd() const {
    std::vector<ex> v;
    for (int i = 0; i < n_; ++i) v.push_back(sym_.qd(i));
    return v;
  }
  std::vector<ex> qdd() const {
    std::vector<ex> v;
    for (int i = 0; i < n_; ++i) v.push_back(sym_.qdd(i));
    return v;
  }

  // One run of the customized Newton-Euler into `b`.
  std::vector<ex> run(ProgramBuilder& b, const Inputs& in) const {
    std::vector<ex> tau(n_);
    rt::NewtonEulerOptions opt;
    opt.gravity = in.gravity;
    opt.armature = in.armature;
    opt.first_moments = true;  // the regrouped parameters are moments about the link origins
    rt::newton_euler(tree_, pos_.data(), in.qd.data(), in.qdd.data(), tau.data(), b, opt,
                     static_cast<std::vector<rt::LinkQuantities<ex>>*>(nullptr),
                     in.sums ? &sums_ : nullptr);
    return tau;
  }

  // Lower triangle of M, row-major (i >= j), computed column by column.
  std::vector<std::vector<ex>> mass_matrix(ProgramBuilder& b, bool sums) const {
    std::vector<std::vector<ex>> M(n_, std::vector<ex>(n_, ex(0)));
    for (int j = 0; j < n_; ++j) {
      b.section(fmt::format("Column {} of M: tau(q, 0, e_{}) without gravity", j + 1, j + 1));
      const auto col = run(b, {zeros(), unit(j), false, true, sums});
      for (int i = j; i < n_; ++i) M[i][j] = M[j][i] = col[i];
    }
    return M;
  }

  // The same lower triangle by the composite-rigid-body algorithm (rt::crba), without angle sums.
  std::vector<std::vector<ex>> mass_matrix_crba(ProgramBuilder& b) const {
    std::vector<ex> flat(static_cast<size_t>(n_) * n_);
    rt::crba(tree_, pos_.data(), flat.data(), b);
    std::vector<std::vector<ex>> M(n_, std::vector<ex>(n_, ex(0)));
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) M[i][j] = flat[i * n_ + j];
    return M;
  }

  // C_craig columns (coefficient of qd_j^2) and B_craig columns (of qd_j qd_k).
  void craig_terms(ProgramBuilder& b, std::vector<std::vector<ex>>& C,
                   std::vector<std::vector<ex>>& B, bool sums) const {
    C.assign(n_, std::vector<ex>(n_, ex(0)));
    B.assign(n_, std::vector<ex>(n_ * (n_ - 1) / 2, ex(0)));
    std::vector<std::vector<ex>> single(n_);
    for (int j = 0; j < n_; ++j) {
      b.section(fmt::format("Centrifugal column {}: tau(q, e_{}, 0) without gravity", j + 1, j + 1));
      single[j] = run(b, {unit(j), zeros(), false, false, sums});
      for (int i = 0; i < n_; ++i) C[i][j] = single[j][i];
    }
    int col = 0;
    for (int j = 0; j < n_; ++j)
      for (int k = j + 1; k < n_; ++k, ++col) {
        auto v = unit(j);
        v[k] = 1;
        b.section(fmt::format("Coriolis column ({},{}): tau(q, e_{} + e_{}, 0) - centrifugal", j + 1,
                              k + 1, j + 1, k + 1));
        const auto both = run(b, {v, zeros(), false, false, sums});
        for (int i = 0; i < n_; ++i) B[i][col] = b(both[i] - single[j][i] - single[k][i]);
      }
  }

 private:
  const SymbolTable& sym_;
  const SymTree tree_;  // regrouped inertial parameters
  int n_;
  std::vector<rt::JointPosition<ex>> pos_;
  rt::AngleSums<ex> sums_;
};

// Which joints' cosines and sines (and angle sums') a program uses.
class TrigUse {
 public:
  TrigUse(const SymbolTable& sym, const AngleSumSymbols& sums) {
    for (int i = 0; i < sym.dof(); ++i) {
      which_[sym.c(i)].push_back({0, i});
      which_[sym.s(i)].push_back({1, i});
      if (sums.top[i] != i) {
        which_[sums.c[i]].push_back({2, i});
        which_[sums.s[i]].push_back({3, i});
      }
    }
  }
  void collect(const ex& e) {
    if (isa<GiNaC::symbol>(e)) {
      auto it = which_.find(e);
      if (it != which_.end())
        for (const auto& [set, i] : it->second) used[set].insert(i);
      return;
    }
    for (size_t k = 0; k < e.nops(); ++k) collect(e.op(k));
  }
  std::set<int> used[4];  // cos, sin, cos of a sum, sin of a sum: the joints

 private:
  std::map<ex, std::vector<std::pair<int, int>>, GiNaC::ex_is_less> which_;
};

// Runs of parallel revolute joints: body i continues its parent's run when both are revolute,
// the axes are equal and R0 is exactly the identity (see rt::AngleSums).
AngleSumSymbols angle_sum_symbols(const SymTree& tree) {
  const int n = tree.dof();
  AngleSumSymbols s;
  s.top.resize(n);
  s.c.resize(n);
  s.s.resize(n);
  s.label.resize(n);
  auto exactly = [](const ex& a, const ex& b) { return (a - b).expand().is_zero(); };
  for (int i = 0; i < n; ++i) {
    s.top[i] = i;
    const auto& b = tree.bodies[i];
    if (b.kind != rt::JointKind::Revolute || b.parent < 0) continue;
    const auto& p = tree.bodies[b.parent];
    if (p.kind != rt::JointKind::Revolute) continue;
    bool parallel = true;
    for (int r = 0; r < 3; ++r) {
      parallel = parallel && exactly(b.axis[r], p.axis[r]);
      for (int c = 0; c < 3; ++c) parallel = parallel && exactly(b.R0[3 * r + c], r == c ? 1 : 0);
    }
    if (!parallel) continue;
    s.top[i] = s.top[b.parent];
    std::vector<int> run;
    for (int k = i; k != s.top[i]; k = tree.bodies[k].parent) run.insert(run.begin(), k);
    run.insert(run.begin(), s.top[i]);
    s.joints.push_back(run);
    std::string label;
    for (int k : run) label += (label.empty() || n <= 9 ? "" : "_") + std::to_string(k + 1);
    s.label[i] = label;
    s.c[i] = GiNaC::symbol("c" + label);
    s.s[i] = GiNaC::symbol("s" + label);
  }
  return s;
}

// The longest chain of dependent operations of f's q overload, as emitted (balanced sums and
// products): sines and cosines are ready after kSinCosDepth, an angle sum two steps per joint
// after them (the addition formulas).
int critical_path(const GeneratedFunction& f, const SymbolTable& sym, const AngleSumSymbols& sums) {
  CppPrinter pr({});
  set_sin_cos_depths(pr, sym.dof(), sums, 2);
  int longest = 0;
  for (const auto& a : f.program.body) pr.set_depth(a.lhs.get_name(), pr.depth(a.rhs));
  for (const auto& o : f.program.outputs) longest = std::max(longest, pr.depth(o));
  return longest;
}

void set_trig_use(GeneratedFunction& f, const SymbolTable& sym, const AngleSumSymbols& sums);

GeneratedFunction finish(std::string name, std::string doc, std::string args,
                         const ProgramBuilder& b, const std::vector<ex>& outputs,
                         std::vector<std::string> out_names, const SymbolTable& sym,
                         const AngleSumSymbols& sums, const GenerateOptions& options) {
  GeneratedFunction f;
  f.name = std::move(name);
  f.doc = std::move(doc);
  f.arguments = std::move(args);
  // cos^2 + sin^2 = 1 for every joint angle and every angle sum.
  std::vector<std::pair<ex, ex>> unit_pairs;
  for (int i = 0; i < sym.dof(); ++i) {
    unit_pairs.emplace_back(sym.c(i), sym.s(i));
    if (sums.top[i] != i) unit_pairs.emplace_back(sums.c[i], sums.s[i]);
  }
  OptimizeOptions opt;
  opt.unit_pairs = std::move(unit_pairs);
  opt.level = options.level;
  opt.stats = options.stats;
  opt.skip = options.skip_passes;
  opt.cache = options.optimize_cache;
  // The rescale_pairs budget is for the Coriolis matrices and the derivatives only: tau, M, G, V,
  // q'' and the identification functions keep both runs at any size (the M of a 50-joint chain
  // grew 3.6% without its first).
  const std::string suffix = "_derivatives";
  const bool derivative = f.name.size() > suffix.size() &&
                          f.name.compare(f.name.size() - suffix.size(), suffix.size(), suffix) == 0;
  const bool budget = derivative || f.name == "coriolis_matrix" || f.name == "craig_coriolis" ||
                      f.name == "craig_centrifugal";
  if (!budget) opt.one_rescale_pairs_above = std::numeric_limits<size_t>::max();
  f.program = optimize(b.finish(outputs), "t", opt);
  f.outputs = std::move(out_names);
  set_trig_use(f, sym, sums);
  return f;
}

// The sines, cosines and angle sums f.program reads, and its operation count.
void set_trig_use(GeneratedFunction& f, const SymbolTable& sym, const AngleSumSymbols& sums) {
  TrigUse trig(sym, sums);
  for (const auto& a : f.program.body) trig.collect(a.rhs);
  for (const auto& o : f.program.outputs) trig.collect(o);
  const std::set<int>& sum_c = trig.used[2];
  const std::set<int>& sum_s = trig.used[3];
  f.cos_joints.assign(trig.used[0].begin(), trig.used[0].end());
  f.sin_joints.assign(trig.used[1].begin(), trig.used[1].end());
  f.sum_cos.assign(sum_c.begin(), sum_c.end());
  f.sum_sin.assign(sum_s.begin(), sum_s.end());
  // cos(a + b) = cos a cos b - sin a sin b and sin(a + b) = sin a cos b + cos a sin b, one joint
  // at a time along the run: both of every shorter sum and of every joint of the run.
  std::set<int> need(sum_c.begin(), sum_c.end()), joints;
  need.insert(sum_s.begin(), sum_s.end());
  for (auto it = need.rbegin(); it != need.rend(); ++it)  // inserts only smaller, later, items
    for (const auto& run : sums.joints) {
      if (run.back() != *it) continue;
      for (size_t k = 0; k < run.size(); ++k) {
        joints.insert(run[k]);
        if (k >= 1 && k + 1 < run.size()) need.insert(run[k]);
      }
    }
  f.formula_sums.assign(need.begin(), need.end());
  f.formula_joints.assign(joints.begin(), joints.end());
  std::set<int> c_all = trig.used[0], s_all = trig.used[1];
  c_all.insert(joints.begin(), joints.end());
  s_all.insert(joints.begin(), joints.end());
  f.ops = count_ops(f.program);
  f.ops.trig += static_cast<int>(c_all.size() + s_all.size());
  f.sum_ops.mul = 4 * static_cast<int>(need.size());
  f.sum_ops.add = 2 * static_cast<int>(need.size());
}

std::string idx(int i) { return std::to_string(i); }

// The first joint that moves nothing: it and every body beyond it have exactly zero mass,
// inertia and armature. M(q) then has a zero row and column for every q (no forward dynamics).
// -1 if there is none.
// Thrown by the forward dynamics' LDL^T when pivot `joint` is exactly 0.
struct SingularPivot {
  int joint;
};

int motionless_joint(const SymTree& tree) {
  const int n = tree.dof();
  std::vector<bool> carries(n, false);
  for (int i = n - 1; i >= 0; --i) {
    const auto& b = tree.bodies[i];
    bool any = carries[i] || !b.mass.expand().is_zero() || !b.armature.expand().is_zero();
    for (const auto& e : b.inertia) any = any || !e.expand().is_zero();
    carries[i] = any;
    if (any && b.parent >= 0) carries[b.parent] = true;
  }
  for (int i = 0; i < n; ++i)
    if (!carries[i]) return i;
  return -1;
}

}  // namespace

void set_sin_cos_depths(CppPrinter& pr, int dof, const AngleSumSymbols& sums, int per_joint) {
  for (int j = 0; j < dof; ++j) {
    pr.set_depth("c" + std::to_string(j + 1), kSinCosDepth);
    pr.set_depth("s" + std::to_string(j + 1), kSinCosDepth);
  }
  for (const auto& run : sums.joints) {
    const int depth = kSinCosDepth + per_joint * (static_cast<int>(run.size()) - 1);
    pr.set_depth("c" + sums.label[run.back()], depth);
    pr.set_depth("s" + sums.label[run.back()], depth);
  }
}

std::map<std::string, std::string> cpp_names(const SymbolTable& sym, bool parameters_struct) {
  std::map<std::string, std::string> names;
  for (int i = 0; i < sym.dof(); ++i) {
    names[sym.q(i).get_name()] = "q[" + idx(i) + "]";
    names[sym.qd(i).get_name()] = "qd[" + idx(i) + "]";
    names[sym.qdd(i).get_name()] = "qdd[" + idx(i) + "]";
    names["tau" + std::to_string(i + 1)] = "tau[" + idx(i) + "]";
  }
  if (parameters_struct)
    for (const auto& p : sym.parameter_names()) names[p] = "p." + p;
  return names;
}

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> names = {
      "inverse_dynamics", "mass_matrix",    "gravity",           "coriolis_centrifugal",
      "coriolis_matrix",  "craig_coriolis", "craig_centrifugal", "friction",
      "forward_dynamics",
      // derivatives/derivatives.hpp
      "inverse_dynamics_derivatives", "forward_dynamics_derivatives", "gravity_derivatives"};
  return names;
}

std::vector<std::string> parse_function_list(const std::string& list, const std::string& where) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    std::string name = list.substr(start, end - start);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    start = end + 1;
    if (name.empty()) continue;
    const auto& all = function_names();
    if (std::find(all.begin(), all.end(), name) == all.end()) {
      std::string valid;
      for (const auto& f : all) valid += (valid.empty() ? "" : ", ") + f;
      throw InputError({where, 0, 0}, "unknown function '" + name + "' in --functions; the functions are: " + valid);
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty())
    throw InputError({where, 0, 0}, "--functions names no function; give a comma-separated list, e.g. inverse_dynamics,mass_matrix");
  return out;
}

GeneratedModel generate_model(const Model& model, const SymbolTable& sym, const SymTree& tree,
                              const std::string& ns, const GenerateOptions& given) {
  GenerateOptions options = given;
  if (!options.optimize_cache) options.optimize_cache = make_optimize_cache();
  GeneratedModel g;
  g.name = model.name;
  g.ns = ns.empty() ? model.name : ns;
  g.dof = tree.dof();
  g.parameters = sym.parameter_names();
  g.has_friction = tree.has_friction;
  g.source_file = model.source_file;
  g.source_sha256 = model.source_sha256;
  const int n = g.dof;
  g.names = cpp_names(sym, !g.parameters.empty());
  const CppPrinter offsets(g.names);
  for (const auto& b : tree.bodies) g.revolute.push_back(b.kind == rt::JointKind::Revolute);
  for (const auto& b : tree.bodies)
    g.joint_offsets.push_back(b.kind == rt::JointKind::Revolute && !b.offset.is_zero()
                                  ? offsets.print(b.offset)
                                  : "");
  g.sums = angle_sum_symbols(tree);
  if (options.progress)
    options.progress(fmt::format("regrouping the inertial parameters of {} links", tree.dof()));
  const Generator gen(sym, tree, g.sums);
  // The functions asked for (all by default), and progress as each one is built.
  auto listed = [&](const std::string& name) {
    return options.functions.empty() || std::find(options.functions.begin(), options.functions.end(),
                                                  name) != options.functions.end();
  };
  // forward_dynamics_derivatives calls forward_dynamics, mass_matrix and
  // inverse_dynamics_derivatives, so they come with it.
  // A joint that moves no mass (a massless, inertia-free last link): M(q) is singular for every
  // q, so there is no forward dynamics; the rest is generated (README "Bad input").
  int still = motionless_joint(tree);
  if (still >= 0) {
    const std::string link = tree.bodies[still].name;
    SourceLoc at{model.source_file, 0, 0};
    for (const auto& l : model.links)
      if (l.name == link && !l.loc.file.empty()) at = l.loc;
    const std::string why = fmt::format(
        "joint {} (link '{}') moves no mass: it and every link beyond it have zero mass, inertia "
        "and armature, so M(q) is singular for every q and forward dynamics does not exist",
        still + 1, link);
    if (!options.functions.empty() && (listed("forward_dynamics") || listed("forward_dynamics_derivatives")))
      throw InputError(at, why + "; give the link a mass, an inertia or armature, or leave "
                                 "forward_dynamics out of --functions");
    g.notes.push_back(why + "; forward_dynamics is not generated (give the link a mass, an "
                            "inertia or armature to get it)");
  }
  auto want = [&](const std::string& name) {
    if (still >= 0 && (name == "forward_dynamics" || name == "forward_dynamics_derivatives"))
      return false;
    return listed(name) ||
           (listed("forward_dynamics_derivatives") &&
            (name == "forward_dynamics" || name == "mass_matrix" ||
             name == "inverse_dynamics_derivatives"));
  };
  if (!g.has_friction && !options.functions.empty() &&
      std::find(options.functions.begin(), options.functions.end(), "friction") !=
          options.functions.end())
    throw InputError({model.source_file, 0, 0},
                     "--functions asks for friction, but the model declares no friction (viscous, "
                     "coulomb or motor fields); leave friction out of the list");
  int total = 0, done = 0;
  for (const auto& name : function_names())
    if (want(name) && (name != "friction" || g.has_friction)) ++total;
  auto starting = [&](const std::string& name) {
    if (options.progress) options.progress(fmt::format("generating {} ({}/{})", name, ++done, total));
  };
  // One builder for every function: what two functions have in common (the columns of M in
  // mass_matrix and forward_dynamics, the Coriolis runs of three functions) is derived once;
  // each function's program keeps only what its outputs need.
  ProgramBuilder b;
  auto names = [&](const std::string& array, int count) {
    std::vector<std::string> v;
    for (int i = 0; i < count; ++i) v.push_back(array + "[" + idx(i) + "]");
    return v;
  };
  auto friction_lines = [&](const std::string& target, bool add) {
    std::vector<std::string> lines;
    if (!g.has_friction) return lines;
    lines.push_back("Scalar f[dof];");
    lines.push_back(g.parameters.empty() ? "friction(qd, f);" : "friction(p, qd, f);");
    for (int i = 0; i < n; ++i)
      lines.push_back(fmt::format("{}[{}] {}= f[{}];", target, i, add ? "+" : "-", i));
    return lines;
  };

  // Each function is built without and, where the robot has parallel joints, with angle sums;
  // the cheaper q overload is kept (the plain one on a tie). A sine or cosine is costed as 12
  // operations: detail::sin_cos takes about 50 for both, on two-wide vectors at -O3. Each step
  // of the longest chain of dependent operations costs 2 more: tau from q waits for its sines and
  // cosines, then mostly for that chain (when it was chosen, the PUMA 560's tau with c23 had a
  // chain of 28 instead of 35 and was 3% faster for 4 more operations; now it has fewer too).
  auto cost = [&](const GeneratedFunction& f) {
    return f.ops.mul + f.ops.add + f.ops.div + f.sum_ops.mul + f.sum_ops.add + 12 * f.ops.trig +
           2 * critical_path(f, sym, g.sums);
  };
  auto cheaper = [&](const std::function<GeneratedFunction(bool)>& build) {
    GeneratedFunction plain = build(false);
    if (g.sums.joints.empty()) return plain;
    GeneratedFunction summed = build(true);
    return cost(summed) < cost(plain) ? summed : plain;
  };
  // The functions of the velocity products (V, the two Coriolis matrices, Craig's C) and the
  // forward dynamics are parts of tau: at the default level they take the variant tau chose when
  // it won by more than 2% of the other's cost, and are built once instead of twice (on every
  // bundled robot and UR arm their own choice is the same, by 4 to 11%). Otherwise, and with
  // --optimize max, both are built. Set when inverse_dynamics is built.
  std::optional<bool> tau_sums;
  auto add = [&](const std::string& name, const std::function<GeneratedFunction(bool)>& build,
                 bool follows_tau = false) {
    if (!want(name)) return;
    starting(name);
    const auto t0 = std::chrono::steady_clock::now();
    if (follows_tau && tau_sums) {
      g.functions.push_back(build(*tau_sums));
    } else if (name == "inverse_dynamics" && !g.sums.joints.empty()) {
      GeneratedFunction plain = build(false);
      GeneratedFunction summed = build(true);
      const int cp = cost(plain), cs = cost(summed);
      if (options.level != OptimizeLevel::Max && 50 * std::abs(cp - cs) > std::max(cp, cs))
        tau_sums = cs < cp;
      g.functions.push_back(cs < cp ? std::move(summed) : std::move(plain));
    } else {
      g.functions.push_back(cheaper(build));
    }
    g.functions.back().seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  auto add_following_tau = [&](const std::string& name,
                               const std::function<GeneratedFunction(bool)>& build) {
    add(name, build, true);
  };

  const std::function<GeneratedFunction(bool)> build_tau = [&](bool s) {
    const auto tau = gen.run(b, {gen.qd(), gen.qdd(), true, true, s});
    auto f = finish("inverse_dynamics",
                    g.has_friction ? "tau = M(q) qdd + V(q, qd) + G(q) + F(qd): inverse dynamics "
                                     "(Newton-Euler), armature and friction included."
                                   : "tau = M(q) qdd + V(q, qd) + G(q): inverse dynamics "
                                     "(Newton-Euler)" +
                                         std::string(tree.has_armature ? ", armature included." : "."),
                    "const Scalar* q, const Scalar* qd, const Scalar* qdd, Scalar* tau", b, tau,
                    names("tau", n), sym, g.sums, options);
    f.epilogue = friction_lines("tau", true);
    if (g.has_friction) f.ops.add += n;
    return f;
  };
  add("inverse_dynamics", build_tau);
  // M: Newton-Euler columns (plain or with angle sums) or the composite-rigid-body algorithm
  // (plain; built once), whichever costs less; Newton-Euler on a tie.
  std::optional<GeneratedFunction> mass_crba;
  auto mass_function = [&](const std::vector<std::vector<ex>>& M, bool crba) {
    std::vector<ex> out;
    std::vector<std::string> out_names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) {
        out.push_back(M[i][j]);
        out_names.push_back(fmt::format("M[{}]", i * n + j));
      }
    auto f = finish("mass_matrix",
                    "M(q), the joint-space mass matrix (row-major, symmetric" +
                        std::string(tree.has_armature ? ", armature on the diagonal" : "") + ")" +
                        (crba ? ", by the composite-rigid-body algorithm." : "."),
                    "const Scalar* q, Scalar* M", b, out, out_names, sym, g.sums, options);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        f.epilogue.push_back(fmt::format("M[{}] = M[{}];", i * n + j, j * n + i));
    return f;
  };
  add("mass_matrix", [&](bool s) {
    GeneratedFunction ne = mass_function(gen.mass_matrix(b, s), false);
    if (!mass_crba) mass_crba = mass_function(gen.mass_matrix_crba(b), true);
    return cost(*mass_crba) < cost(ne) ? *mass_crba : ne;
  });
  const std::function<GeneratedFunction(bool)> build_gravity = [&](bool s) {
    const auto G = gen.run(b, {gen.zeros(), gen.zeros(), true, false, s});
    return finish("gravity", "G(q), the gravity torques: tau at qd = qdd = 0.",
                  "const Scalar* q, Scalar* g", b, G, names("g", n), sym, g.sums, options);
  };
  add("gravity", build_gravity);
  add_following_tau("coriolis_centrifugal", [&](bool s) {
    const auto V = gen.run(b, {gen.qd(), gen.zeros(), false, false, s});
    return finish("coriolis_centrifugal",
                  "V(q, qd) = B(q)[qd qd] + C(q)[qd^2], the Coriolis and centrifugal torques.",
                  "const Scalar* q, const Scalar* qd, Scalar* v", b, V, names("v", n), sym,
                  g.sums, options);
  });
  // coriolis_matrix, craig_coriolis, craig_centrifugal
  std::vector<std::vector<ex>> C_plain, B_plain, C_summed, B_summed;
  if (want("coriolis_matrix") || want("craig_coriolis") || want("craig_centrifugal")) {
    if (!tau_sums || !*tau_sums) gen.craig_terms(b, C_plain, B_plain, false);
    if (!g.sums.joints.empty() && (!tau_sums || *tau_sums))
      gen.craig_terms(b, C_summed, B_summed, true);
  }
  add_following_tau("coriolis_matrix", [&](bool s) {
    const auto& C = s ? C_summed : C_plain;
    const auto& B = s ? B_summed : B_plain;
    const auto qd = gen.qd();
    std::vector<ex> out;
    std::vector<std::string> out_names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        ex cij = C[i][j] * qd[j];
        for (int k = 0; k < n; ++k) {
          if (k == j) continue;
          const int col = j < k ? j * n - j * (j + 1) / 2 + (k - j - 1)
                                : k * n - k * (k + 1) / 2 + (j - k - 1);
          cij += B[i][col] * qd[k] / 2;
        }
        out.push_back(b(cij));
        out_names.push_back(fmt::format("C[{}]", i * n + j));
      }
    return finish(
        "coriolis_matrix",
        "C(q, qd) with C(q, qd) qd = V(q, qd), from the Christoffel symbols of the first kind, "
        "so that dM/dt - 2 C is skew-symmetric (row-major).",
        "const Scalar* q, const Scalar* qd, Scalar* C", b, out, out_names, sym, g.sums, options);
  });
  add_following_tau("craig_coriolis", [&](bool s) {
    const auto& B = s ? B_summed : B_plain;
    std::vector<ex> out;
    std::vector<std::string> out_names;
    const int cols = n * (n - 1) / 2;
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < cols; ++c) {
        out.push_back(B[i][c]);
        out_names.push_back(fmt::format("B[{}]", i * cols + c));
      }
    if (cols > 0)
      return finish(
          "craig_coriolis",
          "B(q), Craig's Coriolis matrix, n x n(n-1)/2 row-major: column (j,k), j < k, in the "
          "order (1,2),(1,3)..(1,n),(2,3).., multiplies qd_j qd_k.",
          "const Scalar* q, Scalar* B", b, out, out_names, sym, g.sums, options);
    return finish("craig_coriolis", "B(q), Craig's Coriolis matrix: empty for one joint.",
                  "const Scalar* q, Scalar* B", b, {}, {}, sym, g.sums, options);
  });
  add_following_tau("craig_centrifugal", [&](bool s) {
    const auto& C = s ? C_summed : C_plain;
    std::vector<ex> out;
    std::vector<std::string> out_names;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        out.push_back(C[i][j]);
        out_names.push_back(fmt::format("C[{}]", i * n + j));
      }
    return finish("craig_centrifugal",
                  "C(q), Craig's centrifugal matrix, n x n row-major: column j multiplies qd_j^2.",
                  "const Scalar* q, Scalar* C", b, out, out_names, sym, g.sums, options);
  });
  // friction
  if (g.has_friction) {  // inverse_dynamics and forward_dynamics call it
    starting("friction");
    GeneratedFunction f;
    f.name = "friction";
    f.doc = "F(qd), joint friction: viscous qd + Coulomb (the qd > 0 value, the qd < 0 value, "
            "0 at rest).";
    f.arguments = "const Scalar* qd, Scalar* f";
    const CppPrinter pr(cpp_names(sym, !g.parameters.empty()));
    for (int i = 0; i < n; ++i) {
      const auto& body = tree.bodies[i];
      const std::string q = fmt::format("qd[{}]", i);
      const bool coulomb = !body.coulomb_pos.is_zero() || !body.coulomb_neg.is_zero();
      f.epilogue.push_back(fmt::format(
          "f[{}] = {};", i, body.viscous.is_zero() ? "Scalar(0)" : pr.print(body.viscous * sym.qd(i))));
      if (coulomb) {
        // detail::coulomb_friction, or a SIMD scalar's own (a select) by argument-dependent lookup.
        if (std::find(f.epilogue.begin(), f.epilogue.end(), "using detail::coulomb_friction;") ==
            f.epilogue.end())
          f.epilogue.insert(f.epilogue.begin(), "using detail::coulomb_friction;");
        f.epilogue.push_back(fmt::format("f[{}] += coulomb_friction({}, {}, {});", i, q,
                                         pr.print(body.coulomb_pos), pr.print(body.coulomb_neg)));
      }
      f.ops.mul += body.viscous.is_zero() ? 0 : 1;
      f.ops.add += (!body.viscous.is_zero() && coulomb) ? 1 : 0;
    }
    g.functions.push_back(std::move(f));
  }
  // M as for mass_matrix: Newton-Euler columns or the composite-rigid-body algorithm, whichever
  // makes the cheaper function (Newton-Euler on a tie).
  auto forward = [&](bool s, bool crba) {
    const auto M = crba ? gen.mass_matrix_crba(b) : gen.mass_matrix(b, s);
    b.section("Bias torques h = tau(q, qd, 0) = V + G");
    const auto h = gen.run(b, {gen.qd(), gen.zeros(), true, false, s});
    std::vector<ex> rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = GiNaC::symbol("tau" + std::to_string(i + 1)) - h[i];
    // Unrolled LDL^T of M (exact zeros of M prune the factorisation), then the two solves.
    b.section("LDL^T factorisation of M");
    std::vector<std::vector<ex>> L(n, std::vector<ex>(n, ex(0)));
    std::vector<ex> D(n), invD(n);
    for (int j = 0; j < n; ++j) {
      std::vector<ex> W(j);
      for (int k = 0; k < j; ++k) W[k] = b(L[j][k] * D[k]);
      ex d = M[j][j];
      for (int k = 0; k < j; ++k) d -= L[j][k] * W[k];
      D[j] = b(d);
      if (D[j].is_zero()) throw SingularPivot{j};  // singular for every q (see below)
      invD[j] = b(1 / D[j]);
      for (int i = j + 1; i < n; ++i) {
        ex l = M[i][j];
        for (int k = 0; k < j; ++k) l -= L[i][k] * W[k];
        L[i][j] = b(b(l) * invD[j]);
      }
    }
    b.section("Solve L D L^T qdd = tau - h");
    std::vector<ex> y(n), x(n);
    for (int i = 0; i < n; ++i) {
      ex v = rhs[i];
      for (int k = 0; k < i; ++k) v -= L[i][k] * y[k];
      y[i] = b(v);
    }
    for (int i = n - 1; i >= 0; --i) {
      ex v = y[i] * invD[i];
      for (int k = i + 1; k < n; ++k) v -= L[k][i] * x[k];
      x[i] = b(v);
    }
    auto f = finish("forward_dynamics",
                    "qdd = M(q)^-1 (tau - V(q, qd) - G(q)" +
                        std::string(g.has_friction ? " - F(qd)" : "") +
                        "): forward dynamics by an unrolled LDL^T factorisation of M" +
                        (crba ? " (M by the composite-rigid-body algorithm)." : "."),
                    "const Scalar* q, const Scalar* qd, const Scalar* tau, Scalar* qdd", b, x,
                    names("qdd", n), sym, g.sums, options);
    if (g.has_friction) {
      // tau - F: friction is subtracted from a copy of tau before the program runs.
      f.prologue = {"Scalar f[dof];", g.parameters.empty() ? "friction(qd, f);"
                                                           : "friction(p, qd, f);"};
      f.prologue.push_back("Scalar tau_f[dof];");
      for (int i = 0; i < n; ++i) {
        f.prologue.push_back(fmt::format("tau_f[{0}] = tau[{0}] - f[{0}];", i));
        f.names["tau" + std::to_string(i + 1)] = fmt::format("tau_f[{}]", i);
      }
      f.ops.add += n;
    }
    return f;
  };
  try {
    add_following_tau("forward_dynamics", [&](bool s) {
      GeneratedFunction ne = forward(s, false);
      GeneratedFunction crba = forward(s, true);
      return cost(crba) < cost(ne) ? crba : ne;
    });
  } catch (const SingularPivot& sp) {
    // Every joint moves some mass, but M(q) is still singular for every q (a point mass on the
    // axis of its only joint): as for a motionless joint above.
    const std::string why = fmt::format(
        "pivot {} of the LDL^T factorisation of M(q) is exactly 0: joint {} moves no inertia "
        "about its axis, so M(q) is singular for every q and forward dynamics does not exist",
        sp.joint + 1, sp.joint + 1);
    if (!options.functions.empty() && (listed("forward_dynamics") || listed("forward_dynamics_derivatives")))
      throw InputError({model.source_file, 0, 0},
                       why + "; give the link inertia about the joint axis or armature, or leave "
                             "forward_dynamics out of --functions");
    g.notes.push_back(why + "; forward_dynamics is not generated (give the link inertia about "
                            "the joint axis or armature to get it)");
    still = sp.joint;
  }
  // d tau/dq, d tau/dqd, d qdd/dq, d qdd/dqd, dG/dq (derivatives/derivatives.hpp), from the
  // programs of tau and G above (built here if they were not asked for).
  derivatives::add_functions(
      g, tree, sym, want, starting,
      [&](const std::string& name) {
        for (const auto& f : g.functions)
          if (f.name == name) return f;
        return cheaper(name == "gravity" ? build_gravity : build_tau);
      },
      [&](const std::string& name, bool sums) {  // the customized Newton-Euler, unoptimized
        ProgramBuilder rb;
        const bool tau = name != "gravity";
        return rb.finish(gen.run(rb, {tau ? gen.qd() : gen.zeros(), tau ? gen.qdd() : gen.zeros(),
                                      true, tau, sums && !g.sums.joints.empty()}));
      },
      [&](std::string name, std::string doc, std::string args, const ProgramBuilder& db,
          const std::vector<ex>& outputs, std::vector<std::string> out_names) {
        return finish(std::move(name), std::move(doc), std::move(args), db, outputs,
                      std::move(out_names), sym, g.sums, options);
      },
      [&](GeneratedFunction& f) { set_trig_use(f, sym, g.sums); },
      options.level == OptimizeLevel::Max);
  // generate --regressor: Y, beta and the grouping formulas (identify/regressor.hpp).
  if (options.regressor)
    identify::add_functions(g, model, sym, tree, starting,
                            [&](std::string name, std::string doc, std::string args,
                                const ProgramBuilder& ib, const std::vector<ex>& outputs,
                                std::vector<std::string> out_names) {
                              return finish(std::move(name), std::move(doc), std::move(args), ib,
                                            outputs, std::move(out_names), sym, g.sums, options);
                            });
  return g;
}

}  // namespace symdyn
