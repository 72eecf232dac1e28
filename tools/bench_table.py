#!/usr/bin/python3
"""Markdown tables of `jist bench` outputs (records.json), for the README.

  tools/bench_table.py OUT/records.json [MORE/records.json ...] [--at 1,5,30] [--trials N]

Two tables, one row per setup:
  success: each planner's success rate at each --at checkpoint ("a / b / c"), and the first
           planner's median time to its first solution (unsolved trials count as never);
  cost:    the first planner's cost relative to each other planner at each checkpoint: the
           mean over the trials both solved by then of cost(first) / cost(other), with how
           many trials that is; below 1 means the first planner's paths are cheaper.

Several runs combine: a later file's records replace an earlier file's for the same setup and
planner (e.g. a JIST-only rerun next to the baselines). Runs may have different checkpoint
lists; each --at value must be a checkpoint of every run, and records are read at it by value.
--trials N keeps trials 0..N-1 only (to compare planners on the same seeds).
"""
import argparse
import json
import math
import statistics
import sys


def load(paths, at, trials):
    planners, setups, by = [], [], {}
    axis = None
    for path in paths:
        with open(path) as f:
            run = json.load(f)
        checkpoints = run["suite"]["checkpoints"]
        axis = axis or run["suite"].get("checkpoint_axis", "time")
        missing = [a for a in at if a not in checkpoints]
        if missing:
            sys.exit(f"{path}: --at {missing} not among its checkpoints {checkpoints}")
        index = [checkpoints.index(a) for a in at]
        replaced = set()
        for r in run["records"]:
            if trials is not None and r["trial"] >= trials:
                continue
            key = (r["setup"], r["planner"])
            if key not in replaced:
                by[key] = {}
                replaced.add(key)
            if r["setup"] not in setups:
                setups.append(r["setup"])
            if r["planner"] not in planners:
                planners.append(r["planner"])
            costs = [r["checkpoint_costs"][i] for i in index]
            first = r.get("time_to_first")
            by[key][r["trial"]] = {
                "costs": costs,
                "first": first if first is not None and first >= 0 else math.inf,
            }
    return planners, setups, by, axis


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("records", nargs="+")
    ap.add_argument("--at", default="1,5", help="checkpoints to report (values of every run's checkpoints)")
    ap.add_argument("--trials", type=int, default=None, help="keep trials 0..N-1 only")
    args = ap.parse_args()
    at = [float(x) for x in args.at.split(",")]
    planners, setups, by, axis = load(args.records, at, args.trials)
    unit = "s" if axis == "time" else " it"
    times = " / ".join(f"{a:g}{unit}" for a in at)
    first = planners[0]

    head = ["setup"] + [f"{p} @ {times}" for p in planners] + [f"{first} median first"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for s in setups:
        row = [s]
        for p in planners:
            trials = by.get((s, p), {})
            if not trials:
                row.append("-")
                continue
            rates = [sum(1 for t in trials.values() if t["costs"][i] is not None) / len(trials)
                     for i in range(len(at))]
            row.append(" / ".join(f"{100 * x:.0f}%" for x in rates) + f" (of {len(trials)})")
        firsts = [t["first"] for t in by.get((s, first), {}).values()]
        median = statistics.median(firsts) if firsts else math.inf
        row.append(f"{median * 1000:.0f} ms" if math.isfinite(median) else "never")
        print("| " + " | ".join(row) + " |")

    if len(planners) < 2:
        return  # no baseline to compare costs with
    print()
    head = ["setup"] + [f"{first} / {p} @ {times}" for p in planners[1:]]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for s in setups:
        mine = by.get((s, first), {})
        row = [s]
        for p in planners[1:]:
            theirs = by.get((s, p), {})
            cells = []
            for i in range(len(at)):
                ratios = [mine[t]["costs"][i] / theirs[t]["costs"][i] for t in mine
                          if t in theirs and mine[t]["costs"][i] is not None
                          and theirs[t]["costs"][i] is not None]
                cells.append(f"{statistics.mean(ratios):.2f} ({len(ratios)})" if ratios else "-")
            row.append(" / ".join(cells))
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
