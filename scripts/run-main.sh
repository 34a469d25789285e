#!/usr/bin/env bash
# Quick start, command one: install dependencies, build, run the main job.
# The main job: the quick theorem-check suite (flowcert check --suite quick: every Chapter 3
# check on certified samples of an ellipse, a torus and an ellipsoid, about a minute), then the
# certified verdicts on the thesis's numeric claims (flowcert prove --all, about a minute).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
BUILD_DIR=${BUILD_DIR:-$root/build} "$root/scripts/build.sh" -DFLOWCERT_BUILD_TESTS=OFF -DFLOWCERT_BUILD_BENCH=OFF
flowcert=${BUILD_DIR:-$root/build}/apps/flowcert
"$flowcert" check --suite quick
echo
"$flowcert" prove --all
