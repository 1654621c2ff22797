#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer (preset `sanitize`, build-sanitize/)
# and runs the fast tests under them, leaving out the few long physics runs that the sanitizers
# make ten times slower (they run in the plain build).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize -LE slow --output-on-failure -j "$(nproc)" \
  -E "ThreeDimensional|TaylorCouette|DamBreak.Viscous|HydrostaticColumn.TwoDimensional|WcsphColumn|WcsphDamBreak|CoarsePipe|WcsphPipe|LFlowRun.TheWalls" "$@"
