#!/usr/bin/env bash
# Installs FlowCert's build dependencies from Debian packages (and GNU parallel, which the
# sharded-sweep test and the recipes of docs/sweeps.md use). Idempotent: packages already
# present are skipped. Works as root or through sudo.
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev
  catch2 libgudhi-dev libeigen3-dev libboost-dev
  nlohmann-json3-dev libcli11-dev
  libxml2-dev libpng-dev
  parallel
  # the Python module (python/, FLOWCERT_PYTHON) and its tests, for Debian's /usr/bin/python3
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-setuptools python3-wheel python3-pip python3-venv
)
# Optional: a headless browser for the report-rendering test (ctest reports it skipped without
# it). `install-deps.sh --with-chromium` or FLOWCERT_WITH_CHROMIUM=1 (as .ci/run sets).
if [ "${1:-}" = "--with-chromium" ] || [ "${FLOWCERT_WITH_CHROMIUM:-0}" = "1" ]; then
  packages+=(chromium)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
