# Model metadata for models/tiago/tiago.urdf, read by manitour (planner/robot/model_info.h).
#
#   urdf: the URDF, relative to this file
#   tool_frame: the URDF link whose frame is the tool (X axis = approach direction)
#   collision: the disabled-pairs file, relative to this file
#   base_joints: names of the three virtual planar joints of the mobile base (slide x, slide y, yaw)
#   named_poses: name -> {joint name: value (m or rad)}; joints not named stay at 0.
#     home: Menagerie's home keyframe and PAL's play_motion "home"; manitour's start and fold (tuck) pose.
#     Sources: the TIAGo reference notes (tiago_facts.md) sections 3 and 8.
urdf: tiago.urdf
tool_frame: tool_tip
collision: tiago.collision.yaml
base_joints: [base_x, base_y, base_yaw]
named_poses:
  home:
    torso_lift_joint: 0.15
    arm_1_joint: 0.20
    arm_2_joint: -1.34
    arm_3_joint: -0.20
    arm_4_joint: 1.94
    arm_5_joint: -1.57
    arm_6_joint: 1.37
    arm_7_joint: 0.0
  prepare_grasp:
    torso_lift_joint: 0.34
    arm_1_joint: 0.20
    arm_2_joint: -1.34
    arm_3_joint: -0.20
    arm_4_joint: 1.94
    arm_5_joint: -1.57
    arm_6_joint: 1.37
    arm_7_joint: 0.0
  unfold_arm:
    torso_lift_joint: 0.30
    arm_1_joint: 0.21
    arm_2_joint: -0.2
    arm_3_joint: -2.2
    arm_4_joint: 1.15
    arm_5_joint: -1.57
    arm_6_joint: 0.2
    arm_7_joint: 0.0
  reach_max:
    torso_lift_joint: 0.35
    arm_1_joint: 0.9
    arm_2_joint: 1.0
    arm_3_joint: -3.45
    arm_4_joint: 0.45
    arm_5_joint: 2.05
    arm_6_joint: 1.0
    arm_7_joint: 0.0
