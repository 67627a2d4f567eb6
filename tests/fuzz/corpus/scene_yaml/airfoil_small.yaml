# manitour scene 'airfoil-small', written by `manitour scene generate airfoil-small`.
# NACA 2412 wing section, chord 0.50 m, span 2.00 m, pitched 60 deg, cut by a vertical back face; holes on the inclined upper face (12 x 24) and on the vertical face (2 x 24), reduced to a subset of 40 for CI.
# Keys, units and defaults: planner/scene/README.md. Task coordinates are in the part frame.
# robot.start and robot.fold are left to the model's defaults (origin, home pose).
robot: {urdf: ../../models/tiago/tiago.urdf, tool_frame: tool_tip}
part: {mesh: part.stl, pose: {xyz: [1.3, 0, 0.87], rpy: [0, 1.0471975511965976, 3.141592653589793]}, scale: 1}
tasks: {file: tasks.csv, kind: axis}
obstacles:   # world frame, boxes by full side lengths (m)
  - {name: stand_left, box: [0.1, 0.08, 0.559], pose: {xyz: [1.199, -0.6, 0.2795]}}
  - {name: stand_right, box: [0.1, 0.08, 0.559], pose: {xyz: [1.199, 0.6, 0.2795]}}
tool: {standoff: 0.12}   # m; the fingertips reach 0.10 m past tool_tip
metric: {k_tasks: 0.3, k_config: 1.0, k_base: 0.5, arm: max}
isodata: {k_init: 4, n_min: 1, i_max: 20, sigma_max: 0.25, l_min: 0.3, p_max: 2, alpha: 0.2}
n_config: 2
seed: 1
