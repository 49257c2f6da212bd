#!/usr/bin/env bash
# Fixture of the render tests: one output folder of each kind the shipped scenarios make, drawn with --plot.
#   make_outputs.sh LGSIM REPO OUT
set -euo pipefail
lgsim=$1; repo=$2; out=$3
rm -rf "$out"
mkdir -p "$out"
s=$repo/scenarios
"$lgsim" run "$s/paper_mixed_runway.yaml" --set controller.type=adrc --out "$out/run_reduced" --plot >/dev/null
"$lgsim" run "$s/paper_mixed_runway.yaml" --set model=multibody --set controller.type=adrc --out "$out/run_multibody" --plot >/dev/null
"$lgsim" compare "$s/paper_mixed_runway.yaml" "$s/ice_to_dry.yaml" --controllers adrc,pbm,oracle --out "$out/compare" --plot >/dev/null
"$lgsim" tune "$s/dry.yaml" --particles 4 --iterations 3 --out "$out/tune" --plot >/dev/null
"$lgsim" tune "$s/dry.yaml" --particles 4 --iterations 3 --compare-algorithms --seeds 2 --out "$out/tune_algorithms" --plot >/dev/null 2>&1
# The plotted table of the speed figure, for the series check (lgsim plot --tables).
mkdir -p "$out/tables"
"$lgsim" plot "$out/run_multibody" --tables "$out/tables" >/dev/null
echo "render outputs in $out"
