#!/usr/bin/env python3
"""Where the mixed runway's least efficient landings lose their friction (README, "The transducer's set").

Usage: scripts/study_mixed_tail.py ROBUSTNESS_DIR [N]
  ROBUSTNESS_DIR: the --out of `lgsim robustness ... --protection off` after `scripts/study_reaction_bound.sh
  ROBUSTNESS_DIR`, which reran its mixed-runway landings into ROBUSTNESS_DIR/reaction_study/runs/<controller>_<index>/
  (summary.json, timeseries.csv). N: how many of the least efficient landings form the tail (default 25).

For every rerun mixed-runway landing it integrates, over the braking samples of timeseries.csv (10 ms rows), the
friction the braked wheel did not use: (D - mu) Fz, D the peak friction of the segment under it (from the landing's
runway in its robustness.csv command), mu the friction it used and Fz its load. It splits that lost impulse by phase:
the dry segment up to the first step, 0.5 s after each step (the window where the step's skid and recovery happen),
and the rest of the wet and ice segments; each phase's loss is given as a share of the whole landing's available
impulse, integral of D Fz dt. Prints a markdown table: the tail against the other landings, per controller. The
last column, 1 - the whole loss, is about the efficiency the landing would have if the braked wheel's unused friction
were its only cost against S_ideal (the rest: the plant against S_ideal's point mass on quasi-static loads).
The split is by time (the steps' t_s in summary.json's friction_steps), the loss is friction impulse, not distance.
"""
import csv
import json
import os
import re
import statistics
import sys

WINDOW_S = 0.5


def fail(message):
    print(f"study_mixed_tail: {message}", file=sys.stderr)
    sys.exit(2)


def main():
    if len(sys.argv) not in (2, 3):
        fail("usage: scripts/study_mixed_tail.py ROBUSTNESS_DIR [N]")
    in_dir = sys.argv[1]
    try:
        tail_n = int(sys.argv[2]) if len(sys.argv) == 3 else 25
    except ValueError:
        fail(f"N: '{sys.argv[2]}' is not a whole number")
    if tail_n < 1:
        fail("N must be at least 1")
    csv_path = os.path.join(in_dir, "robustness.csv")
    runs_dir = os.path.join(in_dir, "reaction_study", "runs")
    if not os.path.isfile(csv_path):
        fail(f"{csv_path}: no such file (run lgsim robustness first)")
    if not os.path.isdir(runs_dir):
        fail(f"{runs_dir}: no such folder (run scripts/study_reaction_bound.sh {in_dir} first)")

    landings = {}  # (controller, index) -> (efficiency, [D per segment])
    with open(csv_path) as f:
        for r in csv.DictReader(f):
            if r["runway"] != "mixed" or r["protection"] != "off":
                continue
            d = [float(x) for x in re.findall(r"\bD: ([0-9.eE+-]+)", r["command"])]
            if len(d) != 3:
                fail(f"{csv_path}: row {r['controller']} {r['index']}: expected the mixed runway's three segments")
            landings[(r["controller"], r["index"])] = (float(r["braking_efficiency"]), d)

    phases = ["dry", "step 1 (0.5 s)", "wet", "step 2 (0.5 s)", "ice"]
    per_controller = {}
    for tag in sorted(os.listdir(runs_dir)):
        folder = os.path.join(runs_dir, tag)
        if not os.path.isfile(os.path.join(folder, "summary.json")):
            continue
        controller, index = tag.rsplit("_", 1)
        if (controller, index) not in landings:
            continue
        efficiency, d = landings[(controller, index)]
        steps = [s["t_s"] for s in json.load(open(os.path.join(folder, "summary.json")))["friction_steps"]]
        if not steps or len(steps) > 2:
            fail(f"{folder}: {len(steps)} friction steps; the mixed runway has one or two (a landing that stops on "
                 "the wet segment has one)")
        lost = dict.fromkeys(phases, 0.0)
        available = 0.0
        with open(os.path.join(folder, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        for prev, row in zip(rows, rows[1:]):
            t = float(row["t_s"])
            dt = t - float(prev["t_s"])
            if float(row["brake_pressure_Pa"]) <= 0.0 and float(row["slip"]) <= 0.0:
                continue  # not braking yet
            segment = sum(1 for t_step in steps if t >= t_step)  # 0 dry, 1 wet, 2 ice
            window = next((k for k, t_step in enumerate(steps) if t_step <= t < t_step + WINDOW_S), None)
            phase = phases[2 * window + 1] if window is not None else phases[2 * segment]
            fz = float(row["Fz_main_N"])
            lost[phase] += (d[segment] - float(row["mu"])) * fz * dt
            available += d[segment] * fz * dt
        if available <= 0.0:
            fail(f"{folder}: no braking samples")
        per_controller.setdefault(controller, []).append((efficiency, {p: lost[p] / available for p in phases}))

    if not per_controller:
        fail(f"{runs_dir}: no rerun mixed-runway landing with two friction steps")
    print(f"| controller | landings | efficiency (mean) | " + " | ".join(f"lost: {p}" for p in phases) +
          " | lost in all | 1 - lost in all |")
    print("|---|---|---:|" + "---:|" * (len(phases) + 2))
    for controller, items in per_controller.items():
        items.sort(key=lambda item: item[0])
        n = min(tail_n, len(items))
        for name, part in ((f"the {n} least efficient", items[:n]), (f"the other {len(items) - n}", items[n:])):
            if not part:
                continue
            shares = [statistics.mean(item[1][p] for item in part) for p in phases]
            cells = " | ".join(f"{x:.4f}" for x in shares)
            print(f"| {controller} | {name} | {statistics.mean(item[0] for item in part):.3f} | {cells} | "
                  f"{sum(shares):.4f} | {1.0 - sum(shares):.3f} |")


if __name__ == "__main__":
    main()
