"""The package against the command: the same inputs give the same report JSON, the same verify
results, the same IK and the same one-line errors."""
import json
import math
import os
import signal
import threading

import numpy as np
import pytest

import catena
from conftest import REPO, without_timings


def error_line(result):
    """The command's message: stderr 'catena: error: <line>'."""
    assert result.returncode == 2, result.stderr
    line = result.stderr.strip().splitlines()[-1]
    assert line.startswith("catena: error: ")
    return line[len("catena: error: "):]


# ---- trace ------------------------------------------------------------------------------------

def test_trace_gives_the_command_s_report(traced):
    py = json.loads(traced["py"].to_json())
    assert without_timings(py) == without_timings(traced["cli"])
    assert traced["py"].certified and traced["cli"]["slice"]["certified"]


def test_progress_reaches_the_callback_as_the_command_prints_it(traced):
    # The command adds its closing "[trace] ... -> file" line; everything before is the library's.
    cli = [ln for ln in traced["cli_progress"] if not ln.startswith("[trace]")]
    assert traced["py_progress"] == cli
    assert any(m.startswith("[continuation]") for m in traced["py_progress"])


def test_float_trace_with_options_gives_the_command_s_report(cli, tmp_path):
    out = tmp_path / "f.json"
    cli("trace", "marionet-crane", "--float", "--T", "520", "--start", "2,8.5", "--step", "0.1", "--no-regions",
        "-o", out)
    rep = catena.trace("marionet-crane", certified=False, T=520, start=(2, 8.5), step=0.1, regions=False)
    assert not rep.certified
    assert without_timings(json.loads(rep.to_json())) == without_timings(json.loads(out.read_text()))


def test_orientation_reaches_the_trace_as_from_the_command(cli, tmp_path):
    out = tmp_path / "r.json"
    cli("trace", "marionet-crane", "--float", "--rpy", "0,0,5", "--step", "0.1", "--no-regions", "-o", out)
    rep = catena.trace("marionet-crane", certified=False, rpy_deg=(0, 0, 5), step=0.1, regions=False)
    report = json.loads(out.read_text())
    assert without_timings(json.loads(rep.to_json())) == without_timings(report)
    assert report["slice"]["orientation"][1] == pytest.approx(-math.sin(math.radians(5)))  # R = Rz Ry Rx, row-major


def test_report_arrays_are_the_json_numbers(traced):
    rep, doc = traced["py"], traced["cli"]
    assert len(rep.arcs) == len(doc["arcs"]) > 0
    for arc, ja in zip(rep.arcs, doc["arcs"]):
        v = arc.vertices
        assert v.shape == (len(ja["vertices"]), 2) and v.dtype == np.float64
        assert np.array_equal(v[:, 0], [p["x"] for p in ja["vertices"]])
        assert np.array_equal(v[:, 1], [p["y"] for p in ja["vertices"]])
        assert arc.q.shape == (len(ja["vertices"]), 18)
        assert np.array_equal(arc.q[-1], ja["vertices"][-1]["q"])
        assert arc.certified.dtype == np.bool_
        assert list(arc.certified) == [p["certified"] for p in ja["vertices"]]
        # A certified report states every piece's Hausdorff bound, on its first vertex.
        assert arc.hausdorff.shape == (len(ja["vertices"]) - 1,)
        assert list(arc.hausdorff) == [p["hausdorff"] for p in ja["vertices"][:-1]]
        assert (arc.hausdorff > 0).all() and "hausdorff" not in ja["vertices"][-1]
        assert arc.leading == [(c["kind"], c["cable"]) for c in ja["constraints"]]
    assert len(rep.regions) == len(doc["regions"]) > 0
    for reg, jr in zip(rep.regions, doc["regions"]):
        assert np.array_equal(reg.polygon, np.array(jr["polygon"]))
        assert reg.area == jr["area"]
    assert rep.end_point_xy.shape == (len(doc["end_points"]), 2)
    assert rep.anchors.shape == (6, 3)
    assert rep.union_area == doc["union_area"]
    assert rep.counts["arcs"] == len(doc["arcs"])


def test_report_round_trips_through_json(traced, tmp_path):
    text = traced["py"].to_json()
    again = catena.Report.from_json(text)
    assert again.to_json() == text
    path = tmp_path / "r.json"
    path.write_text(text)
    assert catena.Report.load(str(path)).to_json() == text


def test_a_tampered_report_is_refused_with_the_command_s_message(traced, cli, tmp_path):
    doc = dict(traced["cli"])
    doc["schema"] = "something else"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    expected = error_line(cli("verify", path, check=False))
    with pytest.raises(catena.InputError) as e:
        catena.Report.load(str(path))
    assert str(e.value) == expected


# ---- verify and compare -----------------------------------------------------------------------

def test_verify_gives_the_command_s_results(traced, cli, tmp_path):
    out = tmp_path / "v.json"
    cli("verify", traced["cli_path"], "-o", out, "-q")
    v = catena.verify(traced["py"])
    assert v.to_json() == out.read_text()
    doc = json.loads(out.read_text())
    assert v.certified == doc["summary"]["certified"] and v.not_certified == doc["summary"]["not_certified"]
    assert len(v.items) == doc["summary"]["items"]
    assert list(v.certified_flags) == [i["status"] == "certified" for i in doc["items"]]
    assert {k: list(n) for k, n in v.by_kind.items()} == {
        k: [n["certified"], n["not_certified"]] for k, n in doc["summary"]["by_kind"].items()}
    # The trace's own verified counts are verify's.
    assert traced["py"].counts["verified_certified"] == v.certified


def test_verify_refuses_a_moved_vertex(traced):
    doc = json.loads(traced["py"].to_json())
    doc["arcs"][0]["vertices"][10]["x"] += 1e-5
    v = catena.verify(catena.Report.from_json(json.dumps(doc)), pieces=False)
    # Without pieces, arcs and the claims that rest on them (the regions along the arcs) stay
    # unproven; of the points, the moved vertex alone is refused.
    whole = {"arc", "topology", "region", "regions", "branches"}
    bad = [(i.kind, i.arc, i.index) for i in v.items if not i.certified and i.kind not in whole]
    assert bad == [("vertex", doc["arcs"][0]["id"], 10)]
    assert not v.all_certified


def test_compare_gives_the_command_s_diff(traced, cli, tmp_path):
    fl = tmp_path / "float.json"
    cli("trace", "marionet-crane", "--float", "-o", fl, "-q")
    diff = tmp_path / "diff.json"
    cli("compare", traced["cli_path"], fl, "-o", diff)
    doc = json.loads(diff.read_text())
    c = catena.compare(traced["py"], str(fl))
    mine = json.loads(c.to_json())
    mine["a"], mine["b"] = doc["a"], doc["b"]  # the command names its input files
    assert mine == doc
    assert c.matched and c.max_hausdorff < 0.05


# ---- IK ---------------------------------------------------------------------------------------

def test_ik_gives_the_command_s_solution(cli, crane):
    doc = json.loads(cli("ik", "marionet-crane", "--pose", "2,8,2", "--json").stdout)
    sol = catena.ik(crane, (2, 8, 2))
    cables = doc["solutions"][0]["cables"]
    assert np.array_equal(sol.q, [[c["Fx"], c["Fz"], c["L0"]] for c in cables])
    assert np.array_equal(sol.tension_A, [c["tension_A"] for c in cables])
    assert sol.residual == doc["solutions"][0]["residual"] and sol.margin is None


def test_ik_all_gives_the_command_s_boxes(cli, crane):
    doc = json.loads(cli("ik", "marionet-crane", "--pose", "2,10,2", "--all", "--T", "700", "--json").stdout)
    e = catena.ik_all(crane, (2, 10, 2), T=700)
    k, u = len(doc["solutions"]), len(doc["undecided"])
    assert k >= 2  # the pose of the second branch
    assert e.boxes.shape == (k + u, 18, 2) and e.q.shape == (k, 6, 3)
    assert list(e.certified) == [True] * k + [False] * u
    for s, box, q in zip(doc["solutions"], e.boxes, e.q):
        assert np.array_equal(box[0::3], [c["Fx_box"] for c in s["cables"]])
        assert np.array_equal(box[2::3], [c["L0_box"] for c in s["cables"]])
        assert np.array_equal(q[:, 2], [c["L0"] for c in s["cables"]])
        # Each certified box holds its Newton point.
        flat = q.reshape(18)
        assert np.all(box[:, 0] <= flat) and np.all(flat <= box[:, 1])
    assert e.reasons[k:] == [x["reason"] for x in doc["undecided"]]


def test_ik_of_more_than_six_cables_has_the_margin(cli):
    doc = json.loads(cli("ik", "cogiro-calibrated", "--pose", "0,0,1.5", "--json").stdout)
    sol = catena.ik("cogiro-calibrated", (0, 0, 1.5))
    assert sol.margin["value"] == doc["margin"]["value"]
    assert sol.margin["active"] == doc["margin"]["active"]
    assert np.array_equal(sol.q[:, 2], [c["L0"] for c in doc["solutions"][0]["cables"]])


# ---- robots and bad input ---------------------------------------------------------------------

def robot_doc():
    with open(catena.robots_dir / "marionet-crane.json") as f:
        return json.load(f)


def test_a_robot_from_a_dict_is_the_robot_of_its_file(crane):
    r = catena.robot_from_dict(robot_doc())
    assert np.array_equal(r.anchors, crane.anchors) and r.tension_limit == crane.tension_limit
    assert r.cables == 6 and crane.anchors.shape == (6, 3)


def test_a_bad_robot_dict_gives_the_command_s_message(cli, tmp_path):
    doc = robot_doc()
    doc["tension_limit"] = -5
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    expected = error_line(cli("trace", path, "-o", tmp_path / "x.json", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.robot_from_dict(doc, name=str(path))
    assert str(e.value) == expected
    with pytest.raises(catena.InputError) as e:
        catena.load_robot(path)
    assert str(e.value) == expected
    assert not (tmp_path / "x.json").exists()


def test_a_nan_in_a_robot_dict_is_named():
    doc = robot_doc()
    doc["A"][2][1] = math.nan
    with pytest.raises(catena.InputError, match="must be a finite number"):
        catena.robot_from_dict(doc, name="mine")


def test_a_nan_pose_gives_the_command_s_message(cli, crane):
    expected = error_line(cli("ik", "marionet-crane", "--pose", "nan,8,2", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.ik(crane, (math.nan, 8, 2))
    assert str(e.value) == expected
    with pytest.raises(catena.InputError) as e:
        catena.ik(crane, (1, 2))
    assert str(e.value) == error_line(cli("ik", "marionet-crane", "--pose", "1,2", check=False))


def test_a_pose_outside_gives_the_command_s_message(cli, crane):
    expected = error_line(cli("ik", "marionet-crane", "--pose", "40,8,2", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.ik(crane, (40, 8, 2))
    assert str(e.value) == expected


@pytest.mark.parametrize("cli_args, kwargs", [
    (["--T", "-1"], {"T": -1}),
    (["--step", "20"], {"step": 20}),
    (["--lmax", "-3"], {"lmax": -3}),
    (["--threads", "0"], {"threads": 0}),
    (["--rpy", "0,0,400"], {"rpy_deg": (0, 0, 400)}),
    (["--lmax", "25", "--no-lmax"], {"lmax": 25, "no_lmax": True}),
    (["--hmin", "0", "--no-hmin"], {"hmin": 0, "no_hmin": True}),
])
def test_bad_trace_options_give_the_command_s_message(cli, tmp_path, cli_args, kwargs):
    expected = error_line(cli("trace", "marionet-crane", *cli_args, "-o", tmp_path / "x.json", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.trace("marionet-crane", **kwargs)
    assert str(e.value) == expected


def test_bad_verify_options_give_the_command_s_message(traced, cli):
    expected = error_line(cli("verify", traced["cli_path"], "--precision", "64", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.verify(traced["py"], precision=64)
    assert str(e.value) == expected


def test_an_unknown_robot_gives_the_command_s_message(cli, tmp_path):
    expected = error_line(cli("trace", "no-such-robot", "-o", tmp_path / "x.json", check=False))
    with pytest.raises(catena.InputError) as e:
        catena.trace("no-such-robot")
    assert str(e.value) == expected


# ---- interruption ------------------------------------------------------------------------------

def test_ctrl_c_stops_a_trace_in_its_continuation():
    """SIGINT sent while the tracer is inside an arc's continuation (a thread sends it once the
    first arc is announced) raises KeyboardInterrupt from trace(), and no later stage starts."""
    stages = []
    sent = threading.Event()

    def progress(stage, message):
        stages.append(stage)
        if stage == "continuation" and not sent.is_set():
            sent.set()
            threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGINT)).start()

    with pytest.raises(KeyboardInterrupt):
        catena.trace("marionet-crane", progress=progress)
    assert sent.is_set()
    assert "completion" not in stages and "verify points" not in stages


def test_an_exception_in_the_progress_callback_stops_the_trace():
    class Stop(Exception):
        pass

    def progress(stage, message):
        raise Stop(stage)

    with pytest.raises(Stop, match="extremal"):
        catena.trace("marionet-crane", progress=progress)


# ---- the package ------------------------------------------------------------------------------

def test_type_stubs_describe_the_api():
    stub = (os.path.dirname(catena._catena.__file__) + "/_catena.pyi")
    text = open(stub).read()
    for name in ("def trace(", "def verify(", "def ik_all(", "class Report", "class Arc", "def to_json("):
        assert name in text, name


def test_plot_fits_the_view_to_the_workspace(traced, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    out = tmp_path / "mc.png"
    fig = catena.plot(traced["py"], str(out), formats=("svg", "pdf"))
    assert out.exists() and (tmp_path / "mc.svg").exists() and (tmp_path / "mc.pdf").exists()
    ax = fig.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    pts = np.vstack([a.vertices for a in traced["py"].arcs])
    w, h = np.ptp(pts[:, 0]), np.ptp(pts[:, 1])
    # The workspace fills the view along its longer side, and every anchor is outside the view.
    assert max(w / (x1 - x0), h / (y1 - y0)) > 0.85
    assert pts[:, 0].min() >= x0 and pts[:, 0].max() <= x1 and pts[:, 1].min() >= y0 and pts[:, 1].max() <= y1
    A = traced["py"].anchors
    assert not np.any((A[:, 0] > x0) & (A[:, 0] < x1) & (A[:, 1] > y0) & (A[:, 1] < y1))
    # Labels placed do not overlap.
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in ax.texts]
    assert boxes
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])


def test_the_example_script_runs(tmp_path):
    import runpy
    import sys

    argv = sys.argv
    sys.argv = ["example", str(tmp_path)]
    try:
        runpy.run_path(str(REPO / "examples" / "trace_and_compare.py"), run_name="__main__")
    finally:
        sys.argv = argv
    assert (tmp_path / "marionet-crane.png").exists() and (tmp_path / "sagging-vs-ideal.png").exists()
