#!/usr/bin/env python3
"""What sets the P5 of a `lgsim robustness` table (README, "The transducer's set").

On a runway of segments the braking efficiency S_ideal / S turns on where each stop falls: a landing that reaches
the mixed runway's ice later than its ideal, or at all when its ideal stops on the wet, finishes the roll at mu ~0.16,
so the distance ratio there falls further than the friction used. This reads robustness.csv (its rows need the
columns stop_distance_m and ideal_stop_distance_m, written since they exist) and tabulates, per controller and protection setting:
  - the P5 and P50 of the efficiency, and the runways of the landings at or below the P5;
  - the P5 on each runway layout alone;
  - the landings that stop on a later segment than their ideal ("crossed"), and how many of the tail they are;
  - the P5 of the friction efficiency (mean mu used over the peak mu under the wheel; no layout in it).
Segment boundaries are read from each row's command (its --set 'runway={segments: [...]}').
Usage: scripts/study_efficiency_tail.py ROBUSTNESS_DIR [ROBUSTNESS_DIR ...]   (markdown on stdout)
"""
import csv
import re
import sys
from collections import Counter, defaultdict


def percentile(values, q):
    """Linear interpolation between order statistics at h = (n - 1) q: the quantile lgsim's tables use."""
    v = sorted(values)
    if not v:
        return float("nan")
    h = (len(v) - 1) * q
    lo = int(h)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (h - lo) * (v[hi] - v[lo])


def segment_of(distance_m, starts):
    return sum(1 for s in starts if distance_m >= s) - 1


def fail(message):
    print(f"study_efficiency_tail: {message}", file=sys.stderr)
    sys.exit(2)


def load(d):
    path = d.rstrip("/") + "/robustness.csv"
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows or "ideal_stop_distance_m" not in rows[0]:
        fail(f"{path}: no rows with stop_distance_m and ideal_stop_distance_m (rerun lgsim robustness)")
    return rows


def main(dirs):
    if not dirs:
        fail("usage: scripts/study_efficiency_tail.py ROBUSTNESS_DIR [ROBUSTNESS_DIR ...]")
    tables = [(d, load(d)) for d in dirs]  # every input read before a line is printed
    print("| run | controller | protection | landings | P5 | P50 | runways at or below P5 | crossed onto a later "
          "segment than the ideal | of them at or below P5 | P5 per runway | P5 friction efficiency |")
    print("|---|---|---|---:|---:|---:|---|---:|---:|---|---:|")
    for d, rows in tables:
        groups = defaultdict(list)
        for r in rows:
            if r["error"] == "":
                groups[(r["controller"], r["protection"])].append(r)
        for (controller, protection), g in groups.items():
            eff = [float(r["braking_efficiency"]) if r["stopped"] == "true" else 0.0 for r in g]
            p5 = percentile(eff, 0.05)
            tail = [r for r, e in zip(g, eff) if e <= p5]
            crossed = []
            for r in g:
                starts = [float(x) for x in re.findall(r"from_m: *([0-9.eE+-]+)", r["command"])]
                if len(starts) < 2 or r["stopped"] != "true":
                    continue
                if segment_of(float(r["stop_distance_m"]), starts) > segment_of(float(r["ideal_stop_distance_m"]), starts):
                    crossed.append(r)
            crossed_ids = {r["index"] for r in crossed}
            by_runway = defaultdict(list)
            for r, e in zip(g, eff):
                by_runway[r["runway"]].append(e)
            per_runway = ", ".join(f"{k} {percentile(v, 0.05):.3f}" for k, v in sorted(by_runway.items()))
            friction = [float(r["friction_efficiency"]) for r in g if r["friction_efficiency"] != ""]
            runways = Counter(r["runway"] for r in tail)
            print(f"| {d} | {controller} | {protection} | {len(g)} | {p5:.3f} | {percentile(eff, 0.5):.3f} | "
                  + ", ".join(f"{k} {n}" for k, n in sorted(runways.items())) + f" | {len(crossed)} | "
                  f"{sum(1 for r in tail if r['index'] in crossed_ids)} of {len(tail)} | {per_runway} | "
                  f"{percentile(friction, 0.05):.3f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
