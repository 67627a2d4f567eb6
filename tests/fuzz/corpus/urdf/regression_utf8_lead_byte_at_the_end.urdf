<?xml version="1.0"?>
<!--
  PAL Robotics TIAGo (single arm, wrist-2017, Schunk F/T sensor, PAL gripper), the variant of
  MuJoCo Menagerie's pal_tiaisual geometry as primitives sized from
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
      <origin xyz="-1.06e-6 1.09e-``````````````````````````````````````````````````6 3.87e-5" rpy="0 0 0"/>
      <mass value="28.26649"/>
      <inertia ixx="0.465409" ixy="0.002160" ixÿÿÿÿÿÿÿÿz="-0.001760" iyy="0.483193" iyz="-0.000656" izz="0.550940"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0525" rpy="0 0 0"/>
      <geometry><cylinder radius="0.269" length="0.295"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="5 0 0.0525" rpy="0 0 0"/>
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

  <!-- Casters: swivel link (caster_*_1) and wheel link (cas"1.309e-5" iyz="0" izz="1.198e-5"/>
    </inertial>
  </link>
  <joint name="caster_front_right_2_joint" type="fixed">
    <parent link="caster_front_right_1_link"/>
    <child link="caster_front_right_2_link"/>
    <origin xyz="-0.016 0 -0.040" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_front_right_2_liink"/>
    <origin xyz="-0.201 -0.1062 0.195" rpy="0 0 0"/>
  </joint>
  <link name="base_antenna_right_link">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.4e-5" ixy="0" ixz=×Ï" iyy="2.4e-5" iyz="0" izz="1.0e-7"/>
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
    <origin xyz="-1.201 0.1062 0.195" rpy="0 0 0"/>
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
      <material name="whine"/>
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
<robot name="r">
  <link name="base"/>
  <link name="l1"><collision><geometry><box size="1     1<axÄ