#!/usr/bin/python3
"""Plots of a `jist bench` output folder (reads DIR/records.json, writes DIR/plots/).

    /usr/bin/python3 tools/bench_plots.py DIR

Every figure is written twice, as a PNG (300 dpi) and as a PDF (vector, TrueType text) of the
same name, sized for a paper: 7.16 in wide (a two-column text width; narrower for one or two
setups), 7 pt text. The curves are small multiples, one panel per setup in a grid of at most 5 columns,
filled column by column (the paper suite's table setups on the top row, its shelves below),
with one legend for all.

  plots/success_rate.{png,pdf}
      Per setup, the share of each planner's trials solved by time t (by iteration i under an
      iteration cap). Log axis from the run's earliest first solution, rounded down to 1, 2 or
      5 x 10^k (at least 0.1 ms; at most 1/100 of the budget), to the budget; from 1 to the cap
      for iterations. The curves are the exact step functions of every trial's improvement
      history (the paper's Figs. 4 and 6, top).
  plots/cost.{png,pdf}
      Per setup, the best DISP cost at t: the median (line) and interquartile range (band)
      over the trials that EVERY compared planner of the setup has solved by t, i.e. the same
      trials for each planner at each t (a trial joins when the last of them solves it), so a
      planner's curve does not move because its own set of solved trials changes. The compared
      planners are those that solved at least half of the setup's trials within the budget;
      the panel names the others ("not compared") and gives n, the common set at the budget.
      The curves start once the common set holds 3 trials (n, if it never does); the log axis
      starts just before the first panel's curves. Read on a log grid of 400 points
      (Figs. 4 and 6, bottom).
  plots/time_breakdown.{png,pdf}
      Per setup and planner, the mean time to the first solution over the solved trials,
      split into the end-effector roadmap search (A*, the heuristic: hatched) and the tree
      (solid), as horizontal stacked bars on a linear axis per panel, each labelled with its
      total, the A* share (planners with a roadmap search) and k/n when not all trials were
      solved (Fig. 5). A bar over 3x the next longest is cut short (white break marks). A
      trial's A* part is its roadmap-search time when that is at most its time to the first
      solution (JIST runs the A* before its tree, so a first solution of the tree comes after
      all of it), else 0 (the first solution came before the A*, from the straight-line
      sweep). One planner: a single panel, one bar per setup.

Each planner keeps its colour (colour-blind safe), line style and marker in every figure
(JIST: vermillion, solid, circles, drawn on top of the others); markers sit at a few
log-spaced points, staggered between planners, so that lines which coincide (two planners at
100%) stay distinguishable.

`jist bench` and `jist bench-merge` run this with Debian's /usr/bin/python3 (package
python3-matplotlib; no numpy needed). The figures depend on the records only (no date in the
files, no version in the PNGs), so a merged set of shards draws the same iteration-axis
plots as one run, byte for byte.
"""

import bisect
import json
import math
import os
import sys
import textwrap

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
except ImportError as e:  # pragma: no cover - depends on the machine
    sys.stderr.write(
        "bench_plots.py: matplotlib is missing (%s): install Debian's python3-matplotlib "
        "(tools/install-deps.sh does) and run this with /usr/bin/python3\n" % e
    )
    sys.exit(3)

# Files that depend only on the data (no version or date in them).
PNG_METADATA = {"Software": "jist tools/bench_plots.py"}
PDF_METADATA = {"Creator": "jist tools/bench_plots.py", "CreationDate": None}
DPI = 300
FULL_WIDTH = 7.16    # inches: a two-column paper's text width
COLUMN_WIDTH = 3.5   # inches: one column
MAX_COLUMNS = 5
MIN_TIME = 1e-4      # seconds: the log time axis starts no earlier
COST_GRID = 400      # log-spaced points the cost curves are read at
MARKERS = 6          # markers per line
COMPARED_MIN_SOLVED = 0.5  # share of a setup's trials a planner solves to be in its cost panel
BREAK_RATIO = 3      # a breakdown bar this many times the next longest is cut short
MIN_COMMON = 3       # trials the common set holds before the cost curves start (fewer if never)

STYLE = {
    "font.size": 7,
    "axes.titlesize": 6.2,
    "axes.labelsize": 7,
    "xtick.labelsize": 6,
    "ytick.labelsize": 6,
    "legend.fontsize": 7,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.5,
    "ytick.major.width": 0.5,
    "xtick.minor.width": 0.4,
    "ytick.minor.width": 0.4,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "xtick.minor.size": 1.5,
    "ytick.minor.size": 1.5,
    "xtick.major.pad": 2,
    "ytick.major.pad": 2,
    "hatch.linewidth": 0.5,
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "savefig.dpi": DPI,
}

# The paper's planners; any other gets one of the spare styles, by its index in the suite.
PLANNER_STYLES = {
    "jist": ("JIST", "#D55E00", "-", "o"),
    "chomp": ("CHOMP-HMC", "#0072B2", (0, (4.5, 1.5)), "s"),
    "ik-birrt": ("IK-BiRRT", "#009E73", (0, (4, 1.2, 1, 1.2)), "^"),
    "grasp-rrt": ("Grasp-RRT", "#CC79A7", (0, (1.2, 1.2)), "v"),
    "rrtstar": ("RRT*", "0.3", (0, (5, 1, 1, 1, 1, 1)), "D"),
}
SPARE_STYLES = [
    ("#E69F00", (0, (2.5, 1.5)), "P"),
    ("#56B4E9", (0, (6, 2)), "X"),
    ("0.55", (0, (1, 2)), "*"),
    ("#8C564B", (0, (3, 1, 1, 1)), "h"),
]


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


# --- the data


class Trial(object):
    """One record: its best cost as a step function of the axis, and its time breakdown."""

    def __init__(self, record, axis):
        self.trial = record["trial"]
        steps = []
        if record["solved"]:
            for imp in record["history"]:
                at = imp["time"] if axis == "time" else imp["iteration"] + 1  # there after i+1
                steps.append((at, imp["cost"]))
        steps.sort(key=lambda s: s[0])
        self.at, self.best = [], []
        for at, cost in steps:
            self.at.append(at)
            self.best.append(cost if not self.best else min(cost, self.best[-1]))
        self.first = self.at[0] if self.at else None  # when it first had a solution
        self.solved = self.first is not None
        first_time = record["time_to_first"]
        astar = record.get("time_astar") or 0.0
        self.has_astar = astar > 0
        if self.solved and first_time is not None and first_time >= 0:
            self.astar = astar if astar <= first_time else 0.0
            self.tree = first_time - self.astar
        else:
            self.astar = self.tree = None

    def cost_at(self, x):
        k = bisect.bisect_right(self.at, x)
        return self.best[k - 1] if k else None


class Run(object):
    def __init__(self, data):
        suite = data["suite"]
        self.suite = suite
        self.axis = suite["checkpoint_axis"]
        self.setups = suite["setups"]
        self.planners = suite["planners"]
        self.budget = float(suite["time_limit"] if self.axis == "time"
                            else suite["iteration_limit"])
        self.groups = {}
        for r in data["records"]:
            self.groups.setdefault((r["setup_index"], r["planner_index"]), []).append(
                Trial(r, self.axis))
        for trials in self.groups.values():
            trials.sort(key=lambda t: t.trial)
        # The planners with a roadmap search (their bars say its share).
        self.with_astar = set(p for (_, p), ts in self.groups.items()
                              if any(t.has_astar for t in ts))
        self.lo, self.hi = self.x_range()

    def x_range(self):
        hi = self.budget if self.budget > 0 else 1.0
        if self.axis != "time":
            return 1.0, max(hi, 10.0)
        firsts = [t.first for ts in self.groups.values() for t in ts if t.solved and t.first > 0]
        lo = floor_125(min(firsts)) if firsts else hi / 1000.0
        return min(max(lo, MIN_TIME), hi / 100.0), hi

    def trials(self, s, p):
        return self.groups.get((s, p), [])

    def present(self, s):
        """The planners with trials in setup s, in the suite's order but JIST last (on top)."""
        ps = [p for p in range(len(self.planners)) if self.trials(s, p)]
        return sorted(ps, key=lambda p: self.planners[p] == "jist")


def floor_125(x):
    """The largest 1, 2 or 5 x 10^k at most x."""
    e = math.floor(math.log10(x))
    for m in (5, 2, 1):
        if m * 10.0 ** e <= x * (1 + 1e-9):
            return m * 10.0 ** e
    return 10.0 ** e


def log_points(lo, hi, n):
    if n < 2:
        return [lo]
    r = math.log(hi / lo)
    return [lo * math.exp(r * i / (n - 1)) for i in range(n)]


def quantile(values, q):
    """Linear interpolation between the order statistics (numpy's default)."""
    pos = q * (len(values) - 1)
    k = int(math.floor(pos))
    if k + 1 >= len(values):
        return values[-1]
    return values[k] + (values[k + 1] - values[k]) * (pos - k)


def success_steps(run, trials):
    """The exact step function (xs, % solved) from run.lo to run.hi."""
    firsts = sorted(t.first for t in trials if t.solved)
    n = float(len(trials))
    xs, ys = [run.lo], [100.0 * bisect.bisect_right(firsts, run.lo) / n]
    for k, f in enumerate(firsts):
        if run.lo < f <= run.hi:
            xs.append(f)
            ys.append(100.0 * (k + 1) / n)
    xs.append(run.hi)
    ys.append(ys[-1])
    return xs, ys


def step_value(xs, ys, x):
    k = bisect.bisect_right(xs, x)
    return ys[k - 1] if k else float("nan")


class CostPanel(object):
    """Setup s's compared planners, the left-out ones and the trials' common set."""

    def __init__(self, run, s):
        self.compared, self.left_out = [], []
        for p in run.present(s):
            trials = run.trials(s, p)
            solved = sum(1 for t in trials if t.solved and t.first <= run.hi)
            (self.compared if solved >= COMPARED_MIN_SOLVED * len(trials)
             else self.left_out).append(p)
        self.by_planner = {p: dict((t.trial, t) for t in run.trials(s, p)) for p in self.compared}
        ids = sorted(set.intersection(*[set(m) for m in self.by_planner.values()])
                     if self.compared else [])
        # A trial joins the common set when the last compared planner solves it.
        self.joins = []
        for k in ids:
            ts = [self.by_planner[p][k] for p in self.compared]
            if all(t.solved for t in ts):
                self.joins.append((max(t.first for t in ts), k))
        self.joins.sort()
        self.join_at = [j for j, _ in self.joins]
        self.common = bisect.bisect_right(self.join_at, run.hi)  # at the budget
        self.total = len(ids) if ids else max([len(run.trials(s, p)) for p in run.present(s)]
                                              or [0])
        start = min(MIN_COMMON, self.common)
        self.start = self.join_at[start - 1] if start else None  # where the curves begin
        self.start_n = start

    def curves(self, xs):
        """{planner: (median, first quartile, third quartile)} at xs (NaN before the start)."""
        nan = float("nan")
        out = {}
        for p in self.compared:
            trials = self.by_planner[p]
            med, q1, q3 = [], [], []
            for x in xs:
                n = bisect.bisect_right(self.join_at, x)
                if n == 0 or n < self.start_n:
                    med.append(nan)
                    q1.append(nan)
                    q3.append(nan)
                    continue
                costs = sorted(trials[k].cost_at(x) for _, k in self.joins[:n])
                med.append(quantile(costs, 0.5))
                q1.append(quantile(costs, 0.25))
                q3.append(quantile(costs, 0.75))
            out[p] = (med, q1, q3)
        return out


# --- styles and axes


def planner_style(run, p):
    """(label, colour, line style, marker) of planner p, the same in every figure."""
    name = run.planners[p]
    if name in PLANNER_STYLES:
        return PLANNER_STYLES[name]
    spare = [q for q in run.planners if q not in PLANNER_STYLES]
    colour, ls, marker = SPARE_STYLES[spare.index(name) % len(SPARE_STYLES)]
    return name, colour, ls, marker


def is_jist(run, p):
    return run.planners[p] == "jist"


def legend_handles(run, ps):
    handles = []
    for p in ps:
        label, colour, ls, marker = planner_style(run, p)
        handles.append(Line2D([], [], color=colour, linestyle=ls, marker=marker, markersize=4,
                              markeredgecolor="white", markeredgewidth=0.4,
                              linewidth=1.8 if is_jist(run, p) else 1.2, label=label))
    return handles


def format_seconds(x, _pos=None):
    if x <= 0:
        return "0"
    if x < 0.1:
        return "%s ms" % ("%.3g" % (x * 1000.0))
    return "%s s" % ("%.3g" % x)


def seconds_formatter(longest):
    """Ticks of a linear time axis in one unit: ms below 0.1 s, else s."""
    scale, unit = (1e3, "ms") if longest < 0.1 else (1.0, "s")
    return ticker.FuncFormatter(
        lambda x, _pos: "0" if x == 0 else "%g %s" % (round(x * scale, 6), unit))


def format_iterations(x, _pos=None):
    for div, suffix in ((1e6, "M"), (1e3, "k")):
        if x >= div:
            return "%g%s" % (x / div, suffix)
    return "%g" % x


def setup_title(setup_id, fits=26, width=24):
    """The id; if longer than `fits` characters, broken after underscores into lines of at
    most `width`."""
    if len(setup_id) <= fits:
        return setup_id
    lines, line = [], ""
    for part in setup_id.split("_"):
        piece = part if not line else "_" + part
        if line and len(line) + len(piece) > width:
            lines.append(line + "_")
            line = part
        else:
            line += piece
    lines.append(line)
    return "\n".join(lines)


def grid_shape(n):
    rows = max(1, int(math.ceil(n / float(MAX_COLUMNS))))
    cols = max(1, int(math.ceil(n / float(rows))))
    return rows, cols


def legend_columns(width, count):
    return count if width > 5 or count <= 3 else int(math.ceil(count / 2.0))


def header_height(title_lines, legend_rows):
    """Inches above the panels: the title lines and the legend rows."""
    return 0.12 + 0.135 * title_lines + 0.17 * legend_rows


def wrap_title(title, width):
    """The title in lines that fit a figure `width` inches wide (at 7.5 pt)."""
    return textwrap.fill(title, int(width * 17))


def panel_grid(run, panel_height, sharey, title, legend_items, sharex=True):
    """Figure and {setup: axes}, column by column, with room for the header and labels."""
    n = max(1, len(run.setups))
    rows, cols = grid_shape(n)
    width = FULL_WIDTH if cols >= 3 else COLUMN_WIDTH if cols == 1 else 0.5 * (
        FULL_WIDTH + COLUMN_WIDTH)
    ncol = legend_columns(width, legend_items)
    title = wrap_title(title, width)
    header = header_height(title.count("\n") + 1, int(math.ceil(legend_items / float(ncol))))
    height = header + rows * panel_height + 0.3
    fig, axes = plt.subplots(rows, cols, figsize=(width, height), squeeze=False,
                             sharex=sharex, sharey=sharey)
    placed = {}
    for s in range(len(run.setups)):
        placed[s] = axes[s % rows][s // rows]
    for k in range(len(run.setups), rows * cols):
        axes[k % rows][k // rows].set_visible(False)
    for s, ax in placed.items():  # x tick labels under the lowest panel of each column
        if s % rows == rows - 1 or s == len(run.setups) - 1:
            ax.xaxis.set_tick_params(labelbottom=True)
    return fig, placed, (width, height, header, ncol, title)


def finish(fig, size, handles, xlabel, ylabel):
    width, height, header, ncol, title = size
    top = 1 - header / height
    fig.text(0.5, 0.04 / height, xlabel, ha="center", va="bottom", fontsize=7)
    if ylabel:
        fig.text(0.03 / width, 0.5 * top, ylabel, ha="left", va="center", rotation=90,
                 fontsize=7)
    left, right = 0.2 / width if ylabel else 0, 1.0
    for _ in range(3):
        fig.tight_layout(rect=(left, 0.2 / height, right, top), pad=0.3, h_pad=0.6, w_pad=0.5)
        # The layout counts the panel titles' height, not their width: keep them in the page.
        renderer = fig.canvas.get_renderer()
        x1 = max(ax.title.get_window_extent(renderer).x1 for ax in fig.axes if ax.get_visible())
        over = x1 / (fig.dpi * width) - (1 - 0.04 / width)
        if over <= 0:
            break
        right -= over
    # After the layout, which would make room for a suptitle a second time.
    fig.suptitle(title, fontsize=7.5, y=1 - 0.05 / height, va="top", linespacing=1.3)
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=ncol, frameon=False,
                   bbox_to_anchor=(0.5, top + 0.02 / height), handlelength=3.2,
                   columnspacing=1.6, borderaxespad=0.0)


def log_x(run, ax, lo=None):
    ax.set_xscale("log")
    ax.set_xlim(lo or run.lo, run.hi)
    # Labelled decades: every one, or every other when they would not fit (~0.3 in each).
    lo = lo or run.lo
    first = int(math.ceil(math.log10(lo) - 1e-9))
    last = int(math.floor(math.log10(run.hi) + 1e-9))
    cols = ax.get_subplotspec().get_gridspec().ncols
    fit = max(2, int(ax.figure.get_figwidth() / cols / 0.3))  # labels that fit in a panel
    stride = 1
    while (last - first) // stride + 1 > fit:
        stride += 1
    top = last - (last - first) % stride if run.axis == "time" else first
    majors = [10.0 ** k for k in range(first, last + 1) if (k - top) % stride == 0]
    if len(majors) < 2:  # a short axis: 1, 2 and 5 x 10^k
        majors = [m * 10.0 ** k for k in range(first - 1, last + 1) for m in (1, 2, 5)
                  if lo * (1 - 1e-9) <= m * 10.0 ** k <= run.hi * (1 + 1e-9)]
    ax.xaxis.set_major_locator(ticker.FixedLocator(majors))
    ax.xaxis.set_minor_locator(ticker.LogLocator(base=10, subs=range(1, 10), numticks=40))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(
        format_seconds if run.axis == "time" else format_iterations))


def axis_words(run):
    if run.axis == "time":
        return "t", "planning time t (log scale)"
    return "i", "planner iterations i (log scale)"


def marker_xs(lo, hi, rank, count, n):
    """n log-spaced points from lo to hi, shifted by rank / count of the spacing."""
    span = math.log(hi / lo)
    return [lo * math.exp(span * (k + (rank + 0.5) / count) / n) for k in range(n)]


def draw_line(run, ax, p, rank, count, xs, ys, mark_ys, mark_from=None, axis_lo=None):
    _, colour, ls, marker = planner_style(run, p)
    top = is_jist(run, p)
    ax.plot(xs, ys, color=colour, linestyle=ls, linewidth=1.6 if top else 1.1,
            drawstyle="steps-post", zorder=3.5 if top else 2 + 0.1 * rank, solid_capstyle="butt")
    lo = mark_from or run.lo
    # As many markers as the line's share of the axis' decades holds (at least one).
    share = math.log(run.hi / lo) / math.log(run.hi / (axis_lo or run.lo))
    mx = marker_xs(lo, run.hi, rank, count, max(1, int(round(MARKERS * share))))
    ax.plot(mx, mark_ys(mx), linestyle="none", marker=marker, markersize=3.6 if top else 3.2,
            color=colour, markeredgecolor="white", markeredgewidth=0.4,
            zorder=4.5 if top else 4 + 0.01 * rank)


def style_axes(ax):
    ax.grid(True, which="major", color="0.88", linewidth=0.4)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


# --- the figures


def plot_success(run, path):
    sym, xlabel = axis_words(run)
    handles = legend_handles(run, all_planners(run))
    title = ("%s suite: share of the %d trials per setup and planner solved by %s"
             % (run.suite["name"], run.suite["trials"], sym))
    fig, placed, size = panel_grid(run, 1.32, True, title, len(handles))
    for s, ax in placed.items():
        ps = run.present(s)
        for rank, p in enumerate(ps):
            xs, ys = success_steps(run, run.trials(s, p))
            draw_line(run, ax, p, rank, len(ps), xs, ys,
                      lambda mx, xs=xs, ys=ys: [step_value(xs, ys, x) for x in mx])
        ax.set_title(setup_title(run.setups[s]["id"]), pad=3)
        log_x(run, ax)
        ax.set_ylim(-3, 103)
        ax.set_yticks([0, 25, 50, 75, 100])
        style_axes(ax)
        if not ps:
            ax.text(0.5, 0.5, "no trials", transform=ax.transAxes, ha="center", va="center")
    finish(fig, size, handles, xlabel, "success rate (%)")
    save(fig, path)


def plot_cost(run, path):
    sym, xlabel = axis_words(run)
    handles = legend_handles(run, all_planners(run))
    handles.append(Patch(facecolor="0.5", alpha=0.3, linewidth=0, label="interquartile range"))
    if len(all_planners(run)) > 1:
        title = ("%s suite: best path cost (DISP) at %s, median (line) and interquartile range "
                 "(band) over the trials every compared planner has solved by %s (compared: "
                 "planners solving at least half of a setup's trials; n: that common set at "
                 "the budget)" % (run.suite["name"], sym, sym))
    else:
        title = ("%s suite: best path cost (DISP) at %s, median (line) and interquartile range "
                 "(band) over the trials solved by %s (n: those solved at the budget)"
                 % (run.suite["name"], sym, sym))
    fig, placed, size = panel_grid(run, 1.42, False, title, len(handles))
    panels = dict((s, CostPanel(run, s)) for s in placed)
    # The axis starts where the first panel's curves do (they need MIN_COMMON trials).
    starts = [c.start for c in panels.values() if c.start is not None and c.start > 0]
    lo = min(max(floor_125(min(starts)), run.lo), run.hi / 10.0) if starts else run.lo
    for s, ax in placed.items():
        panel = panels[s]
        xs = log_points(lo, run.hi, COST_GRID)
        if panel.start is not None and panel.start > lo:
            bisect.insort(xs, panel.start)
        curves = panel.curves(xs)
        ps = [p for p in run.present(s) if p in curves]
        for rank, p in enumerate(ps):
            med, q1, q3 = curves[p]
            _, colour, _, _ = planner_style(run, p)
            ok = [not math.isnan(v) for v in med]
            ax.fill_between(xs, q1, q3, where=ok, step="post", color=colour, alpha=0.14,
                            linewidth=0, zorder=1.5 if is_jist(run, p) else 1)
            draw_line(run, ax, p, rank, len(ps), xs, med,
                      lambda mx, xs=xs, med=med: [step_value(xs, med, x) for x in mx],
                      mark_from=max(lo, panel.start or lo), axis_lo=lo)
        note = "n = %d of %d" % (panel.common, panel.total)
        if panel.left_out:
            note += "\nnot compared:\n" + ", ".join(planner_style(run, p)[0]
                                                    for p in panel.left_out)
        ax.set_title(setup_title(run.setups[s]["id"]), pad=3)
        text = ax.text(0.98, 0.97, note, transform=ax.transAxes, ha="right", va="top",
                       fontsize=5.2, color="0.25", linespacing=1.15, zorder=6,
                       bbox=dict(boxstyle="square,pad=0.15", facecolor="white",
                                 edgecolor="none", alpha=0.8))
        text.set_in_layout(False)
        log_x(run, ax, lo)
        finite = [v for p in ps for v in curves[p][1] + curves[p][2] if not math.isnan(v)]
        if finite:
            y0, y1 = min(finite), max(finite)
            pad = 0.06 * (y1 - y0) if y1 > y0 else 0.05 * max(abs(y1), 1.0)
            head = 0.14 if not panel.left_out else 0.3  # room for the note
            ax.set_ylim(y0 - pad, y1 + pad + head * (y1 - y0 + 2 * pad) / (1 - head))
            ax.yaxis.set_major_locator(ticker.MaxNLocator(4))
        else:
            ax.text(0.5, 0.4, "no trial solved\nby every compared planner",
                    transform=ax.transAxes, ha="center", va="center", fontsize=6, color="0.4")
            ax.set_yticks([])
        style_axes(ax)
    finish(fig, size, handles, xlabel, "best cost (DISP)")
    save(fig, path)


def breakdown(trials):
    solved = [t for t in trials if t.astar is not None]
    if not solved:
        return None
    n = float(len(solved))
    return sum(t.astar for t in solved) / n, sum(t.tree for t in solved) / n, len(solved)


def bar_label(astar, tree, solved, total, with_share):
    text = format_seconds(astar + tree)
    if with_share:
        text += ", A* %d%%" % round(100.0 * astar / (astar + tree))
    if solved < total:
        text += " (%d/%d)" % (solved, total)
    return text


def draw_bars(ax, ys, values, colours, labels, label_room):
    """Horizontal stacked bars; values are (A*, tree, ...) or None (no solution).

    A bar over BREAK_RATIO times the next longest is cut short (white break marks, its label
    still the full time), so that one slow planner does not flatten the panel. Sets the x
    range, with label_room times the bar region for the labels; returns its upper end."""
    totals = sorted([v[0] + v[1] for v in values if v], reverse=True) or [1.0]
    scale = totals[0]
    if len(totals) > 1 and totals[1] > 0 and totals[0] > BREAK_RATIO * totals[1]:
        scale = totals[1]
    cut = 1.45 * scale
    region = totals[0] if scale == totals[0] else cut
    for y, v, colour, label in zip(ys, values, colours, labels):
        if v is None:
            ax.text(0, y, " no solution", va="center", ha="left", fontsize=5.5, color="0.4")
            continue
        a, t = v[0], v[1]
        end = a + t
        if end > cut:  # cut short: both parts keep their share of the drawn length
            a, t = a * cut / end, t * cut / end
            end = cut
        ax.barh(y, a, height=0.72, color=colour, alpha=0.45, hatch="/////",
                edgecolor=colour, linewidth=0)
        ax.barh(y, t, left=a, height=0.72, color=colour, linewidth=0)
        if v[0] + v[1] > cut:
            for dx in (0.84, 0.9):
                ax.plot([dx * cut - 0.02 * cut, dx * cut + 0.02 * cut], [y + 0.42, y - 0.42],
                        color="white", linewidth=1.4, solid_capstyle="butt", zorder=3)
        ax.text(end + 0.02 * region, y, label, va="center", ha="left", fontsize=5.5)
    upper = region * (1 + label_room)
    ax.set_xlim(0, upper)
    return region


def plot_breakdown(run, path):
    title = ("%s suite: mean time to the first solution over the solved trials, split into "
             "the A* roadmap heuristic (hatched) and the tree (solid); (k/n): solved "
             "trials, when not all" % run.suite["name"])
    legend = [Patch(facecolor="0.55", alpha=0.45, hatch="/////", edgecolor="0.55",
                    linewidth=0, label="A* (roadmap heuristic)"),
              Patch(facecolor="0.55", linewidth=0, label="tree")]
    if len(run.planners) == 1:
        plot_breakdown_single(run, path, title, legend)
        return
    ps = list(range(len(run.planners)))
    # Every panel has its own time scale.
    fig, placed, size = panel_grid(run, 0.42 + 0.15 * len(ps), True, title, len(legend),
                                   sharex=False)
    width = size[0]
    columns = grid_shape(len(run.setups))[1]
    # The labels take ~0.6 in right of the bars.
    room = max(0.3, 0.62 / max(0.4, width / columns - 0.3 - 0.62))
    for s, ax in placed.items():
        values, colours, labels = [], [], []
        for p in ps:
            trials = run.trials(s, p)
            v = breakdown(trials)
            values.append(v)
            colours.append(planner_style(run, p)[1])
            labels.append(bar_label(v[0], v[1], v[2], len(trials), p in run.with_astar)
                          if v else "")
        region = draw_bars(ax, list(range(len(ps))), values, colours, labels, room)
        ax.set_ylim(len(ps) - 0.45, -0.55)
        ax.set_yticks(range(len(ps)))
        ax.set_yticklabels([planner_style(run, p)[0] for p in ps])
        ax.xaxis.set_major_locator(ticker.FixedLocator([0, floor_125(region)]))
        ax.xaxis.set_major_formatter(seconds_formatter(region * (1 + room)))
        ax.xaxis.set_tick_params(labelbottom=True)
        ax.tick_params(axis="y", length=0)
        ax.set_title(setup_title(run.setups[s]["id"]), pad=3)
        ax.grid(True, axis="x", color="0.88", linewidth=0.4)
        ax.set_axisbelow(True)
        for side in ("top", "right"):
            ax.spines[side].set_visible(False)
    finish(fig, size, legend, "mean time to the first solution (linear, per panel)", "")
    save(fig, path)


def plot_breakdown_single(run, path, title, legend):
    ys = list(range(len(run.setups)))
    width = FULL_WIDTH if len(ys) > 3 else COLUMN_WIDTH
    title = wrap_title(title, width)
    header = header_height(title.count("\n") + 1, 1)
    height = header + 0.35 + 0.16 * max(1, len(ys))
    fig, ax = plt.subplots(figsize=(width, height))
    values, labels = [], []
    for s in ys:
        trials = run.trials(s, 0)
        v = breakdown(trials)
        values.append(v)
        labels.append(bar_label(v[0], v[1], v[2], len(trials), 0 in run.with_astar)
                      if v else "")
    colour = planner_style(run, 0)[1]
    legend = [Patch(facecolor=colour, alpha=0.45, hatch="/////", edgecolor=colour,
                    linewidth=0, label=legend[0].get_label()),
              Patch(facecolor=colour, linewidth=0, label=legend[1].get_label())]
    region = draw_bars(ax, ys, values, [colour] * len(ys), labels, 0.3)
    ax.set_ylim(len(ys) - 0.45, -0.55)
    ax.set_yticks(ys)
    ax.set_yticklabels([s["id"] for s in run.setups], fontsize=6)
    ax.tick_params(axis="y", length=0)
    ax.xaxis.set_major_formatter(seconds_formatter(region * 1.3))
    ax.set_xlabel("mean time to the first solution (%s)" % planner_style(run, 0)[0])
    ax.grid(True, axis="x", color="0.88", linewidth=0.4)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    top = 1 - header / height
    fig.tight_layout(rect=(0, 0, 1, top), pad=0.3)
    fig.suptitle(title, fontsize=7.5, y=1 - 0.05 / height, va="top", linespacing=1.3)
    fig.legend(handles=legend, loc="lower center", ncol=2, frameon=False,
               bbox_to_anchor=(0.5, top + 0.02 / height), borderaxespad=0.0)
    save(fig, path)


def all_planners(run):
    """Every planner with a record, JIST first (for the legend)."""
    ps = [p for p in range(len(run.planners)) if any(
        run.trials(s, p) for s in range(len(run.setups)))]
    return sorted(ps, key=lambda p: not is_jist(run, p))


def save(fig, path):
    fig.savefig(path + ".png", dpi=DPI, metadata=PNG_METADATA)
    fig.savefig(path + ".pdf", metadata=PDF_METADATA)
    plt.close(fig)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write(__doc__)
        return 2
    folder = argv[1]
    run = Run(load(folder))
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    with plt.rc_context(STYLE):
        plot_success(run, os.path.join(out, "success_rate"))
        plot_cost(run, os.path.join(out, "cost"))
        plot_breakdown(run, os.path.join(out, "time_breakdown"))
    print("plots: wrote %s/{success_rate,cost,time_breakdown}.{png,pdf}" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
