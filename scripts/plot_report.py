#!/usr/bin/python3
"""Draws a catena workspace report (docs/report.md) with python/catena/figures.py: border arcs
coloured by leading cable and labelled, end-points, crossings, singular curves and points, and the
regions filled per branch, in a view that fits the workspace; the projections of the A_i in an
overview beside it. Axes in metres.

usage: plot_report.py REPORT.json -o FIG.(png|svg|pdf) [--title T] [--compare OTHER.json]
       [--label-a A] [--label-b B] [--zoom xmin,xmax,ymin,ymax] [--no-regions] [--region-branch K]
       [--arcs first|all] [--no-anchors] [--paving PAVING.json] [--also svg,pdf]
       plot_report.py REPORT.json -o FIG --probes K   (Fig. 3: H_j / T^2 along x+, x-, y+, y- from
       crossing K, on the IK solution of each of its two arcs, for the leading cables of both arcs)
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
# python/catena/figures.py of this repository: plain matplotlib, no compiled package needed.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "catena"))
import figures as fg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


CABLE_COLOURS = fg.CABLE_COLOURS
arc_label = fg.arc_label


def load(path):
    try:
        return fg.as_dict(path)
    except ValueError as e:
        sys.exit(f"plot_report.py: error: {e}")


def draw_probes(rep, k, output, title=None, formats=()):
    cr = [c for c in rep["crossings"] if c["id"] == k]
    if not cr:
        sys.exit(f"plot_report.py: error: the report has no crossing {k}")
    cr = cr[0]
    arcs = {a["id"]: a for a in rep["arcs"]}
    cables = sorted({c for a in cr["arcs"] for c in arcs[a]["leading"] if c > 0})
    dirs = ["x+", "x-", "y+", "y-"]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7), sharey=True)
    for ax, d in zip(axes.flat, dirs):
        for side, arc_id in enumerate(cr["arcs"]):
            for pr in cr["probes"]:
                if pr["arc"] != arc_id or pr["direction"] != d:
                    continue
                for j in cables:
                    ax.plot(pr["s"], [h[j - 1] for h in pr["H_over_T2"]],
                            ["-", "--"][side], color=CABLE_COLOURS[(j - 1) % len(CABLE_COLOURS)],
                            label=f"H{j}/T^2, solution of arc {arc_id} ({arc_label(arcs[arc_id])}, "
                                  f"b{cr['branches'][side]}), stop: {pr['stop']}")
        ax.axhline(1.0, color="black", lw=0.6)
        ax.set_title(f"{d} from M{k} = ({cr['x']:.4f}, {cr['y']:.4f})", fontsize=9)
        ax.set_xlabel("distance from M [m]")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=6)
    axes[0][0].set_ylabel("H_j / T^2")
    axes[1][0].set_ylabel("H_j / T^2")
    s = rep["slice"]
    fig.suptitle(title or f"{rep['robot']}: H_j along the axes from the crossing M{k} "
                 f"(z = {s['z']:g} m, T = {s['T']:g} N)", fontsize=10)
    fig.tight_layout()
    fg.save(fig, output, formats)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title")
    ap.add_argument("--compare", help="a second report drawn over the first")
    ap.add_argument("--label-a", default=None)
    ap.add_argument("--label-b", default=None)
    ap.add_argument("--zoom")
    ap.add_argument("--no-regions", action="store_true")
    ap.add_argument("--region-branch", type=int)
    ap.add_argument("--arcs", choices=["first", "all"], default="all")
    ap.add_argument("--no-anchors", action="store_true")
    ap.add_argument("--probes", type=int, help="Fig. 3: the probes of crossing K")
    ap.add_argument("--also", help="other formats to save the figure in, beside -o: svg,pdf")
    ap.add_argument("--paving", help="a paving of the slice (catena pave): its cells under the arcs")
    args = ap.parse_args()

    rep = load(args.report)
    formats = [f for f in (args.also or "").split(",") if f]
    if args.probes is not None:
        draw_probes(rep, args.probes, args.output, args.title, formats)
        return
    zoom = tuple(float(v) for v in args.zoom.split(",")) if args.zoom else None
    compare = load(args.compare) if args.compare else None
    fg.plot_report(rep, args.output, title=args.title, compare=compare,
                   names=(args.label_a or "A", args.label_b or "B"), zoom=zoom, regions=not args.no_regions,
                   region_branch=args.region_branch, arcs=args.arcs, anchors=not args.no_anchors, formats=formats,
                   paving=args.paving)


if __name__ == "__main__":
    main()
