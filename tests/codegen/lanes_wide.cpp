// -march=native: the 8-lane body on a machine with AVX-512 (lanes.hpp).
#include "lanes.hpp"
#include "lanes8/chain10_dynamics.hpp"
#include "lanes8/panda_dynamics.hpp"
#include "lanes8/puma560_dynamics.hpp"

namespace lanes_test {

Build wide_build() {
#if defined(__AVX512F__)
  const int width = 8;
#elif defined(__AVX__)
  const int width = 4;
#else
  const int width = 2;
#endif
  return {width, &lanes8_puma560::inverse_dynamics_derivatives<double>,
          &lanes8_panda::inverse_dynamics_derivatives<double>,
          &lanes8_chain10::inverse_dynamics_derivatives<double>};
}

}  // namespace lanes_test
