#!/usr/bin/env bash
# Installs the Debian packages this repository needs, only those that are missing.
# Shared by scripts/demo.sh and scripts/test.sh.
set -euo pipefail

packages=(libcgal-dev libcgal-demo libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev
          doxygen cmake g++ make)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_deps: all Debian dependencies are installed"
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "install_deps: missing packages ${missing[*]}, and apt-get is not available" >&2
  exit 1
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install_deps: missing packages ${missing[*]}; run as root or install sudo" >&2
    exit 1
  fi
fi

echo "install_deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends \
  "${missing[@]}"
