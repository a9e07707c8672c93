#!/usr/bin/env bash
# How generation scales with the number of joints: for general n-joint chains (n = 7, 12, 25, 50
# by default; tests/support/chain_urdf.hpp: alternating +-90 degree twists, offsets in x and z,
# full inertia tensors), runs
#   symdyn generate chain<n>.urdf --out DIR --functions inverse_dynamics,mass_matrix,gravity,forward_dynamics --stats
# and prints one markdown table with, per n: the operations (mul + add + div, from the --stats
# table) of each function, the generator's CPU time (user + sys) and peak memory (max RSS), the
# header's size, and the wall and CPU time of g++ -std=c++17 -O2 -c on a file that includes the
# header and instantiates its functions with double (CPU time is the better measure on a busy
# machine).
#
#   scripts/scale_chains.sh [--symdyn PATH] [--work DIR] [--sizes "7 12 25 50"] [--timeout S]
#                           [--all-functions] [--optimize default|max] [--cxx COMPILER]
#
#   --symdyn PATH     the generator (default: build/generator/symdyn; build it first with
#                     cmake --build build --target symdyn)
#   --work DIR        where the URDFs, headers and logs go (default: build/scale_chains)
#   --sizes LIST      the chain lengths (default: "7 12 25 50")
#   --timeout S       give up on one generation (or compilation) after S seconds (default 600)
#   --all-functions   also generate the full header (all functions) for n = 7 and 12, as extra rows
#   --optimize LEVEL  passed to symdyn generate --optimize
#   --cxx COMPILER    the compiler for the helper and the compile-time column (default g++)
#
# Needs only bash, awk and g++ (Debian: the project's packages). CPU time and max RSS come from
# wait4() in a small helper, scripts/scale_chains.cpp, compiled here into the work directory.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
symdyn="$root/build/generator/symdyn"
work="$root/build/scale_chains"
sizes="7 12 25 50"
timeout=600
all_functions=0
optimize=""
cxx=g++

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "${BASH_SOURCE[0]}"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --symdyn) symdyn=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --all-functions) all_functions=1; shift ;;
    --optimize) optimize=$2; shift 2 ;;
    --cxx) cxx=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "scale_chains.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [[ ! -x "$symdyn" ]]; then
  echo "scale_chains.sh: no generator at $symdyn; build it (cmake --build build --target symdyn) or pass --symdyn PATH" >&2
  exit 2
fi
symdyn=$(cd "$(dirname "$symdyn")" && pwd)/$(basename "$symdyn")
mkdir -p "$work"
work=$(cd "$work" && pwd)

# The helper: rebuilt when its sources are newer.
helper="$work/scale_chains"
sources=("$root/scripts/scale_chains.cpp" "$root/tests/support/chain_urdf.cpp" "$root/tests/support/chain_urdf.hpp")
rebuild=0
[[ -x "$helper" ]] || rebuild=1
for s in "${sources[@]}"; do [[ "$s" -nt "$helper" ]] && rebuild=1; done
if [[ $rebuild == 1 ]]; then
  "$cxx" -std=c++17 -O2 -Wall -Wextra -I "$root/tests" "$root/scripts/scale_chains.cpp" \
    "$root/tests/support/chain_urdf.cpp" -o "$helper"
fi

four="inverse_dynamics,mass_matrix,gravity,forward_dynamics"

# The C++ signature (after the name) of each function of the header contract, with double.
signature() {
  case "$1" in
    inverse_dynamics|forward_dynamics) echo "(const double*, const double*, const double*, double*)" ;;
    mass_matrix|gravity|craig_coriolis|craig_centrifugal|friction) echo "(const double*, double*)" ;;
    coriolis_centrifugal|coriolis_matrix) echo "(const double*, const double*, double*)" ;;
    *) echo "" ;;
  esac
}

# value KEY LINE: the value of KEY=... in a helper result line.
value() { sed -n "s/.*\\b$1=\\([^ ]*\\).*/\\1/p" <<<"$2"; }

rows=()
shown() { [[ $1 == four ]] && echo "ID, M, G, FD" || echo "all"; }
# measure N LABEL FUNCTIONS(empty = all)
measure() {
  local n=$1 label=$2 functions=$3
  local dir="$work/chain${n}_${label}"
  rm -rf "$dir" && mkdir -p "$dir"
  local urdf="$work/chain$n.urdf"
  "$helper" urdf "$n" "$urdf"
  local args=(generate "$urdf" --out "$dir" --stats --quiet)
  [[ -n "$functions" ]] && args+=(--functions "$functions")
  [[ -n "$optimize" ]] && args+=(--optimize "$optimize")
  echo "chain$n ($label): generating..." >&2
  local r
  r=$("$helper" run --timeout "$timeout" --stdout "$dir/stats.txt" --stderr "$dir/stderr.txt" -- "$symdyn" "${args[@]}")
  local code cpu rss
  code=$(value exit "$r"); cpu=$(value cpu "$r"); rss=$(value maxrss_kb "$r")
  local rss_mb
  rss_mb=$(awk -v k="$rss" 'BEGIN { printf "%.0f", k / 1024 }')
  if [[ "$code" != 0 ]]; then
    local why="exit $code"
    [[ "$code" == timeout ]] && why="did not finish in $timeout s"
    echo "chain$n ($label): $why (stderr: $dir/stderr.txt)" >&2
    rows+=("| $n | $(shown "$label") | $why | | | | | $cpu | $rss_mb | | |")
    return
  fi
  # The --stats table: "function mul add div sin/cos sqrt", one row per function, then a blank line.
  local ops
  ops=$(awk 'NR == 1 { next } NF == 0 { exit } { printf "%s=%d ", $1, $2 + $3 + $4 }' "$dir/stats.txt")
  local get total
  get() { sed -n "s/.*\\b$1=\\([0-9]*\\).*/\\1/p" <<<"$ops"; }
  total=$(awk 'NR == 1 { next } NF == 0 { exit } { t += $2 + $3 + $4 } END { print t }' "$dir/stats.txt")
  local header
  header=$(ls "$dir"/*_dynamics.hpp)
  local kb
  kb=$(awk -v b="$(wc -c <"$header")" 'BEGIN { printf "%.0f", b / 1024 }')
  # Compile time: include the header, instantiate every function it has with double.
  local tu="$dir/instantiate.cpp"
  echo "#include \"$(basename "$header")\"" >"$tu"
  local f sig
  for f in $(awk 'NR == 1 { next } NF == 0 { exit } { print $1 }' "$dir/stats.txt"); do
    sig=$(signature "$f")
    [[ -n "$sig" ]] && echo "template void chain$n::$f<double>$sig;" >>"$tu"
  done
  echo "chain$n ($label): compiling the header at -O2..." >&2
  local c ccode wall ccpu
  c=$("$helper" run --timeout "$timeout" --stderr "$dir/compile.txt" -- \
        "$cxx" -std=c++17 -O2 -c "$tu" -I "$dir" -o "$dir/instantiate.o")
  ccode=$(value exit "$c"); wall=$(value wall "$c"); ccpu=$(value cpu "$c")
  local compile="$wall ($ccpu)"
  if [[ "$ccode" == timeout ]]; then compile="> $timeout"
  elif [[ "$ccode" != 0 ]]; then compile="failed ($dir/compile.txt)"; fi
  rows+=("| $n | $(shown "$label") | $(get inverse_dynamics) | $(get mass_matrix) | $(get gravity) | $(get forward_dynamics) | $total | $cpu | $rss_mb | $kb | $compile |")
}

for n in $sizes; do
  measure "$n" four "$four"
  if [[ $all_functions == 1 && ( $n == 7 || $n == 12 ) ]]; then
    measure "$n" all ""
  fi
done

echo
echo "symdyn $("$symdyn" --version 2>/dev/null | awk '{ print $2 }'), $(uname -m), $(nproc) cores; operations = mul + add + div of each function from q (symdyn generate --stats); total: of all the functions generated"
echo
echo "| n | functions | inverse_dynamics | mass_matrix | gravity | forward_dynamics | total | generation CPU [s] | peak RSS [MB] | header [KB] | g++ -O2 -c: wall (CPU) [s] |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
printf '%s\n' "${rows[@]}"
