#!/usr/bin/python3
"""Figures 7-9 of the paper (section IV, more than 6 cables) from catena workspace reports.

  plot_redundant.py fig7 report.json out.png [--title T]      the border: outer (and mixed) arcs bold, interior thin
  plot_redundant.py fig8 report.json out.png --zoom x,y,r      the same around (x, y), half-width r
  plot_redundant.py fig9 sagging.json ideal.json out.png       outer borders of both models
  plot_redundant.py margin map.json out.png [--zoom x,y,r]     a tension-margin map (catena figures,
                    for a slice whose workspace is empty): colour map, the T level, the smallest margin
  plot_redundant.py margin-ideal map.json out.png              sagging and ideal margin maps side by side
  --also svg,pdf: the figure in these formats too, beside out.png. The border figures fit their view to
  the workspace (python/catena/figures.py), the anchors in an overview beside it; the margin maps show
  their grid, the anchors as arrows at its edge.
"""
import argparse
import json
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
# python/catena/figures.py of this repository: plain matplotlib, no compiled package needed.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "catena"))
import figures as fg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402


FORMATS = []  # --also: other formats beside the output's


def load(path):
    with open(path) as f:
        return json.load(f)


def draw(ax, rep, colour_outer="black", colour_interior="tab:blue", label=None, regions=True, interior=True):
    if regions:
        for k, r in enumerate(rep.get("regions", [])):
            ax.add_patch(Polygon(r["polygon"], closed=True, facecolor="0.88", edgecolor="none", zorder=0,
                                 label="workspace (regions)" if k == 0 and label is None else None))
    first, first_interior = True, True
    for a in rep["arcs"]:
        xs = [v["x"] for v in a["vertices"]]
        ys = [v["y"] for v in a["vertices"]]
        role = a.get("border", "")
        if role in ("outer", "mixed"):
            ax.plot(xs, ys, "-", color=colour_outer, lw=1.8, zorder=3,
                    label=(label or "outer border (outer, mixed arcs)") if first else None)
            first = False
        elif interior:
            ax.plot(xs, ys, "-", color=colour_interior, lw=0.6, zorder=2,
                    label="interior arcs" if first_interior and label is None else None)
            first_interior = False
    ep = rep.get("end_points", []) if interior else []  # most end-points lie on interior arcs
    if ep:
        ax.plot([e["x"] for e in ep], [e["y"] for e in ep], ".", color="tab:red", ms=3, zorder=4,
                label="end-points" if label is None else None)


def finish(ax, rep, title, out, over=None, legend_ax=None, view=None, reps=None):
    """The view fitted to the workspace (or view), the anchors in the overview, the legend
    beside, and the figure saved (with --also)."""
    ax.plot(rep["slice"]["start"][0], rep["slice"]["start"][1], "g+", ms=10, label="start pose")
    fg.set_view(ax, view or fg.workspace_bounds(reps or [rep]))
    if over is not None:
        fg.draw_overview(over, reps or [rep], fg.ax_view(ax))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)
    handles, names = ax.get_legend_handles_labels()
    if legend_ax is not None and handles:
        legend_ax.legend(handles, names, loc="upper left", fontsize=7, frameon=False)
    ax.set_title(wrapped(title), fontsize=9)
    fg.save(ax.figure, out, FORMATS)


def wrapped(title, width=90):
    # Long titles (the figures say what was proven) would run into the colour bar.
    return "\n".join(textwrap.wrap(title, width)) if title else title


def inside_window(ax, x, y):
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return x0 <= x <= x1 and y0 <= y <= y1


def margin_panel(ax, mp, key, title, zoom=None):
    import numpy as np

    z = np.array(mp[key], dtype=float)
    z[z < 0] = np.nan
    x, y, T = np.array(mp["x"]), np.array(mp["y"]), mp["T"]
    if zoom:
        zx, zy, zr = zoom
        ax.set_xlim(zx - zr, zx + zr)
        ax.set_ylim(zy - zr, zy + zr)
    cs = ax.contourf(x, y, z, levels=20, cmap="viridis")
    ax.figure.colorbar(cs, ax=ax, shrink=0.8, label=f"{key} tension margin [N]")
    finite = z[np.isfinite(z)]
    missing = int(np.isnan(z).sum())
    if missing:  # white: the map's -1 (Ipopt found no IK solution there, or the LP is infeasible)
        ax.plot([], [], "s", color="white", mec="0.5", label=f"white: not computed at {missing} of {z.size} grid points")
    if finite.size and finite.min() <= T <= finite.max():
        ax.contour(x, y, z, levels=[T], colors="red", linewidths=1.5)
        ax.plot([], [], "r-", label=f"margin = T = {T:g} N")
    else:
        ax.plot([], [], " ", label=f"no pose with margin <= T = {T:g} N")
    if key == "sagging":
        m = mp["min"]
        where = "" if inside_window(ax, m["x"], m["y"]) else ", outside this window"
        ax.plot(m["x"], m["y"], "rx", ms=8, label=f"smallest {m['margin']:.1f} N at ({m['x']:.2f}, {m['y']:.2f}){where}")
    elif finite.size:
        iy, ix = np.unravel_index(np.nanargmin(z), z.shape)
        ax.plot(x[ix], y[iy], "rx", ms=8, label=f"grid minimum {z[iy, ix]:.1f} N at ({x[ix]:.2f}, {y[iy]:.2f})")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if zoom:  # contourf and plot widen the limits to the data
        view = (zx - zr, zx + zr, zy - zr, zy + zr)
    else:  # the map's grid
        view = (float(x.min()), float(x.max()), float(y.min()), float(y.max()))
    ax.set_xlim(view[0], view[1])
    ax.set_ylim(view[2], view[3])
    an = mp.get("anchors", [])
    if an:
        fg.anchor_arrows(ax, an, view)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.1), frameon=False)  # below: off the map
    ax.set_title(wrapped(title), fontsize=8)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("figure", choices=["fig7", "fig8", "fig9", "margin", "margin-ideal"])
    p.add_argument("files", nargs="+")
    p.add_argument("--title", default="")
    p.add_argument("--zoom", default="-4,-2,1.5")
    p.add_argument("--also", default="", help="other formats beside the output's: svg,pdf")
    a = p.parse_args()
    FORMATS.extend(f for f in a.also.split(",") if f)
    if a.figure == "margin-ideal":
        mp, out = load(a.files[0]), a.files[1]
        fig, axs = plt.subplots(1, 2, figsize=(13, 5))
        margin_panel(axs[0], mp, "sagging", "sagging cables (Ipopt min-max, not certified)")
        margin_panel(axs[1], mp, "ideal", "ideal cables (LP)")
        fig.suptitle(wrapped(a.title, 140), fontsize=9)
        fg.save(fig, out, FORMATS)
        return
    if a.figure == "margin":
        fig, ax = plt.subplots(figsize=(7, 5.5))
        mp, out = load(a.files[0]), a.files[1]
        zoomed = any(v.startswith("--zoom") for v in sys.argv)  # the map is the whole slice unless asked
        margin_panel(ax, mp, "sagging", a.title, tuple(float(v) for v in a.zoom.split(",")) if zoomed else None)
        fg.save(fig, out, FORMATS)
        return
    if a.figure in ("fig7", "fig8"):
        rep, out = load(a.files[0]), a.files[1]
        view = fg.workspace_bounds([rep])
        if a.figure == "fig8":
            x, y, r = (float(v) for v in a.zoom.split(","))
            view = (x - r, x + r, y - r, y + r)
        fig, ax, over, legend_ax = fg.figure(view, side=True)
        draw(ax, rep)
        finish(ax, rep, a.title or f"{rep['robot']}: border for T = {rep['slice']['T']:g} N", out, over, legend_ax,
               view)
    else:
        sag, ideal, out = load(a.files[0]), load(a.files[1]), a.files[2]
        fig, ax, over, legend_ax = fg.figure(fg.workspace_bounds([sag, ideal]), side=True)
        draw(ax, ideal, colour_outer="tab:orange", label="ideal cables", regions=False, interior=False)
        draw(ax, sag, colour_outer="black", label="sagging cables", regions=False, interior=False)
        finish(ax, sag, a.title or f"{sag['robot']}: ideal against sagging, T = {sag['slice']['T']:g} N", out,
               over, legend_ax, reps=[sag, ideal])


if __name__ == "__main__":
    main()
