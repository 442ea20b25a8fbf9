"""catena: certified cross-sections of the workspace of suspended cable-driven parallel robots
whose cables sag (Irvine's elastic catenary) and have a tension limit (J-P. Merlet, IROS 2018).

The library of the `catena` command, from Python:

    import catena
    robot = catena.load_robot("marionet-crane")       # a shipped robot, a file, or robot_from_dict
    sol = catena.ik(robot, (2, 8, 2))                   # floating-point IK at a pose
    every = catena.ik_all(robot, (2, 8, 2))             # every IK solution, certified boxes
    report = catena.trace(robot)                        # the certified border of the default slice
    for arc in report.arcs: arc.vertices                # (k, 2) numpy arrays
    checked = catena.verify(report)                     # every item proven again, item by item
    catena.plot(report, "slice.png")                    # matplotlib

Bad input raises catena.InputError (a ValueError) with the command's one-line message. Long
calls release the GIL, report progress to a callback (progress=lambda stage, message: ...) and
stop on Ctrl-C.
"""
from __future__ import annotations

import os as _os
from pathlib import Path as _Path
from typing import Any as _Any, Callable as _Callable, Optional as _Optional, Sequence as _Sequence, Union as _Union

from . import _catena
from ._catena import (  # noqa: F401
    Arc,
    ArcMatch,
    Comparison,
    Crossing,
    EndPoint,
    IkEnumeration,
    IkSolution,
    InputError,
    Region,
    Report,
    Robot,
    SingularPoint,
    VerifiedItem,
    Verification,
    has_paving,
    robot_from_dict,
)

__all__ = [
    "Arc", "ArcMatch", "Comparison", "Crossing", "EndPoint", "IkEnumeration", "IkSolution", "InputError",
    "Region", "Report", "Robot", "SingularPoint", "VerifiedItem", "Verification", "compare", "has_paving", "ik",
    "ik_all", "load_robot", "plot", "robot_from_dict", "robots_dir", "trace", "verify",
]

robots_dir = _Path(__file__).resolve().parent / "robots"
"""The shipped robot files (marionet-crane, cogiro, cogiro-calibrated)."""


RobotLike = _Union["Robot", dict, str, "_os.PathLike[str]"]
ReportLike = _Union["Report", str, "_os.PathLike[str]"]
Progress = _Optional[_Callable[[str, str], None]]


def load_robot(name_or_path: _Union[str, "_os.PathLike[str]"]) -> Robot:
    """A robot file (docs/robot-file.md), or the name of a shipped robot ("marionet-crane").
    Every field is checked; catena.InputError names the file and the field."""
    return _catena._load_robot(str(name_or_path), str(robots_dir))


def _robot(robot: RobotLike) -> Robot:
    if isinstance(robot, Robot):
        return robot
    if isinstance(robot, dict):
        return robot_from_dict(robot)
    return load_robot(robot)


def ik(robot: RobotLike, pose: _Sequence[float], *, T: _Optional[float] = None, tension: str = "B") -> IkSolution:
    """The floating-point IK at pose (x, y, z[, roll, pitch, yaw]) [m, deg], as `catena ik`.
    robot: a catena.Robot, a robot dict, a file or a shipped robot's name. Returns an IkSolution
    (q as an (n, 3) array of Fx, Fz, L0); for more than 6 cables with the tension margin."""
    return _catena.ik(_robot(robot), [float(v) for v in pose], T=T, tension=tension)


def ik_all(robot: RobotLike, pose: _Sequence[float], *, T: _Optional[float] = None, lmax: float = 100.0,
           threads: int = 1) -> IkEnumeration:
    """Every IK solution at the pose, certified (`catena ik --all`, 6 cables): an IkEnumeration
    with the certified boxes and Newton points and the undecided boxes."""
    return _catena.ik_all(_robot(robot), [float(v) for v in pose], T=T, lmax=lmax, threads=threads)


def trace(robot: RobotLike, *, z: _Optional[float] = None, T: _Optional[float] = None,
          start: _Optional[_Sequence[float]] = None, rpy_deg: _Optional[_Sequence[float]] = None,
          lmax: _Optional[float] = None, hmin: _Optional[float] = None, no_lmax: bool = False,
          no_hmin: bool = False, ideal: bool = False, certified: bool = True, exact_tension: bool = False,
          step: float = 0.25, threads: int = 1, singular_curves: bool = True, regions: bool = True,
          progress: Progress = None) -> Report:
    """The border of a horizontal slice of the workspace, certified and verified by default, as
    `catena trace` (the same report for the same options): z [m], T [N], start (x, y) [m] and the
    platform's orientation rpy_deg (roll, pitch, yaw) [deg] default to the robot file's slice;
    lmax [m] limits the unstrained lengths, hmin [m] the cables' lowest altitude (both default to
    the robot file's slice.L_max and slice.h_min; no_lmax, no_hmin lift them); ideal: massless
    inextensible cables; certified=False is `--float`; exact_tension bounds the tension at the
    winch; step [m]; threads; singular_curves and regions switch those stages. progress(stage,
    message) gets the command's progress lines. Returns a catena.Report."""
    return _catena.trace(_robot(robot), z=z, T=T, start=None if start is None else tuple(map(float, start)),
                         rpy_deg=None if rpy_deg is None else tuple(map(float, rpy_deg)), lmax=lmax, hmin=hmin,
                         no_lmax=no_lmax, no_hmin=no_hmin, ideal=ideal, certified=certified,
                         exact_tension=exact_tension, step=step, threads=threads,
                         singular_curves=singular_curves, regions=regions, progress=progress)


def verify(report: ReportLike, *, robot: _Optional[RobotLike] = None, **options: _Any) -> Verification:
    """Proves every item of a report again from the robot alone (`catena verify`): a
    Verification with one VerifiedItem per item. report: a Report or a report file. robot: a
    catena.Robot, dict, file or name; default the shipped robot of the report's name. Options as
    the command's: precision (53, 113, 256), threads, tolerance, max_tolerance, max_hausdorff,
    max_bisections, pieces, hansen_sengupta, robot_file, progress."""
    if not isinstance(report, Report):
        report = Report.load(str(report))
    if robot is not None:
        return _catena.verify(report, robot=_robot(robot), **options)
    if "robot_file" not in options:
        shipped = robots_dir / (report.robot.lower() + ".json")
        if shipped.exists():
            options["robot_file"] = str(shipped)
    return _catena.verify(report, **options)


def compare(a: ReportLike, b: ReportLike) -> Comparison:
    """What differs between two reports (`catena compare`): arcs matched by branch and leading
    constraints with their Hausdorff distances, arcs found in one only, areas and counts."""
    a = a if isinstance(a, Report) else Report.load(str(a))
    b = b if isinstance(b, Report) else Report.load(str(b))
    return _catena.compare(a, b)


def plot(report: _Union[ReportLike, dict], output: _Optional[str] = None, **options: _Any):
    """Draws a report with matplotlib (catena.figures.plot_report: the view fits the workspace, the
    anchors in an overview beside it) and saves it to output (.png, .svg or .pdf). Returns the
    figure. Options: title, compare (a second report), names, zoom, regions, region_branch, arcs,
    anchors, formats."""
    from .figures import plot_report

    return plot_report(report, output, **options)
