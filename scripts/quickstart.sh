#!/usr/bin/env bash
# README command (1): install what is missing, build symdyn, and run the main job on the
# bundled default robot, the seed lecture's two-link arm (robots/lecture_2link.yaml):
# print its equations with the Newton-Euler derivation, generate its header, then compile the
# header warning-free and check it against the lecture's closed form.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
# A new build tree skips configuring the tests (only the CLI is built here); an existing one keeps
# its settings, so that a developer's test build is not switched off behind their back.
if [[ -f build/CMakeCache.txt ]]; then
  cmake -S . -B build >/dev/null
else
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSYMDYN_BUILD_TESTS=OFF >/dev/null
fi
cmake --build build --target symdyn

model=robots/lecture_2link.yaml
echo
echo "== symdyn inspect $model --steps"
./build/generator/symdyn inspect "$model" --steps
echo
echo "== symdyn generate $model --out build/quickstart --stats"
./build/generator/symdyn generate "$model" --out build/quickstart --stats
echo
echo "== compile build/quickstart/lecture_2link_dynamics.hpp (-Wall -Wextra -Wpedantic -Werror) and check it"
${CXX:-g++} -std=c++17 -O2 -Wall -Wextra -Wpedantic -Werror -Ibuild/quickstart \
  scripts/check_lecture_2link.cpp -o build/quickstart/check_lecture_2link
./build/quickstart/check_lecture_2link
