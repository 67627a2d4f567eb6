"""manitour.plan / Plan / Scene from Python against the `manitour plan` command."""
import json

import numpy as np
import pytest

import manitour
from conftest import PYLON, run_cli, without_timings


@pytest.fixture(scope="module")
def plan(pylon):
    """The pylon's clustered plan with motions and motion feedback, seed 2, one thread."""
    return manitour.plan(pylon, seed=2, threads=1)


def test_plan_from_python_equals_cli_plan_json(plan, tmp_path):
    run_cli("plan", PYLON, "--seed", 2, "--threads", 1, "--out", tmp_path, "--json")
    cli = json.loads((tmp_path / "plan.json").read_text())
    assert without_timings(plan.to_dict()) == without_timings(cli)


def test_two_stage_plan_without_motions_equals_cli(pylon, tmp_path):
    plan = manitour.plan(pylon, method="two-stage", seed=3, threads=1, motions=False)
    run_cli("plan", PYLON, "--method", "two-stage", "--seed", 3, "--threads", 1, "--no-motions",
            "--out", tmp_path, "--json")
    cli = json.loads((tmp_path / "plan.json").read_text())
    assert without_timings(plan.to_dict()) == without_timings(cli)
    assert plan.method == "two-stage" and plan.seed == 3
    assert len(plan.leg_kinds) == 0


def test_save_and_load_round_trip_plan_json(plan, tmp_path):
    plan.save(str(tmp_path / "a.json"))
    loaded = manitour.Plan.load(str(tmp_path / "a.json"))
    assert loaded.to_dict() == plan.to_dict()
    loaded.save(str(tmp_path / "b.json"))
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text()


def test_plan_arrays_describe_the_tour(pylon, plan):
    tour, tasks = plan.tour, plan.tour_tasks
    n_tasks = len(pylon.tasks)
    assert tour[0] == 0 and tour[-1] == 0
    assert tasks[0] == -1 and tasks[-1] == -1
    reached = n_tasks - len(plan.unreached)
    assert sorted(tasks[1:-1]) == sorted(set(tasks[1:-1])) and len(tasks) == reached + 2
    q = plan.configurations
    assert q.shape == (plan.stats["configurations"] + 1, len(plan.joint_names))
    assert np.array_equal(plan.configuration_tasks[tour[1:-1]], tasks[1:-1])
    assert plan.base_stops.shape == (plan.tour_base_stops.max() + 1, 3)  # the return counts
    assert np.allclose(plan.base_stops[plan.tour_base_stops], plan.tour_configurations[:, :3])
    assert len(plan.leg_predicted_s) == len(plan.leg_kinds) > 0
    assert plan.leg_predicted_s.sum() == pytest.approx(plan.stats["motion_time_s"], rel=1e-9)
    assert set(plan.leg_kinds) <= {"arm", "fold", "base", "unfold"}


def test_progress_is_called_and_its_exception_raised(pylon):
    seen = []
    manitour.plan(pylon, seed=1, threads=1, motions=False, progress=lambda *a: seen.append(a))
    assert seen and all(isinstance(s, str) and d <= t for s, d, t in seen if t > 0)

    def boom(stage, done, total):
        raise RuntimeError("progress callback failed")

    with pytest.raises(RuntimeError, match="progress callback failed"):
        manitour.plan(pylon, seed=1, threads=1, motions=False, progress=boom)


def test_scene_exposes_tasks_robot_and_part(pylon):
    t = pylon.tasks
    assert len(t) == 18 and len(t.names) == 18
    assert t.positions.shape == (18, 3) and t.quaternions.shape == (18, 4)
    assert np.allclose(np.linalg.norm(t.quaternions, axis=1), 1.0)
    assert np.allclose(np.linalg.norm(t.axes, axis=1), 1.0)
    assert np.allclose(t.pose(0)[:3, 3], t.positions[0]) and np.allclose(t.pose(0)[:3, 0], t.axes[0])
    r = pylon.robot
    assert r.num_q == len(r.joint_names) == len(pylon.start)
    assert np.all(r.lower <= r.upper) and np.all(r.velocity > 0)
    assert r.is_free(pylon.start)
    X = r.tool_pose(pylon.start)
    assert X.shape == (4, 4) and np.allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3))
    p = pylon.part
    assert p.vertices.shape[1] == 3 and p.triangles.shape[1] == 3
    assert p.triangles.max() < len(p.vertices)
    point, normal, dist = p.closest(t.positions[0] - 0.1 * t.axes[0])
    assert dist == pytest.approx(np.linalg.norm(point - (t.positions[0] - 0.1 * t.axes[0])))
    assert np.linalg.norm(normal) == pytest.approx(1.0)


def test_overrides_change_the_planner_options_only(pylon):
    s = pylon.with_overrides({"metric.k_config": 0.5, "isodata.k_init": 2})
    assert s.options["metric"]["k_config"] == 0.5
    assert s.options["isodata"]["k_init"] == 2
    assert pylon.options["metric"]["k_config"] == 1.0
    assert len(s.tasks) == len(pylon.tasks)
    with pytest.raises(ValueError, match="k_config"):
        pylon.with_overrides({"metric.k_config": -1})
    with pytest.raises(ValueError, match="only planner parameters"):
        pylon.with_overrides({"part.scale": 2})
    with pytest.raises(ValueError, match="metric.colour"):
        pylon.with_overrides({"metric.colour": 2})


def cli_error(*args):
    p = run_cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    prefix = "manitour: error: "
    assert p.stderr.startswith(prefix)
    return p.stderr[len(prefix):].strip()


def test_bad_scene_raises_value_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "scene.yaml"
    bad.write_text(open(PYLON).read().replace("n_config: 2", "n_config: 2\ncolour: red"))
    message = cli_error("plan", bad, "--out", tmp_path)
    assert "colour" in message
    with pytest.raises(ValueError) as e:
        manitour.Scene.load(str(bad))
    assert str(e.value) == message


def test_missing_scene_and_bad_options_raise_value_error(pylon, tmp_path):
    missing = str(tmp_path / "missing.yaml")
    with pytest.raises(ValueError) as e:
        manitour.Scene.load(missing)
    assert str(e.value) == cli_error("plan", missing)
    with pytest.raises(ValueError, match="method"):
        manitour.plan(pylon, method="greedy")
    with pytest.raises(ValueError, match="threads"):
        manitour.plan(pylon, threads=-2)
    with pytest.raises(ValueError, match=r"missing\.json"):
        manitour.Plan.load(str(tmp_path / "missing.json"))
    (tmp_path / "truncated.json").write_text('{"format": "manitour-plan", "version": 1, "tasks": [')
    with pytest.raises(ValueError, match=r"truncated\.json"):
        manitour.Plan.load(str(tmp_path / "truncated.json"))
