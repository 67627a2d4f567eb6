# A broken copy of ../pylon6/scene.yaml (an unknown key), for the sweep test of a failing task.
robot: {urdf: ../../../../models/tiago/tiago.urdf, tool_frame: tool_tip}
part: {mesh: ../../../../scenes/pylon/part.stl, pose: {xyz: [1.25, 0.1, 0], rpy: [0, 0, 0.1]}, scale: 1}
tasks: {file: ../pylon6/tasks.csv, kind: axis}
obstacles:
  - {name: stand_left, box: [0.1, 0.08, 0.8], pose: {xyz: [1.2, -0.45, 0.4]}}
  - {name: stand_right, box: [0.1, 0.08, 0.8], pose: {xyz: [1.2, 0.45, 0.4]}}
tool: {standoff: 0.12}
metric: {k_tasks: 0.3, k_config: 1.0, k_base: 0.5, arm: max}
isodata: {k_init: 1, n_min: 1, i_max: 20, sigma_max: 0.4, l_min: 0.3, p_max: 2, alpha: 0.2}
n_config: 2
seed: 1
planer: {threads: 1}   # misspelt on purpose: the sweep tests' failing task
