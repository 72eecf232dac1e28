#!/usr/bin/python3
"""Markdown tables of a `jist bench` output (records.json): per setup, the first planner's
success rate and median time to the first solution, and per other planner its success rate
and the first planner's cost relative to it, at chosen checkpoints.

  tools/bench_table.py OUT/records.json [MORE/records.json ...] [--at 1,5]

Several runs with the same checkpoints and seeds combine: a later file's records replace an
earlier file's for the same setup and planner (e.g. a JIST-only rerun next to the baselines).

Cost ratio: mean over the trials both planners solved by that checkpoint of
cost(first planner) / cost(other); below 1 means the first planner's paths are cheaper.
"""
import argparse
import json
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("records", nargs="+")
    ap.add_argument("--at", default="1,5", help="checkpoints to report (values of the suite's checkpoints)")
    args = ap.parse_args()
    runs = []
    for path in args.records:
        with open(path) as f:
            runs.append(json.load(f))
    suite = runs[0]["suite"]
    checkpoints = suite["checkpoints"]
    for path, run in zip(args.records, runs):
        if run["suite"]["checkpoints"] != checkpoints:
            sys.exit(f"{path}: checkpoints {run['suite']['checkpoints']} differ from {checkpoints}")
    at = [float(x) for x in args.at.split(",")]
    for a in at:
        if a not in checkpoints:
            sys.exit(f"--at {a}: not a checkpoint of this run (checkpoints: {checkpoints})")
    index = [checkpoints.index(a) for a in at]
    planners = []
    by = {}
    setups = []
    for run in runs:
        replaced = set()
        for r in run["records"]:
            key = (r["setup"], r["planner"])
            if key not in replaced:
                by[key] = {}
                replaced.add(key)
            if r["setup"] not in setups:
                setups.append(r["setup"])
            if r["planner"] not in planners:
                planners.append(r["planner"])
            by[key][r["trial"]] = r
    first = planners[0]
    unit = "s" if suite.get("checkpoint_axis", "time") == "time" else " it"
    head = ["setup"] + [f"{first} @{a:g}{unit}" for a in at] + [f"{first} median first"]
    for p in planners[1:]:
        head += [f"{p} @{a:g}{unit}" for a in at] + [f"cost ratio @{at[-1]:g}{unit}"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for s in setups:
        mine = by.get((s, first), {})
        n = len(mine)
        row = [s]
        for i in index:
            ok = sum(1 for r in mine.values() if r["checkpoint_costs"][i] is not None)
            row.append(f"{100 * ok / n:.0f}%")
        firsts = [r["time_to_first"] for r in mine.values() if r.get("time_to_first") is not None]
        row.append(f"{statistics.median(firsts) * 1000:.0f} ms" if firsts else "-")
        for p in planners[1:]:
            theirs = by.get((s, p), {})
            for i in index:
                ok = sum(1 for r in theirs.values() if r["checkpoint_costs"][i] is not None)
                row.append(f"{100 * ok / max(1, len(theirs)):.0f}%")
            i = index[-1]
            ratios = [mine[t]["checkpoint_costs"][i] / theirs[t]["checkpoint_costs"][i]
                      for t in mine if t in theirs
                      and mine[t]["checkpoint_costs"][i] is not None
                      and theirs[t]["checkpoint_costs"][i] is not None]
            row.append(f"{statistics.mean(ratios):.2f} ({len(ratios)})" if ratios else "-")
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
