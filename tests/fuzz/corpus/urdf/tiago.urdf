<?xml version="1.0"?>
<!--
  PAL Robotics TIAGo (single arm, wrist-2017, Schunk F/T sensor, PAL gripper), the variant of
  MuJoCo Menagerie's pal_tiago model. Authored for manitour from the TIAGo reference notes (tiago_facts.md):
  joint origins, axes, limits and velocities from section 2, masses and inertias from section 7
  (wrist-2017 values for arm_5..arm_7), collision and visual geometry as primitives sized from
  section 6. Wheels, casters, antennas and the laser are fixed links: the planner and the
  simulator move the base with virtual planar joints (base_x, base_y, base_yaw).
  See models/README.md for what is simplified.
-->
<robot name="tiago">

  <material name="white"><color rgba="0.90 0.90 0.90 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="dark"><color rgba="0.20 0.20 0.22 1"/></material>
  <material name="orange"><color rgba="0.95 0.50 0.10 1"/></material>

  <!-- ===================================== base (PMB2) ===================================== -->
  <link name="base_footprint"/>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="-1.06e-6 1.09e-6 3.87e-5" rpy="0 0 0"/>
      <mass value="28.26649"/>
      <inertia ixx="0.465409" ixy="0.002160" ixz="-0.001760" iyy="0.483193" iyz="-0.000656" izz="0.550940"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><cylinder radius="0.269" length="0.295"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><cylinder radius="0.269" length="0.295"/></geometry>
    </collision>
  </link>

  <!-- Wheels: fixed (the base is moved by virtual planar joints). Link z = spin axis = base y. -->
  <joint name="wheel_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.2022 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 -0.00207" rpy="0 0 0"/>
      <mass value="1.82362"/>
      <inertia ixx="0.004997" ixy="0" ixz="0" iyy="0.004997" iyz="0" izz="0.008392"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0985" length="0.040"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0985" length="0.040"/></geometry>
    </collision>
  </link>

  <joint name="wheel_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.2022 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0.00207" rpy="0 0 0"/>
      <mass value="1.82362"/>
      <inertia ixx="0.004997" ixy="0" ixz="0" iyy="0.004997" iyz="0" izz="0.008392"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0985" length="0.040"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0985" length="0.040"/></geometry>
    </collision>
  </link>

  <!-- Casters: swivel link (caster_*_1) and wheel link (caster_*_2), all fixed. -->
  <joint name="caster_front_right_1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_right_1_link"/>
    <origin xyz="0.1695 -0.102 -0.0335" rpy="0 0 0"/>
  </joint>
  <link name="caster_front_right_1_link">
    <inertial>
      <origin xyz="-0.00635 0.00005 -0.02038" rpy="0 0 0"/>
      <mass value="0.05145"/>
      <inertia ixx="1.513e-5" ixy="0" ixz="0" iyy="1.309e-5" iyz="0" izz="1.198e-5"/>
    </inertial>
  </link>
  <joint name="caster_front_right_2_joint" type="fixed">
    <parent link="caster_front_right_1_link"/>
    <child link="caster_front_right_2_link"/>
    <origin xyz="-0.016 0 -0.040" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_front_right_2_link">
    <inertial>
      <mass value="0.08856"/>
      <inertia ixx="1.075e-5" ixy="0" ixz="0" iyy="1.541e-5" iyz="0" izz="1.075e-5"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <joint name="caster_front_left_1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_left_1_link"/>
    <origin xyz="0.1695 0.102 -0.0335" rpy="0 0 0"/>
  </joint>
  <link name="caster_front_left_1_link">
    <inertial>
      <origin xyz="-0.00635 0.00005 -0.02038" rpy="0 0 0"/>
      <mass value="0.05145"/>
      <inertia ixx="1.513e-5" ixy="0" ixz="0" iyy="1.309e-5" iyz="0" izz="1.198e-5"/>
    </inertial>
  </link>
  <joint name="caster_front_left_2_joint" type="fixed">
    <parent link="caster_front_left_1_link"/>
    <child link="caster_front_left_2_link"/>
    <origin xyz="-0.016 0 -0.040" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_front_left_2_link">
    <inertial>
      <mass value="0.08856"/>
      <inertia ixx="1.075e-5" ixy="0" ixz="0" iyy="1.541e-5" iyz="0" izz="1.075e-5"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <joint name="caster_back_right_1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_right_1_link"/>
    <origin xyz="-0.1735 -0.102 -0.0335" rpy="0 0 0"/>
  </joint>
  <link name="caster_back_right_1_link">
    <inertial>
      <origin xyz="-0.00635 0.00005 -0.02038" rpy="0 0 0"/>
      <mass value="0.05145"/>
      <inertia ixx="1.513e-5" ixy="0" ixz="0" iyy="1.309e-5" iyz="0" izz="1.198e-5"/>
    </inertial>
  </link>
  <joint name="caster_back_right_2_joint" type="fixed">
    <parent link="caster_back_right_1_link"/>
    <child link="caster_back_right_2_link"/>
    <origin xyz="-0.016 0 -0.040" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_back_right_2_link">
    <inertial>
      <mass value="0.08856"/>
      <inertia ixx="1.075e-5" ixy="0" ixz="0" iyy="1.541e-5" iyz="0" izz="1.075e-5"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <joint name="caster_back_left_1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_left_1_link"/>
    <origin xyz="-0.1735 0.102 -0.0335" rpy="0 0 0"/>
  </joint>
  <link name="caster_back_left_1_link">
    <inertial>
      <origin xyz="-0.00635 0.00005 -0.02038" rpy="0 0 0"/>
      <mass value="0.05145"/>
      <inertia ixx="1.513e-5" ixy="0" ixz="0" iyy="1.309e-5" iyz="0" izz="1.198e-5"/>
    </inertial>
  </link>
  <joint name="caster_back_left_2_joint" type="fixed">
    <parent link="caster_back_left_1_link"/>
    <child link="caster_back_left_2_link"/>
    <origin xyz="-0.016 0 -0.040" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_back_left_2_link">
    <inertial>
      <mass value="0.08856"/>
      <inertia ixx="1.075e-5" ixy="0" ixz="0" iyy="1.541e-5" iyz="0" izz="1.075e-5"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <!-- Antennas (cylinders 0.17 m tall on the back of the base) and the laser frame. -->
  <joint name="base_antenna_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_right_link"/>
    <origin xyz="-0.201 -0.1062 0.195" rpy="0 0 0"/>
  </joint>
  <link name="base_antenna_right_link">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.4e-5" ixy="0" ixz="0" iyy="2.4e-5" iyz="0" izz="1.0e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="base_antenna_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_left_link"/>
    <origin xyz="-0.201 0.1062 0.195" rpy="0 0 0"/>
  </joint>
  <link name="base_antenna_left_link">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.4e-5" ixy="0" ixz="0" iyy="2.4e-5" iyz="0" izz="1.0e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_laser_link"/>
    <origin xyz="0.202 0 -0.004" rpy="0 0 0"/>
  </joint>
  <link name="base_laser_link"/>

  <!-- ===================================== torso ===================================== -->
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>
  <link name="torso_fixed_link">
    <inertial>
      <origin xyz="0.02435 -0.00464 0.159" rpy="0 0 0"/>
      <mass value="14.0136"/>
      <inertia ixx="0.383411" ixy="0.000364" ixz="-0.024389" iyy="0.405773" iyz="-0.000782" izz="0.076998"/>
    </inertial>
    <visual>
      <origin xyz="0.085 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.40 0.25 0.04"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.10"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.085 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.40 0.25 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.10"/></geometry>
    </collision>
  </link>

  <joint name="torso_fixed_column_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_column_link"/>
    <origin xyz="-0.062 0 0.195" rpy="0 0 0"/>
  </joint>
  <link name="torso_fixed_column_link">
    <inertial>
      <origin xyz="0 0 0.275" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.0e-4" ixy="0" ixz="0" iyy="1.0e-4" iyz="0" izz="1.0e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.275" rpy="0 0 0"/>
      <geometry><box size="0.18 0.20 0.55"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.275" rpy="0 0 0"/>
      <geometry><box size="0.23 0.23 0.55"/></geometry>
    </collision>
  </link>

  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.35" effort="2000" velocity="0.07"/>
    <dynamics damping="1000"/>
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="0.04361 -0.00116 -0.17334" rpy="0 0 0"/>
      <mass value="6.93198"/>
      <inertia ixx="0.24487" ixy="-0.001456" ixz="-0.009742" iyy="0.249269" iyz="0.008281" izz="0.090395"/>
    </inertial>
    <visual>
      <origin xyz="-0.023 0 -0.2335" rpy="0 0 0"/>
      <geometry><box size="0.280 0.335 0.467"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.1595 0 -0.061" rpy="0 0 0"/>
      <geometry><box size="0.160 0.131 0.122"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.154 0.014 -0.212" rpy="0 0 0"/>
      <geometry><box size="0.110 0.111 0.095"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.023 0 -0.2335" rpy="0 0 0"/>
      <geometry><box size="0.280 0.335 0.467"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1595 0 -0.061" rpy="0 0 0"/>
      <geometry><box size="0.160 0.131 0.122"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.154 0.014 -0.212" rpy="0 0 0"/>
      <geometry><box size="0.110 0.111 0.095"/></geometry>
    </collision>
  </link>

  <!-- ===================================== head ===================================== -->
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.182 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" effort="5.197" velocity="3.0"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin xyz="-0.00508 0.00237 0.07229" rpy="0 0 0"/>
      <mass value="0.6222"/>
      <inertia ixx="0.001192" ixy="-7e-6" ixz="9.6e-5" iyy="0.001402" iyz="4e-6" izz="0.000889"/>
    </inertial>
    <visual>
      <origin xyz="0.010 0 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.160 0.086 0.169"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.010 0 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.160 0.086 0.169"/></geometry>
    </collision>
  </link>

  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.047198" upper="0.785398" effort="2.77" velocity="3.0"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>
  <link name="head_2_link">
    <inertial>
      <origin xyz="0.047 0.05542 0.00022" rpy="0 0 0"/>
      <mass value="0.66123"/>
      <inertia ixx="0.00462" ixy="0.000689" ixz="6e-6" iyy="0.004861" iyz="6e-6" izz="0.003132"/>
    </inertial>
    <visual>
      <origin xyz="0.012 0.038 0" rpy="0 0 0"/>
      <geometry><box size="0.192 0.173 0.260"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.012 0.038 0" rpy="0 0 0"/>
      <geometry><box size="0.192 0.173 0.260"/></geometry>
    </collision>
  </link>

  <joint name="head_front_camera_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="head_front_camera_link"/>
    <origin xyz="0.0908 0.08 0.0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="head_front_camera_link"/>
  <joint name="head_front_camera_optical_joint" type="fixed">
    <parent link="head_front_camera_link"/>
    <child link="head_front_camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="head_front_camera_optical_frame"/>

  <!-- ===================================== arm ===================================== -->
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0.15505 0.014 -0.151" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.748894" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1.0"/>
  </joint>
  <link name="arm_1_link">
    <inertial>
      <origin xyz="0.061191 -0.022397 -0.012835" rpy="0 0 0"/>
      <mass value="1.563428"/>
      <inertia ixx="0.002471" ixy="0" ixz="0" iyy="0.006132" iyz="0" izz="0.006704"/>
    </inertial>
    <visual>
      <origin xyz="0.0625 0.018 -0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.069" length="0.227"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.0625 0.018 -0.022" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.069" length="0.227"/></geometry>
    </collision>
  </link>

  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0.125 0.0195 -0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.090831" effort="43" velocity="1.95"/>
    <dynamics damping="40" friction="1.0"/>
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin xyz="0.030432 0.000229 -0.005942" rpy="0 0 0"/>
      <mass value="1.800397"/>
      <inertia ixx="0.001809" ixy="0.000015" ixz="0.000254" iyy="0.004333" iyz="0.000014" izz="0.004341"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0.002" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.134"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 0.002" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.134"/></geometry>
    </collision>
  </link>

  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.534292" upper="1.570796" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1.0"/>
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin xyz="0.007418 -0.004361 -0.134194" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.019541" ixy="-0.000105" ixz="-0.001717" iyy="0.019936" iyz="0.000852" izz="0.002864"/>
    </inertial>
    <visual>
      <origin xyz="-0.012 0.004 -0.1325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.060" length="0.283"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.012 0.004 -0.1325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.060" length="0.283"/></geometry>
    </collision>
  </link>

  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.392699" upper="2.356194" effort="26" velocity="2.35"/>
    <dynamics damping="40" friction="1.0"/>
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin xyz="-0.095658 0.014666 0.018133" rpy="0 0 0"/>
      <mass value="1.432697"/>
      <inertia ixx="0.002040" ixy="0.000725" ixz="-0.001150" iyy="0.008424" iyz="-0.000204" izz="0.008686"/>
    </inertial>
    <visual>
      <origin xyz="-0.070 0.009 0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.060" length="0.242"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.070 0.009 0.023" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.060" length="0.242"/></geometry>
    </collision>
  </link>

  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="-0.162 0.02 0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" effort="3" velocity="1.95"/>
    <dynamics damping="1" friction="1.0"/>
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin xyz="0.001078 -0.000151 -0.077173" rpy="0 0 0"/>
      <mass value="0.935914"/>
      <inertia ixx="0.001036" ixy="0" ixz="0" iyy="0.000795" iyz="0" izz="0.000440"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0905" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.205"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0905" rpy="0 0 0"/>
      <geometry><cylinder radius="0.066" length="0.205"/></geometry>
    </collision>
  </link>

  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413717" upper="1.413717" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1.0"/>
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin xyz="-0.000153 -0.003122 0.000183" rpy="0 0 0"/>
      <mass value="0.302758"/>
      <inertia ixx="3.29e-5" ixy="0" ixz="0" iyy="3.85e-5" iyz="0" izz="3.33e-5"/>
    </inertial>
    <visual>
      <origin xyz="0.0135 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.042"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.0135 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.042"/></geometry>
    </collision>
  </link>

  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" effort="6.6" velocity="1.76"/>
    <dynamics damping="1" friction="1.0"/>
  </joint>
  <link name="arm_7_link">
    <inertial>
      <origin xyz="0.00001 -0.000003 -0.007774" rpy="0 0 0"/>
      <mass value="0.100"/>
      <inertia ixx="1.15e-5" ixy="0" ixz="0" iyy="1.14e-5" iyz="0" izz="2.02e-5"/>
    </inertial>
  </link>

  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link"/>
    <child link="arm_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>
  <link name="arm_tool_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.0e-6" ixy="0" ixz="0" iyy="1.0e-6" iyz="0" izz="1.0e-6"/>
    </inertial>
    <visual>
      <origin xyz="0.001 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.001 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
    </collision>
  </link>

  <!-- ============================ wrist force/torque sensor (Schunk) ============================ -->
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link"/>
    <child link="wrist_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="wrist_ft_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.0e-6" ixy="0" ixz="0" iyy="1.0e-6" iyz="0" izz="1.0e-6"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>

  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link"/>
    <child link="wrist_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="wrist_ft_tool_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="1.0e-6" ixy="0" ixz="0" iyy="1.0e-6" iyz="0" izz="1.0e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>

  <!-- ===================================== PAL gripper ===================================== -->
  <joint name="gripper_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="gripper_link">
    <inertial>
      <origin xyz="-0.000294 0.000291 -0.033086" rpy="0 0 0"/>
      <mass value="0.60266"/>
      <inertia ixx="0.000693" ixy="0.000045" ixz="0" iyy="0.001024" iyz="0" izz="0.000672"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.040" rpy="0 0 0"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.040" rpy="0 0 0"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
    </collision>
  </link>

  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2.0"/>
  </joint>
  <link name="gripper_right_finger_link">
    <inertial>
      <origin xyz="-0.00447 0.010766 -0.121013" rpy="0 0 0"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000232" ixy="0" ixz="0" iyy="0.000224" iyz="0" izz="0.000029"/>
    </inertial>
    <visual>
      <origin xyz="0.005 0 -0.165" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.005 0 -0.165" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80" friction="2.0"/>
  </joint>
  <link name="gripper_left_finger_link">
    <inertial>
      <origin xyz="0.00447 -0.010766 -0.121013" rpy="0 0 0"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000232" ixy="0" ixz="0" iyy="0.000224" iyz="0" izz="0.000029"/>
    </inertial>
    <visual>
      <origin xyz="-0.005 0 -0.165" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.005 0 -0.165" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="gripper_grasping_frame_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="gripper_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="gripper_grasping_frame"/>

  <!-- manitour's tool frame: at the grasping frame, X axis = approach direction. The task standoff
       is applied by the planner, not here. -->
  <joint name="tool_tip_joint" type="fixed">
    <parent link="gripper_grasping_frame"/>
    <child link="tool_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>

</robot>
