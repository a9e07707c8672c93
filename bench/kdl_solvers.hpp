#pragma once
// KDL's solvers behind a plain interface, for the benchmark.
//
// Everything that touches a KDL object lives in kdl_solvers.cpp, which is compiled with the build
// type's flags only, like the installed KDL library. The -march=native build of the benchmark
// must not construct or destroy KDL objects itself: their Eigen members then disagree with the
// library about layout and alignment, and freeing them crashed (KDL::ChainFdSolver_RNE's
// destructor, at exit).

#include <memory>
#include <vector>

#include "symdyn/runtime/tree.hpp"

namespace symdyn::bench {

class KdlSolvers {
 public:
  // The chain of kdl_chain.hpp and its solvers: ChainIdSolver_RNE (tau), ChainDynParam (M, G)
  // and ChainFdSolver_RNE (forward dynamics), with the tree's gravity.
  explicit KdlSolvers(const rt::Tree<double>& tree);
  ~KdlSolvers();
  KdlSolvers(const KdlSolvers&) = delete;
  KdlSolvers& operator=(const KdlSolvers&) = delete;

  // The states, converted to KDL::JntArray once (outside the timed calls): state k is
  // q[k n .. k n + n) and likewise for qd, qdd and tau.
  void set_states(const std::vector<double>& q, const std::vector<double>& qd,
                  const std::vector<double>& qdd, const std::vector<double>& tau);

  // One solver call at state k. The result stays inside (see the accessors below).
  void tau(int k);      // ID(q, qd, qdd) -> out()
  void mass(int k);     // M(q) -> mass() (row-major, n x n)
  void gravity(int k);  // G(q) -> out2()
  void fd(int k);       // FD(q, qd, tau) -> out()

  const double* out() const;
  const double* out2() const;
  const double* mass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symdyn::bench
