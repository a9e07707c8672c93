// The checks of contract.hpp.

#include "contract.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

#include "symdyn/runtime/checks.hpp"
#include "symdyn/runtime/eigen.hpp"
#include "symdyn/runtime/integrate.hpp"

namespace codegen_test {

namespace rt = symdyn::rt;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Worst::Worst(std::string description) : what(std::move(description)) {}

void Worst::update(double e, int index, const State& s) {
  if (!(e <= error) || state < 0) {
    error = e;
    state = index;
    where = describe(s);
  }
}

void check_below(const std::string& robot, const Worst& w, double tolerance) {
  INFO(robot << ": " << w.what << ": worst error " << w.error << " (tolerance " << tolerance << ") at state #"
             << w.state << ": " << w.where);
  CHECK(w.error <= tolerance);
}

namespace {

std::vector<State> states(const Reference& ref) { return ref.random_states(kStates, kSeed); }

}  // namespace

void check_shape(const Functions<double>& f, const Reference& ref) {
  INFO(f.name);
  CHECK(f.name == ref.robot());
  CHECK(f.dof == ref.model_dof());
  CHECK(f.dof == ref.tree_dof());
  CHECK(f.dof == ref.kdl_dof());
  CHECK(f.has_friction == ref.has_friction());
  CHECK(static_cast<bool>(f.friction) == ref.has_friction());
  CHECK(f.has_parameters == ref.has_symbolic_parameters());
}

void check_inverse_dynamics(const Functions<double>& f, const Reference& ref) {
  Worst rnea{"inverse_dynamics vs runtime RNEA + joint_friction"};
  Worst kdl{"inverse_dynamics vs KDL ChainIdSolver_RNE + friction by hand"};
  Worst oracles{"(the oracles agree) runtime RNEA + friction vs KDL + friction"};
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const VectorXd tau = rt::inverse_dynamics(f.inverse_dynamics, s.q, s.qd, s.qdd);
    const VectorXd tau_rnea = ref.tau(s.q, s.qd, s.qdd);
    const VectorXd tau_kdl = ref.kdl_tau(s.q, s.qd, s.qdd);
    rnea.update(rt::max_relative_difference(tau, tau_rnea), i, s);
    kdl.update(rt::max_relative_difference(tau, tau_kdl), i, s);
    oracles.update(rt::max_relative_difference(tau_rnea, tau_kdl), i, s);
  }
  check_below(f.name, rnea, kTolExact);
  check_below(f.name, kdl, kTolExact);
  check_below(f.name, oracles, kTolExact);
}

void check_terms(const Functions<double>& f, const Reference& ref) {
  Worst m_rnea{"mass_matrix vs RNEA columns M e_j"}, m_kdl{"mass_matrix vs KDL JntToMass"};
  Worst m_sym{"mass_matrix symmetric"}, m_pd{"mass_matrix positive definite (1 if not)"};
  Worst g_rnea{"gravity vs RNEA(q, 0, 0)"}, g_kdl{"gravity vs KDL JntToGravity"};
  Worst v_rnea{"coriolis_centrifugal vs RNEA(q, qd, 0) without gravity"};
  Worst v_kdl{"coriolis_centrifugal vs KDL JntToCoriolis"};
  Worst f_rnea{"friction vs rt::joint_friction"}, f_hand{"friction vs the model's joint terms by hand"};
  Worst sum{"M qdd + V + G + F vs RNEA tau + friction"};
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const MatrixXd M = rt::mass_matrix(f.mass_matrix, s.q);
    const VectorXd G = rt::gravity(f.gravity, s.q);
    const VectorXd V = rt::coriolis_centrifugal(f.coriolis_centrifugal, s.q, s.qd);
    VectorXd F = VectorXd::Zero(f.dof);
    if (f.friction) {
      F = rt::friction(f.friction, s.qd);
      f_rnea.update(rt::max_relative_difference(F, ref.F(s.qd)), i, s);
      f_hand.update(rt::max_relative_difference(F, ref.hand_friction(s.qd)), i, s);
    }
    m_rnea.update(rt::max_relative_difference(M, ref.M(s.q)), i, s);
    m_kdl.update(rt::max_relative_difference(M, ref.kdl_M(s.q)), i, s);
    m_sym.update(rt::symmetry_error(M), i, s);
    m_pd.update(rt::is_positive_definite(M) && rt::min_eigenvalue(M) > 0 ? 0.0 : 1.0, i, s);
    g_rnea.update(rt::max_relative_difference(G, ref.G(s.q)), i, s);
    g_kdl.update(rt::max_relative_difference(G, ref.kdl_G(s.q)), i, s);
    v_rnea.update(rt::max_relative_difference(V, ref.V(s.q, s.qd)), i, s);
    v_kdl.update(rt::max_relative_difference(V, ref.kdl_Cqd(s.q, s.qd)), i, s);
    sum.update(rt::max_relative_difference(VectorXd(M * s.qdd + V + G + F), ref.tau(s.q, s.qd, s.qdd)), i, s);
  }
  for (const Worst* w : {&m_rnea, &m_kdl, &g_rnea, &g_kdl, &v_rnea, &v_kdl, &sum}) check_below(f.name, *w, kTolExact);
  check_below(f.name, m_sym, 1e-14);
  check_below(f.name, m_pd, 0.0);
  if (f.friction) {
    check_below(f.name, f_rnea, kTolExact);
    check_below(f.name, f_hand, kTolExact);
  }
}

void check_forward_dynamics(const Functions<double>& f, const Reference& ref) {
  Worst round_trip{"forward_dynamics(inverse_dynamics(qdd)) vs qdd"};
  Worst from_ref{"forward_dynamics(RNEA tau + friction) vs qdd"};
  Worst llt{"rt::forward_dynamics_llt(mass_matrix, ID(q, qd, 0), RNEA tau + friction) vs qdd"};
  const auto bias = rt::bias_from_inverse_dynamics(f.inverse_dynamics, f.dof);
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const VectorXd tau_ref = ref.tau(s.q, s.qd, s.qdd);
    round_trip.update(rt::forward_inverse_error(f.inverse_dynamics, f.forward_dynamics, s.q, s.qd, s.qdd), i, s);
    from_ref.update(rt::max_relative_difference(rt::forward_dynamics(f.forward_dynamics, s.q, s.qd, tau_ref), s.qdd),
                    i, s);
    llt.update(rt::max_relative_difference(rt::forward_dynamics_llt(f.mass_matrix, bias, s.q, s.qd, tau_ref), s.qdd),
               i, s);
  }
  check_below(f.name, round_trip, kTolForward);
  check_below(f.name, from_ref, kTolForward);
  check_below(f.name, llt, kTolForward);
}

void check_coriolis_matrix(const Functions<double>& f, const Reference& ref) {
  Worst cqd{"coriolis_matrix(q, qd) qd vs RNEA V"};
  Worst skew{"Mdot - 2 coriolis_matrix skew-symmetric (Mdot by central differences)"};
  Worst christoffel{"coriolis_matrix vs Christoffel symbols of the RNEA M (central differences)"};
  const auto ref_mass = ref.mass_fn();
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const MatrixXd C = rt::coriolis_matrix(f.coriolis_matrix, s.q, s.qd);
    cqd.update(rt::max_relative_difference(VectorXd(C * s.qd), ref.V(s.q, s.qd)), i, s);
    skew.update(rt::skew_symmetry_error(f.mass_matrix, f.coriolis_matrix, s.q, s.qd), i, s);
    const auto gamma = rt::christoffel_symbols(ref_mass, s.q);
    christoffel.update(rt::max_relative_difference(C, rt::christoffel_coriolis_matrix(gamma, s.qd)), i, s);
  }
  check_below(f.name, cqd, kTolExact);
  check_below(f.name, skew, kTolDifference);
  check_below(f.name, christoffel, kTolDifference);
}

void check_craig_form(const Functions<double>& f, const Reference& ref) {
  const int n = f.dof;
  Worst v{"craig_coriolis [qd qd] + craig_centrifugal [qd^2] vs RNEA V"};
  Worst b{"craig_coriolis vs 2 Gamma_ijk (columns (1,2),(1,3)..)"};
  Worst c{"craig_centrifugal vs Gamma_ijj"};
  const auto ref_mass = ref.mass_fn();
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const MatrixXd B = rt::craig_coriolis(f.craig_coriolis, s.q);
    const MatrixXd Cc = rt::craig_centrifugal(f.craig_centrifugal, s.q);
    const VectorXd V = B * rt::coriolis_products(s.qd) + Cc * rt::centrifugal_products(s.qd);
    v.update(rt::max_relative_difference(V, ref.V(s.q, s.qd)), i, s);
    const auto gamma = rt::christoffel_symbols(ref_mass, s.q);
    MatrixXd B_ref(n, n * (n - 1) / 2), C_ref(n, n);
    for (int row = 0; row < n; ++row)
      for (int j = 0; j < n; ++j) {
        C_ref(row, j) = gamma[static_cast<std::size_t>(row)](j, j);
        for (int k = j + 1; k < n; ++k)
          B_ref(row, rt::craig_coriolis_column(j, k, n)) = 2 * gamma[static_cast<std::size_t>(row)](j, k);
      }
    b.update(rt::max_relative_difference(B, B_ref), i, s);
    c.update(rt::max_relative_difference(Cc, C_ref), i, s);
  }
  check_below(f.name, v, kTolExact);
  check_below(f.name, b, kTolDifference);
  check_below(f.name, c, kTolDifference);
}

template <class S>
void check_scalar(const Functions<S>& fs, const Functions<double>& f, const Reference& ref, const char* scalar_name,
                  double tol, double tol_fd) {
  using SV = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  const std::string what = std::string(" with Scalar = ") + scalar_name + " vs double";
  Worst id{"inverse_dynamics" + what}, m{"mass_matrix" + what}, g{"gravity" + what}, v{"coriolis_centrifugal" + what},
      cm{"coriolis_matrix" + what}, b{"craig_coriolis" + what}, cc{"craig_centrifugal" + what},
      fr{"friction" + what}, fd{"forward_dynamics" + what};
  CHECK(fs.name == f.name);
  CHECK(static_cast<bool>(fs.friction) == static_cast<bool>(f.friction));
  const auto all = states(ref);
  for (int i = 0; i < kStates; ++i) {
    const State& s = all[static_cast<std::size_t>(i)];
    const SV q = s.q.cast<S>(), qd = s.qd.cast<S>(), qdd = s.qdd.cast<S>();
    // double at the same (rounded) arguments.
    const VectorXd qx = q.template cast<double>(), qdx = qd.template cast<double>(), qddx = qdd.template cast<double>();
    const VectorXd tau = rt::inverse_dynamics(f.inverse_dynamics, qx, qdx, qddx);
    id.update(rt::max_relative_difference(rt::inverse_dynamics(fs.inverse_dynamics, q, qd, qdd), tau), i, s);
    m.update(rt::max_relative_difference(rt::mass_matrix(fs.mass_matrix, q), rt::mass_matrix(f.mass_matrix, qx)), i, s);
    g.update(rt::max_relative_difference(rt::gravity(fs.gravity, q), rt::gravity(f.gravity, qx)), i, s);
    v.update(rt::max_relative_difference(rt::coriolis_centrifugal(fs.coriolis_centrifugal, q, qd),
                                         rt::coriolis_centrifugal(f.coriolis_centrifugal, qx, qdx)),
             i, s);
    cm.update(rt::max_relative_difference(rt::coriolis_matrix(fs.coriolis_matrix, q, qd),
                                          rt::coriolis_matrix(f.coriolis_matrix, qx, qdx)),
              i, s);
    b.update(rt::max_relative_difference(rt::craig_coriolis(fs.craig_coriolis, q), rt::craig_coriolis(f.craig_coriolis, qx)),
             i, s);
    cc.update(rt::max_relative_difference(rt::craig_centrifugal(fs.craig_centrifugal, q),
                                          rt::craig_centrifugal(f.craig_centrifugal, qx)),
              i, s);
    if (f.friction && fs.friction)
      fr.update(rt::max_relative_difference(rt::friction(fs.friction, qd), rt::friction(f.friction, qdx)), i, s);
    const SV tau_s = tau.cast<S>();
    fd.update(rt::max_relative_difference(rt::forward_dynamics(fs.forward_dynamics, q, qd, tau_s),
                                          rt::forward_dynamics(f.forward_dynamics, qx, qdx,
                                                               VectorXd(tau_s.template cast<double>()))),
              i, s);
  }
  for (const Worst* w : {&id, &m, &g, &v, &cm, &b, &cc}) check_below(f.name, *w, tol);
  if (f.friction) check_below(f.name, fr, tol);
  check_below(f.name, fd, tol_fd);
}

template void check_scalar<float>(const Functions<float>&, const Functions<double>&, const Reference&, const char*,
                                  double, double);
template void check_scalar<long double>(const Functions<long double>&, const Functions<double>&, const Reference&,
                                        const char*, double, double);

}  // namespace codegen_test
