#!/usr/bin/env bash
# Installs the Debian packages freshflow builds with, only those that are missing.
#   scripts/setup.sh          the gcc build and its tests (chromium: the report's browser test)
#   scripts/setup.sh fuzz     also clang and its runtime libraries (libFuzzer, ASan, UBSan)
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libtomlplusplus-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libhypre-dev libsuitesparse-dev gnuplot-nox
  python3 clang-format chromium
  libopenblas0-openmp)  # the BLAS of CHOLMOD's supernodal factors (docs/performance.md, P4)
# libclang-rt-dev is the runtime of Debian's default clang (libclang-rt-14-dev on bookworm).
[ "${1:-}" = fuzz ] && packages+=(clang libclang-rt-dev libomp-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi
