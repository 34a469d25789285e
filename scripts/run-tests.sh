#!/usr/bin/env bash
# Quick start, command two: install dependencies, build, run the tests.
#   scripts/run-tests.sh              Release build in build/, then ctest
#   scripts/run-tests.sh --sanitize   the same with AddressSanitizer + UBSan, in build-asan/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
if [ "${1:-}" = "--sanitize" ]; then
  export BUILD_DIR=${BUILD_DIR:-$root/build-asan}
  # Release (-O3, no debug info): CGAL compiles much faster without -g; frame pointers are kept.
  BUILD_TYPE=Release "$root/scripts/build.sh" -DFLOWCERT_SANITIZE=address,undefined -DFLOWCERT_BUILD_BENCH=OFF
else
  export BUILD_DIR=${BUILD_DIR:-$root/build}
  "$root/scripts/build.sh" -DFLOWCERT_BUILD_TESTS=ON
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
