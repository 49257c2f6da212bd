#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, then shows the product: the paper's ADRC on the
# multibody model on the mixed runway (dry, wet, ice) and the same on the reduced model beside it, each with
# its figures and report; then every controller on the same landing (reduced model), overlaid in a report
# of its own. Ends with the path of the report to open. About 15 s on a built tree (2-core machine).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
scenario=scenarios/paper_mixed_runway.yaml
mb=results/paper_mixed_runway_multibody_adrc
red=results/paper_mixed_runway_reduced_adrc
cmp=results/compare_paper_mixed_runway
echo "== the paper's ADRC, multibody model, mixed runway"
./build/lgsim run "$scenario" --set model=multibody --set controller.type=adrc --out "$mb" --plot
echo
echo "== the same landing on the reduced model"
./build/lgsim run "$scenario" --set model=reduced --set controller.type=adrc --out "$red" --plot
echo
echo "== every controller on the same landing (reduced model)"
./build/lgsim compare "$scenario" --out "$cmp" --plot
echo
echo "reports: $red/report.html"
echo "         $cmp/report.html"
echo "open the report: $mb/report.html"
