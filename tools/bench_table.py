#!/usr/bin/python3
"""Markdown tables of a `jist bench` output (records.json): per setup, the first planner's
success rate and median time to the first solution, and per other planner its success rate
and the first planner's cost relative to it, at chosen checkpoints.

  tools/bench_table.py OUT/records.json [--at 1,5]

Cost ratio: mean over the trials both planners solved by that checkpoint of
cost(first planner) / cost(other); below 1 means the first planner's paths are cheaper.
"""
import argparse
import json
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("records")
    ap.add_argument("--at", default="1,5", help="checkpoints to report (values of the suite's checkpoints)")
    args = ap.parse_args()
    with open(args.records) as f:
        data = json.load(f)
    suite = data["suite"]
    checkpoints = suite["checkpoints"]
    at = [float(x) for x in args.at.split(",")]
    for a in at:
        if a not in checkpoints:
            sys.exit(f"--at {a}: not a checkpoint of this run (checkpoints: {checkpoints})")
    index = [checkpoints.index(a) for a in at]
    planners = suite["planners"]
    first = planners[0]
    by = {}
    setups = []
    for r in data["records"]:
        if r["setup"] not in setups:
            setups.append(r["setup"])
        by.setdefault((r["setup"], r["planner"]), {})[r["trial"]] = r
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
