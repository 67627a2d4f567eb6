<?xml version="1.0"?>
<!-- A vendor-like robot description (tests/data/vendor_robot/README.md): meshes through package://,
     COLLADA collision and visual meshes, and invalid inertias on four links:
       shoulder_link  principal moments violate A + B >= C (0.001 + 0.001 < 0.005)
       upper_arm_link a negative diagonal moment (ixx = -0.01)
       forearm_link   zero mass
       wrist_link     products of inertia that make the principal moments violate A + B >= C
     base_link and tool_tip are valid. At the neutral pose upper_arm_link dips 2 cm into base_link. -->
<robot name="vendor_arm">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.17"/>
      <mass value="20"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://vendor_arm_description/meshes/base.dae"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://vendor_arm_description/meshes/base.dae"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0.1 0 0.30" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="1.5"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://vendor_arm_description/meshes/shoulder.dae"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://vendor_arm_description/meshes/shoulder.dae"/></geometry>
    </collision>
  </link>

  <joint name="upper_arm_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" effort="40" velocity="1.2"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.14"/>
      <mass value="2.0"/>
      <inertia ixx="-0.01" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://vendor_arm_description/meshes/upper_arm.dae"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://vendor_arm_description/meshes/upper_arm.dae"/></geometry>
    </collision>
  </link>

  <joint name="forearm_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="20" velocity="1.8"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://vendor_arm_description/meshes/forearm.dae"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://vendor_arm_description/meshes/forearm.dae"/></geometry>
    </collision>
  </link>

  <joint name="wrist_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="2.5"/>
  </joint>
  <link name="wrist_link">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0.0009" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://vendor_arm_description/meshes/wrist.dae"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://vendor_arm_description/meshes/wrist.dae"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="wrist_link"/>
    <child link="tool_tip"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
