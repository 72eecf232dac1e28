#!/usr/bin/python3
"""Plots of a `jist bench` output folder (reads DIR/records.json, writes DIR/plots/*.png).

    /usr/bin/python3 tools/bench_plots.py DIR

  plots/success_rate.png   per setup, the fraction of trials solved by time t (or by
                           iteration i under an iteration cap), one line per planner
                           (the paper's Figs. 4 and 6, top)
  plots/cost.png           per setup, the mean best DISP cost at t over the trials solved
                           by then, one line per planner (Figs. 4 and 6, bottom)
  plots/time_breakdown.png per setup and planner, the mean time until the first solution
                           split into the end-effector roadmap search (A*) and the tree (Fig. 5)

`jist bench` and `jist bench-merge` run this with Debian's /usr/bin/python3 (package
python3-matplotlib). The curves are computed from every trial's improvement history, so
they are exact step functions, the same for a merged set of shards as for one run.
"""

import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover - depends on the machine
    sys.stderr.write(
        "bench_plots.py: matplotlib is missing (%s): install Debian's python3-matplotlib "
        "(tools/install-deps.sh does) and run this with /usr/bin/python3\n" % e
    )
    sys.exit(3)

# PNG files that depend only on the data (no version or date in them).
PNG_METADATA = {"Software": "jist tools/bench_plots.py"}
GRID_POINTS = 200


def load(folder):
    path = os.path.join(folder, "records.json")
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("bench_plots.py: cannot read %s: %s\n" % (path, e))
        sys.exit(2)
    if data.get("format") != "jist-bench-records/1":
        sys.stderr.write("bench_plots.py: %s: format %r, expected 'jist-bench-records/1'\n"
                         % (path, data.get("format")))
        sys.exit(2)
    return data


def first_solution(record, axis):
    """When the trial first had a solution on the axis (None: never)."""
    if not record["solved"] or not record["history"]:
        return None
    if axis == "time":
        return record["time_to_first"]
    return record["first_iteration"] + 1  # found in iteration i: there after i + 1


def best_cost_at(record, axis, t):
    best = None
    for imp in record["history"]:
        at = imp["time"] if axis == "time" else imp["iteration"] + 1
        if at <= t and (best is None or imp["cost"] < best):
            best = imp["cost"]
    return best


def grid(budget):
    return [budget * i / (GRID_POINTS - 1) for i in range(GRID_POINTS)]


def panel_layout(n):
    cols = min(n, 5)
    rows = int(math.ceil(n / float(cols)))
    return rows, cols


def axis_label(axis):
    return "planning time (s)" if axis == "time" else "planner iterations"


def curves(data):
    """{setup index: {planner index: (success list, cost list)}} on the common grid."""
    suite = data["suite"]
    axis = suite["checkpoint_axis"]
    budget = suite["time_limit"] if axis == "time" else suite["iteration_limit"]
    xs = grid(budget)
    groups = {}
    for r in data["records"]:
        groups.setdefault((r["setup_index"], r["planner_index"]), []).append(r)
    out = {}
    for (s, p), records in sorted(groups.items()):
        firsts = [first_solution(r, axis) for r in records]
        success, cost = [], []
        for x in xs:
            success.append(sum(1 for f in firsts if f is not None and f <= x) / float(len(records)))
            costs = [c for c in (best_cost_at(r, axis, x) for r in records) if c is not None]
            cost.append(sum(costs) / len(costs) if costs else float("nan"))
        out.setdefault(s, {})[p] = (success, cost)
    return xs, out


def colour(p):
    return plt.get_cmap("tab10")(p % 10)


def plot_curves(data, xs, per_setup, which, ylabel, path):
    suite = data["suite"]
    setups, planners = suite["setups"], suite["planners"]
    rows, cols = panel_layout(len(setups))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.0 * rows), squeeze=False)
    for s, setup in enumerate(setups):
        ax = axes[s // cols][s % cols]
        for p, name in enumerate(planners):
            if s not in per_setup or p not in per_setup[s]:
                continue
            ys = per_setup[s][p][which]
            ax.plot(xs, [100 * y for y in ys] if which == 0 else ys, label=name,
                    color=colour(p), linewidth=1.6)
        ax.set_title(setup["id"], fontsize=9)
        ax.set_xlabel(axis_label(suite["checkpoint_axis"]), fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        if which == 0:
            ax.set_ylim(-2, 102)
        ax.grid(True, color="0.9")
        ax.tick_params(labelsize=7)
    for k in range(len(setups), rows * cols):
        axes[k // cols][k % cols].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=max(1, len(labels)), fontsize=8,
                   frameon=False)
    fig.suptitle("%s suite, %d trials per setup and planner" % (suite["name"], suite["trials"]),
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    fig.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(fig)


def plot_breakdown(data, path):
    """Mean A* time and tree time until the first solution, over the solved trials."""
    suite = data["suite"]
    setups, planners = suite["setups"], suite["planners"]
    sums = {}
    for r in data["records"]:
        if not r["solved"] or r["time_to_first"] < 0:
            continue
        key = (r["setup_index"], r["planner_index"])
        a, t, n = sums.get(key, (0.0, 0.0, 0))
        astar = min(r["time_astar"], r["time_to_first"])
        sums[key] = (a + astar, t + max(0.0, r["time_to_first"] - astar), n + 1)
    fig, ax = plt.subplots(figsize=(max(5.0, 1.1 * len(setups) * max(1, len(planners)) / 2), 3.6))
    width = 0.8 / max(1, len(planners))
    for p, name in enumerate(planners):
        xs, astar, tree = [], [], []
        for s in range(len(setups)):
            a, t, n = sums.get((s, p), (0.0, 0.0, 0))
            xs.append(s - 0.4 + width * (p + 0.5))
            astar.append(a / n if n else 0.0)
            tree.append(t / n if n else 0.0)
        ax.bar(xs, astar, width, color=colour(p), edgecolor="black", linewidth=0.4, hatch="//",
               label="%s: A* (roadmap search)" % name)
        ax.bar(xs, tree, width, bottom=astar, color=colour(p), edgecolor="black", linewidth=0.4,
               label="%s: tree until the first solution" % name)
    ax.set_xticks(range(len(setups)))
    ax.set_xticklabels([s["id"] for s in setups], rotation=25, ha="right", fontsize=7)
    ax.set_ylabel("mean time to the first solution (s)", fontsize=8)
    ax.set_title("time to the first solution: A* vs tree (measured)", fontsize=9)
    ax.legend(fontsize=6, frameon=False)
    ax.set_axisbelow(True)
    ax.grid(True, axis="y", color="0.9")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(fig)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write(__doc__)
        return 2
    folder = argv[1]
    data = load(folder)
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    xs, per_setup = curves(data)
    plot_curves(data, xs, per_setup, 0, "success rate (%)", os.path.join(out, "success_rate.png"))
    plot_curves(data, xs, per_setup, 1, "mean best cost (DISP)", os.path.join(out, "cost.png"))
    plot_breakdown(data, os.path.join(out, "time_breakdown.png"))
    print("plots: wrote %s/{success_rate,cost,time_breakdown}.png" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
