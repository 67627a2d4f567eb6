# Model metadata for models/tiago/tiago.urdf, read by manitour (planner/robot/model_info.h).
#
#   urdf: the URDF, relative to this file
#   tool_frame: the URDF link whose frame is the tool (X axis = approach direction)
#   tool: the tool the robot carries (issue 11; planner/robot/tool.h). A scene's tool.standoff is the
#     clearance of the working point from the task point (default 0.02 m), not of tool_frame.
#     working_point: where the tool works: {offset: m} along tool_frame's X axis, or {link: NAME} a
#       URDF link (rigidly attached to tool_frame, on its X axis) whose origin is the working point.
#     length: m, from the flange the tool is mounted on to the working point.
#   collision: the disabled-pairs file, relative to this file
#   base_joints: names of the three virtual planar joints of the mobile base (slide x, slide y, yaw)
#   named_poses: name -> {joint name: value (m or rad)}; joints not named stay at 0.
#     home: Menagerie's home keyframe and PAL's play_motion "home"; manitour's start and fold (tuck) pose.
#     Sources: the TIAGo reference notes (tiago_facts.md) sections 3 and 8.
#   Vendor robot descriptions (optional; models/README.md "Another robot"):
#   package_path: a folder or a list of folders (relative to this file) holding the packages of the
#     URDF's package:// URIs; searched before ROS_PACKAGE_PATH, AMENT_PREFIX_PATH and the folders
#     above the URDF. Default none.
#   inertia: repair | error - links whose mass or inertia no rigid body has (A + B < C, moments or
#     mass <= 0): repair them to the nearest valid inertia with one warning naming every such link,
#     or stop with one error naming all of them. Default repair.
urdf: tiago.urdf
tool_frame: tool_tip
# ---- tool (issue 11) ----
# The closed PAL gripper's fingertips: the finger boxes end 0.22 m from gripper_link, tool_tip (the
# grasping frame) is 0.12 m from it, so the fingertips are 0.10 m past tool_tip along the approach.
# Length: arm_tool_link (the flange, MoveIt's end-effector parent) -> grasping frame 0.150575 m
# (tiago_facts.md section 3, wrist-2017 + F/T sensor) + 0.10 m of fingers.
tool:
  working_point: {offset: 0.10}
  length: 0.250575
# ---- end of tool ----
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
