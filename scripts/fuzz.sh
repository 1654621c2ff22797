#!/usr/bin/env bash
# Fuzzes the case-file reader for SECONDS (default 60): installs clang and libFuzzer where
# missing, builds preset `fuzz` (build-fuzz/, clang, -fsanitize=fuzzer,address,undefined) and
# runs the ctest test fuzz.case_reader, which fails on any finding (fuzz/run.sh, docs/checkpoints.md).
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/setup.sh fuzz
cmake --preset fuzz -DFRESHFLOW_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
ctest --preset fuzz --output-on-failure --no-tests=error -V
