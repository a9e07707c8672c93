#!/usr/bin/env bash
# README command (2): install what is missing, build everything and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh --tests
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSYMDYN_BUILD_TESTS=ON
cmake --build build -j "$(nproc)"
ctest --test-dir build -j "$(nproc)" --output-on-failure

# In CI (CI=true), or with SYMDYN_SANITIZE_CHECK set: the whole suite again, built with ASan and
# UBSan at -O1 (build-asan, no recovery: any report fails). SYMDYN_SANITIZE_CHECK=units runs only
# the loader, reader, CLI, URDF, Newton-Euler and Craig units and the fuzz regressions that way
# (a quicker local check). Then a short smoke run of each libFuzzer harness (scripts/fuzz.sh,
# SYMDYN_FUZZ_SECONDS each, default 20; with a fixed libFuzzer seed, FUZZ_SEED, default 1, so
# that CI repeats). README "Fuzzing and sanitizers" has what runs and how long it takes.
check=${SYMDYN_SANITIZE_CHECK:-}
[ "${CI:-}" = "true" ] && [ -z "$check" ] && check=all
if [ -n "$check" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DSYMDYN_BUILD_TESTS=ON \
    -DSYMDYN_SANITIZE=address,undefined
  if [ "$check" = "units" ]; then
    units=(test_yaml_loader test_bad_input test_cli test_urdf test_newton_euler test_craig_2r)
    cmake --build build-asan -j "$(nproc)" --target symdyn "${units[@]}"
    ctest --test-dir build-asan -j "$(nproc)" --output-on-failure \
      -R "^($(IFS='|'; echo "${units[*]}")):|^fuzz_regressions\$"
  else
    cmake --build build-asan -j "$(nproc)"
    ctest --test-dir build-asan -j "$(nproc)" --output-on-failure
  fi
  FUZZ_SEED=${FUZZ_SEED:-1} ./scripts/fuzz.sh --time "${SYMDYN_FUZZ_SECONDS:-20}"
fi
