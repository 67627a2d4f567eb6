"""Ctrl-C in Python stops a GTSP solve (heuristic and exact) and raises KeyboardInterrupt within
about a second, and a plan with a small time_limit returns, saying that it was stopped. Ctrl-C is
tested by sending SIGINT to a child python process once it has entered the solver."""
import os
import signal
import subprocess
import sys
import time

from conftest import BINARY_DIR, SOURCE_DIR

# The child: announces "solving" on stdout, then solves; prints "KeyboardInterrupt" and exits 3
# when interrupted, "finished" and exits 0 otherwise.
CHILD = r"""
import sys, numpy as np, manitour
rng = np.random.default_rng(1)
kind = sys.argv[1]
if kind == "solve":
    n, m = 600, 120
    costs = rng.integers(1, 1000, size=(n, n)).astype(float)
    clusters = np.arange(n) % m
else:  # exact: 20 clusters of 3 vertices, seconds of dynamic programming
    n, m = 60, 20
    costs = rng.integers(1, 1000, size=(n, n)).astype(float)
    clusters = np.arange(n) % m
print("solving", flush=True)
try:
    if kind == "solve":
        manitour.gtsp.solve(costs, clusters, time_limit=120, mode="slow", seed=1)
    else:
        manitour.gtsp.solve_exact(costs, clusters, max_clusters=20)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def interrupt_child(kind, delay_s=1.0):
    env = dict(os.environ, PYTHONPATH=str(BINARY_DIR / "python"))
    child = subprocess.Popen([sys.executable, "-c", CHILD, kind], cwd=SOURCE_DIR, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "solving", child.stderr.read()
    time.sleep(delay_s)
    assert child.poll() is None, "the solve ended before the signal: make the instance larger"
    t0 = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=30)
    return child.returncode, time.monotonic() - t0, out, err


def test_ctrl_c_stops_gtsp_solve_with_keyboard_interrupt():
    status, stop_s, out, err = interrupt_child("solve")
    assert status == 3, (out, err)
    assert "KeyboardInterrupt" in out
    assert stop_s < 3.0, f"took {stop_s:.2f} s to stop"


def test_ctrl_c_stops_gtsp_solve_exact_with_keyboard_interrupt():
    status, stop_s, out, err = interrupt_child("exact", delay_s=0.5)
    assert status == 3, (out, err)
    assert "KeyboardInterrupt" in out
    assert stop_s < 3.0, f"took {stop_s:.2f} s to stop"


def test_plan_with_a_small_time_limit_returns_and_says_it_was_stopped():
    import manitour
    scene = manitour.Scene.load("tests/data/python/pylon6/scene.yaml")
    t0 = time.monotonic()
    p = manitour.plan(scene, time_limit=0.05, motions=False)
    assert time.monotonic() - t0 < 30
    assert p.stats["interrupted"] is True, p.stats
    assert p.stats["interrupted_in"]
