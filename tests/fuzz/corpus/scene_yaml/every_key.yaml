robot: {urdf: r.urdf, start: [0, 0, 0], fold: [1, 2]}
part: {mesh: p.stl, pose: {xyz: [1, 0, 0], quat: [1, 0, 0, 0]}, scale: 0.001}
tasks: {file: t.yaml, kind: pose}
obstacles:
  - {box: [1, 1, 1], name: b, pose: {rpy: [0, 0, 1]}}
  - {mesh: o.obj, scale: 2}
tool: {standoff: 0.1}
metric: {k_tasks: 1, k_config: 1, k_base: 1, arm: l2, profile: trapezoid, rotation: full, calibration: c.yaml}
isodata: {k_init: 2, n_min: 1, i_max: 5, sigma_max: 0.1, l_min: 0.2, p_max: 1, alpha: 0.5}
n_config: 3
seed: 7
planner: {ik_branches: 4, time_limit_s: 10, threads: 2, motion_feedback: 1}
