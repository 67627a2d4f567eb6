"""Sweeps: every combination of scenes × methods × seeds × parameter settings, planned (and
replayed) as tasks on Dask distributed.

    python3 -m manitour.sweep scenes/pylon/scene.yaml scenes/airfoil-small/scene.yaml \\
        --seeds 1-10 --methods clustered,two-stage --replay \\
        --set metric.k_config=0.5,0.7 --out sweeps/study1

By default the tasks run on a LocalCluster of this machine (one worker process per core, one task
at a time per worker); `--scheduler tcp://HOST:PORT` sends them to an existing Dask cluster
(python/README.md shows how to start one by hand, on Slurm or on Kubernetes).

Each task writes DIR/<scene>/<method>[@key=value,…]/<seed>/plan.json (and replay.json with
--replay) and result.json (its row of the table), all atomically; a run skips the tasks whose
result.json exists, so an interrupted sweep resumes where it stopped. A task that fails is recorded
(error.json, and its row with status "error") and never stops the others; the next run retries it.
The table of every combination goes to DIR/results.csv and DIR/results.json, and a summary figure
to DIR/summary.png (execution time per method and seed, planning time, configurations).
"""
from __future__ import annotations

import argparse
import csv
import functools
import hashlib
import itertools
import json
import logging
import os
import socket
import sys
import time
import traceback
from pathlib import Path

# Columns of results.csv, in order; a row has every key (None when it does not apply).
COLUMNS = [
    "scene", "method", "seed", "setting", "status", "error", "skipped",
    "tasks", "unreached_tasks", "fictitious_tasks", "base_candidates", "configurations",
    "base_stops", "tour_cost_s", "tour_optimal", "motion_time_s", "motion_failures",
    "plan_time_s", "plan_wall_s",
    "collisions", "tasks_reached", "predicted_time_s", "measured_time_s", "max_pose_error_m",
    "replay_wall_s", "execution_time_s", "plan_digest", "worker", "task_wall_s", "dir",
]


# ---- The combinations -------------------------------------------------------------------------------

def parse_seeds(text: str) -> list[int]:
    """'1-10' → 1 … 10; '1,3,7-9' → 1, 3, 7, 8, 9. Raises ValueError naming the bad part."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part:
                lo, hi = part.split("-", 1)
                a, b = int(lo), int(hi)
                if b < a:
                    raise ValueError
                seeds.extend(range(a, b + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            raise ValueError(f"--seeds: expected N, N-M or a comma list of them, found '{part}'") from None
    if any(s < 1 for s in seeds):
        raise ValueError("--seeds: seeds are positive integers")
    return list(dict.fromkeys(seeds))


def _scalar(text: str):
    """A --set value as YAML would read it: int, float, true/false, else the string."""
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def parse_sets(items: list[str]) -> list[dict]:
    """['metric.k_config=0.5,0.7', 'n_config=2,3'] → the Cartesian product of the settings, as
    dicts {key: value}; [{}] when there are none."""
    axes = []
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not key or not values.strip():
            raise ValueError(f"--set: expected KEY=V1[,V2…], found '{item}'")
        axes.append([(key, _scalar(v.strip())) for v in values.split(",")])
    return [dict(combo) for combo in itertools.product(*axes)]


def setting_label(setting: dict) -> str:
    """'metric.k_config=0.5,n_config=2' ('' for the scene's own parameters)."""
    return ",".join(f"{k}={v}" for k, v in setting.items())


def scene_names(scenes: list[str]) -> list[str]:
    """Short names for the scenes' folders in DIR: the folder of each scene file (scenes/pylon/
    scene.yaml → pylon), with the file's stem added when two would collide."""
    names = [Path(s).resolve().parent.name for s in scenes]
    out = []
    for s, n in zip(scenes, names):
        if names.count(n) > 1:
            n = f"{n}-{Path(s).stem}"
        out.append(n)
    if len(set(out)) != len(out):
        raise ValueError("scenes: two scene files have the same folder and name")
    return out


def make_tasks(scenes, methods, seeds, settings, out, *, replay=False, motions=True,
               motion_feedback=None, threads=1, video=False) -> list[dict]:
    """One task description (plain data, sent to the workers) per combination."""
    tasks = []
    for scene, name in zip(scenes, scene_names(scenes)):
        for method, setting, seed in itertools.product(methods, settings, seeds):
            label = setting_label(setting)
            folder = method + (f"@{label}" if label else "")
            tasks.append({
                "scene": scene, "scene_name": name, "method": method, "seed": seed,
                "setting": setting, "setting_label": label,
                "dir": str(Path(out) / name / folder / str(seed)),
                "replay": replay, "video": video, "motions": motions,
                "motion_feedback": motion_feedback, "threads": threads,
            })
    return tasks


# ---- One task (runs on a worker) -------------------------------------------------------------------

def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


@functools.lru_cache(maxsize=8)
def _scene(path: str):
    """A worker keeps its loaded scenes (the geometry is built once per process)."""
    import manitour
    return manitour.Scene.load(path)


def plan_digest(plan_json: dict) -> str:
    """SHA-256 of a plan.json without its timings (stats.time_s): equal digests, equal plans."""
    j = json.loads(json.dumps(plan_json))
    j.get("stats", {}).pop("time_s", None)
    return hashlib.sha256(json.dumps(j, sort_keys=True).encode()).hexdigest()[:16]


def _row(task: dict) -> dict:
    row = dict.fromkeys(COLUMNS)
    row.update(scene=task["scene_name"], method=task["method"], seed=task["seed"],
               setting=task["setting_label"], dir=task["dir"], skipped=False)
    return row


def run_task(task: dict) -> dict:
    """Plans (and replays) one combination into task['dir']; returns its row. Never raises: a
    failure is the row's status 'error' with the message, also written to error.json."""
    d = Path(task["dir"])
    done = d / "result.json"
    if done.exists():
        row = json.loads(done.read_text())
        row["skipped"] = True
        return row
    row = _row(task)
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    t_start = time.perf_counter()
    try:
        import manitour
        d.mkdir(parents=True, exist_ok=True)
        scene = _scene(task["scene"])
        if task["setting"]:
            scene = scene.with_overrides(task["setting"])
        t0 = time.perf_counter()
        p = manitour.plan(scene, method=task["method"], seed=task["seed"], threads=task["threads"],
                          motions=task["motions"], motion_feedback=task["motion_feedback"])
        row["plan_wall_s"] = time.perf_counter() - t0
        p.save(str(d / "plan.json"))
        s = p.stats
        row.update(tasks=s["tasks"], unreached_tasks=len(p.unreached),
                   fictitious_tasks=s["fictitious_tasks"], base_candidates=s["base_candidates"],
                   configurations=s["configurations"], base_stops=s["base_stops"],
                   tour_cost_s=s["tour_cost_s"], tour_optimal=s["tour_optimal"],
                   motion_time_s=s["motion_time_s"], motion_failures=len(p.motion_failures),
                   plan_time_s=s["time_s"]["total"], plan_digest=plan_digest(p.to_dict()),
                   execution_time_s=s["motion_time_s"])
        if task["replay"]:
            r = manitour.replay(p, video=str(d / "video.mp4") if task["video"] else None,
                                fast=True)
            r.save(str(d / "replay.json"))
            row.update(collisions=r.collisions, tasks_reached=r.tasks_reached,
                       predicted_time_s=r.predicted_time_s, measured_time_s=r.measured_time_s,
                       max_pose_error_m=r.max_pose_error_m, replay_wall_s=r.wall_s,
                       execution_time_s=r.measured_time_s)
        row["status"] = "ok"
        row["task_wall_s"] = time.perf_counter() - t_start
        _write_atomic(done, json.dumps(row, indent=1) + "\n")
        if (d / "error.json").exists():
            (d / "error.json").unlink()
    except Exception as e:  # a failing task is recorded, never fatal
        row["status"] = "error"
        row["error"] = f"{type(e).__name__}: {e}"
        try:
            d.mkdir(parents=True, exist_ok=True)
            _write_atomic(d / "error.json", json.dumps(
                {"error": row["error"], "traceback": traceback.format_exc()}, indent=1) + "\n")
        except OSError:
            pass
    return row


# ---- The sweep -------------------------------------------------------------------------------------

def write_table(rows: list[dict], out: Path) -> None:
    """DIR/results.csv and DIR/results.json, atomically; the rows sorted by scene, method, setting,
    seed."""
    rows = sorted(rows, key=lambda r: (r["scene"], r["method"], r["setting"], r["seed"]))
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / f".results.csv.{os.getpid()}.tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in COLUMNS})
    os.replace(tmp, out / "results.csv")
    _write_atomic(out / "results.json", json.dumps({"format": "manitour-sweep", "version": 1,
                                                    "rows": rows}, indent=1) + "\n")


def write_figure(rows: list[dict], path: Path) -> bool:
    """Summary figure: per scene (columns), execution time (measured with --replay, else predicted),
    planning time and configurations (rows) per seed, one bar per method and setting. False when
    no row succeeded."""
    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return False
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenes = sorted({r["scene"] for r in ok})
    series = sorted({(r["method"], r["setting"]) for r in ok})
    seeds = sorted({r["seed"] for r in ok})
    metrics = [("execution_time_s", "execution time (s)"), ("plan_time_s", "planning time (s)"),
               ("configurations", "configurations")]
    fig, axes = plt.subplots(len(metrics), len(scenes), figsize=(4.5 * len(scenes) + 1, 8),
                             squeeze=False)
    width = 0.8 / len(series)
    for col, scene in enumerate(scenes):
        for row_i, (key, label) in enumerate(metrics):
            ax = axes[row_i][col]
            for k, (method, setting) in enumerate(series):
                by_seed = {r["seed"]: r[key] for r in ok if r["scene"] == scene
                           and r["method"] == method and r["setting"] == setting}
                xs = [i + (k - (len(series) - 1) / 2) * width for i, s in enumerate(seeds) if s in by_seed]
                ys = [by_seed[s] for s in seeds if s in by_seed]
                name = method + (f" ({setting})" if setting else "")
                ax.bar(xs, ys, width, label=name)
            ax.set_xticks(range(len(seeds)))
            ax.set_xticklabels([str(s) for s in seeds])
            if row_i == 0:
                ax.set_title(scene)
            if row_i == len(metrics) - 1:
                ax.set_xlabel("seed")
            if col == 0:
                ax.set_ylabel(label)
    axes[0][0].legend(fontsize="small")
    fig.tight_layout()
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.png")
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)
    return True


def run_sweep(tasks: list[dict], out, client, *, show_progress=None, figure=True) -> list[dict]:
    """Runs every task on the Dask `client` (finished tasks are skipped on the client, without a
    round trip), writes the table and the figure, and returns the rows."""
    out = Path(out)
    rows, todo = [], []
    for t in tasks:
        done = Path(t["dir"]) / "result.json"
        if done.exists():
            r = json.loads(done.read_text())
            r["skipped"] = True
            rows.append(r)
        else:
            todo.append(t)
    if todo:
        keys = [f"manitour-{t['scene_name']}-{t['method']}-{t['setting_label']}-{t['seed']}-"
                f"{hashlib.sha1(t['dir'].encode()).hexdigest()[:8]}" for t in todo]
        futures = client.map(run_task, todo, key=keys, pure=False)
        if show_progress is None:
            show_progress = sys.stderr.isatty()
        if show_progress:
            from dask.distributed import progress
            progress(futures)
            print(file=sys.stderr)
        rows.extend(client.gather(futures))
    write_table(rows, out)
    if figure:
        write_figure(rows, out / "summary.png")
    return rows


def make_client(scheduler: str | None, workers: int | None):
    """A Client of the cluster at `scheduler`, or of a new LocalCluster with `workers` processes
    (default: one per core) of one thread each. Returns (client, cluster or None)."""
    from dask.distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python3 -m manitour.sweep",
        description="Plans (and replays) every combination of scenes × methods × seeds × settings "
                    "on Dask distributed; writes DIR/<scene>/<method>/<seed>/, DIR/results.csv, "
                    "DIR/results.json and DIR/summary.png. Finished tasks are skipped.")
    ap.add_argument("scenes", nargs="+", metavar="SCENE", help="scene files (scene.yaml)")
    ap.add_argument("--seeds", default="1", help="seeds: N, N-M or a comma list (default 1)")
    ap.add_argument("--methods", default="clustered",
                    help="comma list of clustered, naive, two-stage (default clustered)")
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=V1[,V2…]",
                    help="scene parameter values to sweep, e.g. metric.k_config=0.5,0.7 "
                         "(repeatable; the combinations are the Cartesian product)")
    ap.add_argument("--replay", action="store_true", help="replay every plan in MuJoCo")
    ap.add_argument("--video", action="store_true", help="with --replay: write video.mp4 too")
    ap.add_argument("--no-motions", action="store_true", help="skip motion planning (step 9)")
    ap.add_argument("--motion-feedback", type=int, default=None,
                    help="GTSP re-solves with planned arc durations (default: the scene's)")
    ap.add_argument("--threads", type=int, default=1,
                    help="planner threads per task (default 1: one task per core)")
    ap.add_argument("--out", required=True, metavar="DIR", help="output folder")
    ap.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                    help="an existing Dask scheduler (default: a LocalCluster on this machine)")
    ap.add_argument("--workers", type=int, default=None,
                    help="LocalCluster worker processes (default: one per core)")
    ap.add_argument("--no-figure", action="store_true", help="do not draw summary.png")
    args = ap.parse_args(argv)

    try:
        seeds = parse_seeds(args.seeds)
        methods = [m.strip() for m in args.methods.split(",") if m.strip()]
        for m in methods:
            if m not in ("clustered", "naive", "two-stage"):
                raise ValueError(f"--methods: expected clustered, naive or two-stage, found '{m}'")
        settings = parse_sets(args.sets)
        for s in args.scenes:
            if not Path(s).is_file():
                raise ValueError(f"{s}: no such scene file")
        if args.video and not args.replay:
            raise ValueError("--video needs --replay")
        # Absolute paths: workers on other machines (sharing the file system) or started in
        # another folder find the same files.
        scenes = [str(Path(s).resolve()) for s in args.scenes]
        out_dir = str(Path(args.out).resolve())
        tasks = make_tasks(scenes, methods, seeds, settings, out_dir, replay=args.replay,
                           motions=not args.no_motions, motion_feedback=args.motion_feedback,
                           threads=args.threads, video=args.video)
    except ValueError as e:
        print(f"manitour.sweep: error: {e}", file=sys.stderr)
        return 2

    t0 = time.perf_counter()
    client, cluster = make_client(args.scheduler, args.workers)
    try:
        workers = len(client.scheduler_info()["workers"])
        print(f"manitour.sweep: {len(tasks)} task(s) on {workers} worker(s) "
              f"({args.scheduler or 'LocalCluster'})", file=sys.stderr)
        rows = run_sweep(tasks, out_dir, client, figure=not args.no_figure)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    failed = [r for r in rows if r["status"] != "ok"]
    skipped = sum(1 for r in rows if r.get("skipped"))
    print(f"manitour.sweep: {len(rows) - len(failed)} ok ({skipped} skipped as finished), "
          f"{len(failed)} failed, {time.perf_counter() - t0:.1f} s; wrote {args.out}/results.csv",
          file=sys.stderr)
    for r in failed:
        print(f"  failed: {r['scene']} {r['method']} {r['setting']} seed {r['seed']}: {r['error']}",
              file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    # Through the package, so that the workers unpickle manitour.sweep.run_task, not __main__'s.
    from manitour.sweep import main as _main
    sys.exit(_main())
