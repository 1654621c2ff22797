#!/usr/bin/env bash
# Checks that every C++ source follows .clang-format (clang-format --dry-run -Werror); prints
# the files and lines that do not. Fix them with:
#   find src app tests bench fuzz -name '*.[ch]pp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed (scripts/setup.sh installs it)"; exit 1; }
find src app tests bench fuzz -name '*.cpp' -o -name '*.hpp' | sort | xargs clang-format --dry-run -Werror
echo "check_format: every source is formatted"
