#!/usr/bin/env bash
# Runs a libFuzzer target for SECONDS from the seed corpus (the repository's case files and
# fuzz/seeds/), with fuzz/case.dict; any finding (crash, sanitizer report, uncaught exception,
# an input taking over 10 s, over 2 GB) fails with the reproducer under build-fuzz/fuzz/artifacts/.
#   fuzz/run.sh BINARY [SECONDS]        (the ctest test fuzz.case_reader; scripts/fuzz.sh)
# Reproduce a finding:  build-fuzz/fuzz/case_reader_fuzz build-fuzz/fuzz/artifacts/crash-...
set -euo pipefail
binary=$(realpath "$1")
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(dirname "$binary")
mkdir -p "$work/corpus" "$work/artifacts"
# New inputs go to the first directory (the build tree's); the seed directories are only read.
mapfile -t seed_dirs < <(find "$root/cases" "$root/fuzz/seeds" -name '*.toml' -printf '%h\n' |
  sort -u)
before=$(find "$work/artifacts" -type f | wc -l)
status=0
"$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -dict="$root/fuzz/case.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" "${seed_dirs[@]}" 2>"$work/fuzz.log" || status=$?
grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|^#[0-9]+ *DONE" \
  "$work/fuzz.log" || true
after=$(find "$work/artifacts" -type f | wc -l)
if ((status != 0 || after > before)); then
  tail -n 60 "$work/fuzz.log"
  echo "fuzz: FINDING (exit $status); reproducer in $work/artifacts/" >&2
  exit 1
fi
echo "fuzz: no finding in ${seconds} s; corpus $(find "$work/corpus" -type f | wc -l) inputs," \
  "log $work/fuzz.log"
