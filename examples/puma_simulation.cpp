// The PUMA 560 (puma560_akb.yaml: rigid bodies, no friction) simulated with the dynamics symdyn
// generated for it and the runtime's RK4 step, at 1 kHz.
//
// 1. Computed-torque control (Craig, chapter 10): the controller linearises the arm with the
//    model's inverse dynamics and closes a PD loop on the tracking error e = q_d - q,
//      tau = inverse_dynamics(q, qd, qdd_d + Kv (qd_d - qd) + Kp (q_d - q)),
//    held over each 1 ms step. A perfect model leaves e'' + Kv e' + Kp e = 0 between samples, so
//    the initial error decays and the tracking error settles at the size of the sample-and-hold
//    error.
// 2. Free motion (tau = 0) from rest. The energy E = 1/2 qd^T M(q) qd + U(q) is conserved. The
//    potential U(q) - U(q0) is the line integral of G(q) = dU/dq from q0 to q (Gauss-Legendre), so
//    the drift of E measures how well forward_dynamics, mass_matrix and gravity agree, plus the
//    integration error.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "puma560_akb_dynamics.hpp"
#include "symdyn/runtime/eigen.hpp"
#include "symdyn/runtime/integrate.hpp"

namespace {

constexpr int n = puma::dof;
constexpr double h = 1e-3;  // s
using Vec = Eigen::Matrix<double, n, 1>;

// The generated functions as callables for the runtime's Eigen helpers. Each generated function
// also has an overload on a precomputed State, so a lambda picks the raw-array one.
const auto puma_inverse_dynamics = [](auto*... args) { puma::inverse_dynamics(args...); };
const auto puma_forward_dynamics = [](auto*... args) { puma::forward_dynamics(args...); };
const auto puma_mass_matrix = [](auto*... args) { puma::mass_matrix(args...); };
const auto puma_gravity = [](auto*... args) { puma::gravity(args...); };

// Desired motion: q_d,i(t) = center_i + amplitude_i sin(omega_i t), and its derivatives.
struct Reference {
  Vec center = (Vec() << 0.0, -0.6, 0.4, 0.0, 0.5, 0.0).finished();
  Vec amplitude = (Vec() << 0.6, 0.4, 0.5, 0.8, 0.6, 1.0).finished();
  Vec omega = (Vec() << 1.0, 0.8, 1.2, 1.5, 1.3, 1.7).finished();  // rad/s

  void at(double t, Vec& q, Vec& qd, Vec& qdd) const {
    const Vec s = (omega * t).array().sin(), c = (omega * t).array().cos();
    q = center + amplitude.cwiseProduct(s);
    qd = amplitude.cwiseProduct(omega).cwiseProduct(c);
    qdd = -amplitude.cwiseProduct(omega).cwiseProduct(omega).cwiseProduct(s);
  }
};

// Largest tracking error over the last of 3 s of computed-torque control.
double computed_torque() {
  constexpr double kp = 100.0, kv = 20.0;  // critically damped, omega_n = 10 rad/s
  constexpr int steps = 3000;
  const Reference ref;

  Vec q_d, qd_d, qdd_d;
  ref.at(0.0, q_d, qd_d, qdd_d);
  Vec q = q_d + Vec::Constant(0.05), qd = qd_d;  // 0.05 rad off the reference on every joint
  std::printf("computed-torque control, 0.05 rad initial error on every joint:\n");
  std::printf("  t [s]  max |q_d - q| [rad]\n");
  double settled = 0.0;
  for (int k = 0;; ++k) {
    const double t = k * h;
    ref.at(t, q_d, qd_d, qdd_d);
    const double error = (q_d - q).cwiseAbs().maxCoeff();
    if (k % 1000 == 0 || k == 500) std::printf("  %4.1f   %.1e\n", t, error);
    if (k >= steps - 1000) settled = std::max(settled, error);
    if (k == steps) break;

    const Vec qdd_cmd = qdd_d + kv * (qd_d - qd) + kp * (q_d - q);
    const Vec tau = symdyn::rt::inverse_dynamics(puma_inverse_dynamics, q, qd, qdd_cmd);
    const auto next = symdyn::rt::rk4_step(puma_forward_dynamics, q, qd, tau, h);
    q = next.q;
    qd = next.qd;
  }
  return settled;
}

// U(q) - U(q0), the integral of G . dq along the straight line from q0 to q: 8-point
// Gauss-Legendre on pieces no joint moves more than 1 rad along.
double potential(const Vec& q0, const Vec& q) {
  static constexpr double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                     0.9602898564975363};
  static constexpr double weight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                       0.1012285362903763};
  const int pieces = 1 + static_cast<int>((q - q0).cwiseAbs().maxCoeff());
  const Vec dq = (q - q0) / pieces;
  double U = 0.0;
  for (int p = 0; p < pieces; ++p)
    for (int i = 0; i < 4; ++i)
      for (const double x : {-node[i], node[i]}) {
        const Vec at = q0 + (p + 0.5 * (1.0 + x)) * dq;
        U += 0.5 * weight[i] * symdyn::rt::gravity(puma_gravity, at).dot(dq);
      }
  return U;
}

// Largest |E(t) - E(0)| over 2 s of free motion, relative to the largest kinetic energy.
double energy_drift() {
  const Vec q0 = (Vec() << 0.3, -0.4, 0.9, 0.5, 1.0, 0.2).finished();  // away from singularities
  Vec q = q0, qd = Vec::Zero();
  const Vec tau = Vec::Zero();
  double max_kinetic = 0.0, max_drift = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const auto next = symdyn::rt::rk4_step(puma_forward_dynamics, q, qd, tau, h);
    q = next.q;
    qd = next.qd;
    if (k % 10 != 0) continue;
    const double T = 0.5 * qd.dot(symdyn::rt::mass_matrix(puma_mass_matrix, q) * qd);
    max_kinetic = std::max(max_kinetic, T);
    max_drift = std::max(max_drift, std::abs(T + potential(q0, q)));  // E(0) = 0
  }
  std::printf("free motion from rest for 2 s, peak kinetic energy %.2f J\n", max_kinetic);
  return max_drift / max_kinetic;
}

}  // namespace

int main() {
  std::printf("PUMA 560, symdyn-generated dynamics, RK4 at 1 kHz\n");
  const double tracking = computed_torque();
  const bool tracking_ok = std::isfinite(tracking) && tracking < 1e-3;
  std::printf("max tracking error over the last second: %.1e rad (%s)\n", tracking,
              tracking_ok ? "OK" : "FAIL");
  const double drift = energy_drift();
  const bool drift_ok = std::isfinite(drift) && drift < 1e-6;
  std::printf("relative energy drift: %.1e (%s)\n", drift, drift_ok ? "OK" : "FAIL");
  return tracking_ok && drift_ok ? 0 : 1;
}
