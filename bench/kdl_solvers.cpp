#include "kdl_solvers.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "kdl_chain.hpp"

namespace symdyn::bench {

// The solvers keep references to the chain, which therefore lives here too.
struct KdlSolvers::Impl {
  KDL::Chain chain;
  KDL::ChainIdSolver_RNE id;
  KDL::ChainDynParam dyn;
  KDL::ChainFdSolver_RNE fd;
  KDL::Wrenches f_ext;
  unsigned n;
  std::vector<KDL::JntArray> q, qd, qdd, tau;
  KDL::JntArray out, out2;
  KDL::JntSpaceInertiaMatrix H;
  std::vector<double> mass;  // H, row-major

  Impl(const KDL::Chain& c, const KDL::Vector& g)
      : chain(c),
        id(chain, g),
        dyn(chain, g),
        fd(chain, g),
        f_ext(chain.getNrOfSegments()),
        n(chain.getNrOfJoints()),
        out(n),
        out2(n),
        H(n),
        mass(n * n) {}

  std::vector<KDL::JntArray> split(const std::vector<double>& v) const {
    std::vector<KDL::JntArray> r;
    for (std::size_t k = 0; k * n < v.size(); ++k) {
      KDL::JntArray a(n);
      for (unsigned i = 0; i < n; ++i) a(i) = v[k * n + i];
      r.push_back(a);
    }
    return r;
  }
};

KdlSolvers::KdlSolvers(const rt::Tree<double>& tree)
    : impl_(std::make_unique<Impl>(kdl_chain(tree), kdl_gravity(tree))) {}

KdlSolvers::~KdlSolvers() = default;

void KdlSolvers::set_states(const std::vector<double>& q, const std::vector<double>& qd,
                            const std::vector<double>& qdd, const std::vector<double>& tau) {
  impl_->q = impl_->split(q);
  impl_->qd = impl_->split(qd);
  impl_->qdd = impl_->split(qdd);
  impl_->tau = impl_->split(tau);
}

void KdlSolvers::tau(int k) {
  impl_->id.CartToJnt(impl_->q[k], impl_->qd[k], impl_->qdd[k], impl_->f_ext, impl_->out);
}

void KdlSolvers::mass(int k) { impl_->dyn.JntToMass(impl_->q[k], impl_->H); }

void KdlSolvers::gravity(int k) { impl_->dyn.JntToGravity(impl_->q[k], impl_->out2); }

void KdlSolvers::fd(int k) {
  impl_->fd.CartToJnt(impl_->q[k], impl_->qd[k], impl_->tau[k], impl_->f_ext, impl_->out);
}

const double* KdlSolvers::out() const { return impl_->out.data.data(); }
const double* KdlSolvers::out2() const { return impl_->out2.data.data(); }

const double* KdlSolvers::mass() const {
  for (unsigned i = 0; i < impl_->n; ++i)
    for (unsigned j = 0; j < impl_->n; ++j) impl_->mass[i * impl_->n + j] = impl_->H(i, j);
  return impl_->mass.data();
}

}  // namespace symdyn::bench
