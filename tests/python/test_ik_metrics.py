"""manitour.ik and the two metrics for people building their own pipelines."""
import numpy as np
import pytest

import manitour
from manitour import ik


@pytest.fixture(scope="module")
def plan_without_feedback(pylon):
    return manitour.plan(pylon, seed=1, threads=1, motions=False, motion_feedback=0)


def test_fixed_base_ik_round_trips_through_forward_kinematics(pylon, plan_without_feedback):
    solver = ik.Solver(pylon)
    base = plan_without_feedback.base_stops[1]
    for i in range(0, len(pylon.tasks), 5):
        target = solver.task_target(i)
        r = solver.solve_fixed_base(target, base, seed=i)
        assert r.ok, r
        assert np.allclose(r.q[:3], base)
        X = pylon.robot.tool_pose(r.q)
        goal = target.goal
        assert np.linalg.norm(X[:3, 3] - goal[:3, 3]) < 1e-6
        assert np.dot(X[:3, 0], goal[:3, 0]) > 1 - 1e-9  # tool X along the approach
        assert pylon.robot.is_free(r.q)
        e_m, e_rad = solver.residual(target, r.q)
        assert e_m == pytest.approx(r.position_error_m, abs=1e-12)


def test_whole_body_ik_puts_the_base_in_front_of_the_task(pylon):
    solver = ik.Solver(pylon)
    target = solver.task_target(0)
    r = solver.solve_whole_body(target, seed=3)
    assert r.ok, r
    goal = target.goal[:3, 3]
    d = np.linalg.norm(r.q[:2] - goal[:2])
    assert 0.35 - 1e-9 <= d <= 1.05 + 1e-9
    assert np.linalg.norm(pylon.robot.tool_pose(r.q)[:3, 3] - goal) < 1e-6


def test_unreachable_target_is_a_status_not_an_exception(pylon):
    solver = ik.Solver(pylon, max_attempts=3)
    far = ik.Target([10.0, 0.0, 1.0], [1, 0, 0, 0], kind="axis")
    r = solver.solve_fixed_base(far, [0, 0, 0])
    assert not r.ok and r.status != "converged"
    with pytest.raises(ValueError, match="quaternion"):
        ik.Target([0, 0, 1], [0, 0, 0, 0])
    with pytest.raises(ValueError, match="kind"):
        ik.Target([0, 0, 1], kind="roll")
    with pytest.raises(ValueError, match="base"):
        solver.solve_fixed_base(far, [0, 0])


def test_cspace_metric_gives_the_plans_predicted_costs(pylon, plan_without_feedback):
    plan = plan_without_feedback
    d = manitour.CspaceMetric(pylon)
    q = plan.tour_configurations
    costs = np.array([d(q[i - 1], q[i]) for i in range(1, len(q))])
    predicted = np.asarray(plan.predicted_costs_s[1:])
    # The plan's costs are part-aware (a blocked fold or drive costs its way around): never below
    # the metric, and equal to it wherever the straight move is free.
    assert np.all(costs <= predicted + 1e-9)
    assert np.sum(np.isclose(costs, predicted, rtol=1e-12, atol=1e-12)) >= len(costs) - 4
    assert predicted.sum() == pytest.approx(plan.stats["tour_cost_s"], rel=1e-9)
    parts = d.evaluate(q[0], q[1])
    assert parts["base_moves"] and parts["total_s"] == pytest.approx(
        parts["fold_s"] + d.k_config * parts["base_s"] + parts["unfold_s"])
    D = d.pairwise(q[:5])
    assert D.shape == (5, 5) and np.allclose(D, D.T) and np.all(np.diag(D) == 0)
    with pytest.raises(ValueError, match="q1"):
        d(q[0][:4], q[1])


def test_tspace_metric_combines_distance_and_angle():
    m = manitour.TspaceMetric(k_tasks=0.3, kind="axis")
    a = [1, 0, 0, 0]
    b = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # X axis turned 90° about Z
    assert m([0, 0, 0], a, [0.3, 0.4, 0], a) == pytest.approx(0.5)
    assert m([0, 0, 0], a, [0, 0, 0], b) == pytest.approx(np.sqrt(0.3) * np.pi / 2)
    roll = [np.cos(0.5), np.sin(0.5), 0, 0]  # about X: same approach axis
    assert m([0, 0, 0], a, [0, 0, 0], roll) == pytest.approx(0.0, abs=1e-12)
    assert manitour.TspaceMetric(k_tasks=0.3, kind="pose")([0, 0, 0], a, [0, 0, 0], roll) == \
        pytest.approx(np.sqrt(0.3) * 1.0)
    D = m.pairwise(np.zeros((2, 3)), np.array([a, b]))
    assert np.allclose(D, [[0, np.sqrt(0.3) * np.pi / 2], [np.sqrt(0.3) * np.pi / 2, 0]])
    with pytest.raises(ValueError, match="k_tasks"):
        manitour.TspaceMetric(k_tasks=-1)


def test_scene_tspace_metric_uses_the_scene_constants(pylon):
    m = manitour.TspaceMetric.for_scene(pylon)
    assert m.k_tasks == pylon.options["isodata"]["k_tasks"] and m.kind == "axis"
