#pragma once
// The functions of one generated header for one scalar type, type-erased behind the raw-array
// signatures of the generated-header contract (ARCHITECTURE.md, "Generated header contract").
//
// The checks (contract.cpp, autodiff.cpp) take a Functions<S> and are compiled once for all
// robots; each per-robot test file only instantiates its generated header and fills the struct
// (robots.hpp, `functions<S>(adaptor)`). A robot with symbolic parameters has them bound.

#include <functional>
#include <map>
#include <string>

namespace codegen_test {

using ParameterValues = std::map<std::string, double>;

template <class S>
struct Functions {
  std::string name;  // the robot file's base name, robots/<name>.yaml
  int dof = 0;
  bool has_friction = false;    // the header has friction()
  bool has_parameters = false;  // the header has Parameters<Scalar>, bound here to `values`
  ParameterValues values;       // the parameter values bound (empty for numeric models)

  std::function<void(const S* q, const S* qd, const S* qdd, S* tau)> inverse_dynamics;
  std::function<void(const S* q, S* M)> mass_matrix;
  std::function<void(const S* q, S* g)> gravity;
  std::function<void(const S* q, const S* qd, S* v)> coriolis_centrifugal;
  std::function<void(const S* q, const S* qd, S* C)> coriolis_matrix;
  std::function<void(const S* q, S* B)> craig_coriolis;
  std::function<void(const S* q, S* C)> craig_centrifugal;
  std::function<void(const S* qd, S* f)> friction;  // empty unless has_friction
  std::function<void(const S* q, const S* qd, const S* tau, S* qdd)> forward_dynamics;
};

}  // namespace codegen_test
