#!/usr/bin/env bash
# Installs lgsim's build and run dependencies from Debian 12 packages.
# Idempotent: when every package is already installed it changes nothing and makes no network call.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsimbody-dev        # multibody dynamics (Simbody 3.7)
  libeigen3-dev         # linear algebra
  libyaml-cpp-dev       # scenario and aircraft files
  libcli11-dev          # command line
  libboost-dev          # Boost.Odeint: adaptive Runge-Kutta for the reduced model
  nlohmann-json3-dev    # summary.json
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox           # plots (PNG)
  openmpi-bin libopenmpi-dev  # optional MPI runs (mpirun -np K build/lgsim sweep|tune); the build works without
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "install_deps: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
  exit 1
fi

echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
