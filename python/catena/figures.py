"""Figures of catena workspace reports, with matplotlib.

The view fits the workspace (the arcs, regions and points of the reports, with a margin), not the
anchor frame: the projections of the anchors A_i, metres away, are drawn in an overview beside it
(the frame, the workspace's outline and the rectangle of the view). Arc labels are placed where
they overlap neither each other nor the frame; the legend sits beside the view.

This module needs only numpy and matplotlib and reads reports as the dicts of their JSON form
(docs/report.md), so that the scripts of the repository (scripts/plot_report.py, ...) use it
without the compiled package. catena.plot(report) calls plot_report.

    plot_report(report, output=None, *, title=None, compare=None, names=None, zoom=None,
                regions=True, region_branch=None, arcs="all", anchors=True, formats=())
"""
import json
import math
import os

CABLE_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                 "#7f7f7f", "#bcbd22", "#17becf"]
REGION_COLOURS = ["#999999", "#6baed6", "#fd8d3c", "#74c476", "#9e9ac8", "#fdd0a2"]
STYLE = {"tension": "-", "slack": "-.", "length": "--", "altitude": ":", "singular": "-"}
SCHEMA = "catena-workspace-report/1"


def as_dict(report):
    """A report as the dict of its JSON form: a dict, a catena.Report, or a file path."""
    if isinstance(report, dict):
        return report
    if hasattr(report, "to_json"):
        return json.loads(report.to_json())
    with open(report) as f:
        rep = json.load(f)
    if rep.get("schema") != SCHEMA:
        raise ValueError(f"{report} is not a catena workspace report")
    return rep


def arc_label(arc):
    if arc["kind"] == "singular":
        return "S"
    prefix = {"tension": "S", "slack": "Z", "length": "L", "altitude": "h"}.get(arc["kind"], "?")
    return prefix + "".join(str(c) for c in arc["leading"])


def _points(rep):
    """Every point that belongs to the workspace's picture: vertices, polygons, end-points..."""
    for a in rep.get("arcs", []):
        for v in a["vertices"]:
            yield v["x"], v["y"]
    for r in rep.get("regions", []):
        for p in r["polygon"]:
            yield p[0], p[1]
    for key in ("end_points", "crossings", "singular_points"):
        for p in rep.get(key, []):
            yield p["x"], p["y"]


def workspace_bounds(reps, margin=0.06):
    """(x0, x1, y0, y1): the box of the workspace of every report, widened by margin of its size.
    With nothing traced, the box of the start poses (1 m around them)."""
    pts = [p for rep in reps for p in _points(rep)]
    if not pts:
        pts = [tuple(rep["slice"]["start"]) for rep in reps]
        x0, x1 = min(p[0] for p in pts) - 1.0, max(p[0] for p in pts) + 1.0
        y0, y1 = min(p[1] for p in pts) - 1.0, max(p[1] for p in pts) + 1.0
        return x0, x1, y0, y1
    x0, x1 = min(p[0] for p in pts), max(p[0] for p in pts)
    y0, y1 = min(p[1] for p in pts), max(p[1] for p in pts)
    m = margin * max(x1 - x0, y1 - y0, 1e-3)
    return x0 - m, x1 + m, y0 - m, y1 + m


def set_view(ax, view):
    """Equal scales, the view's box centred in the axes (the longer side fills it)."""
    x0, x1, y0, y1 = view
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)


def figure(view, side=True, size=7.5):
    """A figure whose main axes have the view's shape (its longer side `size` inches, the other
    at least 40 % of it), so that the workspace fills them, and when side, a column beside them
    for the overview of the anchors and the legend. Returns (figure, axes, overview, legend)."""
    import matplotlib.pyplot as plt

    x0, x1, y0, y1 = view
    aspect = (y1 - y0) / max(x1 - x0, 1e-12)  # height / width
    w, h = (size, max(size * aspect, 0.4 * size)) if aspect <= 1.0 else (max(size / aspect, 0.4 * size), size)
    left, bottom, top, gap, column = 0.9, 0.7, 0.5, 0.6, 3.0
    if not side:
        fig = plt.figure(figsize=(left + w + 0.3, bottom + h + top))
        return fig, fig.add_axes([left / (left + w + 0.3), bottom / (bottom + h + top), w / (left + w + 0.3),
                                  h / (bottom + h + top)]), None, None
    W = left + w + gap + column + 0.2
    H = bottom + max(h, column + 2.0) + top
    fig = plt.figure(figsize=(W, H))

    def box(x, y, bw, bh):  # inches from the bottom left corner to figure fractions
        return [x / W, y / H, bw / W, bh / H]

    ax = fig.add_axes(box(left, H - top - h, w, h))
    over = fig.add_axes(box(left + w + gap, H - top - column, column, column))
    legend = fig.add_axes(box(left + w + gap, bottom, column, H - top - column - bottom - 0.4))
    legend.axis("off")
    return fig, ax, over, legend


def anchor_groups(anchors, share=0.04):
    """The anchors in groups of those closer than `share` of the frame's size (COGIRO's come in
    pairs a few centimetres apart), so that each group gets one label ("A3,4"): [[indices]]."""
    xs = [a[0] for a in anchors]
    ys = [a[1] for a in anchors]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
    groups = []
    for i, a in enumerate(anchors):
        for g in groups:
            if math.hypot(a[0] - anchors[g[0]][0], a[1] - anchors[g[0]][1]) < share * span:
                g.append(i)
                break
        else:
            groups.append([i])
    return groups


def group_name(g):
    return "A" + ",".join(str(i + 1) for i in g)


def draw_overview(ax, reps, view, colours=None):
    """The anchors' projections, each report's arcs (thin) and the main view's rectangle."""
    from matplotlib.patches import Rectangle

    anchors = reps[0].get("anchors", [])
    if anchors:
        ax.plot([a[0] for a in anchors], [a[1] for a in anchors], "s", color="black", ms=4)
        xs = [a[0] for a in anchors]
        ys = [a[1] for a in anchors]
        cx, cy = sum(xs) / len(xs), sum(ys) / len(ys)
        # The name of each group on its far side from the frame's centre: off the frame.
        groups = anchor_groups(anchors)
        for g in groups:
            gx = sum(anchors[i][0] for i in g) / len(g)
            gy = sum(anchors[i][1] for i in g) / len(g)
            dx, dy = gx - cx, gy - cy
            n = math.hypot(dx, dy) or 1.0
            ax.annotate(group_name(g), (gx, gy), xytext=(7 * dx / n, 7 * dy / n),
                        textcoords="offset points", fontsize=6, ha="left" if dx >= 0 else "right",
                        va="bottom" if dy >= 0 else "top")
    for k, rep in enumerate(reps):
        c = (colours or ["#1f77b4", "#d62728"])[k % 2]
        for a in rep.get("arcs", []):
            ax.plot([v["x"] for v in a["vertices"]], [v["y"] for v in a["vertices"]], "-", color=c, lw=0.5)
    x0, x1, y0, y1 = view
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black", ls="--", lw=0.8))
    pts = [(a[0], a[1]) for a in anchors] + [(x0, y0), (x1, y1)]
    bx0, bx1 = min(p[0] for p in pts), max(p[0] for p in pts)
    by0, by1 = min(p[1] for p in pts), max(p[1] for p in pts)
    m = 0.15 * max(bx1 - bx0, by1 - by0, 1e-3)
    set_view(ax, (bx0 - m, bx1 + m, by0 - m, by1 + m))
    ax.set_title("anchors A_i (projected); dashed: the view", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.grid(True, lw=0.2)


def anchor_arrows(ax, anchors, view, fontsize=7):
    """Each anchor (or group of close anchors) outside the view as an arrow at the frame's edge,
    pointing to it, with its name and distance: for figures without room for an overview."""
    x0, x1, y0, y1 = view
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    hx, hy = 0.5 * (x1 - x0), 0.5 * (y1 - y0)
    for g in anchor_groups(anchors):
        ax_, ay_ = (sum(anchors[i][k] for i in g) / len(g) for k in (0, 1))
        dx, dy = ax_ - cx, ay_ - cy
        if abs(dx) <= hx and abs(dy) <= hy:
            ax.plot([anchors[i][0] for i in g], [anchors[i][1] for i in g], "k^", ms=5)
            continue
        t = min(hx / abs(dx) if dx else math.inf, hy / abs(dy) if dy else math.inf)
        ex, ey = cx + t * dx, cy + t * dy  # where the line to the anchor leaves the view
        back = 0.08 * min(hx, hy) / math.hypot(dx * t, dy * t)
        sx, sy = ex - back * t * dx, ey - back * t * dy
        ax.annotate("", xy=(ex, ey), xytext=(sx, sy), arrowprops=dict(arrowstyle="->", color="black", lw=0.9))
        n = math.hypot(dx, dy)
        ax.annotate(f"{group_name(g)} ({math.hypot(ax_ - ex, ay_ - ey):.1f} m)", (sx, sy), fontsize=fontsize,
                    ha="center", va="center", xytext=(-14 * dx / n, -9 * dy / n), textcoords="offset points",
                    bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.8))


class Labels:
    """Labels placed greedily where they overlap no label placed before, inside the axes.

    add(text, candidates, colour) queues a label with its candidate anchor points (data
    coordinates, best first); place(ax) puts each at the first candidate and offset that fits,
    and leaves out a label that fits nowhere (its curve is still named in the legend)."""

    OFFSETS = ((4, 4), (4, -11), (-4, 4), (-4, -11), (8, 12), (8, -19), (-8, 12), (-8, -19))

    def __init__(self):
        self.queue = []

    def add(self, text, candidates, colour, fontsize=7):
        self.queue.append((text, list(candidates), colour, fontsize))

    def place(self, ax, keep_clear=()):
        fig = ax.figure
        renderer = fig.canvas.get_renderer()
        frame = ax.get_window_extent(renderer)
        taken = [b for b in keep_clear]
        placed = 0
        for text, candidates, colour, fontsize in self.queue:
            done = False
            for x, y in candidates:
                for dx, dy in self.OFFSETS:
                    t = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=fontsize,
                                    color=colour, ha="left" if dx > 0 else "right",
                                    bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.7))
                    bb = t.get_window_extent(renderer)
                    inside = frame.x0 <= bb.x0 and bb.x1 <= frame.x1 and frame.y0 <= bb.y0 and bb.y1 <= frame.y1
                    if inside and not any(bb.overlaps(o) for o in taken):
                        taken.append(bb.expanded(1.05, 1.1))
                        done = True
                        break
                    t.remove()
                if done:
                    break
            placed += done
        return placed


def _candidates(xs, ys, view):
    """Points along a polyline to hang its label on: the middle first, then further out."""
    n = len(xs)
    x0, x1, y0, y1 = view
    out = []
    for f in (0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9, 0.05, 0.95):
        k = min(n - 1, int(f * (n - 1) + 0.5))
        if x0 <= xs[k] <= x1 and y0 <= ys[k] <= y1:
            out.append((xs[k], ys[k]))
    return out


def draw_report(ax, rep, view, labels=None, regions=True, region_branch=None, arcs="all", alpha=1.0, colour=None,
                name=None, points=True):
    """Regions filled per sheet, arcs coloured by leading cable (labelled through `labels`),
    end-points, crossings and singular points."""
    from matplotlib.patches import Polygon

    if regions:
        seen = set()
        for reg in rep.get("regions", []):
            if region_branch is not None and reg["branch"] != region_branch:
                continue
            c = colour or REGION_COLOURS[reg["branch"] % len(REGION_COLOURS)]
            lab = None
            if colour is not None and not seen:  # one colour per report: one legend entry
                lab = (name + ": " if name else "") + "regions"
            elif colour is None and reg["branch"] not in seen:
                lab = (name + ": " if name else "") + f"region, sheet {reg['branch']}"
            seen.add(reg["branch"])
            ax.add_patch(Polygon(reg["polygon"], closed=True, facecolor=c, alpha=0.25 * alpha, edgecolor="none",
                                 label=lab))
            for hole in reg.get("holes", []):
                ax.add_patch(Polygon(hole, closed=True, facecolor="white", edgecolor="none"))
    named = set()
    singular_named = False
    for arc in rep.get("arcs", []):
        if arcs == "first" and not arc["start"].startswith("extremal"):
            continue
        xs = [v["x"] for v in arc["vertices"]]
        ys = [v["y"] for v in arc["vertices"]]
        if not xs:
            continue
        if arc["kind"] == "singular":
            c, lw = "black", 1.6
        else:
            c, lw = colour or CABLE_COLOURS[(arc["leading"][0] - 1) % len(CABLE_COLOURS)], 1.4
        lab = arc_label(arc)
        legend = None
        if arc["kind"] == "singular":
            if not singular_named:
                legend = (name + ": " if name else "") + "singular curves"
            singular_named = True
        else:
            if colour is None and lab not in named:
                legend = (name + ": " if name else "") + lab
            elif colour is not None and not named:
                legend = name
            named.add(lab)
        ax.plot(xs, ys, STYLE.get(arc["kind"], "-"), color=c, lw=lw, alpha=alpha, label=legend)
        if labels is not None:
            labels.add(lab + (f" (b{arc['branch']})" if arc["branch"] else ""), _candidates(xs, ys, view), c)
    if not points:
        return
    ep = rep.get("end_points", [])
    if ep:
        ax.plot([e["x"] for e in ep], [e["y"] for e in ep], "o", ms=4, mfc="white", mec="black",
                label=("end-points" if not name else None), zorder=4)
    cr = rep.get("crossings", [])
    if cr:
        ax.plot([c["x"] for c in cr], [c["y"] for c in cr], "X", ms=8, color="red",
                label=("crossings" if not name else None), zorder=5)
        if labels is not None:
            for c in cr:
                labels.add("M%d" % c["id"], [(c["x"], c["y"])], "red", fontsize=8)
    sp = [p for p in rep.get("singular_points", []) if not p.get("on_curve")]
    if sp:
        ax.plot([p["x"] for p in sp], [p["y"] for p in sp], "*", ms=8, color="black",
                label=("singular points" if not name else None), zorder=5)


def finish(fig, ax, legend_ax, title, output, formats=()):
    """The legend beside the view (or inside it when there is no side column), the title, and
    the figure saved to output and to the same name with each suffix of formats."""
    handles, names = ax.get_legend_handles_labels()
    if legend_ax is not None:
        if handles:
            legend_ax.legend(handles, names, loc="upper left", fontsize=7, frameon=False, ncol=1 + len(handles) // 22)
    elif handles:
        ax.legend(fontsize=7, loc="best")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)
    ax.set_title(title, fontsize=10)
    if output:
        save(fig, output, formats)
    return fig


def save(fig, output, formats=()):
    fig.savefig(output, dpi=130, bbox_inches="tight")
    stem, _ = os.path.splitext(output)
    for ext in formats:
        fig.savefig(stem + "." + ext.lstrip("."), dpi=130, bbox_inches="tight")


def default_title(rep):
    s = rep["slice"]
    mode = "certified" if s["certified"] else "not certified"
    return f"{rep['robot']}: z = {s['z']:g} m, T = {s['T']:g} N ({s['model']}, {mode})"


def as_paving(paving):
    """A paving (docs/paving.md) as the dict of its JSON form: a dict or a file path."""
    if isinstance(paving, dict):
        return paving
    with open(paving) as f:
        p = json.load(f)
    if not str(p.get("schema", "")).startswith("catena-paving/"):
        raise ValueError(f"{paving} is not a catena paving")
    return p


PAVING_COLOURS = {"inside": "#b8e0b0", "outside": "#e4e4e4", "undecided": "#f4a582"}


def draw_paving(ax, paving, view):
    """The cells of a paving (docs/paving.md) under the arcs: inside, outside and undecided in three
    colours, so that a reader sees where the proof is thin. Only the cells that meet the view."""
    from matplotlib.collections import PolyCollection
    x0, x1, y0, y1 = view
    by_kind = {k: [] for k in PAVING_COLOURS}
    for c in paving["cells"]:
        a, b, c0, c1 = c["box"]
        if b < x0 or a > x1 or c1 < y0 or c0 > y1:
            continue
        by_kind[c["kind"]].append([(a, c0), (b, c0), (b, c1), (a, c1)])
    areas = paving["areas"]
    for kind, polys in by_kind.items():
        if polys:
            ax.add_collection(PolyCollection(polys, facecolors=PAVING_COLOURS[kind], edgecolors="none", zorder=0,
                                             label=f"{kind} cells ({areas[kind]:.3g} m$^2$ in all)"))


def plot_report(report, output=None, *, title=None, compare=None, names=None, zoom=None, regions=True,
                region_branch=None, arcs="all", anchors=True, formats=(), paving=None):
    """Draws a report (or two: compare=) and saves it to output (.png, .svg, .pdf; and to the
    same name with each suffix in formats). Returns the matplotlib figure.

    zoom=(x0, x1, y0, y1) replaces the view that fits the workspace; anchors=False leaves out
    the overview of the anchor frame; paving= (a paving of the same slice, docs/paving.md) draws
    its cells under the arcs."""
    rep = as_dict(report)
    reps = [rep] + ([as_dict(compare)] if compare is not None else [])
    view = tuple(zoom) if zoom else workspace_bounds(reps)
    fig, ax, over, legend_ax = figure(view, side=True)
    set_view(ax, view)
    if paving is not None:
        draw_paving(ax, as_paving(paving), ax_view(ax))
    labels = Labels()
    if compare is not None:
        na, nb = names or ("A", "B")
        draw_report(ax, reps[0], view, None, regions=regions, colour="#1f77b4", name=na)
        draw_report(ax, reps[1], view, None, regions=regions, colour="#d62728", name=nb)
    else:
        draw_report(ax, rep, view, labels, regions=regions, region_branch=region_branch, arcs=arcs)
    s = rep["slice"]
    ax.plot([s["start"][0]], [s["start"][1]], "+", color="green", ms=12, mew=2, label="start pose")
    set_view(ax, view)
    if anchors:
        draw_overview(over, reps, ax_view(ax))
    else:
        over.axis("off")
    fig.canvas.draw()
    labels.place(ax)
    return finish(fig, ax, legend_ax, title or default_title(rep), output, formats)


def ax_view(ax):
    """The view as drawn: the limits after the equal aspect widened one of them."""
    ax.apply_aspect()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return x0, x1, y0, y1
