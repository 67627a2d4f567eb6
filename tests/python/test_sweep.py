"""manitour.sweep on a LocalCluster of 2 worker processes: the plans are the command line's, a
failing task is recorded while the rest finish, a second run skips the finished tasks."""
import csv
import json
import os

import pytest

from manitour import sweep
from conftest import PYLON, run_cli

SMALL = "tests/data/python/pylon6/scene.yaml"
BROKEN = "tests/data/python/broken/scene.yaml"


@pytest.fixture(scope="module")
def cluster():
    from dask.distributed import Client, LocalCluster
    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(c)
    yield c, client
    client.close()
    c.close()


def cli_digest(tmp_path, scene, method, seed):
    out = tmp_path / "cli" / f"{os.path.basename(os.path.dirname(scene))}-{method}-{seed}"
    p = run_cli("plan", scene, "--method", method, "--seed", seed, "--threads", 1, "--no-motions",
                "--out", out, "--json", check=False)
    assert p.returncode in (0, 1), p.stderr
    return sweep.plan_digest(json.loads((out / "plan.json").read_text()))


def test_sweep_plans_equal_the_cli_and_a_failing_task_is_recorded(cluster, tmp_path):
    _, client = cluster
    out = tmp_path / "sweep"
    tasks = sweep.make_tasks([PYLON, SMALL, BROKEN], ["clustered", "two-stage"], [1, 2], [{}],
                             out, motions=False)
    rows = sweep.run_sweep(tasks, out, client, show_progress=False)
    assert len(rows) == 12
    ok = [r for r in rows if r["status"] == "ok"]
    failed = [r for r in rows if r["status"] == "error"]
    assert len(ok) == 8 and {r["scene"] for r in ok} == {"pylon", "pylon6"}
    assert len(failed) == 4 and all("planer" in r["error"] for r in failed)
    assert all(r["error"].startswith("ValueError: ") for r in failed)
    assert all((tmp_path / "sweep" / "broken" / r["method"] / str(r["seed"]) / "error.json").exists()
               for r in failed)
    scene_file = {"pylon": PYLON, "pylon6": SMALL}
    for r in ok:
        d = out / r["scene"] / r["method"] / str(r["seed"])
        plan = json.loads((d / "plan.json").read_text())
        assert sweep.plan_digest(plan) == r["plan_digest"]
        assert r["plan_digest"] == cli_digest(tmp_path, scene_file[r["scene"]], r["method"], r["seed"])
        assert r["configurations"] == plan["stats"]["configurations"]
    with open(out / "results.csv") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 12 and set(table[0]) == set(sweep.COLUMNS)
    assert json.loads((out / "results.json").read_text())["rows"][0]["scene"] == "broken"
    assert (out / "summary.png").stat().st_size > 0

    # A second run skips the finished tasks (their files untouched) and retries the failed ones.
    stamps = {r["dir"]: os.stat(os.path.join(r["dir"], "plan.json")).st_mtime_ns for r in ok}
    again = sweep.run_sweep(tasks, out, client, show_progress=False, figure=False)
    assert sorted(r["skipped"] for r in again) == [False] * 4 + [True] * 8
    assert all(not r["skipped"] for r in again if r["status"] == "error")
    assert {r["dir"]: os.stat(os.path.join(r["dir"], "plan.json")).st_mtime_ns
            for r in again if r["status"] == "ok"} == stamps
    assert [r["plan_digest"] for r in sorted(again, key=lambda r: r["dir"]) if r["status"] == "ok"] == \
        [r["plan_digest"] for r in sorted(ok, key=lambda r: r["dir"])]


def test_command_line_sweeps_settings_on_an_existing_scheduler(cluster, tmp_path):
    c, _ = cluster
    out = tmp_path / "study"
    status = sweep.main([SMALL, "--seeds", "1-2", "--methods", "clustered",
                         "--set", "metric.k_config=0.5,2", "--no-motions", "--no-figure",
                         "--scheduler", c.scheduler_address, "--out", str(out)])
    assert status == 0
    with open(out / "results.csv") as f:
        table = list(csv.DictReader(f))
    assert sorted((r["setting"], r["seed"]) for r in table) == [
        ("metric.k_config=0.5", "1"), ("metric.k_config=0.5", "2"),
        ("metric.k_config=2", "1"), ("metric.k_config=2", "2")]
    for k in ("0.5", "2"):
        plan = json.loads((out / "pylon6" / f"clustered@metric.k_config={k}" / "1" / "plan.json").read_text())
        assert plan["options"]["metric"]["k_config"] == float(k)


def test_bad_arguments_exit_2_with_a_message(capsys, tmp_path):
    assert sweep.main([SMALL, "--seeds", "3-1", "--out", str(tmp_path)]) == 2
    assert "--seeds" in capsys.readouterr().err
    assert sweep.main([SMALL, "--methods", "greedy", "--out", str(tmp_path)]) == 2
    assert "greedy" in capsys.readouterr().err
    assert sweep.main([SMALL, "--set", "metric.k_config", "--out", str(tmp_path)]) == 2
    assert sweep.main(["missing.yaml", "--out", str(tmp_path)]) == 2
    assert "missing.yaml" in capsys.readouterr().err


def test_seeds_and_settings_expand_to_every_combination():
    assert sweep.parse_seeds("1-3,7,2") == [1, 2, 3, 7]
    sets = sweep.parse_sets(["metric.k_config=0.5,0.7", "n_config=2,3"])
    assert sets == [{"metric.k_config": 0.5, "n_config": 2}, {"metric.k_config": 0.5, "n_config": 3},
                    {"metric.k_config": 0.7, "n_config": 2}, {"metric.k_config": 0.7, "n_config": 3}]
    assert sweep.parse_sets([]) == [{}]
