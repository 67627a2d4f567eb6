"""manitour.replay against `manitour replay`."""
import json

import numpy as np
import pytest

import manitour
from conftest import PYLON, run_cli


def test_replay_of_a_pylon_plan_matches_the_cli(pylon, tmp_path):
    plan = manitour.plan(pylon, seed=1, threads=1)
    plan.save(str(tmp_path / "plan.json"))
    r = manitour.replay(plan, fast=True)
    assert r.collisions == 0
    assert r.tasks == len(pylon.tasks) - len(plan.unreached) and r.tasks_reached == r.tasks
    assert len(r.leg_measured_s) == len(plan.leg_kinds)
    assert np.allclose(r.leg_predicted_s, plan.leg_predicted_s)
    assert r.measured_time_s == pytest.approx(r.leg_measured_s.sum())
    assert len(r.pose_errors_m) == r.tasks and r.max_pose_error_m == pytest.approx(r.pose_errors_m.max())
    assert sorted(r.task_names) == sorted(n for n in plan.task_names
                                          if n not in dict(plan.unreached))
    r.save(str(tmp_path / "py_replay.json"))
    run_cli("replay", tmp_path / "plan.json", "--out", tmp_path / "cli_replay.json", "--json")
    cli = json.loads((tmp_path / "cli_replay.json").read_text())
    mine = json.loads((tmp_path / "py_replay.json").read_text())
    for key in ("collisions", "tasks", "tasks_reached", "predicted_time_s", "measured_time_s",
                "max_pose_error_m"):
        assert mine[key] == cli[key], key
    # A plan read from disk replays in its scene, loaded from the file it names.
    again = manitour.replay(manitour.Plan.load(str(tmp_path / "plan.json")))
    assert again.measured_time_s == r.measured_time_s
