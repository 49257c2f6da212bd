#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, runs the default scenario
# (scenarios/paper_mixed_runway.yaml), prints its summary and draws its plots.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=results/paper_mixed_runway
./build/lgsim run scenarios/paper_mixed_runway.yaml --out "$out"
./build/lgsim plot "$out"
