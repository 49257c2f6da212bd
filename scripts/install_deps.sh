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
  gnuplot-nox           # figures (PNG, SVG)
  chromium              # the report test loads report.html in headless Chromium
  libsimbody3.7         # ships simbody-visualizer, the live 3D view of lgsim run --visualize
  clang libclang-rt-14-dev  # libFuzzer and its sanitizers (scripts/fuzz.sh)
  openmpi-bin libopenmpi-dev  # optional MPI runs (mpirun -np K build/lgsim sweep|tune); the build works without
)
# Node.js and npm: npm installs the report's chart library (uPlot) and the browser test's driver into the
# build tree at configure time; node runs the render tests. A machine that already has node and npm (for
# example nodejs from another Debian-format source, which bundles npm) keeps them.
if ! command -v node >/dev/null 2>&1; then packages+=(nodejs); fi
if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi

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
