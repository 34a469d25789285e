#!/usr/bin/env bash
# Quick start, command two: install dependencies, build, run the tests.
#   scripts/run-tests.sh                  Release build in build/, then every test (ctest)
#   scripts/run-tests.sh --sanitize       every test under AddressSanitizer + UBSan, in build-asan/
#   scripts/run-tests.sh --sanitize-core  the fuzz-corpus and regression replays (kernel, critical
#                                         points, flow, stable and unstable manifolds, parsers,
#                                         homology, the ε certificate) under
#                                         AddressSanitizer + UBSan, in build-asan/ (what CI adds)
# Sanitized builds use -O1: CGAL compiles much faster than at -O3, frame pointers are kept.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
mode=${1:-}
case "$mode" in
  --sanitize|--sanitize-core)
    export BUILD_DIR=${BUILD_DIR:-$root/build-asan}
    if [ "$mode" = --sanitize-core ]; then
      export TARGETS="fuzz_points_replay fuzz_mesh_replay fuzz_homology_replay fuzz_kernel_replay fuzz_critical_2d_replay fuzz_critical_3d_replay fuzz_flow_replay fuzz_stable_replay fuzz_stable_3d_replay fuzz_unstable_replay fuzz_certify_replay"
    fi
    BUILD_TYPE=Release "$root/scripts/build.sh" -DFLOWCERT_SANITIZE=address,undefined -DFLOWCERT_BUILD_BENCH=OFF \
      "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
    if [ "$mode" = --sanitize-core ]; then
      # only the replays built above (the reconstruct, wrap and check targets need the whole
      # checks layer sanitized: they replay in the Release build's ctest)
      replays=$(echo "$TARGETS" | sed 's/fuzz_\([a-z0-9_]*\)_replay/\1/g; s/ /|/g')
      ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -R "^fuzz_replay_($replays)\$"
    else
      ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
    fi
    ;;
  "")
    export BUILD_DIR=${BUILD_DIR:-$root/build}
    "$root/scripts/build.sh" -DFLOWCERT_BUILD_TESTS=ON -DFLOWCERT_BUILD_BENCH=OFF
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
    ;;
  *)
    echo "usage: scripts/run-tests.sh [--sanitize | --sanitize-core]" >&2
    exit 2
    ;;
esac
