"""Shared fixtures of the irme Python tests (run by scripts/test.sh after ctest).

Environment: PYTHONPATH must reach build/python (the built module); IRME_BUILD_DIR names the
build folder holding the irme CLI (default: <repo>/build). Every test that compares with the
CLI runs the CLI itself on the same input."""
import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("IRME_BUILD_DIR", REPO / "build"))
CLI = BUILD / "irme"
DATA = REPO / "tests" / "data"
HVS = REPO / "examples" / "hvs-section"


@pytest.fixture(scope="session")
def cli():
    """Runs the irme CLI: cli(args...) -> CompletedProcess (text)."""
    if not CLI.exists():
        pytest.fail(f"the irme CLI is not built at {CLI} (set IRME_BUILD_DIR)")

    def run(*args, check=True):
        p = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"irme {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def lea_cases():
    return json.loads((DATA / "lea" / "cases.json").read_text())["cases"]


def cli_outputs(cli, tmp_path_factory, command, project, sets):
    """Runs `irme <command> PROJECT -o DIR -q --set ...` into a fresh directory; returns DIR."""
    out = tmp_path_factory.mktemp(command)
    cli(command, project, "-o", out, "-q", *[a for s in sets for a in ("--set", s)])
    return out


def cli_error(process):
    """The message of the CLI's 'error: ...' line."""
    assert process.returncode == 2, process.stderr
    first = process.stderr.splitlines()[0]
    assert first.startswith("error: "), process.stderr
    return first[len("error: "):]


def rel_close(a, b, rtol, atol=0.0):
    """max |a - b| / max(|b|, atol) <= rtol elementwise (NumPy arrays)."""
    import numpy as np
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = np.maximum(np.abs(b), atol)
    err = np.where(scale > 0, np.abs(a - b) / np.where(scale > 0, scale, 1), np.abs(a - b))
    return float(err.max(initial=0.0)) <= rtol, float(err.max(initial=0.0))
