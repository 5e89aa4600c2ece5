#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with, skipping those present.
# Idempotent; uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libgsl-dev libyaml-cpp-dev libhdf5-dev hdf5-tools libboost-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev python3-h5py
  libopenmpi-dev openmpi-bin
  gnuplot-nox chromium python3
  libgtest-dev libgmock-dev
  clang libclang-rt-14-dev libomp-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "dependencies: all ${#packages[@]} Debian packages present"
  exit 0
fi

as_root=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then as_root=(sudo); else
    echo "dependencies: missing ${missing[*]}; run this script as root (or install sudo)" >&2
    exit 1
  fi
fi
echo "dependencies: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
