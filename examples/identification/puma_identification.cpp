// Identification of the PUMA 560's base parameters (robots/puma560.yaml: consensus inertial
// values, armature, viscous and Coulomb friction) from simulated, noisy measurements, the way it is
// done on a real arm (Swevers, Ganseman, Tukel, De Schutter and Van Brussel, "Optimal robot
// excitation and identification", IEEE Trans. Robotics and Automation 13(5), 1997; Gautier's
// weighted least squares):
//
// 1. An exciting trajectory: per joint a finite Fourier series with base frequency
//    wf = 2 pi / 10 s and 5 harmonics,
//      q_i(t) = q0_i + sum_l a_il / (wf l) sin(wf l t) - b_il / (wf l) cos(wf l t),
//    with fixed pseudo-random coefficients, and its exact velocity and acceleration.
// 2. "Measured" torques: the generated inverse_dynamics (armature and friction included) at
//    200 Hz over one period, plus Gaussian noise of 2% of each joint's RMS torque.
// 3. beta by weighted least squares: the rows of joint i of tau = Y(q, qd, qdd) beta, stacked
//    over the samples, divided by the noise level of joint i (estimated from an ordinary least
//    squares fit first), then solved with Eigen's column-pivoting QR.
// 4. The relative error of beta against the model's own base_parameters(), and of the torques
//    predicted with the identified beta on a second trajectory (other coefficients) that the
//    fit never saw. The validation torques go to a CSV file for plotting (first argument;
//    default puma_identification_torques.csv): t, then measured tau1..6 (noisy), then predicted
//    tau1..6, then the noise-free tau1..6.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "puma560_dynamics.hpp"

namespace {

constexpr int n = puma::dof;
constexpr int p = puma::num_base_parameters;
constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 10.0;  // s
constexpr double kRate = 200.0;   // Hz
constexpr int kHarmonics = 5;

struct Trajectory {
  double q0[n];
  double a[n][kHarmonics], b[n][kHarmonics];

  void at(double t, double* q, double* qd, double* qdd) const {
    const double wf = 2 * kPi / kPeriod;
    for (int i = 0; i < n; ++i) {
      q[i] = q0[i];
      qd[i] = 0;
      qdd[i] = 0;
      for (int l = 1; l <= kHarmonics; ++l) {
        const double w = wf * l, s = std::sin(w * t), c = std::cos(w * t);
        q[i] += a[i][l - 1] / w * s - b[i][l - 1] / w * c;
        qd[i] += a[i][l - 1] * c + b[i][l - 1] * s;
        qdd[i] += -a[i][l - 1] * w * s + b[i][l - 1] * w * c;
      }
    }
  }
};

// Coefficients so that each joint swings about +-1 rad at up to about 1.5 rad/s.
Trajectory random_trajectory(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Trajectory tr{};
  const double q0[n] = {0.0, -0.8, 0.5, 0.0, 0.4, 0.0};
  for (int i = 0; i < n; ++i) {
    tr.q0[i] = q0[i];
    for (int l = 0; l < kHarmonics; ++l) {
      tr.a[i][l] = 0.35 * u(rng);
      tr.b[i][l] = 0.35 * u(rng);
    }
  }
  return tr;
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Samples {
  std::vector<double> t;
  RowMajor Y;           // (samples n) x p
  Eigen::VectorXd tau;  // noise-free, stacked
};

Samples sample(const Trajectory& tr) {
  const int count = static_cast<int>(kPeriod * kRate);
  Samples s;
  s.Y.resize(count * n, p);
  s.tau.resize(count * n);
  for (int k = 0; k < count; ++k) {
    const double t = k / kRate;
    double q[n], qd[n], qdd[n], tau[n];
    tr.at(t, q, qd, qdd);
    puma::State<double> x;
    puma::make_state(q, x);  // one sin/cos for both calls
    puma::inverse_dynamics(x, qd, qdd, tau);
    puma::regressor(x, qd, qdd, s.Y.data() + static_cast<Eigen::Index>(k) * n * p);
    s.t.push_back(t);
    for (int i = 0; i < n; ++i) s.tau(k * n + i) = tau[i];
  }
  return s;
}

double rms(const Eigen::VectorXd& v, int joint) {
  double sum = 0;
  const int count = static_cast<int>(v.size()) / n;
  for (int k = 0; k < count; ++k) sum += v(k * n + joint) * v(k * n + joint);
  return std::sqrt(sum / count);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string csv = argc > 1 ? argv[1] : "puma_identification_torques.csv";
  Eigen::VectorXd beta(p);
  puma::base_parameters(beta.data());

  // 1-2. Excitation and noisy measurements.
  const Samples fit = sample(random_trajectory(1));
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  double sigma[n];
  for (int i = 0; i < n; ++i) sigma[i] = 0.02 * rms(fit.tau, i);
  Eigen::VectorXd measured = fit.tau;
  for (Eigen::Index r = 0; r < measured.size(); ++r) measured(r) += sigma[r % n] * gauss(rng);

  // 3. Ordinary least squares, the residual's spread per joint, then weighted least squares.
  const Eigen::VectorXd ols = fit.Y.colPivHouseholderQr().solve(measured);
  const Eigen::VectorXd residual = measured - fit.Y * ols;
  Eigen::VectorXd w(measured.size());
  for (Eigen::Index r = 0; r < w.size(); ++r) w(r) = 1 / rms(residual, static_cast<int>(r % n));
  const Eigen::MatrixXd Yw = w.asDiagonal() * fit.Y;
  const Eigen::VectorXd identified = Yw.colPivHouseholderQr().solve(w.asDiagonal() * measured);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Yw);
  const double condition = svd.singularValues()(0) / svd.singularValues()(p - 1);

  // 4. Errors: beta, and the torques of a trajectory the fit never saw.
  const double beta_error = (identified - beta).norm() / beta.norm();
  const Samples check = sample(random_trajectory(2));
  const Eigen::VectorXd predicted = check.Y * identified;
  Eigen::VectorXd check_measured = check.tau;
  for (Eigen::Index r = 0; r < check_measured.size(); ++r)
    check_measured(r) += sigma[r % n] * gauss(rng);
  const double tau_error = (predicted - check.tau).norm() / check.tau.norm();

  std::printf("PUMA 560 identification: %d base parameters (of %d standard), %d samples at %.0f Hz\n",
              p, puma::num_standard_parameters, static_cast<int>(fit.t.size()), kRate);
  std::printf("excitation: finite Fourier series, %d harmonics of %.2f Hz per joint; noise 2%% of "
              "each joint's RMS torque\n",
              kHarmonics, 1 / kPeriod);
  std::printf("condition number of the weighted regressor: %.3g\n", condition);
  std::printf("\n%-6s %14s %14s %10s\n", "beta", "model", "identified", "rel. error");
  for (int k = 0; k < p; ++k) {
    const double e = std::fabs(identified(k) - beta(k)) / std::max(std::fabs(beta(k)), 1e-12);
    std::printf("%-6s %14.6g %14.6g %10.2e\n", puma::base_parameter_names[k], beta(k),
                identified(k), beta(k) == 0 ? std::fabs(identified(k)) : e);
  }
  std::printf("\nrelative error of beta, |beta_id - beta| / |beta|: %.3e\n", beta_error);
  std::printf("validation trajectory, |tau(beta_id) - tau| / |tau| per joint:");
  for (int i = 0; i < n; ++i) {
    double num = 0, den = 0;
    for (int k = 0; k < static_cast<int>(check.t.size()); ++k) {
      num += std::pow(predicted(k * n + i) - check.tau(k * n + i), 2);
      den += std::pow(check.tau(k * n + i), 2);
    }
    std::printf(" %.2e", std::sqrt(num / den));
  }
  std::printf("\nrelative error of the predicted torques on the validation trajectory: %.3e\n",
              tau_error);

  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", csv.c_str());
    return 1;
  }
  std::fprintf(f, "t");
  for (const char* what : {"measured", "predicted", "true"})
    for (int i = 0; i < n; ++i) std::fprintf(f, ",%s_tau%d", what, i + 1);
  std::fprintf(f, "\n");
  for (size_t k = 0; k < check.t.size(); ++k) {
    std::fprintf(f, "%.3f", check.t[k]);
    const Eigen::VectorXd* columns[3] = {&check_measured, &predicted, &check.tau};
    for (const Eigen::VectorXd* v : columns)
      for (int i = 0; i < n; ++i) std::fprintf(f, ",%.6g", (*v)(static_cast<Eigen::Index>(k) * n + i));
    std::fprintf(f, "\n");
  }
  std::fclose(f);
  std::printf("validation torques written to %s\n", csv.c_str());

  const bool ok = tau_error < 0.01 && beta_error < 0.05;
  std::printf("%s\n", ok ? "OK" : "FAILED: the identified model predicts the torques badly");
  return ok ? 0 : 1;
}
