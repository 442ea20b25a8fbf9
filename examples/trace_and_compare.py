#!/usr/bin/env python3
"""Traces the default slice of MARIONET-CRANE (z = 2 m, T = 505 N), certified and verified, plots
it with matplotlib from the report's numpy arrays, then traces the same slice with ideal cables
and compares the two workspaces.

    python3 examples/trace_and_compare.py [OUTPUT_FOLDER]     (default: out/examples)
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import catena  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/examples")
out.mkdir(parents=True, exist_ok=True)

robot = catena.load_robot("marionet-crane")
print(robot, "default slice:", robot.slice)


def progress(stage, message):
    if stage == "continuation":
        print(f"  [{stage}] {message}")


sagging = catena.trace(robot, progress=progress)
print(sagging)
print("  notes:", *sagging.notes, sep="\n    ")

# The figure of the package: the view fits the workspace, the anchors in an overview beside it.
catena.plot(sagging, str(out / "marionet-crane.png"), formats=("svg",))

# The same slice with ideal (massless, inextensible) cables, and the two borders drawn by hand
# from the numpy arrays.
ideal = catena.trace(robot, ideal=True)
diff = catena.compare(sagging, ideal)
print(f"union area: sagging {diff.area_a:.3f} m^2, ideal {diff.area_b:.3f} m^2")
for m in diff.matched:
    print(f"  {m.key:28s} Hausdorff {m.hausdorff:.3f} m")
for key, arc in diff.only_a:
    print(f"  {key:28s} sagging only (arc {arc})")
for key, arc in diff.only_b:
    print(f"  {key:28s} ideal only (arc {arc})")

fig, ax = plt.subplots(figsize=(7, 7))
for report, colour, name in ((sagging, "tab:blue", "sagging cables"), (ideal, "tab:red", "ideal cables")):
    for k, arc in enumerate(report.arcs):
        x, y = arc.vertices.T
        ax.plot(x, y, "-", color=colour, lw=1.5, label=name if k == 0 else None)
    for region in report.regions:
        ax.fill(*region.polygon.T, color=colour, alpha=0.12, lw=0)
ax.plot(*robot.slice["start"], "g+", ms=12, mew=2, label="start pose")
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"{robot.name}, z = {sagging.slice['z']:g} m, T = {sagging.slice['T']:g} N: "
             f"{diff.area_a:.2f} m$^2$ sagging, {diff.area_b:.2f} m$^2$ ideal", fontsize=10)
ax.grid(True, lw=0.3)
ax.legend()
fig.savefig(out / "sagging-vs-ideal.png", dpi=120, bbox_inches="tight")
print("figures in", out)
