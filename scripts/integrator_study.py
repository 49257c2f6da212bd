#!/usr/bin/env python3
"""Integrator study for the multibody model (bench/INTEGRATORS.md).

Runs lgsim for each integrator x accuracy (and fixed-step variants) on dry and paper_mixed_runway with
the oracle and adrc controllers, and compares stop distance and peak slip with a tight-accuracy
reference (rk_merson at 1e-9). Wall time is the summary's wall_time_s (the run only, not the output
files), the median of --reps runs.
Usage: scripts/integrator_study.py [--lgsim build/lgsim] [--reps 3] [--out /tmp/integrator_study]
"""
import argparse, json, os, statistics, subprocess, sys

CASES = [("dry", "oracle"), ("dry", "adrc"), ("paper_mixed_runway", "oracle"), ("paper_mixed_runway", "adrc")]
REF = {"integrator": "rk_merson", "accuracy": 1e-9}


def run(lgsim, root, out, scenario, controller, opts, reps):
    tag = "_".join(f"{k}{v}" for k, v in sorted(opts.items()))
    d = os.path.join(out, f"{scenario}_{controller}_{tag}")
    sets = ["model=multibody", f"controller.type={controller}"] + [f"multibody.{k}={v}" for k, v in opts.items()]
    walls = []
    for _ in range(reps):
        cmd = [lgsim, "run", os.path.join(root, "scenarios", scenario + ".yaml"), "--out", d]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            return {"failed": (p.stderr or p.stdout).strip().splitlines()[-1][:80]}
        j = json.load(open(os.path.join(d, "summary.json")))
        walls.append(j["wall_time_s"])
    j["wall_median_s"] = statistics.median(walls)
    return j


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lgsim", default="build/lgsim")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--out", default="/tmp/integrator_study")
    ap.add_argument("--integrators", default="explicit_euler,rk2,rk3,rk_merson,rk_feldberg,semi_explicit_euler2,verlet,cpodes")
    ap.add_argument("--accuracies", default="1e-2,1e-3,1e-4,1e-5,1e-6")
    ap.add_argument("--fixed", default="rk2,rk3,rk_merson", help="integrators also run at a fixed 1 ms step")
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ref = {c: run(a.lgsim, root, a.out, c[0], c[1], REF, 1) for c in CASES}
    configs = [{"integrator": i, "accuracy": float(x)} for i in a.integrators.split(",") for x in a.accuracies.split(",")]
    configs += [{"integrator": i, "fixed_step_s": 0.001} for i in a.fixed.split(",") if i]
    rows = []
    for cfg in configs:
        row = {"cfg": cfg}
        for c in CASES:
            r = run(a.lgsim, root, a.out, c[0], c[1], cfg, a.reps)
            if "failed" in r:
                row[c] = r
                continue
            row[c] = {
                "wall": r["wall_median_s"], "steps": r["steps"], "evals": r.get("eom_evaluations", 0),
                "rtf": r["sim_time_s"] / r["wall_median_s"],
                "dS": 100 * (r["stop_distance_m"] - ref[c]["stop_distance_m"]) / ref[c]["stop_distance_m"],
                "dslip": r["peak_slip"] - ref[c]["peak_slip"],
                "dload": 100 * (r["main_load_peak_N"] - ref[c]["main_load_peak_N"]) / ref[c]["main_load_peak_N"],
            }
        rows.append(row)
        print(json.dumps({"cfg": cfg, **{f"{c[0]}/{c[1]}": row[c] for c in CASES}}), flush=True)
    print("REF", json.dumps({f"{c[0]}/{c[1]}": {k: ref[c][k] for k in ("stop_distance_m", "peak_slip", "main_load_peak_N", "steps", "wall_time_s")} for c in CASES}))


if __name__ == "__main__":
    sys.exit(main())
