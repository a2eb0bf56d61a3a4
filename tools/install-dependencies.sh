#!/usr/bin/env bash
# Installs the Debian 12 packages Spume needs to build and test, if missing.
# Run as root (or with sudo). Downloads nothing else.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libsuitesparse-dev libvtk9-dev libboost-dev libboost-filesystem-dev libcgal-dev
  libhypre-dev libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-dependencies: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
