"""The Python package's tests run beside the catena command they are compared with:
CATENA_CLI names its binary (ctest sets it; default: build/release/apps/catena)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

import catena

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = Path(os.environ.get("CATENA_CLI", REPO / "build" / "release" / "apps" / "catena"))
    if not path.exists():
        pytest.fail(f"no catena command at {path} (set CATENA_CLI)")

    def run(*args, check=True):
        r = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"catena {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
        return r

    return run


@pytest.fixture(scope="session")
def crane():
    return catena.load_robot("marionet-crane")


@pytest.fixture(scope="session")
def traced(tmp_path_factory, cli):
    """The default slice traced by the command (certified, verified) and by the package."""
    out = tmp_path_factory.mktemp("trace") / "mc.json"
    r = cli("trace", "marionet-crane", "-o", out)
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("[")]
    messages = []
    report = catena.trace("marionet-crane", progress=lambda stage, msg: messages.append(f"[{stage}] {msg}"))
    return {"cli_path": out, "cli": json.loads(out.read_text()), "cli_progress": lines, "py": report,
            "py_progress": messages}


def without_timings(doc):
    """A report without what depends on the machine's load: the seconds per stage."""
    doc = dict(doc)
    doc.pop("timings", None)
    return doc
