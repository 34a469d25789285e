#!/usr/bin/env bash
# Quick start, command one: install dependencies, build, run the main job.
# The main job (until the theorem-check suite on surfaces lands): exact critical points of
# built-in samples with the Morse relation and general-position verdicts, then the certified
# verdicts on the thesis's numeric claims (flowcert prove --all, about a minute).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
BUILD_DIR=${BUILD_DIR:-$root/build} "$root/scripts/build.sh" -DFLOWCERT_BUILD_TESTS=OFF -DFLOWCERT_BUILD_BENCH=OFF
flowcert=${BUILD_DIR:-$root/build}/apps/flowcert
for sample in torus square weighted-square grid; do
  "$flowcert" critical --builtin "$sample"
  echo
done
"$flowcert" prove --all
