#pragma once
// Code generation: the functions of the generated header as optimized straight-line programs.
//
// Every function comes from the same customized Newton-Euler (runtime/newton_euler.hpp) run
// with a ProgramBuilder as its `bind` hook, on inputs chosen for the term wanted:
//   inverse_dynamics      tau(q, qd, qdd) + F(qd)
//   mass_matrix           column j = tau(q, 0, e_j) without gravity (lower triangle, mirrored),
//                         or the composite-rigid-body algorithm (runtime/crba.hpp, same bind
//                         hook, no angle sums) where that costs less; Newton-Euler on a tie
//   gravity               tau(q, 0, 0)
//   coriolis_centrifugal  tau(q, qd, 0) without gravity
//   craig_centrifugal     column j = tau(q, e_j, 0) without gravity
//   craig_coriolis        column (j,k) = tau(q, e_j + e_k, 0) - tau(q, e_j, 0) - tau(q, e_k, 0)
//   coriolis_matrix       C_ij = sum_k Gamma_ijk qd_k, with the Christoffel symbols of the first
//                         kind Gamma_ijk = B_i,(jk) / 2 (j != k), Gamma_ijj = C_ij, so that
//                         Mdot - 2 C is skew-symmetric
//   forward_dynamics      M qdd = tau - (V + G + F), solved by an unrolled LDL^T of M (M by
//                         Newton-Euler columns or CRBA, whichever makes it cheaper)
// The iteration runs on the regrouped inertial parameters (regroup.hpp), about the link origins.
// One builder serves every function, so intermediates shared by several runs are derived once
// (hash-consing); exact zeros and ones fold; each function keeps what its outputs need and is
// then optimized (optimize.hpp).

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "symdyn/kinematics.hpp"
#include "symdyn/model.hpp"
#include "symdyn/optimize.hpp"
#include "symdyn/program.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {

// Angle sums of runs of parallel revolute joints (Craig's c23): for body i with top[i] != i,
// c[i] and s[i] are the symbols of cos and sin of theta_top + ... + theta_i, `label` the joint
// numbers ("23"), and `joints` lists each run's joints, 0-based, in order.
struct AngleSumSymbols {
  std::vector<int> top;
  std::vector<GiNaC::ex> c, s;
  std::vector<std::string> label;
  std::vector<std::vector<int>> joints;  // one entry per i with top[i] != i
};

class CppPrinter;
// Where CppPrinter::print_scheduled starts the chains of a function's sines and cosines: every
// joint's c<j>, s<j> after kSinCosDepth steps, and each angle sum `per_joint` steps per further
// joint of its run after that (2 where the q overload makes it by the addition formulas).
void set_sin_cos_depths(CppPrinter& pr, int dof, const AngleSumSymbols& sums, int per_joint);

// One form of a function that computes on vectors of `width` lanes (the reverse-mode adjoints
// of inverse_dynamics_derivatives, derivatives.hpp): its State overload's body is chosen by the
// preprocessor from the instruction set (`condition`, e.g. "defined(__AVX512F__)"; "" for the
// last, every other target).
struct LaneVariant {
  int width = 0;
  std::string condition;
  // Scalar statements and vector statements (those named in `vectors`, of the header's
  // detail::Lanes<Scalar, width>::type), then the outputs, which read single lanes (symbols
  // named like "r12[3]").
  Program program;
  std::set<std::string> vectors;
  // The constant vectors it reads, by name: 1 in the given lanes, 0 in the others.
  std::vector<std::pair<std::string, std::vector<int>>> masks;
  // The same computation on scalars, one statement per lane (the verifier evaluates it).
  Program lanes;
  OpCount scalar_ops, vector_ops;
};

struct GeneratedFunction {
  std::string name;
  std::string doc;         // what the function computes, with its role in tau = M qdd + ...
  std::string arguments;   // C++ parameter list after the optional Parameters argument
  Program program;
  std::vector<std::string> outputs;   // C++ lvalue for each program output, e.g. "tau[0]"
  std::vector<std::string> prologue;  // statements before the program (e.g. friction call)
  std::vector<std::string> epilogue;  // statements after the outputs
  std::vector<int> cos_joints, sin_joints;  // trig values the program uses (0-based joints)
  std::vector<int> sum_cos, sum_sin;  // i whose angle-sum cos / sin (AngleSumSymbols) it uses
  // The sums the addition formulas make for it (with a run's shorter sums), in order, and the
  // joints whose sin and cos they read (every joint of those runs).
  std::vector<int> formula_sums, formula_joints;
  std::map<std::string, std::string> names;  // symbol name -> C++ text, beyond cpp_names()
  // The prologue calls other functions with the whole State `x`: the q overload fills it with
  // make_state and calls the State overload (forward_dynamics_derivatives).
  bool full_state = false;
  // Non-empty: the State overload's body is one of these, by instruction set, instead of
  // `program` (which is then the first variant's `lanes`, for the verifier).
  std::vector<LaneVariant> lanes;
  OpCount ops;  // of the whole function from a State, trig included
  // The angle sums' cos and sin, made from the joints' by the addition formulas (4 mul + 2 add
  // each) in make_state and in the q overload: what the q overload costs beyond `ops`.
  OpCount sum_ops;
  double seconds = 0;  // time to derive and optimize it (both angle-sum variants)
};

struct GeneratedModel {
  std::string name;
  std::string ns;
  int dof = 0;
  std::vector<std::string> parameters;  // symbolic parameters, in declaration order
  bool has_friction = false;
  std::string source_file, source_sha256;
  std::vector<std::string> joint_offsets;  // C++ text added to q[i] before sin/cos; "" if none
  std::vector<bool> revolute;
  AngleSumSymbols sums;
  std::vector<GeneratedFunction> functions;
  std::map<std::string, std::string> names;  // program symbol name -> C++ text
  // The banner's paragraph on the self-verification (verify.hpp; set by `generate`); "": none.
  std::string verification;
  // generate --regressor (identify.hpp): the names of beta and of the standard parameters.
  std::vector<std::string> base_parameter_names, standard_parameter_names;
  // Remarks for stderr ("FILE: note: ..."), e.g. forward_dynamics left out of a model whose M(q)
  // is singular for every q (a joint that moves no mass).
  std::vector<std::string> notes;
};

// The functions of the header contract, in the order the header has them.
const std::vector<std::string>& function_names();

// "inverse_dynamics,mass_matrix" -> its names, checked against function_names(); InputError
// (at `where`, e.g. "--functions") for an unknown name or an empty list.
std::vector<std::string> parse_function_list(const std::string& list, const std::string& where);

struct GenerateOptions {
  // The functions to generate; empty: all. friction comes with the others when the model
  // declares friction (inverse_dynamics and forward_dynamics call it).
  std::vector<std::string> functions;
  OptimizeLevel level = OptimizeLevel::Default;
  OptimizeStats* stats = nullptr;                       // per-pass optimizer statistics
  std::set<std::string> skip_passes;                    // optimizer passes left out (experiments)
  std::function<void(const std::string&)> progress;     // called as each function starts
  // generate --regressor: regressor, base_parameters, base_parameters_from_standard (identify/).
  bool regressor = false;
  // Shared by the optimizer runs of one model (generate_model makes one when it is null).
  std::shared_ptr<OptimizeCache> optimize_cache;
};

// Builds the functions of the header contract for `model` (all, or those in `options`).
GeneratedModel generate_model(const Model& model, const SymbolTable& symbols, const SymTree& tree,
                              const std::string& ns, const GenerateOptions& options = {});

// The C++ names of the program symbols: q[i], qd[i], qdd[i], tau[i], c1, s1, p.name.
std::map<std::string, std::string> cpp_names(const SymbolTable& symbols, bool parameters_struct);

}  // namespace symdyn
