#!/usr/bin/env bash
# Accuracy of a model's fast defaults against a tight-tolerance reference run (issue 9).
#
# For every shipped scenario (scenarios/*.yaml) that the model accepts, and for each controller (oracle, adrc,
# pbm = PD + pressure-bias modulation), runs `lgsim run` twice - at the defaults and with the model's reference
# settings - and compares the summaries:
#   stop distance          |fast - ref| / ref <= 0.1 %
#   peak main / nose load  |fast - ref| / ref <= 0.5 %
#   deep skids, wheel lock equal (and protection_activations, when the summary has it)
# Prints one table per model and exits 1 when a row fails (2 on a usage or run error).
#
# Usage: bench/accuracy_vs_reference.sh [--lgsim PATH] [--model reduced] [--fast "KEY=V ..."]
#                                       [--reference "KEY=V ..."] [--convergence "KEY=V ..."] [--controllers a,b]
#   --lgsim        the lgsim executable (default: build/lgsim)
#   --fast         extra --set overrides for the run under test (default: none, i.e. the shipped defaults)
#   --reference    overrides for the reference run (default: the model's, see reference_sets_<model>)
#   --convergence  also run a tighter reference and print how far the reference is from it (shows that the
#                  reference is converged); e.g. --convergence "reduced_model.rel_tolerance=1e-12"
#
# Adding a model: write reference_sets_<model> (the overrides of its reference run) and call model_block
# <model> at the bottom; model_block skips the scenarios the model rejects (lgsim exits 2 at load time).
set -u -o pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
lgsim="$repo/build/lgsim"
models="reduced"
fast_sets=""
ref_sets_override=""
conv_sets=""
controllers="oracle,adrc,pbm"
while [ $# -gt 0 ]; do
  case "$1" in
    --lgsim) lgsim="$2"; shift 2 ;;
    --model) models="$2"; shift 2 ;;
    --fast) fast_sets="$2"; shift 2 ;;
    --reference) ref_sets_override="$2"; shift 2 ;;
    --convergence) conv_sets="$2"; shift 2 ;;
    --controllers) controllers="$2"; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
[ -x "$lgsim" ] || { echo "no lgsim executable at $lgsim (use --lgsim)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0

# The reference run of the reduced model: the adaptive Dormand-Prince integrator at a relative tolerance of 1e-10.
reference_sets_reduced() { echo "reduced_model.integrator=dopri5 reduced_model.rel_tolerance=1e-10"; }

# lgsim run <scenario> --set model=<model> --set controller.type=<c> [--set ...] into folder <out>.
# Exit status: lgsim's (2: the scenario is not for this model).
run_one() {
  local scenario="$1" model="$2" controller="$3" out="$4" sets="$5" args=()
  local kv
  for kv in $sets; do args+=(--set "$kv"); done
  "$lgsim" run "$scenario" --set "model=$model" --set "controller.type=$controller" "${args[@]}" --out "$out" \
    >"$out.log" 2>&1
}

# Compares two summary.json files; prints one table row and exits 1 when the row fails.
compare_row() {
  python3 - "$@" <<'EOF'
import json, sys
label, fast_p, ref_p = sys.argv[1], sys.argv[2], sys.argv[3]
f, r = json.load(open(fast_p)), json.load(open(ref_p))
def rel(key):
    return (f[key] - r[key]) / r[key] if r[key] != 0 else float(f[key] != 0)
ok = True
cells = [label]
for key, limit in (("stop_distance_m", 1e-3), ("main_load_peak_N", 5e-3), ("nose_load_peak_N", 5e-3)):
    e = rel(key)
    ok &= abs(e) <= limit
    cells.append("%.4f / %+.5f%%" % (f[key], 100 * e))
for key in ("deep_skid_count", "wheel_locked", "protection_activations", "stopped"):
    if key in r:
        same = f.get(key) == r[key]
        ok &= same
        cells.append("%s%s" % (f.get(key), "" if same else " (ref %s)" % r[key]))
    else:
        cells.append("-")
cells.append("%d / %d" % (f["steps"], r["steps"]))
cells.append("ok" if ok else "FAIL")
print("| " + " | ".join(str(c) for c in cells) + " |")
sys.exit(0 if ok else 1)
EOF
}

# One table for one model: every scenario it accepts x every controller.
model_block() {
  local model="$1" ref_sets scenario name c dir
  ref_sets="${ref_sets_override:-$(reference_sets_"$model")}"
  echo
  echo "### $model model: defaults${fast_sets:+ + $fast_sets} against the reference ($ref_sets)"
  echo
  echo "| scenario / controller | stop distance [m] / error | peak main load [N] / error | peak nose load [N] / error | deep skids | wheel locked | protection activations | stopped | steps fast / ref | verdict |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  for scenario in "$repo"/scenarios/*.yaml; do
    name="$(basename "$scenario" .yaml)"
    for c in ${controllers//,/ }; do
      dir="$work/$model-$name-$c"
      run_one "$scenario" "$model" "$c" "$dir-fast" "$fast_sets"
      local rc=$?
      if [ $rc -eq 2 ] && grep -q "model" "$dir-fast.log"; then
        break  # the scenario is not for this model (e.g. a touchdown start on the reduced model)
      fi
      if [ $rc -ne 0 ]; then
        echo "run failed: $name $c (fast), see below" >&2; cat "$dir-fast.log" >&2; exit 2
      fi
      run_one "$scenario" "$model" "$c" "$dir-ref" "$ref_sets" ||
        { echo "run failed: $name $c (reference)" >&2; cat "$dir-ref.log" >&2; exit 2; }
      compare_row "$name / $c" "$dir-fast/summary.json" "$dir-ref/summary.json" || failed=1
      if [ -n "$conv_sets" ]; then
        run_one "$scenario" "$model" "$c" "$dir-conv" "$conv_sets" ||
          { echo "run failed: $name $c (convergence)" >&2; cat "$dir-conv.log" >&2; exit 2; }
        compare_row "$name / $c: reference vs $conv_sets" "$dir-ref/summary.json" "$dir-conv/summary.json" ||
          failed=1
      fi
    done
  done
}

for m in ${models//,/ }; do
  model_block "$m"
done
echo
if [ $failed -ne 0 ]; then
  echo "FAILED: at least one row is outside the limits"
  exit 1
fi
echo "all rows within the limits (stop distance 0.1 %, peak loads 0.5 %, same deep skids and lock)"
