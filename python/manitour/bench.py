"""Benchmarks of the Python layer (issue 13's goals), reported as figures and ratios, never as
pass/fail:

    python3 -m manitour.bench overhead [--repeats 3]     # binding overhead against the command
    python3 -m manitour.bench sweep [--seeds 1-4] …      # sweep speed-up, 2 workers against 1

`overhead`: gtsp.solve on a 1,000-vertex cost matrix (200 clusters, a fixed number of iterations)
against `manitour gtsp solve` on the same instance, and manitour.plan on the pylon against
`manitour plan` (same seed, one thread); the medians of interleaved repeats. `sweep`: the same
sweep on a LocalCluster of 1 and of 2 worker processes, its wall time and whether the plans (and
replays) are identical.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _manitour_binary() -> str:
    for c in (os.environ.get("MANITOUR_BINARY_DIR", ""), "build"):
        p = Path(c) / "manitour"
        if c and p.exists():
            return str(p)
    found = shutil.which("manitour")
    if not found:
        raise SystemExit("manitour.bench: error: no manitour command (set MANITOUR_BINARY_DIR)")
    return found


def overhead(repeats: int, scene: str) -> dict:
    import numpy as np

    import manitour
    from manitour import gtsp

    exe = _manitour_binary()
    rng = np.random.default_rng(1)
    n, m = 1000, 200
    xy = rng.uniform(0, 10000, size=(n, 2))
    costs = np.rint(np.linalg.norm(xy[:, None, :] - xy[None, :, :], axis=2))
    clusters = np.concatenate([np.arange(m), rng.integers(0, m, size=n - m)])
    tmp = Path(tempfile.mkdtemp(prefix="manitour-bench-"))
    inst = gtsp.Instance(costs, clusters)
    gtsp.write(inst, str(tmp / "r1000.gtsp"), name="r1000")
    iters = 3000
    py_t, cli_t, py_solve, cli_solve, same = [], [], [], [], True
    for _ in range(repeats):
        t0 = time.perf_counter()
        tour, cost, stats = gtsp.solve(costs, clusters, seed=1, max_iterations=iters, time_limit=600)
        py_t.append(time.perf_counter() - t0)
        py_solve.append(stats["time_s"])
        t0 = time.perf_counter()
        out = subprocess.run([exe, "gtsp", "solve", str(tmp / "r1000.gtsp"), "--seed", "1",
                              "--max-iterations", str(iters), "--time-limit", "600", "--json"],
                             capture_output=True, text=True, check=True).stdout
        cli_t.append(time.perf_counter() - t0)
        j = json.loads(out)
        cli_solve.append(j["time_s"])
        same &= j["cost"] == cost
    plan_py, plan_cli, plan_same, in_py, in_cli = [], [], True, [], []
    s = manitour.Scene.load(scene)
    for _ in range(repeats):
        t0 = time.perf_counter()
        p = manitour.plan(s, seed=1, threads=1)
        plan_py.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        subprocess.run([exe, "plan", scene, "--seed", "1", "--threads", "1", "--out", str(tmp / "p"),
                        "--json"], capture_output=True, text=True, check=True)
        plan_cli.append(time.perf_counter() - t0)
        cli = json.loads((tmp / "p" / "plan.json").read_text())
        mine = p.to_dict()
        in_py.append(mine["stats"]["time_s"]["total"])
        in_cli.append(cli["stats"]["time_s"]["total"])
        for j in (cli, mine):
            j["stats"].pop("time_s")
        plan_same &= cli == mine
    shutil.rmtree(tmp)
    med = statistics.median
    return {
        "gtsp": {"vertices": n, "clusters": m, "iterations": iters,
                 "python_wall_s": med(py_t), "cli_wall_s": med(cli_t),
                 "python_solve_s": med(py_solve), "cli_solve_s": med(cli_solve),
                 "solve_ratio": med(py_solve) / med(cli_solve),
                 "wall_ratio": med(py_t) / med(cli_t), "same_cost": same},
        "plan": {"scene": scene, "python_wall_s": med(plan_py), "cli_wall_s": med(plan_cli),
                 "wall_ratio": med(plan_py) / med(plan_cli), "same_plan": plan_same,
                 "python_plan_time_s": med(in_py), "cli_plan_time_s": med(in_cli),
                 "plan_time_ratio": med(in_py) / med(in_cli),
                 "note": "the command's wall time includes starting the process and loading the scene; "
                         "the Python call's does not"},
        "repeats": repeats,
    }


def sweep_speedup(scenes, seeds, methods, replay, motions) -> dict:
    from manitour import sweep

    out = {}
    digests = {}
    for workers in (1, 2):
        d = Path(tempfile.mkdtemp(prefix=f"manitour-sweep-{workers}-"))
        client, cluster = sweep.make_client(None, workers)
        try:
            client.run(lambda: None)  # the workers are up before the clock starts
            tasks = sweep.make_tasks(scenes, methods, seeds, [{}], d, replay=replay, motions=motions)
            t0 = time.perf_counter()
            rows = sweep.run_sweep(tasks, d, client, show_progress=False, figure=False)
            out[f"wall_s_{workers}_workers"] = time.perf_counter() - t0
        finally:
            client.close()
            cluster.close()
        digests[workers] = sorted((r["dir"].replace(str(d), ""), r["plan_digest"],
                                   r["measured_time_s"], r["collisions"]) for r in rows)
        out["tasks"] = len(rows)
        out["failed"] = sum(r["status"] != "ok" for r in rows)
        shutil.rmtree(d)
    out["speedup"] = out["wall_s_1_workers"] / out["wall_s_2_workers"]
    out["identical"] = digests[1] == digests[2]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m manitour.bench", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    o = sub.add_parser("overhead")
    o.add_argument("--repeats", type=int, default=3)
    o.add_argument("--scene", default="scenes/pylon/scene.yaml")
    s = sub.add_parser("sweep")
    s.add_argument("scenes", nargs="*", default=["scenes/pylon/scene.yaml"])
    s.add_argument("--seeds", default="1-4")
    s.add_argument("--methods", default="clustered,two-stage,naive")
    s.add_argument("--replay", action="store_true")
    s.add_argument("--no-motions", action="store_true")
    args = ap.parse_args(argv)
    if args.what == "overhead":
        result = overhead(args.repeats, args.scene)
    else:
        from manitour.sweep import parse_seeds
        result = sweep_speedup([str(Path(x).resolve()) for x in args.scenes], parse_seeds(args.seeds),
                               args.methods.split(","), args.replay, not args.no_motions)
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    from manitour.bench import main as _main
    sys.exit(_main())
