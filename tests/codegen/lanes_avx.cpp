// -march=native -mno-avx512f: the 4-lane body on a machine with AVX (lanes.hpp).
#include "lanes.hpp"
#include "lanes4/chain10_dynamics.hpp"
#include "lanes4/panda_dynamics.hpp"
#include "lanes4/puma560_dynamics.hpp"

namespace lanes_test {

Build avx_build() {
#if defined(__AVX512F__)
  const int width = 8;
#elif defined(__AVX__)
  const int width = 4;
#else
  const int width = 2;
#endif
  return {width, &lanes4_puma560::inverse_dynamics_derivatives<double>,
          &lanes4_panda::inverse_dynamics_derivatives<double>,
          &lanes4_chain10::inverse_dynamics_derivatives<double>};
}

}  // namespace lanes_test
