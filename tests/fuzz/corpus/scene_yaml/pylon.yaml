# manitour scene 'pylon', written by `manitour scene generate pylon`.
# Engine-pylon-like beam, 1.5 m long, tapered at one end, on two legs; 18 holes (2 x 9) on the vertical face toward the robot, all with the same orientation.
# Keys, units and defaults: planner/scene/README.md. Task coordinates are in the part frame.
# robot.start and robot.fold are left to the model's defaults (origin, home pose).
robot: {urdf: ../../models/tiago/tiago.urdf, tool_frame: tool_tip}
part: {mesh: part.stl, pose: {xyz: [1.2, 0, 0], rpy: [0, 0, 0]}, scale: 1}
tasks: {file: tasks.csv, kind: axis}
obstacles:   # world frame, boxes by full side lengths (m)
  - {name: stand_left, box: [0.1, 0.08, 0.8], pose: {xyz: [1.2, -0.45, 0.4]}}
  - {name: stand_right, box: [0.1, 0.08, 0.8], pose: {xyz: [1.2, 0.45, 0.4]}}
tool: {standoff: 0.12}   # m; the fingertips reach 0.10 m past tool_tip
metric: {k_tasks: 0.3, k_config: 1.0, k_base: 0.5, arm: max}
isodata: {k_init: 1, n_min: 1, i_max: 20, sigma_max: 0.4, l_min: 0.3, p_max: 2, alpha: 0.2}
n_config: 2
seed: 1
