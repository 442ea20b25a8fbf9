#!/usr/bin/python3
"""Draws an atlas (docs/atlas.md): the area of each stack against z (DIR/area.png) and the region
outlines of every done slice stacked at their z in 3-D (DIR/stacks.png), one colour per stack.
Each figure is written to a temporary beside it and renamed.

usage: plot_atlas.py DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp%d.png" % os.getpid())
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    try:
        with open(os.path.join(d, "index.json")) as f:
            index = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_atlas.py: error: {d}/index.json: {e}")
    rows = {r["slice"]: r for r in index["slices"]}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, st in enumerate(index["stacks"]):
        pts = [(z, a) for z, a in zip(st["z"], st["union_area"]) if a is not None]
        if pts:
            vol = st["volume"]
            label = st["stack"] + (f", volume {vol:.2f} m$^3$ (not certified)" if vol is not None else "")
            ax.plot(*zip(*pts), "o-", color=colours[k % len(colours)], label=label)
    ax.set_xlabel("z [m]")
    ax.set_ylabel("union area [m$^2$]")
    ax.set_title("workspace area against z")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, os.path.join(d, "area.png"))

    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    for k, st in enumerate(index["stacks"]):
        for i in st["slices"]:
            r = rows[i]
            if r["status"] != "done":
                continue
            with open(os.path.join(d, r["files"]["report"])) as f:
                rep = json.load(f)
            for g in rep["regions"]:
                for loop in [g["polygon"]] + g["holes"]:
                    if len(loop) > 1:
                        xs = [p[0] for p in loop] + [loop[0][0]]
                        ys = [p[1] for p in loop] + [loop[0][1]]
                        ax.plot(xs, ys, [r["z"]] * len(xs), color=colours[k % len(colours)], lw=0.8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title("stacked borders (region outlines)")
    fig.tight_layout()
    save(fig, os.path.join(d, "stacks.png"))


if __name__ == "__main__":
    main()
