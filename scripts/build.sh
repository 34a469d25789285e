#!/usr/bin/env bash
# Configures and builds FlowCert into BUILD_DIR (default: build). Extra arguments go to cmake.
#   scripts/build.sh                 Release build in build/
#   BUILD_DIR=build-asan scripts/build.sh -DFLOWCERT_SANITIZE=address,undefined
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} "$@" >/dev/null
# TARGETS (optional): only these targets, space-separated
# shellcheck disable=SC2086
cmake --build "$build_dir" -j "$jobs" ${TARGETS:+--target $TARGETS}
