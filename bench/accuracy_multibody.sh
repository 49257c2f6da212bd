#!/usr/bin/env bash
# Accuracy of the multibody model's fast defaults against a tight-tolerance run of the monolithic structure
# (multibody.coupling=monolithic, multibody.accuracy=1e-7), on every shipped scenario run on the multibody
# model, with the oracle, ADRC and PD+PBM controllers. Limits: stop distance 0.1 %, peak main and nose gear
# loads 0.5 %, the same deep-skid count and the same wheel-lock flag. Prints the table; exits 1 if a row fails.
#
# Usage: bench/accuracy_multibody.sh [path/to/lgsim] [extra --set for the fast run, e.g. multibody.macro_step_ticks=10]
# ACCURACY_REF_DIR=dir keeps the reference runs there and reuses them on the next call (same build).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
lgsim="${1:-$here/build/lgsim}"
shift || true
extra=()
for kv in "$@"; do extra+=(--set "$kv"); done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
refs="${ACCURACY_REF_DIR:-$work}"
mkdir -p "$refs"
cd "$here"
for scenario in scenarios/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  grep -q '^model: multibody3d' "$scenario" && continue  # split-mu runways: the planar multibody model refuses them
  for controller in oracle adrc pbm; do
    common=(--set model=multibody --set controller.type="$controller")
    if [[ ! -f "$refs/$name-$controller-ref/summary.json" ]]; then
      "$lgsim" run "$scenario" "${common[@]}" --set multibody.coupling=monolithic --set multibody.accuracy=1e-7 \
        --out "$refs/$name-$controller-ref" >/dev/null
    fi
    [[ "$refs" == "$work" ]] || cp -r "$refs/$name-$controller-ref" "$work/"
    "$lgsim" run "$scenario" "${common[@]}" ${extra[@]+"${extra[@]}"} --out "$work/$name-$controller-fast" >/dev/null
  done
done
python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
cases = sorted({d.rsplit('-', 1)[0] for d in os.listdir(work)})
failed = 0
print('| scenario | controller | stop ref m | stop err | main peak err | nose peak err | deep skids ref/fast | locked ref/fast | RTF ref / fast | ok |')
print('|---|---|---|---|---|---|---|---|---|---|')
for case in cases:
    ref = json.load(open(os.path.join(work, case + '-ref', 'summary.json')))
    fast = json.load(open(os.path.join(work, case + '-fast', 'summary.json')))
    err = lambda k: (fast[k] - ref[k]) / ref[k] * 100.0
    e_stop, e_main, e_nose = err('stop_distance_m'), err('main_load_peak_N'), err('nose_load_peak_N')
    ok = (abs(e_stop) <= 0.1 and abs(e_main) <= 0.5 and abs(e_nose) <= 0.5
          and ref['deep_skid_count'] == fast['deep_skid_count'] and ref['wheel_locked'] == fast['wheel_locked']
          and ref['end_reason'] == fast['end_reason'])
    failed += not ok
    scenario, controller = case.rsplit('-', 1)
    print(f"| {scenario} | {controller} | {ref['stop_distance_m']:.3f} | {e_stop:+.4f} % | {e_main:+.3f} % | {e_nose:+.3f} % | "
          f"{ref['deep_skid_count']}/{fast['deep_skid_count']} | {ref['wheel_locked']}/{fast['wheel_locked']} | "
          f"{ref['real_time_factor']:.1f} / {fast['real_time_factor']:.1f} | {'yes' if ok else 'NO'} |")
print(f"\n{len(cases) - failed} of {len(cases)} rows within the limits")
sys.exit(1 if failed else 0)
PY
