#!/usr/bin/python3
"""Overlay of two workspace reports: plot_compare.py A.json B.json out.png (run by catena compare)."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def arcs(path):
    with open(path) as f:
        r = json.load(f)
    return r, [([v["x"] for v in a["vertices"]], [v["y"] for v in a["vertices"]], a) for a in r["arcs"]]


def main():
    a_path, b_path, out = sys.argv[1:4]
    ra, A = arcs(a_path)
    rb, B = arcs(b_path)
    fig, ax = plt.subplots(figsize=(8, 8))
    for xs, ys, arc in A:
        ax.plot(xs, ys, "-", color="tab:blue", lw=2.0, alpha=0.6)
    for xs, ys, arc in B:
        ax.plot(xs, ys, "--", color="tab:red", lw=1.0)
    for r, c, m in ((ra, "tab:blue", "o"), (rb, "tab:red", "x")):
        ax.plot([e["x"] for e in r["end_points"]], [e["y"] for e in r["end_points"]], m, color=c, ms=6)
    ax.plot([], [], "-", color="tab:blue", label="A: " + a_path.split("/")[-1])
    ax.plot([], [], "--", color="tab:red", label="B: " + b_path.split("/")[-1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("%s, z = %g m" % (ra.get("robot", ""), ra["slice"]["z"]))
    ax.legend(loc="best")
    fig.savefig(out, dpi=120, bbox_inches="tight")


if __name__ == "__main__":
    main()
