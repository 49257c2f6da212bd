#!/usr/bin/env bash
# Configures and builds lgsim in Release into build/ (the executable is build/lgsim).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake --preset release >/dev/null
cmake --build build -j"$(nproc)"
