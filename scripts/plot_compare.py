#!/usr/bin/python3
"""Overlay of two workspace reports: plot_compare.py A.json B.json out.(png|svg|pdf) (run by catena
compare --plot). A's arcs blue, B's red, in a view that fits both workspaces, the anchors in an
overview beside it (python/catena/figures.py)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
# python/catena/figures.py of this repository: plain matplotlib, no compiled package needed.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "catena"))
import figures as fg  # noqa: E402


def main():
    a_path, b_path, out = sys.argv[1:4]
    try:
        a, b = fg.as_dict(a_path), fg.as_dict(b_path)
    except ValueError as e:
        sys.exit(f"plot_compare.py: error: {e}")
    fg.plot_report(a, out, compare=b, names=("A: " + os.path.basename(a_path), "B: " + os.path.basename(b_path)),
                   regions=False, title="%s, z = %g m: A against B" % (a.get("robot", ""), a["slice"]["z"]))


if __name__ == "__main__":
    main()
