# %% [markdown]
# # manitour from Python: the pylon, end to end
#
# A notebook-style script (cells marked `# %%`, as Jupyter, VS Code and Spyder read them); CI
# runs it through ctest with `--out build/examples/pylon_notebook`. Run it by hand with
#
#     PYTHONPATH=build/python /usr/bin/python3 examples/pylon_notebook.py --out /tmp/pylon
#
# It loads a scene, plans it, looks at the plan, replays it in MuJoCo, and then builds a small
# pipeline of its own from the pieces (the C-space metric over the plan's configurations, solved
# with the GTSP solver), to check that it finds the tour the planner found.

# %%
import argparse
import os

import numpy as np

import manitour
from manitour import gtsp

ap = argparse.ArgumentParser()
ap.add_argument("--out", default="renders/pylon_notebook")
ap.add_argument("--scene", default="scenes/pylon/scene.yaml")
args, _ = ap.parse_known_args()
os.makedirs(args.out, exist_ok=True)

# %% [markdown]
# ## The scene: tasks, robot, part

# %%
scene = manitour.Scene.load(args.scene)
print(scene)
print(scene.robot, scene.part)
print("first task:", scene.tasks.names[0], "at", scene.tasks.positions[0], "m, approach",
      scene.tasks.axes[0])
print("metric constants:", scene.options["metric"])

# %% [markdown]
# ## A plan, with progress reports

# %%
stages = []
plan = manitour.plan(scene, seed=1, threads=1, progress=lambda *s: stages.append(s))
print(plan)
print("stages reported:", sorted({s[0] for s in stages}))
print("tour (task names):", [plan.task_names[t] for t in plan.tour_tasks[1:-1]])
print("base stops [x m, y m, yaw rad]:\n", np.round(plan.base_stops, 3))
print("unreached:", plan.unreached)
plan.save(os.path.join(args.out, "plan.json"))
assert plan.ok, plan.unreached

# %% [markdown]
# ## The tour over the part, from above

# %%
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(6, 4))
v = scene.part.vertices
ax.scatter(v[:, 0], v[:, 1], s=1, c="0.8", label="part")
p = scene.tasks.positions[plan.tour_tasks[1:-1]]
ax.plot(p[:, 0], p[:, 1], "-o", ms=3, label="tour")
ax.plot(plan.base_stops[:, 0], plan.base_stops[:, 1], "s", label="base stops")
ax.set_aspect("equal")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.legend()
fig.savefig(os.path.join(args.out, "tour.png"), dpi=80)

# %% [markdown]
# ## Replay in MuJoCo: collisions, tool errors, measured against predicted time

# %%
r = manitour.replay(plan, fast=True)
print(r)
print(f"max tool error {1000 * r.max_pose_error_m:.3f} mm")
worst = np.argmax(np.abs(r.leg_measured_s - r.leg_predicted_s))
print(f"largest leg difference: leg {worst} ({r.leg_kinds[worst]}): predicted "
      f"{r.leg_predicted_s[worst]:.3f} s, measured {r.leg_measured_s[worst]:.3f} s")
r.save(os.path.join(args.out, "replay.json"))
assert r.collisions == 0 and r.tasks_reached == r.tasks

# %% [markdown]
# ## A pipeline of one's own: the metric's matrix over the plan's configurations, solved as a GTSP
#
# The clusters are the tasks (plus the start configuration alone). The planner's own costs also see
# the ways around the part (a blocked fold or drive costs its detour), so its tour is the optimum of
# those costs; under the plain metric no tour beats this instance's optimum.

# %%
plain = manitour.plan(scene, seed=1, threads=1, motions=False, motion_feedback=0)
d = manitour.CspaceMetric(scene)
costs = d.pairwise(plain.configurations)
clusters = plain.configuration_tasks + 1  # start (-1) → cluster 0, task t → cluster t + 1
tour, cost, stats = gtsp.solve(costs, clusters, seed=1, max_iterations=2000)
exact = gtsp.solve_exact(costs, clusters)
print(f"own GTSP: {cost:.3f} s ({stats['iterations']} iterations); planner: "
      f"{plain.stats['tour_cost_s']:.3f} s; exact: {exact[1] if exact else 'too large'}")
q = plain.tour_configurations
planner_metric_cost = sum(d(q[i - 1], q[i]) for i in range(1, len(q)))
assert cost <= planner_metric_cost + 1e-6 * max(1.0, cost)
if exact:
    assert abs(cost - exact[1]) < 1e-6 * max(1.0, cost)
print("done:", sorted(os.listdir(args.out)))
