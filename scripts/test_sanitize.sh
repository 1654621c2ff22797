#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer (preset `sanitize`, build-sanitize/)
# and runs the fast tests under them, leaving out the few long physics runs that the sanitizers
# make ten times slower (they run in the plain build).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j "$(nproc)"
# Open MPI (hypre's MPI build) keeps allocations past MPI_Finalize: scripts/lsan_suppressions.txt
# exempts its libraries, which needs full malloc stacks (the fast unwinder stops inside them).
OMPI_MCA_mca_base_component_disable_dlclose=1 \
  LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_suppressions.txt:fast_unwind_on_malloc=0" \
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize -LE slow --output-on-failure -j "$(nproc)" \
  -E "ThreeDimensional|TaylorCouette|DamBreak.Viscous|HydrostaticColumn.TwoDimensional|WcsphColumn|WcsphDamBreak|CoarsePipe|WcsphPipe|LFlowRun.TheWalls" "$@"
