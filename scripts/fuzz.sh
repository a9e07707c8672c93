#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang-14, ASan + UBSan) and runs each for a while.
#
#   scripts/fuzz.sh [--time SECONDS] [harness...]    harness: yaml urdf pipeline
#
# Defaults: 60 s per harness, all three, one after the other. The seed corpora are the model
# files of robots/ and tests/data/ (YAML for yaml and pipeline, URDF for urdf), copied into a
# fresh seed directory; new inputs go to $FUZZ_CORPUS/<harness> (default build-fuzz/corpus/),
# which persists between runs. Crashes, timeouts and leaks are written to
# $FUZZ_ARTIFACTS/<harness>/ (default build-fuzz/artifacts/) and make the script fail. At the end
# it prints, per harness, the executions and libFuzzer's final cov: (edges) and ft: (features).
# A timeout (libFuzzer's -timeout, per input) is 10 s for yaml and urdf and 60 s for pipeline:
# its slowest seed, tests/data/good/parameter_functions.yaml, takes 7 s of CPU under ASan + UBSan.
# The timeout is wall-clock: on a loaded machine, at nice 19, 7 s of CPU can take over a minute,
# so at a positive nice level (the default) the timeouts are five times longer: 50 s and 300 s
# (FUZZ_TIMEOUT sets it for every harness; FUZZ_NICE=0 gives the fuzzer its share).
# AddressSanitizer's quarantine of freed memory is 64 MB here instead of its default 256 MB
# (unless ASAN_OPTIONS is set). With the default, fuzz_pipeline's RSS reached 1.8 GB of the
# 2048 MB limit after 25,000 inputs (41 minutes), close to a false out-of-memory finding; the
# Release build's RSS stays flat on the same inputs. With 64 MB: 490 MB instead of 878 MB after
# the first 512 inputs of that corpus.
# Environment: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_CORPUS, FUZZ_ARTIFACTS, FUZZ_LOGS,
# FUZZ_NICE (default 19), FUZZ_SEED (libFuzzer's -seed; unset: random; CI sets 1 so that its
# smoke runs repeat).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

time_s=60
harnesses=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --time) time_s="$2"; shift 2 ;;
    --time=*) time_s="${1#--time=}"; shift ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    yaml|urdf|pipeline) harnesses+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (harnesses: yaml urdf pipeline)" >&2; exit 2 ;;
  esac
done
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=(yaml urdf pipeline)

build=${FUZZ_BUILD_DIR:-build-fuzz}
corpus=${FUZZ_CORPUS:-$build/corpus}
artifacts=${FUZZ_ARTIFACTS:-$build/artifacts}
logs=${FUZZ_LOGS:-$build/logs}
nice_level=${FUZZ_NICE:-19}

command -v clang++-14 >/dev/null || { echo "fuzz.sh: needs clang++-14 (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
nice -n "$nice_level" cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" -DSYMDYN_FUZZ=ON -DSYMDYN_BUILD_TESTS=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
nice -n "$nice_level" cmake --build "$build" --target "${targets[@]}"

seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds/yaml" "$seeds/urdf" "$seeds/pipeline" "$logs"
# Flattened names (dir_file), so that files of the same name in different folders all count.
for f in robots/*.yaml tests/data/*/*.yaml tests/data/fuzz_regressions/*.yaml; do
  [[ -f $f ]] || continue
  n=$(echo "$f" | tr / _)
  cp "$f" "$seeds/yaml/$n"
  [[ $(stat -c %s "$f") -le 4096 ]] && cp "$f" "$seeds/pipeline/$n"
done
for f in robots/*.urdf tests/data/*/*.urdf tests/data/fuzz_regressions/*.urdf; do
  [[ -f $f ]] && cp "$f" "$seeds/urdf/$(echo "$f" | tr / _)"
done

export ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=64}
status=0
summary=()
for h in "${harnesses[@]}"; do
  dict=$root/fuzz/yaml.dict
  [[ $h == urdf ]] && dict=$root/fuzz/urdf.dict
  mkdir -p "$corpus/$h" "$artifacts/$h"
  log=$logs/$h.log
  echo "fuzz.sh: running fuzz_$h for $time_s s (log: $log)"
  timeout_s=10
  [[ $h == pipeline ]] && timeout_s=60
  # At a positive nice level the fuzzer gets almost no CPU while anything else runs (CFS weight
  # 15 against 1024 at nice 19), so the wall-clock timeout is five times longer there.
  [[ $nice_level -gt 0 ]] && timeout_s=$((timeout_s * 5))
  timeout_s=${FUZZ_TIMEOUT:-$timeout_s}
  seed=()
  [[ -n ${FUZZ_SEED:-} ]] && seed=(-seed="$FUZZ_SEED")
  rc=0
  started=$SECONDS
  nice -n "$nice_level" "$build/fuzz/fuzz_$h" -max_total_time="$time_s" -timeout="$timeout_s" "${seed[@]}" \
    -rss_limit_mb=2048 -print_final_stats=1 -dict="$dict" \
    -artifact_prefix="$artifacts/$h/" "$corpus/$h" "$seeds/$h" >"$log" 2>&1 || rc=$?
  elapsed=$((SECONDS - started))
  execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || true)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
  cov=$(echo "$last" | grep -Eo 'cov: [0-9]+' | grep -Eo '[0-9]+' || true)
  ft=$(echo "$last" | grep -Eo 'ft: [0-9]+' | grep -Eo '[0-9]+' || true)
  corp=$(echo "$last" | grep -Eo 'corp: [0-9]+' | grep -Eo '[0-9]+' || true)
  line="fuzz_$h: ${execs:-?} executions in ${elapsed} s, cov: ${cov:-?} ft: ${ft:-?} corpus: ${corp:-?}"
  if [[ $rc -ne 0 ]]; then
    status=1
    line+="  FAILED (exit $rc; see $log and $artifacts/$h/)"
    grep -E 'ERROR: |fuzz: |SUMMARY|Test unit written' "$log" | head -8 >&2 || true
  fi
  echo "$line"
  summary+=("$line")
done
echo "fuzz.sh: summary"
printf '  %s\n' "${summary[@]}"
exit $status
