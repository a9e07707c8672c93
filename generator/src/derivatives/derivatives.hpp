#pragma once
// Derivatives of a straight-line program (symbolic, exact; internal to the generator library):
// inverse_dynamics_derivatives by reverse mode on vectors (lane_jacobian, below), the others by
// forward-mode differentiation of the statements (jacobian):
//
// For every statement t = f(u_1, ..., u_m) in order, and every variable x_j:
//     dt/dx_j = sum_k  df/du_k * du_k/dx_j
// with df/du_k by GiNaC's diff and du_k/dx_j either a rule for an input atom (Rules: the joint
// angle's cos and sin, d c_i/dq_i = -s_i, d s_i/dq_i = c_i; an angle sum c23 = cos(q_2 + q_3)
// likewise for each joint of its run; a prismatic joint's q_i and every qd_i give 1) or the
// derivative of an earlier statement. Every partial derivative and every dt/dx_j is bound in a
// ProgramBuilder, so the result is again a straight-line program over the same inputs, which
// the usual optimizer (optimize.hpp) then shortens. Nothing is approximated.

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "symdyn/codegen.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/program.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn::derivatives {

// The variables x_0..x_{m-1} and the derivative of each input atom that depends on them.
struct Rules {
  int variables = 0;
  // atom -> (variable index, d atom / d variable), for the nonzero ones
  std::map<GiNaC::ex, std::vector<std::pair<int, GiNaC::ex>>, GiNaC::ex_is_less> atoms;
};

// Variables q_1..q_n (indices 0..n-1) and, with `velocities`, qd_1..qd_n (indices n..2n-1):
// c_i, s_i of revolute joints, the angle sums of `sums`, q_i of prismatic joints, and qd_i.
Rules joint_rules(const SymbolTable& sym, const AngleSumSymbols& sums,
                  const std::vector<bool>& revolute, bool velocities);

// d output_i / d x_j of `p` for every output i and variable j (0 where independent), as
// expressions over the symbols of `b`: the statements of `p` are replayed into `b` (under b's
// names), followed by their derivatives.
std::vector<std::vector<GiNaC::ex>> jacobian(ProgramBuilder& b, const Program& p, const Rules& rules);

// The derivative functions of the header, appended to g.functions where `want` says so:
//   inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd)   the Jacobian of tau's program
//       (from `base("inverse_dynamics")`) by reverse mode on vectors of 8, 4 and 2 lanes
//       (lane_jacobian, one LaneVariant each), plus the viscous friction coefficients on the
//       diagonal of dtau_dqd (Coulomb friction is constant away from qd = 0: derivative 0);
//       `trig_use` sets the sines and cosines it reads (codegen.cpp);
//   gravity_derivatives(q, dG_dq)                                  of G's program (jacobian);
//   forward_dynamics_derivatives(q, qd, tau, dqdd_dq, dqdd_dqd, Minv)   calls forward_dynamics,
//       inverse_dynamics_derivatives at that qdd and mass_matrix, then Minv by an unrolled
//       LDL^T of M and dqdd/dx = -Minv dtau/dx (differentiate M(q) qdd(q) + h(q, qd) = tau).
// All are row-major dof x dof, [i*dof + j] = d out_i / d x_j. `finish` optimizes a program
// (codegen.cpp's finish with the model's symbols and options). G's Jacobian is taken of two
// programs, and the cheaper result kept: the optimized program of the function (`base`) and the
// customized Newton-Euler's own program before optimization (`raw`, with angle sums and without),
// whose statements are the small recursive steps of the iteration.
using Finish = std::function<GeneratedFunction(std::string name, std::string doc, std::string args,
                                               const ProgramBuilder& b,
                                               const std::vector<GiNaC::ex>& outputs,
                                               std::vector<std::string> out_names)>;
void add_functions(GeneratedModel& g, const SymTree& tree, const SymbolTable& sym,
                   const std::function<bool(const std::string&)>& want,
                   const std::function<void(const std::string&)>& starting,
                   const std::function<GeneratedFunction(const std::string&)>& base,
                   const std::function<Program(const std::string&, bool sums)>& raw,
                   const Finish& finish, const std::function<void(GeneratedFunction&)>& trig_use,
                   bool every_program = false);

// inverse_dynamics_derivatives on vectors of `width` lanes, by reverse mode: the lanes are the
// outputs tau_0 .. tau_{n-1}, in ceil(n / width) chunks of `width`. The statements of `p` (tau's
// optimized program) come first, in order; then, from the last statement to the first, the
// adjoint of each statement t that depends on q or qd, a vector per chunk whose lane i is
// d tau_i / dt:
//     adj(t) = sum over the later statements s = f(..., t, ...) of (df/dt) adj(s)
//              + sum over the outputs tau_i = o_i(..., t, ...) of (d o_i / dt) e_i
// with df/dt a scalar (GiNaC's diff, named as a temporary when it is not a symbol or a number)
// and e_i the unit vector of lane i. Each statement costs a few vector multiply-adds for all n
// outputs, where forward mode would need vectors for 2n directions (twice as many, or more).
// Last, the adjoints of the input atoms give the columns: d tau / dq_j = -s_j adj(c_j) + c_j
// adj(s_j) + (the same for the angle sums of q_j's run), d tau / dqd_j = adj(qd_j). Outputs:
// dtau_dq[i*n + j] and dtau_dqd[i*n + j] (plus `viscous[i]` on the diagonal of dtau_dqd), lane i
// of column j.
LaneVariant lane_jacobian(const Program& p, const Rules& rules, int n, int width,
                          const std::vector<GiNaC::ex>& viscous);

// The unoptimized Newton-Euler programs are differentiated too only where the optimized one has
// fewer than this many operations (or with every_program, --optimize max): above it the optimized
// program's derivative was the cheaper on every robot measured, by 6% or more, and the others
// took about a sixth of the header's generation time (README, "Generated derivatives").
inline constexpr int kRawProgramsBelow = 250;

}  // namespace symdyn::derivatives
