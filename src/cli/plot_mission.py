#!/usr/bin/python3
"""Pictures of one `errt explore` mission, drawn from the files it wrote.

Usage: plot_mission.py DIR

Reads DIR/coverage.csv, DIR/trajectory.csv, DIR/candidates.csv, DIR/map_topdown.csv and DIR/summary.json and
writes DIR/coverage.png (volumetric gain over time, as the paper's Fig. 7) and DIR/map.png (a top-down view of
the known map with the flown path, the last candidate paths and the selected one, as the paper's Fig. 8).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows, name):
    return [float(r[name]) for r in rows]


def plot_coverage(d, summary):
    rows = read_csv(os.path.join(d, "coverage.csv"))
    t = column(rows, "time_s")
    cov = [100.0 * c for c in column(rows, "coverage")]
    known = column(rows, "known_voxels")
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, cov, color="tab:blue", label="coverage (discoverable voxels)")
    ax.set_xlabel("mission time [s]")
    ax.set_ylabel("coverage [%]", color="tab:blue")
    ax.set_ylim(0, 102)
    ax.grid(True, alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t, known, color="tab:orange", alpha=0.7, label="known voxels")
    ax2.set_ylabel("known voxels", color="tab:orange")
    for key, style in (("time_to_90_s", ":"), ("time_to_100_s", "--")):
        v = summary.get(key)
        if v is not None:
            ax.axvline(v, color="gray", linestyle=style, linewidth=1)
            ax.text(v, 4, " %s %.0f s" % ("90 %" if "90" in key else "100 %", v), fontsize=8, color="gray")
    ax.set_title("Volumetric gain: %s, %s tuning, seed %s" % (summary.get("world", "?"), summary.get("tuning", "?"),
                                                                summary.get("seed", "?")))
    fig.tight_layout()
    fig.savefig(os.path.join(d, "coverage.png"), dpi=120)
    plt.close(fig)


def plot_map(d, summary):
    cells = read_csv(os.path.join(d, "map_topdown.csv"))
    xs = sorted({float(r["x"]) for r in cells})
    ys = sorted({float(r["y"]) for r in cells})
    res = (xs[1] - xs[0]) if len(xs) > 1 else 1.0
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: i for i, y in enumerate(ys)}
    # 0 solid everywhere in the column, 1 unknown free space, 2 known free, 3 known wall only.
    image = [[0.0 for _ in xs] for _ in ys]
    for r in cells:
        free, occ, unknown, truth = int(r["free"]), int(r["occupied"]), int(r["unknown"]), int(r["truth_free"])
        v = 0.0
        if truth > 0:
            v = 2.0 if free > 0 else 1.0
        elif occ > 0:
            v = 3.0
        image[iy[float(r["y"])]][ix[float(r["x"])]] = v
    from matplotlib.colors import ListedColormap

    cmap = ListedColormap(["#303030", "#c8c8c8", "#ffffff", "#707070"])
    fig, ax = plt.subplots(figsize=(7, 7))
    extent = (xs[0] - res / 2, xs[-1] + res / 2, ys[0] - res / 2, ys[-1] + res / 2)
    ax.imshow(image, origin="lower", extent=extent, cmap=cmap, vmin=0, vmax=3, interpolation="nearest")
    traj = read_csv(os.path.join(d, "trajectory.csv"))
    ax.plot(column(traj, "x"), column(traj, "y"), color="tab:blue", linewidth=1.0, label="flown path")
    if traj:
        ax.plot([float(traj[0]["x"])], [float(traj[0]["y"])], "o", color="tab:green", label="start")
    cand = read_csv(os.path.join(d, "candidates.csv"))
    paths = {}
    selected = None
    for r in cand:
        k = int(r["candidate"])
        paths.setdefault(k, []).append((float(r["x"]), float(r["y"])))
        if int(r["selected"]) == 1:
            selected = k
    first = True
    for k, pts in paths.items():
        if k == selected:
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color="tab:orange", linewidth=0.6, alpha=0.7,
                label="last candidate paths" if first else None)
        first = False
    if selected is not None:
        pts = paths[selected]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color="tab:red", linewidth=2.0, label="selected path")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.set_title("Known map (white free, dark walls, light grey undiscovered), coverage %.1f %%"
                 % (100.0 * summary.get("coverage_final", 0.0)))
    ax.legend(loc="upper right", fontsize=8, framealpha=0.8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "map.png"), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_mission.py DIR\n")
        return 2
    d = sys.argv[1]
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    plot_coverage(d, summary)
    plot_map(d, summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
