"""Shared fixtures of the Python tests: the source and build folders, the `manitour` command, and
the pylon scene loaded once per test file. ctest runs each file with PYTHONPATH=build/python from
the source folder (python/CMakeLists.txt)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("MANITOUR_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY_DIR = Path(os.environ.get("MANITOUR_BINARY_DIR", SOURCE_DIR / "build"))
PYLON = "scenes/pylon/scene.yaml"  # relative to SOURCE_DIR, as a user types it


@pytest.fixture(autouse=True)
def _in_source_dir(monkeypatch):
    monkeypatch.chdir(SOURCE_DIR)


@pytest.fixture(scope="module")
def pylon():
    import manitour
    os.chdir(SOURCE_DIR)
    return manitour.Scene.load(PYLON)


def run_cli(*args, check=True):
    """Runs build/manitour with `args`; returns the CompletedProcess (text)."""
    p = subprocess.run([str(BINARY_DIR / "manitour"), *map(str, args)], cwd=SOURCE_DIR,
                       capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"manitour {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def without_timings(plan_json):
    """plan.json without what may differ between two runs of the same plan: the stage timings."""
    j = json.loads(json.dumps(plan_json))
    j["stats"].pop("time_s", None)
    return j
