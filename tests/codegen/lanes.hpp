#pragma once
// The wider bodies of inverse_dynamics_derivatives (LaneVariant), each compiled in its own
// translation unit with the flags that select it; lanes.cpp compares them with the build type's.

namespace lanes_test {

using Derivatives = void (*)(const double* q, const double* qd, const double* qdd, double* dtau_dq,
                             double* dtau_dqd);

struct Build {
  int width;  // the vector width its instruction set selects: 8 (AVX-512), 4 (AVX) or 2
  Derivatives puma560, panda, chain10;
};

Build wide_build();  // lanes_wide.cpp: -march=native
Build avx_build();   // lanes_avx.cpp: -march=native -mno-avx512f

}  // namespace lanes_test
