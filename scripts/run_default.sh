#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, runs the default scenario
# (scenarios/paper_mixed_runway.yaml), prints its summary, draws its plots, and compares the controllers on it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=results/paper_mixed_runway
./build/lgsim run scenarios/paper_mixed_runway.yaml --out "$out"
./build/lgsim plot "$out"
# The same landing with every controller, side by side.
./build/lgsim compare scenarios/paper_mixed_runway.yaml --out results/compare_paper_mixed_runway
