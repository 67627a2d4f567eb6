# Model metadata of the vendor-like test robot (format: models/tiago/tiago.yaml, models/README.md).
urdf: vendor_arm.urdf
tool_frame: tool_tip
package_path: ros_ws/src
inertia: repair
named_poses:
  home:
    forearm_joint: 0.3
