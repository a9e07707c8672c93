#pragma once
// One adaptor per bundled robot around its GENERATED header (tests/codegen/CMakeLists.txt runs
// `symdyn generate` at build time into <build>/tests/codegen/gen/). Each adaptor forwards the
// functions of the generated-header contract (ARCHITECTURE.md, "Generated header contract") as
// member function templates, so that one adaptor serves every scalar type:
//
//   name, dof, has_friction, has_parameters   as constants
//   values                                      the parameter values the adaptor was built with
//   inverse_dynamics, mass_matrix, gravity, coriolis_centrifugal, coriolis_matrix,
//   craig_coriolis, craig_centrifugal, forward_dynamics, and friction when the model declares it
//
// A robot with symbolic parameters keeps them as Parameters<double>, filled FIELD BY NAME from a
// name -> value map (never by position), and passes Parameters<S> (each field converted to S)
// as the first argument of every call.
//
// `functions<S>(adaptor)` type-erases an adaptor into Functions<S> (functions.hpp) for the checks
// of contract.hpp and autodiff.hpp, which are compiled once for all robots.

#include <map>
#include <string>

#include "functions.hpp"

#include "craig_2r_dynamics.hpp"
#include "lecture_2link_dynamics.hpp"
#include "puma560_akb_dynamics.hpp"
#include "puma560_dynamics.hpp"
#include "stanford_arm_dynamics.hpp"

namespace codegen_test {

// The values of the symbolic parameters of craig_2r and lecture_2link used by the tests.
inline const ParameterValues kValues = {{"m1", 1.5}, {"m2", 0.8}, {"l1", 0.7}, {"l2", 0.45}, {"g", 9.81}};
// A second set, to show that each field of Parameters reaches the right place.
inline const ParameterValues kOtherValues = {{"m1", 2.3}, {"m2", 0.35}, {"l1", 1.1}, {"l2", 0.6}, {"g", 3.7}};

// ----- numeric robots -------------------------------------------------------------------------

struct Puma560 {
  static constexpr const char* name = "puma560";
  static constexpr int dof = puma560::dof;
  static constexpr bool has_friction = true;
  static constexpr bool has_parameters = false;
  ParameterValues values;

  // clang-format off
  template <class S> void inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) const { puma560::inverse_dynamics(q, qd, qdd, tau); }
  template <class S> void mass_matrix(const S* q, S* M) const { puma560::mass_matrix(q, M); }
  template <class S> void gravity(const S* q, S* g) const { puma560::gravity(q, g); }
  template <class S> void coriolis_centrifugal(const S* q, const S* qd, S* v) const { puma560::coriolis_centrifugal(q, qd, v); }
  template <class S> void coriolis_matrix(const S* q, const S* qd, S* C) const { puma560::coriolis_matrix(q, qd, C); }
  template <class S> void craig_coriolis(const S* q, S* B) const { puma560::craig_coriolis(q, B); }
  template <class S> void craig_centrifugal(const S* q, S* C) const { puma560::craig_centrifugal(q, C); }
  template <class S> void friction(const S* qd, S* f) const { puma560::friction(qd, f); }
  template <class S> void forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) const { puma560::forward_dynamics(q, qd, tau, qdd); }
  // clang-format on
};

struct Puma560Akb {
  static constexpr const char* name = "puma560_akb";
  static constexpr int dof = puma560_akb::dof;
  static constexpr bool has_friction = false;
  static constexpr bool has_parameters = false;
  ParameterValues values;

  // clang-format off
  template <class S> void inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) const { puma560_akb::inverse_dynamics(q, qd, qdd, tau); }
  template <class S> void mass_matrix(const S* q, S* M) const { puma560_akb::mass_matrix(q, M); }
  template <class S> void gravity(const S* q, S* g) const { puma560_akb::gravity(q, g); }
  template <class S> void coriolis_centrifugal(const S* q, const S* qd, S* v) const { puma560_akb::coriolis_centrifugal(q, qd, v); }
  template <class S> void coriolis_matrix(const S* q, const S* qd, S* C) const { puma560_akb::coriolis_matrix(q, qd, C); }
  template <class S> void craig_coriolis(const S* q, S* B) const { puma560_akb::craig_coriolis(q, B); }
  template <class S> void craig_centrifugal(const S* q, S* C) const { puma560_akb::craig_centrifugal(q, C); }
  template <class S> void forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) const { puma560_akb::forward_dynamics(q, qd, tau, qdd); }
  // clang-format on
};

struct StanfordArm {
  static constexpr const char* name = "stanford_arm";
  static constexpr int dof = stanford_arm::dof;
  static constexpr bool has_friction = false;
  static constexpr bool has_parameters = false;
  ParameterValues values;

  // clang-format off
  template <class S> void inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) const { stanford_arm::inverse_dynamics(q, qd, qdd, tau); }
  template <class S> void mass_matrix(const S* q, S* M) const { stanford_arm::mass_matrix(q, M); }
  template <class S> void gravity(const S* q, S* g) const { stanford_arm::gravity(q, g); }
  template <class S> void coriolis_centrifugal(const S* q, const S* qd, S* v) const { stanford_arm::coriolis_centrifugal(q, qd, v); }
  template <class S> void coriolis_matrix(const S* q, const S* qd, S* C) const { stanford_arm::coriolis_matrix(q, qd, C); }
  template <class S> void craig_coriolis(const S* q, S* B) const { stanford_arm::craig_coriolis(q, B); }
  template <class S> void craig_centrifugal(const S* q, S* C) const { stanford_arm::craig_centrifugal(q, C); }
  template <class S> void forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) const { stanford_arm::forward_dynamics(q, qd, tau, qdd); }
  // clang-format on
};

// ----- robots with symbolic parameters (m1, m2, l1, l2, g) ----------------------------------

struct Craig2r {
  static constexpr const char* name = "craig_2r";
  static constexpr int dof = craig_2r::dof;
  static constexpr bool has_friction = false;
  static constexpr bool has_parameters = true;
  ParameterValues values;
  craig_2r::Parameters<double> p{};

  explicit Craig2r(const ParameterValues& v = kValues) : values(v) {
    p.m1 = v.at("m1");
    p.m2 = v.at("m2");
    p.l1 = v.at("l1");
    p.l2 = v.at("l2");
    p.g = v.at("g");
  }
  template <class S>
  craig_2r::Parameters<S> params() const {
    craig_2r::Parameters<S> c{};
    c.m1 = S(p.m1);
    c.m2 = S(p.m2);
    c.l1 = S(p.l1);
    c.l2 = S(p.l2);
    c.g = S(p.g);
    return c;
  }

  // clang-format off
  template <class S> void inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) const { craig_2r::inverse_dynamics(params<S>(), q, qd, qdd, tau); }
  template <class S> void mass_matrix(const S* q, S* M) const { craig_2r::mass_matrix(params<S>(), q, M); }
  template <class S> void gravity(const S* q, S* g) const { craig_2r::gravity(params<S>(), q, g); }
  template <class S> void coriolis_centrifugal(const S* q, const S* qd, S* v) const { craig_2r::coriolis_centrifugal(params<S>(), q, qd, v); }
  template <class S> void coriolis_matrix(const S* q, const S* qd, S* C) const { craig_2r::coriolis_matrix(params<S>(), q, qd, C); }
  template <class S> void craig_coriolis(const S* q, S* B) const { craig_2r::craig_coriolis(params<S>(), q, B); }
  template <class S> void craig_centrifugal(const S* q, S* C) const { craig_2r::craig_centrifugal(params<S>(), q, C); }
  template <class S> void forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) const { craig_2r::forward_dynamics(params<S>(), q, qd, tau, qdd); }
  // clang-format on
};

struct Lecture2link {
  static constexpr const char* name = "lecture_2link";
  static constexpr int dof = lecture_2link::dof;
  static constexpr bool has_friction = false;
  static constexpr bool has_parameters = true;
  ParameterValues values;
  lecture_2link::Parameters<double> p{};

  explicit Lecture2link(const ParameterValues& v = kValues) : values(v) {
    p.m1 = v.at("m1");
    p.m2 = v.at("m2");
    p.l1 = v.at("l1");
    p.l2 = v.at("l2");
    p.g = v.at("g");
  }
  template <class S>
  lecture_2link::Parameters<S> params() const {
    lecture_2link::Parameters<S> c{};
    c.m1 = S(p.m1);
    c.m2 = S(p.m2);
    c.l1 = S(p.l1);
    c.l2 = S(p.l2);
    c.g = S(p.g);
    return c;
  }

  // clang-format off
  template <class S> void inverse_dynamics(const S* q, const S* qd, const S* qdd, S* tau) const { lecture_2link::inverse_dynamics(params<S>(), q, qd, qdd, tau); }
  template <class S> void mass_matrix(const S* q, S* M) const { lecture_2link::mass_matrix(params<S>(), q, M); }
  template <class S> void gravity(const S* q, S* g) const { lecture_2link::gravity(params<S>(), q, g); }
  template <class S> void coriolis_centrifugal(const S* q, const S* qd, S* v) const { lecture_2link::coriolis_centrifugal(params<S>(), q, qd, v); }
  template <class S> void coriolis_matrix(const S* q, const S* qd, S* C) const { lecture_2link::coriolis_matrix(params<S>(), q, qd, C); }
  template <class S> void craig_coriolis(const S* q, S* B) const { lecture_2link::craig_coriolis(params<S>(), q, B); }
  template <class S> void craig_centrifugal(const S* q, S* C) const { lecture_2link::craig_centrifugal(params<S>(), q, C); }
  template <class S> void forward_dynamics(const S* q, const S* qd, const S* tau, S* qdd) const { lecture_2link::forward_dynamics(params<S>(), q, qd, tau, qdd); }
  // clang-format on
};

// The contract's raw-array signatures as generic lambdas over an adaptor, for the helpers of
// symdyn/runtime/eigen.hpp (they deduce the scalar from the arguments). `r` must outlive them.
template <class R>
auto id_fn(const R& r) {
  return [&r](const auto* q, const auto* qd, const auto* qdd, auto* tau) { r.inverse_dynamics(q, qd, qdd, tau); };
}
template <class R>
auto mass_fn(const R& r) {
  return [&r](const auto* q, auto* M) { r.mass_matrix(q, M); };
}
template <class R>
auto gravity_fn(const R& r) {
  return [&r](const auto* q, auto* g) { r.gravity(q, g); };
}
template <class R>
auto coriolis_centrifugal_fn(const R& r) {
  return [&r](const auto* q, const auto* qd, auto* v) { r.coriolis_centrifugal(q, qd, v); };
}
template <class R>
auto coriolis_matrix_fn(const R& r) {
  return [&r](const auto* q, const auto* qd, auto* C) { r.coriolis_matrix(q, qd, C); };
}
template <class R>
auto craig_coriolis_fn(const R& r) {
  return [&r](const auto* q, auto* B) { r.craig_coriolis(q, B); };
}
template <class R>
auto craig_centrifugal_fn(const R& r) {
  return [&r](const auto* q, auto* C) { r.craig_centrifugal(q, C); };
}
template <class R>
auto friction_fn(const R& r) {
  return [&r](const auto* qd, auto* f) { r.friction(qd, f); };
}
template <class R>
auto fd_fn(const R& r) {
  return [&r](const auto* q, const auto* qd, const auto* tau, auto* qdd) { r.forward_dynamics(q, qd, tau, qdd); };
}

// The adaptor's functions for scalar S, type-erased (the adaptor is copied into each).
template <class S, class R>
Functions<S> functions(const R& r) {
  Functions<S> f;
  f.name = R::name;
  f.dof = R::dof;
  f.has_friction = R::has_friction;
  f.has_parameters = R::has_parameters;
  f.values = r.values;
  f.inverse_dynamics = [r](const S* q, const S* qd, const S* qdd, S* tau) { r.inverse_dynamics(q, qd, qdd, tau); };
  f.mass_matrix = [r](const S* q, S* M) { r.mass_matrix(q, M); };
  f.gravity = [r](const S* q, S* g) { r.gravity(q, g); };
  f.coriolis_centrifugal = [r](const S* q, const S* qd, S* v) { r.coriolis_centrifugal(q, qd, v); };
  f.coriolis_matrix = [r](const S* q, const S* qd, S* C) { r.coriolis_matrix(q, qd, C); };
  f.craig_coriolis = [r](const S* q, S* B) { r.craig_coriolis(q, B); };
  f.craig_centrifugal = [r](const S* q, S* C) { r.craig_centrifugal(q, C); };
  if constexpr (R::has_friction) f.friction = [r](const S* qd, S* fr) { r.friction(qd, fr); };
  f.forward_dynamics = [r](const S* q, const S* qd, const S* tau, S* qdd) { r.forward_dynamics(q, qd, tau, qdd); };
  return f;
}

}  // namespace codegen_test
