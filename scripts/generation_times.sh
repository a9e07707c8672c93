#!/usr/bin/env bash
# Generation CPU time and operation counts of the bundled robots and the 7-joint URDF arms, for
# one generator or two side by side (a baseline, e.g. built from an older commit, and this one):
#   symdyn generate MODEL --out DIR --stats      (all functions)
# run --runs times per model and generator, alternating the two, with the median CPU time (user
# + sys, from wait4() in scripts/scale_chains.cpp) reported. Prints two markdown tables: the
# time per model, and the operations (mul + add + div) of every function, before and after.
#
#   scripts/generation_times.sh [--symdyn PATH] [--baseline PATH] [--runs N] [--work DIR]
#
#   --symdyn PATH    the generator (default: build/generator/symdyn)
#   --baseline PATH  a second generator to compare with (its columns come first)
#   --runs N         runs per model and generator (default 3)
#   --work DIR       scratch directory (default: build/generation_times)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
symdyn="$root/build/generator/symdyn"
baseline=""
runs=3
work="$root/build/generation_times"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --symdyn) symdyn=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "generation_times.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for g in "$symdyn" $baseline; do
  [[ -x "$g" ]] || { echo "generation_times.sh: no generator at $g" >&2; exit 2; }
done
mkdir -p "$work"
helper="$work/scale_chains"
if [[ ! -x "$helper" || "$root/scripts/scale_chains.cpp" -nt "$helper" ]]; then
  g++ -std=c++17 -O2 -Wall -Wextra -I "$root/tests" "$root/scripts/scale_chains.cpp" \
    "$root/tests/support/chain_urdf.cpp" -o "$helper"
fi

models=(
  "PUMA 560|robots/puma560.yaml"
  "PUMA 560 AKB|robots/puma560_akb.yaml"
  "Stanford arm|robots/stanford_arm.yaml"
  "UR5|tests/data/urdf/ur5.urdf"
  "Panda|tests/data/urdf/panda.urdf --tip panda_link8"
  "iiwa 14|tests/data/urdf/kuka_iiwa14.urdf"
  "Kinova Gen3|tests/data/urdf/kinova_gen3_7dof.urdf"
)
generators=()
[[ -n "$baseline" ]] && generators+=("$baseline")
generators+=("$symdyn")

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

time_rows=()
ops_rows=()
for entry in "${models[@]}"; do
  label=${entry%%|*}
  read -r -a args <<<"${entry#*|}"
  declare -A cpus=()
  for ((r = 0; r < runs; ++r)); do
    for gi in "${!generators[@]}"; do
      out="$work/g$gi" && mkdir -p "$out"
      line=$("$helper" run --stdout "$out/stats.txt" --stderr /dev/null -- \
        "${generators[$gi]}" generate "$root/${args[0]}" "${args[@]:1}" --out "$out" --stats --quiet)
      cpus[$gi]+="$(sed -n 's/.*cpu=\([^ ]*\).*/\1/p' <<<"$line") "
    done
  done
  row="| $label |"
  for gi in "${!generators[@]}"; do
    row+=" $(tr ' ' '\n' <<<"${cpus[$gi]}" | grep . | median) s |"
  done
  time_rows+=("$row")
  # Operations per function: the first table of --stats (function mul add div sin/cos sqrt).
  functions=$(awk 'NR > 1 && NF == 6 { print $1 }' "$work/g0/stats.txt")
  for f in $functions; do
    row="| $label | $f |"
    for gi in "${!generators[@]}"; do
      row+=" $(awk -v f="$f" 'NF == 6 && $1 == f { print $2 + $3 + $4; exit }' "$work/g$gi/stats.txt") |"
    done
    ops_rows+=("$row")
  done
  unset cpus
done

if [[ -n "$baseline" ]]; then
  head_time="| model | baseline CPU (median of $runs) | CPU (median of $runs) |"$'\n'"|---|---:|---:|"
  head_ops="| model | function | baseline ops | ops |"$'\n'"|---|---|---:|---:|"
else
  head_time="| model | CPU (median of $runs) |"$'\n'"|---|---:|"
  head_ops="| model | function | ops |"$'\n'"|---|---|---:|"
fi
echo "$head_time"
printf '%s\n' "${time_rows[@]}"
echo
echo "$head_ops"
printf '%s\n' "${ops_rows[@]}"
