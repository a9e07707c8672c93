// The references of reference.hpp: runtime RNEA on numeric_tree and the KDL oracle.

#include "reference.hpp"

#include <random>
#include <sstream>
#include <stdexcept>

#include "support/kdl_oracle.hpp"
#include "support/model_to_dh.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/model.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/runtime/tree.hpp"
#include "symdyn/yaml_loader.hpp"

namespace codegen_test {

namespace rt = symdyn::rt;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string robot_path(const std::string& robot) {
  return std::string(SYMDYN_SOURCE_DIR) + "/robots/" + robot + ".yaml";
}

std::vector<double> stdvec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Eigen::VectorXd eigvec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
Eigen::MatrixXd eigmat(const std::vector<double>& rowmajor, int n) {
  if (static_cast<int>(rowmajor.size()) != n * n) throw std::runtime_error("reference: matrix of the wrong size");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(rowmajor.data(), n, n);
}

}  // namespace

std::string describe(const State& s) {
  std::ostringstream os;
  const Eigen::IOFormat fmt(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "{", "}");
  os << "q = " << s.q.transpose().format(fmt) << ", qd = " << s.qd.transpose().format(fmt)
     << ", qdd = " << s.qdd.transpose().format(fmt);
  return os.str();
}

struct Reference::Impl {
  std::string robot;
  symdyn::Model model;
  rt::Tree<double> tree;
  symdyn::test::KdlOracle kdl;
  std::vector<symdyn::test::JointFrictionValues> friction;

  Impl(const std::string& r, const ParameterValues& v)
      : robot(r),
        model(symdyn::load_yaml_model(robot_path(r))),
        tree(symdyn::numeric_tree(model, v)),
        kdl(symdyn::test::oracle_from_model(model, v)),
        friction(symdyn::test::model_friction(model, v)) {}

  int n() const { return tree.dof(); }
  void check(const Eigen::VectorXd& v) const {
    if (v.size() != n()) throw std::invalid_argument("reference " + robot + ": state of the wrong size");
  }
  Eigen::VectorXd rnea(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                       bool gravity) const {
    check(q);
    check(qd);
    check(qdd);
    rt::NewtonEulerOptions opt;
    opt.gravity = gravity;
    Eigen::VectorXd tau(n());
    rt::rnea(tree, q.data(), qd.data(), qdd.data(), tau.data(), opt);
    return tau;
  }
};

Reference::Reference(const std::string& robot, const ParameterValues& values)
    : impl_(std::make_unique<Impl>(robot, values)) {}
Reference::~Reference() = default;

const std::string& Reference::robot() const { return impl_->robot; }
int Reference::model_dof() const { return impl_->model.dof(); }
int Reference::tree_dof() const { return impl_->tree.dof(); }
int Reference::kdl_dof() const { return impl_->kdl.dof(); }
bool Reference::has_friction() const { return impl_->tree.has_friction; }
bool Reference::has_symbolic_parameters() const { return impl_->model.has_symbolic_parameters(); }

std::vector<State> Reference::random_states(int count, unsigned seed) const {
  const int n = impl_->n();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), length(0.1, 1.0), rate(-2.0, 2.0), accel(-3.0, 3.0);
  std::vector<State> out(static_cast<std::size_t>(count));
  for (State& s : out) {
    s.q.resize(n);
    s.qd.resize(n);
    s.qdd.resize(n);
    for (int i = 0; i < n; ++i) {
      const bool prismatic = impl_->tree.bodies[static_cast<std::size_t>(i)].kind == rt::JointKind::Prismatic;
      s.q(i) = prismatic ? length(rng) : angle(rng);
      s.qd(i) = rate(rng);
      s.qdd(i) = accel(rng);
    }
  }
  return out;
}

Eigen::VectorXd Reference::tau(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
  return impl_->rnea(q, qd, qdd, true) + F(qd);
}
Eigen::MatrixXd Reference::M(const Eigen::VectorXd& q) const {
  const int n = impl_->n();
  Eigen::MatrixXd M(n, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) M.col(j) = impl_->rnea(q, zero, Eigen::VectorXd::Unit(n, j), false);
  return M;
}
Eigen::VectorXd Reference::G(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(impl_->n());
  return impl_->rnea(q, zero, zero, true);
}
Eigen::VectorXd Reference::V(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  return impl_->rnea(q, qd, Eigen::VectorXd::Zero(impl_->n()), false);
}
Eigen::VectorXd Reference::F(const Eigen::VectorXd& qd) const {
  impl_->check(qd);
  Eigen::VectorXd f(impl_->n());
  rt::joint_friction(impl_->tree, qd.data(), f.data());
  return f;
}
std::function<void(const double*, double*)> Reference::mass_fn() const {
  return [this](const double* q, double* out) {
    const int n = impl_->n();
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<RowMajor> m(out, n, n);
    m = M(Eigen::Map<const Eigen::VectorXd>(q, n));
  };
}

Eigen::VectorXd Reference::kdl_tau(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) const {
  return eigvec(impl_->kdl.tau(stdvec(q), stdvec(qd), stdvec(qdd))) + hand_friction(qd);
}
Eigen::MatrixXd Reference::kdl_M(const Eigen::VectorXd& q) const { return eigmat(impl_->kdl.M(stdvec(q)), impl_->n()); }
Eigen::VectorXd Reference::kdl_G(const Eigen::VectorXd& q) const { return eigvec(impl_->kdl.G(stdvec(q))); }
Eigen::VectorXd Reference::kdl_Cqd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  return eigvec(impl_->kdl.Cqd(stdvec(q), stdvec(qd)));
}
Eigen::VectorXd Reference::hand_friction(const Eigen::VectorXd& qd) const {
  impl_->check(qd);
  Eigen::VectorXd f(impl_->n());
  for (int i = 0; i < impl_->n(); ++i) {
    const auto& fr = impl_->friction.at(static_cast<std::size_t>(i));
    f(i) = fr.viscous * qd(i) + (qd(i) > 0 ? fr.coulomb_pos : (qd(i) < 0 ? fr.coulomb_neg : 0.0));
  }
  return f;
}

}  // namespace codegen_test
