#pragma once
// Derivs<S> (derivatives.hpp) of each generated header: the bundled robots (tests/codegen/gen,
// generated at build time) and the Panda URDF (panda_link0 -> panda_link8). The symbolic models
// bind their Parameters from the values of robots.hpp (kValues, field by name there).

#include <type_traits>

#include "derivatives.hpp"
#include "panda_dynamics.hpp"
#include "robots.hpp"

namespace codegen_test {

// The functions of namespace NS; P is the Parameters argument with its comma (p SYMDYN_TEST_COMMA),
// or nothing.
#define SYMDYN_TEST_COMMA ,
// clang-format off
#define SYMDYN_TEST_DERIVS(NS, P)                                                                              \
  f.dof = NS::dof;                                                                                             \
  f.inverse_dynamics = [=](const S* q, const S* qd, const S* qdd, S* tau) { NS::inverse_dynamics(P q, qd, qdd, tau); }; \
  f.gravity = [=](const S* q, S* g) { NS::gravity(P q, g); };                                                  \
  f.forward_dynamics = [=](const S* q, const S* qd, const S* tau, S* qdd) { NS::forward_dynamics(P q, qd, tau, qdd); }; \
  if constexpr (std::is_same_v<S, double>) { /* the derivative functions: double only */                       \
  f.id_derivatives = [=](const S* q, const S* qd, const S* qdd, S* a, S* b) {                                  \
    NS::inverse_dynamics_derivatives(P q, qd, qdd, a, b);                                                      \
  };                                                                                                           \
  f.fd_derivatives = [=](const S* q, const S* qd, const S* tau, S* a, S* b, S* m) {                            \
    NS::forward_dynamics_derivatives(P q, qd, tau, a, b, m);                                                   \
  };                                                                                                           \
  f.gravity_derivatives = [=](const S* q, S* g) { NS::gravity_derivatives(P q, g); };                          \
  f.id_derivatives_state = [=](const S* q, const S* qd, const S* qdd, S* a, S* b) {                            \
    NS::State<S> x;                                                                                            \
    NS::make_state(q, x);                                                                                      \
    NS::inverse_dynamics_derivatives(P x, qd, qdd, a, b);                                                      \
  };                                                                                                           \
  f.fd_derivatives_state = [=](const S* q, const S* qd, const S* tau, S* a, S* b, S* m) {                      \
    NS::State<S> x;                                                                                            \
    NS::make_state(q, x);                                                                                      \
    NS::forward_dynamics_derivatives(P x, qd, tau, a, b, m);                                                   \
  };                                                                                                           \
  f.gravity_derivatives_state = [=](const S* q, S* g) {                                                        \
    NS::State<S> x;                                                                                            \
    NS::make_state(q, x);                                                                                      \
    NS::gravity_derivatives(P x, g);                                                                           \
  };                                                                                                           \
  }
// clang-format on

template <class S>
Derivs<S> derivs_craig_2r() {
  Derivs<S> f;
  f.name = "craig_2r";
  const auto p = Craig2r(kValues).params<S>();
  SYMDYN_TEST_DERIVS(craig_2r, p SYMDYN_TEST_COMMA);
  return f;
}
template <class S>
Derivs<S> derivs_lecture_2link() {
  Derivs<S> f;
  f.name = "lecture_2link";
  const auto p = Lecture2link(kValues).params<S>();
  SYMDYN_TEST_DERIVS(lecture_2link, p SYMDYN_TEST_COMMA);
  return f;
}
template <class S>
Derivs<S> derivs_puma560() {
  Derivs<S> f;
  f.name = "puma560";
  SYMDYN_TEST_DERIVS(puma560, );
  return f;
}
template <class S>
Derivs<S> derivs_puma560_akb() {
  Derivs<S> f;
  f.name = "puma560_akb";
  SYMDYN_TEST_DERIVS(puma560_akb, );
  return f;
}
template <class S>
Derivs<S> derivs_stanford_arm() {
  Derivs<S> f;
  f.name = "stanford_arm";
  SYMDYN_TEST_DERIVS(stanford_arm, );
  return f;
}
template <class S>
Derivs<S> derivs_panda() {
  Derivs<S> f;
  f.name = "panda";
  SYMDYN_TEST_DERIVS(panda, );
  return f;
}

#undef SYMDYN_TEST_DERIVS
#undef SYMDYN_TEST_COMMA

inline std::string panda_urdf() { return std::string(SYMDYN_SOURCE_DIR) + "/tests/data/urdf/panda.urdf"; }

}  // namespace codegen_test
