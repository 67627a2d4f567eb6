<?xml version="1.0"?>
<!-- A robot maker's description package as ROS ships it; the folder is named differently on purpose
     (vendor_arm), so only this file says which package it is. -->
<package format="3">
  <name>vendor_arm_description</name>
  <version>1.0.0</version>
  <description>Test fixture for manitour: a four-joint arm on a box base, COLLADA meshes.</description>
  <maintainer email="nobody@example.com">nobody</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
