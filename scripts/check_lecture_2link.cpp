// Checks the generated header of the seed lecture's two-link arm (robots/lecture_2link.yaml)
// against the lecture's closed form, derived by hand in the notes:
//   tau1 = (m1 l1^2 + m2 l1^2 + m2 l2^2 c2^2 + 2 m2 l1 l2 c2) qdd1 - 2 m2 l2 s2 (l1 + l2 c2) qd1 qd2
//   tau2 = m2 l2^2 qdd2 + m2 l2 s2 (l1 + l2 c2) qd1^2 + m2 g l2 c2
// and checks that forward dynamics inverts inverse dynamics. Used by scripts/quickstart.sh.

#include <cmath>
#include <cstdio>
#include <random>

#include "lecture_2link_dynamics.hpp"

int main() {
  const lecture_2link::Parameters<double> p{1.5, 0.8, 0.7, 0.45, 9.81};  // m1 m2 l1 l2 g
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2.0, 2.0);
  double err_tau = 0, err_fd = 0, err_m = 0;
  const int states = 1000;
  for (int k = 0; k < states; ++k) {
    const double q[2] = {angle(rng), angle(rng)}, qd[2] = {rate(rng), rate(rng)},
                 qdd[2] = {rate(rng), rate(rng)};
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double expected[2] = {
        (p.m1 * p.l1 * p.l1 + p.m2 * p.l1 * p.l1 + p.m2 * p.l2 * p.l2 * c2 * c2 +
         2 * p.m2 * p.l1 * p.l2 * c2) * qdd[0] -
            2 * p.m2 * p.l2 * s2 * (p.l1 + p.l2 * c2) * qd[0] * qd[1],
        p.m2 * p.l2 * p.l2 * qdd[1] + p.m2 * p.l2 * s2 * (p.l1 + p.l2 * c2) * qd[0] * qd[0] +
            p.m2 * p.g * p.l2 * c2};
    double tau[2], back[2], M[4];
    lecture_2link::inverse_dynamics(p, q, qd, qdd, tau);
    lecture_2link::forward_dynamics(p, q, qd, tau, back);
    lecture_2link::mass_matrix(p, q, M);
    for (int i = 0; i < 2; ++i) {
      err_tau = std::fmax(err_tau, std::fabs(tau[i] - expected[i]) / std::fmax(1.0, std::fabs(expected[i])));
      err_fd = std::fmax(err_fd, std::fabs(back[i] - qdd[i]));
    }
    err_m = std::fmax(err_m, std::fabs(M[1] - M[2]));
  }
  const bool ok = err_tau < 1e-12 && err_fd < 1e-10 && err_m == 0;
  std::printf("lecture_2link_dynamics.hpp at %d random states:\n", states);
  std::printf("  inverse_dynamics vs the lecture's closed form: max rel. error %.1e\n", err_tau);
  std::printf("  forward_dynamics(inverse_dynamics(qdd)) - qdd: max error %.1e\n", err_fd);
  std::printf("  M symmetric: max |M12 - M21| = %.1e\n", err_m);
  std::printf("%s\n", ok ? "OK" : "FAILED");
  return ok ? 0 : 1;
}
