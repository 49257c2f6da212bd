#!/usr/bin/env bash
# How late a controller may notice a friction step (README, "How much of the causal bound a reacting controller
# keeps"). Reruns the mixed-runway landings of a `lgsim robustness` output with the protection off, and from each
# run's friction_steps (summary.json) tabulates:
#   - per reaction time d (0 = spec 11's causal bound, 2, 5, 10, 20 ms: the last command held for d, then zero), the
#     share of steps whose bound stays above 0.3 for more than 50 ms, and how many of the controller's skids at the
#     steps (more than 50 ms above 0.3 after the step) such a bound excuses;
#   - the reaction time that the controller's own time above 0.3 corresponds to (interpolated on the bound's
#     curve), its median and quartiles: how late the controller releases, in effect;
#   - per reaction time, the landings where a controller that late must skid (or lock: its bound reaches 0.95)
#     at a step where spec 11 calls a skid (a lock) avoidable, beside the controller's own landings with an
#     avoidable skid (lock), and how many of those are among the ones forced on a release 2 ms late.
# Usage: scripts/study_reaction_bound.sh ROBUSTNESS_DIR [OUT_DIR] [THREADS]
#   ROBUSTNESS_DIR: the --out of `lgsim robustness ... --protection off` (or both); OUT_DIR default
#   ROBUSTNESS_DIR/reaction_study; THREADS default 2. Needs build/lgsim and python3.
set -euo pipefail
in_dir=$(realpath -m "${1:?usage: scripts/study_reaction_bound.sh ROBUSTNESS_DIR [OUT_DIR] [THREADS]}")
out=$(realpath -m "${2:-$in_dir/reaction_study}")
threads=${3:-2}
cd "$(dirname "$0")/.."
csv="$in_dir/robustness.csv"
[[ -f "$csv" ]] || { echo "study_reaction_bound: $csv: no such file (run lgsim robustness first)" >&2; exit 2; }
[[ -x build/lgsim ]] || { echo "study_reaction_bound: build/lgsim not built (bash scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out/runs"

# One line per mixed-runway landing with the protection off: "<controller>_<index>\t<command>".
CSV="$csv" python3 - > "$out/commands.tsv" <<'PY'
import csv, os
for r in csv.DictReader(open(os.environ["CSV"])):
    if r["runway"] == "mixed" and r["protection"] == "off" and r["command"].startswith("lgsim run "):
        print(f'{r["controller"]}_{r["index"]}\t{r["command"]}')
PY
[[ -s "$out/commands.tsv" ]] || { echo "study_reaction_bound: $csv has no mixed-runway row with the protection off" >&2; exit 2; }

run_one() {  # $1: the line of commands.tsv to run ("<tag>\t<command>", the command starting "lgsim run")
  local line tag cmd
  line=$(sed -n "${1}p" "$out/commands.tsv")
  tag=${line%%$'\t'*}
  cmd=${line#*$'\t'}
  # A rerun of the study reuses the runs already done (lgsim writes summary.json only for a finished run); delete
  # OUT_DIR/runs after rebuilding lgsim.
  [[ -f "$out/runs/$tag/summary.json" ]] && return 0
  # The command as the robustness run recorded it (its quoting included), with this build's lgsim.
  if ! eval "build/${cmd} --out $(printf %q "$out/runs/$tag")" > "$out/runs/$tag.log" 2>&1; then
    echo "study_reaction_bound: $tag failed (see $out/runs/$tag.log)" >&2
    touch "$out/runs/$tag.failed"
  fi
}
export -f run_one
export out
rm -f "$out"/runs/*.failed
seq 1 "$(wc -l < "$out/commands.tsv")" | xargs -P "$threads" -I{} bash -c 'run_one {}'
failed=$(find "$out/runs" -name '*.failed' | wc -l)
if (( failed > 0 )); then
  echo "study_reaction_bound: $failed of $(wc -l < "$out/commands.tsv") landings failed; no report written" >&2
  rm -f "$out/reaction_study.md"
  exit 1
fi

rm -f "$out/reaction_study.md"
OUT="$out" CSV="$csv" python3 - > "$out/reaction_study.md.tmp" <<'PY'
import csv, json, os, glob
out = os.environ["OUT"]
landings = {}  # every landing of the Monte Carlo with the protection off, per controller
for r in csv.DictReader(open(os.environ["CSV"])):
    if r["protection"] == "off":
        landings[r["controller"]] = landings.get(r["controller"], 0) + 1
by_controller, by_landing = {}, {}
for path in sorted(glob.glob(f"{out}/runs/*/summary.json")):
    tag = os.path.basename(os.path.dirname(path))
    controller = tag.rsplit("_", 1)[0]
    steps = json.load(open(path))["friction_steps"]
    by_controller.setdefault(controller, []).extend(steps)
    by_landing.setdefault(controller, []).append((tag.rsplit("_", 1)[1], steps))
deep = 0.05  # spec 8: a deep skid is more than 50 ms above 0.3
print("| controller | steps | skids at steps | reaction d | steps whose bound is a deep skid | skids excused | skids left |")
print("|---|---:|---:|---:|---:|---:|---:|")
summaries = []
for controller, steps in by_controller.items():
    skid = [s["run_time_above_0p3_s"] > deep for s in steps]
    curves = []
    for s in steps:
        pts = [(0.0, s["bound_time_above_0p3_s"])] + [(b["reaction_s"], b["time_above_0p3_s"]) for b in s["bound_reacting"]]
        curves.append(pts)
    if not steps:
        continue
    for i, d in enumerate([0.0] + [b["reaction_s"] for b in steps[0]["bound_reacting"]]):
        over = [c[i][1] > deep for c in curves]
        excused = sum(1 for k, o in zip(skid, over) if k and o)
        print(f"| {controller} | {len(steps)} | {sum(skid)} | {d*1e3:.0f} ms | {sum(over)} | {excused} | {sum(skid) - excused} |")
    # The controller's effective reaction: where its own time above 0.3 meets the bound's curve.
    eff = []
    for s, c in zip(steps, curves):
        t = s["run_time_above_0p3_s"]
        if t <= c[0][1]:
            eff.append(0.0)
            continue
        value = None
        for (d0, t0), (d1, t1) in zip(c, c[1:]):
            if t0 < t <= t1:
                value = d0 + (d1 - d0) * (t - t0) / (t1 - t0)
                break
        eff.append(value if value is not None else float("inf"))
    finite = sorted(eff)
    q = lambda p: finite[min(len(finite) - 1, int(p * (len(finite) - 1) + 0.5))]
    fmt = lambda x: "> 20 ms" if x == float("inf") else f"{x*1e3:.1f} ms"
    summaries.append(f"- {controller}: effective reaction at the {len(steps)} steps: P25 {fmt(q(0.25))}, "
                     f"median {fmt(q(0.5))}, P75 {fmt(q(0.75))} (beyond 20 ms at {sum(1 for x in eff if x == float('inf'))})")
print()
print("\n".join(summaries))
print()
# The controller's own avoidable events, per landing (robustness.csv): (controller, index) -> layout.
own = {"deep_skids_avoidable": {}, "wheel_locks_avoidable": {}}
for r in csv.DictReader(open(os.environ["CSV"])):
    if r["protection"] != "off":
        continue
    for key in own:
        if r[key] not in ("", "n/a") and int(r[key]) > 0:
            own[key][(r["controller"], r["index"])] = r["runway"]

def report(event, key, forced):
    """Per reaction time d, the landings with a step where forced(step, i) holds (i: d's index), beside the
    controller's own avoidable events of kind `key`, and how many of those lie in the landings forced at 2 ms."""
    for controller, per_landing in by_landing.items():
        first = next((steps[0] for _, steps in per_landing if steps), None)
        if first is None:
            continue
        n_landings = landings.get(controller, 1)
        cells, forced_2ms = [], set()
        for i, d in enumerate(b["reaction_s"] for b in first["bound_reacting"]):
            hit = {index for index, steps in per_landing if any(forced(s, i) for s in steps)}
            if i == 0:
                forced_2ms = hit
            cells.append(f"d = {d*1e3:.0f} ms: {len(hit)} ({len(hit) / n_landings:.3f})")
        mine = {index: runway for (c, index), runway in own[key].items() if c == controller}
        mixed = sum(1 for runway in mine.values() if runway == "mixed")
        among = sum(1 for index in mine if index in forced_2ms)
        print(f"- {controller} ({landings.get(controller, 0)} landings): " + ", ".join(cells) +
              f"; its own landings with an avoidable {event}: {len(mine)} ({len(mine) / n_landings:.3f}), {mixed} on the"
              f" mixed runway, {among} of them among the {len(forced_2ms)} where a release 2 ms late must {event}")

print("Landings (of all the Monte Carlo's, protection off) with a step where a controller that releases d late must skid")
print("although spec 11's classification (d = 0) calls a deep skid there avoidable:")
report("skid", "deep_skids_avoidable",
       lambda s, i: s["bound_reacting"][i]["time_above_0p3_s"] > deep >= s["bound_time_above_0p3_s"])
print()
# The same for locks: spec 11 excuses a lock at a step whose bound reaches 0.95 (the wheel's lock threshold).
locked = 0.95
print("Landings with a step where a controller that releases d late must lock (its bound reaches 0.95) although")
print("spec 11's classification (d = 0) calls a lock there avoidable:")
report("lock", "wheel_locks_avoidable", lambda s, i: s["bound_reacting"][i]["peak_slip"] >= locked > s["bound_peak_slip"])
PY
mv "$out/reaction_study.md.tmp" "$out/reaction_study.md"
cat "$out/reaction_study.md"
echo "study_reaction_bound: $out/reaction_study.md"
