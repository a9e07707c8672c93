// The checks of regressor.hpp.

#include "regressor.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "support/kdl_oracle.hpp"
#include "support/model_to_dh.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/runtime/newton_euler.hpp"

namespace codegen_test {

namespace rt = symdyn::rt;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sample {
  std::vector<double> q, qd, qdd;
};

std::vector<Sample> states(const rt::Tree<double>& tree, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), length(0.1, 1.0), rate(-2.0, 2.0),
      accel(-3.0, 3.0);
  std::vector<Sample> out(static_cast<size_t>(count));
  for (auto& s : out)
    for (const auto& b : tree.bodies) {
      s.q.push_back(b.kind == rt::JointKind::Prismatic ? length(rng) : angle(rng));
      s.qd.push_back(rate(rng));
      s.qdd.push_back(accel(rng));
    }
  return out;
}

// "MX3" -> kind "MX", link 2 (0-based).
std::pair<std::string, int> parse_name(const std::string& name) {
  const auto d = name.find_first_of("0123456789");
  return {name.substr(0, d), std::stoi(name.substr(d)) - 1};
}

// Index of a kind into the 10 moments (XX XY XZ YY YZ ZZ MX MY MZ M), or -1.
int inertial_index(const std::string& kind) {
  static const char* const kinds[] = {"XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"};
  for (int k = 0; k < 10; ++k)
    if (kind == kinds[k]) return k;
  return -1;
}
constexpr int kJ[6] = {0, 1, 2, 4, 5, 8};

// tau of the tree whose only standard parameter is `name` = 1 (runtime RNEA and joint friction).
std::vector<double> unit_column(const rt::Tree<double>& geometry, const std::string& name,
                                const Sample& x) {
  rt::Tree<double> t = geometry;
  for (auto& b : t.bodies) {
    b.has_moments = true;
    b.mass = b.armature = b.viscous = b.coulomb_pos = b.coulomb_neg = 0;
    b.h = {0, 0, 0};
    b.J = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  }
  const auto [kind, link] = parse_name(name);
  auto& b = t.bodies.at(static_cast<size_t>(link));
  const int k = inertial_index(kind);
  if (k >= 0 && k < 6) b.J[kJ[k]] = b.J[3 * (kJ[k] % 3) + kJ[k] / 3] = 1;
  else if (k >= 6 && k < 9) b.h[k - 6] = 1;
  else if (k == 9) b.mass = 1;
  else if (kind == "Ia") b.armature = 1;
  else if (kind == "Fv") b.viscous = 1;
  else if (kind == "Fcp") b.coulomb_pos = 1;
  else if (kind == "Fcn") b.coulomb_neg = 1;
  else FAIL("unknown standard parameter " << name);
  const int n = t.dof();
  std::vector<double> tau(n), f(n);
  rt::NewtonEulerOptions opt;
  opt.first_moments = true;
  rt::rnea(t, x.q.data(), x.qd.data(), x.qdd.data(), tau.data(), opt);
  rt::joint_friction(t, x.qd.data(), f.data());
  for (int i = 0; i < n; ++i) tau[i] += f[i];
  return tau;
}

// The model's standard values, by name, from the numeric tree.
double standard_value(const rt::Tree<double>& tree, const std::string& name) {
  const auto [kind, link] = parse_name(name);
  const auto& b = tree.bodies.at(static_cast<size_t>(link));
  const int k = inertial_index(kind);
  const double cc = b.com[0] * b.com[0] + b.com[1] * b.com[1] + b.com[2] * b.com[2];
  if (k >= 0 && k < 6) {
    const int r = kJ[k] / 3, c = kJ[k] % 3;
    return b.inertia[3 * r + c] + b.mass * ((r == c ? cc : 0.0) - b.com[r] * b.com[c]);
  }
  if (k >= 6 && k < 9) return b.mass * b.com[k - 6];
  if (k == 9) return b.mass;
  if (kind == "Ia") return b.armature;
  if (kind == "Fv") return b.viscous;
  if (kind == "Fcp") return b.coulomb_pos;
  if (kind == "Fcn") return b.coulomb_neg;
  return NAN;
}

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / (1 + b.norm());
}

}  // namespace

void check_regressor(const RegressorUnderTest& r) {
  INFO(r.label);
  const symdyn::Model model = symdyn::load_model(r.load);
  const rt::Tree<double> tree = symdyn::numeric_tree(model, r.values);
  const int n = tree.dof();
  REQUIRE(r.dof == n);
  REQUIRE(static_cast<int>(r.base_names.size()) == r.p);
  REQUIRE(static_cast<int>(r.standard_names.size()) == r.s);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  auto Y = [&](const Sample& x, bool state) {
    RowMajor y(n, r.p);
    (state ? r.regressor_state : r.regressor)(x.q.data(), x.qd.data(), x.qdd.data(), y.data());
    return y;
  };
  Eigen::VectorXd beta(r.p);
  r.base_parameters(beta.data());

  SECTION("tau = Y beta equals inverse_dynamics and KDL at 100 random states") {
    const bool urdf = !r.kdl_base.empty() || r.tree;
    const symdyn::test::KdlOracle kdl =
        r.tree ? symdyn::test::KdlOracle::from_chain(KDL::Chain(), {0, 0, -9.81})
        : urdf ? symdyn::test::KdlOracle::from_urdf_chain(r.load.path, r.kdl_base, r.kdl_tip,
                                                          {0, 0, -9.81})
               : symdyn::test::oracle_from_model(model, r.values);
    const auto friction = urdf ? std::vector<symdyn::test::JointFrictionValues>()
                               : symdyn::test::model_friction(model, r.values);
    REQUIRE((r.tree || kdl.dof() == n));
    double worst_id = 0, worst_kdl = 0, worst_state = 0;
    for (const auto& x : states(tree, 100, 12)) {
      const Eigen::VectorXd yb = Y(x, false) * beta;
      Eigen::VectorXd id(n);
      r.inverse_dynamics(x.q.data(), x.qd.data(), x.qdd.data(), id.data());
      std::vector<double> k(n);
      if (r.tree) rt::rnea(tree, x.q.data(), x.qd.data(), x.qdd.data(), k.data());
      else k = kdl.tau(x.q, x.qd, x.qdd);
      Eigen::VectorXd kd = Eigen::Map<Eigen::VectorXd>(k.data(), n);
      if (!urdf)
        for (int i = 0; i < n; ++i) {
          const auto& fr = friction.at(static_cast<size_t>(i));
          kd(i) += fr.viscous * x.qd[i] +
                   (x.qd[i] > 0 ? fr.coulomb_pos : (x.qd[i] < 0 ? fr.coulomb_neg : 0.0));
        }
      worst_id = std::max(worst_id, rel(yb, id));
      worst_kdl = std::max(worst_kdl, rel(yb, kd));
      worst_state = std::max(worst_state, (Y(x, true) - Y(x, false)).cwiseAbs().maxCoeff());
    }
    INFO("max rel. error vs inverse_dynamics " << worst_id << ", vs KDL " << worst_kdl);
    CHECK(worst_id < 1e-12);
    CHECK(worst_kdl < 1e-9);
    CHECK(worst_state == 0);
  }

  SECTION("num_base_parameters is the rank of the standard regressor; Y K is that regressor") {
    const auto xs = states(tree, 10 * n, 34);
    Eigen::MatrixXd W(10 * n * n, r.s), YS(10 * n * n, r.p);
    for (size_t a = 0; a < xs.size(); ++a) {
      const int row = static_cast<int>(a) * n;
      for (int c = 0; c < r.s; ++c) {
        const auto col = unit_column(tree, r.standard_names[c], xs[a]);
        for (int i = 0; i < n; ++i) W(row + i, c) = col[i];
      }
      YS.block(row, 0, n, r.p) = Y(xs[a], false);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(W);
    const Eigen::VectorXd sv = svd.singularValues();
    int rank = 0;
    for (int k = 0; k < sv.size(); ++k) rank += sv(k) > 1e-9 * sv(0);
    INFO("singular values: largest " << sv(0) << ", rank-th " << sv(std::max(rank - 1, 0))
                                     << ", next "
                                     << (rank < sv.size() ? sv(rank) : 0.0));
    CHECK(rank == r.p);
    if (rank < sv.size()) CHECK(sv(rank) < 1e-12 * sv(0));  // a clear gap
    CHECK(sv(rank - 1) > 1e-7 * sv(0));
    const Eigen::JacobiSVD<Eigen::MatrixXd> ysvd(YS);
    CHECK(ysvd.singularValues()(r.p - 1) > 1e-9 * ysvd.singularValues()(0));  // independent
    // Column c of W is tau of the unit standard vector e_c: Y beta(e_c).
    double worst = 0;
    for (int c = 0; c < r.s; ++c) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(r.s), b(r.p);
      e(c) = 1;
      r.from_standard(e.data(), b.data());
      worst = std::max(worst, (YS * b - W.col(c)).norm() / (1 + W.col(c).norm()));
    }
    INFO("max rel. error of Y base_parameters_from_standard(e_c) against RNEA: " << worst);
    CHECK(worst < 1e-10);
  }

  SECTION("base_parameters_from_standard of the model's values is base_parameters()") {
    Eigen::VectorXd standard(r.s), b(r.p);
    for (int c = 0; c < r.s; ++c) standard(c) = standard_value(tree, r.standard_names[c]);
    r.from_standard(standard.data(), b.data());
    CHECK((b - beta).cwiseAbs().maxCoeff() <= 1e-12 * (1 + beta.cwiseAbs().maxCoeff()));
  }
}

}  // namespace codegen_test
