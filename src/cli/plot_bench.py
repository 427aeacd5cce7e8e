#!/usr/bin/python3
"""Figures of an `errt bench exploration` (or `errt bench merge`) folder, drawn from the files it wrote.

Usage: plot_bench.py DIR

Reads DIR/runs.csv and DIR/coverage.csv and writes, for every world W:
  DIR/boxplots_W.png  time and distance at 90 % and 100 % coverage per planner and tuning (the paper's Figs. 5-6);
                      runs that did not reach a coverage are left out of its box and counted under the axis
  DIR/coverage_W.png  coverage over mission time per planner and tuning: mean with the min-max band over the runs
                      (a run that has ended keeps its final coverage)
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:gray"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text) if text != "" else math.nan
    except ValueError:
        return math.nan


def file_label(label):
    """The same rule as the errt command: letters, digits, '_', '-' and '.' kept, anything else '_'."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", label)


def ordered(values):
    """Distinct values in order of first appearance (runs.csv is in the sweep's order)."""
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def group_label(planner, tuning, planners):
    return tuning if len(planners) == 1 else "%s\n%s" % (planner, tuning)


def plot_boxes(d, world, runs, groups, planners):
    panels = (("time_to_90_s", "time to 90 % [s]"), ("time_to_100_s", "time to 100 % [s]"),
              ("distance_to_90_m", "distance to 90 % [m]"), ("distance_to_100_m", "distance to 100 % [m]"))
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    for ax, (key, title) in zip(axes.flat, panels):
        data, labels = [], []
        for planner, tuning in groups:
            rows = [r for r in runs if r["planner"] == planner and r["tuning"] == tuning]
            values = [number(r[key]) for r in rows]
            reached = [v for v in values if not math.isnan(v)]
            data.append(reached if reached else [math.nan])
            labels.append("%s\n(%d of %d)" % (group_label(planner, tuning, planners), len(reached), len(rows)))
        # Labels set on the axis (boxplot's labels= is deprecated from matplotlib 3.9 on).
        box = ax.boxplot(data, patch_artist=True, widths=0.5)
        ax.set_xticks(range(1, len(labels) + 1))
        ax.set_xticklabels(labels)
        for patch, colour in zip(box["boxes"], COLOURS * 4):
            patch.set_facecolor(colour)
            patch.set_alpha(0.35)
        for i, values in enumerate(data):
            finite = [v for v in values if not math.isnan(v)]
            ax.plot([i + 1] * len(finite), finite, ".", color="black", markersize=4, alpha=0.6)
        ax.set_title(title, fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
        ax.tick_params(axis="x", labelsize=8)
    fig.suptitle("Exploration of %s: %d runs per %s" % (
        world, max(len([r for r in runs if (r["planner"], r["tuning"]) == g]) for g in groups),
        "tuning" if len(planners) == 1 else "planner and tuning"))
    fig.tight_layout()
    path = os.path.join(d, "boxplots_%s.png" % file_label(world))
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def step_value(times, values, t):
    """Coverage at time t: the last sample at or before t (the first sample before the first time)."""
    lo, hi = 0, len(times)
    while lo < hi:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid + 1
        else:
            hi = mid
    return values[max(lo - 1, 0)]


def plot_coverage(d, world, runs, samples, groups, planners):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ids_here = {r["run"] for r in runs}  # this world's runs only
    end = max((s[0][-1] for i, s in samples.items() if i in ids_here and s[0]), default=1.0)
    grid = [end * i / 400.0 for i in range(401)]
    for k, (planner, tuning) in enumerate(groups):
        ids = [r["run"] for r in runs if r["planner"] == planner and r["tuning"] == tuning]
        curves = [samples[i] for i in ids if i in samples and samples[i][0]]
        if not curves:
            continue
        table = [[100.0 * step_value(t, c, g) for g in grid] for t, c in curves]
        mean = [sum(col) / len(col) for col in zip(*table)]
        lo = [min(col) for col in zip(*table)]
        hi = [max(col) for col in zip(*table)]
        colour = COLOURS[k % len(COLOURS)]
        label = group_label(planner, tuning, planners).replace("\n", " ")
        ax.fill_between(grid, lo, hi, color=colour, alpha=0.2, linewidth=0)
        ax.plot(grid, mean, color=colour, label="%s (mean of %d, min-max band)" % (label, len(curves)))
    ax.axhline(90.0, color="gray", linestyle=":", linewidth=1)
    ax.set_xlabel("mission time [s]")
    ax.set_ylabel("coverage [%]")
    ax.set_ylim(0, 102)
    ax.set_xlim(0, end)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("Coverage over time: %s" % world)
    fig.tight_layout()
    path = os.path.join(d, "coverage_%s.png" % file_label(world))
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_bench.py DIR\n")
        return 2
    d = sys.argv[1]
    runs = read_csv(os.path.join(d, "runs.csv"))
    samples = {}
    for r in read_csv(os.path.join(d, "coverage.csv")):
        t, c = samples.setdefault(r["run"], ([], []))
        t.append(number(r["time_s"]))
        c.append(number(r["coverage"]))
    planners = ordered(r["planner"] for r in runs)
    written = []
    for world in ordered(r["world"] for r in runs):
        here = [r for r in runs if r["world"] == world]
        groups = ordered((r["planner"], r["tuning"]) for r in here)
        written.append(plot_boxes(d, world, here, groups, planners))
        written.append(plot_coverage(d, world, here, samples, groups, planners))
    print("\n".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
