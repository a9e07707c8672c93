#!/usr/bin/env bash
# Installs the Debian packages symdyn needs, if any is missing (idempotent: a second run does
# nothing). Run as root, or with sudo available. `--tests` adds what only the test suite needs:
# Chromium (headless) and Python for the report's browser tests, a font for their pages, and
# clang-14 with libFuzzer for scripts/fuzz.sh.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libginac-dev libcln-dev libeigen3-dev libfmt-dev catch2 libkainjow-mustache-dev
  libyaml-cpp-dev libcli11-dev liburdfdom-dev liborocos-kdl-dev libbenchmark-dev
  libjs-katex fonts-katex
)
if [ "${1:-}" = "--tests" ]; then
  packages+=(chromium python3 fonts-dejavu-core)
  # The fuzz smoke run in CI (scripts/fuzz.sh): clang with libFuzzer.
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "symdyn: all ${#packages[@]} Debian packages are installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "symdyn: run as root to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
echo "symdyn: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
